#pragma once
// ccatrack: an in-place GstVideoFilter (a GstBaseTransform) on GRAY8, I420
// and NV12 that tracks the face of its stream (luma plane) and attaches the
// result to each buffer (face_meta.h), optionally writing JSON lines
// (location=). Every ccatrack of a process with the same model, backend and
// device is one stream of one shared, batched tracker (shared_tracker.h).

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_CCA_TRACK (gst_cca_track_get_type())
G_DECLARE_FINAL_TYPE(GstCcaTrack, gst_cca_track, GST, CCA_TRACK, GstVideoFilter)

G_END_DECLS
