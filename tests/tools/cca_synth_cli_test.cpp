// cca-synth as a user runs it: outputs exist and parse, --help works, bad
// options fail with one line on standard error and leave nothing behind.

#include "../src/test_data.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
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

TEST_F(CcaSynthCli, TwoFacesGiveTruthPerFaceAndAnInitEach) {
  const fs::path out = dir_ / "two";
  const ToolRun r = run("--faces 2 --frames 100 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 faces, scenario cross"), std::string::npos) << r.out;
  for (const char* name : {"video.mp4", "truth.csv", "init.json", "init_0.json", "init_1.json"})
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  EXPECT_EQ(entries(out), 5);
  VideoReader video(out / "video.mp4");
  EXPECT_EQ(video.size(), cv::Size(640, 480));  // the several-face default
  const auto rows = read_track_csv(out / "truth.csv");
  ASSERT_EQ(rows.size(), 200u);  // both faces in view throughout
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].frame, static_cast<int>(k / 2));
    EXPECT_EQ(rows[k].face_id, static_cast<int>(k % 2));
    EXPECT_GT(rows[k].visible_fraction, 0.0f);
    EXPECT_LE(rows[k].visible_fraction, 1.0f);
  }
  const InitSpec init1 = read_init_json(out / "init_1.json");
  ASSERT_TRUE(init1.vertices_2d.has_value());
  EXPECT_LT(((*init1.vertices_2d)[0] - rows[1].vertices_in_image[0]).norm(), 1e-3f);

  // The overlay mode draws both faces, each in its id's colour (0 green, 1 light blue).
  const ToolRun o = run("overlay '" + (out / "video.mp4").string() + "' '" + (out / "truth.csv").string() + "' '" +
                        (dir_ / "overlay.avi").string() + "' --png-every 50 --png-dir '" + (dir_ / "png").string() + "'");
  ASSERT_EQ(o.status, 0) << o.err;
  const cv::Mat drawn = cv::imread((dir_ / "png" / "frame_000050.png").string());
  ASSERT_FALSE(drawn.empty());
  const auto pixels_near = [&](cv::Scalar bgr) {
    cv::Mat near;
    cv::inRange(drawn, bgr - cv::Scalar::all(25), bgr + cv::Scalar::all(25), near);
    return cv::countNonZero(near);
  };
  EXPECT_GT(pixels_near(cv::Scalar(80, 255, 80)), 300);
  EXPECT_GT(pixels_near(cv::Scalar(255, 200, 60)), 300);
}

TEST_F(CcaSynthCli, AGivenFrameSizeWinsOverTheSeveralFaceDefault) {
  const fs::path out = dir_ / "wide";
  const ToolRun r = run("--faces 3 --scenario still --frames 2 --width 800 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(VideoReader(out / "video.mp4").size(), cv::Size(800, 480));
  EXPECT_EQ(read_track_csv(out / "truth.csv").size(), 6u);
}

TEST_F(CcaSynthCli, BadFaceCountsAndScenariosFailWithOneLineAndNoFiles) {
  const fs::path out = dir_ / "never";
  for (const std::string& bad :
       {std::string("--faces 0"), std::string("--faces 4"), std::string("--faces two"), std::string("--scenario walk"),
        std::string("--scenario cross"), std::string("--faces 2 --scenario none"), std::string("--faces 2 --frames 50"),
        std::string("--faces 3 --frames 120"), std::string("--faces 3 --scenario still --frames 3 --width 360 --height 288")}) {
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
