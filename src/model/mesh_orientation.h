#pragma once
// The .wfm file does not promise a winding order, so the tracker orients every
// triangle once so that its normal (v1−v0)×(v2−v0) points out of the head: away
// from a point well behind the face mask.

#include "model/candide_model.h"

#include <array>
#include <vector>

namespace face {

std::vector<std::array<int, 3>> outward_triangles(const CandideModel& model);

}  // namespace face
