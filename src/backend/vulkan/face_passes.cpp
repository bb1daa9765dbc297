// The per-iteration host step: BackendState::run_pass.
#include "backend/vulkan/backend_state.h"

#include "face_interface.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace face::vulkan {

ResidualStats stats_record(const float* record) {
  static_assert(FACE_STATS_CELLS == kSfiCells && FACE_STATS_REGION_SUMS == kRegionSumCount,
                "the statistics record must hold RegionSums of every cell");
  ResidualStats out;
  out.valid = static_cast<int>(std::lround(record[0]));
  out.residual_sq = record[1];
  out.reference_sum = record[2];
  out.reference_sq = record[3];
  for (int c = 0; c < kSfiCells; ++c) {
    auto sum = [&](int s) { return static_cast<double>(record[4 + kSfiCells * s + c]); };
    out.cells[c] = {sum(0), sum(1), sum(2), sum(3), sum(4), sum(5)};
  }
  return out;
}
namespace {

using shaders::Kernel;
constexpr VkDeviceSize kVec4 = 4 * sizeof(float);

void check_request(const PassRequest& r, const StageShape& shape, int stream_count) {
  if (r.maps.size() != r.streams.size())
    throw std::invalid_argument(std::to_string(r.maps.size()) + " patch maps for " + std::to_string(r.streams.size()) +
                                " streams");
  for (std::size_t i = 0; i < r.streams.size(); ++i) {
    if (r.streams[i] < 0 || r.streams[i] >= stream_count)
      throw std::out_of_range("no stream " + std::to_string(r.streams[i]) + " in the Vulkan backend");
    if (!r.maps[i] || r.maps[i]->patch_count() != static_cast<int>(shape.patches))
      throw std::invalid_argument("patch maps were computed for another SFI layout");
  }
  if (r.kernel == Kernel::kUpdateReference) {  // two slots of one stream would race on its x_ref
    std::vector<int> sorted(r.streams.begin(), r.streams.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw std::invalid_argument("update_reference got the same stream twice in one call");
  }
}

}  // namespace

std::uint32_t BackendState::blocks_for(std::uint32_t pixels) const {
  const std::uint32_t wg = pipelines.workgroup_size();
  const std::uint32_t most = std::max<std::uint32_t>(1, pixels / (2 * wg));
  if (options.blocks_per_stream) return std::min(options.blocks_per_stream, most);
  // A CPU device runs a workgroup per thread, but a second dispatch (the
  // reduce pass) costs more there (~40 µs on lavapipe) than splitting one
  // stream's few thousand pixels over threads saves: one block per slot.
  if (context.device().quirks().is_software_rasterizer) return 1;
  return std::clamp<std::uint32_t>(pixels / (8 * wg), 1, most);  // about 8 pixels per invocation
}

const float* BackendState::run_pass(const PassRequest& r) {
  check_idle("a single pass");
  const StageShape& shape = streams.stages().at(r.stage);
  check_request(r, shape, streams.stream_count());
  const auto slots = static_cast<std::uint32_t>(r.streams.size());
  if (slots == 0) return nullptr;
  const bool sums = r.kernel == Kernel::kSolve || r.kernel == Kernel::kStats;
  const std::uint32_t out_vec4 =
      r.kernel == Kernel::kSolve ? shape.out_vec4 : r.kernel == Kernel::kStats ? FACE_STATS_VEC4 : 1u;
  const std::uint32_t blocks = blocks_for(shape.pixels);
  const bool single_block = blocks == 1;  // the pass writes the results itself: no reduce dispatch
  const VkDeviceSize table_bytes = VkDeviceSize(shape.patches) * kPatchMapFloats * sizeof(float);

  // Host writes into mapped memory; vkQueueSubmit makes them visible to the device.
  frames.flush(context);
  call.slots.reserve(context, slots * sizeof(shaders::FaceSlot), false);
  call.patch_maps.reserve(context, slots * table_bytes, false);
  if (sums) {
    if (!single_block) call.partials.reserve(context, VkDeviceSize(slots) * blocks * out_vec4 * kVec4, false);
    call.deltas.reserve(context, VkDeviceSize(slots) * out_vec4 * kVec4, false);
  }
  if (r.kernel == Kernel::kWarp) call.warp_out.reserve(context, VkDeviceSize(slots) * shape.pixels * kVec4, false);
  auto* slot_records = call.slots.buffer().as<shaders::FaceSlot>().data();
  std::byte* tables = call.patch_maps.buffer().bytes().data();
  for (std::uint32_t i = 0; i < slots; ++i) {
    slot_records[i] = frames.slot(r.streams[i]);
    slot_records[i].stream = static_cast<std::uint32_t>(r.streams[i]);
    std::memcpy(tables + i * table_bytes, r.maps[i]->table.data(), table_bytes);
  }

  const vkc::DescriptorSet& set = sets.get(r.stage);
  const bool bias = r.kernel == Kernel::kSolve;
  const PipelineKey key{r.kernel, shape.pixels, shape.patches, shape.params, shape.models, out_vec4, bias,
                        single_block};
  const vkc::ComputePipeline& pass = pipelines.get(key);
  const vkc::ComputePipeline* reduce =
      sums && !single_block ? &pipelines.get({Kernel::kReduce, shape.pixels, shape.patches, shape.params, shape.models,
                                              out_vec4, bias, false})
                            : nullptr;
  const shaders::FacePush push{slots, blocks, r.alpha, 0u, 0u, 0u, 0u, 1.0f, r.refinement ? 1u : 0u};
  const std::string& sfi = streams.layouts()[shape.sfi].name;
  // What a capture tool or a validation message shows for the dispatch.
  const std::string region = " · stage " + std::to_string(r.stage) + " (" + sfi + ") · " + std::to_string(slots) +
                             (slots == 1 ? " stream" : " streams");
  context.run(shaders::kernel_name(r.kernel), [&](vkc::CommandBuffer& cmd) {
    profile.begin(cmd);
    cmd.bind_descriptor_set(pipelines.layout(), set);
    cmd.push_constants(pipelines.layout(), push);
    cmd.bind_pipeline(pass);
    {
      const vkc::ScopedLabel label(cmd, shaders::kernel_name(r.kernel) + region);
      profile.before(cmd, r.kernel, r.stage, sfi);
      cmd.dispatch(blocks, slots);
      profile.after(cmd);
    }
    if (reduce) {
      cmd.buffer_barrier(call.partials.buffer(), vkc::kComputeWrite, vkc::kComputeRead,
                         "every block's partial sums before the reduce pass adds them");
      cmd.bind_pipeline(*reduce);
      const vkc::ScopedLabel label(cmd, shaders::kernel_name(Kernel::kReduce) + region);
      profile.before(cmd, Kernel::kReduce, r.stage, sfi);
      cmd.dispatch(vkc::group_count(VkDeviceSize(slots) * out_vec4, pipelines.workgroup_size()));
      profile.after(cmd);
    }
    if (sums) {
      cmd.buffer_barrier(call.deltas.buffer(), vkc::kComputeWrite, vkc::kHostRead,
                         "the results before the host reads the mapped buffer");
    } else if (r.kernel == Kernel::kWarp) {
      cmd.buffer_barrier(call.warp_out.buffer(), vkc::kComputeWrite, vkc::kHostRead,
                         "the warp samples before the host reads the mapped buffer");
    } else {
      cmd.buffer_barrier(streams.model(r.stage).buffer(), vkc::kComputeWrite, vkc::kComputeRead,
                         "the updated x_ref before the passes of later calls read it");
    }
  });
  profile.collect();
  if (sums) return call.deltas.buffer().as<float>().data();
  if (r.kernel == Kernel::kWarp) return call.warp_out.buffer().as<float>().data();
  return nullptr;
}

}  // namespace face::vulkan
