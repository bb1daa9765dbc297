#pragma once
// The MultiTracker behind a public Tracker or a track_video run: the backend
// Options ask for, the tracker's tuning from Options, and the backend's name
// as the API reports it.

#include "cca_tracker/model.h"
#include "cca_tracker/options.h"
#include "track/multi_tracker.h"

#include <memory>
#include <string>

namespace cca_tracker::detail {

struct TrackerCore {
  std::unique_ptr<face::MultiTracker> tracker;
  std::string backend_name;  // e.g. "cpu (avx2, 2 threads)" or "vulkan (NVIDIA ...)"
};

// Checks `options` first (throws Error on bad ones, or as choose_backend does).
TrackerCore make_tracker_core(const Model& model, const Options& options);

}  // namespace cca_tracker::detail
