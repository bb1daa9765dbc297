// cca-track's Vulkan failures as a user meets them: a device name that does
// not exist, and no Vulkan driver at all (the loader pointed at a missing
// ICD file). Each is one error line naming what is wrong, a non-zero exit
// and no output file; --backend auto without a driver falls back to the CPU.
#include "../src/test_data.h"
#include "io/track_csv.h"
#include "tool_runner.h"

#include <gtest/gtest.h>

namespace face {
namespace {

using testing::ToolRun;

using testing::kNoVulkanDriver;

class CcaTrackVulkanCli : public testing::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    const ToolRun r = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("seq") +
                                             "' --frames 3 --seed 4");
    ASSERT_EQ(r.status, 0) << r.err;
    before_ = file_count();
  }
  // cca-track on the sequence with `options`, under `environment` (VAR=value ...).
  ToolRun track(const std::string& options, const std::string& environment = "") const {
    return run("env", environment + "'" + CCA_TRACK_EXE + "' --model '" + testing::model_path() + "' '" +
                          path("seq/video.mp4") + "' --init '" + path("seq/init.json") + "' --out '" +
                          path("track.csv") + "' " + options);
  }
  // Non-zero, the last line is the only error line, it says `what`, nothing written.
  void expect_clean_failure(const ToolRun& r, const std::string& what) const {
    EXPECT_NE(r.status, 0) << r.err;
    const std::size_t at = r.err.find("cca-track: error: ");
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_EQ(at, r.err.rfind("error:") - 11) << "one error line:\n" << r.err;
    EXPECT_EQ(r.err.find('\n', at), r.err.size() - 1) << "the error is the last line:\n" << r.err;
    EXPECT_NE(r.err.find(what, at), std::string::npos) << r.err;
    EXPECT_EQ(file_count(), before_) << "left a file behind";
  }
  int before_ = 0;
};

TEST_F(CcaTrackVulkanCli, AnUnknownDeviceNamesTheDevicesThatExist) {
  const ToolRun r = track("--backend vulkan --device nonexistent");
  expect_clean_failure(r, "nonexistent");
  const std::string error = r.err.substr(r.err.find("cca-track: error: "));
  EXPECT_NE(error.find("llvmpipe"), std::string::npos) << "lists the devices there are: " << error;
}

TEST_F(CcaTrackVulkanCli, NoVulkanDriverIsAClearError) {
  const ToolRun r = track("--backend vulkan", kNoVulkanDriver);
  expect_clean_failure(r, "no Vulkan device found");
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << "the loader's own message is not repeated:\n" << r.err;
}

TEST_F(CcaTrackVulkanCli, AutoWithoutADriverFallsBackToTheCpu) {
  const ToolRun r = track("--backend auto --frames 2", kNoVulkanDriver);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("backend cpu"), std::string::npos) << r.err;
  EXPECT_EQ(read_track_csv(path("track.csv")).size(), 2u);
}

}  // namespace
}  // namespace face
