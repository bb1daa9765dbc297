// The warp W(g(b), Y) for one SFI pixel of one call slot, exactly as
// src/sfi/warp.cpp does it (same operations in the same order, `precise` so
// that nothing is fused): the sample in [0, 1] and whether it is valid
// (patch visible and the 2×2 footprint inside the frame, NaN-safe).
// Invalid pixels still fetch, at a clamped address inside the frame, so no
// lane branches and every fetch stays in bounds.
#ifndef CCA_SHADERS_SFI_SAMPLE_GLSL
#define CCA_SHADERS_SFI_SAMPLE_GLSL

layout(set = 0, binding = FACE_BINDING_MODEL) uniform samplerBuffer model;
layout(set = 0, binding = FACE_BINDING_PIXELS) uniform usamplerBuffer pixel_words;
layout(set = 0, binding = FACE_BINDING_PATCH_MAPS) uniform samplerBuffer patch_maps;
layout(set = 0, binding = FACE_BINDING_FRAMES) uniform samplerBuffer frames;
layout(set = 0, binding = FACE_BINDING_FRAME_WORDS) uniform usamplerBuffer frame_words;
layout(set = 0, binding = FACE_BINDING_SLOTS) uniform usamplerBuffer slots;

// FaceSlot of face_interface.h, unpacked.
struct Slot {
  uint frame_base;
  int width;
  int height;
  uint pair_shift;
  uint stream;
};

Slot load_slot(uint slot) {
  const uvec4 s = texelFetch(slots, int(slot));
  return Slot(s.x, int(s.y & 0xFFFFu), int(s.y >> 16), s.z, s.w);
}

// The first model texel of the slot's stream at `pixel`.
int model_row(Slot s, uint pixel) { return int((s.stream * PIXEL_COUNT + pixel) * MODEL_TEXELS); }
// x_ref of the slot's stream at `pixel` (the last slot of its model row).
float reference_at(Slot s, uint pixel) { return texelFetch(model, model_row(s, pixel) + int(MODEL_TEXELS) - 1).w; }

// The grey levels (p[j], p[j+1], p[j+w], p[j+w+1]) of the packed frame at
// j = v0 · width + u0, as the exact integers 0..255 (UNORM texels hold v/255).
vec4 frame_footprint(Slot s, uint j) {
  if (FRAME_LAYOUT == FACE_FRAMES_QUADS) {
    const uint q = texelFetch(frame_words, int(s.frame_base + j)).r;
    return vec4(uvec4(q, q >> 8, q >> 16, q >> 24) & 0xFFu);
  }
  vec4 unorm;
  if (FRAME_LAYOUT == FACE_FRAMES_PAIRS) {
    // Even j: the first copy; odd j: the second, pair_shift (odd) bytes on.
    const uint below = j + uint(s.width);
    unorm.xy = texelFetch(frames, int((s.frame_base + j + (j & 1u) * s.pair_shift) >> 1)).rg;
    unorm.zw = texelFetch(frames, int((s.frame_base + below + (below & 1u) * s.pair_shift) >> 1)).rg;
  } else {
    const int t = int(s.frame_base + j);
    unorm = vec4(texelFetch(frames, t).r, texelFetch(frames, t + 1).r, texelFetch(frames, t + s.width).r,
                 texelFetch(frames, t + s.width + 1).r);
  }
  return round(unorm * 255.0);
}

// The sample of SFI pixel `pixel` for the slot.
float sample_pixel(Slot s, uint slot, uint pixel, out bool valid) {
  const uint word = texelFetch(pixel_words, int(pixel)).r;
  const float col = float(word & ((1u << FACE_PIXEL_COL_BITS) - 1u));
  const float row = float((word >> FACE_PIXEL_COL_BITS) & ((1u << FACE_PIXEL_ROW_BITS) - 1u));
  const uint patch_index = word >> FACE_PIXEL_PATCH_SHIFT;
  const int t = int(2u * (slot * MAPS_STRIDE + MAPS_OFFSET + patch_index));
  const vec4 a0 = texelFetch(patch_maps, t);
  const vec4 a1 = texelFetch(patch_maps, t + 1);
  precise float u = a0.x * col + a0.y * row + a0.z;
  precise float v = a1.x * col + a1.y * row + a1.z;
  valid = a0.w != 0.0 && u >= 0.0 && v >= 0.0 && u <= float(s.width - 1) && v <= float(s.height - 1);
  const float uc = valid ? u : 0.0;
  const float vc = valid ? v : 0.0;
  // The base is clamped so that a sample on the last row or column keeps a
  // 2×2 footprint inside the frame (its far weights are then 0).
  const int u0 = min(int(uc), s.width - 2);
  const int v0 = min(int(vc), s.height - 2);
  precise float fu = uc - float(u0);
  precise float fv = vc - float(v0);
  const vec4 p = frame_footprint(s, uint(v0 * s.width + u0));
  precise float top = p.x + fu * (p.y - p.x);
  precise float bottom = p.z + fu * (p.w - p.z);
  precise float value = (top + fv * (bottom - top)) * uintBitsToFloat(FACE_GREY_SCALE_BITS);
  return valid ? value : 0.0;
}

// The loss-test cell of SFI pixel `pixel` (sfi/sfi_regions.h).
uint pixel_cell(uint pixel) {
  const uint word = texelFetch(pixel_words, int(pixel)).r;
  return (word >> (FACE_PIXEL_COL_BITS + FACE_PIXEL_ROW_BITS)) & ((1u << FACE_PIXEL_CELL_BITS) - 1u);
}

// The contiguous pixel range [begin, end) of workgroup `block` out of `blocks`.
uvec2 block_range(uint block, uint blocks) {
  const uint chunk = (PIXEL_COUNT + blocks - 1u) / blocks;
  const uint begin = min(block * chunk, PIXEL_COUNT);
  return uvec2(begin, min(begin + chunk, PIXEL_COUNT));
}

#endif
