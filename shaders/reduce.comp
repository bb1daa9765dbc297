// Second pass of solve.comp and stats.comp when they run several blocks per
// slot: out[slot][k] = Σ over the slot's blocks of partials[slot][block][k],
// plus the stream's bias output_mean − input_mean·G when ADD_BIAS (so that
// Δb = (r − r̄)·G + Δb̄).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"

layout(set = 0, binding = FACE_BINDING_SLOTS) uniform usamplerBuffer slots;
layout(set = 0, binding = FACE_BINDING_BIAS) uniform samplerBuffer bias;
layout(set = 0, binding = FACE_BINDING_PARTIALS, std430) readonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = FACE_BINDING_DELTAS, std430) writeonly buffer Deltas { vec4 deltas[]; };

void main() {
  const uint id = gl_GlobalInvocationID.x;
  if (id >= pc.slot_count * OUT_VEC4) return;
  const uint slot = id / OUT_VEC4;
  const uint k = id % OUT_VEC4;
  vec4 sum = vec4(0.0);
  for (uint b = 0u; b < pc.blocks; ++b) sum += partials[(slot * pc.blocks + b) * OUT_VEC4 + k];
  if (ADD_BIAS) sum += texelFetch(bias, bias_texel(texelFetch(slots, int(slot)).w, k));
  deltas[id] = sum;
}
