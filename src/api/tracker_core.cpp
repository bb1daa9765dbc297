#include "api/tracker_core.h"

#include "api/backend_choice.h"
#include "api/model_data.h"
#include "api/tracker_options.h"
#include "backend/vulkan/vulkan_backend.h"

namespace cca_tracker::detail {

TrackerCore make_tracker_core(const Model& model, const Options& options) {
  options.check();
  const face::BackendLog log = options.log;
  auto backend = face::choose_backend(options.backend, options.device, model.data().layouts, log);
  TrackerCore core;
  core.backend_name = backend->name();
  if (const vkc::DeviceInfo* device = face::vulkan_device_of(*backend)) core.backend_name += " (" + device->name + ")";
  core.tracker = std::make_unique<face::MultiTracker>(tracker_options(options), std::move(backend), model.data().layouts);
  return core;
}

}  // namespace cca_tracker::detail
