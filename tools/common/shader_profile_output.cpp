#include "common/shader_profile_output.h"

#include "io/atomic_file.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace face::tools {

CLI::Option* add_profile_option(CLI::App& app, std::string& path) {
  return app.add_option("--profile", path,
                        "Vulkan: time every dispatch with timestamps; min, median and max device ms per frame "
                        "per shader and stage, as a table on stderr and as JSON in this file");
}

VulkanBackend& profiled_backend(TrackingBackend& backend) {
  auto* vulkan = dynamic_cast<VulkanBackend*>(&backend);
  if (!vulkan)
    throw std::runtime_error("--profile needs the Vulkan backend (it reads device timestamps), not the " +
                             backend.name() + " backend; use --backend vulkan");
  return *vulkan;
}

namespace {

double dispatches_per_submit(const vulkan::ProfileReport& report) {
  std::uint64_t dispatches = 0;
  for (const vulkan::ShaderTimes& t : report.shaders) dispatches += t.dispatches;
  return report.submits ? static_cast<double>(dispatches) / static_cast<double>(report.submits) : 0.0;
}

}  // namespace

nlohmann::json profile_record(const vulkan::ProfileReport& report, const std::string& device, int streams) {
  nlohmann::json shaders = nlohmann::json::array();
  for (const vulkan::ShaderTimes& t : report.shaders)
    shaders.push_back({{"shader", t.shader},
                       {"stage", t.stage},
                       {"sfi", t.sfi},
                       {"dispatches", t.dispatches},
                       {"frames", t.frames},
                       {"min_ms", t.min_ms},
                       {"median_ms", t.median_ms},
                       {"max_ms", t.max_ms},
                       {"total_ms", t.total_ms}});
  return {{"backend", "vulkan"},
          {"device", device},
          {"streams", streams},
          {"frames", report.frames},
          {"submits", report.submits},
          {"dispatches_per_submit", dispatches_per_submit(report)},
          {"frame",
           {{"min_ms", report.frame_min_ms},
            {"median_ms", report.frame_median_ms},
            {"max_ms", report.frame_max_ms},
            {"total_ms", report.total_ms}}},
          {"shaders", shaders}};
}

std::string profile_title(const std::string& tool, int streams) {
  return tool + " profile, " + std::to_string(streams) + (streams == 1 ? " stream" : " streams");
}

void print_profile_table(std::ostream& out, const vulkan::ProfileReport& report, const std::string& title) {
  char line[160];
  out << title << ": device ms per frame over " << report.frames << " frames, " << report.submits << " submits ("
      << dispatches_per_submit(report) << " dispatches per submit)\n";
  std::snprintf(line, sizeof line, "  %-22s %5s %-6s %8s %9s %9s %9s\n", "shader", "stage", "SFI", "disp/f", "min",
                "median", "max");
  out << line;
  for (const vulkan::ShaderTimes& t : report.shaders) {
    const double per_frame = t.frames ? static_cast<double>(t.dispatches) / t.frames : 0.0;
    std::snprintf(line, sizeof line, "  %-22s %5d %-6s %8.1f %9.3f %9.3f %9.3f\n", t.shader.c_str(), t.stage,
                  t.sfi.c_str(), per_frame, t.min_ms, t.median_ms, t.max_ms);
    out << line;
  }
  std::snprintf(line, sizeof line, "  %-22s %5s %-6s %8s %9.3f %9.3f %9.3f\n", "all dispatches", "", "", "",
                report.frame_min_ms, report.frame_median_ms, report.frame_max_ms);
  out << line << std::flush;
}

void write_profile_json(const std::string& path, const std::string& tool, const nlohmann::json& runs) {
  AtomicTextFile file(path);
  file.stream() << nlohmann::json{{"tool", tool}, {"unit", "ms"}, {"runs", runs}}.dump(2) << "\n";
  file.commit();
}

RunProfile::RunProfile(std::string path, std::string tool, TrackingBackend& backend)
    : path_(std::move(path)), tool_(std::move(tool)), backend_(profiled_backend(backend)) {
  backend_.set_profiling(true);
  backend_.reset_profile();
}

void RunProfile::finish(int streams) {
  const vulkan::ProfileReport report = backend_.profile();
  print_profile_table(std::cerr, report, profile_title(tool_, streams));
  const nlohmann::json runs = nlohmann::json::array({profile_record(report, backend_.device().describe(), streams)});
  write_profile_json(path_, tool_, runs);
}

}  // namespace face::tools
