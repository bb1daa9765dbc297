// --profile FILE.json on cca-bench and cca-track, run as a user would on
// lavapipe: the file is valid JSON with the documented keys
// (tools/common/shader_profile_output.h), the table goes to standard error,
// and asking for a profile of the CPU backend is one clear error line with
// no file left behind.
#include "../src/test_data.h"
#include "tool_runner.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>

namespace face {
namespace {

using testing::ToolRun;

class ProfileCli : public testing::ToolTest {
 protected:
  std::string model() const { return " --model '" + testing::model_path() + "'"; }
  nlohmann::json read_json(const std::string& name) const {
    std::ifstream in(path(name));
    return nlohmann::json::parse(in);  // throws (and fails the test) on invalid JSON
  }
  static int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

  // One run record: the keys and the invariants of every shader entry.
  static void check_run(const nlohmann::json& run, int streams, int frames) {
    EXPECT_EQ(run.at("backend"), "vulkan");
    EXPECT_NE(run.at("device").get<std::string>().find("llvmpipe"), std::string::npos) << run.at("device");
    EXPECT_EQ(run.at("streams"), streams);
    EXPECT_EQ(run.at("frames"), frames);
    const auto& frame = run.at("frame");
    EXPECT_GT(frame.at("min_ms").get<double>(), 0.0);
    EXPECT_LE(frame.at("min_ms").get<double>(), frame.at("median_ms").get<double>());
    EXPECT_LE(frame.at("median_ms").get<double>(), frame.at("max_ms").get<double>());
    std::set<std::string> shaders;
    for (const auto& s : run.at("shaders")) {
      shaders.insert(s.at("shader").get<std::string>());
      EXPECT_TRUE(s.at("stage").is_number_integer());
      EXPECT_TRUE(s.at("sfi").is_string());
      EXPECT_GT(s.at("dispatches").get<int>(), 0);
      EXPECT_EQ(s.at("frames"), frames);
      EXPECT_GT(s.at("min_ms").get<double>(), 0.0) << s;
      EXPECT_LE(s.at("min_ms").get<double>(), s.at("median_ms").get<double>()) << s;
      EXPECT_LE(s.at("median_ms").get<double>(), s.at("max_ms").get<double>()) << s;
      EXPECT_GE(s.at("total_ms").get<double>(), s.at("max_ms").get<double>()) << s;
    }
    EXPECT_EQ(shaders, (std::set<std::string>{"commit.comp", "step.comp", "solve.comp", "stats.comp", "finish.comp",
                                              "update_reference.comp"}));
    EXPECT_EQ(run.at("submits"), frames) << "one submit per frame";
    EXPECT_EQ(run.at("dispatches_per_submit"), 38.0);
  }
};

TEST_F(ProfileCli, BenchWritesOneRecordPerStreamCount) {
  const ToolRun r = run(CCA_BENCH_EXE, "--backend vulkan --streams 1,2 --frames 3 --sequence-frames 3 --profile '" +
                                           path("profile.json") + "'" + model());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("cca-bench profile, 2 streams"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("solve.comp"), std::string::npos) << r.err;
  const nlohmann::json profile = read_json("profile.json");
  EXPECT_EQ(profile.at("tool"), "cca-bench");
  EXPECT_EQ(profile.at("unit"), "ms");
  ASSERT_EQ(profile.at("runs").size(), 2u);
  check_run(profile.at("runs")[0], 1, 3);  // the profiled frames: min(--frames, 10)
  check_run(profile.at("runs")[1], 2, 3);
}

TEST_F(ProfileCli, TrackProfilesEveryTrackedFrame) {
  const ToolRun synth = run(CCA_SYNTH_EXE, model() + " --out '" + path("seq") + "' --frames 5 --seed 5");
  ASSERT_EQ(synth.status, 0) << synth.err;
  const ToolRun r = run(CCA_TRACK_EXE, "'" + path("seq/video.mp4") + "' --init '" + path("seq/init.json") +
                                           "' --out '" + path("track.csv") + "' --backend vulkan --profile '" +
                                           path("profile.json") + "'" + model());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("cca-track profile, 1 stream"), std::string::npos) << r.err;
  const nlohmann::json profile = read_json("profile.json");
  EXPECT_EQ(profile.at("tool"), "cca-track");
  ASSERT_EQ(profile.at("runs").size(), 1u);
  check_run(profile.at("runs")[0], 1, 4);  // frame 0 trains; 1..4 are tracked
}

TEST_F(ProfileCli, TheCpuBackendIsAClearError) {
  const ToolRun synth = run(CCA_SYNTH_EXE, model() + " --out '" + path("seq") + "' --frames 2 --seed 5");
  ASSERT_EQ(synth.status, 0) << synth.err;
  const int before = file_count();
  const ToolRun bench = run(CCA_BENCH_EXE, "--backend cpu --streams 1 --frames 1 --profile '" + path("p.json") + "'" +
                                               model());
  EXPECT_NE(bench.status, 0);
  EXPECT_EQ(lines(bench.err), 1) << bench.err;
  EXPECT_NE(bench.err.find("--profile needs the Vulkan backend"), std::string::npos) << bench.err;
  const ToolRun track = run(CCA_TRACK_EXE, "'" + path("seq/video.mp4") + "' --init '" + path("seq/init.json") +
                                               "' --out '" + path("track.csv") + "' --backend cpu --profile '" +
                                               path("p.json") + "'" + model());
  EXPECT_NE(track.status, 0);
  EXPECT_NE(track.err.find("--profile needs the Vulkan backend"), std::string::npos) << track.err;
  EXPECT_EQ(file_count(), before) << "a failed run left a file behind";
}

}  // namespace
}  // namespace face
