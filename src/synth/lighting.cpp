#include "synth/lighting.h"

#include "synth/smooth_signal.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace face::synth {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void LightingOptions::Check() const {
  require(gain_swing >= 0.0f && gain_swing < 1.0f, "--gain-swing must be in [0, 1)");
  require(side_light >= 0.0f && side_light < 1.0f, "--side-light must be in [0, 1)");
  require(flicker >= 0.0f && flicker < 1.0f, "--flicker must be in [0, 1)");
  require(shadow_depth >= 0.0f && shadow_depth < 1.0f, "--shadow must be in [0, 1)");
  require(gain_swing_period_s > 0.0f && side_light_period_s > 0.0f, "lighting periods must be positive");
  require(shadow_fade_s >= 0.0f, "--shadow-fade must not be negative");
  // The product of the gains must stay positive: (1 − swing)(1 − flicker)(1 − side)(1 − shadow) > 0 holds.
}

Lighting::Lighting(const LightingOptions& options, int frames, double fps, std::uint32_t seed, double shadow_edge_x,
                   double shadow_soft_px)
    : options_(options), fps_(fps), shadow_edge_x_(shadow_edge_x), shadow_soft_px_(shadow_soft_px) {
  options_.Check();
  if (!(fps > 0.0) || frames < 0) throw std::invalid_argument("lighting needs a positive frame rate");
  if (!(shadow_soft_px > 0.0)) throw std::invalid_argument("the shadow's soft edge must be wider than 0 pixels");
  Uniform uniform(seed ^ 0x11a7U);
  flicker_.resize(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) flicker_[f] = f == 0 ? 0.0 : uniform(-1.0, 1.0);
}

double Lighting::gain(int f) const {
  const double t = f / fps_;
  const double swing = 1.0 + options_.gain_swing * std::sin(2.0 * std::numbers::pi * t / options_.gain_swing_period_s);
  return swing * (1.0 + options_.flicker * flicker_.at(static_cast<size_t>(f)));
}

double Lighting::side_slope(int f) const {
  return options_.side_light * std::sin(2.0 * std::numbers::pi * (f / fps_) / options_.side_light_period_s);
}

double Lighting::shadow_depth(int f) const {
  if (options_.shadow_fade_s <= 0.0f) return options_.shadow_depth;
  return options_.shadow_depth * std::min(1.0, (f / fps_) / options_.shadow_fade_s);
}

double Lighting::factor(int f, double x, double face_left, double face_right) const {
  const double half = std::max(0.5 * (face_right - face_left), 1.0);
  const double u = std::clamp((x - 0.5 * (face_left + face_right)) / half, -1.0, 1.0);
  // 1 left of the edge, 0 right of it, smooth in between.
  const double w = std::clamp((shadow_edge_x_ + 0.5 * shadow_soft_px_ - x) / shadow_soft_px_, 0.0, 1.0);
  const double s = w * w * (3.0 - 2.0 * w);
  return gain(f) * (1.0 + side_slope(f) * u) * (1.0 - shadow_depth(f) * s);
}

void Lighting::apply(int f, cv::Mat& bgr, const std::vector<Eigen::Vector2f>& vertices_in_image) const {
  if (!options_.any()) return;
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("lighting applies to 8-bit BGR frames");
  float lo = 0.0f, hi = static_cast<float>(bgr.cols - 1);
  if (!vertices_in_image.empty()) {
    lo = hi = vertices_in_image[0].x();
    for (const auto& v : vertices_in_image) {
      lo = std::min(lo, v.x());
      hi = std::max(hi, v.x());
    }
  }
  std::vector<float> column(static_cast<size_t>(bgr.cols));
  for (int x = 0; x < bgr.cols; ++x) column[x] = static_cast<float>(factor(f, x, lo, hi));
  for (int y = 0; y < bgr.rows; ++y) {
    auto* p = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x)
      for (int c = 0; c < 3; ++c) p[x][c] = cv::saturate_cast<uchar>(static_cast<float>(p[x][c]) * column[x]);
  }
}

}  // namespace face::synth
