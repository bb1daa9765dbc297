#include "io/track_csv.h"

#include "io/number_text.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace face {

std::string track_csv_header(int vertex_count, bool face_ids) {
  std::string h = "frame,timestamp,success,confidence";
  for (auto name : kPoseNames) (h += ",") += name;
  for (const auto& unit : kTrackedUnits) (h += ",") += unit.csv_name;
  for (int v = 0; v < vertex_count; ++v) h += ",x_" + std::to_string(v);
  for (int v = 0; v < vertex_count; ++v) h += ",y_" + std::to_string(v);
  if (face_ids) h += ",face_id";
  return h;
}

void write_track_row(std::ostream& out, const TrackRow& row, bool face_ids) { out << track_csv_row(row, face_ids); }

std::string track_csv_row(const TrackRow& row, bool face_ids) {
  // Enough digits that a read-back state reproduces the vertices to 1e-4 px.
  std::string line = std::to_string(row.frame);
  auto put = [&](double value) {
    line += ',';
    append_number(line, value);
  };
  put(row.timestamp);
  line += row.success ? ",1" : ",0";
  put(row.confidence);
  for (int k = 0; k < kStateSize; ++k) put(row.state[k]);
  for (const auto& v : row.vertices_in_image) put(v.x());
  for (const auto& v : row.vertices_in_image) put(v.y());
  if (face_ids) line += "," + std::to_string(row.face_id);
  line += '\n';
  return line;
}

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

double number(std::string_view field, const std::string& where, const std::string& column) {
  while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) field.remove_suffix(1);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || ptr != field.data() + field.size() || field.empty())
    throw std::runtime_error(where + ": column '" + column + "': '" + std::string(field) + "' is not a number");
  return value;
}

}  // namespace

std::vector<TrackRow> read_track_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open track file '" + path.string() + "'");
  std::string header;
  if (!std::getline(in, header)) throw std::runtime_error(path.string() + ": empty file, expected a TRACK.csv header");
  if (!header.empty() && header.back() == '\r') header.pop_back();
  const auto names = split(header);
  // Columns are found by name, so files with extra columns still read.
  auto column = [&](std::string_view name) {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    throw std::runtime_error(path.string() + ": header has no column '" + std::string(name) + "'");
  };
  const size_t frame_col = column("frame"), time_col = column("timestamp"), success_col = column("success"),
               confidence_col = column("confidence");
  // Optional columns (several faces): absent, the row keeps TrackRow's defaults.
  auto optional_column = [&](std::string_view name) -> std::optional<size_t> {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    return std::nullopt;
  };
  const std::optional<size_t> face_id_col = optional_column("face_id"),
                              visible_col = optional_column("visible_fraction");
  std::vector<size_t> state_col;
  for (auto name : kPoseNames) state_col.push_back(column(name));
  for (const auto& unit : kTrackedUnits) state_col.push_back(column(unit.csv_name));
  std::vector<size_t> x_col, y_col;
  for (int v = 0;; ++v) {
    const std::string xs = "x_" + std::to_string(v), ys = "y_" + std::to_string(v);
    bool found = false;
    for (auto n : names) found |= n == xs;
    if (!found) break;
    x_col.push_back(column(xs));
    y_col.push_back(column(ys));
  }


  std::vector<TrackRow> rows;
  std::string line;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (line.empty() || line == "\r") continue;
    const std::string where = path.string() + ":" + std::to_string(line_number);
    const auto fields = split(line);
    if (fields.size() != names.size())
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(names.size()));
    auto get = [&](size_t col) { return number(fields[col], where, std::string(names[col])); };
    TrackRow row;
    row.frame = static_cast<int>(get(frame_col));
    row.timestamp = get(time_col);
    row.success = get(success_col) != 0.0;
    row.confidence = static_cast<float>(get(confidence_col));
    for (int k = 0; k < kStateSize; ++k) row.state[k] = static_cast<float>(get(state_col[k]));
    for (size_t v = 0; v < x_col.size(); ++v)
      row.vertices_in_image.emplace_back(static_cast<float>(get(x_col[v])), static_cast<float>(get(y_col[v])));
    if (face_id_col) row.face_id = static_cast<int>(get(*face_id_col));
    if (visible_col) row.visible_fraction = static_cast<float>(get(*visible_col));
    rows.push_back(std::move(row));
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return rows;
}

}  // namespace face
