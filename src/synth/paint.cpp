#include "synth/paint.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace face::synth {

cv::Point subpixel(const cv::Point2f& p) {
  constexpr float kScale = 1 << kPaintShift;
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

std::vector<cv::Point> subpixel(const std::vector<cv::Point2f>& points) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(subpixel(p));
  return out;
}

cv::Mat blank_mask(const cv::Mat& canvas) { return cv::Mat(canvas.size(), CV_32F, cv::Scalar(0)); }

void fill_polygon(cv::Mat& mask, const std::vector<cv::Point2f>& polygon, float value) {
  const std::vector<std::vector<cv::Point>> polygons{subpixel(polygon)};
  cv::fillPoly(mask, polygons, cv::Scalar(value), cv::LINE_AA, kPaintShift);
}

void stroke(cv::Mat& mask, const std::vector<cv::Point2f>& line, float thickness, float value, bool closed) {
  const std::vector<std::vector<cv::Point>> lines{subpixel(line)};
  cv::polylines(mask, lines, closed, cv::Scalar(value), std::max(1, static_cast<int>(std::lround(thickness))),
                cv::LINE_AA, kPaintShift);
}

namespace {
int subpixel_length(float px) { return static_cast<int>(std::lround(px * (1 << kPaintShift))); }
}  // namespace

void fill_circle(cv::Mat& mask, const cv::Point2f& centre, float radius, float value) {
  cv::circle(mask, subpixel(centre), subpixel_length(radius), cv::Scalar(value), cv::FILLED, cv::LINE_AA, kPaintShift);
}

void fill_ellipse(cv::Mat& mask, const cv::Point2f& centre, const cv::Size2f& half_axes, float angle_deg, float value) {
  cv::ellipse(mask, subpixel(centre), cv::Size(subpixel_length(half_axes.width), subpixel_length(half_axes.height)),
              angle_deg, 0, 360, cv::Scalar(value), cv::FILLED, cv::LINE_AA, kPaintShift);
}

void circle_outline(cv::Mat& mask, const cv::Point2f& centre, float radius, float thickness, float value) {
  cv::circle(mask, subpixel(centre), subpixel_length(radius), cv::Scalar(value),
             std::max(1, static_cast<int>(std::lround(thickness))), cv::LINE_AA, kPaintShift);
}

void blend(cv::Mat& canvas, const cv::Mat& mask, const cv::Vec3f& colour, float opacity, float soften_px) {
  cv::Mat alpha = mask;
  if (soften_px > 0.0f) cv::GaussianBlur(mask, alpha, cv::Size(), soften_px);
  for (int y = 0; y < canvas.rows; ++y) {
    auto* c = canvas.ptr<cv::Vec3f>(y);
    const auto* a = alpha.ptr<float>(y);
    for (int x = 0; x < canvas.cols; ++x) {
      const float w = std::clamp(opacity * a[x], 0.0f, 1.0f);
      if (w > 0.0f) c[x] = c[x] * (1.0f - w) + colour * w;
    }
  }
}

void modulate(cv::Mat& canvas, const cv::Mat& field, float strength) {
  for (int y = 0; y < canvas.rows; ++y) {
    auto* c = canvas.ptr<cv::Vec3f>(y);
    const auto* f = field.ptr<float>(y);
    for (int x = 0; x < canvas.cols; ++x) c[x] *= std::max(0.0f, 1.0f + strength * f[x]);
  }
}

void fill_unknown(cv::Mat& image, const cv::Mat& known, double sigma_px) {
  cv::Mat filled = image.clone();
  cv::Mat have = known.clone();
  for (double sigma : {sigma_px, 6.0 * sigma_px}) {
    cv::Mat sum, weight;
    cv::Mat weighted;
    std::vector<cv::Mat> channels;
    cv::split(image, channels);
    for (auto& c : channels) c = c.mul(known);
    cv::merge(channels, weighted);
    cv::GaussianBlur(weighted, sum, cv::Size(), sigma);
    cv::GaussianBlur(known, weight, cv::Size(), sigma);
    cv::split(sum, channels);
    for (auto& c : channels) c /= cv::max(weight, 1e-4);
    cv::merge(channels, sum);
    // Only where this pass has enough support and nothing filled the pixel yet.
    const cv::Mat take = (have < 0.5f) & (weight > 0.02f);
    sum.copyTo(filled, take);
    have.setTo(1.0f, take);
  }
  image = filled;
}

std::vector<cv::Point2f> bezier(const cv::Point2f& a, const cv::Point2f& c, const cv::Point2f& b, int segments) {
  std::vector<cv::Point2f> out;
  for (int i = 0; i <= segments; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(segments), s = 1.0f - t;
    out.push_back(s * s * a + 2.0f * s * t * c + t * t * b);
  }
  return out;
}

}  // namespace face::synth
