#include "sfi/patch_maps.h"

namespace face {

void compute_patch_maps(const SfiLayout& layout, std::span<const Vec3> vertices_in_camera,
                        const Camera& camera, PatchMaps& out) {
  const int triangle_count = static_cast<int>(layout.triangles.size());
  thread_local std::vector<Eigen::Vector2f> image;
  thread_local std::vector<unsigned char> facing;
  image.resize(vertices_in_camera.size());
  for (size_t v = 0; v < vertices_in_camera.size(); ++v) image[v] = camera.project(vertices_in_camera[v]);
  facing.assign(triangle_count, 0);
  for (int t = 0; t < triangle_count; ++t) {
    const auto& tri = layout.triangles[t];
    const Vec3& a = vertices_in_camera[tri[0]];
    const Vec3& b = vertices_in_camera[tri[1]];
    const Vec3& c = vertices_in_camera[tri[2]];
    const bool in_front = a.z() > 0.0f && b.z() > 0.0f && c.z() > 0.0f;
    facing[t] = in_front && (b - a).cross(c - a).dot(a) < 0.0f;
  }
  out.table.assign(layout.patches.size() * kPatchMapFloats, 0.0f);
  for (size_t p = 0; p < layout.patches.size(); ++p) {
    const SfiPatch& patch = layout.patches[p];
    const auto& tri = layout.triangles[patch.triangle];
    Eigen::Matrix<double, 2, 3> corners;
    for (int k = 0; k < 3; ++k) corners.col(k) = image[tri[k]].cast<double>();
    // In double: the result is well scaled, but M's entries are large for small triangles.
    const Eigen::Matrix<float, 2, 3> a = (corners * patch.bary_from_sfi).cast<float>();
    float* row = &out.table[p * kPatchMapFloats];
    row[0] = a(0, 0); row[1] = a(0, 1); row[2] = a(0, 2); row[3] = facing[patch.triangle] ? 1.0f : 0.0f;
    row[4] = a(1, 0); row[5] = a(1, 1); row[6] = a(1, 2); row[7] = 0.0f;
  }
}

}  // namespace face
