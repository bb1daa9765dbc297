// vkc::testing's injected device loss: the next fence waits report
// VK_ERROR_DEVICE_LOST as a driver would, one per wait, then waits work again.
#include <string>

#include <gtest/gtest.h>

#include "vk/error.h"
#include "vk/fence.h"
#include "vk/testing.h"
#include "vk_test_fixture.h"

namespace {

class FaultInjectionTest : public vkc_test::VulkanTest {};

TEST_F(FaultInjectionTest, InjectedDeviceLossIsReportedByTheNextWaits) {
  vkc::Fence done(device(), "work done", /*signaled=*/true);
  const vkc::testing::ScopedDeviceLoss lose(2);
  for (int left = 1; left >= 0; --left) {
    try {
      done.wait("the injected loss");
      FAIL() << "the wait succeeded although the device was lost";
    } catch (const vkc::Error& e) {
      EXPECT_EQ(e.kind(), vkc::ErrorKind::kDeviceLost);
      EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST);
      const std::string message = e.what();
      EXPECT_NE(message.find("vkWaitForFences failed with VK_ERROR_DEVICE_LOST while waiting on fence 'work done'"),
                std::string::npos)
          << message;
      EXPECT_NE(message.find("injected by vkc::testing"), std::string::npos) << message;
    }
    EXPECT_EQ(vkc::testing::pending_device_losses(), left);
  }
  EXPECT_NO_THROW(done.wait("after the injected losses"));
}

TEST_F(FaultInjectionTest, ATimeoutIsNotTurnedIntoALoss) {
  vkc::Fence never(device(), "never submitted");
  const vkc::testing::ScopedDeviceLoss lose;
  try {
    never.wait("nothing", std::chrono::milliseconds(1));
    FAIL();
  } catch (const vkc::Error& e) {
    EXPECT_EQ(e.kind(), vkc::ErrorKind::kTimeout) << e.what();
  }
  EXPECT_EQ(vkc::testing::pending_device_losses(), 1) << "the loss is kept for a wait that completes";
}

TEST(FaultInjection, ScopedLossIsClearedOnExit) {
  {
    const vkc::testing::ScopedDeviceLoss lose(3);
    EXPECT_EQ(vkc::testing::pending_device_losses(), 3);
  }
  EXPECT_EQ(vkc::testing::pending_device_losses(), 0);
  vkc::testing::lose_device_at_next_waits(-4);
  EXPECT_EQ(vkc::testing::pending_device_losses(), 0);
}

}  // namespace
