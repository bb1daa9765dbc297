// The start of a batch: for every slot whose entry has FACE_BATCH_COMMIT
// (the host trusted the stream's previous frame), the candidate reference
// that frame's update_reference.comp left becomes x_ref (eq. 11 applied one
// frame late, once the host has judged the frame). Other slots keep theirs.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"

layout(set = 0, binding = FACE_BINDING_SLOTS) uniform usamplerBuffer slots;
layout(set = 0, binding = FACE_BINDING_MODEL_RW, r32f) uniform imageBuffer model_rw;
layout(set = 0, binding = FACE_BINDING_BATCH, std430) readonly buffer Batch { FaceBatchEntry batch[]; };
layout(set = 0, binding = FACE_BINDING_CANDIDATE, std430) readonly buffer Candidate { float candidate[]; };

void main() {
  const uint slot = gl_WorkGroupID.y;
  if ((batch[slot].flags & FACE_BATCH_COMMIT) == 0u) return;
  const uint stream = texelFetch(slots, int(slot)).w;
  const uint chunk = (PIXEL_COUNT + pc.blocks - 1u) / pc.blocks;
  const uint begin = min(gl_WorkGroupID.x * chunk, PIXEL_COUNT);
  const uint end = min(begin + chunk, PIXEL_COUNT);
  for (uint i = begin + gl_LocalInvocationID.x; i < end; i += gl_WorkGroupSize.x) {
    const int at = int((stream * PIXEL_COUNT + i) * MODEL_TEXELS + MODEL_TEXELS - 1u);
    imageStore(model_rw, 4 * at + 3, vec4(candidate[stream * PIXEL_COUNT + i]));
  }
}
