#include "spirv_bindings.h"

#include <map>
#include <set>
#include <stdexcept>

namespace face::testing {
namespace {

// SPIR-V numbers (the SPIR-V specification, section 3).
constexpr std::uint32_t kMagic = 0x07230203;
constexpr std::uint32_t kOpName = 5, kOpTypeInt = 21, kOpTypeFloat = 22, kOpTypeImage = 25,
                        kOpTypeSampledImage = 27, kOpTypeStruct = 30, kOpTypePointer = 32,
                        kOpVariable = 59, kOpDecorate = 71;
constexpr std::uint32_t kDecorationBufferBlock = 3, kDecorationBinding = 33, kDecorationSet = 34;
constexpr std::uint32_t kStorageUniform = 2, kStorageBuffer = 12;
constexpr std::uint32_t kDimBuffer = 5;
constexpr std::uint32_t kSampledWithSampler = 1, kSampledStorage = 2;
// ImageFormat operands of the formats the table uses.
constexpr std::uint32_t kImageRgba32f = 1, kImageR32f = 3, kImageRgba32ui = 30, kImageR32ui = 33;

struct Module {
  std::map<std::uint32_t, std::string> names;
  std::map<std::uint32_t, std::uint32_t> bindings, sets;
  std::set<std::uint32_t> buffer_blocks;
  std::map<std::uint32_t, std::vector<std::uint32_t>> types;  // result id → the instruction's words
  struct Variable {
    std::uint32_t type, id, storage;
  };
  std::vector<Variable> variables;
};

std::string literal_string(std::span<const std::uint32_t> words) {
  std::string s;
  for (std::uint32_t w : words) {
    for (int byte = 0; byte < 4; ++byte) {
      const char c = static_cast<char>((w >> (8 * byte)) & 0xFFu);
      if (c == '\0') return s;
      s += c;
    }
  }
  return s;
}

Module parse(std::span<const std::uint32_t> spirv) {
  if (spirv.size() < 5 || spirv[0] != kMagic) throw std::invalid_argument("not SPIR-V (bad magic or too short)");
  Module m;
  for (std::size_t i = 5; i < spirv.size();) {
    const std::uint32_t count = spirv[i] >> 16, op = spirv[i] & 0xFFFFu;
    if (count == 0 || i + count > spirv.size()) throw std::invalid_argument("truncated SPIR-V instruction");
    const std::span<const std::uint32_t> w = spirv.subspan(i, count);
    switch (op) {
      case kOpName: m.names[w[1]] = literal_string(w.subspan(2)); break;
      case kOpDecorate:
        if (w[2] == kDecorationBinding) m.bindings[w[1]] = w[3];
        if (w[2] == kDecorationSet) m.sets[w[1]] = w[3];
        if (w[2] == kDecorationBufferBlock) m.buffer_blocks.insert(w[1]);
        break;
      case kOpTypeInt:
      case kOpTypeFloat:
      case kOpTypeImage:
      case kOpTypeSampledImage:
      case kOpTypeStruct:
      case kOpTypePointer: m.types[w[1]] = {w.begin(), w.end()}; break;
      case kOpVariable: m.variables.push_back({w[1], w[2], w[3]}); break;
      default: break;
    }
    i += count;
  }
  return m;
}

const std::vector<std::uint32_t>& type_of(const Module& m, std::uint32_t id) {
  static const std::vector<std::uint32_t> kUnknown = {0, 0};
  const auto found = m.types.find(id);
  return found == m.types.end() ? kUnknown : found->second;
}

Component component_of(const Module& m, std::uint32_t sampled_type) {
  const auto& t = type_of(m, sampled_type);
  if ((t[0] & 0xFFFFu) == kOpTypeFloat) return Component::kFloat;
  if ((t[0] & 0xFFFFu) == kOpTypeInt) return t[3] ? Component::kInt : Component::kUint;
  return Component::kNone;
}

// Fills type, component and format from the variable's pointee type.
void describe(const Module& m, const Module::Variable& v, DeclaredBinding& out) {
  const auto& pointer = type_of(m, v.type);
  if ((pointer[0] & 0xFFFFu) != kOpTypePointer) return;
  const std::uint32_t pointee_id = pointer[3];
  const auto& pointee = type_of(m, pointee_id);
  const std::uint32_t op = pointee[0] & 0xFFFFu;
  if (op == kOpTypeSampledImage) {
    const auto& image = type_of(m, pointee[2]);
    if ((image[0] & 0xFFFFu) == kOpTypeImage && image[3] == kDimBuffer && image[7] == kSampledWithSampler) {
      out.type = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
      out.component = component_of(m, image[2]);
    }
  } else if (op == kOpTypeImage && pointee[3] == kDimBuffer && pointee[7] == kSampledStorage) {
    out.type = VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    out.component = component_of(m, pointee[2]);
    out.image_format = pointee[8];
  } else if (op == kOpTypeStruct &&
             (v.storage == kStorageBuffer || (v.storage == kStorageUniform && m.buffer_blocks.count(pointee_id)))) {
    out.type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  }
  if (out.name.empty() && m.names.count(pointee_id)) out.name = m.names.at(pointee_id);
}

Component component_of(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32G32B32A32_UINT: return Component::kUint;
    case VK_FORMAT_R32_SINT:
    case VK_FORMAT_R32G32B32A32_SINT: return Component::kInt;
    case VK_FORMAT_UNDEFINED:  // the frames: a UNORM format, read as float
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_SFLOAT: return Component::kFloat;
    default: return Component::kNone;
  }
}

std::uint32_t image_format_of(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: return kImageRgba32f;
    case VK_FORMAT_R32_SFLOAT: return kImageR32f;
    case VK_FORMAT_R32G32B32A32_UINT: return kImageRgba32ui;
    case VK_FORMAT_R32_UINT: return kImageR32ui;
    default: return 0;
  }
}

const char* type_name(VkDescriptorType type) {
  switch (type) {
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER: return "uniform texel buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER: return "storage texel buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER: return "storage buffer";
    default: return "unrecognised descriptor";
  }
}

}  // namespace

std::vector<DeclaredBinding> declared_bindings(std::span<const std::uint32_t> spirv) {
  const Module m = parse(spirv);
  std::vector<DeclaredBinding> out;
  for (const Module::Variable& v : m.variables) {
    if (!m.bindings.count(v.id)) continue;
    DeclaredBinding d;
    d.binding = m.bindings.at(v.id);
    d.set = m.sets.count(v.id) ? m.sets.at(v.id) : 0;
    if (m.names.count(v.id)) d.name = m.names.at(v.id);
    describe(m, v, d);
    out.push_back(d);
  }
  return out;
}

std::vector<std::string> mismatches(const std::vector<DeclaredBinding>& declared,
                                    std::span<const shaders::BindingSpec> table, const std::string& shader) {
  std::vector<std::string> out;
  for (const DeclaredBinding& d : declared) {
    const std::string where = shader + " binding " + std::to_string(d.binding) + " ('" + d.name + "')";
    if (d.set != 0) out.push_back(where + " is in set " + std::to_string(d.set) + ", not 0");
    const shaders::BindingSpec* spec = nullptr;
    for (const shaders::BindingSpec& s : table) {
      if (s.binding == d.binding) spec = &s;
    }
    if (!spec) {
      out.push_back(where + " is not in the binding table");
      continue;
    }
    if (d.name != spec->name) out.push_back(where + " is named '" + std::string(spec->name) + "' in the table");
    if (d.type != spec->type) {
      out.push_back(where + " is a " + type_name(d.type) + " in the shader but a " + type_name(spec->type) +
                    " in the table");
      continue;
    }
    if (d.type != VK_DESCRIPTOR_TYPE_STORAGE_BUFFER && d.component != component_of(spec->format)) {
      out.push_back(where + ": the shader reads other components (float/uint/int) than the table's format " +
                    std::to_string(spec->format) + " holds");
    }
    if (d.type == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER && d.image_format != image_format_of(spec->format)) {
      out.push_back(where + ": SPIR-V image format " + std::to_string(d.image_format) +
                    " is not the table's format " + std::to_string(spec->format));
    }
  }
  return out;
}

}  // namespace face::testing
