#pragma once
// The warp W(g(b), Y) on the CPU: every SFI pixel is mapped through its patch's
// affine map into the frame and sampled bilinearly (pixel centres at integer
// coordinates). A pixel is invalid when its patch is not visible or its 2×2
// bilinear footprint leaves the frame; invalid pixels never enter training or
// tracking (their residual is 0). Grey levels are scaled to [0, 1].
//
// This is both the CPU backend and the reference the GPU shaders are tested
// against.

#include "sfi/patch_maps.h"
#include "sfi/sfi_layout.h"

#include <cstddef>
#include <cstdint>
#include <span>

namespace face {

// Grey level g of the frame becomes g · kWarpGreyScale in the SFI.
inline constexpr float kWarpGreyScale = 1.0f / 255.0f;

// A read-only view of an 8-bit grey frame.
struct GreyView {
  const std::uint8_t* data = nullptr;
  int width = 0, height = 0;
  std::ptrdiff_t stride = 0;  // bytes between rows
};

// x[i] = sample for pixel i, valid[i] = 1 or 0 (x[i] = 0 where invalid).
// Returns the number of valid pixels.
int warp_sfi(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
             std::span<float> x, std::span<std::uint8_t> valid);

// Fused warp and residual: r[i] = x[i] − x_ref[i] where valid, else 0; x[i] is
// the sample (0 where invalid) for the reference update. Returns valid count.
int warp_residual(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
                  std::span<const float> x_ref, std::span<float> x, std::span<float> r);

// The argument checks every warp implementation (this scalar one and the SIMD
// ones of sfi/warp_avx2.h) makes, so that all reject the same inputs; each
// throws std::invalid_argument saying what is wrong.
void check_warp_frame(const GreyView& frame);  // at least 2×2, stride ≥ width
void check_warp_maps(const SfiLayout& layout, const PatchMaps& maps);
void check_warp_buffer(std::size_t entries, const SfiLayout& layout, const char* what);

}  // namespace face
