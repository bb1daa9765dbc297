// scripts/pitch_by_appearance.py as a user runs it: on a cca-synth sequence
// whose head turns ±35°, a search whose grid (4°, 8°, 12°) misses the
// rendered pitch goes on beyond the grid's end and comes back to it; bad input is refused with a message and a non-zero exit
// before any tracking.
#include "../src/test_data.h"
#include "tool_runner.h"
#include "detect/detector_choice.h"
#include "io/track_csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace face {
namespace {

using testing::ToolRun;

class PitchByAppearance : public testing::ToolTest {
 protected:
  ToolRun search(const std::string& arguments) const {
    return run(CCA_PYTHON, "'" CCA_SCRIPT "' --cca-track '" CCA_TRACK_EXE "' --track-flags '--model \"" +
                               testing::model_path() + "\" --backend cpu' " + arguments);
  }
};

TEST_F(PitchByAppearance, FindsTheRenderedPitchBeyondAGridThatMissesIt) {
  if (!dlib_built_in()) GTEST_SKIP() << "the landmark fit needs dlib";
  make_sequence(CCA_SYNTH_EXE, testing::model_path(), 300, "--seed 3 --max-yaw 35");
  const ToolRun r = search("'" + path("seq/video.mp4") + "' --around 8 --span 4 --step 4 --json '" +
                           path("pitch.json") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(path("pitch.json"));
  const nlohmann::json figures = nlohmann::json::parse(in);
  const double truth = read_track_csv(path("seq/truth.csv")).at(0).state[kRx];
  // Measured: -0.2° (the candidate at 0° best, 0.859 against 0.809 and 0.797
  // at ±4°), where plain --init auto reads -4.5°. The grid's best, 4°, is its
  // end, so the search steps outward to 0° and -4°, where it scores lower.
  EXPECT_FALSE(figures.at("at_edge").get<bool>()) << r.out;
  const double found = figures.at("pitch_deg").get<double>();
  EXPECT_NEAR(found, truth, 1.5) << r.out;
  EXPECT_LT(std::abs(found - truth), std::abs(figures.at("plain").at("start_pitch_deg").get<double>() - truth))
      << "the search does better than the landmarks alone\n" << r.out;
  const nlohmann::json& candidates = figures.at("candidates");
  ASSERT_EQ(candidates.size(), 5u) << r.out;
  for (size_t i = 0; i < candidates.size(); ++i)  // in pitch order, one step apart, beyond the grid on the side of the peak
    EXPECT_NEAR(candidates[i].at("centre_deg").get<double>(), -4.0 + 4.0 * static_cast<double>(i), 1e-9) << r.out;
  EXPECT_NE(r.out.find("pitch by appearance: "), std::string::npos) << r.out;
}

TEST_F(PitchByAppearance, RefusesBadInputBeforeTracking) {
  const int before = file_count();
  ToolRun r = search("'" + path("none.mp4") + "' --json '" + path("p.json") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("error: no such video: " + path("none.mp4")), std::string::npos) << r.err;
  r = search("'" + path("none.mp4") + "' --step 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--step and --hold must be positive"), std::string::npos) << r.err;
  r = search("'" + path("none.mp4") + "' --extend -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--extend not negative"), std::string::npos) << r.err;
  // Said before any tracking, not after minutes of it.
  r = search("'" CCA_SCRIPT "' --json '" + path("no/such/folder/p.json") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot write " + path("no/such/folder/p.json")), std::string::npos) << r.err;
  EXPECT_EQ(file_count(), before) << "nothing is written on bad input";
}

}  // namespace
}  // namespace face
