#pragma once
// The built-in face texture, so that cca-synth works with no input at all:
// skin with fine grain and baked shading (image gradient everywhere on the
// face, which the tracker learns from), eyebrows, eyes with sclera, iris and
// pupil on Candide's pupil squares, nostrils, lips, hair at the top.

#include "model/candide_model.h"
#include "synth/texture_space.h"

#include <opencv2/core.hpp>

#include <cstdint>

namespace face::synth {

// Colours of one synthetic person, BGR 0..255, drawn from the seed.
struct FaceLook {
  cv::Vec3f skin, lip, iris, brow, hair;
  static FaceLook from_seed(std::uint32_t seed);
};

// Colour of the inside of the mouth (BGR), drawn by the scene where the lips
// part; the texture uses it too where the lips leave slits, so that lookups at
// the lips' edges see the same colours in the texture and in the frame.
inline const cv::Scalar kMouthInterior(40, 32, 72);

// CV_8UC3 texture in `space` (see texture_space.h); deterministic for a seed.
cv::Mat procedural_face_texture(const CandideModel& model, const TextureSpace& space, std::uint32_t seed);

}  // namespace face::synth
