#pragma once
// Every stream's frames in one host-visible buffer, read by the shaders as a
// uniform texel buffer, rows packed, in one of the FrameLayouts: once
// (bytes), twice one odd shift apart (pairs), or as the 2×2 neighbourhood
// of every pixel in a word (quads, built here).
//
// Each stream has two regions that take turns (double buffering): a batch
// reads the one holding the stream's current frame while the caller fills
// the other. Per stream, so a stream that sits out batches keeps its frame
// and never has it handed out for writing. With the bytes layout the caller
// can decode straight into the next region (next_buffer()), and nothing is
// copied; any other frame is copied in at the next flush. A frame set twice
// is copied once.
//
// Streams' regions are appended, never moved within the buffer: when it has
// to grow, the current frames are copied into the larger one and the old
// buffer stays alive while a batch may run on it or a region handed out from
// it may still be filled, so streams can be added while others track.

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
  // A frame of `size` in the region the stream's next frame goes to (mapped
  // memory for the bytes layout, else a host image copied in at the flush),
  // valid until the stream's next frame is flushed, even when the buffer
  // grows meanwhile. Fixes the stream's size: a new size gets new regions
  // (the old ones stay unused).
  cv::Mat next_buffer(VulkanContext& context, int stream, cv::Size size);
  // Copies the frames set since the last flush into their streams' next
  // regions (nothing for a frame already there) and makes those current.
  void flush(VulkanContext& context);
  // After a batch's flush, with no batch running: frees the buffers the
  // frames have grown out of, except those a region handed out by
  // next_buffer() and not flushed since lies in.
  void release_outgrown();

  // The slot record of `stream`'s current frame (throws if it never had one).
  shaders::FaceSlot slot(int stream) const;
  const GrowableBuffer& buffer() const { return buffer_; }
  FrameLayout layout() const { return layout_; }
  VkFormat texel_format() const;
  // Bytes the stream's frames take in the buffer (both regions; 0 before its first frame).
  std::uint64_t bytes(int stream) const;

 private:
  struct Frame {
    // The frame last set: after its flush, for the bytes layout, a view of
    // its region; else the caller's image (alive until the next set()).
    cv::Mat grey;
    int width = 0, height = 0;  // of its regions in the buffer
    bool placed = false;        // has regions of that size
    std::array<std::uint64_t, 2> offset{};  // of the two regions, in bytes
    std::uint32_t pair_shift = 0;
    int current = -1;           // the region holding `grey`; −1: none yet
    bool dirty = false;
    std::array<cv::Mat, 2> host;  // next_buffer()'s images for layouts other than bytes
    std::uint64_t handed_out = 0;  // bytes layout: generation of the buffer next_buffer() last gave a region of
    int next() const { return current == 0 ? 1 : 0; }
  };
  std::uint64_t region_bytes(int width, int height) const;
  // Two regions of the frame's size at the end of the buffer.
  void place(VulkanContext& context, Frame& frame);
  // Room for end_ bytes; every current frame comes along into a new buffer.
  void grow(VulkanContext& context);
  void copy_in(Frame& frame, int region) const;
  std::uint8_t* region_data(const Frame& frame, int region) const;

  FrameLayout layout_;
  GrowableBuffer buffer_;
  std::vector<Frame> frames_;
  std::uint64_t end_ = 0;  // bytes of the buffer given to regions
  struct Outgrown {
    std::uint64_t generation;
    vkc::Buffer buffer;
  };
  std::vector<Outgrown> outgrown_;
};

}  // namespace face::vulkan
