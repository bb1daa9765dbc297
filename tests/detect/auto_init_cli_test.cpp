// cca-track --init auto as a user runs it: on a cca-synth sequence the
// detected face's frame-0 mesh lies near the truth; a face that comes into
// view later is found when it comes; a video with no face fails with an
// error line, a non-zero exit and no output file.
#include "../src/test_data.h"
#include "tool_runner.h"
#include "detect/detector_choice.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "synthetic_faces.h"

#include <gtest/gtest.h>

namespace face {
namespace {

using testing::ToolRun;

class AutoInitCli : public testing::ToolTest {
 protected:
  ToolRun track(const std::string& arguments) const {
    return run(CCA_TRACK_EXE, "--model '" + testing::model_path() + "' --backend cpu " + arguments);
  }
  void make_sequence(int frames) const { ToolTest::make_sequence(CCA_SYNTH_EXE, testing::model_path(), frames); }
  // Frame-0 mesh of a track against the truth, in face widths.
  testing::MeshError frame0_error(const std::string& track_csv) const {
    const auto rows = read_track_csv(path(track_csv));
    const auto truth = read_track_csv(path("seq/truth.csv"));
    EXPECT_FALSE(rows.empty());
    if (rows.empty()) return {1, 1};
    return testing::mesh_error(rows[0].vertices_in_image, truth.at(0).vertices_in_image);
  }
};

TEST_F(AutoInitCli, FindsTheSyntheticFaceAndTracksIt) {
  make_sequence(8);
  const ToolRun r = track("'" + path("seq/video.mp4") + "' --init auto --out '" + path("auto.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string detector = dlib_built_in() ? "dlib" : "haar";
  EXPECT_NE(r.err.find("face found in frame 0 of " + path("seq/video.mp4") + " by " + detector), std::string::npos)
      << r.err;
  EXPECT_EQ(read_track_csv(path("auto.csv")).size(), 8u);
  // Measured on this sequence (seed 5, 120 px): dlib rms 0.034, max 0.075 of
  // the face width (the bounds are those of detect_auto_init_test).
  const auto error = frame0_error("auto.csv");
  EXPECT_LT(error.rms, 0.09) << r.err;
  EXPECT_LT(error.max, 0.25) << r.err;
}

TEST_F(AutoInitCli, TheHaarDetectorCanBeChosen) {
  make_sequence(3);
  const ToolRun r = track("'" + path("seq/video.mp4") + "' --init auto --detector haar --out '" + path("haar.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("by haar"), std::string::npos) << r.err;
  // Measured: rms 0.024, max 0.046 of the face width (frontal, neutral frame 0).
  const auto error = frame0_error("haar.csv");
  EXPECT_LT(error.rms, 0.12) << r.err;
  EXPECT_LT(error.max, 0.25) << r.err;
}

TEST_F(AutoInitCli, AVideoWithoutAFaceFailsCleanly) {
  {
    AtomicVideoWriter blank(path("blank.avi"), 25.0, cv::Size(360, 288), VideoCodec::kMjpeg);
    for (int f = 0; f < 3; ++f) blank.write(cv::Mat(288, 360, CV_8UC3, cv::Scalar(90, 110, 120)));
    blank.commit();
  }
  const int before = file_count();
  for (const std::string detector : {"auto", "haar"}) {
    const ToolRun r = track("'" + path("blank.avi") + "' --init auto --detector " + detector + " --out '" +
                            path("t.csv") + "' --overlay '" + path("t.mp4") + "'");
    EXPECT_NE(r.status, 0) << detector;
    EXPECT_NE(r.err.find("no face in frame 0"), std::string::npos) << r.err;
    const std::vector<std::string> lines = testing::lines_of(r.err);
    ASSERT_FALSE(lines.empty()) << detector;
    EXPECT_NE(lines.back().find("error: --init auto: no face found in '" + path("blank.avi") + "'"), std::string::npos)
        << r.err;
    EXPECT_NE(lines.back().find("(searched at frame 0 and every 10 frames of its 3)"), std::string::npos) << r.err;
    EXPECT_EQ(file_count(), before) << detector << " left a file behind";
  }
}

// A face that is not in frame 0 (a title, a camera started before its user
// sat down) is looked for every --detect-every frames and tracked from the
// frame where it is found: no row before it, one for every frame after it.
TEST_F(AutoInitCli, AFaceThatComesLaterIsTrackedFromWhereItIsFound) {
  constexpr int kBlank = 7, kFace = 10, kEvery = 4;
  make_sequence(kFace);
  {
    VideoReader face(path("seq/video.mp4"));
    AtomicVideoWriter late(path("late.avi"), 25.0, face.size(), VideoCodec::kMjpeg);
    for (int f = 0; f < kBlank; ++f) late.write(cv::Mat(face.size(), CV_8UC3, cv::Scalar(90, 110, 120)));
    for (cv::Mat bgr; face.read(bgr);) late.write(bgr);
    late.commit();
  }
  const ToolRun r = track("'" + path("late.avi") + "' --init auto --detect-every " + std::to_string(kEvery) +
                          " --out '" + path("late.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("no face in frame 0 of " + path("late.avi")), std::string::npos) << r.err;
  const auto rows = read_track_csv(path("late.csv"));
  const auto truth = read_track_csv(path("seq/truth.csv"));
  // Searched at frames 0, 4 and 8: the face (from frame 7 on) is found at 8.
  constexpr int kFound = 8;
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kBlank + kFace - kFound)) << r.err;
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k].frame, kFound + static_cast<int>(k));
  // As close to the truth as a start found in frame 0 (the bounds of FindsTheSyntheticFaceAndTracksIt).
  for (const std::size_t k : {std::size_t{0}, rows.size() - 1}) {
    const auto error = testing::mesh_error(rows[k].vertices_in_image,
                                           truth.at(static_cast<std::size_t>(rows[k].frame - kBlank)).vertices_in_image);
    EXPECT_LT(error.rms, 0.09) << "frame " << rows[k].frame;
    EXPECT_LT(error.max, 0.25) << "frame " << rows[k].frame;
  }
}

TEST_F(AutoInitCli, AnUnknownDetectorIsAUsageError) {
  const ToolRun r = track("a.mp4 --init auto --detector sonar --out t.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--detector"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace face
