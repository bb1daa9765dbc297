// track_video with several faces and with --init auto's start, against
// cca-track's own TRACK.csv on the same cca-synth videos: the library's
// rows, written by track_csv, are cca-track's file byte for byte.
#include "cca_tracker/cca_tracker.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace ct = cca_tracker;

// Short and small: enough frames for searches (every 5) and the auto start's
// 25-frame fit (cca-synth's crossing needs 100 frames made; 40 are tracked).
constexpr int kFrames = 40;

class VideoFaces : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("cca_video_faces_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  // The videos, made on first use (ctest runs each test in a process of its own).
  static std::string two_faces() {
    if (!std::filesystem::exists(path("two")))
      run(std::string("'") + CCA_SYNTH_EXE + "' --out '" + path("two") + "' --faces 2 --scenario cross --frames 100" +
          " --width 400 --height 300 --face-px 100 --seed 3");
    return path("two/video.mp4");
  }
  static std::string one_face() {
    if (!std::filesystem::exists(path("one"))) run(std::string("'") + CCA_SYNTH_EXE + "' --out '" + path("one") + "' --frames 12 --seed 5");
    return path("one/video.mp4");
  }
  static void run(const std::string& command) {
    ASSERT_EQ(std::system((command + " >/dev/null 2>&1").c_str()), 0) << command;
  }
  // cca-track's TRACK.csv for `video` with `flags`, as bytes.
  static std::string cca_track(const std::string& video, const std::string& flags, const std::string& name) {
    const std::string out = path(name + ".csv");
    run(std::string("'") + CCA_TRACK_EXE + "' '" + video + "' --out '" + out + "' --backend cpu " + flags);
    std::ifstream in(out, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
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

  static inline std::filesystem::path dir_;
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
  for (const char* id : {"0", "1"}) {
    std::ifstream face(path("two/init_") + id + ".json");
    std::stringstream text;
    text << face.rdbuf();
    init << (id[0] == '0' ? "{\"faces\": [" : ", ") << text.str();
  }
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
}

}  // namespace
