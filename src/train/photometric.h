#pragma once
// Brightness changes in SFI space (options: train/photometric_options.h).
// Every SFI pixel shows one point of the neutral standard Candide face; its
// model x and y over the face's half width and half height (u, v in about
// [−1, 1]) place the gradients and bands of PhotometricBasis, the same way in
// the frontal view and the side views of SFI_1.

#include "cca/low_rank_rows.h"
#include "model/candide_model.h"
#include "sfi/patch_maps.h"
#include "sfi/sfi_layout.h"
#include "sfi/warp.h"
#include "train/photometric_options.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace face {

// The basis used on `sfi` when `basis` is asked for (photometric_options.h).
PhotometricBasis basis_for(PhotometricBasis basis, SfiKind sfi);

struct SfiPhotometry {
  std::vector<float> u, v;  // per SFI pixel, SFI-vector order
  static SfiPhotometry build(const SfiLayout& layout, const CandideModel& model);
};

// r ← r − B·β with β the least-squares fit of r by the basis images B over
// the pixels where valid[i] (B is built from x_ref and `photometry`); r stays
// 0 at the other pixels. No-op for kNone; a basis image that is all 0 over
// the valid pixels is skipped (a small ridge keeps the fit defined).
void project_out_brightness(PhotometricBasis basis, const SfiPhotometry& photometry, std::span<const float> x_ref,
                            std::span<const std::uint8_t> valid, std::span<float> r);

// The training residual of one perturbed state with `basis` projected out:
// x = W(maps, frame), r = x − x_ref where valid (else 0), then
// project_out_brightness. `x` and `valid` are scratch of the SFI's size.
void projected_warp_residual(PhotometricBasis basis, const SfiPhotometry& photometry, const SfiLayout& layout,
                             const PatchMaps& maps, const GreyView& frame, std::span<const float> x_ref,
                             std::span<float> x, std::span<std::uint8_t> valid, std::span<float> r);

// `count` zero-target training rows, L(x_ref) − x_ref for random brightness
// changes L of options.augment_basis within the augment_* ranges, at the
// pixels where x_ref was sampled (x_ref ≠ 0: the warp leaves the others 0, and
// a black pixel has no gain to change either); then projected as
// options.normalize says, like every other training row. Deterministic for
// the seed. Computed pixel by pixel: the reference for the factors below.
Eigen::MatrixXf brightness_training_rows(const PhotometricOptions& options, const SfiPhotometry& photometry,
                                         std::span<const float> x_ref, int count, unsigned seed);
// The same rows as coefficients · basis (cca/low_rank_rows.h): a change is a
// gain and an offset (per band for kRegions) and, for kGradient, two slopes,
// so 2 to 6 images span all `count` rows; `outputs` zero targets per row.
cca::LowRankRows brightness_training_factors(const PhotometricOptions& options, const SfiPhotometry& photometry,
                                             std::span<const float> x_ref, int count, unsigned seed,
                                             int outputs);

// What training does per stage with these options (the hook in
// train/trained_face.cpp). Safe to call from several threads at once.
class BrightnessTraining {
 public:
  // The options' bases as basis_for(…, sfi) says.
  BrightnessTraining(const PhotometricOptions& options, SfiKind sfi, const SfiLayout& layout, const CandideModel& model);

  // warp_residual(layout, maps, frame, x_ref, x, r), then options.normalize projected out of r.
  void residual(const PatchMaps& maps, const GreyView& frame, std::span<const float> x_ref, std::span<float> x,
                std::span<float> r) const;
  // The zero-target rows training adds per stage: options.augment_states.
  int rows() const;
  // Those rows, factored (brightness_training_factors), with `outputs` zero
  // targets each; no rows when rows() is 0.
  cca::LowRankRows factored_rows(std::span<const float> x_ref, unsigned seed, int outputs) const;

 private:
  PhotometricOptions options_;
  const SfiLayout* layout_;
  SfiPhotometry photometry_;
};

}  // namespace face
