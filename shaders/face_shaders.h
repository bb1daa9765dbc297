// The face shaders' SPIR-V, compiled at build time (vkc_add_shader_header)
// and linked into the face_shaders library; their interface is
// face_interface.h.
#pragma once

#include <cstdint>
#include <span>

namespace face::shaders {

enum class Kernel {
  kSolve,            // solve.comp: fused warp, residual and r·G partial sums
  kStats,            // stats.comp: residual statistics partial sums
  kReduce,           // reduce.comp: partial sums → Δb (with bias) or statistics
  kUpdateReference,  // update_reference.comp: eq. 11
  kWarp,             // warp.comp: samples, residuals and masks (tests, tools)
  kStep,             // step.comp: a batch's update of b and the patch maps at it
  kCommit,           // commit.comp: a batch's trusted candidate references become x_ref
  kFinish,           // finish.comp: a batch's states and statistics for the host
};
inline constexpr int kKernelCount = 8;

std::span<const std::uint32_t> spirv(Kernel kernel);
const char* kernel_name(Kernel kernel);  // "solve.comp", ...

}  // namespace face::shaders
