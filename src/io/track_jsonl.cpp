#include "io/track_jsonl.h"

#include "io/number_text.h"

#include <cmath>

namespace face {
namespace {

void put_number(std::string& out, double value) {
  if (std::isfinite(value)) append_number(out, value);
  else out += "null";  // JSON has no NaN or infinity
}

// The names are fixed identifiers (no character needs escaping).
void put_key(std::string& out, std::string_view name) {
  out += ",\"";
  out += name;
  out += "\":";
}

}  // namespace

std::string track_json_line(const TrackRow& row, int face_id) {
  std::string line = "{\"frame\":" + std::to_string(row.frame);
  put_key(line, "timestamp");
  put_number(line, row.timestamp);
  put_key(line, "face");
  line += std::to_string(face_id);
  put_key(line, "success");
  line += row.success ? "true" : "false";
  put_key(line, "confidence");
  put_number(line, row.confidence);
  for (int k = 0; k < kPoseSize; ++k) {
    put_key(line, kPoseNames[k]);
    put_number(line, row.state[k]);
  }
  for (int k = 0; k < kAnimationSize; ++k) {
    put_key(line, kTrackedUnits[k].csv_name);
    put_number(line, row.state[kPoseSize + k]);
  }
  for (const int axis : {0, 1}) {
    put_key(line, axis == 0 ? "x" : "y");
    line += '[';
    for (size_t v = 0; v < row.vertices_in_image.size(); ++v) {
      if (v > 0) line += ',';
      put_number(line, row.vertices_in_image[v][axis]);
    }
    line += ']';
  }
  line += "}\n";
  return line;
}

}  // namespace face
