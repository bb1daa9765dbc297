// What a user of the tools expects before any work: --version on every tool
// ("<tool> <project version>", exit 0, whatever options are required), and
// cca-track --list-devices on lavapipe and without any Vulkan driver.
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <vector>

namespace face {
namespace {

namespace fs = std::filesystem;
using testing::ToolRun;

std::vector<std::string> tool_executables() {
  std::vector<std::string> out;
  std::stringstream list(CCA_TOOL_EXES);
  for (std::string exe; std::getline(list, exe, ',');) out.push_back(exe);
  return out;
}

class ToolInfoCli : public testing::ToolTest {};

TEST_F(ToolInfoCli, EveryToolPrintsItsNameAndTheProjectVersion) {
  const std::vector<std::string> tools = tool_executables();
  ASSERT_EQ(tools.size(), 6u) << CCA_TOOL_EXES;
  ASSERT_TRUE(std::regex_match(CCA_PROJECT_VERSION, std::regex(R"(\d+\.\d+\.\d+)"))) << CCA_PROJECT_VERSION;
  for (const std::string& exe : tools) {
    const std::string name = fs::path(exe).filename().string();
    const ToolRun r = run(exe, "--version");
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, name + " " + CCA_PROJECT_VERSION + "\n") << name;
    EXPECT_EQ(r.err, "") << name;
    EXPECT_EQ(file_count(), 0) << name << " wrote a file";
  }
}

TEST_F(ToolInfoCli, ListDevicesShowsLavapipeWithoutAnythingElseOnTheCommandLine) {
  const ToolRun r = run(CCA_TRACK_EXE, "--list-devices");
  ASSERT_EQ(r.status, 0) << r.err;
  // "#0 llvmpipe (LLVM 15.0.6, 256 bits) [cpu, Vulkan 1.3.230, ...]": index, name, type.
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"((^|\n)#\d+ llvmpipe[^\n]* \[cpu, Vulkan \d)"))) << r.out;
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_EQ(r.err, "");
}

TEST_F(ToolInfoCli, ListDevicesWithoutADriverIsOneErrorLine) {
  const ToolRun r = run("env", std::string(testing::kNoVulkanDriver) + "'" + CCA_TRACK_EXE + "' --list-devices");
  EXPECT_NE(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("cca-track: error: no Vulkan", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line:\n" << r.err;
}

}  // namespace
}  // namespace face
