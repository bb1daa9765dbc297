#include "bench_run.h"

#include "frame_feeder.h"

#include "backend/cpu_backend.h"
#include "backend/vulkan/vulkan_backend.h"
#include "track/multi_tracker.h"
#include "train/stages.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>
#include <time.h>
#include <cstdio>
#include <stdexcept>

namespace face::tools {
namespace {

using Clock = std::chrono::steady_clock;

double thread_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) return 0.0;
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto at = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(at, values.size() - 1)];
}

// What the CPU backend keeps per stream: the trained face (G, means, x_ref); frames are only referenced.
std::uint64_t cpu_bytes_per_stream(const SfiLayouts& layouts, int variant) {
  std::uint64_t bytes = 0;
  std::array<bool, kSfiKindCount> used{};
  for (const StageSpec& spec : variant_stages(variant)) {
    std::uint64_t p = 0;
    for (ParamGroup g : spec.groups) p += group_params(g).size();
    const std::uint64_t n = static_cast<std::uint64_t>(layouts[spec.sfi].pixel_count());
    bytes += (n * p + n + p + p) * sizeof(float) + p * sizeof(int);
    used[static_cast<int>(spec.sfi)] = true;
  }
  for (int k = 0; k < kSfiKindCount; ++k)
    if (used[k]) bytes += layouts.layout[k].col.size() * sizeof(float);
  return bytes;
}

}  // namespace

std::unique_ptr<TrackingBackend> make_bench_backend(const BenchSettings& s, std::shared_ptr<const SfiLayouts> layouts,
                                                    VulkanBackend*& vulkan) {
  vulkan = nullptr;
  if (s.backend == "cpu") return std::make_unique<CpuBackend>(std::move(layouts), s.cpu);
  if (s.backend != "vulkan") throw std::invalid_argument("unknown backend '" + s.backend + "' (cpu or vulkan)");
  VulkanBackendOptions o;
  o.device = s.device;
  o.profile = false;  // timestamps slow lavapipe down: switched on after the timed frames
  o.workgroup_size = s.workgroup_size;
  o.blocks_per_stream = s.blocks;
  for (FrameLayout l : {FrameLayout::kAuto, FrameLayout::kBytes, FrameLayout::kPairs, FrameLayout::kQuads})
    if (s.frame_layout == frame_layout_name(l)) o.frame_layout = l;
  o.log = [](std::string_view) {};  // cca-bench prints the device itself
  auto backend = make_vulkan_backend(std::move(layouts), o);
  vulkan = backend.get();
  return backend;
}

BenchResult run_bench(const BenchSequence& seq, const BenchSettings& s) {
  if (seq.greys.size() < 2) throw std::invalid_argument("the benchmark needs a training frame and frames to track");
  const auto layouts = SfiLayouts::build(seq.geometry->model());
  VulkanBackend* vulkan = nullptr;
  MultiTracker tracker(s.tracker, make_bench_backend(s, layouts, vulkan), layouts);
  BenchResult r;
  r.backend = s.backend;
  r.streams = s.streams;
  r.frames = s.frames;
  r.device = vulkan ? vulkan->device().describe() : tracker.backend().name();  // "cpu (avx2, 2 threads)"

  double training = 0;
  int trained = 0;
  std::optional<TrainedFace> shared;
  for (int i = 0; i < s.streams; ++i) {
    if (!shared) {
      shared = train_face(*seq.geometry, seq.camera, seq.first_state, seq.greys[0], s.tracker, *layouts);
      training += shared->training_seconds;
      ++trained;
    }
    tracker.add_trained_stream(*seq.geometry, seq.camera, seq.first_state, seq.greys[0].size(), *shared);
    if (!s.share_training) shared.reset();
  }
  r.training_s_per_stream = training / trained;

  const int tracked = static_cast<int>(seq.greys.size()) - 1;
  const cv::Size size = seq.greys[0].size();
  auto frame_of = [&](int call) { return seq.greys[1 + call % tracked]; };
  // Each call tracks the frames the feeder copied into the backend's frame
  // buffers meanwhile; it fills the next buffers while the device works.
  FrameFeeder feeder;
  std::vector<cv::Mat> batch(s.streams), next(s.streams);
  for (int i = 0; i < s.streams; ++i) batch[i] = tracker.frame_buffer(i, size);
  feeder.start(frame_of(0), batch);
  feeder.wait();
  int lost = 0;
  auto one_call = [&](int call) {
    tracker.submit(batch);
    for (int i = 0; i < s.streams; ++i) next[i] = tracker.frame_buffer(i, size);
    feeder.start(frame_of(call + 1), next);
    const std::vector<TrackedFrame> out = tracker.collect();
    feeder.wait();
    std::swap(batch, next);
    return out;
  };
  // Two untimed calls first: pipelines are compiled on first use.
  constexpr int kWarmup = 2;
  for (int call = 0; call < kWarmup; ++call) one_call(call);

  std::vector<double> latency_ms;
  const std::clock_t cpu_start = std::clock();
  const double thread_start = thread_cpu_seconds(), feeder_start = feeder.cpu_seconds();
  for (int call = kWarmup; call < kWarmup + s.frames; ++call) {
    const auto start = Clock::now();
    const std::vector<TrackedFrame> out = one_call(call);
    latency_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    for (const TrackedFrame& t : out) lost += !t.success;
  }
  const double tracked_frames = static_cast<double>(s.frames) * s.streams;
  r.host_cpu_us_per_frame = 1e6 * (thread_cpu_seconds() - thread_start) / tracked_frames;
  r.feeder_cpu_us_per_frame = 1e6 * (feeder.cpu_seconds() - feeder_start) / tracked_frames;
  r.cpu_ms_per_frame = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC / s.frames;
  double total_ms = 0;
  for (double t : latency_ms) total_ms += t;
  r.tracked_frames_per_s = 1000.0 * s.streams * s.frames / total_ms;
  r.latency_ms_p50 = percentile(latency_ms, 0.5);
  r.latency_ms_p95 = percentile(latency_ms, 0.95);
  r.lost_fraction = static_cast<double>(lost) / (static_cast<double>(s.streams) * s.frames);
  if (vulkan) {
    if (s.profile) {
      // Device time from timestamps on a few more frames (not the timed ones: the queries cost time).
      const int profiled = std::min(s.frames, 10);
      vulkan->set_profiling(true);
      vulkan->reset_profile();
      for (int call = kWarmup + s.frames; call < kWarmup + s.frames + profiled; ++call) {
        one_call(call);
        vulkan->end_profile_frame();
      }
      vulkan->set_profiling(false);
      r.profile = vulkan->profile();
      for (const vulkan::ShaderTimes& t : r.profile.shaders) {
        char line[96];
        std::snprintf(line, sizeof line, "%s%s/%d %.3f", r.shader_times.empty() ? "ms/frame: " : ", ",
                      t.shader.c_str(), t.stage, t.median_ms);
        r.shader_times += line;
      }
      r.device_ms_per_frame = r.profile.total_ms / profiled;
    }
    r.bytes_per_stream_device = vulkan->device_bytes_per_stream();
    r.bytes_per_stream_host = vulkan->host_bytes_per_stream();
  } else {
    r.bytes_per_stream_host = cpu_bytes_per_stream(*layouts, s.tracker.variant);
  }
  r.host_ms_per_frame = std::max(0.0, total_ms / s.frames - r.device_ms_per_frame);
  return r;
}

}  // namespace face::tools
