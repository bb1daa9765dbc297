// The reference update of eq. 11 for every slot of a call:
// x_ref ← α·x_ref + (1−α)·x at the valid pixels, kept elsewhere. x_ref is
// the last float of each pixel's model row, written through a R32F view;
// with TO_CANDIDATE (a batch) the result goes to the stream's candidate
// reference instead, for commit.comp to take if the host trusts the frame.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"
#include "sfi_sample.glsl"

layout(set = 0, binding = FACE_BINDING_MODEL_RW, r32f) uniform imageBuffer model_rw;  // one float per element
layout(set = 0, binding = FACE_BINDING_CANDIDATE, std430) writeonly buffer Candidate { float candidate[]; };

void main() {
  const uint slot = gl_WorkGroupID.y;
  const Slot s = load_slot(slot);
  const uvec2 range = block_range(gl_WorkGroupID.x, pc.blocks);
  for (uint i = range.x + gl_LocalInvocationID.x; i < range.y; i += gl_WorkGroupSize.x) {
    const int at = model_row(s, i) + int(MODEL_TEXELS) - 1;
    const float old = texelFetch(model, at).w;  // through the fast view; only this invocation writes it
    bool valid;
    const float x = sample_pixel(s, slot, i, valid);
    precise float updated = pc.alpha * old + (1.0 - pc.alpha) * x;
    if (TO_CANDIDATE) {
      candidate[s.stream * PIXEL_COUNT + i] = valid ? updated : old;
    } else {
      imageStore(model_rw, 4 * at + 3, vec4(valid ? updated : old));
    }
  }
}
