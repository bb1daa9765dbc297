#include "train/stages.h"

#include <numeric>
#include <stdexcept>

namespace face {

std::vector<StageSpec> variant_stages(int variant) {
  using G = ParamGroup;
  switch (variant) {
    case 1: return {{SfiKind::kPose, {G::kPose, G::kLowerFace, G::kUpperFace}}};
    case 2: return {{SfiKind::kPose, {G::kPose, G::kLowerFace}}, {SfiKind::kUpperFace, {G::kUpperFace}}};
    case 3:
      return {{SfiKind::kPose, {G::kPose}}, {SfiKind::kLowerFace, {G::kLowerFace}}, {SfiKind::kUpperFace, {G::kUpperFace}}};
  }
  throw std::invalid_argument("variant must be 1, 2 or 3 (got " + std::to_string(variant) + ")");
}

std::vector<int> group_params(ParamGroup group) {
  std::vector<int> out;
  switch (group) {
    case ParamGroup::kPose: out.resize(kPoseSize); std::iota(out.begin(), out.end(), 0); break;
    case ParamGroup::kLowerFace: out.resize(kLowerFaceCount); std::iota(out.begin(), out.end(), kLowerFaceFirst); break;
    case ParamGroup::kUpperFace: out.resize(kUpperFaceCount); std::iota(out.begin(), out.end(), kUpperFaceFirst); break;
  }
  return out;
}

int group_training_count(ParamGroup group) {
  switch (group) {
    case ParamGroup::kPose: return 317;
    case ParamGroup::kLowerFace: return 200;
    case ParamGroup::kUpperFace: return 240;
  }
  return 0;
}

}  // namespace face
