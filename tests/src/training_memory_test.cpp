// keep_freed_training_memory (track/training_memory.h): a large block freed
// and taken again is the process's own memory, so touching it again faults
// no fresh pages in. With glibc's defaults the second time still does (the
// block is first unmapped, then the heap grows into new pages).
#include "track/training_memory.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstddef>
#include <vector>

namespace face {
namespace {

long minor_faults() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) ADD_FAILURE() << "getrusage failed";
  return usage.ru_minflt;
}

// Minor page faults while a fresh vector of `bytes` is filled.
long faults_to_fill(std::size_t bytes) {
  const long before = minor_faults();
  std::vector<char> block(bytes, 1);
  const long after = minor_faults();
  EXPECT_EQ(block[bytes - 1], 1);
  return after - before;
}

TEST(TrainingMemory, AFreedBlockIsReusedWithoutFreshPages) {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "only glibc's own allocator is tuned (not a sanitizer's)";
#endif
  ASSERT_TRUE(keep_freed_training_memory());
  constexpr std::size_t kBytes = std::size_t{16} << 20;
  constexpr long kPages = static_cast<long>(kBytes / 4096);
  const long first = faults_to_fill(kBytes);
  const long second = faults_to_fill(kBytes);
  EXPECT_GT(first, kPages / 2) << "a first fill takes its pages from the kernel";
  EXPECT_LT(second, kPages / 20) << "the freed block is taken again (" << second << " faults, " << kPages << " pages)";
}

}  // namespace
}  // namespace face
