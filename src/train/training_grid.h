#pragma once
// Training states around b0 (paper section 4, Figure 2): a symmetric,
// non-regular grid, dense near zero and coarse far out. Each parameter of a
// group is swept alone over every grid level, and the remaining states combine
// all parameters of the group at grid levels drawn at random (the paper does
// not use all combinations either). Deterministic for a given seed.

#include "model/face_state.h"
#include "train/state_limits.h"

#include <span>
#include <vector>

namespace face {

// Fractions of the full range, dense near zero.
inline constexpr float kGridLevels[] = {0.02f, 0.05f, 0.1f, 0.18f, 0.3f, 0.45f, 0.65f, 0.85f, 1.0f};

// Δb for `count` states perturbing only the state entries in `params`; the
// first is Δb = 0. Animation entries are clamped so b0 + Δb stays valid.
std::vector<State> training_perturbations(std::span<const int> params, int count, const State& b0,
                                          float face_width, const PerturbationScale& scale, unsigned seed);

}  // namespace face
