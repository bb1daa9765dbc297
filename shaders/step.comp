// One step of a batch between two solve passes, a workgroup per slot: the
// update of b from the stage's Δb (eq. 10) with the animation clamps, then
// the mesh posed at b and the patch maps of the SFIs the next passes sample,
// the same formulas as FaceGeometry::vertices_in_camera and
// compute_patch_maps (sfi/patch_maps.h), in float, `precise` where the order
// of operations must match theirs.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "face_interface.h"

layout(set = 0, binding = FACE_BINDING_SLOTS) uniform usamplerBuffer slots;
layout(set = 0, binding = FACE_BINDING_BIAS) uniform samplerBuffer bias;
layout(set = 0, binding = FACE_BINDING_PERSON) uniform samplerBuffer person;
layout(set = 0, binding = FACE_BINDING_MESH) uniform samplerBuffer mesh;
layout(set = 0, binding = FACE_BINDING_PATCH_TABLE) uniform samplerBuffer patch_table;
layout(set = 0, binding = FACE_BINDING_PARTIALS, std430) readonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = FACE_BINDING_DELTAS, std430) readonly buffer Deltas { vec4 deltas[]; };
layout(set = 0, binding = FACE_BINDING_MAPS_OUT, std430) writeonly buffer MapsOut { vec4 maps_out[]; };
layout(set = 0, binding = FACE_BINDING_STATES, std430) buffer States { float states[]; };
layout(set = 0, binding = FACE_BINDING_BATCH, std430) readonly buffer Batch { FaceBatchEntry batch[]; };

const uint kAnimationFirst = 6u;
const uint kAnimationUnits = 9u;

shared float b[16];        // the state; lane 0 updates it
shared float at[16];       // where the mesh is posed
shared vec3 in_camera[VERTEX_COUNT];
shared vec2 in_image[VERTEX_COUNT];

// Component k of the stage's Δb for the slot (with the bias).
float delta(uint slot, uint stream, uint k) {
  const uint v = k / 4u;
  vec4 d;
  if (SINGLE_BLOCK) {
    d = deltas[slot * OUT_VEC4 + v];
  } else {
    d = vec4(0.0);
    for (uint blk = 0u; blk < pc.blocks; ++blk) d += partials[(slot * pc.blocks + blk) * OUT_VEC4 + v];
    d += texelFetch(bias, bias_texel(stream, v));
  }
  return d[k % 4u];
}

void update_state(uint slot, uint stream) {
  if ((pc.mode & FACE_STEP_INIT) != 0u) {
    for (uint k = 0u; k < 16u; ++k) b[k] = batch[slot].start[k];
  } else {
    for (uint k = 0u; k < 16u; ++k) b[k] = states[slot * 16u + k];
  }
  if ((pc.mode & FACE_STEP_UPDATE) != 0u) {
    for (uint k = 0u; k < pc.param_count; ++k) {
      precise float scaled = pc.step * delta(slot, stream, k);  // as iterate_frame (backend/host_frames.h)
      b[pc.param_first + k] -= scaled;
    }
    // clamp_animation (train/state_limits.h): NaN stays NaN.
    for (uint k = 0u; k < kAnimationUnits; ++k) {
      const vec2 range = texelFetch(mesh, int(kAnimationUnits * VERTEX_COUNT + k)).xy;
      const float v = b[kAnimationFirst + k];
      b[kAnimationFirst + k] = v < range.x ? range.x : (v > range.y ? range.y : v);
    }
  }
  for (uint k = 0u; k < 16u; ++k) states[slot * 16u + k] = b[k];
  bool usable = true;
  for (uint k = 0u; k < 15u; ++k) usable = usable && !isnan(b[k]) && !isinf(b[k]);
  usable = usable && b[5] > 0.0;
  const bool fall_back = (pc.mode & FACE_STEP_FINAL) != 0u && !usable;
  for (uint k = 0u; k < 16u; ++k) at[k] = fall_back ? batch[slot].start[k] : b[k];
}

// R·F of geometry/pose.h: R = Rx(rx)·Ry(ry)·Rz(rz), F = diag(1, −1, −1); columns.
mat3 camera_from_model_linear() {
  const float rad = 3.14159265358979 / 180.0;
  const float sa = sin(at[0] * rad), ca = cos(at[0] * rad);
  const float sb = sin(at[1] * rad), cb = cos(at[1] * rad);
  const float sc = sin(at[2] * rad), cc = cos(at[2] * rad);
  const vec3 r0 = vec3(cb * cc, -cb * sc, sb);
  const vec3 r1 = vec3(ca * sc + sa * sb * cc, ca * cc - sa * sb * sc, -sa * cb);
  const vec3 r2 = vec3(sa * sc - ca * sb * cc, sa * cc + ca * sb * sc, ca * cb);
  // mat3(c0, c1, c2) takes columns: column j of R·F is column j of R, negated for j = 1, 2.
  return mat3(vec3(r0.x, r1.x, r2.x), -vec3(r0.y, r1.y, r2.y), -vec3(r0.z, r1.z, r2.z));
}

void pose_mesh(uint stream) {
  const mat3 linear = camera_from_model_linear();
  const vec3 t = vec3(at[3], at[4], at[5]);
  const vec4 camera = texelFetch(person, int(stream * (VERTEX_COUNT + 1u) + VERTEX_COUNT));
  for (uint v = gl_LocalInvocationID.x; v < VERTEX_COUNT; v += gl_WorkGroupSize.x) {
    precise vec3 p = texelFetch(person, int(stream * (VERTEX_COUNT + 1u) + v)).xyz;
    for (uint k = 0u; k < kAnimationUnits; ++k) {
      const float value = at[kAnimationFirst + k];
      if (value == 0.0) continue;
      precise vec3 step = value * texelFetch(mesh, int(k * VERTEX_COUNT + v)).xyz;
      p += step;
    }
    precise vec3 x = linear[0] * p.x + linear[1] * p.y + linear[2] * p.z + t;
    in_camera[v] = x;
    precise float u = camera.x * x.x / x.z + camera.y;
    precise float w = camera.x * x.y / x.z + camera.z;
    in_image[v] = vec2(u, w);
  }
}

// The maps of SFI kind `sfi` for the slot (the table of sfi/patch_maps.h).
void write_maps(uint slot, uint patches, uint table_base, uint maps_offset) {
  for (uint p = gl_LocalInvocationID.x; p < patches; p += gl_WorkGroupSize.x) {
    const vec4 e0 = texelFetch(patch_table, int(table_base + 3u * p));
    const vec4 g01 = texelFetch(patch_table, int(table_base + 3u * p + 1u));
    const vec4 g2c = texelFetch(patch_table, int(table_base + 3u * p + 2u));
    const uint i0 = uint(e0.x), i1 = uint(e0.y), i2 = uint(e0.z);
    const vec3 a = in_camera[i0], bb = in_camera[i1], c = in_camera[i2];
    const bool in_front = a.z > 0.0 && bb.z > 0.0 && c.z > 0.0;
    const bool facing = in_front && dot(cross(bb - a, c - a), a) < 0.0;
    vec4 rows[2];
    for (int axis = 0; axis < 2; ++axis) {
      const float x0 = in_image[i0][axis], x1 = in_image[i1][axis], x2 = in_image[i2][axis];
      precise float d_col = x0 * g01.x + x1 * g01.z + x2 * g2c.x;
      precise float d_row = x0 * g01.y + x1 * g01.w + x2 * g2c.y;
      precise float at_centroid = (x0 + x1 + x2) / 3.0;
      precise float offset = at_centroid - d_col * g2c.z - d_row * g2c.w;
      rows[axis] = vec4(d_col, d_row, offset, 0.0);
    }
    rows[0].w = facing ? 1.0 : 0.0;
    const uint t = 2u * (slot * MAPS_STRIDE + maps_offset + p);
    maps_out[t] = rows[0];
    maps_out[t + 1u] = rows[1];
  }
}

void main() {
  const uint slot = gl_WorkGroupID.x;
  const uint stream = texelFetch(slots, int(slot)).w;
  if (gl_LocalInvocationID.x == 0u) update_state(slot, stream);
  // Orders lane 0's state before every lane poses at it.
  barrier();
  if (pc.pose_mask == 0u) return;
  pose_mesh(stream);
  // Orders the posed vertices before the maps read them.
  barrier();
  if ((pc.pose_mask & 1u) != 0u) write_maps(slot, SFI_PATCHES_0, SFI_TABLE_BASE_0, SFI_MAPS_OFFSET_0);
  if ((pc.pose_mask & 2u) != 0u) write_maps(slot, SFI_PATCHES_1, SFI_TABLE_BASE_1, SFI_MAPS_OFFSET_1);
  if ((pc.pose_mask & 4u) != 0u) write_maps(slot, SFI_PATCHES_2, SFI_TABLE_BASE_2, SFI_MAPS_OFFSET_2);
}
