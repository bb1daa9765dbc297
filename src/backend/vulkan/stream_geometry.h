#pragma once
// What the whole-frame path needs to pose meshes on the device: per stream
// the person's neutral mesh and camera (FACE_BINDING_PERSON); shared by all
// streams the tracked units' displacements and valid ranges
// (FACE_BINDING_MESH) and every SFI's patches in centroid form
// (FACE_BINDING_PATCH_TABLE); and where each SFI's maps go in a slot's share
// of the device-written patch maps (the SfiDirectory, fixed per backend,
// given to the shaders as specialization constants).

#include "backend/vulkan/growable_buffer.h"
#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "sfi/sfi_sampler.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace face::vulkan {

struct SfiDirectory {
  std::array<std::uint32_t, kSfiKindCount> patches{};     // per SfiKind
  std::array<std::uint32_t, kSfiKindCount> table_base{};  // first FACE_BINDING_PATCH_TABLE texel
  std::array<std::uint32_t, kSfiKindCount> maps_offset{}; // first patch within a slot's maps
  std::uint32_t maps_stride = 0;                          // patch maps per slot, all SFIs
  std::uint32_t vertex_count = 0;                         // 0 until the first stream's geometry
};

class StreamGeometry {
 public:
  StreamGeometry(VulkanContext& context, std::shared_ptr<const SfiLayouts> layouts);

  // Uploads stream `stream`'s mesh and camera (the shared mesh with the first
  // stream's). Every stream must come from the same Candide model.
  void set(int stream, const FaceGeometry& geometry, const Camera& camera);
  bool has(int stream) const { return stream >= 0 && stream < static_cast<int>(set_.size()) && set_[stream]; }

  const SfiDirectory& directory() const { return directory_; }
  const GrowableBuffer& person() const { return person_; }
  const GrowableBuffer& mesh() const { return mesh_; }
  const GrowableBuffer& patch_table() const { return patch_table_; }
  std::uint64_t bytes_per_stream() const { return (directory_.vertex_count + 1ull) * 16u; }

 private:
  VulkanContext& context_;
  std::shared_ptr<const SfiLayouts> layouts_;
  SfiDirectory directory_;
  const CandideModel* model_ = nullptr;
  GrowableBuffer person_, mesh_, patch_table_;
  std::vector<bool> set_;
};

}  // namespace face::vulkan
