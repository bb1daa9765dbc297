#pragma once
// What the faces of a synthetic sequence do (cca-synth --scenario), as plans:
// where each face's middle goes (image position as fractions of the frame,
// depth as a multiple of the rest depth at which the face is --face-px wide)
// at times given as fractions of the sequence, easing in and out of every
// waypoint (zero speed there). Each face's own head motion and expressions
// (synth/trajectory.h) ride on top, faded towards frontal and neutral in the
// plan's windows: where a face comes back into view, so a detector can find it.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace face::synth {

enum class Scenario {
  kNone,              // one face moving about the middle: the original sequence
  kStill,             // 2-3 faces side by side, each moving about its place
  kCross,             // faces 0 and 1 walk past each other, 0 in front, partly hiding 1; a third stands aside
  kLeaveReturn,       // the last face walks out of the frame to the right, stays out, comes back; others stand
  kCrossLeaveReturn,  // three faces: 2 leaves and comes back, then 0 and 1 cross
};

// One table of names (cca-synth's --scenario): none, still, cross, leave-return, cross-leave-return.
Scenario parse_scenario(std::string_view name);  // throws std::invalid_argument listing the names
std::string_view scenario_name(Scenario scenario);
std::string scenario_names();  // "none, still, ..." for help and errors

// The scenario for `faces` faces when none is asked for: none (1), cross (2), cross-leave-return (3).
Scenario default_scenario(int faces);
// Throws std::invalid_argument when the scenario cannot be played by `faces`
// faces (1-3) in `frames` frames.
void check_scenario(Scenario scenario, int faces, int frames);

struct Waypoint {
  float t;                      // fraction of the sequence, 0..1
  float x, y;                   // the face's middle in fractions of the frame's width and height
  float depth;                  // multiple of the rest depth
  bool beyond_right = false;    // x is replaced by a place right of the frame where the whole head is out
};

struct FacePlan {
  std::vector<Waypoint> path;                       // times increasing from 0; held after the last
  std::vector<std::pair<float, float>> frontal;     // windows (fractions) of near-frontal, near-neutral motion

  // The eased position at time t (fraction): x, y and depth; x beyond the
  // right edge as `beyond_right_x`.
  Waypoint at(double t, float beyond_right_x) const;
  // 1 outside the frontal windows, kFrontalMotion inside, with smooth ramps.
  float motion_weight(double t) const;
};

// How much of its head motion and expression a face keeps in a frontal window.
inline constexpr float kFrontalMotion = 0.2f;

// Plans for faces 0..faces−1 (check_scenario first). kNone has no plan (empty).
std::vector<FacePlan> plan_faces(Scenario scenario, int faces);

}  // namespace face::synth
