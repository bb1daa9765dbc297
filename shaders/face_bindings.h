// The C++ side's one table of the face shaders' descriptor bindings (set 0):
// number, descriptor type, texel format and the GLSL name of each. The set
// layout, the pool sizes and the texel views are all derived from it
// (src/backend/vulkan/face_pipelines.cpp, binding_sets.cpp), and
// tests/shaders checks it against the bindings each compiled shader declares.
// The numbers and what each binding holds are documented in face_interface.h.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <vulkan/vulkan.h>

#include "face_interface.h"

namespace face::shaders {

struct BindingSpec {
  std::uint32_t binding;  // FACE_BINDING_*
  VkDescriptorType type;  // uniform texel (texelFetch), storage texel (imageLoad/Store) or storage buffer
  // The texel views' format; VK_FORMAT_UNDEFINED for storage buffers and for
  // the frames, whose (UNORM) format the frame layout chooses (kFramesFormat).
  VkFormat format;
  // The GLSL name: the variable's for texel buffers, the block's for buffers.
  std::string_view name;
};

inline constexpr VkDescriptorType kUniformTexel = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
inline constexpr VkDescriptorType kStorageTexel = VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
inline constexpr VkDescriptorType kStorageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
// FACE_BINDING_FRAMES: R8_UNORM (bytes) or R8G8_UNORM (pairs), by FACE_SPEC_FRAME_LAYOUT.
inline constexpr VkFormat kFramesFormat = VK_FORMAT_UNDEFINED;

// In binding order: kFaceBindings[i].binding == i.
inline constexpr std::array<BindingSpec, FACE_BINDING_COUNT> kFaceBindings = {{
    {FACE_BINDING_MODEL, kUniformTexel, VK_FORMAT_R32G32B32A32_SFLOAT, "model"},
    {FACE_BINDING_MODEL_RW, kStorageTexel, VK_FORMAT_R32_SFLOAT, "model_rw"},
    {FACE_BINDING_PATCH_MAPS, kUniformTexel, VK_FORMAT_R32G32B32A32_SFLOAT, "patch_maps"},
    {FACE_BINDING_FRAMES, kUniformTexel, kFramesFormat, "frames"},
    {FACE_BINDING_FRAME_WORDS, kUniformTexel, VK_FORMAT_R32_UINT, "frame_words"},
    {FACE_BINDING_SLOTS, kUniformTexel, VK_FORMAT_R32G32B32A32_UINT, "slots"},
    {FACE_BINDING_PIXELS, kUniformTexel, VK_FORMAT_R32_UINT, "pixel_words"},
    {FACE_BINDING_BIAS, kUniformTexel, VK_FORMAT_R32G32B32A32_SFLOAT, "bias"},
    {FACE_BINDING_PARTIALS, kStorageBuffer, VK_FORMAT_UNDEFINED, "Partials"},
    {FACE_BINDING_DELTAS, kStorageBuffer, VK_FORMAT_UNDEFINED, "Deltas"},
    {FACE_BINDING_WARP_OUT, kStorageBuffer, VK_FORMAT_UNDEFINED, "WarpOut"},
    {FACE_BINDING_PERSON, kUniformTexel, VK_FORMAT_R32G32B32A32_SFLOAT, "person"},
    {FACE_BINDING_MESH, kUniformTexel, VK_FORMAT_R32G32B32A32_SFLOAT, "mesh"},
    {FACE_BINDING_PATCH_TABLE, kUniformTexel, VK_FORMAT_R32G32B32A32_SFLOAT, "patch_table"},
    {FACE_BINDING_MAPS_OUT, kStorageBuffer, VK_FORMAT_UNDEFINED, "MapsOut"},
    {FACE_BINDING_STATES, kStorageBuffer, VK_FORMAT_UNDEFINED, "States"},
    {FACE_BINDING_BATCH, kStorageBuffer, VK_FORMAT_UNDEFINED, "Batch"},
    {FACE_BINDING_RESULTS, kStorageBuffer, VK_FORMAT_UNDEFINED, "Results"},
    {FACE_BINDING_CANDIDATE, kStorageBuffer, VK_FORMAT_UNDEFINED, "Candidate"},
}};

constexpr bool bindings_in_order() {
  for (std::uint32_t i = 0; i < kFaceBindings.size(); ++i) {
    if (kFaceBindings[i].binding != i) return false;
  }
  return true;
}
static_assert(bindings_in_order(), "kFaceBindings lists every binding once, in binding order");

// How many bindings of `type` one descriptor set has (the pool sizes).
constexpr std::uint32_t binding_count(VkDescriptorType type) {
  std::uint32_t n = 0;
  for (const BindingSpec& b : kFaceBindings) n += b.type == type;
  return n;
}

}  // namespace face::shaders
