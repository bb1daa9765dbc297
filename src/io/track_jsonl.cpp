#include "io/track_jsonl.h"

#include "io/number_text.h"

#include <cmath>
#include <cstdio>

namespace face {
namespace {

class JsonLine {
 public:
  void key(std::string_view name) {
    out_ += out_.empty() ? "{\"" : ",\"";
    out_ += name;
    out_ += "\":";
  }
  // As the CSV writes it (9 significant digits), or null.
  void number(double value) {
    if (!std::isfinite(value)) {
      out_ += "null";
      return;
    }
    append_number(out_, value);
  }
  void integer(long long value) { out_ += std::to_string(value); }
  void string(std::string_view text) {
    out_ += '"';
    for (const char c : text) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') (out_ += '\\') += c;
      else if (u < 0x20) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", u);
        out_ += escaped;
      } else out_ += c;
    }
    out_ += '"';
  }
  template <typename Get>
  void array(std::size_t count, Get get) {
    out_ += '[';
    for (std::size_t k = 0; k < count; ++k) {
      if (k) out_ += ',';
      number(get(k));
    }
    out_ += ']';
  }
  std::string finish() { return std::move(out_) + "}"; }

 private:
  std::string out_;
};

}  // namespace

std::string track_json_line(const TrackRow& row, std::string_view source) {
  JsonLine j;
  if (!source.empty()) {
    j.key("source");
    j.string(source);
  }
  j.key("frame");
  j.integer(row.frame);
  j.key("face_id");
  j.integer(row.face_id);
  j.key("timestamp");
  j.number(row.timestamp);
  j.key("success");
  j.integer(row.success ? 1 : 0);
  j.key("confidence");
  j.number(row.confidence);
  int k = 0;
  for (const auto name : kPoseNames) {
    j.key(name);
    j.number(row.state[k++]);
  }
  for (const auto& unit : kTrackedUnits) {
    j.key(unit.csv_name);
    j.number(row.state[k++]);
  }
  const auto& v = row.vertices_in_image;
  j.key("x");
  j.array(v.size(), [&](std::size_t i) { return v[i].x(); });
  j.key("y");
  j.array(v.size(), [&](std::size_t i) { return v[i].y(); });
  return j.finish();
}

}  // namespace face
