#include "api/backend_choice.h"

#include "backend/cpu_backend.h"
#include "backend/vulkan/vulkan_backend.h"
#include "vk/error.h"

#include <stdexcept>

namespace face {

std::unique_ptr<TrackingBackend> choose_backend(const std::string& name, const std::string& device,
                                                std::shared_ptr<const SfiLayouts> layouts, const BackendLog& log) {
  auto say = [&](const std::string& line) {
    if (log) log(line);
  };
  if (name == "cpu") return std::make_unique<CpuBackend>(layouts);
  if (name != "vulkan" && name != "auto")
    throw std::runtime_error("unknown backend '" + name + "' (not available: use cpu, vulkan or auto)");
  VulkanBackendOptions options;
  options.device = device;
  options.log = [log](std::string_view line) {  // kept by the backend: a copy
    if (log) log(line);
  };
  try {
    auto vulkan = make_vulkan_backend(layouts, options);
    // A software Vulkan device (lavapipe) runs on the same cores as the CPU
    // backend, and slower: auto takes it only when asked by name or index.
    if (name == "auto" && device.empty() && vulkan->device().type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
      say("the only Vulkan device runs on the CPU (" + vulkan->device().name +
          "); using the CPU backend (backend vulkan uses it anyway)");
      return std::make_unique<CpuBackend>(layouts);
    }
    return vulkan;
  } catch (const vkc::Error& e) {
    if (name == "vulkan") throw;
    say(std::string("no usable Vulkan device (") + e.what() + "); using the CPU backend");
    return std::make_unique<CpuBackend>(layouts);
  }
}

}  // namespace face
