// cca-track VIDEO... --init INIT.json... --out TRACK.csv...: the paper's
// tracker on one or more videos, advanced together on one backend.
#include "api/backend_choice.h"
#include "cca/options.h"
#include "device_list.h"
#include "common/initial_face.h"
#include "common/progress.h"
#include "common/shader_profile_output.h"
#include "common/tool_main.h"
#include "io/atomic_file.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "synth/overlay.h"
#include "init/init_fit.h"
#include "track/multi_tracker.h"
#include "track/photometric_backend.h"

#include <iostream>
#include <memory>
#include <array>
#include <optional>

namespace {

struct Arguments {
  std::vector<std::string> videos, inits, outs, overlays;
  std::string model, backend = "auto", device;
  std::string detector = "auto";  // for --init auto and --relocate
  int init_frames = 25;           // --init auto fits the landmarks of this many first frames
  face::LandmarkSequenceFitOptions init_fit;  // and its priors
  float init_animation_sigma_scale = 1.0f;
  bool relocate = true;           // look for a lost face with the detector
  int max_frames = 0;  // 0 = the whole video
  std::string profile_json;  // --profile FILE.json: device time per shader, stage and frame
  std::string regression_solver = cca::regression_solver_name(cca::RegressionSolver::kAuto);
  face::TrackerOptions tracker;
  std::string photometric_augment = "gradient", photometric_normalize = "none", photometric_stats = "none";
};

// The backend, or the CPU photometric prototype when a normalization asks for it.
std::unique_ptr<face::TrackingBackend> make_backend(const Arguments& args, const face::CandideModel& model,
                                                    std::shared_ptr<const face::SfiLayouts> layouts,
                                                    const face::BackendLog& log) {
  const face::PhotometricBackendOptions photometric{args.tracker.photometric.normalize,
                                                    face::parse_photometric_basis(args.photometric_stats)};
  if (photometric.solve == face::PhotometricBasis::kNone && photometric.stats == face::PhotometricBasis::kNone)
    return face::choose_backend(args.backend, args.device, layouts, log);
  if (args.backend != "cpu" && args.backend != "auto")
    throw std::runtime_error("--photometric-normalize and --photometric-stats run on the CPU prototype only (not --backend " +
                             args.backend + ")");
  return std::make_unique<face::PhotometricCpuBackend>(std::move(layouts), model, photometric);
}

// One video being tracked: its reader, outputs and the frames in flight
// (the one being tracked and the one decoded meanwhile).
struct Stream {
  std::string name;
  std::unique_ptr<face::VideoReader> video;
  std::unique_ptr<face::AtomicTextFile> csv;
  std::unique_ptr<face::AtomicVideoWriter> overlay;
  cv::Mat frame;  // the latest tracked frame (frame 0 at first)
  std::array<cv::Mat, 2> bgr;
  bool ended = false;
  int frames = 0;
  int lost = 0;  // frames with success = 0
  int relocated = 0, retrained = 0;
};

face::TrackRow row_of(int frame, double fps, const face::TrackedFrame& t, const face::MultiTracker& tracker, int s) {
  face::TrackRow row;
  row.frame = frame;
  row.timestamp = frame / fps;
  row.success = t.success;
  row.confidence = t.confidence;
  row.state = t.state;
  tracker.geometry(s).vertices_in_image(t.state, tracker.camera(s), row.vertices_in_image);
  return row;
}

void check_counts(const Arguments& args) {
  const size_t n = args.videos.size();
  if (args.inits.size() != n && args.inits.size() != 1)
    throw std::runtime_error("give one --init for every video (" + std::to_string(n) + ") or one for all");
  if (args.outs.size() != n) throw std::runtime_error("give one --out for every video (" + std::to_string(n) + ")");
  if (!args.overlays.empty() && args.overlays.size() != n)
    throw std::runtime_error("give one --overlay for every video, or none");
}

int run(Arguments& args) {
  check_counts(args);
  args.tracker.photometric.augment_basis = face::parse_photometric_basis(args.photometric_augment);
  args.tracker.photometric.normalize = face::parse_photometric_basis(args.photometric_normalize);
  const face::CandideModel model = face::load_wfm(face::locate_model(args.model));
  const auto layouts = face::SfiLayouts::build(model);
  std::vector<Stream> streams(args.videos.size());
  std::vector<face::InitialFace> inits;
  face::tools::InitialFaces initial_faces(model, args.detector, "cca-track");
  initial_faces.set_auto_frames(args.init_frames);
  for (float& sigma : args.init_fit.animation_sigma) sigma *= args.init_animation_sigma_scale;
  initial_faces.set_auto_fit(args.init_fit);
  for (size_t s = 0; s < streams.size(); ++s) {
    Stream& st = streams[s];
    st.name = args.videos[s];
    st.video = std::make_unique<face::VideoReader>(args.videos[s]);
    if (!st.video->read(st.frame)) throw std::runtime_error("video '" + st.name + "' has no frame");
    inits.push_back(initial_faces.resolve(args.inits.size() == 1 ? args.inits[0] : args.inits[s], st.frame, st.name));
    // Outputs are opened before training so that an unwritable path fails fast.
    st.csv = std::make_unique<face::AtomicTextFile>(args.outs[s]);
    st.csv->stream() << face::track_csv_header(model.vertex_count()) << "\n";
    if (!args.overlays.empty())
      st.overlay = std::make_unique<face::AtomicVideoWriter>(args.overlays[s], st.video->fps(), st.frame.size(),
                                                             face::VideoCodec::kH264);
  }

  face::TrackerOptions options = args.tracker;
  options.regression.solver = cca::parse_regression_solver(args.regression_solver.c_str());
  const face::BackendLog log = [](std::string_view line) { std::cerr << "cca-track: " << line << "\n"; };
  face::MultiTracker tracker(options, make_backend(args, model, layouts, log), layouts);
  for (size_t s = 0; s < streams.size(); ++s) {
    const face::FaceGeometry geometry(model, inits[s].shape_units);
    tracker.add_stream(geometry, inits[s].camera, inits[s].state, face::to_grey(streams[s].frame));
  }
  if (args.relocate)
    tracker.set_relocator([&](int s, const cv::Mat& grey) { return initial_faces.relocate(grey, inits[s]); });
  std::cerr << "cca-track: backend " << tracker.backend().name() << ", variant " << args.tracker.variant << ", "
            << streams.size() << (streams.size() == 1 ? " stream" : " streams") << ", trained in "
            << static_cast<int>(tracker.training_seconds(0) * 1000) << " ms";
  if (streams.size() == 1 && inits[0].fit_rms_px > 0) std::cerr << ", initial fit rms " << inits[0].fit_rms_px << " px";
  std::cerr << "\n";

  std::optional<face::tools::RunProfile> profile;
  if (!args.profile_json.empty()) profile.emplace(args.profile_json, "cca-track", tracker.backend());

  auto emit = [&](size_t s, const face::TrackedFrame& t) {
    Stream& st = streams[s];
    const face::TrackRow row = row_of(st.frames, st.video->fps(), t, tracker, static_cast<int>(s));
    face::write_track_row(st.csv->stream(), row);
    st.lost += !t.success;
    st.relocated += t.relocated;
    st.retrained += t.retrained;
    if (st.overlay) {
      face::synth::draw_tracked_mesh(st.frame, row, model.triangles);
      st.overlay->write(st.frame);
    }
    ++st.frames;
  };
  for (size_t s = 0; s < streams.size(); ++s) {
    face::TrackedFrame first;
    first.state = tracker.state(static_cast<int>(s));
    emit(s, first);
  }

  const int total = args.max_frames > 0 ? args.max_frames : streams[0].video->frame_count_hint();
  face::tools::Progress progress("cca-track", total);
  // Frame `index` of every stream into the tracker's frame buffers (and its
  // BGR image into slot `slot` for the overlay); which streams still had one.
  std::array<std::vector<cv::Mat>, 2> greys{std::vector<cv::Mat>(streams.size()), std::vector<cv::Mat>(streams.size())};
  std::array<std::vector<bool>, 2> live{std::vector<bool>(streams.size()), std::vector<bool>(streams.size())};
  auto decode = [&](int index, int slot) {
    bool any = false;
    for (size_t s = 0; s < streams.size(); ++s) {
      Stream& st = streams[s];
      cv::Mat& grey = greys[slot][s] = tracker.frame_buffer(static_cast<int>(s), st.frame.size());
      if (args.max_frames > 0 && index >= args.max_frames) st.ended = true;
      if (!st.ended && !st.video->read(st.bgr[slot])) st.ended = true;
      live[slot][s] = !st.ended;
      if (st.ended) {
        // A stream that has ended keeps its last frame so the others go on
        // (the other buffer holds it); its rows stop.
        const cv::Mat& last = greys[1 - slot][s];
        if (last.empty()) face::to_grey(st.frame, grey);
        else last.copyTo(grey);
        continue;
      }
      face::to_grey(st.bgr[slot], grey);
      any = true;
    }
    return any;
  };
  // While the device tracks one frame of every stream, the next is decoded.
  int slot = 0;
  bool more = decode(1, slot);
  for (int index = 1; more; ++index) {
    tracker.submit(greys[slot]);
    more = decode(index + 1, 1 - slot);
    const std::vector<face::TrackedFrame> results = tracker.collect();
    if (profile) profile->frame_done();
    for (size_t s = 0; s < streams.size(); ++s) {
      if (!live[slot][s]) continue;
      streams[s].frame = streams[s].bgr[slot];
      emit(s, results[s]);
    }
    progress.update(index + 1);
    slot = 1 - slot;
  }
  progress.finish();
  if (profile) profile->finish(static_cast<int>(streams.size()));
  for (Stream& st : streams) {
    if (st.overlay) st.overlay->commit();
    st.csv->commit();
    std::cerr << "cca-track: " << st.frames << " frames of " << st.name << " written, " << st.lost << " lost, " << st.relocated
              << " restarted from the detector, " << st.retrained << " retrained\n";
  }
  // A damaged video keeps the rows of the frames before the damage (they are
  // good), but the run is not a success: exit 2 tells "short CSV written"
  // from 1, "nothing written".
  int status = 0;
  for (size_t s = 0; s < streams.size(); ++s)
    if (streams[s].video->ended_early()) {
      std::cerr << "cca-track: error: " << streams[s].video->early_end_message() << "; the " << streams[s].frames
                << " frames before it are in " << args.outs[s] << "\n";
      status = 2;
    }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  CLI::App app{"Tracks 3-D head pose and 9 facial animation units through videos with the linear CCA tracker of "
               "Ybanez Zepeda, Davoine and Charbit, trained on each video's first frame. Several videos are "
               "tracked together (one --init, or one per video; one --out per video). Formats: see docs/CONTRACT.md."};
  app.add_option("VIDEO", args.videos, "the video(s) to track")->required();
  app.add_option("--init", args.inits, "INIT.json for frame 0 (pose, camera, shape/animation units, or 2-D points), "
                                       "or auto: detect the face in frame 0 and fit the model to it")
      ->required();
  app.add_option("--detector", args.detector, "face detector for --init auto: dlib (68 landmarks), haar (box only), "
                                              "or auto (dlib when built in and installed)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "dlib", "haar"}));
  app.add_option("--init-frames", args.init_frames,
                 "--init auto fits one shape to the landmarks of this many first frames (1: frame 0 alone)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--init-landmark-sigma", args.init_fit.landmark_sigma,
                 "--init auto: a landmark's expected error, in face widths")
      ->capture_default_str();
  app.add_option("--init-shape-sigma", args.init_fit.shape_sigma,
                 "--init auto: the spread of a shape unit's vertex displacement across people, in face widths")
      ->capture_default_str();
  app.add_option("--init-pitch-sigma", args.init_fit.pitch_sigma_deg,
                 "--init auto: a prior on the start's pitch around level, in degrees (0: none)")
      ->capture_default_str();
  app.add_option("--init-robust-rounds", args.init_fit.robust_rounds,
                 "--init auto: refits that weigh down landmarks off their vertex in every frame (0: none)")
      ->capture_default_str();
  app.add_option("--init-animation-sigma-scale", args.init_animation_sigma_scale,
                 "--init auto: scales every animation unit's prior spread around neutral")
      ->capture_default_str();
  app.add_option("--out", args.outs, "TRACK.csv to write per video (written whole or not at all)")->required();
  app.add_option("--overlay", args.overlays, "also write each video with the mesh drawn on it");
  app.add_option("--variant", args.tracker.variant, "1, 2 or 3 stabilized face images (paper section 4)")
      ->capture_default_str()->check(CLI::IsMember({1, 2, 3}));
  app.add_option("--backend", args.backend, "cpu, vulkan, or auto (Vulkan when a device is present)")
      ->capture_default_str();
  app.add_option("--device", args.device, "Vulkan device index or name substring (default: $CCA_VK_DEVICE, then "
                                          "discrete > integrated > CPU)");
  face::tools::add_list_devices_flag(app, "cca-track");
  app.add_option("--model", args.model, face::tools::kModelOptionHelp);
  app.add_option("--alpha", args.tracker.alpha, "reference update weight alpha of eq. 11")->capture_default_str();
  app.add_option("--iterations", args.tracker.iterations, "iterations of eq. 10 per stage and frame")->capture_default_str();
  app.add_flag("--train-invariance,!--no-train-invariance", args.tracker.train_invariance,
               "train each stage to ignore the other stages' parameters (default on; off = the paper's training)");
  app.add_option("--regression-solver", args.regression_solver,
                 "how G is fitted: auto (ridge-cholesky wherever it gives spectral's G), spectral (Weenink's CCA, "
                 "the reference) or ridge-cholesky")
      ->capture_default_str()->check(CLI::IsMember({"auto", "spectral", "ridge-cholesky"}));
  app.add_flag("--relocate,!--no-relocate", args.relocate,
               "after losing the face, look for it with the detector (and retrain when it has changed); "
               "default on, off = wait for it where it was last seen");
  app.add_option("--photometric-train", args.tracker.photometric.augment_states,
                 "zero-target training rows of brightness changes per stage (0: none)")
      ->capture_default_str();
  app.add_option("--photometric-augment", args.photometric_augment,
                 "what those rows change: gain (gain, offset), gradient (also linear gradients), regions (per band)")
      ->capture_default_str();
  app.add_option("--photometric-normalize", args.photometric_normalize,
                 "project a brightness basis (none, gain, gradient, regions) out of every residual, in training and "
                 "tracking; CPU prototype backend")
      ->capture_default_str();
  app.add_option("--photometric-stats", args.photometric_stats,
                 "project it out of the loss test's residual only (none, gain, gradient, regions); CPU prototype")
      ->capture_default_str();
  face::tools::add_profile_option(app, args.profile_json);
  app.add_option("--frames", args.max_frames, "track at most this many frames (0: all)")->check(CLI::NonNegativeNumber);
  CCA_TOOL_MAIN(app, argc, argv, "cca-track", [&] { return run(args); });
}
