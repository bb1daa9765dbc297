#include "synth/background.h"

#include "synth/noise.h"
#include "synth/paint.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace face::synth {

cv::Mat procedural_background(cv::Size size, std::uint32_t seed) {
  cv::RNG rng(0xbac6000ULL + seed);
  const float scale = static_cast<float>(std::max(size.width, size.height));
  const cv::Vec3f wall(static_cast<float>(rng.uniform(90, 190)), static_cast<float>(rng.uniform(90, 190)),
                       static_cast<float>(rng.uniform(90, 190)));
  cv::Mat canvas(size, CV_32FC3, cv::Scalar(wall[0], wall[1], wall[2]));
  // Light falling off across the wall, and large blotches.
  cv::Mat falloff(size, CV_32F);
  const float lx = static_cast<float>(rng.uniform(0.0, 1.0)) * static_cast<float>(size.width);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      falloff.at<float>(y, x) = -std::hypot(static_cast<float>(x) - lx, static_cast<float>(y)) / scale;
  modulate(canvas, falloff, 0.5f);
  modulate(canvas, fractal_noise(size, 0.25f * scale, 3, rng), 0.08f);

  // Pictures, shelves and boxes: rectangles of their own colour and texture.
  const int shapes = rng.uniform(7, 13);
  for (int i = 0; i < shapes; ++i) {
    const float w = static_cast<float>(rng.uniform(0.05, 0.35)) * scale,
                h = static_cast<float>(rng.uniform(0.03, 0.3)) * scale;
    const cv::Point2f corner(static_cast<float>(rng.uniform(-0.1, 1.0)) * static_cast<float>(size.width),
                             static_cast<float>(rng.uniform(-0.1, 1.0)) * static_cast<float>(size.height));
    const cv::Vec3f colour(static_cast<float>(rng.uniform(20, 240)), static_cast<float>(rng.uniform(20, 240)),
                           static_cast<float>(rng.uniform(20, 240)));
    const std::vector<cv::Point2f> corners{corner, corner + cv::Point2f(w, 0), corner + cv::Point2f(w, h),
                                           corner + cv::Point2f(0, h)};
    const cv::Rect box = cv::boundingRect(corners) & cv::Rect(0, 0, size.width, size.height);
    if (box.width < 2 || box.height < 2) continue;
    cv::Mat mask = blank_mask(canvas);
    fill_polygon(mask, corners, 0.9f);
    cv::Mat textured(box.size(), CV_32FC3, cv::Scalar(colour[0], colour[1], colour[2]));
    modulate(textured, fractal_noise(box.size(), static_cast<float>(rng.uniform(0.02, 0.1)) * scale, 3, rng), 0.25f);
    cv::Mat region = canvas(box);
    for (int y = 0; y < box.height; ++y) {
      auto* c = region.ptr<cv::Vec3f>(y);
      const auto* t = textured.ptr<cv::Vec3f>(y);
      const auto* a = mask.ptr<float>(box.y + y) + box.x;
      for (int x = 0; x < box.width; ++x) c[x] = c[x] * (1.0f - a[x]) + t[x] * a[x];
    }
    cv::Mat frame_edge = blank_mask(canvas);
    stroke(frame_edge, corners, static_cast<float>(rng.uniform(1.0, 4.0)), 1.0f, true);
    blend(canvas, frame_edge, colour * 0.4f, 0.8f);
  }
  // Fine grain everywhere.
  const cv::Mat grain = value_noise(size, 1.5f, rng);
  for (int y = 0; y < size.height; ++y) {
    auto* c = canvas.ptr<cv::Vec3f>(y);
    const auto* g = grain.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) c[x] += cv::Vec3f::all(3.0f * g[x]);
  }
  cv::Mat out;
  canvas.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace face::synth
