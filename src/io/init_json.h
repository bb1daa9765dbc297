#pragma once
// INIT.json (docs/CONTRACT.md): every key optional. Fields given are used as they
// are; the rest are fitted from the 2-D points or default to 0.

#include "geometry/camera.h"
#include "geometry/pose.h"
#include "model/face_state.h"

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace face {

struct InitSpec {
  std::optional<Camera> camera;
  std::optional<Pose> pose;
  std::optional<std::vector<float>> shape_units;  // file order
  std::array<std::optional<float>, kAnimationSize> animation_units;  // state order
  std::optional<std::vector<Eigen::Vector2f>> vertices_2d;  // Candide vertex order
  std::optional<std::vector<Eigen::Vector2f>> landmarks68;  // iBUG 300-W order
};

// Throws std::runtime_error naming the file and the offending key.
InitSpec read_init_json(const std::filesystem::path& path);
InitSpec parse_init_json(const std::string& text, const std::string& source_name);
// Several faces: {"faces": [INIT, INIT, ...]}, the faces' ids in that order;
// a plain INIT.json is one face.
std::vector<InitSpec> read_init_faces(const std::filesystem::path& path);
std::vector<InitSpec> parse_init_faces(const std::string& text, const std::string& source_name);
// Writes atomically.
void write_init_json(const std::filesystem::path& path, const InitSpec& spec);

}  // namespace face
