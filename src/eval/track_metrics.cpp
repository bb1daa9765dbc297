#include "eval/track_metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace face {

TrackMetrics compare_tracks(const std::vector<TrackRow>& track, const std::vector<TrackRow>& truth,
                            double lost_threshold) {
  std::map<int, const TrackRow*> by_frame;
  for (const TrackRow& row : track) by_frame[row.frame] = &row;
  TrackMetrics m;
  m.lost_threshold = lost_threshold;
  for (const TrackRow& t : truth) {
    const auto it = by_frame.find(t.frame);
    if (it == by_frame.end()) continue;
    const TrackRow& e = *it->second;
    if (e.vertices_in_image.size() != t.vertices_in_image.size() || t.vertices_in_image.empty())
      throw std::invalid_argument("frame " + std::to_string(t.frame) + ": the tracks have different vertex counts");
    float lo = 1e30f, hi = -1e30f;
    for (const auto& p : t.vertices_in_image) { lo = std::min(lo, p.x()); hi = std::max(hi, p.x()); }
    const double width = std::max(1.0f, hi - lo);
    double sum = 0;
    for (size_t v = 0; v < t.vertices_in_image.size(); ++v)
      sum += (e.vertices_in_image[v] - t.vertices_in_image[v]).cast<double>().norm();
    const double error = sum / static_cast<double>(t.vertices_in_image.size()) / width;
    m.per_frame_error.push_back(error);
    m.lost_frames += error > lost_threshold;
    m.reported_failures += !e.success;
    for (int k = 0; k < 3; ++k) {
      m.rotation_error_deg[k] += std::abs(e.state[k] - t.state[k]);
      m.translation_error[k] += std::abs(e.state[3 + k] - t.state[3 + k]);
    }
    for (int k = 0; k < kAnimationSize; ++k) m.animation_error[k] += std::abs(e.state[kPoseSize + k] - t.state[kPoseSize + k]);
  }
  m.frames = static_cast<int>(m.per_frame_error.size());
  if (m.frames == 0) throw std::invalid_argument("the track and the truth share no frame number");
  const double n = m.frames;
  for (auto& v : m.rotation_error_deg) v /= n;
  for (auto& v : m.translation_error) v /= n;
  for (auto& v : m.animation_error) v /= n;
  std::vector<double> sorted = m.per_frame_error;
  std::sort(sorted.begin(), sorted.end());
  for (double e : sorted) m.mean_vertex_error += e / n;
  m.p95_vertex_error = sorted[std::min(sorted.size() - 1, static_cast<size_t>(std::ceil(0.95 * n)) - 1)];
  m.max_vertex_error = sorted.back();
  return m;
}

}  // namespace face
