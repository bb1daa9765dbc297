// Scenario plans and the walks built from them: names, easing, frontal
// windows, faces turned to the camera, states that start where the plan says
// and move smoothly.

#include "../src/test_data.h"
#include "geometry/pose.h"
#include "synth/background.h"
#include "synth/face_texture.h"
#include "synth/scenario.h"
#include "synth/scene.h"
#include "synth/texture_space.h"
#include "synth/walk.h"

#include <gtest/gtest.h>

#include <cmath>

namespace face::synth {
namespace {

using testing::candide;

constexpr Scenario kAll[] = {Scenario::kNone, Scenario::kStill, Scenario::kCross, Scenario::kLeaveReturn,
                             Scenario::kCrossLeaveReturn};

TEST(Scenario, NamesRoundTripAndBadOnesAreListed) {
  for (Scenario s : kAll) EXPECT_EQ(parse_scenario(scenario_name(s)), s);
  try {
    parse_scenario("crossing");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("leave-return"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'crossing'"), std::string::npos) << e.what();
  }
}

TEST(Scenario, FaceCountsAndLengthsAreChecked) {
  EXPECT_NO_THROW(check_scenario(Scenario::kNone, 1, 1));
  EXPECT_THROW(check_scenario(Scenario::kNone, 2, 300), std::invalid_argument);
  EXPECT_THROW(check_scenario(Scenario::kCross, 1, 300), std::invalid_argument);
  EXPECT_THROW(check_scenario(Scenario::kCrossLeaveReturn, 2, 300), std::invalid_argument);
  EXPECT_THROW(check_scenario(Scenario::kLeaveReturn, 4, 300), std::invalid_argument);
  EXPECT_THROW(check_scenario(Scenario::kLeaveReturn, 0, 300), std::invalid_argument);
  EXPECT_THROW(check_scenario(Scenario::kCross, 2, 60), std::invalid_argument);  // walks too fast
  EXPECT_THROW(check_scenario(Scenario::kCrossLeaveReturn, 3, 120), std::invalid_argument);
  EXPECT_THROW(check_scenario(Scenario::kLeaveReturn, 1, 120), std::invalid_argument);
  EXPECT_NO_THROW(check_scenario(Scenario::kStill, 3, 10));
  for (int faces = 1; faces <= 3; ++faces) {
    EXPECT_NO_THROW(check_scenario(default_scenario(faces), faces, 300)) << faces;
    EXPECT_EQ(plan_faces(default_scenario(faces), faces).size(), faces == 1 ? 0u : static_cast<size_t>(faces));
  }
}

TEST(FacePlan, EasesThroughWaypointsAndHoldsAfterTheLast) {
  const FacePlan plan{{{0.0f, 0.2f, 0.5f, 1.0f}, {0.5f, 0.8f, 0.3f, 1.2f}, {0.6f, 0.0f, 0.3f, 1.2f, true}}, {}};
  const auto x = [&](double t) { return plan.at(t, 1.5f).x; };
  EXPECT_FLOAT_EQ(x(0.0), 0.2f);
  EXPECT_FLOAT_EQ(x(0.5), 0.8f);
  EXPECT_NEAR(x(0.25), 0.5f, 1e-6f);                       // half way in time, half way in space
  EXPECT_NEAR(plan.at(0.25, 1.5f).depth, 1.1f, 1e-6f);
  EXPECT_LT(x(0.01) - x(0.0), 0.1 * (x(0.26) - x(0.25)));  // slow at a waypoint, fast between
  EXPECT_FLOAT_EQ(x(0.6), 1.5f);                           // beyond the right edge
  EXPECT_FLOAT_EQ(x(0.9), 1.5f);
}

TEST(FacePlan, MotionFadesInsideFrontalWindowsOnly) {
  const FacePlan plan{{{0.0f, 0.5f, 0.5f, 1.0f}}, {{0.4f, 0.6f}}};
  EXPECT_FLOAT_EQ(plan.motion_weight(0.1), 1.0f);
  EXPECT_FLOAT_EQ(plan.motion_weight(0.5), kFrontalMotion);
  EXPECT_FLOAT_EQ(plan.motion_weight(0.9), 1.0f);
  const float ramp = plan.motion_weight(0.375);
  EXPECT_GT(ramp, kFrontalMotion);
  EXPECT_LT(ramp, 1.0f);
}

class Walks : public ::testing::Test {
 protected:
  Walks()
      : scene_(candide(), std::vector<float>(candide().shape_units.size(), 0.0f),
               procedural_face_texture(candide(), TextureSpace::for_model(candide()), 3),
               procedural_background({640, 480}, 3), Camera::default_for(640, 480)) {}
  Scene scene_;
};

TEST_F(Walks, AFacingStateLooksAtTheCameraFromWhereItWasPut) {
  for (const Eigen::Vector2f& asked : {Eigen::Vector2f(40.0f, 60.0f), Eigen::Vector2f(600.0f, 300.0f),
                                      Eigen::Vector2f(319.5f, 239.5f)}) {
    const State b = scene_.facing_state(120.0f, asked, 1.1f);
    EXPECT_FLOAT_EQ(b[kRz], 0.0f);
    const Eigen::Matrix3f r = rotation_from_degrees(b[kRx], b[kRy], b[kRz]);
    // The face's middle, model (0, kFaceMiddleY, 0), by the contract's X = R·F·p + t.
    const Vec3 middle = r * Vec3(0.0f, -kFaceMiddleY, 0.0f) + Vec3(b[kTx], b[kTy], b[kTz]);
    EXPECT_LT((scene_.camera().project(middle) - asked).norm(), 1e-3f);
    // The face's forward direction (model +z, camera −R·ẑ) points straight back along the line of sight.
    const Vec3 forward = r * Vec3(0.0f, 0.0f, -1.0f);
    EXPECT_GT(forward.dot(-middle.normalized()), 1.0f - 1e-6f) << asked.transpose();
    // At 1.1 times the rest depth.
    EXPECT_NEAR(middle.z(), 1.1f * scene_.rest_state(120.0f)[kTz], 1e-4f);
  }
}

TEST_F(Walks, StartNeutralFacingTheCameraAndFollowThePlanSmoothly) {
  const FacePlan plan{{{0.0f, 0.2f, 0.4f, 1.0f}, {0.2f, 0.2f, 0.4f, 1.0f}, {0.8f, 0.8f, 0.6f, 0.9f}}, {{0.7f, 1.0f}}};
  TrajectoryOptions motion;
  motion.frames = 150;
  motion.max_yaw_deg = 10.0f;
  motion.max_shift = 0.1f;
  motion.depth_change = 0.03f;  // off the image's middle, depth moves the face sideways too
  motion.blink_rate = 0.0f;  // a blink moves the lids faster than the walk moves the face
  const std::vector<State> states = walk_states(scene_, 0, plan, motion, 120.0f);
  ASSERT_EQ(states.size(), 150u);
  const State first = scene_.facing_state(120.0f, {0.2f * 639.0f, 0.4f * 479.0f}, 1.0f);
  EXPECT_LT((states[0] - first).cwiseAbs().maxCoeff(), 1e-5f);
  std::vector<Eigen::Vector2f> mesh, previous;
  for (size_t f = 0; f < states.size(); ++f) {
    scene_.geometry().vertices_in_image(states[f], scene_.camera(), mesh);
    if (!previous.empty()) {
      float step = 0.0f;
      for (size_t v = 0; v < mesh.size(); ++v) step = std::max(step, (mesh[v] - previous[v]).norm());
      // 0.6 of 640 px in 90 frames, eased: at most π/2 × 4.3 px plus the face's own motion.
      EXPECT_LT(step, 10.0f) << "frame " << f;
    }
    previous = mesh;
  }
  // The last frame: at the plan's end, its own motion faded (a frontal window).
  const State end = scene_.facing_state(120.0f, {0.8f * 639.0f, 0.6f * 479.0f}, 0.9f);
  EXPECT_LT(std::abs(states.back()[kRy] - end[kRy]), kFrontalMotion * motion.max_yaw_deg + 1e-3f);
  Eigen::Vector2f middle = Eigen::Vector2f::Zero();
  for (const auto& v : mesh) middle += v / static_cast<float>(mesh.size());
  std::vector<Eigen::Vector2f> end_mesh;
  scene_.geometry().vertices_in_image(end, scene_.camera(), end_mesh);
  Eigen::Vector2f end_middle = Eigen::Vector2f::Zero();
  for (const auto& v : end_mesh) end_middle += v / static_cast<float>(end_mesh.size());
  EXPECT_LT((middle - end_middle).norm(), 0.2f * 120.0f);  // within its own sideways motion (0.1 face widths)
}

}  // namespace
}  // namespace face::synth
