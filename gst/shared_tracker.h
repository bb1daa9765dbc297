#pragma once
// One cca_tracker::Tracker shared by every ccatrack element of a process that
// asks for the same model and backend: each element is a stream, and a frame
// of every stream is one batch (one submit on a GPU), so a pipeline of 16
// camera branches is one multi-stream tracker.
//
// Batching policy: an element's frame waits until every live stream of the
// tracker has a frame waiting too, then whichever thread completes the set
// runs the batch and every waiting element gets its result. A stream that is
// late by more than the waiting element's deadline (ccatrack's batch-timeout)
// is not waited for: the batch runs without new frames from it; it is given
// its last frame again and that result is dropped (the public Tracker
// advances every stream together), so only then does a late stream's track
// depend on timing. A stream is live from its first frame (its training)
// until leave() (end of stream, element stopped); ended streams are fed their
// last frame likewise.

#include <cca_tracker/cca_tracker.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ccagst {

// What makes trackers shareable: elements asking for the same values share one.
struct TrackerConfig {
  std::string model;    // candide3.wfm path; empty: the locator
  std::string backend;  // auto, cpu, vulkan
  std::string device;   // Vulkan device index or name part
  bool operator==(const TrackerConfig&) const = default;
};

class SharedTracker {
 public:
  // The process's tracker for `config`, created on first use (loads the model,
  // opens the backend; throws cca_tracker::Error) and freed with its last user.
  static std::shared_ptr<SharedTracker> get(const TrackerConfig& config);

  explicit SharedTracker(const TrackerConfig& config);
  SharedTracker(const SharedTracker&) = delete;
  SharedTracker& operator=(const SharedTracker&) = delete;

  // Trains a new stream on its first frame (read during the call only);
  // returns the stream's id and frame 0's result.
  int start(const cca_tracker::Start& start, const cca_tracker::GreyImage& first, cca_tracker::FrameResult& result);
  // Stream `stream`'s next frame, which must stay valid until this returns;
  // blocks until it has been tracked in a batch (at most about `deadline`
  // waiting for the other streams). Throws cca_tracker::Error when the batch failed.
  cca_tracker::FrameResult track(int stream, const cca_tracker::GreyImage& frame, std::chrono::milliseconds deadline);
  // The stream has ended: batches no longer wait for it.
  void leave(int stream);

  const std::string& backend_name() const { return backend_name_; }

 private:
  struct Stream {
    bool live = true;
    const cca_tracker::GreyImage* pending = nullptr;  // a frame waiting for its batch (the caller's)
    bool done = false;                                 // its result is in `result`
    std::string error;                                 // or why the batch failed
    cca_tracker::FrameResult result;
    std::vector<std::uint8_t> last;  // a copy of its last frame, for batches it sits out
    cca_tracker::GreyImage last_image;
  };
  bool every_live_stream_waiting() const;
  void run_batch();  // with mutex_ held

  cca_tracker::Tracker tracker_;
  std::string backend_name_;
  std::mutex mutex_;
  std::condition_variable batch_done_;
  std::vector<Stream> streams_;
  std::chrono::steady_clock::time_point first_waiting_{};  // when the batch being gathered got its first frame
  bool gathering_ = false;
};

}  // namespace ccagst
