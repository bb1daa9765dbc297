#pragma once
// Where a stream starts: the face in its first frame, from which the tracker
// is trained. INIT.json is described in CONTRACT.md (camera, pose, shape and
// animation units, or 2-D points to fit them to); fields not given are fitted
// or default to 0, and the camera defaults to focal = image width, principal
// point at the image centre.

#include "cca_tracker/export.h"
#include "cca_tracker/types.h"

#include <string>
#include <vector>

namespace cca_tracker {

class CCA_TRACKER_API Start {
 public:
  enum class Kind { kAuto, kInitFile, kInitJson, kLandmarks68, kVertices };

  // Detect the face in the first frame and fit the model to it (Options::detector).
  static Start automatic();
  // An INIT.json file.
  static Start init_file(std::string path);
  // INIT.json's content, e.g. R"({"pose": {"tz": 6}})".
  static Start init_json(std::string text);
  // dlib / iBUG 300-W's 68 landmarks in the first frame, in their order.
  static Start landmarks68(std::vector<Point2> points);
  // Every model vertex in the first frame (Model::vertex_count(), file order).
  static Start vertices(std::vector<Point2> points);
  // What cca-track's --init takes: "auto", else the path of an INIT.json.
  static Start parse(const std::string& init);

  Kind kind() const { return kind_; }
  const std::string& text() const { return text_; }            // path or JSON content
  const std::vector<Point2>& points() const { return points_; }  // landmarks or vertices

 private:
  Start(Kind kind, std::string text, std::vector<Point2> points);
  Kind kind_;
  std::string text_;
  std::vector<Point2> points_;
};

}  // namespace cca_tracker
