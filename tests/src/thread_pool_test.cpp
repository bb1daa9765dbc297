// The stream thread pool of src/backend: every item handled exactly once by
// a worker in range, errors on any thread reaching the caller, and the pool
// usable again afterwards.
#include "backend/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace face {
namespace {

TEST(ThreadPool, HandsOutEveryItemExactlyOnce) {
  for (int workers : {1, 2, 3, 5}) {
    ThreadPool pool(workers);
    EXPECT_EQ(pool.workers(), workers);
    for (std::size_t count : {0u, 1u, 2u, 7u, 64u, 1001u}) {
      std::vector<std::atomic<int>> seen(count);
      std::atomic<bool> worker_out_of_range{false};
      pool.run(count, [&](int worker, std::size_t begin, std::size_t end) {
        if (worker < 0 || worker >= workers) worker_out_of_range = true;
        for (std::size_t i = begin; i < end; ++i) ++seen[i];
      });
      EXPECT_FALSE(worker_out_of_range) << workers << " workers, " << count << " items";
      for (std::size_t i = 0; i < count; ++i)
        ASSERT_EQ(seen[i].load(), 1) << "item " << i << " of " << count << ", " << workers << " workers";
    }
  }
}

TEST(ThreadPool, UsesMoreThanTheCallingThread) {
  ThreadPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> other_thread{false};
  // The caller's chunks wait until another thread has taken one (bounded, so a broken pool fails instead of hanging).
  pool.run(64, [&](int, std::size_t, std::size_t) {
    if (std::this_thread::get_id() != caller) {
      other_thread = true;
      return;
    }
    for (int k = 0; k < 2000 && !other_thread; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  EXPECT_TRUE(other_thread);
}

TEST(ThreadPool, AnExceptionOnAWorkerThreadReachesTheCaller) {
  ThreadPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> thrown{false};
  auto task = [&](int worker, std::size_t, std::size_t) {
    if (std::this_thread::get_id() != caller) {
      EXPECT_NE(worker, 0);
      thrown = true;
      throw std::runtime_error("from a worker thread");
    }
    for (int k = 0; k < 2000 && !thrown; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  try {
    pool.run(64, task);
    ADD_FAILURE() << "run() returned normally";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "from a worker thread");
  }
  // Still usable, and the old error is gone.
  std::atomic<int> items{0};
  EXPECT_NO_THROW(pool.run(10, [&](int, std::size_t b, std::size_t e) { items += static_cast<int>(e - b); }));
  EXPECT_EQ(items.load(), 10);
}

TEST(ThreadPool, AnExceptionOnTheCallingThreadStopsTheLoop) {
  ThreadPool single(1);
  EXPECT_THROW(single.run(10, [](int, std::size_t, std::size_t) { throw std::out_of_range("alone"); }), std::out_of_range);

  ThreadPool pool(2);
  std::atomic<int> items{0};
  EXPECT_THROW(pool.run(1000,
                        [&](int worker, std::size_t begin, std::size_t end) {
                          if (worker == 0) throw std::out_of_range("from the caller");
                          std::this_thread::sleep_for(std::chrono::milliseconds(5));
                          items += static_cast<int>(end - begin);
                        }),
               std::out_of_range);
  EXPECT_LT(items.load(), 1000 - 125) << "the other worker kept taking chunks after the error";
}

TEST(ThreadPool, RejectsNoWorkers) { EXPECT_THROW(ThreadPool(0), std::invalid_argument); }

TEST(ThreadPool, StartsAndJoinsQuickly) {
  // Many short-lived pools, some never used: the destructor must join idle threads.
  for (int k = 0; k < 50; ++k) {
    ThreadPool pool(3);
    if (k % 2) pool.run(5, [](int, std::size_t, std::size_t) {});
  }
  SUCCEED();
}

}  // namespace
}  // namespace face
