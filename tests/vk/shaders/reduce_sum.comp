// One reduction pass: workgroup g writes out[g] = sum of the inputs its
// lanes visit in a grid-stride loop. Run once with many workgroups
// (partial sums), then once with one workgroup over the partials.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "reduce_interface.h"

layout(local_size_x_id = REDUCE_SPEC_WORKGROUP_SIZE) in;

layout(set = 0, binding = REDUCE_BINDING_IN, std430) readonly buffer In { float values[]; };
layout(set = 0, binding = REDUCE_BINDING_OUT, std430) writeonly buffer Out { float sums[]; };

shared float scratch[gl_WorkGroupSize.x];

void main() {
  const uint lane = gl_LocalInvocationID.x;
  const uint stride = gl_WorkGroupSize.x * gl_NumWorkGroups.x;
  float acc = 0.0;
  for (uint i = gl_GlobalInvocationID.x; i < pc.n; i += stride) acc += values[i];
  scratch[lane] = acc;
  // Orders every lane's scratch write before the tree below reads it.
  barrier();
  for (uint half_size = gl_WorkGroupSize.x / 2; half_size > 0; half_size /= 2) {
    if (lane < half_size) scratch[lane] += scratch[lane + half_size];
    // Orders this level's scratch writes before the next level reads them.
    barrier();
  }
  if (lane == 0) sums[gl_WorkGroupID.x] = scratch[0];
}
