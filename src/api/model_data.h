#pragma once
// What a cca_tracker::Model holds: the parsed .wfm and the SFI layouts built
// from it once (shared by every Tracker on that model).

#include "model/candide_model.h"
#include "sfi/sfi_sampler.h"

#include <memory>
#include <string>

namespace cca_tracker::detail {

struct ModelData {
  std::string path;
  face::CandideModel model;
  std::shared_ptr<const face::SfiLayouts> layouts;
};

}  // namespace cca_tracker::detail
