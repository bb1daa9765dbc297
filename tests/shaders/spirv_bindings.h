#pragma once
// The descriptor bindings a compiled shader declares, read from its SPIR-V
// words (OpDecorate Binding/DescriptorSet, OpVariable, the types behind it,
// OpName), and their comparison with the C++ binding table
// (shaders/face_bindings.h). Only what the face shaders use is recognised:
// uniform texel buffers (samplerBuffer), storage texel buffers (imageBuffer)
// and storage buffers; anything else is reported as unrecognised.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "face_bindings.h"

namespace face::testing {

// What a texel's components are in the shader (samplerBuffer: float, usamplerBuffer: uint, ...).
enum class Component { kNone, kFloat, kUint, kInt };

struct DeclaredBinding {
  std::uint32_t set = 0;
  std::uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_MAX_ENUM;  // MAX_ENUM: not recognised
  Component component = Component::kNone;               // texel buffers only
  std::uint32_t image_format = 0;                       // SPIR-V ImageFormat; storage texel buffers only
  std::string name;                                     // variable's, or its block's when anonymous
};

// Throws std::invalid_argument on words that are not SPIR-V.
std::vector<DeclaredBinding> declared_bindings(std::span<const std::uint32_t> spirv);

// One sentence per disagreement between what `shader` declares and `table`
// (set, number, descriptor type, texel component or format, name); empty
// when they agree.
std::vector<std::string> mismatches(const std::vector<DeclaredBinding>& declared,
                                    std::span<const shaders::BindingSpec> table,
                                    const std::string& shader);

}  // namespace face::testing
