// cca-synth: synthetic face sequences with exact ground truth, and mesh
// overlays of any TRACK.csv on its video. Thin front end over src/synth.

#include "common/progress.h"
#include "common/tool_main.h"
#include "detect/auto_init.h"
#include "model/face_geometry.h"
#include "model/model_locator.h"
#include "model/wfm_parser.h"
#include "synth/overlay_video.h"
#include "synth/photo_texture.h"
#include "synth/sequence.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <string>

namespace {

using face::synth::OverlayOptions;
using face::synth::SynthOptions;

// Options whose default differs with several faces (use_several_face_defaults):
// their help says both.
std::string both_defaults(const std::string& one_face, const std::string& several) {
  return " [default: " + one_face + "; " + several + " with --faces 2-3]";
}

void add_sequence_options(CLI::App& app, SynthOptions& o, std::string& codec, std::string& scenario) {
  auto& t = o.trajectory;
  auto& d = o.degradation;
  app.add_option("--out", o.out_dir,
                 "Output folder (created): video.mp4|.avi, init.json, truth.csv (and init_<id>.json per face with "
                 "several faces)");
  app.add_option("--faces", o.faces, "Faces in the video, 1-3, each its own person, motion and truth rows")
      ->capture_default_str();
  app.add_option("--scenario", scenario,
                 "What the faces do: " + face::synth::scenario_names() +
                     " [default: none for 1 face, cross for 2, cross-leave-return for 3]");
  app.add_option("--frames", t.frames, "Number of frames")->capture_default_str();
  app.add_option("--seed", t.seed, "Seed for the faces, background, motion and noise")->capture_default_str();
  app.add_option("--width", o.width, "Frame width in pixels" + both_defaults("360", "640"));
  app.add_option("--height", o.height, "Frame height in pixels" + both_defaults("288", "480"));
  app.add_option("--fps", t.fps, "Frame rate")->capture_default_str();
  app.add_option("--face-px", o.face_px, "Face width in pixels at the rest depth")->capture_default_str();
  app.add_option("--max-yaw", t.max_yaw_deg, "Largest |yaw| in degrees" + both_defaults("20", "10"));
  app.add_option("--max-pitch", t.max_pitch_deg, "Largest |pitch| in degrees" + both_defaults("10", "5"));
  app.add_option("--max-roll", t.max_roll_deg, "Largest |roll| in degrees" + both_defaults("10", "5"));
  app.add_option("--max-shift", t.max_shift,
                 "Largest sideways shift, in face widths (vertical: half)" + both_defaults("0.2", "0.05"));
  app.add_option("--depth-change", t.depth_change,
                 "Largest depth change, as a fraction of the rest depth" + both_defaults("0.15", "0.03"));
  app.add_option("--animation", t.animation,
                 "Expression amount: scales every unit's range (0: still face)" + both_defaults("1", "0.6"));
  app.add_option("--blink-rate", t.blink_rate, "Blinks per second (0: none)")->capture_default_str();
  app.add_option("--start-time", t.start_s,
                 "Seconds into the motion at frame 0 (0: frame 0 is frontal and neutral)")
      ->capture_default_str();
  app.add_flag("--own-shape", o.own_shape,
               "One face: give it a person's own shape units (as each of several faces has) instead of Candide's "
               "mean face");
  app.add_option("--noise", d.noise_sigma, "Grey-level Gaussian noise sigma (0-255 units)")->capture_default_str();
  app.add_option("--gain-drift", d.gain_drift, "Slow brightness drift, largest relative change (0.2 = +-20%)")
      ->capture_default_str();
  auto& l = d.lighting;
  app.add_option("--gain-swing", l.gain_swing, "Global gain swings +-this (0.3 = +-30%), sinusoidally from frame 0")
      ->capture_default_str();
  app.add_option("--gain-swing-period", l.gain_swing_period_s, "Seconds per gain-swing cycle")->capture_default_str();
  app.add_option("--side-light", l.side_light,
                 "A light moving across the face: its sides +-this brighter/darker at the extremes (0.4 = +-40%)")
      ->capture_default_str();
  app.add_option("--side-light-period", l.side_light_period_s,
                 "Seconds per side-light cycle (one sweep across the face takes half)")
      ->capture_default_str();
  app.add_option("--flicker", l.flicker, "Per-frame random gain in [1-this, 1+this]")->capture_default_str();
  app.add_option("--shadow", l.shadow_depth,
                 "A cast shadow, edge fixed down the middle of the face at rest: image-left side this much darker")
      ->capture_default_str();
  app.add_option("--shadow-fade", l.shadow_fade_s, "Seconds the shadow takes to deepen from 0 (0: there from frame 0)")
      ->capture_default_str();
  app.add_flag("--occlusion", d.occlusion, "An occluder crosses the face during the occlusion range");
  app.add_option("--occlusion-start", d.occlusion_start, "Occlusion starts, as a fraction of the sequence")
      ->capture_default_str();
  app.add_option("--occlusion-end", d.occlusion_end, "Occlusion ends, as a fraction of the sequence")
      ->capture_default_str();
  app.add_option("--occlusion-size", d.occlusion_size, "Occluder width, in face widths")->capture_default_str();
  app.add_option("--codec", codec, "h264 (.mp4), mjpeg (.avi) or none (lossless FFV1 .avi)")->capture_default_str();
  app.add_option("--texture-photo", o.texture_photo, "Take the face texture from this photo ...");
  app.add_option("--texture-init", o.texture_init,
                 "... placed by the vertices_2d (or the fitted landmarks68) of this INIT.json, or auto: by dlib's "
                 "landmarks on the photo");
  app.add_option("--focal-px", o.focal_px, "Camera focal length in pixels (0: the frame width, the contract's default)")
      ->capture_default_str();
  app.add_flag("--overlay", o.overlay, "Also write overlay.mp4|.avi with the true mesh drawn");
}

// --texture-init auto: the mesh dlib's landmarks put on the photo.
void place_texture_by_dlib(const face::CandideModel& model, SynthOptions& o) {
  const cv::Mat photo = face::synth::read_photo(o.texture_photo);
  face::AutoInitOptions init_options;
  init_options.detector = face::DetectorKind::kDlib;
  face::AutoInitializer detector(model, init_options);
  const auto found = detector.initialize(photo);
  if (!found) throw std::runtime_error("--texture-init auto: " + detector.why_not() + " in '" + o.texture_photo.string() + "'");
  face::FaceGeometry(model, found->face.shape_units).vertices_in_image(found->face.state, found->face.camera, o.texture_vertices);
  o.texture_init.clear();
  std::cerr << "cca-synth: the photo's mesh placed by dlib's landmarks (fit rms " << found->face.fit_rms_px << " px)\n";
}

// With several faces, the frame size and motion bounds the user left alone
// take use_several_face_defaults' values.
void apply_several_face_defaults(const CLI::App& app, SynthOptions& o) {
  if (o.faces <= 1) return;
  SynthOptions several = o;
  face::synth::use_several_face_defaults(several);
  const auto keep_unless_given = [&](const char* name, auto& field, const auto& value) {
    if (app.count(name) == 0) field = value;
  };
  keep_unless_given("--width", o.width, several.width);
  keep_unless_given("--height", o.height, several.height);
  auto &t = o.trajectory, &s = several.trajectory;
  keep_unless_given("--max-yaw", t.max_yaw_deg, s.max_yaw_deg);
  keep_unless_given("--max-pitch", t.max_pitch_deg, s.max_pitch_deg);
  keep_unless_given("--max-roll", t.max_roll_deg, s.max_roll_deg);
  keep_unless_given("--max-shift", t.max_shift, s.max_shift);
  keep_unless_given("--depth-change", t.depth_change, s.depth_change);
  keep_unless_given("--animation", t.animation, s.animation);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Synthetic face sequences with exact ground truth (video, init.json, truth.csv),\n"
      "and mesh overlays of any TRACK.csv on its video.\n"
      "  cca-synth --out DIR [--faces N --scenario NAME] [options]\n"
      "  cca-synth overlay VIDEO TRACK.csv OUT [--png-every N --png-dir DIR]"};
  // Usage errors as one line, like every other failure.
  std::string model_path;
  app.add_option("--model", model_path, face::tools::kModelOptionHelp);
  SynthOptions options;
  std::string codec = "h264", scenario;
  add_sequence_options(app, options, codec, scenario);

  OverlayOptions overlay;
  CLI::App* overlay_app = app.add_subcommand("overlay", "Draw the mesh of a TRACK.csv on its video");
  overlay_app->add_option("VIDEO", overlay.video, "Input video")->required();
  overlay_app->add_option("TRACK", overlay.track_csv, "TRACK.csv (or truth.csv) with the mesh per frame")->required();
  overlay_app->add_option("OUT", overlay.out, "Output video (.avi: MJPEG, otherwise H.264)")->required();
  overlay_app->add_option("--png-every", overlay.png_every, "Also save every N-th frame as PNG")->capture_default_str();
  overlay_app->add_option("--png-dir", overlay.png_dir, "Folder for the PNGs (created)");
  overlay_app->add_option("--model", model_path, "candide3.wfm");
  app.require_subcommand(0, 1);

  const auto body = [&] {
    if (overlay_app->parsed()) {
      overlay.Check();
      const face::CandideModel model = face::load_wfm(face::locate_model(model_path));
      const int frames = face::synth::write_overlay_video(model, overlay);
      std::cout << "cca-synth: drew " << frames << " frames into " << overlay.out.string() << "\n";
      return 0;
    }
    options.codec = face::synth::parse_codec(codec);
    if (!scenario.empty()) options.scenario = face::synth::parse_scenario(scenario);
    apply_several_face_defaults(app, options);
    const face::CandideModel model = face::load_wfm(face::locate_model(model_path));
    if (options.texture_init == "auto") place_texture_by_dlib(model, options);
    options.Check();
    const auto start = std::chrono::steady_clock::now();
    face::tools::Progress progress("cca-synth", options.trajectory.frames);
    const auto video =
        face::synth::write_synthetic_sequence(model, options, [&](int done, int) { progress.update(done); });
    progress.finish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "cca-synth: wrote " << options.trajectory.frames << " frames (" << ms / options.trajectory.frames
              << " ms each) to " << video.string() << ", init.json, truth.csv";
    if (options.several_faces()) {
      std::cout << ", init_0.json";
      if (options.faces > 1) std::cout << "..init_" << options.faces - 1 << ".json";
      std::cout << " (" << options.faces << (options.faces == 1 ? " face" : " faces") << ", scenario "
                << face::synth::scenario_name(options.resolved_scenario()) << ")";
    }
    std::cout << "\n";
    return 0;
  };
  CCA_TOOL_MAIN(app, argc, argv, "cca-synth", body);
}
