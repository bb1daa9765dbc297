#include "landmark_agreement.h"

#include "init/landmark_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace face {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kRightOuterEye = 36, kLeftOuterEye = 45, kLastJawLandmark = 16;

int needed_vertices() {
  int n = 0;
  for (const LandmarkMatch& m : kLandmarkToCandide) n = std::max(n, m.vertex + 1);
  return n;
}

double eye_opening(const std::vector<Eigen::Vector2f>& p) {
  auto d = [&](int a, int b) { return (p[static_cast<size_t>(a)] - p[static_cast<size_t>(b)]).cast<double>().norm(); };
  const double right = (d(37, 41) + d(38, 40)) / (2 * d(36, 39)), left = (d(43, 47) + d(44, 46)) / (2 * d(42, 45));
  return (right + left) / 2;
}

}  // namespace

std::vector<FrameAgreement> measure_agreement(const std::vector<Landmarks68>& dlib, const std::vector<TrackRow>& track) {
  if (dlib.size() != track.size())
    throw std::invalid_argument("landmarks for " + std::to_string(dlib.size()) + " frames but a track of " +
                                std::to_string(track.size()));
  const size_t vertices = static_cast<size_t>(needed_vertices());
  std::vector<FrameAgreement> out(track.size());
  for (size_t f = 0; f < track.size(); ++f) {
    if (track[f].vertices_in_image.size() < vertices)
      throw std::invalid_argument("track frame " + std::to_string(f) + " has " +
                                  std::to_string(track[f].vertices_in_image.size()) + " vertices; the matched points need " +
                                  std::to_string(vertices));
    if (dlib[f] && dlib[f]->size() != 68)
      throw std::invalid_argument("frame " + std::to_string(f) + " has " + std::to_string(dlib[f]->size()) +
                                  " landmarks, not 68");
    FrameAgreement& a = out[f];
    a.frame = static_cast<int>(f);
    a.dlib_found = dlib[f].has_value();
    a.track_success = track[f].success;
    a.error = a.error_no_jaw = a.dlib_jitter = a.track_motion = a.dlib_eye_opening = kNaN;
    if (!a.dlib_found) continue;
    const auto& points = *dlib[f];
    const double eyes = (points[kRightOuterEye] - points[kLeftOuterEye]).cast<double>().norm();
    if (!(eyes > 1.0)) continue;  // a degenerate detection: no scale to judge by
    a.dlib_eye_opening = eye_opening(points);
    const bool previous = f > 0 && dlib[f - 1].has_value();
    double sum = 0, sum_no_jaw = 0, jitter = 0, motion = 0;
    int no_jaw = 0;
    for (const LandmarkMatch& m : kLandmarkToCandide) {
      const auto& vertex = track[f].vertices_in_image[static_cast<size_t>(m.vertex)];
      const double d = (vertex - points[static_cast<size_t>(m.landmark)]).cast<double>().norm();
      sum += d;
      if (m.landmark > kLastJawLandmark) {
        sum_no_jaw += d;
        ++no_jaw;
      }
      if (previous) {
        jitter += (points[static_cast<size_t>(m.landmark)] - (*dlib[f - 1])[static_cast<size_t>(m.landmark)])
                      .cast<double>()
                      .norm();
        motion += (vertex - track[f - 1].vertices_in_image[static_cast<size_t>(m.vertex)]).cast<double>().norm();
      }
    }
    const double n = static_cast<double>(kLandmarkToCandide.size());
    a.error = sum / n / eyes;
    a.error_no_jaw = sum_no_jaw / no_jaw / eyes;
    if (previous) {
      a.dlib_jitter = jitter / n / eyes;
      a.track_motion = motion / n / eyes;
    }
  }
  return out;
}

Statistic summarize(const std::vector<FrameAgreement>& frames, double FrameAgreement::*value) {
  std::vector<double> v;
  Statistic s;
  for (const FrameAgreement& f : frames) {
    const double x = f.*value;
    if (std::isnan(x)) continue;
    v.push_back(x);
    if (s.max_frame < 0 || x > s.max) {
      s.max = x;
      s.max_frame = f.frame;
    }
  }
  s.frames = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  // Nearest-rank quantiles on the sorted values.
  std::sort(v.begin(), v.end());
  auto quantile = [&](double q) {
    const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
  };
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  return s;
}

}  // namespace face
