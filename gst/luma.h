#pragma once
// A video frame's luma as the tracker's 8-bit grey image: GRAY8 as it is, the
// Y plane of I420 / NV12 as it is when full range, or expanded from video
// range (16-235) to 0-255 when the caps say so, which is what cca-track sees
// of the same video (FFmpeg converts it to BGR, full range, then to grey).

#include <cca_tracker/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccagst {

class LumaReader {
 public:
  explicit LumaReader(bool video_range = false);
  // A view of the plane, or of a copy expanded to full range; valid until
  // the next call or the plane's unmapping.
  cca_tracker::GreyImage read(const std::uint8_t* plane, int width, int height, std::ptrdiff_t stride);

 private:
  bool expand_;
  std::array<std::uint8_t, 256> full_range_{};  // video-range Y -> 0-255
  std::vector<std::uint8_t> expanded_;
};

}  // namespace ccagst
