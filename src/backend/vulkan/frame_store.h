#pragma once
// Every stream's current frame in one host-visible buffer, read by the
// shaders as a uniform texel buffer, rows packed, in one of the
// FrameLayouts: once (bytes), twice one odd shift apart (pairs), or as the
// 2×2 neighbourhood of every pixel in a word (quads, built here).
// Frames are copied in at the next call (flush), not in set_frame, so that
// a frame set twice is copied once.

#include "backend/vulkan/growable_buffer.h"
#include "backend/vulkan/vulkan_options.h"
#include "face_interface.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace face::vulkan {

class FrameStore {
 public:
  explicit FrameStore(FrameLayout layout);

  void add_stream();
  // `grey` is 8-bit grey, at least 2×2 and less than 65536 on a side; it
  // must stay alive and unchanged until the next set() or flush().
  void set(int stream, const cv::Mat& grey);
  // Copies the frames set since the last flush (all of them when a frame's
  // size changed, which moves every frame in the buffer).
  void flush(VulkanContext& context);

  // The slot record of `stream`'s frame (throws if it never had one).
  shaders::FaceSlot slot(int stream) const;
  const GrowableBuffer& buffer() const { return buffer_; }
  FrameLayout layout() const { return layout_; }
  VkFormat texel_format() const;
  // Bytes the stream's frame takes in the buffer (0 before its first frame).
  std::uint64_t bytes(int stream) const;

 private:
  struct Frame {
    cv::Mat grey;
    int width = 0, height = 0;  // of the frame laid out in the buffer
    std::uint64_t offset = 0;   // in bytes
    std::uint32_t pair_shift = 0;
    bool dirty = false;
  };
  std::uint64_t region_bytes(int width, int height) const;
  void copy_in(Frame& frame) const;

  FrameLayout layout_;
  GrowableBuffer buffer_;
  std::vector<Frame> frames_;
  bool relayout_ = false;
};

}  // namespace face::vulkan
