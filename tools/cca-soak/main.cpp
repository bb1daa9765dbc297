// cca-soak VIDEO --init INIT.json: N streams tracked together over a long
// video (decoded one frame at a time, looped when --frames asks for more),
// sampling the process's resident memory every K frames, to show that memory
// stays flat over thousands of frames. Writes frame,rss_mb,... as CSV and
// prints the start, end and largest RSS and the slope per 1000 frames.
#include "api/backend_choice.h"
#include "common/progress.h"
#include "common/tool_main.h"
#include "io/atomic_file.h"
#include "io/init_json.h"
#include "io/video.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "init/init_fit.h"
#include "track/multi_tracker.h"
#include "track/training_memory.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace {

struct Arguments {
  std::string video, init, out, model, backend = "cpu", device;
  int streams = 16, frames = 0, every = 50;
  face::TrackerOptions tracker;
};

// Resident set size of this process, from /proc/self/statm (pages).
double rss_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  if (!(statm >> pages_total >> pages_resident)) throw std::runtime_error("cannot read /proc/self/statm");
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Sample {
  int frame;
  double rss_mb, seconds;
  int lost;  // streams marked lost at this frame
};

// Least-squares slope of RSS against frame, in MB per 1000 frames, over the
// samples from `first` on.
double slope_per_1000(const std::vector<Sample>& samples, std::size_t first) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = first; i < samples.size(); ++i) {
    const double x = samples[i].frame, y = samples[i].rss_mb;
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double d = n * sxx - sx * sx;
  return n < 2 || d == 0 ? 0.0 : 1000.0 * (n * sxy - sx * sy) / d;
}

int run(const Arguments& args) {
  const face::CandideModel model = face::load_wfm(face::locate_model(args.model));
  const auto layouts = face::SfiLayouts::build(model);
  auto video = std::make_unique<face::VideoReader>(args.video);
  cv::Mat frame;
  if (!video->read(frame)) throw std::runtime_error("video '" + args.video + "' has no frame");
  const face::InitialFace init = face::resolve_init(face::read_init_json(args.init), model, frame.size());
  face::AtomicTextFile csv(args.out);  // opened first, so an unwritable path fails before the long run

  const face::BackendLog log = [](std::string_view line) { std::cerr << "cca-soak: " << line << "\n"; };
  face::MultiTracker tracker(args.tracker, face::choose_backend(args.backend, args.device, layouts, log), layouts);
  const face::FaceGeometry geometry(model, init.shape_units);
  const cv::Mat first = face::to_grey(frame);
  for (int s = 0; s < args.streams; ++s) tracker.add_stream(geometry, init.camera, init.state, first);

  const int total = args.frames > 0 ? args.frames : video->frame_count_hint();
  std::cerr << "cca-soak: backend " << tracker.backend().name() << ", " << args.streams << " streams, "
            << (total > 0 ? std::to_string(total) : "all") << " frames of " << args.video << ", RSS every "
            << args.every << " frames\n";
  const auto start = std::chrono::steady_clock::now();
  std::vector<Sample> samples;
  auto sample = [&](int index, int lost) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    samples.push_back({index, rss_mb(), seconds, lost});
  };
  sample(0, 0);

  face::tools::Progress progress("cca-soak", total);
  std::vector<cv::Mat> greys(static_cast<std::size_t>(args.streams));
  int index = 1;
  for (; args.frames == 0 || index < args.frames; ++index) {
    if (!video->read(frame)) {
      if (video->frames_read() <= 1) throw std::runtime_error("video '" + args.video + "' has a single frame");
      if (args.frames == 0) break;
      video = std::make_unique<face::VideoReader>(args.video);  // loop: start the video again
      if (!video->read(frame)) throw std::runtime_error("video '" + args.video + "' could not be read again");
    }
    std::fill(greys.begin(), greys.end(), face::to_grey(frame));
    int lost = 0;
    for (const face::TrackedFrame& t : tracker.track(greys)) lost += !t.success;
    if (index % args.every == 0) sample(index, lost);
    progress.update(index + 1);
  }
  progress.finish();
  if (samples.back().frame != index - 1) sample(index - 1, 0);

  csv.stream() << "frame,rss_mb,elapsed_s,lost_streams\n";
  for (const Sample& s : samples) {
    char row[96];
    std::snprintf(row, sizeof row, "%d,%.2f,%.2f,%d\n", s.frame, s.rss_mb, s.seconds, s.lost);
    csv.stream() << row;
  }
  csv.commit();

  double largest = 0;
  for (const Sample& s : samples) largest = std::max(largest, s.rss_mb);
  // The first tenth is left out of the "steady" slope: caches, pipelines and
  // allocator pools fill during the first frames.
  const std::size_t steady = samples.size() / 10;
  std::printf("cca-soak: %s, %d streams, %d frames in %.1f s: RSS start %.1f MB, end %.1f MB, max %.1f MB, "
              "slope %+.3f MB per 1000 frames (%+.3f after the first 10%%)\n",
              tracker.backend().name().c_str(), args.streams, index, samples.back().seconds, samples.front().rss_mb,
              samples.back().rss_mb, largest, slope_per_1000(samples, 0), slope_per_1000(samples, steady));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  face::keep_freed_training_memory();  // a start-up speed-up only: nothing to say where it has no effect
  Arguments args;
  CLI::App app{"Soak test: tracks N streams over a long video (decoded frame by frame, looped if --frames is "
               "longer) and samples the process's resident memory (RSS) every K frames, to show it stays flat."};
  app.add_option("VIDEO", args.video, "the video every stream tracks")->required();
  app.add_option("--init", args.init, "INIT.json for frame 0")->required();
  app.add_option("--out", args.out, "CSV to write: frame,rss_mb,elapsed_s,lost_streams")->required();
  app.add_option("--streams", args.streams, "streams tracked together")->capture_default_str()
      ->check(CLI::Range(1, 4096));
  app.add_option("--frames", args.frames, "frames per stream (0: the whole video once; more: loop it)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--every", args.every, "sample RSS every K frames")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--backend", args.backend, "cpu, vulkan, or auto (Vulkan when a GPU is present; the same rules as cca-track)")
      ->capture_default_str()->check(CLI::IsMember({"cpu", "vulkan", "auto"}));
  app.add_option("--device", args.device, "Vulkan device index or name substring");
  app.add_option("--variant", args.tracker.variant, "1, 2 or 3 SFIs")->capture_default_str()
      ->check(CLI::IsMember({1, 2, 3}));
  app.add_option("--model", args.model, face::tools::kModelOptionHelp);
  CCA_TOOL_MAIN(app, argc, argv, "cca-soak", [&] { return run(args); });
}
