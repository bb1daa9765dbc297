#pragma once
// A fixed pool of worker threads for data-parallel loops over streams: run()
// splits [0, count) into chunks that the workers (the calling thread is one of
// them) take in turn, and returns when all are done. Chunks are taken, not
// assigned, so that a worker slowed down by another process on a shared
// machine does not hold the others up.
//
// The threads start in the constructor and are joined in the destructor. An
// exception thrown by the task on any worker stops the hand-out of further
// chunks and is rethrown by run() once every worker has stopped (the first
// one, when several throw). One caller at a time; the task must not call
// run() on the same pool.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace face {

class ThreadPool {
 public:
  // worker is 0 .. workers() − 1 (0: the calling thread), for per-worker
  // scratch; the task handles items [begin, end).
  using Task = std::function<void(int worker, std::size_t begin, std::size_t end)>;

  // workers ≥ 1; workers − 1 threads are started (none for 1).
  explicit ThreadPool(int workers);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int workers() const { return static_cast<int>(threads_.size()) + 1; }
  void run(std::size_t count, const Task& task);

 private:
  void thread_main(int worker);
  void take_chunks(int worker);
  void stop_and_join();

  std::mutex mutex_;
  std::condition_variable work_ready_, work_done_;
  // The current loop, written under mutex_ before generation_ moves on.
  const Task* task_ = nullptr;
  std::size_t count_ = 0, chunk_ = 1;
  std::atomic<std::size_t> next_{0};
  std::uint64_t generation_ = 0;
  int threads_busy_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;  // last: started once the rest is set up
};

}  // namespace face
