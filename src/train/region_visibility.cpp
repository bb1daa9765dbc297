#include "train/region_visibility.h"

#include <cmath>
#include <vector>

namespace face {

RegionVisibility fully_seen_regions() {
  RegionVisibility out;
  out.fill(1.0f);
  return out;
}

namespace {

// Per triangle of `layout`: |cos| between its normal and the ray from the camera (at the origin) to its centroid.
std::vector<float> triangle_facing(const FaceGeometry& geometry, const State& b, const SfiLayout& layout) {
  std::vector<Vec3> camera_space;
  geometry.vertices_in_camera(b, camera_space);
  std::vector<float> facing(layout.triangles.size());
  for (std::size_t t = 0; t < layout.triangles.size(); ++t) {
    const auto& tri = layout.triangles[t];
    const Vec3 a = camera_space.at(tri[0]), p = camera_space.at(tri[1]), q = camera_space.at(tri[2]);
    const Vec3 normal = (p - a).cross(q - a);
    const Vec3 ray = (a + p + q) / 3.0f;
    const float lengths = normal.norm() * ray.norm();
    facing[t] = lengths > 0.0f ? std::abs(normal.dot(ray)) / lengths : 0.0f;
  }
  return facing;
}

}  // namespace

std::vector<float> pixel_facing(const FaceGeometry& geometry, const State& b, const SfiLayout& layout) {
  const std::vector<float> facing = triangle_facing(geometry, b, layout);
  std::vector<float> out(static_cast<std::size_t>(layout.pixel_count()));
  for (int i = 0; i < layout.pixel_count(); ++i)
    out[static_cast<std::size_t>(i)] = facing[layout.patches.at(layout.patch_of_pixel[i]).triangle];
  return out;
}

RegionVisibilityMeter::RegionVisibilityMeter(const SfiLayout& layout)
    : layout_(&layout), share_(layout.triangles.size()) {
  const std::vector<std::uint8_t> cells = sfi_cells(layout);
  std::array<int, kSfiRegions> count{};
  for (int i = 0; i < layout.pixel_count(); ++i) {
    const int region = region_of_cell(cells[static_cast<std::size_t>(i)]);
    share_[static_cast<std::size_t>(layout.patches.at(layout.patch_of_pixel[i]).triangle)][region] += 1.0f;
    ++count[region];
  }
  for (auto& shares : share_)
    for (int r = 0; r < kSfiRegions; ++r)
      if (count[r] > 0) shares[r] /= static_cast<float>(count[r]);
  for (int r = 0; r < kSfiRegions; ++r) empty_[r] = count[r] == 0;
}

RegionVisibility RegionVisibilityMeter::operator()(const FaceGeometry& geometry, const State& b) const {
  const std::vector<float> facing = triangle_facing(geometry, b, *layout_);
  RegionVisibility out{};
  for (std::size_t t = 0; t < share_.size(); ++t)
    for (int r = 0; r < kSfiRegions; ++r) out[r] += share_[t][r] * facing[t];
  for (int r = 0; r < kSfiRegions; ++r)
    if (empty_[r]) out[r] = 1.0f;
  return out;
}

RegionVisibility region_visibility(const FaceGeometry& geometry, const State& b, const SfiLayout& layout) {
  return RegionVisibilityMeter(layout)(geometry, b);
}

}  // namespace face
