#include "synth/sequence.h"

#include "io/atomic_file.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "model/mesh_orientation.h"
#include "synth/background.h"
#include "synth/face_texture.h"
#include "synth/overlay.h"
#include "synth/people.h"
#include "synth/photo_texture.h"
#include "synth/texture_space.h"
#include "synth/walk.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace face::synth {
namespace {

// Columns truth.csv adds after the contract's ones: with several faces the
// face's id and visible share first (where TRACK.csv has face_id), then the occluder's.
constexpr const char* kFaceColumns = ",face_id,visible_fraction";
constexpr const char* kOccluderColumns = ",occluded,occluded_fraction";

cv::Mat face_texture(const CandideModel& model, const SynthOptions& options, int face) {
  const TextureSpace space = TextureSpace::for_model(model);
  if (face > 0 || options.texture_photo.empty())
    return procedural_face_texture(model, space, face_seed(options.trajectory.seed, face));
  if (!options.texture_vertices.empty())
    return photo_texture(model, space, read_photo(options.texture_photo), options.texture_vertices);
  return photo_texture_from_files(model, space, options.texture_photo, options.texture_init);
}

std::vector<float> shape_units(const CandideModel& model, const SynthOptions& options, int face) {
  // One face keeps Candide's mean face unless asked (own_shape); several are different people.
  if (!options.several_faces() && !options.own_shape) return std::vector<float>(model.shape_units.size(), 0.0f);
  return random_shape_units(model, face_seed(options.trajectory.seed, face));
}

Scene make_scene(const CandideModel& model, const SynthOptions& options) {
  options.Check();  // before any work
  Camera camera = Camera::default_for(options.width, options.height);
  if (options.focal_px > 0.0f) camera.focal_px = options.focal_px;
  Scene scene(model, shape_units(model, options, 0), face_texture(model, options, 0),
              procedural_background(cv::Size(options.width, options.height), options.trajectory.seed), camera);
  for (int face = 1; face < options.faces; ++face)
    scene.add_person(shape_units(model, options, face), face_texture(model, options, face));
  return scene;
}

std::vector<std::vector<State>> make_states(const Scene& scene, const SynthOptions& options) {
  const Scenario scenario = options.resolved_scenario();
  if (scenario == Scenario::kNone)
    return {make_trajectory(options.trajectory, scene.rest_state(options.face_px), scene.geometry().face_width())};
  const std::vector<FacePlan> plans = plan_faces(scenario, options.faces);
  std::vector<std::vector<State>> states;
  for (int face = 0; face < options.faces; ++face) {
    TrajectoryOptions motion = options.trajectory;
    motion.seed = face_seed(options.trajectory.seed, face);
    states.push_back(walk_states(scene, face, plans.at(face), motion, options.face_px));
  }
  return states;
}

// The image column of the middle of a mesh's box.
double box_centre_x(const std::vector<Eigen::Vector2f>& vertices) {
  float lo = vertices.at(0).x(), hi = lo;
  for (const auto& v : vertices) {
    lo = std::min(lo, v.x());
    hi = std::max(hi, v.x());
  }
  return 0.5 * (static_cast<double>(lo) + hi);
}

double first_centre_x(const Scene& scene, const State& b) {
  std::vector<Eigen::Vector2f> vertices;
  scene.geometry().vertices_in_image(b, scene.camera(), vertices);
  return box_centre_x(vertices);
}

void write_truth_row(std::ostream& out, const TrackRow& row, const FaceTruth& face, bool several_faces) {
  std::ostringstream line;
  write_track_row(line, row);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  out << text;
  if (several_faces) out << ',' << face.id << ',' << face.visible_fraction;
  out << ',' << (face.occluded_fraction > 0.0f ? 1 : 0) << ',' << face.occluded_fraction << '\n';
}

InitSpec init_of(const Scene& scene, int face, const State& b) {
  InitSpec init;
  init.camera = scene.camera();
  init.pose = pose_of(b);
  init.shape_units = scene.person(face).shape_units();
  for (int k = 0; k < kAnimationSize; ++k) init.animation_units[k] = b[kPoseSize + k];
  std::vector<Eigen::Vector2f> vertices;
  scene.geometry(face).vertices_in_image(b, scene.camera(), vertices);
  init.vertices_2d = vertices;
  return init;
}

// Every face must start whole and apart: init_<id>.json describes frame 0, and
// the tests detect every face there.
void check_first_frame(const SynthFrame& frame, int faces, const SynthOptions& options) {
  for (int id = 0; id < faces; ++id) {
    const auto it = std::find_if(frame.faces.begin(), frame.faces.end(), [&](const FaceTruth& f) { return f.id == id; });
    const float seen = it == frame.faces.end() ? 0.0f : it->visible_fraction;
    if (seen < 0.999f)
      throw std::invalid_argument(std::to_string(faces) + " faces " + std::to_string(static_cast<int>(options.face_px)) +
                                  " px wide do not fit apart in a " + std::to_string(options.width) + "x" +
                                  std::to_string(options.height) + " frame (face " + std::to_string(id) + " is " +
                                  std::to_string(static_cast<int>(std::lround(100.0f * seen))) +
                                  "% in view in frame 0): use a larger --width/--height or a smaller --face-px");
  }
}

}  // namespace

void SynthOptions::Check() const {
  if (out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  if (width < 64 || height < 64 || width > 8192 || height > 8192)
    throw std::invalid_argument("--width and --height must be in [64, 8192]");
  // The face is about 1.6 times as tall as wide, and moves.
  const float largest = std::min(static_cast<float>(width), static_cast<float>(height) / 1.6f);
  if (!(face_px >= 24.0f && face_px <= largest))
    throw std::invalid_argument("--face-px must be in [24, " + std::to_string(static_cast<int>(largest)) + "] for a " +
                                std::to_string(width) + "x" + std::to_string(height) + " frame");
  const bool placed = !texture_init.empty() || !texture_vertices.empty();
  if (texture_photo.empty() == placed)
    throw std::invalid_argument("--texture-photo and --texture-init go together");
  if (!texture_vertices.empty() && !texture_init.empty())
    throw std::invalid_argument("the photo's mesh comes from texture_init or texture_vertices, not both");
  if (!(focal_px == 0.0f || (focal_px >= 0.2f * static_cast<float>(width) && focal_px <= 20.0f * static_cast<float>(width))))
    throw std::invalid_argument("--focal-px must be 0 (the frame width) or in [0.2, 20] frame widths");
  trajectory.Check();
  check_scenario(resolved_scenario(), faces, trajectory.frames);
  degradation.Check();
}

void use_several_face_defaults(SynthOptions& options) {
  options.width = 640;
  options.height = 480;
  TrajectoryOptions& t = options.trajectory;
  t.max_yaw_deg = 10.0f;
  t.max_pitch_deg = 5.0f;
  t.max_roll_deg = 5.0f;
  t.max_shift = 0.05f;
  t.depth_change = 0.03f;
  t.animation = 0.6f;
}

SyntheticSequence::SyntheticSequence(const CandideModel& model, const SynthOptions& options)
    : scene_(make_scene(model, options)),
      states_(make_states(scene_, options)),
      // The cast shadow's edge: down the middle of face 0 in frame 0, a quarter of it wide.
      degrader_(options.degradation, options.trajectory.frames, options.trajectory.fps, options.trajectory.seed,
                first_centre_x(scene_, states_.at(0).at(0)), 0.25 * options.face_px) {
  if (options.several_faces()) check_first_frame(frame(0), face_count(), options);
}

SynthFrame SyntheticSequence::frame(int f) {
  SynthFrame out;
  std::vector<State> now;
  for (const auto& face : states_) now.push_back(face.at(f));
  std::vector<FaceView> views;
  scene_.render(now, out.bgr, views);

  std::vector<std::vector<Eigen::Vector2f>> meshes(now.size());
  std::vector<Eigen::Vector2f> lit, all;  // the meshes in view (all of them when none is)
  for (size_t k = 0; k < now.size(); ++k) {
    scene_.geometry(static_cast<int>(k)).vertices_in_image(now[k], scene_.camera(), meshes[k]);
    if (views[k].in_frame()) lit.insert(lit.end(), meshes[k].begin(), meshes[k].end());
    all.insert(all.end(), meshes[k].begin(), meshes[k].end());
  }
  const cv::Mat occluder = degrader_.apply(f, out.bgr, meshes[0], lit.empty() ? all : lit);

  for (size_t k = 0; k < now.size(); ++k) {
    if (!views[k].in_frame()) continue;
    FaceTruth face;
    face.id = static_cast<int>(k);
    face.state = now[k];
    face.vertices_in_image = meshes[k];
    face.visible_mask = views[k].visible;
    face.visible_fraction = views[k].visible_fraction();
    face.occluded_fraction = hidden_fraction(occluder, views[k].visible);
    out.faces.push_back(std::move(face));
  }
  out.face_mask = views[0].visible;
  out.vertices_in_image = meshes[0];
  out.occluded_fraction = hidden_fraction(occluder, views[0].visible);
  return out;
}

std::filesystem::path write_synthetic_sequence(const CandideModel& model, const SynthOptions& options,
                                               const Progress& progress) {
  options.Check();
  SyntheticSequence sequence(model, options);
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error || !std::filesystem::is_directory(options.out_dir))
    throw std::runtime_error("cannot create the output folder '" + options.out_dir.string() + "'" +
                             (error ? " (" + error.message() + ")" : ""));

  const bool several = options.several_faces();
  const double fps = options.trajectory.fps;
  const cv::Size size(options.width, options.height);
  VideoOutput video(options.out_dir / "video", fps, size, options.codec);
  std::optional<VideoOutput> overlay;
  if (options.overlay)
    overlay.emplace(options.out_dir / "overlay", fps, size,
                    options.codec == OutputCodec::kLossless ? OutputCodec::kMjpeg : video.codec());
  AtomicTextFile truth(options.out_dir / "truth.csv");
  truth.stream() << track_csv_header(model.vertex_count()) << (several ? kFaceColumns : "") << kOccluderColumns
                 << '\n';
  const auto triangles = outward_triangles(model);

  for (int f = 0; f < sequence.frame_count(); ++f) {
    SynthFrame frame = sequence.frame(f);
    video.write(frame.bgr);
    if (!several) {
      // The single face's row in every frame, in view or not, as it always was.
      FaceTruth face;
      face.state = sequence.state(f);
      face.vertices_in_image = frame.vertices_in_image;
      face.occluded_fraction = frame.occluded_fraction;
      frame.faces.assign(1, std::move(face));
    }
    for (const FaceTruth& face : frame.faces) {
      TrackRow row;
      row.frame = f;
      row.timestamp = f / fps;
      row.state = face.state;
      row.vertices_in_image = face.vertices_in_image;
      write_truth_row(truth.stream(), row, face, several);
    }
    if (overlay) {
      cv::Mat drawn = frame.bgr.clone();
      for (const FaceTruth& face : frame.faces) {
        draw_mesh_overlay(drawn, face.vertices_in_image, triangles, several ? face_colour(face.id) : kTruthColour);
        if (several) draw_face_id(drawn, face.vertices_in_image, face.id, face_colour(face.id));
      }
      overlay->write(drawn);
    }
    if (progress) progress(f + 1, sequence.frame_count());
  }

  video.commit();
  if (overlay) overlay->commit();
  truth.commit();
  write_init_json(options.out_dir / "init.json", init_of(sequence.scene(), 0, sequence.state(0, 0)));
  if (several)
    for (int face = 0; face < sequence.face_count(); ++face)
      write_init_json(options.out_dir / ("init_" + std::to_string(face) + ".json"),
                      init_of(sequence.scene(), face, sequence.state(face, 0)));
  return video.path();
}

}  // namespace face::synth
