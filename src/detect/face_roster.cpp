#include "detect/face_roster.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace face {

void RosterOptions::Check() const {
  if (max_faces < 1) throw std::invalid_argument("--max-faces must be at least 1");
  if (detect_every < 1) throw std::invalid_argument("--detect-every must be at least 1 frame");
  if (forget_after < 1) throw std::invalid_argument("--forget-after must be at least 1 frame");
  if (!(cover_overlap > 0.0f && cover_overlap <= 1.0f)) throw std::invalid_argument("cover overlap must be in (0, 1]");
  if (!(return_distance > 0.0f)) throw std::invalid_argument("return distance must be positive");
}

FaceRoster::FaceRoster(const RosterOptions& options) : options_(options) { options_.Check(); }

int FaceRoster::add(const cv::Rect2f& box) {
  Face& f = faces_.emplace_back();
  f.id = static_cast<int>(faces_.size()) - 1;
  f.box = box;
  return f.id;
}

void FaceRoster::observe(int id, bool success, const cv::Rect2f& box) {
  Face& f = faces_.at(static_cast<std::size_t>(id));
  if (f.status == Status::kEnded) throw std::logic_error("face " + std::to_string(id) + " has ended");
  if (success) {
    f.status = Status::kTracked;
    f.lost_run = 0;
    f.box = box;
    return;
  }
  f.status = ++f.lost_run > options_.forget_after ? Status::kEnded : Status::kLost;
}

void FaceRoster::resume(int id) {
  Face& f = faces_.at(static_cast<std::size_t>(id));
  if (f.status != Status::kEnded) throw std::logic_error("face " + std::to_string(id) + " has not ended");
  f.status = Status::kLost;
  f.lost_run = 1;
}

int FaceRoster::active_count() const {
  return static_cast<int>(std::count_if(faces_.begin(), faces_.end(), [](const Face& f) { return f.status != Status::kEnded; }));
}

bool FaceRoster::search_due(int frame) const {
  return frame % options_.detect_every == 0 && active_count() < options_.max_faces;
}

bool FaceRoster::covers(const cv::Rect2f& face_box, const cv::Rect2f& detection) const {
  const float area = detection.area();
  return area > 0.0f && (face_box & detection).area() >= options_.cover_overlap * area;
}

float FaceRoster::distance(const cv::Rect2f& face_box, const cv::Rect2f& detection) {
  const cv::Point2f a = (face_box.tl() + face_box.br()) * 0.5f, b = (detection.tl() + detection.br()) * 0.5f;
  return static_cast<float>(cv::norm(a - b)) / std::max(face_box.width, 1.0f);
}

std::vector<FaceRoster::Unclaimed> FaceRoster::unclaimed(std::span<const cv::Rect2f> detections) const {
  std::vector<int> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return detections[a].area() > detections[b].area(); });
  int room = options_.max_faces - active_count();
  std::vector<bool> taken(faces_.size(), false);
  std::vector<Unclaimed> out;
  for (int d : order) {
    if (room <= 0) break;
    const cv::Rect2f& box = detections[static_cast<std::size_t>(d)];
    const bool claimed = std::any_of(faces_.begin(), faces_.end(),
                                     [&](const Face& f) { return f.status != Status::kEnded && covers(f.box, box); });
    if (claimed) continue;
    Unclaimed u{d, -1};
    float nearest = options_.return_distance;
    for (const Face& f : faces_)
      if (f.status == Status::kEnded && !taken[f.id] && distance(f.box, box) <= nearest) {
        nearest = distance(f.box, box);
        u.id = f.id;
      }
    if (u.id >= 0) taken[u.id] = true;
    out.push_back(u);
    --room;
  }
  return out;
}

std::optional<int> FaceRoster::relocation_for(int id, std::span<const cv::Rect2f> detections) const {
  const Face& lost = faces_.at(static_cast<std::size_t>(id));
  std::optional<int> best;
  float nearest = options_.return_distance;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const bool other = std::any_of(faces_.begin(), faces_.end(), [&](const Face& f) {
      return f.id != id && f.status == Status::kTracked && covers(f.box, detections[d]);
    });
    if (other) continue;
    if (const float r = distance(lost.box, detections[d]); r <= nearest) {
      nearest = r;
      best = static_cast<int>(d);
    }
  }
  return best;
}

}  // namespace face
