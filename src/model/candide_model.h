#pragma once
// The Candide-3 wireframe face model as read from a .wfm file.
//
// Axes (model frame): +x is the face's own left, +y up, +z out of the face.
// Units are those of candide3.wfm (the face is about 1.2 units wide).
// A deformed vertex is g0 + Σ shape_k·S_k + Σ anim_k·A_k (unit deltas scaled by
// their parameter), before any pose.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <span>
#include <string>
#include <vector>

namespace face {

using Vec3 = Eigen::Vector3f;

// One animation or shape unit: a name and sparse per-vertex deltas.
struct DeformationUnit {
  std::string name;      // the unit's first comment line, e.g. "AUV11 Jaw drop (AU26/27)"
  std::vector<int> vertex;  // indices of the vertices the unit moves
  std::vector<Vec3> delta;  // displacement of each of them per unit of the parameter
};

struct CandideModel {
  std::vector<Vec3> vertices;                   // neutral shape g0, model frame
  std::vector<std::array<int, 3>> triangles;    // vertex indices
  std::vector<DeformationUnit> animation_units;  // file order
  std::vector<DeformationUnit> shape_units;      // file order

  int vertex_count() const { return static_cast<int>(vertices.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }

  // Neutral shape with `shape` (one value per shape unit, may be shorter: missing
  // ones are 0) and sparse animation values applied. Model frame.
  std::vector<Vec3> deformed(std::span<const float> shape,
                             std::span<const int> animation_unit_index,
                             std::span<const float> animation_value) const;
};

}  // namespace face
