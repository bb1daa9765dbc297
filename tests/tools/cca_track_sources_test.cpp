// cca-track on the inputs users point it at, checked against tracking the
// same frames from a file: an image folder gives the same TRACK.csv as the
// video it was exported from; a video served over TCP on the loopback
// interface (ffmpeg) gives the same poses; --out - streams JSON lines while
// the stream plays, one per frame, parsed as they arrive; Ctrl-C on a live
// run keeps the rows so far; and a broken input among three ends alone.
#include "../src/test_data.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

namespace face {
namespace {

using testing::ToolRun;

class TrackSources : public testing::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    const ToolRun r = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("seq") +
                                             "' --frames 20 --seed 7");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  std::string track_arguments(const std::string& input, const std::string& out,
                              const std::string& init = "seq/init.json") const {
    return "--model '" + testing::model_path() + "' '" + input + "' --init '" + path(init) + "' --out " +
           (out == "-" ? std::string("-") : "'" + out + "'") + " --backend cpu";
  }
  ToolRun track(const std::string& input, const std::string& out) const {
    return run(CCA_TRACK_EXE, track_arguments(input, out));
  }
  // The columns after the timestamp of every row (a source's clock may differ).
  static std::vector<std::string> without_timestamps(const std::string& csv) {
    std::vector<std::string> rows;
    std::stringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      const auto first = line.find(','), second = line.find(',', first + 1);
      rows.push_back(line.substr(0, first) + line.substr(second));
    }
    return rows;
  }
  static bool ffmpeg_available() { return std::system("ffmpeg -version >/dev/null 2>&1") == 0; }
};

TEST_F(TrackSources, AnImageFolderTracksAsTheVideoItCameFrom) {
  std::filesystem::create_directories(path("frames"));
  VideoReader video(path("seq/video.mp4"));
  cv::Mat frame;
  for (int i = 0; video.read(frame); ++i) ASSERT_TRUE(cv::imwrite(path(cv::format("frames/%04d.png", i)), frame));
  ASSERT_EQ(track(path("seq/video.mp4"), path("video.csv")).status, 0);
  const ToolRun folder = track(path("frames"), path("folder.csv"));
  ASSERT_EQ(folder.status, 0) << folder.err;
  // Same frames, same fps (25): the same file, timestamps included.
  EXPECT_EQ(slurp(path("folder.csv")), slurp(path("video.csv")));
  const ToolRun pattern = track(path("frames/%04d.png"), path("pattern.csv"));
  ASSERT_EQ(pattern.status, 0) << pattern.err;
  EXPECT_EQ(slurp(path("pattern.csv")), slurp(path("video.csv")));
}

// A free TCP port on the loopback interface (bound, then released).
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof a;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &length);
  ::close(s);
  return ntohs(a.sin_port);
}

// Whether something listens on 127.0.0.1:port (from /proc, without connecting:
// ffmpeg's listening server takes one connection only).
bool listening(int port) {
  std::ifstream tcp("/proc/net/tcp");
  char wanted[32];
  std::snprintf(wanted, sizeof wanted, "0100007F:%04X", port);
  for (std::string line; std::getline(tcp, line);)
    if (line.find(wanted) != std::string::npos && line.find(" 0A ") != std::string::npos) return true;
  return false;
}

// ffmpeg serving `video` once over TCP, in real time when `realtime`.
class TcpServer {
 public:
  TcpServer(const std::string& video, int port, bool realtime) {
    const std::string command = std::string("exec ffmpeg -loglevel error ") + (realtime ? "-re " : "") + "-i '" + video +
                                "' -c copy -f mpegts 'tcp://127.0.0.1:" + std::to_string(port) + "?listen=1'";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (int k = 0; k < 100 && !listening(port); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ~TcpServer() {
    if (running()) ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  bool running() const { return ::waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
};

TEST_F(TrackSources, AVideoServedOverTcpTracksAsTheFile) {
  if (!ffmpeg_available()) GTEST_SKIP() << "no ffmpeg to serve the video";
  ASSERT_EQ(track(path("seq/video.mp4"), path("video.csv")).status, 0);
  const int port = free_port();
  TcpServer server(path("seq/video.mp4"), port, /*realtime=*/false);
  ASSERT_TRUE(listening(port)) << "ffmpeg did not start serving";
  // Every frame, however late (a live source otherwise drops what the tracker cannot keep up with).
  const ToolRun r = run(CCA_TRACK_EXE, track_arguments("tcp://127.0.0.1:" + std::to_string(port), path("tcp.csv")) +
                                           " --no-keep-up");
  ASSERT_EQ(r.status, 0) << r.err;
  // The same H.264 frames, decoded alike: the same rows but for the stream's clock.
  EXPECT_EQ(without_timestamps(slurp(path("tcp.csv"))), without_timestamps(slurp(path("video.csv"))));
}

TEST_F(TrackSources, ALiveSourceThatOutrunsTheTrackerStillHasARowPerFrame) {
  if (!ffmpeg_available()) GTEST_SKIP() << "no ffmpeg to serve the video";
  const int port = free_port();
  TcpServer server(path("seq/video.mp4"), port, /*realtime=*/false);  // as fast as it goes
  ASSERT_TRUE(listening(port)) << "ffmpeg did not start serving";
  const ToolRun r = track("tcp://127.0.0.1:" + std::to_string(port), path("tcp.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  // However many frames were dropped (or came before the model was trained): one row each, in order.
  const auto rows = read_track_csv(path("tcp.csv"));
  ASSERT_EQ(rows.size(), 20u) << r.err;
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k].frame, static_cast<int>(k));
}

TEST_F(TrackSources, JsonLinesArriveWhileTheStreamPlays) {
  if (!ffmpeg_available()) GTEST_SKIP() << "no ffmpeg to serve the video";
  const int port = free_port();
  const ToolRun longer = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("long") +
                                                "' --frames 150 --seed 7");
  ASSERT_EQ(longer.status, 0) << longer.err;
  // 150 frames at 25 fps: 6 s, time enough for a slow (sanitized) start.
  TcpServer server(path("long/video.mp4"), port, /*realtime=*/true);
  ASSERT_TRUE(listening(port)) << "ffmpeg did not start serving";
  const std::string command = "'" + std::string(CCA_TRACK_EXE) + "' " +
                              track_arguments("tcp://127.0.0.1:" + std::to_string(port), "-", "long/init.json") +
                              " --no-keep-up 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> out(::popen(command.c_str(), "r"), ::pclose);
  ASSERT_TRUE(out);
  std::vector<nlohmann::json> lines;
  bool first_while_playing = false;
  char buffer[1 << 16];
  while (std::fgets(buffer, sizeof buffer, out.get())) {
    if (lines.empty()) first_while_playing = server.running();
    lines.push_back(nlohmann::json::parse(buffer));
  }
  ASSERT_EQ(lines.size(), 150u);
  EXPECT_TRUE(first_while_playing) << "the first line came only after the stream had ended";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    EXPECT_EQ(lines[k].at("frame"), static_cast<int>(k));
    EXPECT_EQ(lines[k].at("face_id"), 0);
    EXPECT_EQ(lines[k].at("x").size(), 113u);
  }
  const auto truth = read_track_csv(path("long/truth.csv"));
  EXPECT_NEAR(lines.back().at("pose_Ry").get<double>(), truth.back().state[1], 1.5);
}

TEST_F(TrackSources, StoppingALiveRunKeepsTheRowsSoFar) {
  if (!ffmpeg_available()) GTEST_SKIP() << "no ffmpeg to serve the video";
  const ToolRun longer = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("long") +
                                                "' --frames 250 --seed 7");
  ASSERT_EQ(longer.status, 0) << longer.err;
  const int port = free_port();
  TcpServer server(path("long/video.mp4"), port, /*realtime=*/true);  // 10 s
  ASSERT_TRUE(listening(port)) << "ffmpeg did not start serving";
  const std::string command = "exec '" + std::string(CCA_TRACK_EXE) + "' " +
                              track_arguments("tcp://127.0.0.1:" + std::to_string(port), path("stopped.csv"),
                                              "long/init.json") +
                              " 2>'" + path("stopped.err") + "'";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Ctrl-C once it tracks (its start line is out: the faces are trained and
  // the stop handler set), never while it is still starting up, however slow
  // the machine (sanitizers) is.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (slurp(path("stopped.err")).find("at the start") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ::kill(pid, SIGINT);
  int status = -1;
  ::waitpid(pid, &status, 0);
  const std::string err = slurp(path("stopped.err"));
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 0) << err;
  EXPECT_NE(err.find("stopped"), std::string::npos) << err;
  const auto rows = read_track_csv(path("stopped.csv"));
  EXPECT_GT(rows.size(), 10u) << "about 2 s of rows before the stop";
  EXPECT_LT(rows.size(), 250u) << "the stream was stopped before its end";
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k].frame, static_cast<int>(k));
}

TEST_F(TrackSources, ABrokenInputAmongThreeEndsAlone) {
  // An AVI cut to half its bytes (its frames before the cut still decode), and a file that does not exist.
  const ToolRun avi = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("avi") +
                                             "' --frames 20 --seed 7 --codec mjpeg");
  ASSERT_EQ(avi.status, 0) << avi.err;
  const auto size = std::filesystem::file_size(path("avi/video.avi"));
  {
    std::ifstream in(path("avi/video.avi"), std::ios::binary);
    std::vector<char> bytes(size / 2);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(path("cut.avi"), std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  const ToolRun r = run(CCA_TRACK_EXE, "--model '" + testing::model_path() + "' '" + path("seq/video.mp4") + "' '" +
                                           path("missing.mp4") + "' '" + path("cut.avi") + "' --init '" +
                                           path("seq/init.json") + "' --out '" + path("a.csv") + "' '" + path("b.csv") +
                                           "' '" + path("c.csv") + "' --backend cpu");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("missing.mp4' does not exist; nothing written for it"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("b.csv")));
  EXPECT_EQ(read_track_csv(path("a.csv")).size(), 20u) << "the good video is tracked to its end";
  ASSERT_TRUE(std::filesystem::exists(path("c.csv"))) << r.err;
  const auto cut_rows = read_track_csv(path("c.csv")).size();
  EXPECT_GT(cut_rows, 2u);
  EXPECT_LT(cut_rows, 20u);
  EXPECT_NE(r.err.find("cut.avi' ended after " + std::to_string(cut_rows) + " of the 20 frames"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace face
