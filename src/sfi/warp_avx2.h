#pragma once
// AVX2 + FMA versions of the CPU warp of sfi/warp.h, for x86-64 CPUs that
// have them (chosen at run time: avx2_warp_available()). The scalar warp stays
// the reference: warp_sfi_avx2 gives the same valid set and the same values
// bit for bit (same operations in the same order, no contraction into FMA),
// and the fused r·G differs from Eigen's product only by summation order.
//
// Eight SFI pixels are processed at once. A group of eight may straddle
// patches: each patch covering part of it maps the group with its own affine
// map and its lanes are blended in, so there are no per-patch tails. The four
// bilinear taps are two 32-bit gathers (one per frame row), each reading the
// two bytes it needs plus two neighbours that stay inside the frame.

#include "sfi/warp.h"

#include <Eigen/Core>

#include <span>

namespace face {

// Up to this many columns of G in the fused kernel (one 8-wide accumulator
// each; variant 1's single stage has 15).
inline constexpr int kMaxFusedParams = 16;

// True when this build has the AVX2 kernels (x86-64 with GCC or Clang) and
// the CPU and OS run AVX2 and FMA.
bool avx2_warp_available();

// Same contract and results as warp_sfi. Throws std::logic_error when
// !avx2_warp_available(), std::invalid_argument on the inputs warp_sfi
// rejects and on frames of 2 GiB or more (32-bit gather offsets).
int warp_sfi_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
                  std::span<float> x, std::span<std::uint8_t> valid);

// Warp, residual and product with G in one pass, storing neither x nor r:
// r_times_g = r·G with r[i] = W[i] − x_ref[i] at valid pixels and 0 at the
// others, G being n × p (n = the layout's pixels, 1 ≤ p ≤ kMaxFusedParams).
// Add RegressionModel::bias() for predict(r). Returns the valid count.
int warp_residual_times_g_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
                               std::span<const float> x_ref, const Eigen::MatrixXf& G,
                               std::span<float> r_times_g);

// x_ref ← α·x_ref + (1 − α)·W at the valid pixels (eq. 11), in one pass,
// rounded as α·x_ref + (1 − α)·x in float. Returns the valid count.
int warp_blend_reference_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, float alpha,
                              std::span<float> x_ref);
// The same into `out` (every pixel written; x_ref kept), e.g. a candidate reference.
int warp_blend_reference_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, float alpha,
                              std::span<const float> x_ref, std::span<float> out);

}  // namespace face
