#include "faces/initial_faces.h"

#include "io/init_json.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace face {

InitialFaces::InitialFaces(const CandideModel& model, const std::string& detector, FacesLog log)
    : model_(model), detector_(parse_detector_kind(detector)), log_(std::move(log)) {}

void InitialFaces::log(const std::string& line) const {
  if (log_) log_(line);
}

InitialFace InitialFaces::resolve(const std::string& init, std::span<const cv::Mat> first_frames,
                                  const std::string& video_name) {
  if (first_frames.empty()) throw std::invalid_argument("InitialFaces::resolve needs frame 0");
  if (init != "auto") return resolve_init(read_init_json(init), model_, first_frames[0].size());
  std::optional<InitialFace> found = find_auto(first_frames, video_name);
  if (!found) throw std::runtime_error("--init auto: no face in frame 0 of '" + video_name + "' (" + why_not() + ")");
  return *found;
}

const std::string& InitialFaces::why_not() const {
  static const std::string nothing_tried = "no detection tried";
  return auto_ ? auto_->why_not() : nothing_tried;
}

std::optional<InitialFace> InitialFaces::find_auto(std::span<const cv::Mat> first_frames, const std::string& video_name) {
  return find_auto(first_frames, video_name, auto_fit_);
}

std::optional<InitialFace> InitialFaces::find_auto(std::span<const cv::Mat> first_frames, const std::string& video_name,
                                                   const LandmarkSequenceFitOptions& fit) {
  if (first_frames.empty()) throw std::invalid_argument("InitialFaces::find_auto needs frame 0");
  fit.Check();
  const auto frames = first_frames.first(std::min<std::size_t>(first_frames.size(), static_cast<std::size_t>(auto_frames_)));
  const auto found = detector().initialize_sequence(frames, fit);
  if (!found) return std::nullopt;
  std::ostringstream line;
  line << "face found in frame 0 of " << video_name << " by " << found->detector << " in "
       << static_cast<int>(found->detect_ms + 0.5) << " ms, ";
  if (found->detection.landmarks68)
    line << "68 landmarks of " << auto_->frames_used() << " of " << frames.size() << " frames fitted, frame 0's with rms "
         << found->face.fit_rms_px << " px";
  else
    line << "no landmarks, frontal pose placed in its box" << (auto_->note().empty() ? "" : "; " + auto_->note());
  log(line.str());
  return found->face;
}

std::vector<InitialFace> InitialFaces::resolve_faces(const std::string& init, std::span<const cv::Mat> first_frames,
                                                    const std::string& video_name) {
  if (init == "auto" || first_frames.empty()) return {resolve(init, first_frames, video_name)};
  std::vector<InitialFace> faces;
  for (const InitSpec& spec : read_init_faces(init)) faces.push_back(resolve_init(spec, model_, first_frames[0].size()));
  return faces;
}

void InitialFaces::set_auto_frames(int frames) {
  if (frames < 1 || frames > 1000) throw std::invalid_argument("--init-frames must be in 1..1000");
  auto_frames_ = frames;
}

void InitialFaces::set_auto_fit(const LandmarkSequenceFitOptions& options) {
  options.Check();
  auto_fit_ = options;
}

AutoInitializer& InitialFaces::detector() {
  if (!auto_) {  // loading dlib's predictor takes seconds: only when first needed
    AutoInitOptions options;
    options.detector = detector_;
    auto_ = std::make_unique<AutoInitializer>(model_, options);
  }
  return *auto_;
}

std::optional<State> InitialFaces::relocate(const cv::Mat& grey, const InitialFace& known) {
  InitSpec spec;
  spec.camera = known.camera;
  spec.shape_units = known.shape_units;
  const auto found = detector().initialize(grey, spec);
  if (!found) return std::nullopt;
  ++relocations_;
  return found->face.state;
}

}  // namespace face
