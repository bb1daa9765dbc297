#include "face_meta.h"

#include <gst/video/gstvideometa.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ccagst {
namespace {

// The vertices' box within the frame, in whole pixels (empty when none is inside).
struct Box {
  guint x = 0, y = 0, w = 0, h = 0;
};

Box box_of(const std::vector<cca_tracker::Point2>& vertices, int width, int height) {
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const cca_tracker::Point2& p : vertices) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  if (!(x0 <= x1 && y0 <= y1)) return {};
  const float left = std::clamp(std::floor(x0), 0.0f, static_cast<float>(width));
  const float top = std::clamp(std::floor(y0), 0.0f, static_cast<float>(height));
  const float right = std::clamp(std::ceil(x1) + 1, 0.0f, static_cast<float>(width));
  const float bottom = std::clamp(std::ceil(y1) + 1, 0.0f, static_cast<float>(height));
  return {static_cast<guint>(left), static_cast<guint>(top), static_cast<guint>(right - left),
          static_cast<guint>(bottom - top)};
}

}  // namespace

void attach_face_meta(GstBuffer* buffer, const cca_tracker::FrameResult& face, int face_id, double timestamp_s,
                      int frame_width, int frame_height) {
  const Box box = box_of(face.vertices, frame_width, frame_height);
  GstVideoRegionOfInterestMeta* meta = gst_buffer_add_video_region_of_interest_meta(buffer, "face", box.x, box.y, box.w, box.h);
  meta->id = face_id;
  GstStructure* s = gst_structure_new("cca-track", "face", G_TYPE_INT, face_id, "frame", G_TYPE_INT, face.frame,
                                      "timestamp", G_TYPE_DOUBLE, timestamp_s, "success", G_TYPE_BOOLEAN,
                                      face.success ? TRUE : FALSE, "confidence", G_TYPE_DOUBLE,
                                      static_cast<double>(face.confidence), nullptr);
  for (int k = 0; k < cca_tracker::kPoseSize; ++k)
    gst_structure_set(s, std::string(cca_tracker::pose_names()[k]).c_str(), G_TYPE_DOUBLE,
                      static_cast<double>(face.pose[k]), nullptr);
  for (int k = 0; k < cca_tracker::kAnimationSize; ++k)
    gst_structure_set(s, std::string(cca_tracker::animation_unit_names()[k]).c_str(), G_TYPE_DOUBLE,
                      static_cast<double>(face.animation[k]), nullptr);
  gst_video_region_of_interest_meta_add_param(meta, s);  // takes ownership
}

}  // namespace ccagst
