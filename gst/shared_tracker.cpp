#include "shared_tracker.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace ccagst {

std::shared_ptr<SharedTracker> SharedTracker::get(const TrackerConfig& config) {
  static std::mutex registry_mutex;
  static std::vector<std::pair<TrackerConfig, std::weak_ptr<SharedTracker>>> registry;
  std::lock_guard lock(registry_mutex);
  std::erase_if(registry, [](const auto& entry) { return entry.second.expired(); });
  for (const auto& [known, tracker] : registry)
    if (known == config)
      if (auto shared = tracker.lock()) return shared;
  auto made = std::make_shared<SharedTracker>(config);
  registry.emplace_back(config, made);
  return made;
}

namespace {

cca_tracker::Options options_of(const TrackerConfig& config) {
  cca_tracker::Options options;
  options.backend = config.backend;
  options.device = config.device;
  return options;
}

}  // namespace

SharedTracker::SharedTracker(const TrackerConfig& config)
    : tracker_(cca_tracker::Model(config.model), options_of(config)), backend_name_(tracker_.backend_name()) {}

int SharedTracker::start(const cca_tracker::Start& start, const cca_tracker::GreyImage& first,
                         cca_tracker::FrameResult& result) {
  std::unique_lock lock(mutex_);
  const int id = tracker_.add_stream(start, first);  // trains: the other streams wait meanwhile
  if (id != static_cast<int>(streams_.size())) throw cca_tracker::Error("ccatrack: internal: stream ids out of step");
  Stream& stream = streams_.emplace_back();
  const size_t row = static_cast<size_t>(first.width);
  const std::ptrdiff_t stride = first.stride ? first.stride : first.width;
  stream.last.resize(row * static_cast<size_t>(first.height));
  for (int y = 0; y < first.height; ++y) std::memcpy(stream.last.data() + row * y, first.data + stride * y, row);
  stream.last_image = {stream.last.data(), first.width, first.height, first.width};
  result = tracker_.latest(id);
  return id;
}

bool SharedTracker::every_live_stream_waiting() const {
  return std::all_of(streams_.begin(), streams_.end(), [](const Stream& s) { return !s.live || s.pending; });
}

void SharedTracker::run_batch() {
  std::vector<cca_tracker::GreyImage> frames;
  frames.reserve(streams_.size());
  for (Stream& s : streams_) {
    s.last_image.data = s.last.data();
    frames.push_back(s.pending ? *s.pending : s.last_image);
  }
  std::string error;
  std::vector<cca_tracker::FrameResult> results;
  try {
    results = tracker_.track(frames);
  } catch (const std::exception& e) {
    error = e.what();
  }
  for (size_t k = 0; k < streams_.size(); ++k) {
    Stream& s = streams_[k];
    if (!s.pending) continue;  // sat out: its result is dropped
    if (error.empty()) {
      s.result = std::move(results[k]);
      const cca_tracker::GreyImage& f = *s.pending;
      const std::ptrdiff_t stride = f.stride ? f.stride : f.width;
      for (int y = 0; y < f.height; ++y)
        std::memcpy(s.last.data() + static_cast<size_t>(f.width) * y, f.data + stride * y, static_cast<size_t>(f.width));
    }
    s.error = error;
    s.done = true;
    s.pending = nullptr;
  }
  gathering_ = false;
  batch_done_.notify_all();
}

cca_tracker::FrameResult SharedTracker::track(int stream, const cca_tracker::GreyImage& frame,
                                              std::chrono::milliseconds deadline) {
  std::unique_lock lock(mutex_);
  Stream& mine = streams_.at(static_cast<size_t>(stream));
  if (frame.width != mine.last_image.width || frame.height != mine.last_image.height)
    throw cca_tracker::Error("ccatrack: the frame size changed from " + std::to_string(mine.last_image.width) + "x" +
                             std::to_string(mine.last_image.height) + " to " + std::to_string(frame.width) + "x" +
                             std::to_string(frame.height));
  mine.pending = &frame;
  mine.done = false;
  if (!gathering_) {
    gathering_ = true;
    first_waiting_ = std::chrono::steady_clock::now();
  }
  const auto give_up = first_waiting_ + deadline;
  while (true) {
    // `streams_` may grow while this thread waits: look the stream up again.
    Stream& s = streams_[static_cast<size_t>(stream)];
    if (s.done) {
      if (!s.error.empty()) throw cca_tracker::Error(s.error);
      return s.result;
    }
    if (every_live_stream_waiting() || std::chrono::steady_clock::now() >= give_up) {
      run_batch();
      continue;
    }
    batch_done_.wait_until(lock, give_up);
  }
}

void SharedTracker::leave(int stream) {
  std::lock_guard lock(mutex_);
  streams_.at(static_cast<size_t>(stream)).live = false;
  batch_done_.notify_all();  // a batch may have been waiting for this stream alone
}

}  // namespace ccagst
