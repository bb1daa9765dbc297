#pragma once
// Every stream's frames in one host-visible buffer, read by the shaders as a
// uniform texel buffer, rows packed, in one of the FrameLayouts: once
// (bytes), twice one odd shift apart (pairs), or as the 2×2 neighbourhood
// of every pixel in a word (quads, built here).
//
// Each stream has two regions that take turns (double buffering): a batch
// reads one while the caller fills the other. With the bytes layout the
// caller can decode straight into the next region (next_buffer()), and
// nothing is copied; any other frame is copied in at the next flush. A frame
// set twice is copied once.

#include "backend/vulkan/growable_buffer.h"
#include "backend/vulkan/vulkan_options.h"
#include "face_interface.h"

#include <opencv2/core.hpp>

#include <array>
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
  // A frame of `size` in the region the next flush fills (mapped memory for
  // the bytes layout, else a host image copied in at the flush). Fixes the
  // stream's size: a new size, or a new stream's first frame, moves every
  // frame, and buffers handed out before then must not be used.
  cv::Mat next_buffer(VulkanContext& context, int stream, cv::Size size);
  // Copies the frames set since the last flush into their streams' next
  // regions (nothing for a frame already there) and makes those current.
  void flush(VulkanContext& context);
  // After a batch was submitted: the other regions are next.
  void advance() { next_ ^= 1; }

  // The slot record of `stream`'s current frame (throws if it never had one).
  shaders::FaceSlot slot(int stream) const;
  const GrowableBuffer& buffer() const { return buffer_; }
  FrameLayout layout() const { return layout_; }
  VkFormat texel_format() const;
  // Bytes the stream's frames take in the buffer (both regions; 0 before its first frame).
  std::uint64_t bytes(int stream) const;

 private:
  struct Frame {
    cv::Mat grey;               // the frame last set
    int width = 0, height = 0;  // of its regions in the buffer
    std::array<std::uint64_t, 2> offset{};  // of the two regions, in bytes
    std::uint32_t pair_shift = 0;
    int current = -1;           // the region holding `grey`; −1: none yet
    bool dirty = false;
    std::array<cv::Mat, 2> host;  // next_buffer()'s images for layouts other than bytes
  };
  std::uint64_t region_bytes(int width, int height) const;
  void relayout(VulkanContext& context);
  void copy_in(Frame& frame, int region) const;
  std::uint8_t* region_data(const Frame& frame, int region) const;

  FrameLayout layout_;
  GrowableBuffer buffer_;
  std::vector<Frame> frames_;
  bool relayout_ = false;
  int next_ = 0;
};

}  // namespace face::vulkan
