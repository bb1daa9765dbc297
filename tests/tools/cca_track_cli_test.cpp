// cca-track and cca-eval as a user runs them: a synthetic sequence is tracked
// end to end; bad input fails with one line on standard error, a non-zero
// exit, and no output file.
#include "../src/test_data.h"
#include "io/track_csv.h"
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <fstream>

namespace face {
namespace {

using testing::ToolRun;

class CcaTrackCli : public testing::ToolTest {
 protected:
  ToolRun track(const std::string& arguments) const {
    return run(CCA_TRACK_EXE, "--model '" + testing::model_path() + "' " + arguments);
  }
  // A short synthetic sequence in the scratch folder.
  void make_sequence(int frames) const { ToolTest::make_sequence(CCA_SYNTH_EXE, testing::model_path(), frames); }
  static int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
};

TEST_F(CcaTrackCli, TracksASyntheticSequenceAndWritesTheContractsCsv) {
  make_sequence(12);
  const ToolRun r = track("'" + path("seq/video.mp4") + "' --init '" + path("seq/init.json") + "' --out '" +
                          path("track.csv") + "' --overlay '" + path("overlay.mp4") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_track_csv(path("track.csv"));
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows[11].frame, 11);
  EXPECT_EQ(rows[0].vertices_in_image.size(), 113u);
  EXPECT_TRUE(std::filesystem::file_size(path("overlay.mp4")) > 0);
  const ToolRun e = run(CCA_EVAL_EXE, "'" + path("track.csv") + "' '" + path("seq/truth.csv") + "' --json");
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("\"lost_frames\": 0"), std::string::npos) << e.out;
}

TEST_F(CcaTrackCli, HelpExitsZero) {
  const ToolRun r = run(CCA_TRACK_EXE, "--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--init"), std::string::npos);
}

TEST_F(CcaTrackCli, BadInputFailsCleanly) {
  make_sequence(3);
  std::ofstream(path("not-json.json")) << "{ this is not json";
  std::ofstream(path("not-video.mp4")) << "hello";
  std::ofstream(path("wrong-type.json")) << R"({"pose": {"rx": "ten", "tz": 5}})";
  std::ofstream(path("outside.json")) << R"({"pose": {"tx": 40, "tz": 5}})";
  const std::string init = " --init '" + path("seq/init.json") + "'";
  const std::string video = "'" + path("seq/video.mp4") + "'";
  const std::string out = " --out '" + path("track.csv") + "'";
  const struct { std::string args, says; } cases[] = {
      {"'" + path("missing.mp4") + "'" + init + out, "does not exist"},
      {"'" + path("not-video.mp4") + "'" + init + out, "as a video"},
      {video + " --init '" + path("missing.json") + "'" + out, "cannot open INIT.json"},
      {video + " --init '" + path("not-json.json") + "'" + out, "not valid JSON"},
      {video + " --init '" + path("wrong-type.json") + "'" + out, "'pose.rx' must be a number"},
      {video + " --init '" + path("outside.json") + "'" + out, "outside the frame"},
      {video + init + " --out '" + path("no/such/folder/track.csv") + "'", "cannot write"},
      {video + init + out + " --backend metal", "not available"},
      {video + init + out + " --step 0", "step must be in (0, 1]"},
      {video + init + out + " --first-step 1.5", "first_step must be in (0, 1]"},
      {video + init + out + " --eyes-step -0.5", "eyes_step must be 0 or in (0, 1]"},
      {video + init + out + " --refine-scale 1", "refinement.scale must be in [0, 1)"},
      {video + init + out + " --predict -0.5", "motion_prediction must be in [0, 1]"},
      {video + init + out + " --region-correlation 1", "regions.min_correlation must be in (-1, 1)"},
  };
  const int before = file_count();
  for (const auto& c : cases) {
    const ToolRun r = track(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(file_count(), before) << c.args << " left a file behind";
  }
}

TEST_F(CcaTrackCli, AMissingModelIsReported) {
  make_sequence(2);
  const int before = file_count();
  const ToolRun r = run(CCA_TRACK_EXE, "'" + path("seq/video.mp4") + "' --init '" + path("seq/init.json") +
                                           "' --out '" + path("t.csv") + "' --model '" + path("missing.wfm") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(file_count(), before);
}

TEST_F(CcaTrackCli, UsageErrorsAreOneLine) {
  for (const std::string args : {"", "--variant 4 a.mp4 --init i.json --out o.csv", "--frames abc",
                                 "a.mp4 --init auto --out o.csv --init-pitch 100"}) {
    const ToolRun r = run(CCA_TRACK_EXE, args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("cca-track: error: ", 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace face
