#pragma once
// Smooth random fields for textures: deterministic for a given cv::RNG state
// (OpenCV's own generator, so the same on every platform).

#include <opencv2/core.hpp>

namespace face::synth {

// Gaussian white noise on a grid of `cell_px` spacing, interpolated bicubically
// to `size`: CV_32F, zero mean, standard deviation about 1.
cv::Mat value_noise(cv::Size size, float cell_px, cv::RNG& rng);

// Sum of `octaves` value-noise layers, the cell halving and the amplitude
// falling by `persistence` each octave; rescaled to standard deviation 1.
cv::Mat fractal_noise(cv::Size size, float largest_cell_px, int octaves, cv::RNG& rng, float persistence = 0.6f);

}  // namespace face::synth
