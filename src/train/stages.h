#pragma once
// The paper's three tracker variants (section 4) as ordered stages: each stage
// is one linear model, an SFI and the state entries it updates, trained on the
// union of the parameter groups' training grids. The same training points are
// used in all variants.

#include "model/face_state.h"
#include "sfi/sfi_layout.h"

#include <vector>

namespace face {

enum class ParamGroup { kPose, kLowerFace, kUpperFace };

struct StageSpec {
  SfiKind sfi;
  std::vector<ParamGroup> groups;  // updated entries and training states, in order
};

// 1: SFI_1 → all 15. 2: SFI_1 → pose + lower face, then SFI_2 → upper face.
// 3 (default): SFI_1 → pose, SFI_3 → lower face, SFI_2 → upper face.
std::vector<StageSpec> variant_stages(int variant);

std::vector<int> group_params(ParamGroup group);
// Training states per group: 317 pose, 200 lower face (mouth), 240 upper face.
int group_training_count(ParamGroup group);

}  // namespace face
