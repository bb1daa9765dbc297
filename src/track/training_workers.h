#pragma once
// Background threads that train faces while the caller goes on tracking:
// jobs run in the order they were queued, each on whichever of the threads
// is free, and hand their TrainedFace (or what they threw) back through a
// std::future, so a failure surfaces on the thread that asks for the result.
//
// The destructor drops the jobs that have not started (their futures then
// report a broken promise) and joins the threads after the running ones end.

#include "train/trained_face.h"

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

namespace face {

class TrainingWorkers {
 public:
  explicit TrainingWorkers(int threads);  // threads ≥ 1
  ~TrainingWorkers();
  TrainingWorkers(const TrainingWorkers&) = delete;
  TrainingWorkers& operator=(const TrainingWorkers&) = delete;

  // `job` must own (or outlive the workers with) everything it reads. It is
  // handed its thread's TrainingScratch, which outlives the job.
  using Job = std::function<TrainedFace(TrainingScratch&)>;
  std::future<TrainedFace> queue(Job job);
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  void thread_main();

  std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<std::packaged_task<TrainedFace(TrainingScratch&)>> jobs_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;  // last: started once the rest is set up
};

}  // namespace face
