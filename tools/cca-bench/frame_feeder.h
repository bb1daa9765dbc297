#pragma once
// The decoder's part of a benchmark run, on a thread of its own: copies the
// next frame of every stream into the tracker's frame buffers (where a real
// decoder would write its output) while the device works on the current
// batch, so that the tracking thread's CPU time is the tracker's alone.
// One job at a time: start(), then wait() before the next start().

#include <opencv2/core.hpp>

#include <ctime>

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace face::tools {

class FrameFeeder {
 public:
  FrameFeeder();
  ~FrameFeeder();
  FrameFeeder(const FrameFeeder&) = delete;
  FrameFeeder& operator=(const FrameFeeder&) = delete;

  // Copies `source` into every one of `targets` (each of its size).
  void start(const cv::Mat& source, std::vector<cv::Mat>& targets);
  // Waits for the copies; rethrows what the thread threw.
  void wait();
  // CPU seconds the feeder thread has used so far (0 where its clock cannot be read).
  double cpu_seconds() const;

 private:
  void main_loop();

  std::mutex mutex_;
  std::condition_variable changed_;
  cv::Mat source_;  // a header: the pixels stay the caller's
  std::vector<cv::Mat>* targets_ = nullptr;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  clockid_t clock_{};
  bool clock_ok_ = false;
  std::thread thread_;  // last: started once the rest is set up
};

}  // namespace face::tools
