#include "face_shaders.h"

#include <stdexcept>

#include "commit_spv.h"
#include "finish_spv.h"
#include "reduce_spv.h"
#include "solve_spv.h"
#include "stats_spv.h"
#include "step_spv.h"
#include "update_reference_spv.h"
#include "warp_spv.h"

namespace face::shaders {

std::span<const std::uint32_t> spirv(Kernel kernel) {
  switch (kernel) {
    case Kernel::kSolve: return solve_spv;
    case Kernel::kStats: return stats_spv;
    case Kernel::kReduce: return reduce_spv;
    case Kernel::kUpdateReference: return update_reference_spv;
    case Kernel::kWarp: return warp_spv;
    case Kernel::kStep: return step_spv;
    case Kernel::kCommit: return commit_spv;
    case Kernel::kFinish: return finish_spv;
  }
  throw std::invalid_argument("unknown face shader kernel");
}

const char* kernel_name(Kernel kernel) {
  switch (kernel) {
    case Kernel::kSolve: return "solve.comp";
    case Kernel::kStats: return "stats.comp";
    case Kernel::kReduce: return "reduce.comp";
    case Kernel::kUpdateReference: return "update_reference.comp";
    case Kernel::kWarp: return "warp.comp";
    case Kernel::kStep: return "step.comp";
    case Kernel::kCommit: return "commit.comp";
    case Kernel::kFinish: return "finish.comp";
  }
  return "unknown.comp";
}

}  // namespace face::shaders
