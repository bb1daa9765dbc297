// cca-bench: tracked frames per second of the multi-stream tracker, CPU and
// Vulkan backends side by side, for several stream counts (--streams
// 1,8,64,256). Every stream tracks the same pre-decoded sequence (synthetic,
// or --video) but is trained on its own (own state, x_ref and G). Timing covers
// MultiTracker::track only; training is reported per stream. A benchmark,
// not a test: nothing here fails on a slow machine. On lavapipe the device
// work runs on LP_NUM_THREADS threads (1 = per core); say which you used.
// --startup measures start-up instead (startup_bench.h).
#include "bench_run.h"
#include "bench_sequence.h"
#include "startup_bench.h"
#include "common/shader_profile_output.h"
#include "common/tool_main.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "track/training_memory.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace {

using face::tools::BenchResult;
using face::tools::BenchSettings;

struct Arguments {
  std::vector<int> streams = {1, 8, 64, 256};
  std::string backend = "all";
  int frames = 50;
  int sequence_frames = 50;
  std::string video, init;  // --video PATH --init INIT.json|auto instead of the synthetic sequence
  bool json = false;
  std::string model;
  std::string profile_json;  // --profile FILE.json
  bool no_profile = false;
  // CPU backend configurations, each run in turn (e.g. --threads 1,2 --cpu-simd off,on).
  std::vector<int> cpu_threads = {0};
  std::vector<std::string> cpu_simd = {"auto"};
  // --startup: start-up figures instead of the tracking runs.
  bool startup = false;
  std::vector<int> startup_streams = {1, 64, 1024};
  std::vector<int> training_threads = {1, 2};
  int beside_streams = 64;
  BenchSettings settings;
};

// One run per backend, and for the CPU one per (SIMD, threads) pair asked for.
std::vector<BenchSettings> runs_of(const std::string& backend, const Arguments& args) {
  BenchSettings base = args.settings;
  base.backend = backend;
  if (backend != "cpu") return {base};
  std::vector<BenchSettings> out;
  for (const std::string& simd : args.cpu_simd)
    for (int threads : args.cpu_threads) {
      BenchSettings s = base;
      s.cpu.simd = face::parse_cpu_simd(simd);
      s.cpu.threads = threads;
      s.cpu.Check();
      out.push_back(s);
    }
  return out;
}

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
  std::printf("        CPU %.2f ms/frame (%.0f frames per CPU-second), tracking thread %.2f µs and feeder %.2f µs "
              "per tracked frame%s%s\n",
              r.cpu_ms_per_frame, r.cpu_ms_per_frame > 0 ? 1000.0 * r.streams / r.cpu_ms_per_frame : 0.0,
              r.host_cpu_us_per_frame, r.feeder_cpu_us_per_frame,
              r.shader_times.empty() ? "" : "; device ", r.shader_times.c_str());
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
          {"cpu_ms_per_frame", r.cpu_ms_per_frame},
          {"host_cpu_us_per_frame", r.host_cpu_us_per_frame},
          {"feeder_cpu_us_per_frame", r.feeder_cpu_us_per_frame},
          {"bytes_per_stream_host", r.bytes_per_stream_host},
          {"bytes_per_stream_device", r.bytes_per_stream_device},
          {"training_s_per_stream", r.training_s_per_stream},
          {"lost_fraction", r.lost_fraction},
          {"variant", args.settings.tracker.variant},
          {"iterations", args.settings.tracker.iterations},
          {"refine_scale", args.settings.tracker.refinement.scale},
          {"device", r.device},
          {"lp_num_threads", lp_threads()}};
}

// Start-up of every stream count with every training thread count, then a
// training beside tracking, per backend; a table, or one JSON object.
int run_startup(const Arguments& args, const std::vector<BenchSettings>& runs, const face::tools::LoadedSequence& loaded) {
  nlohmann::json startup = nlohmann::json::array(), beside = nlohmann::json::array();
  if (!args.json)
    std::printf("%-7s %8s %8s %10s %14s %18s\n", "backend", "streams", "threads", "total s", "s per stream",
                "CPU s per stream");
  std::vector<std::string> done;
  for (BenchSettings s : runs) {
    if (std::find(done.begin(), done.end(), s.backend) != done.end()) continue;  // once per backend
    done.push_back(s.backend);
    s.frames = args.frames;
    for (int streams : args.startup_streams)
      for (int threads : args.training_threads) {
        const face::tools::StartupFigure f = face::tools::time_startup(loaded.frames, s, streams, threads);
        if (args.json) {
          startup.push_back({{"backend", f.backend}, {"streams", f.streams}, {"threads", f.threads},
                             {"total_s", f.total_s}, {"per_stream_s", f.per_stream_s},
                             {"cpu_s_per_stream", f.cpu_s_per_stream}});
          continue;
        }
        std::printf("%-7s %8d %8d %10.2f %14.4f %18.4f\n", f.backend.c_str(), f.streams, f.threads, f.total_s,
                    f.per_stream_s, f.cpu_s_per_stream);
        std::fflush(stdout);
      }
    const face::tools::BesideFigure b = face::tools::time_training_beside(loaded.frames, s, args.beside_streams);
    if (args.json) {
      beside.push_back({{"backend", b.backend}, {"streams", b.streams}, {"frames_before", b.frames_before},
                        {"ms_per_frame_before", b.ms_per_frame_before},
                        {"frames_while_training", b.frames_while_training},
                        {"ms_per_frame_while_training", b.ms_per_frame_while_training},
                        {"max_ms_while_training", b.max_ms_while_training}, {"training_s", b.training_s},
                        {"sync_stall_ms", b.sync_stall_ms}});
      continue;
    }
    std::printf("%s, %d streams tracked while one more trains beside them: %.2f ms per frame before (%d frames), "
                "%.2f ms (max %.2f) while it trained (%d frames, %.2f s); trained on the tracking thread instead, "
                "it holds one frame up %.0f ms\n",
                b.backend.c_str(), b.streams, b.ms_per_frame_before, b.frames_before, b.ms_per_frame_while_training,
                b.max_ms_while_training, b.frames_while_training, b.training_s, b.sync_stall_ms);
  }
  if (args.json) {
    const nlohmann::json out = {{"sequence", loaded.description},
                                {"variant", args.settings.tracker.variant},
                                {"lp_num_threads", lp_threads()},
                                {"startup", startup},
                                {"training_beside_tracking", beside}};
    std::cout << out.dump(2) << "\n";
  }
  return 0;
}

int run(Arguments& args) {
  std::vector<std::string> backends;
  if (args.backend == "all" || args.backend == "cpu") backends.push_back("cpu");
  if (args.backend == "all" || args.backend == "vulkan") backends.push_back("vulkan");
  if (args.startup && args.settings.share_training)
    throw std::runtime_error("--startup trains every stream on its own; --share-training does not go with it");
  if (args.startup && !args.profile_json.empty()) throw std::runtime_error("--startup does not profile; drop --profile");
  const face::CandideModel model = face::load_wfm(face::locate_model(args.model));
  if (!args.profile_json.empty() && args.backend == "cpu")
    throw std::runtime_error("--profile needs the Vulkan backend (it reads device timestamps); use --backend vulkan "
                             "or all (the frames/s column times the CPU backend)");
  args.settings.profile = !args.no_profile;
  if (args.video.empty() != args.init.empty()) throw std::runtime_error("--video and --init go together");
  const face::tools::LoadedSequence loaded =
      args.video.empty() ? face::tools::synthetic_sequence(model, args.sequence_frames)
                         : face::tools::video_sequence(model, args.video, args.init, args.sequence_frames);
  const face::tools::BenchSequence& seq = loaded.frames;
  std::vector<BenchSettings> runs;
  for (const std::string& backend : backends)
    for (const BenchSettings& s : runs_of(backend, args)) runs.push_back(s);
  if (args.startup) return run_startup(args, runs, loaded);
  if (!args.json) {
    std::printf("cca-bench: %s", loaded.description.c_str());
    if (loaded.decode_ms_per_frame > 0)
      std::printf("; decoding + grey conversion %.2f ms/frame (not in the timings below)", loaded.decode_ms_per_frame);
    std::printf("\ncca-bench: variant %d, %d iterations per stage, %d timed frames per stream, LP_NUM_THREADS=%s\n",
                args.settings.tracker.variant, args.settings.tracker.iterations, args.frames, lp_threads().c_str());
    print_table_header();
  }
  nlohmann::json records = nlohmann::json::array(), profiles = nlohmann::json::array();
  std::string device_shown, cpu_shown;
  for (int streams : args.streams) {
    for (BenchSettings s : runs) {
      const std::string& backend = s.backend;
      s.streams = streams;
      s.frames = args.frames;
      const BenchResult r = face::tools::run_bench(seq, s);
      if (!args.profile_json.empty() && backend == "vulkan") {
        profiles.push_back(face::tools::profile_record(r.profile, r.device, streams));
        face::tools::print_profile_table(std::cerr, r.profile, face::tools::profile_title("cca-bench", streams));
      }
      if (args.json) {
        records.push_back(to_json(r, args));
        records.back()["sequence"] = loaded.description;
        records.back()["decode_ms_per_frame"] = loaded.decode_ms_per_frame;
        continue;
      }
      if (backend == "vulkan" && device_shown != r.device) std::printf("vulkan device: %s\n", (device_shown = r.device).c_str());
      if (backend == "cpu" && cpu_shown != r.device) std::printf("%s\n", (cpu_shown = r.device).c_str());
      print_row(r);
    }
  }
  if (args.json) std::cout << records.dump(2) << "\n";
  if (!args.profile_json.empty()) face::tools::write_profile_json(args.profile_json, "cca-bench", profiles);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  face::keep_freed_training_memory();  // a start-up speed-up only: nothing to say where it has no effect
  Arguments args;
  CLI::App app{"Tracked frames per second of the multi-stream tracker on the CPU and Vulkan backends, side by side."};
  app.add_option("--streams", args.streams, "stream counts to run, e.g. 1,8,64,256")->delimiter(',')->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--backend", args.backend, "cpu, vulkan or all")->capture_default_str()
      ->check(CLI::IsMember({"cpu", "vulkan", "all"}));
  app.add_option("--frames", args.frames, "timed frames per stream (after 2 untimed)")->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--sequence-frames", args.sequence_frames, "frames of the sequence, looped: the synthetic one's length, or how many of --video to decode")
      ->capture_default_str()->check(CLI::Range(1, 10000));
  app.add_option("--video", args.video, "track the first --sequence-frames frames of this video instead (decoded "
                                        "once; decoding is timed apart)");
  app.add_option("--init", args.init, "with --video: its INIT.json, or auto (detect the face in frame 0)");
  app.add_flag("--json", args.json, "one JSON record per (backend, streams) instead of the table");
  app.add_option("--device", args.settings.device, "Vulkan device index or name substring (default: $CCA_VK_DEVICE, then the best)");
  app.add_option("--variant", args.settings.tracker.variant, "1, 2 or 3 SFIs")->capture_default_str()
      ->check(CLI::IsMember({1, 2, 3}));
  app.add_option("--iterations", args.settings.tracker.iterations, "iterations per stage and frame")->capture_default_str();
  app.add_option("--refine-scale", args.settings.tracker.refinement.scale,
                 "the refinement's training ranges over the stage's (0: one G per stage)")
      ->capture_default_str();
  app.add_option("--threads", args.cpu_threads,
                 "CPU backend: worker threads per call, a list to compare (0: one per core, 1: no pool)")
      ->delimiter(',')->capture_default_str()->check(CLI::Range(0, 256));
  app.add_option("--cpu-simd", args.cpu_simd,
                 "CPU backend: auto, on (AVX2, fails without it) or off (scalar reference), a list to compare; "
                 "auto follows $CCA_CPU_SIMD")
      ->delimiter(',')->capture_default_str()->check(CLI::IsMember({"auto", "on", "off"}));
  app.add_option("--model", args.model, "candide3.wfm (default: $CCA_CANDIDE_MODEL, ../shared/data, installed data)");
  // Timestamps run on 10 extra, untimed frames (they slow lavapipe down), for the dev ms/f column and --profile.
  auto* no_profile =
      app.add_flag("--no-profile", args.no_profile, "Vulkan: skip the 10 timestamped frames (no dev ms/f)");
  face::tools::add_profile_option(app, args.profile_json)->excludes(no_profile);
  app.add_option("--workgroup-size", args.settings.workgroup_size, "Vulkan tuning: invocations per workgroup (0: auto)");
  app.add_option("--blocks", args.settings.blocks, "Vulkan tuning: workgroups per stream and pass (0: auto)");
  app.add_flag("--share-training", args.settings.share_training,
               "train the first stream only and copy its model to the others (start thousands of streams in seconds)");
  app.add_flag("--startup", args.startup,
               "instead of the tracking runs: time to start --startup-streams streams, each training its own model, "
               "on each --training-threads count, and the frame time of --beside-streams streams while one more "
               "trains beside them (JSON: one object with \"startup\" and \"training_beside_tracking\")");
  app.add_option("--startup-streams", args.startup_streams, "--startup: stream counts to start")
      ->delimiter(',')->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--training-threads", args.training_threads, "--startup: training thread counts to compare")
      ->delimiter(',')->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--beside-streams", args.beside_streams, "--startup: streams tracked while one more trains")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--frame-layout", args.settings.frame_layout, "Vulkan tuning: frames as auto, bytes, pairs or quads")
      ->capture_default_str()->check(CLI::IsMember({"auto", "bytes", "pairs", "quads"}));
  CCA_TOOL_MAIN(app, argc, argv, "cca-bench", [&] { return run(args); });
}
