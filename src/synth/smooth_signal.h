#pragma once
// Deterministic random numbers and smooth random signals for trajectories and
// slow drifts. Uniform numbers come from raw mt19937 output, so a seed gives
// the same sequence on every standard library (the std distributions do not
// promise that).

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace face::synth {

class Uniform {
 public:
  explicit Uniform(std::uint32_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 8) / 16777216.0; }  // [0, 1)
  double operator()(double lo, double hi) { return lo + (hi - lo) * (*this)(); }

 private:
  std::mt19937 engine_;
};

// s(t) = Σ a_k sin(ω_k t) over three components with Σ|a_k| = 1 and periods
// in [min_period, 3·min_period]: s(0) = 0, |s| ≤ 1, |ds/dt| ≤ 2π / min_period.
class SmoothSignal {
 public:
  SmoothSignal(Uniform& uniform, double min_period_s) {
    double total = 0.0;
    for (auto& c : components_) {
      c.omega = 2.0 * std::numbers::pi / uniform(min_period_s, 3.0 * min_period_s);
      c.amplitude = uniform(0.3, 1.0) * (uniform() < 0.5 ? -1.0 : 1.0);
      total += std::abs(c.amplitude);
    }
    for (auto& c : components_) c.amplitude /= total;
  }

  double operator()(double t_s) const {
    double s = 0.0;
    for (const auto& c : components_) s += c.amplitude * std::sin(c.omega * t_s);
    return s;
  }

 private:
  struct Component {
    double omega = 0, amplitude = 0;
  };
  std::array<Component, 3> components_;
};

}  // namespace face::synth
