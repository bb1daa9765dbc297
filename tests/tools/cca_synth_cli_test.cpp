// cca-synth as a user runs it: outputs exist and parse, --help works, bad
// options fail with one line on standard error and leave nothing behind.

#include "../src/test_data.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace face {
namespace {

namespace fs = std::filesystem;
using testing::ToolRun;

class CcaSynthCli : public testing::ToolTest {
 protected:
  ToolRun run(const std::string& arguments) const {
    return ToolTest::run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' " + arguments);
  }

  static int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

  static int entries(const fs::path& folder) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(folder)) ++n;
    return n;
  }
};

TEST_F(CcaSynthCli, HelpExitsZero) {
  const ToolRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--max-yaw"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overlay"), std::string::npos);
}

TEST_F(CcaSynthCli, TenFramesGiveParsableOutputs) {
  const fs::path out = dir_ / "seq";
  const ToolRun r = run("--frames 10 --noise 2 --occlusion --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::is_regular_file(out / "video.mp4"));
  const auto rows = read_track_csv(out / "truth.csv");
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[9].frame, 9);
  EXPECT_EQ(rows[0].vertices_in_image.size(), 113u);
  const InitSpec init = read_init_json(out / "init.json");
  ASSERT_TRUE(init.vertices_2d.has_value());
  EXPECT_EQ(init.vertices_2d->size(), 113u);
  VideoReader video(out / "video.mp4");
  EXPECT_EQ(video.size(), cv::Size(360, 288));
  cv::Mat frame;
  int frames = 0;
  while (video.read(frame)) ++frames;
  EXPECT_EQ(frames, 10);
  EXPECT_EQ(entries(out), 3);  // no temporaries left

  // The overlay mode draws that truth back on the video.
  const ToolRun o =
      run("overlay '" + (out / "video.mp4").string() + "' '" + (out / "truth.csv").string() + "' '" +
          (dir_ / "overlay.avi").string() + "' --png-every 5 --png-dir '" + (dir_ / "png").string() + "'");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "overlay.avi"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "png" / "frame_000005.png"));
}

TEST_F(CcaSynthCli, BadOptionsFailWithOneLineAndNoFiles) {
  const fs::path out = dir_ / "never";
  for (const std::string& bad :
       {std::string("--frames -3"), std::string("--max-yaw 85"), std::string("--width 20"), std::string("--codec vp9"),
        std::string("--frames abc"), std::string("--bogus 1"), std::string("--texture-photo nothere.png")}) {
    const ToolRun r = run(bad + " --out '" + out.string() + "'");
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("cca-synth: error:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

TEST_F(CcaSynthCli, UnwritableOutFailsWithOneLine) {
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "x";
  const ToolRun r = run("--frames 3 --out '" + (file / "sub").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(entries(dir_), 1);  // only the file we made
}

// A landmarks68 INIT.json places the photo's mesh through the landmark fit;
// landmarks it cannot fit (68 copies of one point) fail with one line.
TEST_F(CcaSynthCli, PhotoInitLandmarksThatCannotBeFittedFailWithOneLine) {
  std::ofstream(dir_ / "init.json") << "{\"landmarks68\": [" << [] {
    std::string s;
    for (int i = 0; i < 68; ++i) s += std::string(i ? "," : "") + "[1,2]";
    return s;
  }() << "]}";
  cv::imwrite((dir_ / "photo.png").string(), cv::Mat(64, 64, CV_8UC3, cv::Scalar(90, 120, 200)));
  const ToolRun r = run("--frames 3 --texture-photo '" + (dir_ / "photo.png").string() + "' --texture-init '" +
                        (dir_ / "init.json").string() + "' --out '" + (dir_ / "out").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("cannot place the mesh"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace face
