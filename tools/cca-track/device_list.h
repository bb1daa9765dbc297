#pragma once
// cca-track --list-devices: the Vulkan devices that --device and
// $CCA_VK_DEVICE can name, one line each (index, name, type, API version,
// driver), on standard output.

#include <CLI/CLI.hpp>

#include <iosfwd>

namespace face::tools {

// 0 after listing; 1 after one "<tool>: error: ..." line on `err` when there
// is no Vulkan driver or no device.
int list_vulkan_devices(std::ostream& out, std::ostream& err, const char* tool_name);

// --list-devices: lists and exits with that status as soon as it is parsed,
// whatever else is (not) on the command line.
void add_list_devices_flag(CLI::App& app, const char* tool_name);

}  // namespace face::tools
