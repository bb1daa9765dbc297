#pragma once
// A one-line progress display on standard error for long runs: frames done,
// frames per second and time left, redrawn at most a few times a second.

#include <chrono>
#include <cstdio>
#include <string>

namespace face::tools {

class Progress {
 public:
  Progress(std::string label, int total) : label_(std::move(label)), total_(total) {}
  ~Progress() { finish(); }

  void update(int done) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double fps = seconds > 0 ? done / seconds : 0.0;
    if (total_ > 0) {
      const double left = fps > 0 ? (total_ - done) / fps : 0.0;
      std::fprintf(stderr, "\r%s: %d/%d frames, %.1f fps, %.0f s left   ", label_.c_str(), done, total_, fps, left);
    } else {
      std::fprintf(stderr, "\r%s: %d frames, %.1f fps   ", label_.c_str(), done, fps);
    }
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

 private:
  std::string label_;
  int total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  bool drawn_ = false;
};

}  // namespace face::tools
