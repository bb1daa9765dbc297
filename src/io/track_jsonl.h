#pragma once
// JSON lines (docs/CONTRACT.md, "JSON lines"): one object per face and frame,
// with TRACK.csv's fields under its column names, the face's index, and the
// vertices as two arrays:
// {"frame":0,"timestamp":0,"face":0,"success":true,"confidence":1,"pose_Rx":...,
//  <the 9 unit names>...,"x":[x_0,...],"y":[y_0,...]}
// Numbers as TRACK.csv prints them; a non-finite one is null.

#include "io/track_csv.h"

#include <string>

namespace face {

// One line, newline included.
std::string track_json_line(const TrackRow& row, int face_id);

}  // namespace face
