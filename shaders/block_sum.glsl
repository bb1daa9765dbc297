// The workgroup's sum of one vec4[OUT_VEC4] per lane, and where it goes.
// The sum has two levels so that there are two barriers whatever the
// workgroup size: REDUCE_WAYS lanes each add a strided share of the lanes'
// values, then lane 0 adds theirs.
#ifndef CCA_SHADERS_BLOCK_SUM_GLSL
#define CCA_SHADERS_BLOCK_SUM_GLSL

#ifndef MAX_OUT_VEC4
#define MAX_OUT_VEC4 4  // 16 parameters: more than the 15 of the state (stats.comp defines its own)
#endif
#define REDUCE_WAYS 8u

layout(set = 0, binding = FACE_BINDING_BIAS) uniform samplerBuffer bias;
layout(set = 0, binding = FACE_BINDING_PARTIALS, std430) writeonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = FACE_BINDING_DELTAS, std430) writeonly buffer Deltas { vec4 deltas[]; };

#define SUM_CHUNK (MAX_OUT_VEC4 < FACE_SUM_CHUNK_VEC4 ? MAX_OUT_VEC4 : FACE_SUM_CHUNK_VEC4)
shared vec4 block_scratch[gl_WorkGroupSize.x * SUM_CHUNK];

// Leaves the workgroup's sum in lane 0's `acc`, SUM_CHUNK vec4 at a time.
void block_sum(inout vec4 acc[MAX_OUT_VEC4]) {
  const uint lane = gl_LocalInvocationID.x;
  const uint ways = min(REDUCE_WAYS, gl_WorkGroupSize.x);
  for (uint first = 0u; first < OUT_VEC4; first += SUM_CHUNK) {
    const uint n = min(SUM_CHUNK, OUT_VEC4 - first);
    // Orders the last chunk's reads before this chunk's writes.
    barrier();
    for (uint k = 0u; k < n; ++k) block_scratch[lane * SUM_CHUNK + k] = acc[first + k];
    // Orders every lane's scratch writes before the first level reads them.
    barrier();
    if (lane < ways) {
      for (uint other = lane + ways; other < gl_WorkGroupSize.x; other += ways) {
        for (uint k = 0u; k < n; ++k) acc[first + k] += block_scratch[other * SUM_CHUNK + k];
      }
      for (uint k = 0u; k < n; ++k) block_scratch[lane * SUM_CHUNK + k] = acc[first + k];
    }
    // Orders the first level's scratch writes before lane 0 reads them.
    barrier();
    if (lane == 0u) {
      for (uint other = 1u; other < ways; ++other) {
        for (uint k = 0u; k < n; ++k) acc[first + k] += block_scratch[other * SUM_CHUNK + k];
      }
    }
  }
}

// Sums the workgroup's values and stores them: with SINGLE_BLOCK the slot's
// result itself (plus the bias when ADD_BIAS), else the block's partial sum.
void store_block_sum(uint slot, uint block, uint stream, inout vec4 acc[MAX_OUT_VEC4]) {
  block_sum(acc);
  if (gl_LocalInvocationID.x != 0u) return;
  if (SINGLE_BLOCK) {
    for (uint k = 0u; k < OUT_VEC4; ++k) {
      deltas[slot * OUT_VEC4 + k] = ADD_BIAS ? acc[k] + texelFetch(bias, bias_texel(stream, k)) : acc[k];
    }
  } else {
    for (uint k = 0u; k < OUT_VEC4; ++k) partials[(slot * pc.blocks + block) * OUT_VEC4 + k] = acc[k];
  }
}

#endif
