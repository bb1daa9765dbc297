// The end of a batch: per slot, the final state and the SFI_1 statistics
// record (stats.comp's result, or the sum of its blocks) into the host-read results.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"

layout(set = 0, binding = FACE_BINDING_STATES, std430) readonly buffer States { float states[]; };
layout(set = 0, binding = FACE_BINDING_PARTIALS, std430) readonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = FACE_BINDING_DELTAS, std430) readonly buffer Deltas { vec4 deltas[]; };
layout(set = 0, binding = FACE_BINDING_RESULTS, std430) writeonly buffer Results { FaceBatchResult results[]; };

void main() {
  const uint slot = gl_GlobalInvocationID.x;
  if (slot >= pc.slot_count) return;
  for (uint k = 0u; k < 16u; ++k) results[slot].state[k] = states[slot * 16u + k];
  for (uint k = 0u; k < FACE_STATS_VEC4; ++k) {
    vec4 stats = vec4(0.0);
    if (SINGLE_BLOCK) {
      stats = deltas[slot * FACE_STATS_VEC4 + k];
    } else {
      for (uint b = 0u; b < pc.blocks; ++b) stats += partials[(slot * pc.blocks + b) * FACE_STATS_VEC4 + k];
    }
    results[slot].stats[k] = stats;
  }
}
