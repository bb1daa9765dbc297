#pragma once
// --profile FILE.json, the same on every tool that tracks on the Vulkan
// backend: device time per shader and stage per frame (min, median, max;
// src/backend/vulkan/shader_profile.h) as a table on standard error and as
// JSON written whole or not at all. The JSON holds one record per profiled
// run (cca-bench: one per stream count):
//   {"tool": "cca-bench", "unit": "ms", "runs": [{"backend": "vulkan",
//    "device": ..., "streams": 64, "frames": 10, "submits": 10, "dispatches_per_submit": 40,
//    "frame": {"min_ms", "median_ms", "max_ms", "total_ms"},
//    "shaders": [{"shader": "solve.comp", "stage": 0, "sfi": "SFI_1",
//                 "dispatches", "frames", "min_ms", "median_ms", "max_ms", "total_ms"}, ...]}]}

#include "backend/vulkan/vulkan_backend.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>

namespace face::tools {

// Adds --profile FILE.json to `app`.
CLI::Option* add_profile_option(CLI::App& app, std::string& path);

// `backend` as the Vulkan backend, or std::runtime_error: profiling reads
// the device's timestamps, the CPU backend has none (time it with cca-bench).
VulkanBackend& profiled_backend(TrackingBackend& backend);

// One run's record (the elements of "runs").
nlohmann::json profile_record(const vulkan::ProfileReport& report, const std::string& device, int streams);
void print_profile_table(std::ostream& out, const vulkan::ProfileReport& report, const std::string& title);
std::string profile_title(const std::string& tool, int streams);  // "cca-bench profile, 64 streams"
// {"tool", "unit", "runs"} into `path`, atomically.
void write_profile_json(const std::string& path, const std::string& tool, const nlohmann::json& runs);

// A tool's whole run profiled, frame by frame: switches profiling on,
// closes a frame at each frame_done(), and finish() prints and writes it.
class RunProfile {
 public:
  // Throws as profiled_backend() does.
  RunProfile(std::string path, std::string tool, TrackingBackend& backend);
  void frame_done() { backend_.end_profile_frame(); }
  void finish(int streams);

 private:
  std::string path_, tool_;
  VulkanBackend& backend_;
};

}  // namespace face::tools
