#include "startup_bench.h"

#include "track/multi_tracker.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <stdexcept>
#include <vector>

namespace face::tools {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

MultiTracker make_tracker(const BenchSequence& seq, const BenchSettings& s, int threads) {
  const auto layouts = SfiLayouts::build(seq.geometry->model());
  VulkanBackend* vulkan = nullptr;
  return MultiTracker(s.tracker, make_bench_backend(s, layouts, vulkan), layouts, threads);
}

}  // namespace

StartupFigure time_startup(const BenchSequence& seq, const BenchSettings& s, int streams, int threads) {
  if (streams < 1 || threads < 1) throw std::invalid_argument("start-up needs at least 1 stream and 1 training thread");
  MultiTracker tracker = make_tracker(seq, s, threads);  // the device is opened before the clock starts
  const std::clock_t cpu_start = std::clock();
  const auto start = Clock::now();
  for (int i = 0; i < streams; ++i)
    tracker.add_stream_async(*seq.geometry, seq.camera, seq.first_state, seq.greys.front());
  for (int i = 0; i < streams; ++i) tracker.wait_ready(i);
  StartupFigure f;
  f.backend = s.backend;
  f.streams = streams;
  f.threads = threads;
  f.total_s = seconds_since(start);
  f.per_stream_s = f.total_s / streams;
  f.cpu_s_per_stream = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC / streams;
  return f;
}

BesideFigure time_training_beside(const BenchSequence& seq, const BenchSettings& s, int streams) {
  if (seq.greys.size() < 2) throw std::invalid_argument("the benchmark needs a training frame and frames to track");
  if (streams < 1) throw std::invalid_argument("a training beside tracking needs at least 1 tracked stream");
  MultiTracker tracker = make_tracker(seq, s, 1);
  // The tracked streams share one model (their start-up is not what is measured).
  const auto layouts = SfiLayouts::build(seq.geometry->model());
  const TrainedFace shared = train_face(*seq.geometry, seq.camera, seq.first_state, seq.greys.front(), s.tracker, *layouts);
  for (int i = 0; i < streams; ++i)
    tracker.add_trained_stream(*seq.geometry, seq.camera, seq.first_state, seq.greys.front().size(), shared);
  const int tracked = static_cast<int>(seq.greys.size()) - 1;
  int call = 0;
  std::vector<StreamFrame> frames(static_cast<std::size_t>(streams));
  auto one_batch = [&] {
    for (int i = 0; i < streams; ++i) frames[i] = {i, seq.greys[1 + call % tracked]};
    ++call;
    const auto start = Clock::now();
    tracker.track(frames);
    return 1000.0 * seconds_since(start);
  };
  for (int i = 0; i < 2; ++i) one_batch();  // pipelines are compiled on first use
  BesideFigure f;
  f.backend = s.backend;
  f.streams = streams;
  double before_ms = 0;
  for (; f.frames_before < std::max(s.frames, 10); ++f.frames_before) before_ms += one_batch();
  f.ms_per_frame_before = before_ms / f.frames_before;

  const auto start = Clock::now();
  const int added = tracker.add_stream_async(*seq.geometry, seq.camera, seq.first_state, seq.greys.front());
  std::vector<double> while_ms;
  while (tracker.status(added) == StreamStatus::kTraining) while_ms.push_back(one_batch());
  f.training_s = seconds_since(start);
  tracker.wait_ready(added);  // rethrows what the training threw
  f.frames_while_training = static_cast<int>(while_ms.size());
  if (!while_ms.empty()) {
    double sum = 0;
    for (double t : while_ms) sum += t;
    f.ms_per_frame_while_training = sum / static_cast<double>(while_ms.size());
    f.max_ms_while_training = *std::max_element(while_ms.begin(), while_ms.end());
  }
  const auto sync_start = Clock::now();
  tracker.add_stream(*seq.geometry, seq.camera, seq.first_state, seq.greys.front());
  f.sync_stall_ms = 1000.0 * seconds_since(sync_start);
  return f;
}

}  // namespace face::tools
