#include "synth/walk.h"

#include <algorithm>

namespace face::synth {

std::vector<State> walk_states(const Scene& scene, int person, const FacePlan& plan, const TrajectoryOptions& motion,
                               float face_px) {
  const cv::Size frame = scene.frame_size();
  // The face's middle 0.8 face widths right of the frame: the head, hair
  // included (0.6 face widths from its middle), is out.
  const float beyond_right_x = 1.0f + 0.8f * face_px / static_cast<float>(frame.width);
  const auto placed = [&](double t) {
    const Waypoint w = plan.at(t, beyond_right_x);
    const Eigen::Vector2f middle(w.x * static_cast<float>(frame.width - 1), w.y * static_cast<float>(frame.height - 1));
    return scene.facing_state(face_px, middle, w.depth, person);
  };
  const State start = placed(0.0);
  const std::vector<State> own = make_trajectory(motion, start, scene.geometry(person).face_width());
  std::vector<State> states(own.size());
  for (size_t f = 0; f < own.size(); ++f) {
    const double t = own.size() > 1 ? static_cast<double>(f) / static_cast<double>(own.size() - 1) : 0.0;
    const State place = placed(t);
    const float weight = plan.motion_weight(t);
    State& b = states[f];
    const State delta = own[f] - start;  // the face's own motion about its start
    for (int k : {kRx, kRy, kRz}) b[k] = place[k] + weight * delta[k];
    // Sideways and depth motion scale with the distance, as the start's do.
    const float scale = place[kTz] / start[kTz];
    for (int k : {kTx, kTy, kTz}) b[k] = place[k] + scale * delta[k];
    for (int k = kPoseSize; k < kStateSize; ++k) b[k] = weight * own[f][k];
  }
  return states;
}

}  // namespace face::synth
