#include "sfi/sfi_regions.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace face {

int sfi_region(const SfiLayout& layout, int pixel) {
  if (layout.width <= 0 || layout.height <= 0)
    throw std::invalid_argument("sfi_region: " + layout.name + " has no size");
  const int col = static_cast<int>(layout.col.at(static_cast<std::size_t>(pixel)));
  const int row = static_cast<int>(layout.row.at(static_cast<std::size_t>(pixel)));
  const int cx = std::clamp(col * kSfiRegionColumns / layout.width, 0, kSfiRegionColumns - 1);
  const int cy = std::clamp(row * kSfiRegionRows / layout.height, 0, kSfiRegionRows - 1);
  return cx + kSfiRegionColumns * cy;
}

std::vector<std::uint8_t> sfi_regions(const SfiLayout& layout) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(layout.pixel_count()));
  for (int i = 0; i < layout.pixel_count(); ++i) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(sfi_region(layout, i));
  return out;
}

}  // namespace face
