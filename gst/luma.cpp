#include "luma.h"

#include <algorithm>
#include <cmath>

namespace ccagst {

LumaReader::LumaReader(bool video_range) : expand_(video_range) {
  for (int y = 0; y < 256; ++y)
    full_range_[static_cast<size_t>(y)] =
        static_cast<std::uint8_t>(std::clamp(std::lround((y - 16) * 255.0 / 219.0), 0L, 255L));
}

cca_tracker::GreyImage LumaReader::read(const std::uint8_t* plane, int width, int height, std::ptrdiff_t stride) {
  if (!expand_) return {plane, width, height, stride};
  expanded_.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int r = 0; r < height; ++r) {
    const std::uint8_t* in = plane + stride * r;
    std::uint8_t* out = expanded_.data() + static_cast<std::ptrdiff_t>(width) * r;
    for (int c = 0; c < width; ++c) out[c] = full_range_[in[c]];
  }
  return {expanded_.data(), width, height, width};
}

}  // namespace ccagst
