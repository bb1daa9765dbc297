#include "cca_tracker/options.h"

#include "api/errors.h"
#include "api/tracker_options.h"
#include "detect/detector_choice.h"

namespace cca_tracker {

void Options::check() const {
  if (backend != "cpu" && backend != "vulkan" && backend != "auto")
    throw Error("unknown backend '" + backend + "' (not available: use cpu, vulkan or auto)");
  detail::translate_errors([&] {
    face::parse_detector_kind(detector);
    detail::tracker_options(*this).Check();
  });
}

namespace detail {

face::TrackerOptions tracker_options(const Options& options) {
  face::TrackerOptions out;
  out.variant = options.variant;
  out.iterations = options.iterations;
  out.alpha = options.alpha;
  out.first_step = options.first_step;
  out.step = options.step;
  out.eyes_step = options.eyes_step;
  out.refinement.scale = options.refine_scale;
  out.refinement.from_iteration = options.refine_from;
  out.refinement.animation_scale = options.refine_animation_scale;
  out.motion_prediction = options.motion_prediction;
  out.train_invariance = options.train_invariance;
  out.photometric.augment_states = options.brightness_rows;
  return out;
}

}  // namespace detail
}  // namespace cca_tracker
