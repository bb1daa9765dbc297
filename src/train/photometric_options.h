#pragma once
// How the tracker copes with brightness changes (train/photometric.h): the
// residual x − x_ref reads a change of light as motion unless G is trained to
// ignore it, or the change is taken out of the residual before r·G.

#include <string_view>

namespace face {

// Brightness changes, as a basis of per-pixel images fitted to the residual
// over the valid pixels and removed from it (a least-squares projection):
//   kGainOffset: 1, x_ref                   — global gain and offset;
//   kGradient:   1, u, v, x_ref, u·x_ref, v·x_ref — plus linear gradients across the
//                face (u, v: the pixel's neutral-model x, y over the face's half width, height);
//   kSideGradient: 1, u, x_ref, u·x_ref — the side-to-side gradient alone;
//   kRegions:    1, x_ref on each of three vertical bands of the face (u < −⅓, |u| ≤ ⅓, u > ⅓).
// The eye and mouth SFIs (SFI_2, SFI_3) cover small parts of the face where
// a gradient from top to bottom, or a band, looks like an expression (lids,
// brows and jaw move texture up and down): they get kSideGradient when
// kGradient is asked for, kGainOffset for kRegions (basis_for). Light from
// one side still crosses them: without it a side light sweeping ±40% across
// the photo face read as a jaw drop of up to 1 (docs/TRACKING.md, "The
// changing-light target with today's defaults").
enum class PhotometricBasis { kNone, kGainOffset, kGradient, kSideGradient, kRegions };

// "none", "gain", "gradient", "side-gradient", "regions"; throws std::invalid_argument otherwise.
PhotometricBasis parse_photometric_basis(std::string_view name);
std::string_view photometric_basis_name(PhotometricBasis basis);

struct PhotometricOptions {
  // Training rows that are brightness changes of the first frame's SFI with a
  // zero target (L(x_ref) − x_ref for random L of `augment_basis`), per stage:
  // G learns to ignore them, as invariance training makes it ignore the other
  // parameter groups. Needs no change in the tracking kernels. 0: none. With
  // 200 every lighting change but a cast shadow tracks within 1% of the face
  // width (a gain swing 3.6% → 0.6%), photo faces at constant light as well
  // as without, the procedural face a little worse (0.46% → 0.59%). The
  // default since damped steps keep the backends' tracks together with them
  // (docs/TRACKING.md, "Brightness rows by default").
  int augment_states = 200;
  PhotometricBasis augment_basis = PhotometricBasis::kGradient;
  float augment_gain = 0.3f;      // largest relative gain change (±30%)
  float augment_offset = 0.1f;    // largest offset, grey levels in [0, 1] SFI units
  float augment_gradient = 0.4f;  // largest gain change at the face's edges from a gradient (±40%)
  // Projected out of every residual, in training and in tracking (the CPU
  // prototype backend, track/photometric_backend.h; other backends refuse it).
  PhotometricBasis normalize = PhotometricBasis::kNone;

  void Check() const;  // throws std::invalid_argument naming the offending field
};

}  // namespace face
