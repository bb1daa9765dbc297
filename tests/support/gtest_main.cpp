// The main of every test executable: GoogleTest and GoogleMock flags, then
// the run's seed (test_seed.h) printed and recorded with the results.
#include "test_seed.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

namespace face::testing {

std::uint32_t test_seed() {
  const char* env = std::getenv("CCA_TEST_SEED");
  if (!env || !*env) return kDefaultTestSeed;
  char* end = nullptr;
  const unsigned long value = std::strtoul(env, &end, 10);
  if (*end != '\0' || value > 0xFFFFFFFFul) {
    throw std::invalid_argument(std::string("CCA_TEST_SEED='") + env + "' is not a whole number below 2^32");
  }
  return static_cast<std::uint32_t>(value);
}

}  // namespace face::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleMock(&argc, argv);
  try {
    const std::uint32_t seed = face::testing::test_seed();
    // Not while listing: gtest_discover_tests reads that output.
    if (!GTEST_FLAG_GET(list_tests)) std::printf("test seed %u (set CCA_TEST_SEED to change it)\n", seed);
    ::testing::Test::RecordProperty("cca_test_seed", std::to_string(seed));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return RUN_ALL_TESTS();
}
