// y[i] = a * x[i] + b * z[i] for i < n; x read through a uniform texel
// buffer (fast texelFetch on lavapipe), z through a storage buffer.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "axpby_interface.h"

layout(local_size_x_id = AXPBY_SPEC_WORKGROUP_SIZE) in;

layout(set = 0, binding = AXPBY_BINDING_X) uniform samplerBuffer x_texels;
layout(set = 0, binding = AXPBY_BINDING_Z, std430) readonly buffer ZBuffer { float z[]; };
layout(set = 0, binding = AXPBY_BINDING_Y, std430) writeonly buffer YBuffer { float y[]; };

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= pc.n) return;
  y[i] = pc.a * texelFetch(x_texels, int(i)).r + pc.b * z[i];
}
