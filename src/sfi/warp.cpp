#include "sfi/warp.h"

#include <cmath>
#include <stdexcept>

namespace face {
namespace {

// Calls sample(i, value) for each valid pixel and invalid(i) for the others.
template <typename Valid, typename Invalid>
int for_each_sample(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
                    Valid&& sample, Invalid&& invalid) {
  check_warp_maps(layout, maps);
  const float max_u = static_cast<float>(frame.width - 1), max_v = static_cast<float>(frame.height - 1);
  int valid_count = 0;
  for (int p = 0; p < static_cast<int>(layout.patches.size()); ++p) {
    const SfiPatch& patch = layout.patches[p];
    const float* a = &maps.table[p * kPatchMapFloats];
    if (a[3] == 0.0f) {
      for (int i = patch.begin; i < patch.end; ++i) invalid(i);
      continue;
    }
    for (int i = patch.begin; i < patch.end; ++i) {
      const float c = layout.col[i], r = layout.row[i];
      const float u = a[0] * c + a[1] * r + a[2];
      const float v = a[4] * c + a[5] * r + a[6];
      if (!(u >= 0.0f && v >= 0.0f && u <= max_u && v <= max_v)) {  // NaN-safe
        invalid(i);
        continue;
      }
      // Clamp the base so that a sample exactly on the last row/column still
      // has a 2×2 footprint inside the frame (its far weights are then 0).
      const int u0 = std::min(static_cast<int>(u), frame.width - 2);
      const int v0 = std::min(static_cast<int>(v), frame.height - 2);
      const float fu = u - static_cast<float>(u0), fv = v - static_cast<float>(v0);
      const std::uint8_t* p0 = frame.data + v0 * frame.stride + u0;
      const std::uint8_t* p1 = p0 + frame.stride;
      const float top = static_cast<float>(p0[0]) + fu * static_cast<float>(p0[1] - p0[0]);
      const float bottom = static_cast<float>(p1[0]) + fu * static_cast<float>(p1[1] - p1[0]);
      sample(i, (top + fv * (bottom - top)) * kWarpGreyScale);
      ++valid_count;
    }
  }
  return valid_count;
}

}  // namespace

void check_warp_maps(const SfiLayout& layout, const PatchMaps& maps) {
  if (maps.patch_count() != static_cast<int>(layout.patches.size()))
    throw std::invalid_argument("patch maps were computed for another SFI layout");
}

void check_warp_frame(const GreyView& frame) {
  if (!frame.data || frame.width < 2 || frame.height < 2 || frame.stride < frame.width)
    throw std::invalid_argument("the frame is empty or smaller than 2×2 pixels");
}

void check_warp_buffer(std::size_t got, const SfiLayout& layout, const char* what) {
  if (got != static_cast<std::size_t>(layout.pixel_count()))
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(got) + " entries; " +
                                layout.name + " has " + std::to_string(layout.pixel_count()) + " pixels");
}

int warp_sfi(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
             std::span<float> x, std::span<std::uint8_t> valid) {
  check_warp_frame(frame);
  check_warp_buffer(x.size(), layout, "the SFI buffer");
  check_warp_buffer(valid.size(), layout, "the mask buffer");
  return for_each_sample(
      layout, maps, frame, [&](int i, float value) { x[i] = value; valid[i] = 1; },
      [&](int i) { x[i] = 0.0f; valid[i] = 0; });
}

int warp_residual(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
                  std::span<const float> x_ref, std::span<float> x, std::span<float> r) {
  check_warp_frame(frame);
  check_warp_buffer(x_ref.size(), layout, "the reference SFI");
  check_warp_buffer(x.size(), layout, "the SFI buffer");
  check_warp_buffer(r.size(), layout, "the residual buffer");
  return for_each_sample(
      layout, maps, frame, [&](int i, float value) { x[i] = value; r[i] = value - x_ref[i]; },
      [&](int i) { x[i] = 0.0f; r[i] = 0.0f; });
}

}  // namespace face
