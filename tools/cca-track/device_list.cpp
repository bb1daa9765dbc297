#include "device_list.h"

#include "vk/error.h"
#include "vk/instance.h"
#include "vk/physical_device.h"

#include <iostream>

namespace face::tools {

int list_vulkan_devices(std::ostream& out, std::ostream& err, const char* tool_name) {
  try {
    vkc::InstanceOptions options;
    options.application_name = "cca-track --list-devices";
    options.log = [](std::string_view) {};  // nothing to report: no layer is asked for
    const vkc::Instance instance(options);
    const std::vector<vkc::DeviceInfo> devices = vkc::list_devices(instance);
    if (devices.empty()) {
      err << tool_name << ": error: no Vulkan device found (the driver lists none)\n";
      return 1;
    }
    for (const vkc::DeviceInfo& device : devices) out << device.describe() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << tool_name << ": error: no Vulkan device found: " << e.what() << "\n";
    return 1;
  }
}

void add_list_devices_flag(CLI::App& app, const char* tool_name) {
  // A flag callback runs before CLI11 checks the required options; CLI11's
  // exit() is silent on Success and RuntimeError and returns their status.
  app.add_flag_callback(
      "--list-devices",
      [tool_name] {
        if (list_vulkan_devices(std::cout, std::cerr, tool_name) != 0) throw CLI::RuntimeError(1);
        throw CLI::Success();
      },
      "list the Vulkan devices (index, name, type) and exit");
}

}  // namespace face::tools
