// cca-bench: tracked frames per second of the multi-stream tracker, CPU and
// Vulkan backends side by side, for several stream counts (--streams
// 1,8,64,256). Every stream tracks the same pre-decoded synthetic sequence
// but is trained on its own (own state, x_ref and G). Timing covers
// MultiTracker::track only; training is reported per stream. A benchmark,
// not a test: nothing here fails on a slow machine. On lavapipe the device
// work runs on LP_NUM_THREADS threads (1 = per core); say which you used.
#include "bench_run.h"
#include "common/tool_main.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "synth/sequence.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace {

using face::tools::BenchResult;
using face::tools::BenchSettings;

struct Arguments {
  std::vector<int> streams = {1, 8, 64, 256};
  std::string backend = "all";
  int frames = 50;
  int sequence_frames = 50;
  bool json = false;
  std::string model;
  BenchSettings settings;
};

std::string lp_threads() {
  const char* env = std::getenv("LP_NUM_THREADS");
  return env && *env ? env : "unset";
}

void print_table_header() {
  std::printf("%-7s %7s %12s %9s %9s %10s %10s %11s %11s %9s %6s\n", "backend", "streams", "frames/s", "p50 ms",
              "p95 ms", "host ms/f", "dev ms/f", "host KB/st", "dev KB/st", "train s", "lost");
}

void print_row(const BenchResult& r) {
  std::printf("%-7s %7d %12.0f %9.2f %9.2f %10.2f %10.2f %11.1f %11.1f %9.3f %5.1f%%\n", r.backend.c_str(), r.streams,
              r.tracked_frames_per_s, r.latency_ms_p50, r.latency_ms_p95, r.host_ms_per_frame, r.device_ms_per_frame,
              static_cast<double>(r.bytes_per_stream_host) / 1024.0,
              static_cast<double>(r.bytes_per_stream_device) / 1024.0, r.training_s_per_stream,
              100.0 * r.lost_fraction);
  if (!r.shader_times.empty()) std::printf("        %s\n", r.shader_times.c_str());
  std::fflush(stdout);
}

nlohmann::json to_json(const BenchResult& r, const Arguments& args) {
  return {{"backend", r.backend},
          {"streams", r.streams},
          {"frames", r.frames},
          {"tracked_frames_per_s", r.tracked_frames_per_s},
          {"latency_ms_p50", r.latency_ms_p50},
          {"latency_ms_p95", r.latency_ms_p95},
          {"host_ms_per_frame", r.host_ms_per_frame},
          {"device_ms_per_frame", r.device_ms_per_frame},
          {"bytes_per_stream_host", r.bytes_per_stream_host},
          {"bytes_per_stream_device", r.bytes_per_stream_device},
          {"training_s_per_stream", r.training_s_per_stream},
          {"lost_fraction", r.lost_fraction},
          {"variant", args.settings.tracker.variant},
          {"iterations", args.settings.tracker.iterations},
          {"device", r.device},
          {"lp_num_threads", lp_threads()}};
}

// The synthetic sequence, decoded to grey once, in memory.
face::tools::BenchSequence make_sequence(const face::CandideModel& model, int frames,
                                         std::unique_ptr<face::synth::SyntheticSequence>& keep) {
  face::synth::SynthOptions options;
  options.trajectory.frames = frames + 1;
  options.out_dir = "(in memory)";  // required by the options, never written
  keep = std::make_unique<face::synth::SyntheticSequence>(model, options);
  face::tools::BenchSequence seq;
  seq.geometry = &keep->scene().geometry();
  seq.camera = keep->scene().camera();
  seq.first_state = keep->state(0);
  for (int f = 0; f <= frames; ++f) {
    cv::Mat grey;
    cv::cvtColor(keep->frame(f).bgr, grey, cv::COLOR_BGR2GRAY);
    seq.greys.push_back(grey);
  }
  return seq;
}

int run(Arguments& args) {
  std::vector<std::string> backends;
  if (args.backend == "all" || args.backend == "cpu") backends.push_back("cpu");
  if (args.backend == "all" || args.backend == "vulkan") backends.push_back("vulkan");
  const face::CandideModel model = face::load_wfm(face::locate_model(args.model));
  std::unique_ptr<face::synth::SyntheticSequence> sequence;
  const face::tools::BenchSequence seq = make_sequence(model, args.sequence_frames, sequence);
  if (!args.json) {
    std::printf("cca-bench: variant %d, %d iterations per stage, %d timed frames per stream, LP_NUM_THREADS=%s\n",
                args.settings.tracker.variant, args.settings.tracker.iterations, args.frames, lp_threads().c_str());
    print_table_header();
  }
  nlohmann::json records = nlohmann::json::array();
  std::string device_shown;
  for (int streams : args.streams) {
    for (const std::string& backend : backends) {
      BenchSettings s = args.settings;
      s.backend = backend;
      s.streams = streams;
      s.frames = args.frames;
      const BenchResult r = face::tools::run_bench(seq, s);
      if (args.json) {
        records.push_back(to_json(r, args));
        continue;
      }
      if (backend == "vulkan" && device_shown != r.device) std::printf("vulkan device: %s\n", (device_shown = r.device).c_str());
      print_row(r);
    }
  }
  if (args.json) std::cout << records.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  CLI::App app{"Tracked frames per second of the multi-stream tracker on the CPU and Vulkan backends, side by side."};
  app.add_option("--streams", args.streams, "stream counts to run, e.g. 1,8,64,256")->delimiter(',')->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--backend", args.backend, "cpu, vulkan or all")->capture_default_str()
      ->check(CLI::IsMember({"cpu", "vulkan", "all"}));
  app.add_option("--frames", args.frames, "timed frames per stream (after 2 untimed)")->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--sequence-frames", args.sequence_frames, "length of the synthetic sequence (looped)")
      ->capture_default_str()->check(CLI::Range(1, 10000));
  app.add_flag("--json", args.json, "one JSON record per (backend, streams) instead of the table");
  app.add_option("--device", args.settings.device, "Vulkan device index or name substring (default: $CCA_VK_DEVICE, then the best)");
  app.add_option("--variant", args.settings.tracker.variant, "1, 2 or 3 SFIs")->capture_default_str()
      ->check(CLI::IsMember({1, 2, 3}));
  app.add_option("--iterations", args.settings.tracker.iterations, "iterations per stage and frame")->capture_default_str();
  app.add_option("--model", args.model, "candide3.wfm (default: $CCA_CANDIDE_MODEL, ../shared/data, installed data)");
  app.add_flag("--profile,!--no-profile", args.settings.profile,
               "Vulkan: device ms per frame and per shader, from timestamps on 10 extra untimed frames")
      ->capture_default_str();
  app.add_option("--workgroup-size", args.settings.workgroup_size, "Vulkan tuning: invocations per workgroup (0: auto)");
  app.add_option("--blocks", args.settings.blocks, "Vulkan tuning: workgroups per stream and pass (0: auto)");
  app.add_option("--frame-layout", args.settings.frame_layout, "Vulkan tuning: frames as auto, bytes, pairs or quads")
      ->capture_default_str()->check(CLI::IsMember({"auto", "bytes", "pairs", "quads"}));
  CCA_TOOL_MAIN(app, argc, argv, "cca-bench", [&] { return run(args); });
}
