#pragma once
// Small painting helpers for procedural textures: soft-edged shapes composited
// onto a CV_32FC3 canvas (BGR, 0..255).

#include <opencv2/core.hpp>

#include <vector>

namespace face::synth {

// Sub-pixel polygon/polyline coordinates for OpenCV's drawing calls.
inline constexpr int kPaintShift = 4;
cv::Point subpixel(const cv::Point2f& p);
std::vector<cv::Point> subpixel(const std::vector<cv::Point2f>& points);

// A CV_32F coverage mask (0..1) the size of `canvas`.
cv::Mat blank_mask(const cv::Mat& canvas);
// Antialiased filled polygon into a CV_32F mask.
void fill_polygon(cv::Mat& mask, const std::vector<cv::Point2f>& polygon, float value = 1.0f);
// Antialiased polyline (thickness in pixels) into a CV_32F mask.
void stroke(cv::Mat& mask, const std::vector<cv::Point2f>& line, float thickness, float value = 1.0f,
            bool closed = false);

// Antialiased filled circle / ellipse (half-axes, rotated by angle_deg) and
// circle outline into a CV_32F mask.
void fill_circle(cv::Mat& mask, const cv::Point2f& centre, float radius, float value = 1.0f);
void fill_ellipse(cv::Mat& mask, const cv::Point2f& centre, const cv::Size2f& half_axes, float angle_deg = 0.0f,
                  float value = 1.0f);
void circle_outline(cv::Mat& mask, const cv::Point2f& centre, float radius, float thickness, float value = 1.0f);

// canvas ← canvas·(1 − α) + colour·α with α = opacity · mask, the mask first
// blurred by a Gaussian of `soften_px` (0: hard edges).
void blend(cv::Mat& canvas, const cv::Mat& mask, const cv::Vec3f& colour, float opacity, float soften_px = 0.0f);
// canvas ← canvas · (1 + strength · field) where `field` is CV_32F.
void modulate(cv::Mat& canvas, const cv::Mat& field, float strength);

// Replaces the pixels where `known` (CV_32F, 1 known / 0 unknown) is 0 by a
// weighted average of known pixels nearby (normalised convolution, falling
// back to a wider one far from any), for float images of any channel count.
void fill_unknown(cv::Mat& image, const cv::Mat& known, double sigma_px);

// Points of a quadratic Bézier curve from a through control c to b.
std::vector<cv::Point2f> bezier(const cv::Point2f& a, const cv::Point2f& c, const cv::Point2f& b, int segments = 16);

}  // namespace face::synth
