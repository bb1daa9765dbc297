// cca-track VIDEO --init INIT.json --out TRACK.csv: the paper's tracker on a video.
#include "common/progress.h"
#include "common/tool_main.h"
#include "io/atomic_file.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "synth/overlay.h"
#include "track/init_fit.h"
#include "track/tracker.h"

#include <iostream>
#include <memory>

namespace {

struct Arguments {
  std::string video, init, out, overlay, model, backend = "cpu";
  int variant = 3;
  int max_frames = 0;  // 0 = the whole video
  face::TrackerOptions tracker;
};

face::TrackRow row_of(int frame, double fps, const face::TrackedFrame& t, const face::Tracker& tracker) {
  face::TrackRow row;
  row.frame = frame;
  row.timestamp = frame / fps;
  row.success = t.success;
  row.confidence = t.confidence;
  row.state = t.state;
  tracker.geometry().vertices_in_image(t.state, tracker.camera(), row.vertices_in_image);
  return row;
}

int run(const Arguments& args) {
  if (args.backend != "cpu")
    throw std::runtime_error("backend '" + args.backend + "' is not available in this build (use --backend cpu)");
  if (args.init == "auto")
    throw std::runtime_error("--init auto needs the face detector, which this build does not have; give an INIT.json");
  const face::CandideModel model = face::load_wfm(face::locate_model(args.model));
  const face::InitSpec spec = face::read_init_json(args.init);
  face::VideoReader video(args.video);
  cv::Mat frame;
  if (!video.read(frame)) throw std::runtime_error("video '" + args.video + "' has no frame");
  const face::InitialFace init = face::resolve_init(spec, model, frame.size());
  const face::FaceGeometry geometry(model, init.shape_units);

  // Outputs are opened before the training so that an unwritable path fails fast.
  face::AtomicTextFile csv(args.out);
  csv.stream() << face::track_csv_header(model.vertex_count()) << "\n";
  std::unique_ptr<face::AtomicVideoWriter> overlay;
  if (!args.overlay.empty())
    overlay = std::make_unique<face::AtomicVideoWriter>(args.overlay, video.fps(), frame.size(), face::VideoCodec::kH264);

  face::TrackerOptions options = args.tracker;
  options.variant = args.variant;
  face::Tracker tracker(geometry, init.camera, init.state, face::to_grey(frame), options);
  std::cerr << "cca-track: backend cpu, variant " << options.variant << ", trained in "
            << static_cast<int>(tracker.training_seconds() * 1000) << " ms";
  if (init.fit_rms_px > 0) std::cerr << ", initial fit rms " << init.fit_rms_px << " px";
  std::cerr << "\n";

  face::TrackedFrame first;
  first.state = init.state;
  const face::TrackRow row0 = row_of(0, video.fps(), first, tracker);
  face::write_track_row(csv.stream(), row0);

  const int total = args.max_frames > 0 ? args.max_frames : video.frame_count_hint();
  auto draw = [&](cv::Mat& bgr, const face::TrackRow& row) {
    if (!overlay) return;
    face::synth::draw_tracked_mesh(bgr, row, model.triangles);
    overlay->write(bgr);
  };
  draw(frame, row0);

  face::tools::Progress progress("cca-track", total);
  int index = 1;
  while ((args.max_frames == 0 || index < args.max_frames) && video.read(frame)) {
    const face::TrackedFrame t = tracker.track(face::to_grey(frame));
    const face::TrackRow row = row_of(index, video.fps(), t, tracker);
    face::write_track_row(csv.stream(), row);
    draw(frame, row);
    progress.update(++index);
  }
  progress.finish();
  if (overlay) overlay->commit();
  csv.commit();
  std::cerr << "cca-track: " << index << " frames written to " << args.out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  CLI::App app{"Tracks 3-D head pose and 9 facial animation units through a video with the linear CCA tracker of "
               "Ybanez Zepeda, Davoine and Charbit, trained on the first frame. Formats: see CONTRACT.md."};
  app.add_option("VIDEO", args.video, "the video to track")->required();
  app.add_option("--init", args.init, "INIT.json for frame 0 (pose, camera, shape/animation units, or 2-D points)")->required();
  app.add_option("--out", args.out, "TRACK.csv to write (written whole or not at all)")->required();
  app.add_option("--overlay", args.overlay, "also write the video with the mesh drawn on it");
  app.add_option("--variant", args.variant, "1, 2 or 3 stabilized face images (paper section 4)")->capture_default_str()
      ->check(CLI::IsMember({1, 2, 3}));
  app.add_option("--backend", args.backend, "cpu")->capture_default_str();
  app.add_option("--model", args.model, "candide3.wfm (default: $CCA_CANDIDE_MODEL, ../shared/data, installed data)");
  app.add_option("--alpha", args.tracker.alpha, "reference update weight alpha of eq. 11")->capture_default_str();
  app.add_flag("--train-invariance,!--no-train-invariance", args.tracker.train_invariance,
               "train each stage to ignore the other stages' parameters (default on; off = the paper's training)");
  app.add_option("--iterations", args.tracker.iterations, "iterations of eq. 10 per stage and frame")->capture_default_str();
  app.add_option("--frames", args.max_frames, "track at most this many frames (0: all)")->check(CLI::NonNegativeNumber);
  CCA_TOOL_MAIN(app, argc, argv, "cca-track", [&] { return run(args); });
}
