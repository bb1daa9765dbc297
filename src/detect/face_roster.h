#pragma once
// Which face is which through a video with several people: ids that last,
// faces lost and ended, and which detections are new faces. Boxes only, in
// image pixels: the caller detects, tracks and says what it saw; the roster
// decides.
//
// A face the tracker loses stays "lost" (its id kept, the tracker looking
// for it near where it was) for `forget_after` frames, then "ended". A
// detection that no tracked or lost face covers is either an ended face
// coming back (the nearest that left within `return_distance` face widths
// of it keeps its id) or, while there is room for one, a new face.

#include <opencv2/core.hpp>

#include <optional>
#include <span>
#include <vector>

namespace face {

struct RosterOptions {
  int max_faces = 1;            // faces tracked at once
  int detect_every = 10;        // frames between searches for new faces
  int forget_after = 50;        // lost frames before a face is ended
  float cover_overlap = 0.3f;   // a detection with this fraction of its area on a face's box is that face
  float return_distance = 1.5f; // how near (face widths) a detection must be to where a face was to be it

  void Check() const;  // throws std::invalid_argument with a one-line reason
};

class FaceRoster {
 public:
  enum class Status { kTracked, kLost, kEnded };
  struct Face {
    int id = 0;
    Status status = Status::kTracked;
    cv::Rect2f box;      // where it was last seen (a trusted frame, or where it was found)
    int lost_run = 0;    // lost frames in a row
  };
  // A detection no tracked or lost face covers: an ended face coming back
  // (`id`), or a new face (id −1).
  struct Unclaimed {
    int detection = 0;
    int id = -1;
  };

  explicit FaceRoster(const RosterOptions& options);

  // A new face, with the next id; returns it.
  int add(const cv::Rect2f& box);
  // What the tracker made of face `id` on a frame: trusted (at `box`) or lost.
  void observe(int id, bool success, const cv::Rect2f& box);
  // An ended face that came back: lost again, for the tracker to relocate.
  void resume(int id);

  // Whether `frame` is one on which to look for new faces.
  bool search_due(int frame) const;
  // The detections that are not faces being tracked (or looked for), with
  // what each would be; at most the room left, the largest first.
  std::vector<Unclaimed> unclaimed(std::span<const cv::Rect2f> detections) const;
  // For lost face `id`: the detection nearest where it was last seen, within
  // return_distance, and not covering another face that is tracked.
  std::optional<int> relocation_for(int id, std::span<const cv::Rect2f> detections) const;

  const Face& face(int id) const { return faces_.at(static_cast<std::size_t>(id)); }
  int face_count() const { return static_cast<int>(faces_.size()); }
  // Faces not ended.
  int active_count() const;

 private:
  bool covers(const cv::Rect2f& face_box, const cv::Rect2f& detection) const;
  // Centre distance in widths of `face_box`.
  static float distance(const cv::Rect2f& face_box, const cv::Rect2f& detection);

  RosterOptions options_;
  std::vector<Face> faces_;  // indexed by id
};

}  // namespace face
