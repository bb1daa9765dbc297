// The several-frame landmark fit (init/landmark_sequence_fit.h) on landmarks
// made from a known face: exact points give back the face; noisy points give
// a start closer to the truth with many frames than with one; frames without
// landmarks are left out; bad input is refused.
#include "test_data.h"
#include "test_scoring.h"
#include "model/face_geometry.h"
#include "init/landmark_map.h"
#include "init/landmark_sequence_fit.h"
#include "matchers.h"

#include <gtest/gtest.h>

#include <random>

namespace face {
namespace {

struct KnownFace {
  std::vector<float> shape = std::vector<float>(testing::candide().shape_units.size(), 0.0f);
  Camera camera = Camera::default_for(360, 288);
  std::vector<State> states;

  explicit KnownFace(int frames) {
    for (int f = 0; f < frames; ++f) {
      const float t = static_cast<float>(f);
      State b = State::Zero();
      b[kRx] = 4.0f * std::sin(0.2f * t);
      b[kRy] = -6.0f + 12.0f * std::sin(0.13f * t);
      b[kRz] = 2.0f;
      b[kTx] = 0.05f * t;
      b[kTy] = 0.1f;
      b[kTz] = 3.6f;
      b[kJawDrop] = 0.1f * std::sin(0.3f * t);
      states.push_back(b);
    }
  }
  // The 68 points, the matched ones at their vertex (+ noise), the others far away (unused).
  std::vector<std::optional<std::vector<Eigen::Vector2f>>> landmarks(float noise_px, std::uint32_t seed) const {
    std::mt19937 rng(seed);
    std::normal_distribution<float> n(0.0f, noise_px);
    const FaceGeometry geometry(testing::candide(), shape);
    std::vector<std::optional<std::vector<Eigen::Vector2f>>> out;
    for (const State& b : states) {
      std::vector<Eigen::Vector2f> image, points(68, Eigen::Vector2f(-1000.0f, -1000.0f));
      geometry.vertices_in_image(b, camera, image);
      for (const LandmarkMatch& m : kLandmarkToCandide) points[m.landmark] = image[m.vertex] + Eigen::Vector2f(n(rng), n(rng));
      out.emplace_back(points);
    }
    return out;
  }
  double start_error(const InitialFace& face) const {
    const FaceGeometry fitted(testing::candide(), face.shape_units), truth(testing::candide(), shape);
    std::vector<Eigen::Vector2f> a, b;
    fitted.vertices_in_image(face.state, camera, a);
    truth.vertices_in_image(states[0], camera, b);
    return testing::mean_point_error(a, b);
  }
};

TEST(LandmarkSequenceFit, ExactPointsOfTheMeanFaceGiveItBack) {
  const KnownFace face(10);
  const auto fit = fit_landmark_sequence(face.landmarks(0.0f, 1), testing::candide(), face.camera, {360, 288});
  EXPECT_EQ(fit.frames_used, 10);
  EXPECT_LT(face.start_error(fit.face), 0.002);
  EXPECT_LT(fit.rms_px, 0.5f);  // the animation prior's pull on the jaw
  for (int f = 0; f < 10; ++f)
    // Pitch is weakly held by 2-D points, so the motion prior moves it a little.
    EXPECT_THAT(fit.states[f].head<3>(), testing::MaxAbsDiffWithin(face.states[f].head<3>(), 1.0f)) << "frame " << f;
}

TEST(LandmarkSequenceFit, AnotherShapeIsFollowedAsFarAsThePriorLets) {
  KnownFace face(10);
  face.shape[11] = -0.5f;  // mouth width
  face.shape[5] = 0.5f;    // eye separation
  const auto points = face.landmarks(0.0f, 1);
  LandmarkSequenceFitOptions weak;
  weak.shape_sigma = 1.0f;
  const auto free_fit = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}, weak);
  EXPECT_NEAR(free_fit.face.shape_units[11], -0.5f, 0.05f);
  EXPECT_NEAR(free_fit.face.shape_units[5], 0.5f, 0.05f);
  EXPECT_LT(face.start_error(free_fit.face), 0.003);
  // The default prior (people's faces within about 3% of the face width of
  // the mean, per unit) holds the shape nearer the mean, in the same direction.
  const auto fit = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288});
  EXPECT_LT(fit.face.shape_units[11], 0.0f);
  EXPECT_GT(fit.face.shape_units[5], 0.0f);
  EXPECT_GT(fit.face.shape_units[11], free_fit.face.shape_units[11]);
  EXPECT_LT(fit.face.shape_units[5], free_fit.face.shape_units[5]);
}

TEST(LandmarkSequenceFit, ManyFramesOfNoisyPointsGiveAShapeNearerTheTruthThanOne) {
  const KnownFace face(25);  // the mean face
  double one = 0, many = 0, start_one = 0, start_many = 0;
  const auto norm = [](const std::vector<float>& v) {
    double s = 0;
    for (float x : v) s += double(x) * x;
    return std::sqrt(s);
  };
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    const auto points = face.landmarks(2.5f, seed);  // about dlib's jitter on a 120-pixel face
    const auto single = fit_landmark_sequence(std::span(points).first(1), testing::candide(), face.camera, {360, 288});
    const auto all = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288});
    one += norm(single.face.shape_units);
    many += norm(all.face.shape_units);
    start_one += face.start_error(single.face);
    start_many += face.start_error(all.face);
  }
  std::printf("4 seeds: |shape| one frame %.4f, 25 frames %.4f; start error %.4f, %.4f of the face width\n", one / 4,
              many / 4, start_one / 4, start_many / 4);
  EXPECT_LT(many, 0.5 * one);
  // Frame 0's pose still comes mostly from frame 0's points, which with this
  // noise (iid, 2.5 px) leave it 1-1.5% of the face width off either way
  // (measured 0.0108 from one frame, 0.0135 from 25).
  EXPECT_LT(start_many / 4, 0.02);
  EXPECT_LT(start_one / 4, 0.02);
}

// Candide's head height unit moves the chin and the lower jaw line against
// the inner face, where faces differ a lot and a detector's jaw line lies
// loosely on Candide's contour. A face with a longer chin is fitted with the
// head height it has; held as tightly as the other units, the fit tilts the
// head instead (2-D points trade the chin's height against pitch).
TEST(LandmarkSequenceFit, ALongerChinGoesIntoTheHeadHeightNotThePitch) {
  KnownFace face(10);
  face.shape[0] = 0.3f;  // head height: chin and lower jaw line 0.03-0.06 model units lower
  ASSERT_EQ(testing::candide().shape_units[0].name.rfind("Head height", 0), 0u) << testing::candide().shape_units[0].name;
  const auto points = face.landmarks(0.0f, 1);
  const auto pitch_error = [&](const LandmarkSequenceFit& fit) { return std::abs(fit.face.state[kRx] - face.states[0][kRx]); };
  const auto loose = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288});
  LandmarkSequenceFitOptions tight;
  tight.head_height_sigma_scale = 1.0f;
  const auto held = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}, tight);
  std::printf("frame-0 pitch error %.2f deg, head height %.3f, start error %.4f; held as the others: %.2f deg, %.3f, %.4f\n",
              pitch_error(loose), loose.face.shape_units[0], face.start_error(loose.face), pitch_error(held),
              held.face.shape_units[0], face.start_error(held.face));
  // Measured: head height 0.23, pitch 0.28° and start 0.25% of the face width
  // off; held: 0.00, 0.86° and 0.87%.
  EXPECT_GT(loose.face.shape_units[0], 0.2f);
  EXPECT_LT(held.face.shape_units[0], 0.05f);
  EXPECT_LT(pitch_error(loose), 0.5f);
  EXPECT_GT(pitch_error(held), 2.0f * pitch_error(loose));
  EXPECT_LT(face.start_error(loose.face), 0.5 * face.start_error(held.face));
  LandmarkSequenceFitOptions bad;
  bad.head_height_sigma_scale = 0.0f;
  EXPECT_THROW(bad.Check(), std::invalid_argument);
}

TEST(LandmarkSequenceFit, APitchPriorPullsTheStartTowardsLevel) {
  KnownFace face(10);
  for (State& b : face.states) b[kRx] = 12.0f;
  const auto points = face.landmarks(0.0f, 1);
  const auto plain = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288});
  LandmarkSequenceFitOptions level;
  level.pitch_sigma_deg = 2.0f;
  const auto pulled = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}, level);
  EXPECT_NEAR(plain.face.state[kRx], 12.0f, 1.0f);
  EXPECT_LT(pulled.face.state[kRx], plain.face.state[kRx] - 1.0f);
  EXPECT_GT(pulled.face.state[kRx], 0.0f) << "the points still say the head is pitched";
}

TEST(LandmarkSequenceFit, APitchPriorCentredElsewherePullsTheStartThere) {
  // Landmarks offset a little to make the pitch ambiguous, as a detector's are:
  // the prior's centre then decides which way the fit leans.
  KnownFace face(10);
  const auto points = face.landmarks(1.0f, 3);
  const auto plain = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288});
  LandmarkSequenceFitOptions down, up;
  down.pitch_sigma_deg = up.pitch_sigma_deg = 0.5f;
  down.pitch_center_deg = 8.0f;
  up.pitch_center_deg = -8.0f;
  const auto towards_down = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}, down);
  const auto towards_up = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}, up);
  EXPECT_GT(towards_down.face.state[kRx], plain.face.state[kRx] + 4.0f);
  EXPECT_LT(towards_up.face.state[kRx], plain.face.state[kRx] - 4.0f);
  // The rest of the start follows the points: a pitched start still lies on them.
  EXPECT_LT(towards_down.rms_px, 4.0f * plain.rms_px + 1.0f);
  LandmarkSequenceFitOptions bad;
  bad.pitch_center_deg = 120.0f;
  EXPECT_THROW(bad.Check(), std::invalid_argument);
}

TEST(LandmarkSequenceFit, FramesWithoutLandmarksAreLeftOutAndBadInputRefused) {
  const KnownFace face(6);
  auto points = face.landmarks(0.0f, 1);
  points[2].reset();
  points[4].reset();
  const auto fit = fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288});
  EXPECT_EQ(fit.frames_used, 4);
  EXPECT_TRUE(std::isnan(fit.states[2][kRx]));
  EXPECT_FALSE(std::isnan(fit.states[3][kRx]));
  points[0].reset();
  EXPECT_THROW(fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}), std::invalid_argument);
  points = face.landmarks(0.0f, 1);
  points[1]->pop_back();
  EXPECT_THROW(fit_landmark_sequence(points, testing::candide(), face.camera, {360, 288}), std::invalid_argument);
  LandmarkSequenceFitOptions bad;
  bad.shape_sigma = 0.0f;
  EXPECT_THROW(bad.Check(), std::invalid_argument);
  bad = {};
  bad.pitch_sigma_deg = -1.0f;
  EXPECT_THROW(bad.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace face
