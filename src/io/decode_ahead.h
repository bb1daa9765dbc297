#pragma once
// A FrameSource read on a thread of its own, a few frames ahead of the
// tracker: each frame is decoded, made grey, and queued. With several
// sources, each decodes on its own core while the tracker works, and the
// tracker takes whatever frames are ready (DecodeSignal says when one is).
//
// The queue is bounded. A file's decoder waits when it is full. A live
// source cannot wait (the camera goes on): to keep up, the oldest waiting
// frame is dropped instead, and stays in the queue as a marker so the caller
// can report the frame it could not track in time. Frame 0 is never dropped:
// the start is defined on it. A caller that wants
// every frame of a live source however late (a recording of a stream) says
// so, and then the source waits like a file.

#include "io/frame_source.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace face {

// Wakes a consumer of several decoders when any of them has news.
class DecodeSignal {
 public:
  void notify();
  // A count of the news so far: pass it to wait() to sleep until the next
  // (or at most `at_most`, so that the caller can look at other things).
  std::uint64_t count() const;
  void wait(std::uint64_t seen, std::chrono::milliseconds at_most = std::chrono::milliseconds(200)) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::uint64_t count_ = 0;
};

struct DecodedFrame {
  int index = 0;            // in the source, from 0
  double timestamp_s = 0;   // the source's
  bool dropped = false;     // a live frame dropped before it could be tracked (no images)
  cv::Mat bgr;              // empty unless colour was asked for
  cv::Mat grey;             // 8-bit
};

class DecodeAhead {
 public:
  // Starts decoding at once. `depth` frames at most wait in the queue;
  // `keep_colour` keeps each frame's BGR image too (for overlays);
  // `keep_up`: drop the oldest frames when the queue is full (default: for
  // live sources).
  DecodeAhead(std::unique_ptr<FrameSource> source, int depth, bool keep_colour, DecodeSignal* signal = nullptr,
              std::optional<bool> keep_up = std::nullopt);
  ~DecodeAhead();  // stops the decoder and joins it
  DecodeAhead(const DecodeAhead&) = delete;
  DecodeAhead& operator=(const DecodeAhead&) = delete;

  enum class Poll { kReady, kWaiting, kEnded };
  // The next frame if one is queued (kReady), else whether more may come.
  // Rethrows, once, the error that stopped the decoder.
  Poll poll(DecodedFrame& out);
  // Waits for the next frame; false at the end.
  bool next(DecodedFrame& out);
  // Asks the decoder to stop after the frame it is reading.
  void stop();

  // The source; its fields that change while decoding (frames_read) are
  // only meaningful after the end.
  const FrameSource& source() const { return *source_; }
  int dropped() const;
  // Whether it drops frames to keep up (see the constructor).
  bool keeps_up() const { return keep_up_; }
  // The decoder has stopped (end, error or stop()); frames may still be queued.
  bool finished() const;

 private:
  void decode();

  std::unique_ptr<FrameSource> source_;
  const std::size_t depth_;
  const bool keep_colour_;
  const bool keep_up_;
  DecodeSignal* signal_;
  mutable std::mutex mutex_;
  std::condition_variable room_, arrived_;
  std::deque<DecodedFrame> queue_;
  std::exception_ptr error_;
  bool ended_ = false, stopping_ = false;
  int dropped_ = 0;
  std::thread thread_;  // last: starts after everything it uses
};

}  // namespace face
