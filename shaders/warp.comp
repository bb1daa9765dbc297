// The warp on its own, for tests and tools: per (slot, pixel) the sample,
// the residual against x_ref (0 where invalid) and the mask.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"
#include "sfi_sample.glsl"

layout(set = 0, binding = FACE_BINDING_WARP_OUT, std430) writeonly buffer WarpOut { vec4 warp_out[]; };

void main() {
  const uint slot = gl_WorkGroupID.y;
  const Slot s = load_slot(slot);
  const uvec2 range = block_range(gl_WorkGroupID.x, pc.blocks);
  for (uint i = range.x + gl_LocalInvocationID.x; i < range.y; i += gl_WorkGroupSize.x) {
    bool valid;
    const float x = sample_pixel(s, slot, i, valid);
    const float r = valid ? x - reference_at(s, i) : 0.0;
    warp_out[slot * PIXEL_COUNT + i] = vec4(x, r, valid ? 1.0 : 0.0, 0.0);
  }
}
