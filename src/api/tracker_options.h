#pragma once
// The public Options' tuning fields as the tracker's own options (the rest
// keep the tracker's defaults, which are cca-track's too).

#include "cca_tracker/options.h"
#include "train/tracker_options.h"

namespace cca_tracker::detail {

face::TrackerOptions tracker_options(const Options& options);

}  // namespace cca_tracker::detail
