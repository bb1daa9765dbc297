#include "sfi/sfi_regions.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace face {

int sfi_cell(const SfiLayout& layout, int pixel) {
  if (layout.width <= 0 || layout.height <= 0)
    throw std::invalid_argument("sfi_cell: " + layout.name + " has no size");
  const int col = static_cast<int>(layout.col.at(static_cast<std::size_t>(pixel)));
  const int row = static_cast<int>(layout.row.at(static_cast<std::size_t>(pixel)));
  const int cx = std::clamp(col * kSfiCellColumns / layout.width, 0, kSfiCellColumns - 1);
  const int cy = std::clamp(row * kSfiCellRows / layout.height, 0, kSfiCellRows - 1);
  return cx + kSfiCellColumns * cy;
}

std::vector<std::uint8_t> sfi_cells(const SfiLayout& layout) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(layout.pixel_count()));
  for (int i = 0; i < layout.pixel_count(); ++i) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(sfi_cell(layout, i));
  return out;
}

}  // namespace face
