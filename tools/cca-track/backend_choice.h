#pragma once
// --backend cpu | vulkan | auto: which TrackingBackend cca-track runs on.
// auto takes a Vulkan GPU when one is present, else the CPU backend (a
// software Vulkan device such as lavapipe only when named), and says which
// it took; an explicit vulkan without a device is an error.

#include "backend/tracking_backend.h"
#include "track/sfi_sampler.h"

#include <memory>
#include <string>

namespace face::tools {

std::unique_ptr<TrackingBackend> choose_backend(const std::string& name, const std::string& device,
                                                std::shared_ptr<const SfiLayouts> layouts);

}  // namespace face::tools
