// cca-landmarks as a user runs it: on a cca-synth sequence, the truth's own
// TRACK.csv agrees with dlib's landmarks within a measured bound, a copy
// shifted by 10 pixels disagrees by 10 px over the eye-corner distance, and
// bad inputs fail with one line and no output file.
#include "../src/test_data.h"
#include "tool_runner.h"
#include "detect/detector_choice.h"
#include "io/track_csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace face {
namespace {

using testing::ToolRun;

constexpr int kFrames = 8;
constexpr int kRightOuterEyeVertex = 53, kLeftOuterEyeVertex = 20;  // landmarks 36 and 45

struct AgreementRow {
  int frame = 0, dlib_found = 0, track_success = 0;
  double error = 0, error_no_jaw = 0, dlib_jitter = 0, track_motion = 0, eye_opening = 0;
};

class LandmarksCli : public testing::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    const ToolRun r = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("seq") +
                                             "' --frames " + std::to_string(kFrames) + " --seed 5");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  ToolRun landmarks(const std::string& arguments) const { return run(CCA_LANDMARKS_EXE, arguments); }
  std::string video() const { return "'" + path("seq/video.mp4") + "'"; }

  void write_track(const std::string& name, const std::vector<TrackRow>& rows) const {
    std::ofstream out(path(name));
    out << track_csv_header(static_cast<int>(rows.at(0).vertices_in_image.size())) << "\n";
    for (const auto& row : rows) write_track_row(out, row);
  }
  std::vector<AgreementRow> read_agreement(const std::string& name) const {
    std::ifstream in(path(name));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "frame,dlib_found,track_success,error,error_no_jaw,dlib_jitter,track_motion,dlib_eye_opening");
    std::vector<AgreementRow> rows;
    while (std::getline(in, line)) {
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream s(line);
      AgreementRow r;
      std::string cells[5];
      s >> r.frame >> r.dlib_found >> r.track_success >> cells[0] >> cells[1] >> cells[2] >> cells[3] >> cells[4];
      double* values[] = {&r.error, &r.error_no_jaw, &r.dlib_jitter, &r.track_motion, &r.eye_opening};
      for (int k = 0; k < 5; ++k) *values[k] = std::stod(cells[k]);  // "nan" reads as NaN
      rows.push_back(r);
    }
    return rows;
  }
};

TEST_F(LandmarksCli, WithoutDlibItSaysSo) {
  if (dlib_built_in()) GTEST_SKIP() << "this build has dlib";
  const ToolRun r = landmarks(video() + " '" + path("seq/truth.csv") + "' --out '" + path("a.csv") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("no dlib"), std::string::npos) << r.err;
}

TEST_F(LandmarksCli, TheTruthAgreesAndAShiftedCopyIsOffByTheShift) {
  if (!dlib_built_in()) GTEST_SKIP() << "no dlib in this build";
  ToolRun r = landmarks(video() + " '" + path("seq/truth.csv") + "' --out '" + path("truth-agree.csv") + "' --json '" +
                        path("truth.json") + "' --save-landmarks '" + path("dlib.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(testing::ToolTest::slurp(path("truth.json")));
  EXPECT_EQ(summary["frames"], kFrames);
  EXPECT_EQ(summary["dlib_found"], kFrames);
  // Measured (seed 5, 120 px face): mean 0.064, max 0.069 of the eye-corner
  // distance with the jaw, mean 0.058, max 0.064 without: dlib's points and
  // Candide's vertices are not quite the same points.
  EXPECT_LT(summary["error"]["max"].get<double>(), 0.10) << summary.dump();
  EXPECT_LT(summary["error_no_jaw"]["max"].get<double>(), 0.09) << summary.dump();
  EXPECT_LE(summary["error_no_jaw"]["mean"].get<double>(), summary["error"]["mean"].get<double>() + 0.01);
  EXPECT_EQ(summary["dlib_jitter"]["frames"], kFrames - 1);

  const auto truth = read_track_csv(path("seq/truth.csv"));
  auto shifted = truth;
  const Eigen::Vector2f shift(10.0f, 0.0f);
  for (auto& row : shifted)
    for (auto& v : row.vertices_in_image) v += shift;
  write_track("shifted.csv", shifted);
  // dlib's landmarks reused: the same numbers as running it again.
  r = landmarks(video() + " '" + path("shifted.csv") + "' --out '" + path("shifted-agree.csv") + "' --landmarks '" +
                path("dlib.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;

  const auto near = read_agreement("truth-agree.csv"), far = read_agreement("shifted-agree.csv");
  ASSERT_EQ(near.size(), size_t(kFrames));
  ASSERT_EQ(far.size(), size_t(kFrames));
  for (int f = 0; f < kFrames; ++f) {
    // Each point's distance changes by at most the shift (triangle
    // inequality), so the mean lies within the truth's own error of
    // shift / eye distance; the eye distance here is the truth's outer eye
    // corners, which dlib's lie within a few per cent of.
    const auto& mesh = truth[static_cast<size_t>(f)].vertices_in_image;
    const double eyes = (mesh[kRightOuterEyeVertex] - mesh[kLeftOuterEyeVertex]).cast<double>().norm();
    const double expected = shift.norm() / eyes;
    EXPECT_NEAR(far[f].error, expected, near[f].error + 0.05 * expected) << "frame " << f;
    EXPECT_GT(far[f].error, near[f].error + 0.5 * expected) << "frame " << f;
    // A constant shift moves nothing from frame to frame.
    if (f == 0) {
      EXPECT_TRUE(std::isnan(far[f].track_motion));
      EXPECT_TRUE(std::isnan(far[f].dlib_jitter));
    } else {
      EXPECT_NEAR(far[f].track_motion, near[f].track_motion, 1e-5) << "frame " << f;
      EXPECT_DOUBLE_EQ(far[f].dlib_jitter, near[f].dlib_jitter) << "frame " << f;
    }
    // The rendered eyes are open (an eye aspect ratio of 0.2-0.4 is open; a
    // closed eye is under 0.15).
    EXPECT_GT(near[f].eye_opening, 0.15) << "frame " << f;
    EXPECT_LT(near[f].eye_opening, 0.6) << "frame " << f;
  }
}

TEST_F(LandmarksCli, BadInputsFailWithOneLineAndNoOutput) {
  if (!dlib_built_in()) GTEST_SKIP() << "no dlib in this build";
  std::ofstream(path("garbage.csv")) << "frame,timestamp\n0,zero\n";
  auto longer = read_track_csv(path("seq/truth.csv"));
  for (int f = kFrames; f < kFrames + 4; ++f) {
    longer.push_back(longer.back());
    longer.back().frame = f;
  }
  write_track("longer.csv", longer);
  std::ofstream(path("not-landmarks.csv")) << "frame,found\n0,1\n";
  const int before = file_count();
  const std::string out = " --out '" + path("a.csv") + "' --json '" + path("a.json") + "'";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"'" + path("missing.mp4") + "' '" + path("seq/truth.csv") + "'" + out, "missing.mp4"},
      {video() + " '" + path("garbage.csv") + "'" + out, "garbage.csv"},
      {video() + " '" + path("longer.csv") + "'" + out, "has 8 frames; the track has 12"},
      {video() + " '" + path("seq/truth.csv") + "'" + out + " --landmarks '" + path("not-landmarks.csv") + "'",
       "not a landmark file"},
      {video() + " '" + path("seq/truth.csv") + "'" + out + " --frames -2", "--frames"},
  };
  for (const auto& c : cases) {
    const ToolRun r = landmarks(c.arguments);
    EXPECT_NE(r.status, 0) << c.arguments;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(file_count(), before) << c.arguments << " left a file behind";
  }
  const ToolRun help = landmarks("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--save-landmarks"), std::string::npos);
}

}  // namespace
}  // namespace face
