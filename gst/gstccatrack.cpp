#include "gstccatrack.h"

#include "face_meta.h"
#include "json_lines_file.h"
#include "luma.h"
#include "shared_tracker.h"

#include <cca_tracker/cca_tracker.h>

#include <gst/video/video.h>

#include <memory>
#include <optional>
#include <string>

GST_DEBUG_CATEGORY_STATIC(gst_cca_track_debug);
#define GST_CAT_DEFAULT gst_cca_track_debug

namespace {

constexpr guint kDefaultBatchTimeoutMs = 200;

// The properties, as set (read once when the element starts).
struct Settings {
  std::string init = "auto", model, backend = "auto", device, location;
  cca_tracker::VideoOptions faces;  // max-faces, detect-every, forget-after
  guint batch_timeout_ms = kDefaultBatchTimeoutMs;
};

// Between start() and stop().
struct Running {
  Settings settings;
  std::shared_ptr<ccagst::SharedTracker> tracker;
  std::unique_ptr<ccagst::JsonLinesFile> out;
  std::optional<ccagst::LumaReader> luma;  // from the negotiated caps
  int source = -1;                         // in the shared tracker, from the first frame on
  int frames = 0;
  double fps = 25;  // from the caps, for buffers without a time stamp
  bool ended = false;
};

enum Property {
  kPropInit = 1,
  kPropModel,
  kPropBackend,
  kPropDevice,
  kPropMaxFaces,
  kPropDetectEvery,
  kPropForgetAfter,
  kPropLocation,
  kPropBatchTimeout
};

}  // namespace

struct _GstCcaTrack {
  GstVideoFilter parent;
  Settings* settings;  // under the object lock
  Running* running;    // only in the streaming thread, and start()/stop()
};

G_DEFINE_TYPE(GstCcaTrack, gst_cca_track, GST_TYPE_VIDEO_FILTER)

namespace {

GstCcaTrack* self_of(gpointer object) { return reinterpret_cast<GstCcaTrack*>(object); }

void set_property(GObject* object, guint id, const GValue* value, GParamSpec* spec) {
  GstCcaTrack* self = self_of(object);
  GST_OBJECT_LOCK(self);
  Settings& s = *self->settings;
  auto text = [&] { const gchar* v = g_value_get_string(value); return std::string(v ? v : ""); };
  switch (id) {
    case kPropInit: s.init = text(); break;
    case kPropModel: s.model = text(); break;
    case kPropBackend: s.backend = text(); break;
    case kPropDevice: s.device = text(); break;
    case kPropMaxFaces: s.faces.max_faces = g_value_get_int(value); break;
    case kPropDetectEvery: s.faces.detect_every = g_value_get_int(value); break;
    case kPropForgetAfter: s.faces.forget_after = g_value_get_int(value); break;
    case kPropLocation: s.location = text(); break;
    case kPropBatchTimeout: s.batch_timeout_ms = g_value_get_uint(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, id, spec);
  }
  GST_OBJECT_UNLOCK(self);
}

void get_property(GObject* object, guint id, GValue* value, GParamSpec* spec) {
  GstCcaTrack* self = self_of(object);
  GST_OBJECT_LOCK(self);
  const Settings& s = *self->settings;
  switch (id) {
    case kPropInit: g_value_set_string(value, s.init.c_str()); break;
    case kPropModel: g_value_set_string(value, s.model.c_str()); break;
    case kPropBackend: g_value_set_string(value, s.backend.c_str()); break;
    case kPropDevice: g_value_set_string(value, s.device.c_str()); break;
    case kPropMaxFaces: g_value_set_int(value, s.faces.max_faces); break;
    case kPropDetectEvery: g_value_set_int(value, s.faces.detect_every); break;
    case kPropForgetAfter: g_value_set_int(value, s.faces.forget_after); break;
    case kPropLocation: g_value_set_string(value, s.location.c_str()); break;
    case kPropBatchTimeout: g_value_set_uint(value, s.batch_timeout_ms); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, id, spec);
  }
  GST_OBJECT_UNLOCK(self);
}

void finalize(GObject* object) {
  GstCcaTrack* self = self_of(object);
  delete self->running;
  delete self->settings;
  G_OBJECT_CLASS(gst_cca_track_parent_class)->finalize(object);
}

// Every failure is posted as one element error saying what failed.
void post_error(GstCcaTrack* self, const std::string& what) {
  GST_ELEMENT_ERROR(self, STREAM, FAILED, ("ccatrack: %s", what.c_str()), (nullptr));
}

gboolean start(GstBaseTransform* trans) {
  GstCcaTrack* self = self_of(trans);
  auto running = std::make_unique<Running>();
  GST_OBJECT_LOCK(self);
  running->settings = *self->settings;
  GST_OBJECT_UNLOCK(self);
  const Settings& s = running->settings;
  try {
    s.faces.check();
    cca_tracker::Start::parse(s.init);  // a bad init fails here, not at the first frame
    if (!s.location.empty()) running->out = std::make_unique<ccagst::JsonLinesFile>(s.location);
    running->tracker = ccagst::SharedTracker::get({s.model, s.backend, s.device});
  } catch (const std::exception& e) {
    post_error(self, e.what());
    return FALSE;
  }
  GST_INFO_OBJECT(self, "tracking on %s", running->tracker->backend_name().c_str());
  delete self->running;
  self->running = running.release();
  return TRUE;
}

// The end of the stream: the shared tracker stops waiting for it, and the
// JSON lines are put in place.
void finish(GstCcaTrack* self) {
  Running* r = self->running;
  if (!r || r->ended) return;
  r->ended = true;
  if (r->source >= 0) r->tracker->leave(r->source);
  if (r->out) {
    try {
      r->out->commit();
    } catch (const std::exception& e) {
      post_error(self, e.what());
    }
    r->out.reset();
  }
}

gboolean stop(GstBaseTransform* trans) {
  GstCcaTrack* self = self_of(trans);
  if (Running* r = self->running) {
    r->out.reset();  // stopped before the end of the stream: no half-written file
    finish(self);
  }
  delete self->running;
  self->running = nullptr;
  return TRUE;
}

gboolean sink_event(GstBaseTransform* trans, GstEvent* event) {
  if (GST_EVENT_TYPE(event) == GST_EVENT_EOS) finish(self_of(trans));
  return GST_BASE_TRANSFORM_CLASS(gst_cca_track_parent_class)->sink_event(trans, event);
}

gboolean set_info(GstVideoFilter* filter, GstCaps*, GstVideoInfo* in_info, GstCaps*, GstVideoInfo*) {
  GstCcaTrack* self = self_of(filter);
  if (!self->running) return FALSE;
  const bool video_range = GST_VIDEO_INFO_IS_YUV(in_info) && in_info->colorimetry.range == GST_VIDEO_COLOR_RANGE_16_235;
  self->running->luma.emplace(video_range);
  if (GST_VIDEO_INFO_FPS_N(in_info) > 0 && GST_VIDEO_INFO_FPS_D(in_info) > 0)
    self->running->fps = static_cast<double>(GST_VIDEO_INFO_FPS_N(in_info)) / GST_VIDEO_INFO_FPS_D(in_info);
  GST_INFO_OBJECT(self, "%s, luma %s", GST_VIDEO_INFO_NAME(in_info), video_range ? "expanded from 16-235" : "as it is");
  return TRUE;
}

// The frame's time in its stream (seconds), as TRACK.csv's timestamp.
double timestamp_of(GstCcaTrack* self, GstBuffer* buffer, const Running& r) {
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  if (GST_CLOCK_TIME_IS_VALID(pts)) {
    const guint64 stream_time = gst_segment_to_stream_time(&GST_BASE_TRANSFORM(self)->segment, GST_FORMAT_TIME, pts);
    if (GST_CLOCK_TIME_IS_VALID(stream_time)) return static_cast<double>(stream_time) / GST_SECOND;
  }
  return r.frames / r.fps;
}

GstFlowReturn transform_frame_ip(GstVideoFilter* filter, GstVideoFrame* frame) {
  GstCcaTrack* self = self_of(filter);
  Running* r = self->running;
  if (!r || !r->luma) {
    post_error(self, "a frame arrived before the caps were set");
    return GST_FLOW_NOT_NEGOTIATED;
  }
  const int width = GST_VIDEO_FRAME_WIDTH(frame), height = GST_VIDEO_FRAME_HEIGHT(frame);
  try {
    const cca_tracker::GreyImage grey =
        r->luma->read(static_cast<const std::uint8_t*>(GST_VIDEO_FRAME_PLANE_DATA(frame, 0)), width, height,
                      GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0));
    const double timestamp = timestamp_of(self, frame->buffer, *r);
    cca_tracker::SourceRows rows;
    if (r->source < 0) {
      r->source = r->tracker->start(cca_tracker::Start::parse(r->settings.init), grey, r->settings.faces, rows);
      GST_INFO_OBJECT(self, "source %d of the shared tracker on %s", r->source, r->tracker->backend_name().c_str());
    } else {
      rows = r->tracker->track(r->source, grey, timestamp, std::chrono::milliseconds(r->settings.batch_timeout_ms));
    }
    for (const cca_tracker::FrameResult& face : rows.faces) {
      ccagst::attach_face_meta(frame->buffer, face, face.face_id, timestamp, width, height);
      if (r->out) r->out->write(cca_tracker::track_json_line(face, timestamp, face.face_id));
    }
    ++r->frames;
  } catch (const std::exception& e) {
    post_error(self, e.what());
    return GST_FLOW_ERROR;
  }
  return GST_FLOW_OK;
}

void install_string(GObjectClass* klass, Property id, const char* name, const char* fallback, const char* blurb) {
  g_object_class_install_property(
      klass, id,
      g_param_spec_string(name, name, blurb, fallback,
                          static_cast<GParamFlags>(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)));
}

void install_int(GObjectClass* klass, Property id, const char* name, const char* blurb, int least, int most,
                 int fallback) {
  g_object_class_install_property(
      klass, id,
      g_param_spec_int(name, name, blurb, least, most, fallback,
                       static_cast<GParamFlags>(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)));
}

}  // namespace

static void gst_cca_track_class_init(GstCcaTrackClass* klass) {
  GObjectClass* object = G_OBJECT_CLASS(klass);
  object->set_property = set_property;
  object->get_property = get_property;
  object->finalize = finalize;
  install_string(object, kPropInit, "init", "auto",
                 "the start: auto (detect the faces in the first frame, up to max-faces, each fitted on that frame; where it "
                 "has none, every detect-every frames until one has) or "
                 "an INIT.json path (docs/CONTRACT.md; {\"faces\": [...]} for several)");
  install_string(object, kPropModel, "model", "", "candide3.wfm (empty: $CCA_CANDIDE_MODEL, then the model locator)");
  install_string(object, kPropBackend, "backend", "auto", "cpu, vulkan or auto (a Vulkan GPU when there is one)");
  install_string(object, kPropDevice, "device", "", "Vulkan device index or name part (empty: $CCA_VK_DEVICE, then the best)");
  install_string(object, kPropLocation, "location", "",
                 "write JSON lines here (one object per face and frame, docs/CONTRACT.md), renamed into place at the "
                 "end of the stream; '-': standard output, line by line; empty: none");
  const cca_tracker::VideoOptions faces;
  install_int(object, kPropMaxFaces, "max-faces",
              "faces tracked per stream, each with its own face id (the meta's id, the JSON lines' face_id)", 1, 64,
              faces.max_faces);
  install_int(object, kPropDetectEvery, "detect-every",
              "frames between searches for new faces (and faces that come back) with max-faces > 1, and for the one "
              "face while none is found", 1, G_MAXINT,
              faces.detect_every);
  install_int(object, kPropForgetAfter, "forget-after",
              "with max-faces > 1: lost frames before a face is ended (its id is kept if it comes back)", 1, G_MAXINT,
              faces.forget_after);
  g_object_class_install_property(
      object, kPropBatchTimeout,
      g_param_spec_uint("batch-timeout", "batch-timeout",
                        "ms a frame waits for the other ccatrack streams of the process before its batch runs "
                        "without them",
                        0, 60000, kDefaultBatchTimeoutMs,
                        static_cast<GParamFlags>(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)));

  GstElementClass* element = GST_ELEMENT_CLASS(klass);
  gst_element_class_set_static_metadata(
      element, "CCA face tracker", "Filter/Analyzer/Video",
      "Tracks 3-D head pose and 9 facial animation units (Candide-3, linear CCA tracker) and attaches them as "
      "GstVideoRegionOfInterestMeta; every ccatrack of a process shares one batched tracker",
      "cca-tracker");
  GstCaps* caps = gst_caps_from_string(GST_VIDEO_CAPS_MAKE("{ GRAY8, I420, NV12 }"));
  gst_element_class_add_pad_template(element, gst_pad_template_new("sink", GST_PAD_SINK, GST_PAD_ALWAYS, caps));
  gst_element_class_add_pad_template(element, gst_pad_template_new("src", GST_PAD_SRC, GST_PAD_ALWAYS, caps));
  gst_caps_unref(caps);

  GstBaseTransformClass* transform = GST_BASE_TRANSFORM_CLASS(klass);
  transform->start = start;
  transform->stop = stop;
  transform->sink_event = sink_event;
  transform->passthrough_on_same_caps = FALSE;
  GstVideoFilterClass* video = GST_VIDEO_FILTER_CLASS(klass);
  video->set_info = set_info;
  video->transform_frame_ip = transform_frame_ip;
  GST_DEBUG_CATEGORY_INIT(gst_cca_track_debug, "ccatrack", 0, "CCA face tracker");
}

static void gst_cca_track_init(GstCcaTrack* self) {
  self->settings = new Settings;
  self->running = nullptr;
}

static gboolean plugin_init(GstPlugin* plugin) {
  return gst_element_register(plugin, "ccatrack", GST_RANK_NONE, GST_TYPE_CCA_TRACK);
}

#define PACKAGE "cca-tracker"
GST_PLUGIN_DEFINE(GST_VERSION_MAJOR, GST_VERSION_MINOR, ccatrack, "CCA face tracker (cca-tracker)", plugin_init,
                  CCA_TRACKER_VERSION, GST_LICENSE_UNKNOWN, PACKAGE, "the cca-tracker source tree")
