#include "io/decode_ahead.h"

#include "io/video.h"

#include <stdexcept>
#include <utility>

namespace face {

void DecodeSignal::notify() {
  {
    std::lock_guard lock(mutex_);
    ++count_;
  }
  changed_.notify_all();
}

std::uint64_t DecodeSignal::count() const {
  std::lock_guard lock(mutex_);
  return count_;
}

void DecodeSignal::wait(std::uint64_t seen, std::chrono::milliseconds at_most) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, at_most, [&] { return count_ != seen; });
}

DecodeAhead::DecodeAhead(std::unique_ptr<FrameSource> source, int depth, bool keep_colour, DecodeSignal* signal,
                         std::optional<bool> keep_up)
    : source_(std::move(source)), depth_(static_cast<std::size_t>(depth)), keep_colour_(keep_colour),
      keep_up_(source_ && keep_up.value_or(source_->live())), signal_(signal) {
  if (!source_) throw std::invalid_argument("DecodeAhead needs a source");
  if (depth < 1) throw std::invalid_argument("DecodeAhead needs a queue of at least 1 frame");
  thread_ = std::thread([this] { decode(); });
}

DecodeAhead::~DecodeAhead() {
  stop();
  thread_.join();
}

void DecodeAhead::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  room_.notify_all();
}

int DecodeAhead::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

bool DecodeAhead::finished() const {
  std::lock_guard lock(mutex_);
  return ended_;
}

void DecodeAhead::decode() {
  for (int index = 0;; ++index) {
    DecodedFrame frame;
    frame.index = index;
    try {
      SourceFrame read;
      if (!source_->read(read)) break;
      frame.timestamp_s = read.timestamp_s;
      to_grey(read.bgr, frame.grey);
      if (keep_colour_) frame.bgr = std::move(read.bgr);
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      break;
    }
    std::unique_lock lock(mutex_);
    if (keep_up_) {
      // The oldest frame still waiting gives way (a marker stays in its place),
      // but never frame 0: the start (INIT.json, the automatic one) is defined
      // on it, and a tracker slow to begin must still find it.
      std::size_t waiting = 0;
      for (const DecodedFrame& f : queue_) waiting += !f.dropped;
      for (DecodedFrame& f : queue_) {
        if (waiting < depth_) break;
        if (f.dropped || f.index == 0) continue;
        f.dropped = true;
        f.bgr.release();
        f.grey.release();
        --waiting;
        ++dropped_;
      }
    } else {
      room_.wait(lock, [&] { return stopping_ || queue_.size() < depth_; });
    }
    if (stopping_) break;
    queue_.push_back(std::move(frame));
    lock.unlock();
    arrived_.notify_all();
    if (signal_) signal_->notify();
  }
  {
    std::lock_guard lock(mutex_);
    ended_ = true;
  }
  arrived_.notify_all();
  if (signal_) signal_->notify();
}

DecodeAhead::Poll DecodeAhead::poll(DecodedFrame& out) {
  std::lock_guard lock(mutex_);
  if (!queue_.empty()) {
    out = std::move(queue_.front());
    queue_.pop_front();
    room_.notify_all();
    return Poll::kReady;
  }
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return ended_ ? Poll::kEnded : Poll::kWaiting;
}

bool DecodeAhead::next(DecodedFrame& out) {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      arrived_.wait(lock, [&] { return !queue_.empty() || ended_; });
    }
    const Poll p = poll(out);
    if (p != Poll::kWaiting) return p == Poll::kReady;
  }
}

}  // namespace face
