#include "track/training_workers.h"

#include <stdexcept>
#include <string>

namespace face {

TrainingWorkers::TrainingWorkers(int threads) {
  if (threads < 1) throw std::invalid_argument("training needs at least 1 thread, not " + std::to_string(threads));
  threads_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { thread_main(); });
}

TrainingWorkers::~TrainingWorkers() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    jobs_.clear();
  }
  queued_.notify_all();
  for (std::thread& t : threads_) t.join();
}

std::future<TrainedFace> TrainingWorkers::queue(Job job) {
  std::packaged_task<TrainedFace(TrainingScratch&)> task(std::move(job));
  std::future<TrainedFace> result = task.get_future();
  {
    const std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(task));
  }
  queued_.notify_one();
  return result;
}

void TrainingWorkers::thread_main() {
  TrainingScratch scratch;  // the thread's, for every job it runs
  for (;;) {
    std::packaged_task<TrainedFace(TrainingScratch&)> task;
    {
      std::unique_lock lock(mutex_);
      queued_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      task = std::move(jobs_.front());
      jobs_.pop_front();
    }
    task(scratch);  // what the job throws goes into its future
  }
}

}  // namespace face
