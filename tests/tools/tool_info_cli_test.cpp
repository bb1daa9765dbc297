// What a user of the tools expects before any work: --version on every tool
// ("<tool> <project version>", exit 0, whatever options are required).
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

}  // namespace
}  // namespace face
