#include "track_loop.h"

#include "stop_request.h"

namespace face::tools {

void track_all(std::vector<std::unique_ptr<VideoJob>>& jobs, MultiTracker& tracker, DecodeSignal& signal,
               const std::function<void(int)>& progress) {
  std::vector<StreamFrame> batch;
  std::vector<VideoJob*> batched;  // the jobs in the batch, in order
  std::vector<std::size_t> first;  // where each one's streams start in the batch
  for (;;) {
    if (StopRequest::requested()) return;
    // Taken before looking, so that a frame decoded meanwhile wakes the wait below.
    const std::uint64_t seen = signal.count();
    batch.clear();
    batched.clear();
    first.clear();
    bool running = false;
    VideoJob* training = nullptr;
    for (const std::unique_ptr<VideoJob>& job : jobs) {
      if (!job->has_frame()) {
        running |= job->running();
        continue;
      }
      running = true;
      bool waits = false;
      std::vector<StreamFrame> streams = job->streams_to_track(waits);
      if (waits) {
        training = job.get();
        continue;
      }
      batched.push_back(job.get());
      first.push_back(batch.size());
      batch.insert(batch.end(), streams.begin(), streams.end());
    }
    if (!running) return;
    if (batched.empty()) {
      // Nothing to track: wait for a model if that is what holds a file up,
      // else for the decoders.
      if (!training) {
        signal.wait(seen);
        continue;
      }
      try {
        tracker.wait_ready(*training->training_stream());
      } catch (const std::exception& e) {
        training->fail(std::string("training failed: ") + e.what());
      }
      continue;
    }
    std::vector<TrackedFrame> results;
    if (!batch.empty()) results = tracker.track(batch);
    int done = 0;
    for (std::size_t k = 0; k < batched.size(); ++k) {
      const std::size_t end = k + 1 < batched.size() ? first[k + 1] : batch.size();
      batched[k]->finish_frame(std::span<const TrackedFrame>(results).subspan(first[k], end - first[k]));
    }
    for (const std::unique_ptr<VideoJob>& job : jobs) done += job->frames_done();
    progress(done);
  }
}

}  // namespace face::tools
