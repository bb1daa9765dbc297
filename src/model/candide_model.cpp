#include "model/candide_model.h"

#include <stdexcept>

namespace face {
namespace {

void apply_unit(const DeformationUnit& unit, float value, std::vector<Vec3>& vertices) {
  if (value == 0.0f) return;
  for (size_t i = 0; i < unit.vertex.size(); ++i) vertices[unit.vertex[i]] += value * unit.delta[i];
}

}  // namespace

std::vector<Vec3> CandideModel::deformed(std::span<const float> shape,
                                         std::span<const int> animation_unit_index,
                                         std::span<const float> animation_value) const {
  if (shape.size() > shape_units.size())
    throw std::invalid_argument("more shape values (" + std::to_string(shape.size()) +
                                ") than the model has shape units (" +
                                std::to_string(shape_units.size()) + ")");
  if (animation_unit_index.size() != animation_value.size())
    throw std::invalid_argument("animation unit indices and values differ in length");
  std::vector<Vec3> out = vertices;
  for (size_t k = 0; k < shape.size(); ++k) apply_unit(shape_units[k], shape[k], out);
  for (size_t k = 0; k < animation_unit_index.size(); ++k) {
    const int unit = animation_unit_index[k];
    if (unit < 0 || unit >= static_cast<int>(animation_units.size()))
      throw std::invalid_argument("animation unit index " + std::to_string(unit) + " out of range");
    apply_unit(animation_units[unit], animation_value[k], out);
  }
  return out;
}

}  // namespace face
