#include "model/mesh_orientation.h"

namespace face {

std::vector<std::array<int, 3>> outward_triangles(const CandideModel& model) {
  // Candide is a mask (z from about -0.37 to 0.21), so a point one unit behind
  // its centre lies inside the "head" for every triangle.
  const Vec3 inside(0.0f, 0.1f, -1.0f);
  std::vector<std::array<int, 3>> out = model.triangles;
  for (auto& t : out) {
    const Vec3& a = model.vertices[t[0]];
    const Vec3& b = model.vertices[t[1]];
    const Vec3& c = model.vertices[t[2]];
    const Vec3 normal = (b - a).cross(c - a);
    const Vec3 centroid = (a + b + c) / 3.0f;
    if (normal.dot(centroid - inside) < 0.0f) std::swap(t[1], t[2]);
  }
  return out;
}

}  // namespace face
