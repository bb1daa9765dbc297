#include "synth/noise.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace face::synth {

cv::Mat value_noise(cv::Size size, float cell_px, cv::RNG& rng) {
  cell_px = std::max(cell_px, 1.0f);
  const int grid_w = static_cast<int>(std::ceil(static_cast<float>(size.width) / cell_px)) + 3;
  const int grid_h = static_cast<int>(std::ceil(static_cast<float>(size.height) / cell_px)) + 3;
  cv::Mat grid(grid_h, grid_w, CV_32F);
  rng.fill(grid, cv::RNG::NORMAL, 0.0, 1.0);
  if (cell_px <= 1.0f) return grid(cv::Rect(0, 0, size.width, size.height)).clone();
  cv::Mat fine;
  cv::resize(grid, fine, cv::Size(), cell_px, cell_px, cv::INTER_CUBIC);
  // Skip the first cell, where the bicubic kernel sees the grid's edge.
  const int offset = static_cast<int>(cell_px);
  return fine(cv::Rect(offset, offset, size.width, size.height)).clone();
}

cv::Mat fractal_noise(cv::Size size, float largest_cell_px, int octaves, cv::RNG& rng, float persistence) {
  cv::Mat sum(size, CV_32F, cv::Scalar(0));
  float amplitude = 1.0f, cell = largest_cell_px;
  for (int o = 0; o < octaves; ++o, amplitude *= persistence, cell *= 0.5f)
    cv::scaleAdd(value_noise(size, cell, rng), amplitude, sum, sum);
  cv::Scalar mean, stddev;
  cv::meanStdDev(sum, mean, stddev);
  sum -= mean[0];
  if (stddev[0] > 0.0) sum /= stddev[0];
  return sum;
}

}  // namespace face::synth
