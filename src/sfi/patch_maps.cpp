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
    const Eigen::Matrix<float, 3, 2>& g = patch.bary_gradient;
    float* row = &out.table[p * kPatchMapFloats];
    for (int axis = 0; axis < 2; ++axis) {
      const float x0 = image[tri[0]][axis], x1 = image[tri[1]][axis], x2 = image[tri[2]][axis];
      const float d_col = x0 * g(0, 0) + x1 * g(1, 0) + x2 * g(2, 0);
      const float d_row = x0 * g(0, 1) + x1 * g(1, 1) + x2 * g(2, 1);
      const float at_centroid = (x0 + x1 + x2) / 3.0f;
      float* a = row + 4 * axis;
      a[0] = d_col;
      a[1] = d_row;
      a[2] = at_centroid - d_col * patch.centroid.x() - d_row * patch.centroid.y();
      a[3] = 0.0f;
    }
    row[3] = facing[patch.triangle] ? 1.0f : 0.0f;
  }
}

}  // namespace face
