// track_video with several faces and with --init auto's start, against
// cca-track's own TRACK.csv on the same cca-synth videos: the library's
// rows, written by track_csv, are cca-track's file byte for byte.
#include "cca_tracker/cca_tracker.h"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "error_of.h"
#include "tool_runner.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace {

namespace ct = cca_tracker;

// Short and small: enough frames for searches (every 5) and the auto start's
// 25-frame fit (cca-synth's crossing needs 100 frames made; 40 are tracked).
constexpr int kFrames = 40;

// Each test in a scratch folder of its own (ctest runs each in a process of
// its own too), making only the videos it uses.
class VideoFaces : public face::testing::ToolTest {
 protected:
  void synth(const std::string& name, const std::string& options) const {
    const face::testing::ToolRun r = run(CCA_SYNTH_EXE, "--out '" + path(name) + "' " + options);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  std::string two_faces() const {
    if (!std::filesystem::exists(path("two")))
      synth("two", "--faces 2 --scenario cross --frames 100 --width 320 --height 240 --face-px 80 --seed 8");
    return path("two/video.mp4");
  }
  std::string one_face() const {
    if (!std::filesystem::exists(path("one"))) synth("one", "--frames 12 --seed 5");
    return path("one/video.mp4");
  }
  // cca-track's TRACK.csv for `video` with `flags`, as bytes.
  std::string cca_track(const std::string& video, const std::string& flags, const std::string& name) const {
    const std::string out = path(name + ".csv");
    const face::testing::ToolRun r = run(CCA_TRACK_EXE, "'" + video + "' --out '" + out + "' --backend cpu " + flags);
    EXPECT_EQ(r.status, 0) << r.err;
    return slurp(out);
  }
  static ct::Options cpu() {
    ct::Options o;
    o.backend = "cpu";
    return o;
  }
  static const ct::Model& model() {
    static const ct::Model m;
    return m;
  }
};

TEST_F(VideoFaces, TwoCrossingFacesGiveCcaTracksFile) {
  const std::string video = two_faces();
  const std::string expected = cca_track(video, "--init auto --max-faces 2 --detect-every 5 --frames 40", "two");
  ct::VideoOptions options;
  options.max_frames = kFrames;
  options.max_faces = 2;
  options.detect_every = 5;
  const ct::VideoTrack track = ct::track_video(video, ct::Start::automatic(), model(), cpu(), options);
  EXPECT_EQ(track.frame_count, kFrames);
  EXPECT_EQ(track.face_count, 2);
  std::set<int> ids;
  for (const ct::FrameResult& r : track.frames) ids.insert(r.face_id);
  EXPECT_EQ(ids, (std::set<int>{0, 1}));
  EXPECT_EQ(ct::track_csv(track), expected);
}

TEST_F(VideoFaces, AnInitFileOfTwoFacesGivesCcaTracksFile) {
  const std::string video = two_faces();
  // One INIT.json of both faces, from cca-synth's init_<id>.json.
  std::ofstream init(path("two/both.json"));
  for (const char* id : {"0", "1"}) init << (id[0] == '0' ? "{\"faces\": [" : ", ") << slurp(path("two/init_") + id + ".json");
  init << "]}\n";
  init.close();
  const std::string expected = cca_track(video, "--init '" + path("two/both.json") + "' --max-faces 2 --frames 40", "both");
  ct::VideoOptions options;
  options.max_frames = kFrames;
  options.max_faces = 2;
  const ct::VideoTrack track = ct::track_video(video, ct::Start::init_file(path("two/both.json")), model(), cpu(), options);
  EXPECT_EQ(track.face_count, 2);
  EXPECT_EQ(ct::track_csv(track), expected);
  // More faces than max_faces is an error that says so.
  try {
    ct::track_video(video, ct::Start::init_file(path("two/both.json")), model(), cpu(), 2);
    ADD_FAILURE() << "two faces taken with max_faces 1";
  } catch (const ct::Error& e) {
    EXPECT_NE(std::string(e.what()).find("more than --max-faces 1"), std::string::npos) << e.what();
  }
}

TEST_F(VideoFaces, AutoStartFitsTheFirstFramesAsCcaTrackDoes) {
  const std::string video = one_face();
  const std::string expected = cca_track(video, "--init auto", "auto");
  const ct::VideoTrack track = ct::track_video(video, ct::Start::automatic(), model(), cpu(), ct::VideoOptions{});
  EXPECT_EQ(track.face_count, 1);
  EXPECT_EQ(ct::track_csv(track), expected);
  // Frame 0 alone is another start (cca-track --init-frames 1), and the same bytes again.
  ct::VideoOptions frame0;
  frame0.init_frames = 1;
  const std::string frame0_expected = cca_track(video, "--init auto --init-frames 1", "auto1");
  EXPECT_EQ(ct::track_csv(ct::track_video(video, ct::Start::automatic(), model(), cpu(), frame0)), frame0_expected);
  EXPECT_NE(frame0_expected, expected);
  // A pitch held by a prior (cca-track --init-pitch 8 --init-pitch-sigma 0.2,
  // e.g. scripts/pitch_by_appearance.py's answer): the same bytes, and the
  // start at that pitch, away from where the landmarks put it.
  ct::VideoOptions held;
  held.init_pitch_deg = 8;
  held.init_pitch_sigma_deg = 0.2f;
  const ct::VideoTrack held_track = ct::track_video(video, ct::Start::automatic(), model(), cpu(), held);
  EXPECT_EQ(ct::track_csv(held_track), cca_track(video, "--init auto --init-pitch 8 --init-pitch-sigma 0.2", "pitch"));
  EXPECT_NEAR(held_track.frames.at(0).pose[0], 8.0f, 0.5f);
  EXPECT_GT(std::abs(track.frames.at(0).pose[0] - 8.0f), 3.0f) << "the plain start is elsewhere";
}

// One face that comes into view after frame 0: looked for every detect_every
// frames, and the same rows as cca-track's from where it is found.
TEST_F(VideoFaces, AFaceThatComesLaterGivesCcaTracksFile) {
  const std::string face = one_face();
  const std::string video = path("late.avi");
  {
    cv::VideoCapture in(face);
    ASSERT_TRUE(in.isOpened());
    cv::Mat bgr;
    ASSERT_TRUE(in.read(bgr));
    cv::VideoWriter out(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, bgr.size());
    ASSERT_TRUE(out.isOpened());
    for (int f = 0; f < 5; ++f) out.write(cv::Mat(bgr.size(), CV_8UC3, cv::Scalar(90, 110, 120)));
    do out.write(bgr);
    while (in.read(bgr));
  }
  const std::string expected = cca_track(video, "--init auto --detect-every 3", "late");
  ct::VideoOptions options;
  options.detect_every = 3;
  const ct::VideoTrack track = ct::track_video(video, ct::Start::automatic(), model(), cpu(), options);
  EXPECT_EQ(track.face_count, 1);
  ASSERT_FALSE(track.frames.empty());
  EXPECT_EQ(track.frames.front().frame, 6);  // searched at 0 and 3 (blank), found at 6
  EXPECT_EQ(track.frames.size(), 17u - 6u);
  EXPECT_EQ(ct::track_csv(track), expected);
}

TEST_F(VideoFaces, SourcesFedApartGetTheirOwnRowsAsTrackVideo) {
  // Two sources of one SourceTracker: a video of two faces fed every round,
  // a video of one face only every other round (a subset batch without it),
  // then the rest of its frames. Each gets the rows track_video gives it alone.
  const std::string two = two_faces(), one = one_face();
  ct::VideoOptions faces;
  faces.max_faces = 2;
  faces.max_frames = 20;
  const ct::VideoTrack two_alone = ct::track_video(two, ct::Start::init_file(path("two/init.json")), model(), cpu(), faces);
  const ct::VideoTrack one_alone = ct::track_video(one, ct::Start::init_file(path("one/init.json")), model(), cpu(), 12);
  auto frames_of = [](const std::string& video, int count) {
    std::vector<cv::Mat> out;
    cv::VideoCapture capture(video);
    for (cv::Mat f; static_cast<int>(out.size()) < count && capture.read(f);) out.push_back(f.clone());
    return out;
  };
  const std::vector<cv::Mat> a = frames_of(two, 20), b = frames_of(one, 12);
  ASSERT_EQ(a.size(), 20u);
  ASSERT_EQ(b.size(), 12u);

  ct::SourceTracker sources(model(), cpu());
  std::vector<ct::FrameResult> rows_a, rows_b;
  auto keep = [](std::vector<ct::FrameResult>& into, const ct::SourceRows& rows) {
    into.insert(into.end(), rows.faces.begin(), rows.faces.end());
  };
  keep(rows_a, sources.add_source(ct::Start::init_file(path("two/init.json")), a[0], faces));
  keep(rows_b, sources.add_source(ct::Start::init_file(path("one/init.json")), b[0]));
  EXPECT_EQ(sources.source_count(), 2);
  std::size_t next_b = 1;
  for (std::size_t f = 1; f < a.size(); ++f) {
    std::vector<ct::SourceFrame> batch{{0, a[f], {}, static_cast<double>(f) / 25.0}};
    if (f % 2 == 0 && next_b < b.size()) batch.push_back({1, b[next_b++], {}, 0});
    const std::vector<ct::SourceRows> rows = sources.track(batch);
    ASSERT_EQ(rows.size(), batch.size());
    EXPECT_EQ(rows[0].frame, static_cast<int>(f));
    keep(rows_a, rows[0]);
    if (rows.size() > 1) keep(rows_b, rows[1]);
  }
  for (; next_b < b.size(); ++next_b) {
    const ct::SourceFrame frame{1, b[next_b], {}, 0};
    keep(rows_b, sources.track(std::span<const ct::SourceFrame>(&frame, 1)).front());
  }
  auto expect_same = [](const std::vector<ct::FrameResult>& got, const std::vector<ct::FrameResult>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].frame, want[k].frame) << k;
      EXPECT_EQ(got[k].face_id, want[k].face_id) << k;
      EXPECT_EQ(got[k].success, want[k].success) << k;
      EXPECT_EQ(got[k].pose, want[k].pose) << "row " << k;
      EXPECT_EQ(got[k].animation, want[k].animation) << "row " << k;
    }
  };
  expect_same(rows_a, two_alone.frames);
  expect_same(rows_b, one_alone.frames);
  EXPECT_EQ(sources.face_count(0), 2);
  // Misuse is a clear error.
  const ct::SourceFrame twice[] = {{1, b[0], {}, 0}, {1, b[0], {}, 0}};
  try {
    sources.track(twice);
    ADD_FAILURE() << "a source listed twice was taken";
  } catch (const ct::Error& e) {
    EXPECT_NE(std::string(e.what()).find("listed twice"), std::string::npos) << e.what();
  }
}

TEST_F(VideoFaces, BadVideoOptionsNameTheField) {
  ct::VideoOptions options;
  options.max_faces = 0;
  try {
    ct::track_video(path("none.mp4"), ct::Start::automatic(), model(), cpu(), options);  // checked first
    ADD_FAILURE() << "max_faces 0 taken";
  } catch (const ct::Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_faces"), std::string::npos) << e.what();
  }
  ct::VideoOptions pitch;
  pitch.init_pitch_deg = 95;
  std::string said = ct::testing::error_of([&] { pitch.check(); });
  EXPECT_NE(said.find("VideoOptions::init_pitch_deg must be in [-90, 90]"), std::string::npos) << said;
  pitch = {};
  pitch.init_pitch_sigma_deg = -1;
  said = ct::testing::error_of([&] { pitch.check(); });
  EXPECT_NE(said.find("VideoOptions::init_pitch_sigma_deg must be 0 or more"), std::string::npos) << said;
}

}  // namespace
