#pragma once
// cpu | vulkan | auto: which TrackingBackend a tracker runs on (cca-track's
// --backend and the public API's Options::backend). auto takes a Vulkan GPU
// when one is present, else the CPU backend (a software Vulkan device such as
// lavapipe only when named), and says which it took; an explicit vulkan
// without a device is an error.

#include "backend/tracking_backend.h"
#include "sfi/sfi_sampler.h"

#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace face {

// Receives one line per decision (which device, why the CPU); may be empty.
using BackendLog = std::function<void(std::string_view line)>;

// Throws std::runtime_error for an unknown name, vkc::Error when vulkan was
// asked for and no (or not the named) device can be used.
std::unique_ptr<TrackingBackend> choose_backend(const std::string& name, const std::string& device,
                                                std::shared_ptr<const SfiLayouts> layouts, const BackendLog& log);

}  // namespace face
