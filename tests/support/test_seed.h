#pragma once
// The seed of the test run: CCA_TEST_SEED when set, else a fixed default, so
// that every run is the same unless asked otherwise. The seeded main
// (gtest_main.cpp) prints it first, and property tests that draw many random
// samples start from it, so a failure says how to reproduce it.
#include <cstdint>

namespace face::testing {

inline constexpr std::uint32_t kDefaultTestSeed = 20240613;

// Throws std::invalid_argument when CCA_TEST_SEED is not a whole number.
std::uint32_t test_seed();

}  // namespace face::testing
