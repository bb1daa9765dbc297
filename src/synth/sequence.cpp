#include "synth/sequence.h"

#include "io/atomic_file.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "model/mesh_orientation.h"
#include "synth/background.h"
#include "synth/face_texture.h"
#include "synth/overlay.h"
#include "synth/photo_texture.h"
#include "synth/texture_space.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace face::synth {
namespace {

// Columns truth.csv adds after the contract's ones.
constexpr const char* kExtraColumns = ",occluded,occluded_fraction";

cv::Mat face_texture(const CandideModel& model, const SynthOptions& options) {
  const TextureSpace space = TextureSpace::for_model(model);
  if (options.texture_photo.empty()) return procedural_face_texture(model, space, options.trajectory.seed);
  if (!options.texture_vertices.empty())
    return photo_texture(model, space, read_photo(options.texture_photo), options.texture_vertices);
  return photo_texture_from_files(model, space, options.texture_photo, options.texture_init);
}

Scene make_scene(const CandideModel& model, const SynthOptions& options) {
  options.Check();  // before any work
  Camera camera = Camera::default_for(options.width, options.height);
  if (options.focal_px > 0.0f) camera.focal_px = options.focal_px;
  return Scene(model, std::vector<float>(model.shape_units.size(), 0.0f), face_texture(model, options),
               procedural_background(cv::Size(options.width, options.height), options.trajectory.seed), camera);
}

// The image column of the face's centre at rest (its box's middle).
double rest_centre_x(const Scene& scene, float face_px) {
  std::vector<Eigen::Vector2f> vertices;
  scene.geometry().vertices_in_image(scene.rest_state(face_px), scene.camera(), vertices);
  float lo = vertices.at(0).x(), hi = lo;
  for (const auto& v : vertices) {
    lo = std::min(lo, v.x());
    hi = std::max(hi, v.x());
  }
  return 0.5 * (static_cast<double>(lo) + hi);
}

void write_truth_row(std::ostream& out, const TrackRow& row, float occluded_fraction) {
  std::ostringstream line;
  write_track_row(line, row);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  out << text << ',' << (occluded_fraction > 0.0f ? 1 : 0) << ',' << occluded_fraction << '\n';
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
  degradation.Check();
}

SyntheticSequence::SyntheticSequence(const CandideModel& model, const SynthOptions& options)
    : scene_(make_scene(model, options)),
      // The cast shadow's edge: down the middle of the face at rest, a quarter of it wide.
      degrader_(options.degradation, options.trajectory.frames, options.trajectory.fps, options.trajectory.seed,
                rest_centre_x(scene_, options.face_px), 0.25 * options.face_px) {
  states_ = make_trajectory(options.trajectory, scene_.rest_state(options.face_px), scene_.geometry().face_width());
}

SynthFrame SyntheticSequence::frame(int f) {
  SynthFrame out;
  const State& b = states_.at(f);
  scene_.render(b, out.bgr, &out.face_mask);
  scene_.geometry().vertices_in_image(b, scene_.camera(), out.vertices_in_image);
  out.occluded_fraction = degrader_.apply(f, out.bgr, out.face_mask, out.vertices_in_image);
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

  const double fps = options.trajectory.fps;
  const cv::Size size(options.width, options.height);
  VideoOutput video(options.out_dir / "video", fps, size, options.codec);
  std::optional<VideoOutput> overlay;
  if (options.overlay)
    overlay.emplace(options.out_dir / "overlay", fps, size,
                    options.codec == OutputCodec::kLossless ? OutputCodec::kMjpeg : video.codec());
  AtomicTextFile truth(options.out_dir / "truth.csv");
  truth.stream() << track_csv_header(model.vertex_count()) << kExtraColumns << '\n';
  const auto triangles = outward_triangles(model);

  for (int f = 0; f < sequence.frame_count(); ++f) {
    const SynthFrame frame = sequence.frame(f);
    video.write(frame.bgr);
    TrackRow row;
    row.frame = f;
    row.timestamp = f / fps;
    row.state = sequence.state(f);
    row.vertices_in_image = frame.vertices_in_image;
    write_truth_row(truth.stream(), row, frame.occluded_fraction);
    if (overlay) {
      cv::Mat drawn = frame.bgr.clone();
      draw_mesh_overlay(drawn, frame.vertices_in_image, triangles, cv::Scalar(80, 255, 80));
      overlay->write(drawn);
    }
    if (progress) progress(f + 1, sequence.frame_count());
  }

  const State& b0 = sequence.state(0);
  InitSpec init;
  init.camera = sequence.scene().camera();
  init.pose = pose_of(b0);
  init.shape_units = std::vector<float>(model.shape_units.size(), 0.0f);
  for (int k = 0; k < kAnimationSize; ++k) init.animation_units[k] = b0[kPoseSize + k];
  std::vector<Eigen::Vector2f> vertices0;
  sequence.scene().geometry().vertices_in_image(b0, sequence.scene().camera(), vertices0);
  init.vertices_2d = vertices0;

  video.commit();
  if (overlay) overlay->commit();
  truth.commit();
  write_init_json(options.out_dir / "init.json", init);
  return video.path();
}

}  // namespace face::synth
