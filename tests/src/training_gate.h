#pragma once
// Holds a training back without any timing: MultiTracker's training hook
// waits at the gate until the test opens it. The hook shares the gate, so
// either may outlive the other; OpenAtExit opens it when the test ends (also
// on a failed assertion), declared after the tracker so that it runs before
// the tracker joins its training threads.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

namespace face::testing {

class Gate {
 public:
  // A hook that holds the trainings of stream `held` (every stream: −1) at the gate.
  static std::function<void(int)> hook(const std::shared_ptr<Gate>& gate, int held = -1) {
    return [gate, held](int stream) {
      if (held < 0 || stream == held) gate->wait();
    };
  }
  void wait() {
    std::unique_lock lock(mutex_);
    ++waiting_;
    changed_.notify_all();
    changed_.wait(lock, [&] { return open_; });
  }
  // Until a training waits at the gate (it has started).
  void wait_for_waiter() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return waiting_ > 0; });
  }
  void open() {
    const std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int waiting_ = 0;
  bool open_ = false;
};

struct OpenAtExit {
  std::shared_ptr<Gate> gate;
  ~OpenAtExit() { gate->open(); }
};

}  // namespace face::testing
