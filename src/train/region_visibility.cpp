#include "train/region_visibility.h"

#include <cmath>
#include <vector>

namespace face {

RegionVisibility fully_seen_regions() {
  RegionVisibility out;
  out.fill(1.0f);
  return out;
}

RegionVisibility region_visibility(const FaceGeometry& geometry, const State& b, const SfiLayout& layout) {
  std::vector<Vec3> camera_space;
  geometry.vertices_in_camera(b, camera_space);
  // Per triangle: |cos| between its normal and the ray from the camera (at the origin) to its centroid.
  std::vector<float> facing(layout.triangles.size());
  for (std::size_t t = 0; t < layout.triangles.size(); ++t) {
    const auto& tri = layout.triangles[t];
    const Vec3 a = camera_space.at(tri[0]), p = camera_space.at(tri[1]), q = camera_space.at(tri[2]);
    const Vec3 normal = (p - a).cross(q - a);
    const Vec3 ray = (a + p + q) / 3.0f;
    const float lengths = normal.norm() * ray.norm();
    facing[t] = lengths > 0.0f ? std::abs(normal.dot(ray)) / lengths : 0.0f;
  }
  const std::vector<std::uint8_t> cells = sfi_cells(layout);
  std::array<double, kSfiRegions> sum{}, count{};
  for (int i = 0; i < layout.pixel_count(); ++i) {
    const int region = region_of_cell(cells[static_cast<std::size_t>(i)]);
    sum[region] += facing[layout.patches.at(layout.patch_of_pixel[i]).triangle];
    count[region] += 1;
  }
  RegionVisibility out = fully_seen_regions();
  for (int r = 0; r < kSfiRegions; ++r)
    if (count[r] > 0) out[r] = static_cast<float>(sum[r] / count[r]);
  return out;
}

}  // namespace face
