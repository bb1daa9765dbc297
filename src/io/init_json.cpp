#include "io/init_json.h"

#include "io/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace face {
namespace {

using nlohmann::json;

// Shape units in candide3.wfm; INIT.json gives all of them, in file order.
constexpr size_t kShapeUnitCount = 14;
constexpr size_t kCandideVertexCount = 113;
constexpr size_t kLandmarkCount = 68;

class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(source_ + ": '" + key + "' " + what);
  }

  float number(const json& value, const std::string& key) const {
    if (!value.is_number()) fail(key, "must be a number, got " + std::string(value.type_name()));
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(key, "must be a finite number");
    const float f = static_cast<float>(v);
    if (!std::isfinite(f)) fail(key, "is beyond float range");
    return f;
  }

  const json& object(const json& value, const std::string& key) const {
    if (!value.is_object()) fail(key, "must be an object, got " + std::string(value.type_name()));
    return value;
  }

  std::vector<float> numbers(const json& value, const std::string& key, size_t count) const {
    if (!value.is_array() || value.size() != count)
      fail(key, "must be an array of " + std::to_string(count) + " numbers");
    std::vector<float> out;
    for (size_t k = 0; k < count; ++k) out.push_back(number(value[k], key + "[" + std::to_string(k) + "]"));
    return out;
  }

  std::vector<Eigen::Vector2f> points(const json& value, const std::string& key, size_t count) const {
    if (!value.is_array() || value.size() != count)
      fail(key, "must be an array of " + std::to_string(count) + " [u, v] pairs");
    std::vector<Eigen::Vector2f> out;
    for (size_t k = 0; k < count; ++k) {
      const auto uv = numbers(value[k], key + "[" + std::to_string(k) + "]", 2);
      out.emplace_back(uv[0], uv[1]);
    }
    return out;
  }

 private:
  std::string source_;
};

json parse_document(const std::string& text, const std::string& source_name) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for e.g. 1e400
    throw std::runtime_error(source_name + ": not valid JSON (" + e.what() + ")");
  }
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open INIT.json '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

InitSpec spec_of(const json& doc, const std::string& source_name) {
  const Checker check(source_name);
  if (!doc.is_object()) throw std::runtime_error(source_name + ": must hold a JSON object");
  InitSpec spec;
  for (const auto& [key, value] : doc.items()) {
    if (key == "camera") {
      check.object(value, key);
      Camera c;
      for (const auto& [field, v] : value.items()) {
        const float x = check.number(v, "camera." + field);
        if (field == "focal_px") c.focal_px = x;
        else if (field == "cx") c.cx = x;
        else if (field == "cy") c.cy = x;
        else check.fail("camera." + field, "is not a camera field (focal_px, cx, cy)");
      }
      if (!value.contains("focal_px") || !value.contains("cx") || !value.contains("cy"))
        check.fail(key, "needs focal_px, cx and cy");
      if (c.focal_px <= 0.0f) check.fail("camera.focal_px", "must be positive");
      spec.camera = c;
    } else if (key == "pose") {
      check.object(value, key);
      Pose p;
      float* fields[] = {&p.rx, &p.ry, &p.rz, &p.tx, &p.ty, &p.tz};
      const char* names[] = {"rx", "ry", "rz", "tx", "ty", "tz"};
      for (const auto& [field, v] : value.items()) {
        size_t k = 0;
        while (k < 6 && field != names[k]) ++k;
        if (k == 6) check.fail("pose." + field, "is not a pose field (rx ry rz tx ty tz)");
        *fields[k] = check.number(v, "pose." + field);
      }
      if (p.tz <= 0.0f) check.fail("pose.tz", "must be positive (the face is in front of the camera)");
      spec.pose = p;
    } else if (key == "shape_units") {
      spec.shape_units = check.numbers(value, key, kShapeUnitCount);
    } else if (key == "animation_units") {
      check.object(value, key);
      for (const auto& [name, v] : value.items()) {
        size_t k = 0;
        while (k < kTrackedUnits.size() && kTrackedUnits[k].csv_name != name) ++k;
        if (k == kTrackedUnits.size()) check.fail("animation_units." + name, "is not one of the nine tracked units");
        spec.animation_units[k] = check.number(v, "animation_units." + name);
      }
    } else if (key == "vertices_2d") {
      spec.vertices_2d = check.points(value, key, kCandideVertexCount);
    } else if (key == "landmarks68") {
      spec.landmarks68 = check.points(value, key, kLandmarkCount);
    } else {
      std::cerr << source_name << ": warning: ignoring unknown key '" << key << "'\n";
    }
  }
  return spec;
}

}  // namespace

InitSpec parse_init_json(const std::string& text, const std::string& source_name) {
  return spec_of(parse_document(text, source_name), source_name);
}

InitSpec read_init_json(const std::filesystem::path& path) { return parse_init_json(read_text(path), path.string()); }

std::vector<InitSpec> parse_init_faces(const std::string& text, const std::string& source_name) {
  const json doc = parse_document(text, source_name);
  if (!doc.is_object() || !doc.contains("faces")) return {spec_of(doc, source_name)};
  const json& faces = doc.at("faces");
  if (!faces.is_array() || faces.empty())
    throw std::runtime_error(source_name + ": 'faces' must be a non-empty array of INIT objects");
  if (doc.size() > 1) throw std::runtime_error(source_name + ": with 'faces', every key belongs inside a face");
  std::vector<InitSpec> out;
  for (std::size_t k = 0; k < faces.size(); ++k)
    out.push_back(spec_of(faces[k], source_name + ": faces[" + std::to_string(k) + "]"));
  return out;
}

std::vector<InitSpec> read_init_faces(const std::filesystem::path& path) {
  return parse_init_faces(read_text(path), path.string());
}

void write_init_json(const std::filesystem::path& path, const InitSpec& spec) {
  json doc = json::object();
  if (spec.camera) doc["camera"] = {{"focal_px", spec.camera->focal_px}, {"cx", spec.camera->cx}, {"cy", spec.camera->cy}};
  if (spec.pose) {
    const Pose& p = *spec.pose;
    doc["pose"] = {{"rx", p.rx}, {"ry", p.ry}, {"rz", p.rz}, {"tx", p.tx}, {"ty", p.ty}, {"tz", p.tz}};
  }
  if (spec.shape_units) doc["shape_units"] = *spec.shape_units;
  json units = json::object();
  for (size_t k = 0; k < kTrackedUnits.size(); ++k)
    if (spec.animation_units[k]) units[std::string(kTrackedUnits[k].csv_name)] = *spec.animation_units[k];
  if (!units.empty()) doc["animation_units"] = units;
  auto pairs = [](const std::vector<Eigen::Vector2f>& pts) {
    json a = json::array();
    for (const auto& p : pts) a.push_back({p.x(), p.y()});
    return a;
  };
  if (spec.vertices_2d) doc["vertices_2d"] = pairs(*spec.vertices_2d);
  if (spec.landmarks68) doc["landmarks68"] = pairs(*spec.landmarks68);
  AtomicTextFile file(path);
  file.stream() << doc.dump(1) << '\n';
  file.commit();
}

}  // namespace face
