#pragma once
// Runs a built tool as a user would, in a scratch folder that the test owns,
// and captures its exit status and output.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace face::testing {

// An environment (VAR=value ... for `env`) in which the Vulkan loader finds no
// driver: VK_ICD_FILENAMES for older loaders, VK_DRIVER_FILES for newer.
inline constexpr const char* kNoVulkanDriver =
    "VK_ICD_FILENAMES=/nonexistent/cca_no_icd.json VK_DRIVER_FILES=/nonexistent/cca_no_icd.json ";

struct ToolRun {
  int status = -1;  // exit status, -1 if killed
  std::string out, err;
};

// A tool's output as lines, as a terminal shows them: a progress line redrawn
// with '\r' keeps only its last state.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (char c : text) {
    if (c == '\r') line.clear();
    else if (c == '\n') lines.push_back(std::exchange(line, {}));
    else line += c;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

class ToolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cca_tool_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // `arguments` is pasted into a shell command line: quote paths with '…'.
  ToolRun run(const std::string& executable, const std::string& arguments) const {
    const auto out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string command = "'" + executable + "' " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    ToolRun r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
  }

  // cca-synth's sequence of `frames` frames in path("seq") (video, truth,
  // INIT.json), for the tests that track one; `extra` adds options.
  void make_sequence(const std::string& synth_exe, const std::string& model, int frames,
                     const std::string& extra = "--seed 5") const {
    const ToolRun r = run(synth_exe, "--model '" + model + "' --out '" + path("seq") + "' --frames " +
                                         std::to_string(frames) + " " + extra);
    ASSERT_EQ(r.status, 0) << r.err;
  }

  // Files in the scratch folder other than the captured output.
  int file_count() const {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) n += e.path().filename().string()[0] != '.';
    return n;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::filesystem::path dir_;
};

}  // namespace face::testing
