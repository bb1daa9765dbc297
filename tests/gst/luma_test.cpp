// ccatrack's luma: GRAY8 and full-range Y read in place (stride kept), and
// video-range Y (16-235) expanded to 0-255 as FFmpeg's conversion to BGR
// does for a grey pixel: 255 (y - 16) / 219, rounded and clamped.
#include "luma.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ccagst {
namespace {

TEST(Luma, FullRangeIsReadInPlace) {
  std::vector<std::uint8_t> plane(5 * 3, 7);  // 3 rows of 4 pixels, stride 5
  LumaReader reader(false);
  const cca_tracker::GreyImage grey = reader.read(plane.data(), 4, 3, 5);
  EXPECT_EQ(grey.data, plane.data());
  EXPECT_EQ(grey.width, 4);
  EXPECT_EQ(grey.height, 3);
  EXPECT_EQ(grey.stride, 5);
}

TEST(Luma, VideoRangeIsExpandedRowByRow) {
  // Every Y value once, in rows of 16 with 3 bytes of padding that must not be read.
  constexpr int kWidth = 16, kHeight = 16, kStride = 19;
  std::vector<std::uint8_t> plane(kStride * kHeight, 0xAB);
  for (int y = 0; y < 256; ++y) plane[static_cast<size_t>((y / kWidth) * kStride + y % kWidth)] = static_cast<std::uint8_t>(y);
  LumaReader reader(true);
  const cca_tracker::GreyImage grey = reader.read(plane.data(), kWidth, kHeight, kStride);
  ASSERT_EQ(grey.stride, kWidth);
  for (int y = 0; y < 256; ++y) {
    const double expected = std::fmin(255, std::fmax(0, std::round((y - 16) * 255.0 / 219.0)));
    EXPECT_EQ(grey.data[y], expected) << "Y " << y;
  }
  EXPECT_EQ(grey.data[16], 0);
  EXPECT_EQ(grey.data[235], 255);
  EXPECT_EQ(grey.data[0], 0);
  EXPECT_EQ(grey.data[255], 255);
}

}  // namespace
}  // namespace ccagst
