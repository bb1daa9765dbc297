#pragma once
// One cca_tracker::SourceTracker shared by every ccatrack element of a
// process that asks for the same model and backend: each element is a
// source (all its faces), and a frame of every source is one batch (one
// submit on a GPU), so a pipeline of 16 camera branches is one multi-stream
// tracker.
//
// Batching policy: an element's frame waits until every live source of the
// tracker has a frame waiting too, then whichever thread completes the set
// runs the batch and every waiting element gets its rows. A source that is
// late by more than the waiting element's deadline (ccatrack's
// batch-timeout) is not waited for: the batch runs without it (a subset
// batch), and its frame goes into a later one; its track never depends on
// timing. A source is live from its first frame (its training) until
// leave() (end of stream, element stopped).

#include <cca_tracker/cca_tracker.h>

#include <chrono>
#include <condition_variable>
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

  // Starts a new source on its first frame (read during the call only; its
  // faces are trained before it returns); returns the source's id and frame
  // 0's rows.
  int start(const cca_tracker::Start& start, const cca_tracker::GreyImage& first,
            const cca_tracker::VideoOptions& faces, cca_tracker::SourceRows& rows);
  // Source `source`'s next frame, which must stay valid until this returns;
  // blocks until it has been tracked in a batch (at most about `deadline`
  // waiting for the other sources). Throws cca_tracker::Error when the batch failed.
  cca_tracker::SourceRows track(int source, const cca_tracker::GreyImage& frame, double timestamp_s,
                                std::chrono::milliseconds deadline);
  // The source has ended: batches no longer wait for it.
  void leave(int source);

  const std::string& backend_name() const { return backend_name_; }

 private:
  struct Source {
    bool live = true;
    const cca_tracker::GreyImage* pending = nullptr;  // a frame waiting for its batch (the caller's)
    double timestamp_s = 0;
    bool done = false;                                 // its rows are in `result`
    std::string error;                                 // or why the batch failed
    cca_tracker::SourceRows result;
    int width = 0, height = 0;                         // of its first frame
  };
  bool every_live_source_waiting() const;
  void run_batch();  // with mutex_ held

  cca_tracker::SourceTracker tracker_;
  std::string backend_name_;
  std::mutex mutex_;
  std::condition_variable batch_done_;
  std::vector<Source> sources_;
  std::chrono::steady_clock::time_point first_waiting_{};  // when the batch being gathered got its first frame
  bool gathering_ = false;
};

}  // namespace ccagst
