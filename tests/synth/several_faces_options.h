#pragma once
// cca-synth's several-face defaults (640×480, modest motion) for a scenario,
// as the several-face tests build their sequences in memory.

#include "synth/sequence.h"

#include <cstdint>

namespace face::synth {

inline SynthOptions several(int faces, Scenario scenario, std::uint32_t seed, int frames = 100) {
  SynthOptions o;
  o.out_dir = "unused";
  use_several_face_defaults(o);
  o.faces = faces;
  o.scenario = scenario;
  o.trajectory.frames = frames;
  o.trajectory.seed = seed;
  return o;
}

}  // namespace face::synth
