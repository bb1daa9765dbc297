#pragma once
// A tracked face on its buffer: a GstVideoRegionOfInterestMeta of type "face"
// (the box around its vertices, clipped to the frame; id = the face's index)
// with one parameter structure "cca-track" holding what TRACK.csv has but the
// vertices: face, frame, timestamp, success (boolean), confidence, pose_Rx ..
// pose_Tz and the 9 animation unit names (doubles). docs/CONTRACT.md.

#include <cca_tracker/types.h>

#include <gst/gst.h>

namespace ccagst {

void attach_face_meta(GstBuffer* buffer, const cca_tracker::FrameResult& face, int face_id, double timestamp_s,
                      int frame_width, int frame_height);

}  // namespace ccagst
