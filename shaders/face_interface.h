// The one source of truth for the face shaders' interface, read by GLSL
// (through glslang's -I) and by C++ (src/backend/vulkan/): descriptor
// bindings, specialization-constant ids, the push-constant block and the
// record layouts, with static_asserts on the C++ mirror. The C++ side's table
// of every binding's descriptor type, texel format and GLSL name, from which
// the layouts, pool sizes and views are derived, is face_bindings.h; a test
// (tests/shaders) checks it against each compiled shader.
//
// Every shader uses the same descriptor set layout (set 0), so one
// descriptor set per tracker stage serves all of them. Everything read per
// pixel is a uniform texel buffer (texelFetch): llvmpipe turns each into one
// call that gathers the 8 lanes' texels, where a storage-buffer load is a
// per-lane loop with branches. Storage buffers are only written: once per
// workgroup (sums), or per pixel in the test pass.
//
// Conventions shared with the CPU warp (src/sfi/warp.h): SFI pixel (col, row)
// maps to image (u, v) = A · (col, row, 1) through its patch's affine map,
// pixel centres at integer image coordinates, grey levels scaled by 1/255
// after bilinear interpolation in 0..255 units.
#ifndef CCA_SHADERS_FACE_INTERFACE_H
#define CCA_SHADERS_FACE_INTERFACE_H

// ---- Bindings (set 0) ----
// The stage's model rows, per stream and SFI pixel (in SFI-vector order):
// MODEL_TEXELS RGBA32F texels holding G's row in slots 0..p−1, with a
// refinement (MODELS = 2) the refinement's G's row from slot 4·G_TEXELS on,
// zeros, and x_ref in the last slot (.w of the last texel), so that G and
// x_ref come in the same fetches.
#define FACE_BINDING_MODEL 0
// The same memory, writable one float at a time (the reference update). R32F storage texel buffer.
#define FACE_BINDING_MODEL_RW 1
// Per call slot and patch, two texels: (a00 a01 a02 visible) (a10 a11 a12 0),
// the table of src/sfi/patch_maps.h; slot s, patch p at texel 2·(s·PATCH_COUNT + p). RGBA32F.
#define FACE_BINDING_PATCH_MAPS 2
// Every stream's frame, rows packed (stride = width), in the FACE_FRAMES_*
// layout of FACE_SPEC_FRAME_LAYOUT. UNORM texels: the shaders round v·255
// back to the exact 0..255 integers and interpolate those, as the CPU does.
#define FACE_BINDING_FRAMES 3
// The same frames as 32-bit words (the quads layout). R32_UINT.
#define FACE_BINDING_FRAME_WORDS 4
// Per call slot: FaceSlot as one RGBA32UI texel.
#define FACE_BINDING_SLOTS 5
// Per SFI pixel, in SFI-vector order: its column, row and patch in one word
// (face_pixel()), R32UI. Shared by all streams, so it stays in cache and the
// chain pixel → patch map → frame starts without waiting for memory (with
// the word in each stream's model rows instead, solve.comp ran 1.6-1.9× slower).
#define FACE_BINDING_PIXELS 6
// Per stream of this stage: the bias output_mean − input_mean·G, OUT_VEC4
// texels, then the refinement's (MODELS = 2). RGBA32F.
#define FACE_BINDING_BIAS 7
// Partial sums, OUT_VEC4 vec4 per (slot, block): storage buffer of vec4.
#define FACE_BINDING_PARTIALS 8
// Results, OUT_VEC4 vec4 per slot: Δb (with the bias) or the residual
// statistics, written by reduce.comp or, with SINGLE_BLOCK, by the pass itself. Storage buffer of vec4.
#define FACE_BINDING_DELTAS 9
// Test pass output: per (slot, pixel) vec4 (sample, residual, valid, 0). Storage buffer of vec4.
#define FACE_BINDING_WARP_OUT 10

// ---- The whole-frame path (step.comp and the passes of a batch) ----
// Per stream, VERTEX_COUNT + 1 RGBA32F texels: the person's neutral mesh
// (model frame, x y z 0), then its camera (focal_px, cx, cy, 0).
#define FACE_BINDING_PERSON 11
// Shared by all streams, RGBA32F: the tracked units' dense displacements
// (unit k, vertex v at texel k·VERTEX_COUNT + v), then per unit its valid
// range (lo, hi, 0, 0) at texel 9·VERTEX_COUNT + k (train/state_limits.h).
#define FACE_BINDING_MESH 12
// Shared, RGBA32F, three texels per patch of every SFI (SFI s's patches from
// texel SFI_TABLE_BASE_s): (v0 v1 v2 triangle) as exact floats,
// (G00 G01 G10 G11), (G20 G21 centroid.col centroid.row): SfiPatch's centroid form.
#define FACE_BINDING_PATCH_TABLE 13
// The patch maps the device computes, all SFIs of a slot together: slot s,
// SFI k, patch p at texels 2·(s·MAPS_STRIDE + MAPS_OFFSET_k + p) and +1.
// Storage buffer of vec4 (the same memory is FACE_BINDING_PATCH_MAPS).
#define FACE_BINDING_MAPS_OUT 14
// Per slot, the state b being iterated: 16 floats. Storage buffer.
#define FACE_BINDING_STATES 15
// Per slot, FaceBatchEntry (host-written). Storage buffer.
#define FACE_BINDING_BATCH 16
// Per slot, FaceBatchResult (host-read). Storage buffer.
#define FACE_BINDING_RESULTS 17
// Per stream of the stage, its SFI's candidate reference after eq. 11 at
// the final state, one float per pixel, until the host commits it. Storage buffer.
#define FACE_BINDING_CANDIDATE 18
#define FACE_BINDING_COUNT 19

// ---- Specialization constants ----
#define FACE_SPEC_WORKGROUP_SIZE 0  // local_size_x; a power of two
#define FACE_SPEC_PIXEL_COUNT 1     // pixels of the SFI
#define FACE_SPEC_PATCH_COUNT 2     // patches of the SFI
#define FACE_SPEC_PARAM_COUNT 3     // parameters of the stage: sets MODEL_TEXELS
#define FACE_SPEC_OUT_VEC4 4        // vec4 results per slot: ceil(p / 4) for Δb, 1 for statistics
#define FACE_SPEC_FRAME_LAYOUT 5    // FACE_FRAMES_*: how FACE_BINDING_FRAMES holds the frames
#define FACE_SPEC_ADD_BIAS 6        // bool: add FACE_BINDING_BIAS to the sums (Δb) or not (statistics)
#define FACE_SPEC_SINGLE_BLOCK 7    // bool: one workgroup per slot writes its result itself, no reduce pass
#define FACE_SPEC_MAPS_STRIDE 8     // patch maps per slot in FACE_BINDING_PATCH_MAPS (PATCH_COUNT for host maps)
#define FACE_SPEC_MAPS_OFFSET 9     // where this SFI's maps start within a slot's (0 for host maps)
#define FACE_SPEC_TO_CANDIDATE 10   // bool: update_reference.comp writes FACE_BINDING_CANDIDATE, not x_ref
#define FACE_SPEC_VERTEX_COUNT 11   // vertices of the mesh (step.comp)
// Per SFI kind k (0 SFI_1, 1 SFI_2, 2 SFI_3): patches, first patch-table texel, maps offset.
#define FACE_SPEC_SFI_PATCHES_0 12
#define FACE_SPEC_SFI_TABLE_BASE_0 15
#define FACE_SPEC_SFI_MAPS_OFFSET_0 18
#define FACE_SPEC_MODELS 21         // regressions in the model rows: 1, or 2 with a refinement

// Frame layouts (the bilinear sample needs p[j], p[j+1], p[j+w], p[j+w+1]):
// bytes: R8_UNORM, the frame as it is; 4 fetches per sample.
#define FACE_FRAMES_BYTES 0u
// pairs: R8G8_UNORM over the frame stored twice, the second copy pair_shift
// (odd) bytes on, so that (p[j], p[j+1]) is one texel for any j; 2 fetches.
#define FACE_FRAMES_PAIRS 1u
// quads: R32_UINT, texel j = p[j] | p[j+1] << 8 | p[j+w] << 16 | p[j+w+1] << 24,
// built by the host (4 bytes per pixel); 1 fetch.
#define FACE_FRAMES_QUADS 2u

// 1/255 as the C++ float constant of src/sfi/warp.cpp, bit for bit.
#define FACE_GREY_SCALE_BITS 0x3B808081u

// step.comp's modes (FacePush::mode).
#define FACE_STEP_INIT 1u    // b ← the batch entry's start (the first step of a frame)
#define FACE_STEP_UPDATE 2u  // b[first + k] −= Δb[k] for the stage's parameters, then the clamps
#define FACE_STEP_FINAL 4u   // pose at the start instead where b is not finite or tz ≤ 0
// FaceBatchEntry::flags.
#define FACE_BATCH_COMMIT 1u  // the candidate references become the references (commit.comp)

// A pixel's column, row, loss-test cell (sfi/sfi_regions.h) and patch in one 32-bit word.
#define FACE_PIXEL_COL_BITS 8u
#define FACE_PIXEL_ROW_BITS 8u
#define FACE_PIXEL_CELL_BITS 5u
#define FACE_PIXEL_PATCH_SHIFT (FACE_PIXEL_COL_BITS + FACE_PIXEL_ROW_BITS + FACE_PIXEL_CELL_BITS)

// The statistics record (stats.comp), FACE_STATS_VEC4 vec4 per slot: vec4 0
// is (valid, Σ(x−x_ref)², Σx_ref, Σx_ref²) over the valid pixels; then, for
// each of the FACE_STATS_CELLS cells c and each of its sums s (valid,
// Σe, Σe², Σx_ref, Σx_ref², Σe·x_ref with e = x − x_ref: RegionSums' order),
// float 4 + FACE_STATS_CELLS·s + c: cells 0–3 in one vec4, 4–7 in the next, ...
#define FACE_STATS_CELLS 32u
#define FACE_STATS_REGION_SUMS 6u
#define FACE_STATS_VEC4 (1u + FACE_STATS_REGION_SUMS * FACE_STATS_CELLS / 4u)
// block_sum.glsl adds up at most this many vec4 per lane at a time, so that
// its shared memory stays 16·FACE_SUM_CHUNK_VEC4 bytes per lane however
// large the record (stats.comp's 49 vec4 would take 100 KB at 128 lanes).
#define FACE_SUM_CHUNK_VEC4 13u

#ifdef __cplusplus
#include <bit>
#include <cstddef>
#include <cstdint>

namespace face::shaders {

// RGBA32F texels of one G row of a stage with `params` parameters.
constexpr std::uint32_t g_texels(std::uint32_t params) { return (params + 3u) / 4u; }
// RGBA32F texels per pixel in the model rows of a stage with `params`
// parameters and `models` regressions (G's rows and x_ref).
constexpr std::uint32_t model_texels(std::uint32_t params, std::uint32_t models = 1) {
  return (params + 4u + (models - 1u) * 4u * g_texels(params)) / 4u;
}
static_assert(model_texels(3) == 1 && model_texels(4) == 2 && model_texels(6) == 2 && model_texels(15) == 4);
static_assert(model_texels(4, 2) == 3 && model_texels(5, 2) == 4 && model_texels(6, 2) == 4 && model_texels(3, 2) == 2);

// The word of FACE_BINDING_PIXELS: col | row << 8 | cell << 16 | patch << 21.
constexpr std::uint32_t face_pixel(std::uint32_t col, std::uint32_t row, std::uint32_t cell, std::uint32_t patch) {
  return col | row << FACE_PIXEL_COL_BITS | cell << (FACE_PIXEL_COL_BITS + FACE_PIXEL_ROW_BITS) |
         patch << FACE_PIXEL_PATCH_SHIFT;
}

// Per-dispatch values.
struct FacePush {
  std::uint32_t slot_count;   // streams in this call; gl_WorkGroupID.y < slot_count
  std::uint32_t blocks;       // workgroups per slot along x, each over a contiguous pixel range
  float alpha;                // reference update x_ref ← α·x_ref + (1−α)·x (eq. 11)
  std::uint32_t mode;         // step.comp: FACE_STEP_* bits
  std::uint32_t pose_mask;    // step.comp: bit k: write the maps of SFI kind k
  std::uint32_t param_first;  // step.comp: the stage's first state entry (its entries are contiguous)
  std::uint32_t param_count;  // step.comp: and how many
  float step;                 // step.comp: the fraction of Δb applied (BatchSettings::first_step or step)
  std::uint32_t refinement;   // solve.comp: 1: the refinement's G (MODELS = 2), 0: the stage's G
};
static_assert(sizeof(FacePush) == 36);
static_assert(offsetof(FacePush, slot_count) == 0 && offsetof(FacePush, blocks) == 4 &&
              offsetof(FacePush, alpha) == 8 && offsetof(FacePush, mode) == 12 &&
              offsetof(FacePush, pose_mask) == 16 && offsetof(FacePush, param_first) == 20 &&
              offsetof(FacePush, param_count) == 24 && offsetof(FacePush, step) == 28 &&
              offsetof(FacePush, refinement) == 32);

// One stream's part of a batch, written by the host.
struct FaceBatchEntry {
  float start[16];  // the state the frame starts from (15 used)
  std::uint32_t flags;  // FACE_BATCH_*
  std::uint32_t reserved[3];
};
static_assert(sizeof(FaceBatchEntry) == 80 && offsetof(FaceBatchEntry, flags) == 64);

// What a batch leaves for the host per slot.
struct FaceBatchResult {
  float state[16];  // b after the last iteration
  float stats[4 * FACE_STATS_VEC4];  // SFI_1's statistics record (at the start where b is not finite)
};
static_assert(sizeof(FaceBatchResult) == 64 + 16 * FACE_STATS_VEC4 && offsetof(FaceBatchResult, stats) == 64);

// One call slot: where its stream's frame is and which stream it is.
//   frame_base: where the frame starts in FACE_BINDING_FRAMES: its first
//     byte (bytes, pairs; even) or texel (quads).
//   size: width | height << 16.
//   pair_shift: pairs only: bytes from the first copy to the second (odd).
//   stream: index of the stream's model rows and bias.
struct FaceSlot {
  std::uint32_t frame_base;
  std::uint32_t size;
  std::uint32_t pair_shift;
  std::uint32_t stream;
};
static_assert(sizeof(FaceSlot) == 16);
static_assert(offsetof(FaceSlot, frame_base) == 0 && offsetof(FaceSlot, size) == 4 &&
              offsetof(FaceSlot, pair_shift) == 8 && offsetof(FaceSlot, stream) == 12);

// The statistics record (FACE_STATS_VEC4).
inline constexpr int kStatsFloats = 4 * FACE_STATS_VEC4;

static_assert(std::bit_cast<std::uint32_t>(1.0f / 255.0f) == FACE_GREY_SCALE_BITS);

}  // namespace face::shaders
#else
layout(push_constant) uniform FacePush {
  uint slot_count;
  uint blocks;
  float alpha;
  uint mode;
  uint pose_mask;
  uint param_first;
  uint param_count;
  float step;
  uint refinement;
} pc;

struct FaceBatchEntry {
  float start[16];
  uint flags;
  uint reserved[3];
};
struct FaceBatchResult {
  float state[16];
  vec4 stats[FACE_STATS_VEC4];
};

layout(local_size_x_id = FACE_SPEC_WORKGROUP_SIZE) in;
layout(constant_id = FACE_SPEC_PIXEL_COUNT) const uint PIXEL_COUNT = 1;
layout(constant_id = FACE_SPEC_PATCH_COUNT) const uint PATCH_COUNT = 1;
layout(constant_id = FACE_SPEC_PARAM_COUNT) const uint PARAM_COUNT = 1;
layout(constant_id = FACE_SPEC_OUT_VEC4) const uint OUT_VEC4 = 1;
layout(constant_id = FACE_SPEC_FRAME_LAYOUT) const uint FRAME_LAYOUT = FACE_FRAMES_BYTES;
layout(constant_id = FACE_SPEC_ADD_BIAS) const bool ADD_BIAS = false;
layout(constant_id = FACE_SPEC_SINGLE_BLOCK) const bool SINGLE_BLOCK = false;
layout(constant_id = FACE_SPEC_MAPS_STRIDE) const uint MAPS_STRIDE = 1;
layout(constant_id = FACE_SPEC_MAPS_OFFSET) const uint MAPS_OFFSET = 0;
layout(constant_id = FACE_SPEC_TO_CANDIDATE) const bool TO_CANDIDATE = false;
layout(constant_id = FACE_SPEC_VERTEX_COUNT) const uint VERTEX_COUNT = 1;
layout(constant_id = FACE_SPEC_SFI_PATCHES_0) const uint SFI_PATCHES_0 = 0;
layout(constant_id = FACE_SPEC_SFI_PATCHES_0 + 1) const uint SFI_PATCHES_1 = 0;
layout(constant_id = FACE_SPEC_SFI_PATCHES_0 + 2) const uint SFI_PATCHES_2 = 0;
layout(constant_id = FACE_SPEC_SFI_TABLE_BASE_0) const uint SFI_TABLE_BASE_0 = 0;
layout(constant_id = FACE_SPEC_SFI_TABLE_BASE_0 + 1) const uint SFI_TABLE_BASE_1 = 0;
layout(constant_id = FACE_SPEC_SFI_TABLE_BASE_0 + 2) const uint SFI_TABLE_BASE_2 = 0;
layout(constant_id = FACE_SPEC_SFI_MAPS_OFFSET_0) const uint SFI_MAPS_OFFSET_0 = 0;
layout(constant_id = FACE_SPEC_SFI_MAPS_OFFSET_0 + 1) const uint SFI_MAPS_OFFSET_1 = 0;
layout(constant_id = FACE_SPEC_SFI_MAPS_OFFSET_0 + 2) const uint SFI_MAPS_OFFSET_2 = 0;
layout(constant_id = FACE_SPEC_MODELS) const uint MODELS = 1;
const uint G_TEXELS = (PARAM_COUNT + 3u) / 4u;
// shaders::model_texels (no ?: : a specialization constant's expression)
const uint MODEL_TEXELS = (PARAM_COUNT + 4u + (MODELS - 1u) * 4u * G_TEXELS) / 4u;
// Texel k of the stream's bias (FACE_BINDING_BIAS) of the regression pc.refinement names.
int bias_texel(uint stream, uint k) { return int((stream * MODELS + pc.refinement) * OUT_VEC4 + k); }
#endif

#endif
