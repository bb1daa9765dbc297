#include "frame_feeder.h"

#include <pthread.h>
#include <time.h>

#include <stdexcept>

namespace face::tools {

FrameFeeder::FrameFeeder() : thread_([this] { main_loop(); }) {
  clock_ok_ = pthread_getcpuclockid(thread_.native_handle(), &clock_) == 0;
}

FrameFeeder::~FrameFeeder() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FrameFeeder::start(const cv::Mat& source, std::vector<cv::Mat>& targets) {
  {
    std::lock_guard lock(mutex_);
    if (busy_) throw std::logic_error("FrameFeeder::start while the last job runs");
    source_ = source;
    targets_ = &targets;
    busy_ = true;
  }
  changed_.notify_all();
}

void FrameFeeder::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

double FrameFeeder::cpu_seconds() const {
  timespec t{};
  if (!clock_ok_ || clock_gettime(clock_, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void FrameFeeder::main_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return busy_ || stopping_; });
    if (stopping_) return;
    lock.unlock();
    try {
      for (cv::Mat& target : *targets_) {
        if (target.size() != source_.size() || target.type() != source_.type())
          throw std::logic_error("a frame buffer of another size than the frame");
        source_.copyTo(target);
      }
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      busy_ = false;
      changed_.notify_all();
      continue;
    }
    lock.lock();
    busy_ = false;
    changed_.notify_all();
  }
}

}  // namespace face::tools
