#include "backend/thread_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace face {

ThreadPool::ThreadPool(int workers) {
  if (workers < 1) throw std::invalid_argument("a thread pool needs at least 1 worker, got " + std::to_string(workers));
  try {
    for (int w = 1; w < workers; ++w) threads_.emplace_back([this, w] { thread_main(w); });
  } catch (...) {
    stop_and_join();  // the threads already started would otherwise terminate the program
    throw;
  }
}

ThreadPool::~ThreadPool() { stop_and_join(); }

void ThreadPool::stop_and_join() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

void ThreadPool::run(std::size_t count, const Task& task) {
  if (count == 0) return;
  if (threads_.empty() || count == 1) {
    task(0, 0, count);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = count;
    // About four chunks per worker: small enough to even out a worker that
    // another process slows down, large enough that taking one costs nothing.
    chunk_ = std::max<std::size_t>(1, count / (4 * static_cast<std::size_t>(workers())));
    next_.store(0);
    error_ = nullptr;
    threads_busy_ = static_cast<int>(threads_.size());
    ++generation_;
  }
  work_ready_.notify_all();
  take_chunks(0);
  std::unique_lock lock(mutex_);
  work_done_.wait(lock, [this] { return threads_busy_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::thread_main(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    take_chunks(worker);
    const std::lock_guard lock(mutex_);
    if (--threads_busy_ == 0) work_done_.notify_one();
  }
}

void ThreadPool::take_chunks(int worker) {
  for (;;) {
    const std::size_t begin = next_.fetch_add(chunk_);
    if (begin >= count_) return;
    try {
      (*task_)(worker, begin, std::min(begin + chunk_, count_));
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      next_.store(count_);  // no more chunks for anyone
      return;
    }
  }
}

}  // namespace face
