#include "api/start_resolver.h"

#include "io/init_json.h"

#include <stdexcept>
#include <string>

namespace cca_tracker::detail {
namespace {

std::vector<Eigen::Vector2f> eigen_points(const std::vector<Point2>& points) {
  std::vector<Eigen::Vector2f> out;
  out.reserve(points.size());
  for (const Point2& p : points) out.emplace_back(p.x, p.y);
  return out;
}

}  // namespace

StartResolver::StartResolver(const face::CandideModel& model, face::InitialFaces& initial, const Options& options)
    : model_(model), initial_(initial), options_(options) {}

face::InitialFace StartResolver::resolve(const Start& start, const cv::Mat& first_grey) {
  face::InitSpec spec;
  switch (start.kind()) {
    case Start::Kind::kAuto: {
      face::AutoInitializer& detector = initial_.detector();
      if (!told_note_ && !detector.note().empty()) log(detector.note());
      told_note_ = true;
      const auto found = detector.initialize(first_grey);
      if (!found) throw std::runtime_error("no face found in the first frame (" + detector.why_not() + ")");
      log("face found by " + std::string(found->detector) + " in " + std::to_string(static_cast<int>(found->detect_ms)) +
          " ms" + (found->detection.landmarks68 ? ", 68 landmarks fitted" : ", frontal pose placed in its box"));
      return found->face;
    }
    case Start::Kind::kInitFile: spec = face::read_init_json(start.text()); break;
    case Start::Kind::kInitJson: spec = face::parse_init_json(start.text(), "INIT.json text"); break;
    case Start::Kind::kLandmarks68:
      if (start.points().size() != 68)
        throw std::invalid_argument("Start::landmarks68 needs 68 points, not " + std::to_string(start.points().size()));
      spec.landmarks68 = eigen_points(start.points());
      break;
    case Start::Kind::kVertices: spec.vertices_2d = eigen_points(start.points()); break;
  }
  return face::resolve_init(spec, model_, first_grey.size());
}

std::vector<face::InitialFace> StartResolver::resolve_faces(const Start& start, const cv::Mat& first_grey) {
  switch (start.kind()) {
    case Start::Kind::kInitFile: return initial_.resolve_faces(start.text(), std::span(&first_grey, 1), start.text());
    case Start::Kind::kInitJson: {
      std::vector<face::InitialFace> faces;
      for (const face::InitSpec& spec : face::parse_init_faces(start.text(), "INIT.json text"))
        faces.push_back(face::resolve_init(spec, model_, first_grey.size()));
      return faces;
    }
    case Start::Kind::kAuto:
    case Start::Kind::kLandmarks68:
    case Start::Kind::kVertices: break;
  }
  return {resolve(start, first_grey)};
}

void StartResolver::log(const std::string& line) const {
  if (options_.log) options_.log(line);
}

}  // namespace cca_tracker::detail
