#include "backend/vulkan/stream_geometry.h"

#include "train/state_limits.h"

#include <stdexcept>
#include <string>

namespace face::vulkan {
namespace {

constexpr VkDeviceSize kTexel = 4 * sizeof(float);

void push_texel(std::vector<float>& out, float x, float y, float z, float w) {
  out.insert(out.end(), {x, y, z, w});
}

// FACE_BINDING_PATCH_TABLE: three texels per patch, SFI after SFI.
std::vector<float> build_patch_table(const SfiLayouts& layouts, SfiDirectory& dir) {
  std::vector<float> out;
  for (int k = 0; k < kSfiKindCount; ++k) {
    const SfiLayout& layout = layouts.layout[k];
    dir.patches[k] = static_cast<std::uint32_t>(layout.patches.size());
    dir.table_base[k] = static_cast<std::uint32_t>(out.size() / 4);
    dir.maps_offset[k] = dir.maps_stride;
    dir.maps_stride += dir.patches[k];
    for (const SfiPatch& p : layout.patches) {
      const auto& tri = layout.triangles[p.triangle];
      const auto& g = p.bary_gradient;
      push_texel(out, float(tri[0]), float(tri[1]), float(tri[2]), float(p.triangle));
      push_texel(out, g(0, 0), g(0, 1), g(1, 0), g(1, 1));
      push_texel(out, g(2, 0), g(2, 1), p.centroid.x(), p.centroid.y());
    }
  }
  return out;
}

}  // namespace

StreamGeometry::StreamGeometry(VulkanContext& context, std::shared_ptr<const SfiLayouts> layouts)
    : context_(context),
      layouts_(std::move(layouts)),
      person_(vkc::kUniformTexelBuffer, vkc::MemoryKind::kDeviceLocal, "person meshes and cameras, all streams"),
      mesh_(vkc::kUniformTexelBuffer, vkc::MemoryKind::kDeviceLocal, "animation displacements and ranges"),
      patch_table_(vkc::kUniformTexelBuffer, vkc::MemoryKind::kDeviceLocal, "patches of every SFI") {
  if (!layouts_) throw std::invalid_argument("the Vulkan backend needs the SFI layouts");
  const std::vector<float> table = build_patch_table(*layouts_, directory_);
  patch_table_.reserve(context_, table.size() * sizeof(float), false);
  context_.upload(patch_table_.buffer(), 0, bytes_of(table));
  person_.reserve(context_, 256, false);
  mesh_.reserve(context_, 256, false);
}

void StreamGeometry::set(int stream, const FaceGeometry& geometry, const Camera& camera) {
  if (stream < 0) throw std::out_of_range("no stream " + std::to_string(stream) + " in the Vulkan backend");
  const auto vertices = static_cast<std::uint32_t>(geometry.vertex_count());
  std::vector<VulkanContext::Upload> uploads;
  std::vector<float> shared;
  if (!model_) {
    model_ = &geometry.model();
    directory_.vertex_count = vertices;
    for (int k = 0; k < kAnimationSize; ++k)
      for (const Vec3& d : geometry.animation_delta(k)) push_texel(shared, d.x(), d.y(), d.z(), 0.0f);
    for (const AnimationRange& r : kAnimationRange) push_texel(shared, r.lo, r.hi, 0.0f, 0.0f);
    mesh_.reserve(context_, shared.size() * sizeof(float), false);
    uploads.push_back({&mesh_.buffer(), 0, bytes_of(shared)});
  } else if (&geometry.model() != model_ || vertices != directory_.vertex_count) {
    throw std::invalid_argument("all streams of a Vulkan backend must use the same Candide model");
  }
  std::vector<float> own;
  for (const Vec3& v : geometry.neutral_vertices()) push_texel(own, v.x(), v.y(), v.z(), 0.0f);
  push_texel(own, camera.focal_px, camera.cx, camera.cy, 0.0f);
  const VkDeviceSize bytes = (vertices + 1u) * kTexel;
  person_.reserve(context_, (static_cast<VkDeviceSize>(stream) + 1) * bytes, true);
  uploads.push_back({&person_.buffer(), static_cast<VkDeviceSize>(stream) * bytes, bytes_of(own)});
  context_.upload(uploads);
  if (set_.size() <= static_cast<std::size_t>(stream)) set_.resize(stream + 1, false);
  set_[stream] = true;
}

}  // namespace face::vulkan
