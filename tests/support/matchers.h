#pragma once
// gmock matchers for numeric results, instead of hand-rolled max-abs loops:
//   EXPECT_THAT(got, testing::MaxAbsDiffWithin(want, 1e-4));
// for any Eigen dense expression, std::vector, std::span or array of numbers.
// A failure names the worst element (its index, both values, the difference),
// which is what a loop of EXPECT_NEAR would print a hundred times.
#include <gmock/gmock.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <ostream>
#include <span>
#include <type_traits>
#include <vector>

namespace face::testing {

namespace detail {

template <typename T>
concept EigenDense = std::is_base_of_v<Eigen::DenseBase<std::decay_t<T>>, std::decay_t<T>>;

// A flat view of doubles: Eigen in column-major order, ranges as they are.
template <typename T>
std::vector<double> flat(const T& values) {
  std::vector<double> out;
  if constexpr (EigenDense<T>) {
    const auto& dense = values.derived();
    out.reserve(static_cast<std::size_t>(dense.size()));
    for (Eigen::Index c = 0; c < dense.cols(); ++c) {
      for (Eigen::Index r = 0; r < dense.rows(); ++r) out.push_back(static_cast<double>(dense(r, c)));
    }
  } else {
    for (const auto& v : values) out.push_back(static_cast<double>(v));
  }
  return out;
}

// The worst |a - b| over equally long sequences, and where (a non-finite
// difference counts as worst, so a NaN never passes).
struct Worst {
  std::size_t index = 0;
  double difference = 0;
};
inline Worst worst_difference(const std::vector<double>& a, const std::vector<double>& b) {
  Worst w;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (!(d <= w.difference)) w = {i, std::isfinite(d) ? d : INFINITY};
  }
  return w;
}

}  // namespace detail

// Same number of elements, and every |got - want| ≤ tolerance.
MATCHER_P2(MaxAbsDiffWithin, want, tolerance,
           std::string(negation ? "differs from" : "is within ") + ::testing::PrintToString(tolerance) +
               " of the expected values, element by element") {
  const std::vector<double> a = detail::flat(arg), b = detail::flat(want);
  if (a.size() != b.size()) {
    *result_listener << "has " << a.size() << " elements, the expected " << b.size();
    return false;
  }
  const detail::Worst w = detail::worst_difference(a, b);
  if (!a.empty()) {
    *result_listener << "worst at element " << w.index << ": " << a[w.index] << " vs " << b[w.index]
                     << " (|difference| " << w.difference << ")";
  }
  return w.difference <= static_cast<double>(tolerance);
}

// Every element's |value| ≤ bound (e.g. a residual that must vanish).
MATCHER_P(AllAbsAtMost, bound, "has every |element| at most " + ::testing::PrintToString(bound)) {
  const std::vector<double> a = detail::flat(arg);
  const detail::Worst w = detail::worst_difference(a, std::vector<double>(a.size(), 0.0));
  if (!a.empty()) *result_listener << "largest at element " << w.index << ": " << a[w.index];
  return w.difference <= static_cast<double>(bound);
}

}  // namespace face::testing
