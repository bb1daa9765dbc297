#pragma once
// TRACK.csv's rows as JSON lines (docs/CONTRACT.md, "JSON lines"): one object
// per face and frame, for output read while the video plays (cca-track
// --out -). The same fields as the CSV, the same digits; the vertices as two
// arrays "x" and "y"; "source" names the input; numbers that are not finite
// are null.

#include "io/track_csv.h"

#include <string>
#include <string_view>

namespace face {

// The row as one line of JSON, without the newline; `source` (the input's
// name) is left out when empty.
std::string track_json_line(const TrackRow& row, std::string_view source = {});

}  // namespace face
