// Residual statistics of one SFI for every slot of a call (the tracker's
// confidence): sums of (valid, (x − x_ref)², x_ref, x_ref²) over the valid
// pixels, per slot (SINGLE_BLOCK) or per block for reduce.comp. OUT_VEC4 is 1.
// With TO_CANDIDATE (a batch) the same samples also give the SFI's candidate
// reference, as update_reference.comp would: one warp of SFI_1 less per frame.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"
#include "sfi_sample.glsl"
#include "block_sum.glsl"

layout(set = 0, binding = FACE_BINDING_CANDIDATE, std430) writeonly buffer Candidate { float candidate[]; };

void main() {
  const uint block = gl_WorkGroupID.x;
  const uint slot = gl_WorkGroupID.y;
  const Slot s = load_slot(slot);
  const uvec2 range = block_range(block, pc.blocks);
  vec4 acc[MAX_OUT_VEC4];
  acc[0] = vec4(0.0);
  for (uint i = range.x + gl_LocalInvocationID.x; i < range.y; i += gl_WorkGroupSize.x) {
    bool valid;
    const float x = sample_pixel(s, slot, i, valid);
    const float ref = reference_at(s, i);
    const float e = x - ref;
    acc[0] += valid ? vec4(1.0, e * e, ref, ref * ref) : vec4(0.0);
    if (TO_CANDIDATE) {
      precise float updated = pc.alpha * ref + (1.0 - pc.alpha) * x;
      candidate[s.stream * PIXEL_COUNT + i] = valid ? updated : ref;
    }
  }
  store_block_sum(slot, block, s.stream, acc);
}
