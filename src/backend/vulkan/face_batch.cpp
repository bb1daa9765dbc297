// The whole-frame path: BackendState::submit_batch and collect_batch, and
// the one command buffer a batch is.
#include "backend/vulkan/backend_state.h"

#include "face_interface.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace face::vulkan {
namespace {

using shaders::Kernel;
constexpr VkDeviceSize kVec4 = 4 * sizeof(float);
constexpr vkc::Access kComputeReadWrite{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                        VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};

std::uint32_t sfi_bit(SfiKind sfi) { return 1u << static_cast<int>(sfi); }

// A pass's push constants (slot count and α are filled in per recording).
shaders::FacePush push_of(std::uint32_t blocks, std::uint32_t mode = 0, std::uint32_t pose_mask = 0,
                          std::uint32_t param_first = 0, std::uint32_t param_count = 0) {
  return {0u, blocks, 0.0f, mode, pose_mask, param_first, param_count, 1.0f, 0u};
}

std::vector<vkc::SpecConstant> directory_constants(const SfiDirectory& d) {
  std::vector<vkc::SpecConstant> out = {vkc::SpecConstant::u32(FACE_SPEC_VERTEX_COUNT, d.vertex_count)};
  for (std::uint32_t k = 0; k < kSfiKindCount; ++k) {
    out.push_back(vkc::SpecConstant::u32(FACE_SPEC_SFI_PATCHES_0 + k, d.patches[k]));
    out.push_back(vkc::SpecConstant::u32(FACE_SPEC_SFI_TABLE_BASE_0 + k, d.table_base[k]));
    out.push_back(vkc::SpecConstant::u32(FACE_SPEC_SFI_MAPS_OFFSET_0 + k, d.maps_offset[k]));
  }
  return out;
}

}  // namespace

void BackendState::check_idle(const char* doing) const {
  if (context.batch_pending())
    throw std::logic_error(std::string(doing) + " while a batch runs: collect() it first");
}

void BackendState::forget_candidate(int stream) {
  if (stream < static_cast<int>(has_candidate_.size())) has_candidate_[stream] = false;
}

PipelineKey BackendState::batch_key(Kernel kernel, int stage, bool candidates) const {
  const StageShape& shape = streams.stages().at(stage);
  const SfiDirectory& dir = geometry.directory();
  PipelineKey key{kernel, shape.pixels, shape.patches, shape.params, shape.models};
  const bool deltas = kernel == Kernel::kSolve || kernel == Kernel::kStep;
  key.out_vec4 = deltas ? shape.out_vec4 : kernel == Kernel::kStats ? FACE_STATS_VEC4 : 1u;
  key.add_bias = kernel == Kernel::kSolve;
  key.single_block = blocks_for(shape.pixels) == 1;
  key.maps_stride = dir.maps_stride;
  key.maps_offset = dir.maps_offset[static_cast<int>(shape.sfi)];
  key.to_candidate = kernel == Kernel::kUpdateReference || (kernel == Kernel::kStats && candidates);
  return key;
}

bool BackendState::recording_stale(const Recording& wanted) const {
  if (!recorded_ || *recorded_ != wanted) return true;
  for (std::size_t k = 0; k < streams.stages().size(); ++k)
    if (batch_sets.stale(static_cast<int>(k))) return true;
  return false;
}

void BackendState::record_batch(vkc::CommandBuffer& cmd, const Recording& r) {
  const std::vector<StageShape>& stages = streams.stages();
  const std::uint32_t n = r.slots;
  const BatchSettings& settings = r.settings;
  const bool candidates = settings.alpha < 1.0f;
  std::uint32_t used = 0;
  for (const StageShape& shape : stages) used |= sfi_bit(shape.sfi);
  const std::string region = " · " + std::to_string(n) + (n == 1 ? " stream" : " streams");

  batch_profile.begin(cmd);
  // The first synchronization scope covers the previous submits too.
  cmd.memory_barrier(vkc::kComputeWrite, kComputeReadWrite, "the previous batch's writes before this batch uses them");
  int bound = -1;
  auto pass = [&](Kernel kernel, int stage, shaders::FacePush push, std::uint32_t x, std::uint32_t y) {
    if (bound != stage) {
      cmd.bind_descriptor_set(pipelines.layout(), batch_sets.get(stage));
      bound = stage;
    }
    push.slot_count = n;
    push.alpha = settings.alpha;
    cmd.push_constants(pipelines.layout(), push);
    cmd.bind_pipeline(pipelines.get(batch_key(kernel, stage, candidates)));
    const std::string& sfi = streams.layouts()[stages[stage].sfi].name;
    {
      const vkc::ScopedLabel label(cmd, std::string(shaders::kernel_name(kernel)) + " · stage " +
                                            std::to_string(stage) + " (" + sfi + ")" + region);
      batch_profile.before(cmd, kernel, stage, sfi);
      cmd.dispatch(x, y);
      batch_profile.after(cmd);
    }
    cmd.memory_barrier(vkc::kComputeWrite, kComputeReadWrite,
                       std::string("what ") + shaders::kernel_name(kernel) + " wrote before the next pass uses it");
  };
  auto blocks = [&](int stage) { return blocks_for(stages[stage].pixels); };

  if (candidates)
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const int stage = static_cast<int>(k);
      pass(Kernel::kCommit, stage, push_of(blocks(stage)), blocks(stage), n);
    }
  const int last_stage = static_cast<int>(stages.size()) - 1;
  if (settings.iterations == 0) {
    pass(Kernel::kStep, 0, push_of(blocks(0), FACE_STEP_INIT | FACE_STEP_FINAL, used), n, 1);
  } else {
    pass(Kernel::kStep, 0, push_of(blocks(0), FACE_STEP_INIT, sfi_bit(stages[0].sfi)), n, 1);
  }
  for (int stage = 0; stage <= last_stage; ++stage) {
    const StageShape& shape = stages[stage];
    for (int it = 0; it < settings.iterations; ++it) {
      // The refinement's G (and bias) from refine_from on; the step pass adds the bias when several blocks sum.
      const std::uint32_t refinement = shape.models == 2 && it >= settings.refine_from ? 1u : 0u;
      shaders::FacePush solve = push_of(blocks(stage));
      solve.refinement = refinement;
      pass(Kernel::kSolve, stage, solve, blocks(stage), n);
      const bool last = stage == last_stage && it == settings.iterations - 1;
      const SfiKind next = it + 1 < settings.iterations ? shape.sfi : stages[std::min(stage + 1, last_stage)].sfi;
      const std::uint32_t mode = FACE_STEP_UPDATE | (last ? FACE_STEP_FINAL : 0u);
      shaders::FacePush push =
          push_of(blocks(stage), mode, last ? used : sfi_bit(next), shape.param_first, shape.params);
      push.step = settings.step_at(shape.sfi, it);
      push.refinement = refinement;
      pass(Kernel::kStep, stage, push, n, 1);
    }
  }
  const int pose_stage = streams.stage_of(SfiKind::kPose);
  pass(Kernel::kStats, pose_stage, push_of(blocks(pose_stage)), blocks(pose_stage), n);
  pass(Kernel::kFinish, pose_stage, push_of(blocks(pose_stage)), vkc::group_count(n, pipelines.workgroup_size()), 1);
  cmd.buffer_barrier(batch.results.buffer(), vkc::kComputeWrite, vkc::kHostRead,
                     "the batch's states and statistics before the host reads them");
  // SFI_1's candidate came with its statistics.
  if (candidates)
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const int stage = static_cast<int>(k);
      if (stage != pose_stage) pass(Kernel::kUpdateReference, stage, push_of(blocks(stage)), blocks(stage), n);
    }
}

void BackendState::submit_batch(std::span<const FrameRequest> requests, const BatchSettings& settings) {
  check_idle("submitting a batch");
  if (settings.iterations < 0) throw std::invalid_argument("a batch needs iterations ≥ 0");
  if (!(settings.alpha > 0.0f && settings.alpha <= 1.0f)) throw std::invalid_argument("a batch needs 0 < alpha ≤ 1");
  const int stream_count = streams.stream_count();
  std::vector<bool> listed(static_cast<std::size_t>(stream_count), false);
  for (const FrameRequest& q : requests) {
    if (q.stream < 0 || q.stream >= stream_count)
      throw std::out_of_range("no stream " + std::to_string(q.stream) + " in the Vulkan backend");
    if (listed[q.stream]) throw std::invalid_argument("stream " + std::to_string(q.stream) + " is listed twice in one batch");
    listed[q.stream] = true;
    if (!geometry.has(q.stream))
      throw std::logic_error("stream " + std::to_string(q.stream) + " has no geometry (set_geometry)");
  }
  if (submitted_) throw std::logic_error("a batch is submitted before the previous one was collected");
  const auto n = static_cast<std::uint32_t>(requests.size());
  results_.resize(n);
  submitted_ = true;
  if (n == 0) return;
  if (!shared_constants_set_) {
    pipelines.set_shared_constants(directory_constants(geometry.directory()));
    shared_constants_set_ = true;
  }
  has_candidate_.resize(static_cast<std::size_t>(stream_count), false);

  frames.flush(context);
  frames.release_outgrown();  // the previous batch is done with them (check_idle)
  std::uint32_t most_blocks = 1, most_out = FACE_STATS_VEC4;
  for (const StageShape& shape : streams.stages()) {
    most_blocks = std::max(most_blocks, blocks_for(shape.pixels));
    most_out = std::max(most_out, shape.out_vec4);
  }
  batch.slots.reserve(context, n * sizeof(shaders::FaceSlot), false);
  batch.patch_maps.reserve(context, VkDeviceSize(n) * geometry.directory().maps_stride * 2 * kVec4, false);
  batch.partials.reserve(context, VkDeviceSize(n) * most_blocks * most_out * kVec4, false);
  batch.deltas.reserve(context, VkDeviceSize(n) * most_out * kVec4, false);
  batch.states.reserve(context, n * 16 * sizeof(float), false);
  batch.entries.reserve(context, n * sizeof(shaders::FaceBatchEntry), false);
  batch.results.reserve(context, n * sizeof(shaders::FaceBatchResult), false);

  // Host writes into mapped memory; vkQueueSubmit makes them visible to the device.
  auto* slots = batch.slots.buffer().as<shaders::FaceSlot>().data();
  auto* entries = batch.entries.buffer().as<shaders::FaceBatchEntry>().data();
  for (std::uint32_t i = 0; i < n; ++i) {
    const FrameRequest& q = requests[i];
    slots[i] = frames.slot(q.stream);
    slots[i].stream = static_cast<std::uint32_t>(q.stream);
    shaders::FaceBatchEntry& e = entries[i];
    std::memcpy(e.start, q.start.data(), kStateSize * sizeof(float));
    e.start[kStateSize] = 0.0f;
    e.flags = q.commit_reference && has_candidate_[q.stream] ? FACE_BATCH_COMMIT : 0u;
  }

  const Recording wanted{n, settings, batch_profile.active()};
  if (recording_stale(wanted)) {
    context.record_batch([&](vkc::CommandBuffer& cmd) { record_batch(cmd, wanted); });
    recorded_ = wanted;
  }
  context.submit_batch("a batch of " + std::to_string(n) + " streams");
  for (const FrameRequest& q : requests) has_candidate_[q.stream] = settings.alpha < 1.0f;
}

std::span<const FrameResult> BackendState::collect_batch() {
  if (!submitted_) throw std::logic_error("collect() without a submitted batch");
  submitted_ = false;
  if (results_.empty()) return results_;
  context.wait_batch("a batch of " + std::to_string(results_.size()) + " streams");
  batch_profile.collect();
  const auto* out = batch.results.buffer().as<shaders::FaceBatchResult>().data();
  for (std::size_t i = 0; i < results_.size(); ++i) {
    FrameResult& r = results_[i];
    r.state = Eigen::Map<const State>(out[i].state);
    r.stats = stats_record(out[i].stats);
  }
  return results_;
}

}  // namespace face::vulkan
