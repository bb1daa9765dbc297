#pragma once
// A TrainedFace for shader tests without the cost of training: the stages
// of a variant with random G (and random, non-zero input and output means,
// so the bias path is exercised), and x_ref sampled from a frame by the CPU
// warp. Deterministic for the seed.

#include "sfi/sfi_sampler.h"
#include "train/trained_face.h"

#include <cstdint>

namespace face::testing {

TrainedFace synthetic_face(int variant, const SfiLayouts& layouts, const FaceGeometry& geometry, const Camera& camera,
                           const State& b0, const cv::Mat& first_grey, std::uint32_t seed);

}  // namespace face::testing
