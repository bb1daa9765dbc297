// cca-track VIDEO... --init INIT.json|auto --out TRACK.csv...|-: the paper's
// tracker on one or more inputs (video files, cameras, network streams,
// image folders), one or several faces each, all advanced together on one
// backend. The work is in video_job (one input) and track_loop (the batches).
#include "api/backend_choice.h"
#include "cca/options.h"
#include "device_list.h"
#include "faces/initial_faces.h"
#include "common/progress.h"
#include "common/shader_profile_output.h"
#include "common/tool_main.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "init/init_fit.h"
#include "stop_request.h"
#include "track/multi_tracker.h"
#include "track/photometric_backend.h"
#include "track_loop.h"
#include "video_job.h"
#include "track/training_memory.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

namespace {

struct Arguments {
  std::vector<std::string> videos, inits, outs, overlays;
  std::vector<int> cameras;       // --camera N: the same as the input camera:N
  face::RosterOptions roster;     // --max-faces and how faces are found, lost and ended
  double images_fps = 25.0;
  std::optional<bool> keep_up;    // --keep-up / --no-keep-up (default: live sources keep up)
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

void check_counts(const Arguments& args) {
  const size_t n = args.videos.size();
  if (n == 0) throw std::runtime_error("give a VIDEO (file, image folder or pattern, stream URL) or --camera N");
  if (args.inits.size() != n && args.inits.size() != 1)
    throw std::runtime_error("give one --init for every input (" + std::to_string(n) + ") or one for all");
  if (!args.overlays.empty() && args.overlays.size() != n)
    throw std::runtime_error("give one --overlay for every input, or none");
  if (args.outs.size() == 1 && args.outs[0] == "-") return;
  if (args.outs.size() != n)
    throw std::runtime_error("give one --out for every input (" + std::to_string(n) + "), or --out - for JSON lines");
  for (const std::string& out : args.outs)
    if (out == "-") throw std::runtime_error("--out - (JSON lines on standard output) stands alone, for every input");
}

int run(Arguments& args) {
  for (int camera : args.cameras) args.videos.push_back("camera:" + std::to_string(camera));
  check_counts(args);
  args.roster.Check();
  args.tracker.photometric.augment_basis = face::parse_photometric_basis(args.photometric_augment);
  args.tracker.photometric.normalize = face::parse_photometric_basis(args.photometric_normalize);
  args.tracker.Check();  // before any input is opened or output written
  const face::CandideModel model = face::load_wfm(face::locate_model(args.model));
  const auto layouts = face::SfiLayouts::build(model);
  face::InitialFaces initial_faces(model, args.detector,
                                   [](const std::string& line) { std::cerr << "cca-track: " << line << "\n"; });
  initial_faces.set_auto_frames(args.init_frames);
  for (float& sigma : args.init_fit.animation_sigma) sigma *= args.init_animation_sigma_scale;
  initial_faces.set_auto_fit(args.init_fit);

  const bool json_lines = args.outs.size() == 1 && args.outs[0] == "-";
  face::DecodeSignal signal;
  face::tools::JobContext context{model, nullptr, initial_faces, signal, json_lines ? &std::cout : nullptr};
  std::vector<std::unique_ptr<face::tools::VideoJob>> jobs;
  for (size_t v = 0; v < args.videos.size(); ++v) {
    face::tools::JobSettings settings;
    settings.init = args.inits.size() == 1 ? args.inits[0] : args.inits[v];
    if (!json_lines) settings.csv_path = args.outs[v];
    if (!args.overlays.empty()) settings.overlay_path = args.overlays[v];
    settings.max_frames = args.max_frames;
    settings.roster = args.roster;
    settings.source.images_fps = args.images_fps;
    settings.keep_up = args.keep_up;
    jobs.push_back(std::make_unique<face::tools::VideoJob>(args.videos[v], settings, context));
  }
  // With one input (or none usable) a bad input is the run's one error line.
  auto none_left = [&] { return std::none_of(jobs.begin(), jobs.end(), [](const auto& job) { return job->running(); }); };
  for (const auto& job : jobs) job->find_start();
  if (none_left()) throw std::runtime_error(jobs.front()->failure());

  face::TrackerOptions options = args.tracker;
  options.regression.solver = cca::parse_regression_solver(args.regression_solver.c_str());
  const face::BackendLog log = [](std::string_view line) { std::cerr << "cca-track: " << line << "\n"; };
  face::MultiTracker tracker(options, make_backend(args, model, layouts, log), layouts);
  context.tracker = &tracker;
  // A live source runs until it ends or the user stops it; then every output
  // keeps the rows so far.
  std::optional<face::tools::StopRequest> stop;
  if (std::any_of(jobs.begin(), jobs.end(), [](const auto& job) { return job->live(); })) stop.emplace();

  if (args.relocate)
    tracker.set_relocator([&](int s, const cv::Mat& grey) -> std::optional<face::State> {
      for (const auto& job : jobs)
        if (job->owns(s)) return job->relocate(s, grey);
      return std::nullopt;
    });
  for (const auto& job : jobs) job->start();
  if (none_left()) throw std::runtime_error(jobs.front()->failure());
  std::cerr << "cca-track: backend " << tracker.backend().name() << ", variant " << args.tracker.variant << ", "
            << jobs.size() << (jobs.size() == 1 ? " input, " : " inputs, ") << tracker.stream_count()
            << (tracker.stream_count() == 1 ? " face" : " faces") << " at the start\n";

  std::optional<face::tools::RunProfile> profile;
  if (!args.profile_json.empty()) profile.emplace(args.profile_json, "cca-track", tracker.backend());
  int total = 0;
  for (const auto& job : jobs) total += std::max(0, job->frame_count_hint());
  face::tools::Progress progress("cca-track", total);
  face::tools::track_all(jobs, tracker, signal, [&](int done) {
    if (profile) profile->frame_done();
    progress.update(done);
  });
  progress.finish();
  if (face::tools::StopRequest::requested()) std::cerr << "cca-track: stopped; writing what was tracked\n";
  if (profile) profile->finish(tracker.stream_count());
  // Exit 2: some input failed or ended short, and the others' outputs were
  // written; 1 (also from main on any error): nothing was.
  int failed = 0, written = 0;
  for (const auto& job : jobs) {
    failed += !job->close("cca-track");
    written += job->frames_done() > 0;
  }
  if (written == 0) return 1;
  return failed > 0 ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  face::keep_freed_training_memory();  // a start-up speed-up only: nothing to say where it has no effect
  Arguments args;
  CLI::App app{"Tracks 3-D head pose and 9 facial animation units through videos with the linear CCA tracker of "
               "Ybanez Zepeda, Davoine and Charbit, trained on each video's first frame. Several inputs are "
               "tracked together (one --init, or one per input; one --out per input, or --out - for JSON lines on "
               "standard output), each with up to --max-faces faces. Formats: see docs/CONTRACT.md."};
  app.add_option("VIDEO", args.videos,
                 "what to track: video files, image folders, file patterns (frames/%06d.png), cameras "
                 "(/dev/videoN, camera:N) or network streams (rtsp://, http://, tcp://, udp:// URLs)");
  app.add_option("--camera", args.cameras, "also track camera N (the same as the input camera:N)");
  app.add_option("--max-faces", args.roster.max_faces,
                 "faces tracked per input: every face the detector finds becomes a stream with its own face_id")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--detect-every", args.roster.detect_every,
                 "frames between searches for new faces (and faces that come back) with --max-faces > 1, and "
                 "for the face with one when --init auto finds none in frame 0")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--forget-after", args.roster.forget_after,
                 "with --max-faces > 1: lost frames before a face is ended (its rows stop; its id is kept if it "
                 "comes back near where it left)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_flag_function(
      "--keep-up,!--no-keep-up", [&](std::int64_t count) { args.keep_up = count > 0; },
      "live sources: drop the frames the tracker cannot keep up with (and report them untracked; never frame 0, "
      "where the start is) rather than fall behind; --no-keep-up tracks every frame however late (default: keep "
      "up with cameras and streams)");
  app.add_option("--images-fps", args.images_fps, "frame rate given to image folders and patterns (timestamps)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--init", args.inits, "INIT.json for frame 0 (pose, camera, shape/animation units, or 2-D points), "
                                       "or auto: detect the face in frame 0 and fit the model to it (with "
                                       "--max-faces > 1: every face, in frame 0 and later)")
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
  app.add_option("--init-head-height-sigma-scale", args.init_fit.head_height_sigma_scale,
                 "--init auto: the head height shape unit's spread (chin and jaw line against the inner face), in "
                 "--init-shape-sigma's")
      ->capture_default_str();
  app.add_option("--init-pitch-sigma", args.init_fit.pitch_sigma_deg,
                 "--init auto: a prior on the start's pitch around --init-pitch, in degrees (0: none)")
      ->capture_default_str();
  app.add_option("--init-pitch", args.init_fit.pitch_center_deg,
                 "--init auto: the centre of --init-pitch-sigma's prior, in degrees (0: level; + the face turned "
                 "down); e.g. scripts/pitch_by_appearance.py's answer")
      ->check(CLI::Range(-90.0f, 90.0f))
      ->capture_default_str();
  app.add_option("--init-robust-rounds", args.init_fit.robust_rounds,
                 "--init auto: refits that weigh down landmarks off their vertex in every frame (0: none)")
      ->capture_default_str();
  app.add_option("--init-animation-sigma-scale", args.init_animation_sigma_scale,
                 "--init auto: scales every animation unit's prior spread around neutral")
      ->capture_default_str();
  app.add_option("--out", args.outs,
                 "TRACK.csv to write per input (written whole at the end, or not at all), or - for JSON lines on "
                 "standard output, one per face and frame as soon as it is tracked")
      ->required();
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
  app.add_option("--first-step", args.tracker.first_step,
                 "fraction of Δb applied at each stage's first iteration (eq. 10: 1)")
      ->capture_default_str();
  app.add_option("--step", args.tracker.step,
                 "fraction of Δb applied at the later iterations (eq. 10: 1; damped steps keep the iterations from "
                 "overshooting, see docs/TRACKING.md, Conditioning)")
      ->capture_default_str();
  app.add_option("--eyes-step", args.tracker.eyes_step,
                 "fraction of Δb applied at every iteration of the eyes-and-brows stage (0: as --first-step/--step; "
                 "1 reads blinks more fully, see docs/TRACKING.md, Blinks and the eyes' step)")
      ->capture_default_str();
  app.add_option("--refine-scale", args.tracker.refinement.scale,
                 "train a second G per stage on perturbations this fraction of the training ranges, for the "
                 "iterations near the answer (0: one G, as the paper)")
      ->capture_default_str();
  app.add_option("--refine-animation-scale", args.tracker.refinement.animation_scale,
                 "the same for the animation units' ranges")
      ->capture_default_str();
  app.add_option("--refine-from", args.tracker.refinement.from_iteration,
                 "the first iteration of each stage that uses the refinement's G")
      ->capture_default_str();
  app.add_option("--region-correlation", args.tracker.regions.min_correlation,
                 "loss test: a frame is lost when a region of SFI_1 correlates less than this with its reference")
      ->capture_default_str();
  app.add_option("--region-training-visibility", args.tracker.regions.min_training_visibility,
                 "loss test: leave out the regions of SFI_1 that training saw less squarely than this (mean |cos| of "
                 "the viewing angle; 0: judge them all)")
      ->capture_default_str();
  app.add_option("--region-current-visibility", args.tracker.regions.min_current_visibility,
                 "loss test: on a frame whose regions mismatch, leave out those the tracked state sees less squarely "
                 "than this (0: judge them all)")
      ->capture_default_str();
  app.add_option("--min-training-facing", args.tracker.min_training_facing,
                 "training: leave out the pixels whose surface faced the camera at the start less squarely than this "
                 "(|cos| of the viewing angle; 0: train on every pixel)")
      ->capture_default_str();
  app.add_option("--reanchor-visibility", args.tracker.regions.reanchor_visibility,
                 "retrain a model that saw part of the face less squarely than --region-training-visibility on the "
                 "first frame tracked in place that sees every region at least this squarely (0: never)")
      ->capture_default_str();
  app.add_option("--predict", args.tracker.motion_prediction,
                 "start each frame this fraction of the last frame's head motion ahead (0: at the last state)")
      ->capture_default_str();
  app.add_flag("--train-invariance,!--no-train-invariance", args.tracker.train_invariance,
               "train each stage to ignore the other stages' parameters (default on; off = the paper's training)");
  app.add_option("--train-rotation", args.tracker.perturbation.rotation_deg,
                 "largest rotation of the training perturbations, degrees (paper: 20)")
      ->capture_default_str();
  app.add_option("--ridge", args.tracker.regression.ridge,
                 "Tikhonov damping of G, relative to A1's largest squared singular value (0: the minimum-norm fit)")
      ->capture_default_str();
  app.add_option("--regression-solver", args.regression_solver,
                 "how G is fitted: auto (ridge-cholesky wherever it gives spectral's G), spectral (Weenink's CCA, "
                 "the reference) or ridge-cholesky")
      ->capture_default_str()->check(CLI::IsMember({"auto", "spectral", "ridge-cholesky"}));
  app.add_flag("--relocate,!--no-relocate", args.relocate,
               "after losing the face, look for it with the detector (and retrain when it has changed); "
               "default on, off = wait for it where it was last seen");
  app.add_option("--photometric-train", args.tracker.photometric.augment_states,
                 "zero-target training rows of brightness changes per stage: G learns to ignore changes of light (0: none, as the paper)")
      ->capture_default_str();
  app.add_option("--photometric-augment", args.photometric_augment,
                 "what those rows change: gain (gain, offset), gradient (also linear gradients; side to side only in the eye "
                 "and mouth models), side-gradient (side to side only), regions (per band)")
      ->capture_default_str();
  app.add_option("--photometric-normalize", args.photometric_normalize,
                 "project a brightness basis (none, gain, gradient, side-gradient, regions) out of every residual, in training and "
                 "tracking; CPU prototype backend")
      ->capture_default_str();
  app.add_option("--photometric-stats", args.photometric_stats,
                 "project it out of the loss test's residual only (none, gain, gradient, side-gradient, regions); CPU prototype")
      ->capture_default_str();
  face::tools::add_profile_option(app, args.profile_json);
  app.add_option("--frames", args.max_frames, "track at most this many frames of each input (0: all)")->check(CLI::NonNegativeNumber);
  CCA_TOOL_MAIN(app, argc, argv, "cca-track", [&] { return run(args); });
}
