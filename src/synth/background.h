#pragma once
// A textured, non-uniform backdrop (a wall with shelves and pictures) so the
// face sits on structured clutter rather than a flat colour, as in real video.

#include <opencv2/core.hpp>

#include <cstdint>

namespace face::synth {

// CV_8UC3; deterministic for a seed.
cv::Mat procedural_background(cv::Size size, std::uint32_t seed);

}  // namespace face::synth
