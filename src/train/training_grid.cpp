#include "train/training_grid.h"

#include <random>
#include <stdexcept>

namespace face {
namespace {

float full_range(int param, const State& b0, float face_width, const PerturbationScale& scale) {
  if (param < 3) return scale.rotation_deg;
  if (param < 5) return scale.translation_face_widths * face_width;
  if (param == kTz) return scale.translation_face_widths * b0[kTz];
  return scale.animation[param - kPoseSize];
}

}  // namespace

std::vector<State> training_perturbations(std::span<const int> params, int count, const State& b0,
                                          float face_width, const PerturbationScale& scale, unsigned seed) {
  constexpr int kLevels = static_cast<int>(std::size(kGridLevels));
  if (params.empty() || count < 1 + 2 * kLevels * static_cast<int>(params.size()))
    throw std::invalid_argument("training needs at least " + std::to_string(1 + 2 * kLevels * params.size()) +
                                " states for " + std::to_string(params.size()) + " parameters");
  auto valid_delta = [&](State delta) { return State(clamp_animation(b0 + delta) - b0); };
  std::vector<State> out{State::Zero()};
  for (int p : params) {
    for (float level : kGridLevels) {
      for (float sign : {-1.0f, 1.0f}) {
        State d = State::Zero();
        d[p] = sign * level * full_range(p, b0, face_width, scale);
        out.push_back(valid_delta(d));
      }
    }
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick_level(0, kLevels - 1), pick_sign(0, 1);
  while (static_cast<int>(out.size()) < count) {
    State d = State::Zero();
    for (int p : params) {
      // Combined states stay in the inner part of the grid: far levels on every
      // axis at once are not a plausible one-frame motion.
      const float level = kGridLevels[pick_level(rng) * 3 / 4];
      d[p] = (pick_sign(rng) ? 1.0f : -1.0f) * level * full_range(p, b0, face_width, scale);
    }
    out.push_back(valid_delta(d));
  }
  return out;
}

}  // namespace face
