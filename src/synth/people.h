#pragma once
// The people of a several-face sequence: each face's seed (its texture and
// its own motion) and its shape units, all from the sequence's seed.

#include "model/candide_model.h"

#include <cstdint>
#include <vector>

namespace face::synth {

// Face 0 keeps the sequence's seed; the others get well-mixed derivatives of it.
std::uint32_t face_seed(std::uint32_t sequence_seed, int face);

// One value per shape unit of `model`, each moving the vertices it acts on by
// an rms of up to kShapeSpread face widths (uniform in ±that): a plausible
// person, different from Candide's mean face by about what --init auto's
// shape prior expects (track/landmark_sequence_fit.h, 0.03).
inline constexpr float kShapeSpread = 0.04f;
std::vector<float> random_shape_units(const CandideModel& model, std::uint32_t seed);

}  // namespace face::synth
