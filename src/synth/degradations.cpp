#include "synth/degradations.h"

#include "synth/noise.h"
#include "synth/smooth_signal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace face::synth {

void DegradationOptions::Check() const {
  if (!(noise_sigma >= 0.0f && noise_sigma <= 100.0f)) throw std::invalid_argument("--noise must be in [0, 100]");
  if (!(gain_drift >= 0.0f && gain_drift < 1.0f)) throw std::invalid_argument("--gain-drift must be in [0, 1)");
  if (!(occlusion_start >= 0.0f && occlusion_start < occlusion_end && occlusion_end <= 1.0f))
    throw std::invalid_argument("the occlusion range must satisfy 0 <= start < end <= 1");
  if (!(occlusion_size > 0.0f && occlusion_size <= 2.0f))
    throw std::invalid_argument("--occlusion-size must be in (0, 2] face widths");
  lighting.Check();
}

Degrader::Degrader(const DegradationOptions& options, int frames, double fps, std::uint32_t seed,
                   double shadow_edge_x, double shadow_soft_px)
    : options_(options),
      frames_(frames),
      fps_(fps),
      seed_(seed),
      lighting_(options.lighting, frames, fps, seed, shadow_edge_x, shadow_soft_px) {
  options_.Check();
  Uniform uniform(seed ^ 0x9a1dU);
  // Exposure and lighting drift over several seconds.
  const SmoothSignal drift(uniform, 4.0);
  gain_.resize(frames);
  for (int f = 0; f < frames; ++f) gain_[f] = 1.0 + options_.gain_drift * drift(f / fps);
  occluder_height_ = static_cast<float>(uniform(0.35, 0.75));
  // The occluder's own texture (a hand-like or card-like object), made once.
  cv::RNG rng(0x0cc1ULL + seed);
  const cv::Vec3f colour(static_cast<float>(rng.uniform(40, 200)), static_cast<float>(rng.uniform(60, 200)),
                         static_cast<float>(rng.uniform(80, 230)));
  const cv::Mat grain = fractal_noise(cv::Size(256, 256), 24.0f, 4, rng);
  occluder_texture_.create(256, 256, CV_8UC3);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const float shade = 1.0f + 0.2f * grain.at<float>(y, x);
      for (int c = 0; c < 3; ++c)
        occluder_texture_.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(colour[c] * shade);
    }
}

cv::Mat Degrader::occlude(int f, cv::Mat& bgr, const std::vector<Eigen::Vector2f>& target) {
  const double first = static_cast<double>(options_.occlusion_start) * frames_;
  const double last = static_cast<double>(options_.occlusion_end) * frames_;
  if (!options_.occlusion || f < first || f > last || target.empty()) return {};
  Eigen::Vector2f lo = target[0], hi = lo;
  for (const auto& v : target) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // It crosses the face's box from left to right, entering and leaving just outside it.
  const float width = options_.occlusion_size * (hi.x() - lo.x()), height = 1.3f * width;
  const float progress = static_cast<float>((f - first) / std::max(1.0, last - first));
  const cv::Point2f centre(lo.x() - 0.5f * width + progress * (hi.x() - lo.x() + width),
                           lo.y() + occluder_height_ * (hi.y() - lo.y()));
  cv::Mat shape(bgr.size(), CV_8U, cv::Scalar(0));
  cv::ellipse(shape, cv::RotatedRect(centre, cv::Size2f(width, height), 15.0f), cv::Scalar(255), cv::FILLED);
  // The texture moves with the occluder.
  const double scale = std::max(width, height) / static_cast<double>(occluder_texture_.cols);
  const cv::Matx23d texture_to_frame(scale, 0, centre.x - scale * 0.5 * occluder_texture_.cols, 0, scale,
                                     centre.y - scale * 0.5 * occluder_texture_.rows);
  cv::Mat texture;
  cv::warpAffine(occluder_texture_, texture, texture_to_frame, bgr.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  texture.copyTo(bgr, shape);
  return shape;
}

float hidden_fraction(const cv::Mat& occluder, const cv::Mat& face_mask) {
  if (occluder.empty() || face_mask.empty()) return 0.0f;
  const int face_pixels = cv::countNonZero(face_mask);
  return face_pixels > 0 ? static_cast<float>(cv::countNonZero(occluder & face_mask)) / static_cast<float>(face_pixels)
                         : 0.0f;
}

cv::Mat Degrader::apply(int f, cv::Mat& bgr, const std::vector<Eigen::Vector2f>& occluder_target,
                        const std::vector<Eigen::Vector2f>& lit_vertices) {
  cv::Mat occluder = occlude(f, bgr, occluder_target);
  const double gain = gain_.at(f);
  if (gain != 1.0) bgr.convertTo(bgr, CV_8UC3, gain);
  lighting_.apply(f, bgr, lit_vertices);
  if (options_.noise_sigma > 0.0f) {
    // One noise value per pixel for all three channels: grey-level noise.
    cv::RNG rng(0x0015eULL * (seed_ + 1) + static_cast<std::uint64_t>(f));
    cv::Mat noise(bgr.size(), CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
    for (int y = 0; y < bgr.rows; ++y) {
      auto* p = bgr.ptr<cv::Vec3b>(y);
      const auto* n = noise.ptr<float>(y);
      for (int x = 0; x < bgr.cols; ++x)
        for (int c = 0; c < 3; ++c) p[x][c] = cv::saturate_cast<uchar>(static_cast<float>(p[x][c]) + n[x]);
    }
  }
  return occluder;
}

}  // namespace face::synth
