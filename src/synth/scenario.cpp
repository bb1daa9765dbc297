#include "synth/scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace face::synth {
namespace {

struct Named {
  Scenario scenario;
  std::string_view name;
  int min_faces, max_faces;
  int min_frames;  // so that walks take enough frames for a face's steps to stay small (docs/TRACKING.md)
};
constexpr std::array<Named, 5> kScenarios{{
    {Scenario::kNone, "none", 1, 1, 1},
    {Scenario::kStill, "still", 2, 3, 1},
    {Scenario::kCross, "cross", 2, 3, 100},
    {Scenario::kLeaveReturn, "leave-return", 1, 3, 150},
    {Scenario::kCrossLeaveReturn, "cross-leave-return", 3, 3, 150},
}};

const Named& entry(Scenario scenario) {
  for (const Named& n : kScenarios)
    if (n.scenario == scenario) return n;
  throw std::logic_error("a scenario missing from the name table");
}

// The layout. Depths: the crossing faces differ by about 15%, the one in
// front about 1.09 times --face-px wide, the one behind 0.94 times.
constexpr float kNear = 0.92f, kFar = 1.06f;
// Crossing pair: the one behind higher, so that the one in front hides its lower part only.
constexpr float kNearY = 0.62f, kFarY = 0.36f;

// When things happen, in fractions of the sequence.
struct Walk {
  float start, end;  // a crossing walk
};
struct Leave {
  float start, out, back, in;  // starts walking out, is out, starts back, is in place again
};
constexpr Walk kCrossing{0.15f, 0.85f};
constexpr Leave kLeaving{0.1f, 0.4f, 0.5f, 0.8f};
// Both: one thing at a time, so a tracker's failure says which was too hard:
// the third face leaves and is back before the other two cross.
constexpr Leave kLeavingFirst{0.05f, 0.25f, 0.32f, 0.5f};
constexpr Walk kCrossingAfter{0.5f, 0.95f};

FacePlan standing(float x) { return {{{0.0f, x, 0.5f, 1.0f}}, {}}; }

FacePlan leaving(float x, const Leave& when) {
  return {{{0.0f, x, 0.5f, 1.0f},
           {when.start, x, 0.5f, 1.0f},
           {when.out, 0.0f, 0.5f, 1.0f, true},
           {when.back, 0.0f, 0.5f, 1.0f, true},
           {when.in, x, 0.5f, 1.0f}},
          // Frontal from half way out until it has settled back.
          {{0.5f * (when.start + when.out), when.in + 0.05f}}};
}

std::vector<FacePlan> crossing_pair(float left, float right, const Walk& when) {
  const auto walking = [&](float from, float to, float y, float depth) {
    return FacePlan{{{0.0f, from, y, depth}, {when.start, from, y, depth}, {when.end, to, y, depth}}, {}};
  };
  FacePlan front = walking(left, right, kNearY, kNear), behind = walking(right, left, kFarY, kFar);
  // The one behind comes out from behind the other in the second half of the walk.
  behind.frontal.emplace_back(0.5f * (when.start + when.end) - 0.05f, when.end);
  return {front, behind};
}

float smooth_step(float from, float to, double t) {
  const double s = std::clamp((t - from) / (to - from), 0.0, 1.0);
  return static_cast<float>(s * s * (3.0 - 2.0 * s));
}

}  // namespace

Scenario parse_scenario(std::string_view name) {
  for (const Named& n : kScenarios)
    if (n.name == name) return n.scenario;
  throw std::invalid_argument("--scenario must be one of " + scenario_names() + ", not '" + std::string(name) + "'");
}

std::string_view scenario_name(Scenario scenario) { return entry(scenario).name; }

std::string scenario_names() {
  std::string out;
  for (const Named& n : kScenarios) (out += out.empty() ? "" : ", ") += n.name;
  return out;
}

Scenario default_scenario(int faces) {
  if (faces == 2) return Scenario::kCross;
  if (faces == 3) return Scenario::kCrossLeaveReturn;
  return Scenario::kNone;
}

void check_scenario(Scenario scenario, int faces, int frames) {
  if (faces < 1 || faces > 3) throw std::invalid_argument("--faces must be 1, 2 or 3 (got " + std::to_string(faces) + ")");
  const Named& n = entry(scenario);
  if (faces < n.min_faces || faces > n.max_faces) {
    const std::string wanted = n.min_faces == n.max_faces
                                   ? std::to_string(n.min_faces) + (n.min_faces == 1 ? " face" : " faces")
                                   : std::to_string(n.min_faces) + "-" + std::to_string(n.max_faces) + " faces";
    throw std::invalid_argument("--scenario " + std::string(n.name) + " needs " + wanted + ", not " +
                                std::to_string(faces));
  }
  if (frames < n.min_frames)
    throw std::invalid_argument("--scenario " + std::string(n.name) + " needs at least " + std::to_string(n.min_frames) +
                                " frames (got " + std::to_string(frames) + ")");
}

Waypoint FacePlan::at(double t, float beyond_right_x) const {
  const auto place = [&](const Waypoint& w) {
    Waypoint out = w;
    if (w.beyond_right) out.x = beyond_right_x;
    return out;
  };
  if (path.empty()) throw std::logic_error("a face plan without a path");
  size_t k = 0;
  while (k + 1 < path.size() && path[k + 1].t <= t) ++k;
  const Waypoint a = place(path[k]);
  if (k + 1 == path.size()) return a;
  const Waypoint b = place(path[k + 1]);
  // Cosine easing: zero speed at both ends of each leg.
  const double s = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  const float e = static_cast<float>(0.5 - 0.5 * std::cos(std::numbers::pi * s));
  Waypoint out = a;
  out.t = static_cast<float>(t);
  out.x = a.x + e * (b.x - a.x);
  out.y = a.y + e * (b.y - a.y);
  out.depth = a.depth + e * (b.depth - a.depth);
  out.beyond_right = false;
  return out;
}

float FacePlan::motion_weight(double t) const {
  constexpr float kRamp = 0.05f;  // of the sequence
  float inside = 0.0f;
  for (const auto& [from, to] : frontal)
    inside = std::max(inside, std::min(smooth_step(from - kRamp, from, t), 1.0f - smooth_step(to, to + kRamp, t)));
  return 1.0f - (1.0f - kFrontalMotion) * inside;
}

std::vector<FacePlan> plan_faces(Scenario scenario, int faces) {
  switch (scenario) {
    case Scenario::kNone:
      return {};
    case Scenario::kStill:
      if (faces == 2) return {standing(0.3f), standing(0.7f)};
      return {standing(0.19f), standing(0.5f), standing(0.81f)};
    case Scenario::kCross: {
      if (faces == 2) return crossing_pair(0.22f, 0.78f, kCrossing);
      std::vector<FacePlan> plans = crossing_pair(0.14f, 0.58f, kCrossing);
      plans.push_back(standing(0.84f));
      return plans;
    }
    case Scenario::kLeaveReturn:
      if (faces == 1) return {leaving(0.5f, kLeaving)};
      if (faces == 2) return {standing(0.3f), leaving(0.72f, kLeaving)};
      return {standing(0.19f), standing(0.47f), leaving(0.78f, kLeaving)};
    case Scenario::kCrossLeaveReturn: {
      std::vector<FacePlan> plans = crossing_pair(0.14f, 0.58f, kCrossingAfter);
      plans.push_back(leaving(0.84f, kLeavingFirst));
      return plans;
    }
  }
  throw std::logic_error("an unknown scenario");
}

}  // namespace face::synth
