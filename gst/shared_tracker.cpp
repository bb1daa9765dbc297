#include "shared_tracker.h"

#include <algorithm>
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
                         const cca_tracker::VideoOptions& faces, cca_tracker::SourceRows& rows) {
  std::unique_lock lock(mutex_);
  rows = tracker_.add_source(start, first, faces);  // trains: the other sources wait meanwhile
  if (rows.source != static_cast<int>(sources_.size())) throw cca_tracker::Error("ccatrack: internal: source ids out of step");
  Source& source = sources_.emplace_back();
  source.width = first.width;
  source.height = first.height;
  return rows.source;
}

bool SharedTracker::every_live_source_waiting() const {
  return std::all_of(sources_.begin(), sources_.end(), [](const Source& s) { return !s.live || s.pending; });
}

void SharedTracker::run_batch() {
  std::vector<cca_tracker::SourceFrame> frames;  // only the sources with a frame: the others sit out
  for (size_t k = 0; k < sources_.size(); ++k)
    if (const Source& s = sources_[k]; s.pending)
      frames.push_back({static_cast<int>(k), cv::Mat(), *s.pending, s.timestamp_s});
  std::string error;
  std::vector<cca_tracker::SourceRows> results;
  try {
    results = tracker_.track(frames);
  } catch (const std::exception& e) {
    error = e.what();
  }
  for (size_t i = 0; i < frames.size(); ++i) {
    Source& s = sources_[static_cast<size_t>(frames[i].source)];
    if (error.empty()) s.result = std::move(results[i]);
    s.error = error;
    s.done = true;
    s.pending = nullptr;
  }
  gathering_ = false;
  batch_done_.notify_all();
}

cca_tracker::SourceRows SharedTracker::track(int source, const cca_tracker::GreyImage& frame, double timestamp_s,
                                             std::chrono::milliseconds deadline) {
  std::unique_lock lock(mutex_);
  Source& mine = sources_.at(static_cast<size_t>(source));
  if (frame.width != mine.width || frame.height != mine.height)
    throw cca_tracker::Error("ccatrack: the frame size changed from " + std::to_string(mine.width) + "x" +
                             std::to_string(mine.height) + " to " + std::to_string(frame.width) + "x" +
                             std::to_string(frame.height));
  mine.pending = &frame;
  mine.timestamp_s = timestamp_s;
  mine.done = false;
  if (!gathering_) {
    gathering_ = true;
    first_waiting_ = std::chrono::steady_clock::now();
  }
  const auto give_up = first_waiting_ + deadline;
  while (true) {
    // `sources_` may grow while this thread waits: look the source up again.
    Source& s = sources_[static_cast<size_t>(source)];
    if (s.done) {
      if (!s.error.empty()) throw cca_tracker::Error(s.error);
      return std::move(s.result);
    }
    if (every_live_source_waiting() || std::chrono::steady_clock::now() >= give_up) {
      run_batch();
      continue;
    }
    batch_done_.wait_until(lock, give_up);
  }
}

void SharedTracker::leave(int source) {
  std::lock_guard lock(mutex_);
  sources_.at(static_cast<size_t>(source)).live = false;
  batch_done_.notify_all();  // a batch may have been waiting for this source alone
}

}  // namespace ccagst
