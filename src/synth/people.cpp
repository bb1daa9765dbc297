#include "synth/people.h"

#include "synth/smooth_signal.h"

#include <algorithm>
#include <cmath>

namespace face::synth {

std::uint32_t face_seed(std::uint32_t sequence_seed, int face) {
  if (face == 0) return sequence_seed;
  // splitmix-style finalizer of (seed, face): neighbouring seeds share no faces.
  std::uint64_t z = (static_cast<std::uint64_t>(sequence_seed) << 8 | static_cast<std::uint64_t>(face)) +
                    0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return static_cast<std::uint32_t>(z ^ (z >> 31));
}

std::vector<float> random_shape_units(const CandideModel& model, std::uint32_t seed) {
  float lo = model.vertices.at(0).x(), hi = lo;
  for (const Vec3& v : model.vertices) {
    lo = std::min(lo, v.x());
    hi = std::max(hi, v.x());
  }
  const double face_width = hi - lo;
  Uniform uniform(seed ^ 0x5a1e5eedU);
  std::vector<float> values;
  for (const DeformationUnit& unit : model.shape_units) {
    double sum = 0.0;
    for (const Vec3& d : unit.delta) sum += d.squaredNorm();
    const double rms = unit.delta.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(unit.delta.size()));
    const double u = uniform(-1.0, 1.0);  // drawn for every unit, so each keeps its value whatever the others
    const double value = rms > 0.0 ? u * kShapeSpread * face_width / rms : 0.0;
    values.push_back(static_cast<float>(value));
  }
  return values;
}

}  // namespace face::synth
