// Fused warp, residual and r·G (eq. 10) for every slot of a call: workgroup
// (block, slot) samples the SFI pixels of its range, forms the residual
// r = x − x_ref (0 where invalid) and accumulates r·G, with the stage's G or
// (pc.refinement) its refinement's, which starts G_TEXELS texels on. One block per slot
// writes Δb = r·G + bias itself (SINGLE_BLOCK); several write partial sums
// that reduce.comp adds up.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"
#include "sfi_sample.glsl"
#include "block_sum.glsl"

void main() {
  const uint block = gl_WorkGroupID.x;
  const uint slot = gl_WorkGroupID.y;
  const Slot s = load_slot(slot);
  const uvec2 range = block_range(block, pc.blocks);
  vec4 acc[MAX_OUT_VEC4];
  for (uint k = 0u; k < OUT_VEC4; ++k) acc[k] = vec4(0.0);
  const uint first = pc.refinement != 0u ? G_TEXELS : 0u;
  for (uint i = range.x + gl_LocalInvocationID.x; i < range.y; i += gl_WorkGroupSize.x) {
    const int row = model_row(s, i);
    const vec4 last = texelFetch(model, row + int(MODEL_TEXELS) - 1);  // (G…, x_ref)
    bool valid;
    const float x = sample_pixel(s, slot, i, valid);
    const float r = valid ? x - last.w : 0.0;
    for (uint k = 0u; k < OUT_VEC4; ++k) {
      const uint t = first + k;
      const vec4 g = t == MODEL_TEXELS - 1u ? last : texelFetch(model, row + int(t));
      // Slots at or past PARAM_COUNT hold zeros and x_ref.
      const bvec4 is_g = lessThan(uvec4(4u * k) + uvec4(0u, 1u, 2u, 3u), uvec4(PARAM_COUNT));
      acc[k] += r * mix(vec4(0.0), g, is_g);
    }
  }
  store_block_sum(slot, block, s.stream, acc);
}
