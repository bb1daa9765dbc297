#pragma once
// One benchmark run of cca-bench: N streams of the same pre-decoded
// synthetic sequence, each trained on its own (own state, x_ref and G),
// advanced together by MultiTracker::track on one backend, every call timed.

#include "backend/cpu_backend_options.h"
#include "backend/tracking_backend.h"
#include "backend/vulkan/shader_profile.h"
#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "train/tracker_options.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace face {
class VulkanBackend;
}

namespace face::tools {

struct BenchSequence {
  const FaceGeometry* geometry = nullptr;
  Camera camera;
  State first_state;
  std::vector<cv::Mat> greys;  // frame 0 trains; the rest are tracked, looping
};

struct BenchSettings {
  std::string backend;      // "cpu" or "vulkan"
  int streams = 1;
  int frames = 50;          // track() calls, each one frame of every stream
  TrackerOptions tracker;
  std::string device;       // Vulkan device selector
  CpuBackendOptions cpu;    // CPU backend: threads and AVX2 or scalar
  bool profile = true;      // Vulkan: device time per frame from timestamps on 10 extra, untimed frames
  std::uint32_t workgroup_size = 0, blocks = 0;
  std::string frame_layout = "auto";
  // Train the first stream only and give every other stream a copy of its
  // model (own memory, same values): start-up in seconds at thousands of
  // streams, the same tracking work.
  bool share_training = false;
};

// "Per frame" below is per track() call (one frame of every stream) unless it says "tracked frame".
// host_ms_per_frame is the timed wall time per frame less device_ms_per_frame.
struct BenchResult {
  std::string backend, device;
  int streams = 0, frames = 0;
  double tracked_frames_per_s = 0;
  double latency_ms_p50 = 0, latency_ms_p95 = 0;
  double host_ms_per_frame = 0, device_ms_per_frame = 0;
  std::uint64_t bytes_per_stream_host = 0, bytes_per_stream_device = 0;
  double training_s_per_stream = 0;
  double lost_fraction = 0;  // of tracked frames marked lost (a sanity check, not a speed)
  // Process CPU time (every thread, lavapipe's included) per timed frame: on
  // a loaded machine a steadier measure of the work than wall time.
  double cpu_ms_per_frame = 0;
  // CPU time of the thread that calls the tracker (submit, collect, the
  // host's decisions), per tracked frame of one stream: what the host pays
  // for a frame whatever the device. The frames are copied into the
  // backend's frame buffers by a feeder thread meanwhile, as a decoder
  // would write them (feeder_cpu_us_per_frame).
  double host_cpu_us_per_frame = 0;
  double feeder_cpu_us_per_frame = 0;
  std::string shader_times;  // "solve.comp 12.3 ms, ..." (medians per frame) when profiled
  vulkan::ProfileReport profile;  // per shader and stage, over the profiled frames
};

BenchResult run_bench(const BenchSequence& sequence, const BenchSettings& settings);

// The backend settings.backend names, set up as settings say; `vulkan`
// points at it when it is the Vulkan one (else nullptr).
std::unique_ptr<TrackingBackend> make_bench_backend(const BenchSettings& settings,
                                                    std::shared_ptr<const SfiLayouts> layouts, VulkanBackend*& vulkan);

}  // namespace face::tools
