// cca_tracker._core: the public C++ API (include/cca_tracker/) for Python.
// Frames come in as NumPy arrays (H×W uint8 grey, or H×W×3/4 uint8 BGR/BGRA)
// and are read in place; results go out as a Track of NumPy arrays. The GIL
// is released while a tracker trains or tracks, so other Python threads run.
#include "cca_tracker/cca_tracker.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

// Results of several frames (track_video) or several streams (Tracker.track),
// one row each.
struct Track {
  py::array_t<float> pose, animation, vertices, confidence;
  py::array_t<bool> success, relocated, retrained;
  py::array_t<std::int32_t> frame, face_id;
  py::list loss;  // why each row was lost ("none" when it was not)
  double fps = 0;
  std::string backend;
  bool ended_early = false;
  std::string end_message;
};

Track track_of(const std::vector<cca_tracker::FrameResult>& rows) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  const auto vertices = static_cast<py::ssize_t>(rows.empty() ? 0 : rows.front().vertices.size());
  Track t;
  t.pose = py::array_t<float>({n, py::ssize_t{cca_tracker::kPoseSize}});
  t.animation = py::array_t<float>({n, py::ssize_t{cca_tracker::kAnimationSize}});
  t.vertices = py::array_t<float>({n, vertices, py::ssize_t{2}});
  t.confidence = py::array_t<float>(n);
  t.success = py::array_t<bool>(n);
  t.relocated = py::array_t<bool>(n);
  t.retrained = py::array_t<bool>(n);
  t.frame = py::array_t<std::int32_t>(n);
  t.face_id = py::array_t<std::int32_t>(n);
  auto pose = t.pose.mutable_unchecked<2>();
  auto animation = t.animation.mutable_unchecked<2>();
  auto points = t.vertices.mutable_unchecked<3>();
  auto confidence = t.confidence.mutable_unchecked<1>();
  auto success = t.success.mutable_unchecked<1>();
  auto relocated = t.relocated.mutable_unchecked<1>();
  auto retrained = t.retrained.mutable_unchecked<1>();
  auto frame = t.frame.mutable_unchecked<1>();
  auto face_id = t.face_id.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const cca_tracker::FrameResult& r = rows[static_cast<size_t>(i)];
    for (int k = 0; k < cca_tracker::kPoseSize; ++k) pose(i, k) = r.pose[k];
    for (int k = 0; k < cca_tracker::kAnimationSize; ++k) animation(i, k) = r.animation[k];
    if (static_cast<py::ssize_t>(r.vertices.size()) != vertices) throw cca_tracker::Error("rows with different vertex counts");
    for (py::ssize_t v = 0; v < vertices; ++v) {
      points(i, v, 0) = r.vertices[static_cast<size_t>(v)].x;
      points(i, v, 1) = r.vertices[static_cast<size_t>(v)].y;
    }
    confidence(i) = r.confidence;
    success(i) = r.success;
    relocated(i) = r.relocated;
    retrained(i) = r.retrained;
    frame(i) = r.frame;
    face_id(i) = r.face_id;
    t.loss.append(std::string(cca_tracker::to_string(r.loss)));
  }
  return t;
}

// A path given as str, os.PathLike or None ("" for None).
std::string path_of(const py::object& path) {
  if (path.is_none()) return "";
  return py::str(py::module_::import("os").attr("fspath")(path));
}

cca_tracker::Model model_of(const py::object& model) {
  if (py::isinstance<cca_tracker::Model>(model)) return model.cast<cca_tracker::Model>();
  const std::string path = path_of(model);
  py::gil_scoped_release unlocked;  // parsing the model and building its layouts takes a while
  return cca_tracker::Model(path);
}

// init: "auto", an INIT.json path (str or os.PathLike), or INIT.json's content
// as a dict (NumPy arrays in it become lists).
cca_tracker::Start start_of(const py::object& init) {
  if (py::isinstance<py::dict>(init)) {
    const py::cpp_function as_list([](const py::object& value) -> py::object {
      if (py::hasattr(value, "tolist")) return value.attr("tolist")();
      throw py::type_error("init: " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                           " is not JSON serializable");
    });
    const std::string text = py::str(py::module_::import("json").attr("dumps")(init, "default"_a = as_list));
    return cca_tracker::Start::init_json(text);
  }
  if (py::isinstance<py::str>(init) || py::hasattr(init, "__fspath__")) return cca_tracker::Start::parse(path_of(init));
  throw py::type_error("init must be \"auto\", the path of an INIT.json, or a dict with its content");
}

// Options with a Python callable (or None) as its log.
cca_tracker::Options with_log(cca_tracker::Options o, const py::object& callable) {
  if (!callable.is_none()) {
    if (!PyCallable_Check(callable.ptr())) throw py::type_error("log must be a callable taking one str, or None");
    // Copied and called from C++ without the GIL: the callable is shared
    // through a C++ pointer and only touched with the GIL held. A failing
    // callback is reported as unraisable, not propagated into the tracker.
    std::shared_ptr<py::object> log(new py::object(callable), [](py::object* p) {
      py::gil_scoped_acquire locked;
      delete p;
    });
    o.log = [log](std::string_view line) {
      py::gil_scoped_acquire locked;
      try {
        (*log)(std::string(line));
      } catch (py::error_already_set& e) {
        e.discard_as_unraisable("cca_tracker log callback");
      }
    };
  }
  return o;
}

// A NumPy frame as the C++ API reads it, in place. `keep` holds the arrays
// alive (and C-contiguous where they were not) while the GIL is released.
struct Frames {
  std::vector<py::array> keep;
  std::vector<cca_tracker::GreyImage> greys;
  std::vector<cv::Mat> colour;
  bool any_colour = false;
};

void add_frame(Frames& frames, const py::handle& object, const std::string& what) {
  if (!py::isinstance<py::array>(object)) throw py::type_error(what + " must be a NumPy array (H x W uint8)");
  py::array array = py::reinterpret_borrow<py::array>(object);
  if (!array.dtype().is(py::dtype::of<std::uint8_t>()))
    throw py::type_error(what + " has dtype " + std::string(py::str(array.dtype())) + "; uint8 is needed");
  const bool grey = array.ndim() == 2;
  if (!grey && !(array.ndim() == 3 && (array.shape(2) == 3 || array.shape(2) == 4)))
    throw py::value_error(what + " must be H x W (grey) or H x W x 3 / 4 (BGR / BGRA), not " +
                          std::to_string(array.ndim()) + "-dimensional");
  // Rows may be strided; pixels within a row must be packed.
  const py::ssize_t pixel = grey ? 1 : array.shape(2);
  if (array.strides(1) != pixel || (!grey && array.strides(2) != 1) || array.strides(0) < array.shape(1) * pixel)
    array = py::array::ensure(array, py::array::c_style);
  const int height = static_cast<int>(array.shape(0)), width = static_cast<int>(array.shape(1));
  const auto* data = static_cast<const std::uint8_t*>(array.data());
  frames.greys.push_back({data, width, height, array.strides(0)});
  frames.colour.emplace_back(height, width, CV_8UC(static_cast<int>(pixel)), const_cast<std::uint8_t*>(data),
                             static_cast<size_t>(array.strides(0)));
  frames.any_colour = frames.any_colour || !grey;
  frames.keep.push_back(std::move(array));
}

// A Tracker with a lock: Python threads may share one.
class PyTracker {
 public:
  PyTracker(const py::object& model, const cca_tracker::Options& options) : tracker_(build(model_of(model), options)) {}

  int add_stream(const py::object& first_frame, const py::object& init) {
    const cca_tracker::Start start = start_of(init);
    Frames frames;
    add_frame(frames, first_frame, "first_frame");
    py::gil_scoped_release unlocked;
    std::lock_guard lock(mutex_);
    return frames.any_colour ? tracker_->add_stream(start, frames.colour[0]) : tracker_->add_stream(start, frames.greys[0]);
  }

  Track track(const py::object& frames_in) {
    Frames frames;
    if (py::isinstance<py::array>(frames_in)) {
      add_frame(frames, frames_in, "the frame");
    } else {
      if (!py::isinstance<py::sequence>(frames_in))
        throw py::type_error("track takes a NumPy frame, or a sequence of them with one per stream");
      const py::sequence list = py::reinterpret_borrow<py::sequence>(frames_in);
      for (size_t s = 0; s < list.size(); ++s) add_frame(frames, list[s], "frame " + std::to_string(s));
    }
    std::vector<cca_tracker::FrameResult> rows;
    {
      py::gil_scoped_release unlocked;
      std::lock_guard lock(mutex_);
      rows = frames.any_colour ? tracker_->track(std::span<const cv::Mat>(frames.colour))
                               : tracker_->track(std::span<const cca_tracker::GreyImage>(frames.greys));
    }
    return annotated(track_of(rows));
  }

  // The lock is only ever taken without the GIL (a log callback in another
  // thread may hold the lock and wait for the GIL).
  Track latest() {
    std::vector<cca_tracker::FrameResult> rows;
    {
      py::gil_scoped_release unlocked;
      std::lock_guard lock(mutex_);
      for (int s = 0; s < tracker_->stream_count(); ++s) rows.push_back(tracker_->latest(s));
    }
    return annotated(track_of(rows));
  }

  int stream_count() {
    py::gil_scoped_release unlocked;
    std::lock_guard lock(mutex_);
    return tracker_->stream_count();
  }
  std::string backend() const { return tracker_->backend_name(); }

 private:
  static std::unique_ptr<cca_tracker::Tracker> build(const cca_tracker::Model& model,
                                                     const cca_tracker::Options& options) {
    py::gil_scoped_release unlocked;  // a Vulkan device takes a while to open
    return std::make_unique<cca_tracker::Tracker>(model, options);
  }
  Track annotated(Track t) const {
    t.backend = tracker_->backend_name();
    return t;
  }

  std::unique_ptr<cca_tracker::Tracker> tracker_;
  std::mutex mutex_;
};

// What track_video takes besides the video, its start and the model.
struct VideoArguments {
  std::string backend, device, detector;
  bool relocate = true;
  int variant = 3, iterations = 5;
  float alpha = 0.99f, first_step = cca_tracker::Options{}.first_step, step = cca_tracker::Options{}.step;
  float eyes_step = cca_tracker::Options{}.eyes_step;
  float refine_scale = cca_tracker::Options{}.refine_scale;
  int refine_from = cca_tracker::Options{}.refine_from;
  float refine_animation_scale = cca_tracker::Options{}.refine_animation_scale;
  float motion_prediction = cca_tracker::Options{}.motion_prediction;
  bool train_invariance = true;
  int brightness_rows = cca_tracker::Options{}.brightness_rows;
  cca_tracker::VideoOptions video;
};

// A whole file through the library's track_video, the GIL released meanwhile.
cca_tracker::VideoTrack run_track_video(const py::object& path, const py::object& init, const py::object& model,
                                        const VideoArguments& a, const py::object& log) {
  const std::string video = path_of(path);
  const cca_tracker::Start start = start_of(init);
  const cca_tracker::Model loaded = model_of(model);
  const cca_tracker::Options options =
      with_log({.backend = a.backend, .device = a.device, .detector = a.detector, .relocate = a.relocate,
                .variant = a.variant, .iterations = a.iterations, .alpha = a.alpha, .first_step = a.first_step,
                .step = a.step, .eyes_step = a.eyes_step, .refine_scale = a.refine_scale,
                .refine_from = a.refine_from, .refine_animation_scale = a.refine_animation_scale,
                .motion_prediction = a.motion_prediction,
                .train_invariance = a.train_invariance, .brightness_rows = a.brightness_rows, .log = nullptr},
               log);
  py::gil_scoped_release unlocked;
  return cca_tracker::track_video(video, start, loaded, options, a.video);
}

VideoArguments video_arguments(const std::string& backend, const std::string& device, const std::string& detector,
                               bool relocate, int max_frames, int variant, int iterations, float alpha,
                               float first_step, float step, float eyes_step, float refine_scale, int refine_from,
                               float refine_animation_scale, float motion_prediction, bool train_invariance,
                               int brightness_rows, int max_faces, int detect_every, int forget_after,
                               int init_frames, float init_pitch, float init_pitch_sigma) {
  VideoArguments a{backend,      device,     detector,    relocate,
                   variant,      iterations, alpha,       first_step,
                   step,         eyes_step,  refine_scale, refine_from,
                   refine_animation_scale, motion_prediction, train_invariance, brightness_rows, {}};
  a.video.max_frames = max_frames;
  a.video.max_faces = max_faces;
  a.video.detect_every = detect_every;
  a.video.forget_after = forget_after;
  a.video.init_frames = init_frames;
  a.video.init_pitch_deg = init_pitch;
  a.video.init_pitch_sigma_deg = init_pitch_sigma;
  return a;
}

// The keyword arguments of track_video and track_video_csv after the video, init, backend and model.
#define CCA_VIDEO_PARAMETERS                                                                                       \
  const std::string &device, const std::string &detector, bool relocate, int max_frames, int variant,              \
      int iterations, float alpha, float first_step, float step, float eyes_step, float refine_scale,              \
      int refine_from, float refine_animation_scale, float motion_prediction, bool train_invariance,               \
      int brightness_rows, int max_faces, int detect_every, int forget_after, int init_frames, float init_pitch,   \
      float init_pitch_sigma, const py::object &log
#define CCA_VIDEO_ARGUMENTS                                                                                        \
  video_arguments(backend, device, detector, relocate, max_frames, variant, iterations, alpha, first_step, step,   \
                  eyes_step, refine_scale, refine_from, refine_animation_scale, motion_prediction,                 \
                  train_invariance, brightness_rows, max_faces, detect_every, forget_after, init_frames,           \
                  init_pitch, init_pitch_sigma)

Track track_video(const py::object& path, const py::object& init, const std::string& backend, const py::object& model,
                  CCA_VIDEO_PARAMETERS) {
  const cca_tracker::VideoTrack result = run_track_video(path, init, model, CCA_VIDEO_ARGUMENTS, log);
  Track t = track_of(result.frames);
  t.fps = result.fps;
  t.backend = result.backend;
  t.ended_early = result.ended_early;
  t.end_message = result.end_message;
  return t;
}

// A video's TRACK.csv as cca-track writes it (the library's writer), and what
// a summary of the run needs; no per-frame arrays.
struct VideoCsv {
  py::bytes text;
  int frames = 0, rows = 0, faces = 0, lost = 0;
  double fps = 0;
  std::string backend;
  bool ended_early = false;
  std::string end_message;
};

VideoCsv track_video_csv(const py::object& path, const py::object& init, const std::string& backend,
                         const py::object& model, CCA_VIDEO_PARAMETERS) {
  const cca_tracker::VideoTrack result = run_track_video(path, init, model, CCA_VIDEO_ARGUMENTS, log);
  std::string text;
  {
    py::gil_scoped_release unlocked;
    text = cca_tracker::track_csv(result);
  }
  VideoCsv out;
  out.text = py::bytes(text);
  out.frames = result.frame_count;
  out.rows = static_cast<int>(result.frames.size());
  out.faces = result.face_count;
  for (const cca_tracker::FrameResult& r : result.frames) out.lost += !r.success;
  out.fps = result.fps;
  out.backend = result.backend;
  out.ended_early = result.ended_early;
  out.end_message = result.end_message;
  return out;
}

py::tuple names_of(const auto& names) {
  py::list out;
  for (const std::string_view name : names) out.append(std::string(name));
  return py::tuple(out);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "cca-tracker's C++ tracker (see the cca_tracker package)";
  m.attr("__version__") = cca_tracker::version();
  m.attr("ANIMATION_UNITS") = names_of(cca_tracker::animation_unit_names());
  m.attr("POSE_NAMES") = names_of(cca_tracker::pose_names());
  py::register_exception<cca_tracker::Error>(m, "Error", PyExc_RuntimeError);

  py::class_<cca_tracker::Model>(m, "Model", "The Candide-3 model (candide3.wfm; never shipped).")
      .def(py::init([](const py::object& path) { return model_of(path); }), "path"_a = py::none(),
           "Loads candide3.wfm from path; None: $CCA_CANDIDE_MODEL, ../shared/data beside the source tree, "
           "then <prefix>/share/cca-tracker.")
      .def_property_readonly("path", &cca_tracker::Model::path)
      .def_property_readonly("vertex_count", &cca_tracker::Model::vertex_count)
      .def_property_readonly(
          "triangles",
          [](const cca_tracker::Model& model) {
            const auto triangles = model.triangles();
            py::array_t<std::int32_t> out({static_cast<py::ssize_t>(triangles.size()), py::ssize_t{3}});
            auto view = out.mutable_unchecked<2>();
            for (size_t t = 0; t < triangles.size(); ++t)
              for (int k = 0; k < 3; ++k) view(static_cast<py::ssize_t>(t), k) = triangles[t][static_cast<size_t>(k)];
            return out;
          },
          "The mesh's triangles as vertex indices (T x 3).")
      .def("__repr__", [](const cca_tracker::Model& model) { return "<cca_tracker.Model '" + model.path() + "'>"; });

  py::class_<Track>(m, "Track",
                    "Tracking results, one row per frame (track_video) or per stream (Tracker.track): pose (N x 6: "
                    "rx ry rz in degrees, tx ty tz in model units), animation (N x 9, ANIMATION_UNITS order), "
                    "vertices (N x 113 x 2, image pixels), success, confidence, frame, face_id, relocated, retrained (N), "
                    "loss (N reasons, 'none' when tracked).")
      .def_readonly("pose", &Track::pose)
      .def_readonly("animation", &Track::animation)
      .def_readonly("vertices", &Track::vertices)
      .def_readonly("success", &Track::success)
      .def_readonly("confidence", &Track::confidence)
      .def_readonly("frame", &Track::frame)
      .def_readonly("face_id", &Track::face_id, "which face of the video each row is (track_video with max_faces > 1)")
      .def_readonly("relocated", &Track::relocated)
      .def_readonly("retrained", &Track::retrained)
      .def_readonly("loss", &Track::loss)
      .def_readonly("fps", &Track::fps, "frames per second of the video (track_video only)")
      .def_readonly("backend", &Track::backend)
      .def_readonly("ended_early", &Track::ended_early,
                    "the video ended short of the frame count its header announces (truncated or damaged)")
      .def_readonly("end_message", &Track::end_message)
      .def("__len__", [](const Track& t) { return t.frame.shape(0); })
      .def("__repr__", [](const Track& t) {
        return "<cca_tracker.Track of " + std::to_string(t.frame.shape(0)) + " rows on " + t.backend + ">";
      });

  py::class_<PyTracker>(m, "Tracker",
                        "Several face streams tracked together, one frame per stream per call, fed NumPy frames "
                        "(H x W uint8 grey, or H x W x 3 BGR) decoded by any means.")
      .def(py::init([](const py::object& model, const std::string& backend, const std::string& device,
                       const std::string& detector, bool relocate, int variant, int iterations, float alpha,
                       float first_step, float step, float eyes_step, float refine_scale, int refine_from,
                       float refine_animation_scale, float motion_prediction, bool train_invariance,
                       int brightness_rows, const py::object& log) {
             return std::make_unique<PyTracker>(
                 model, with_log({.backend = backend, .device = device, .detector = detector, .relocate = relocate,
                                  .variant = variant, .iterations = iterations, .alpha = alpha,
                                  .first_step = first_step, .step = step, .eyes_step = eyes_step,
                                  .refine_scale = refine_scale,
                                  .refine_from = refine_from, .refine_animation_scale = refine_animation_scale,
                                  .motion_prediction = motion_prediction, .train_invariance = train_invariance,
                                  .brightness_rows = brightness_rows, .log = nullptr},
                                 log));
           }),
           "model"_a = py::none(), "backend"_a = "auto", "device"_a = "", "detector"_a = "auto", "relocate"_a = true,
           "variant"_a = 3, "iterations"_a = 5, "alpha"_a = 0.99f, "first_step"_a = cca_tracker::Options{}.first_step,
           "step"_a = cca_tracker::Options{}.step, "eyes_step"_a = cca_tracker::Options{}.eyes_step,
           "refine_scale"_a = cca_tracker::Options{}.refine_scale, "refine_from"_a = cca_tracker::Options{}.refine_from,
           "refine_animation_scale"_a = cca_tracker::Options{}.refine_animation_scale,
           "motion_prediction"_a = cca_tracker::Options{}.motion_prediction, "train_invariance"_a = true,
           "brightness_rows"_a = cca_tracker::Options{}.brightness_rows, "log"_a = py::none(),
           "backend: cpu, vulkan or auto; device: Vulkan device index or name part; detector: auto, dlib or haar "
           "(for init='auto' and for finding a lost face when relocate); first_step, step: the fraction of each update "
           "applied at a stage's first iteration and at the later ones (1: the paper's; default damped); eyes_step: "
           "the eyes-and-brows stage's own fraction (0: as the others; 1 reads blinks more fully); refine_scale, "
           "refine_from, refine_animation_scale: the second regression per stage near the answer (0: none); "
           "motion_prediction: the fraction of the last frame's head motion each frame starts ahead; brightness_rows: "
           "training rows per stage that are changes of light (0: none, as the paper); log: a callable for one-line "
           "notes.")
      .def("add_stream", &PyTracker::add_stream, "first_frame"_a, "init"_a = "auto",
           "Trains a new stream on its first frame; init: 'auto', an INIT.json path or its content as a dict. "
           "Returns the stream's index.")
      .def("track", &PyTracker::track, "frames"_a,
           "Advances every stream by one frame (a sequence with one frame per stream, or one frame when there is "
           "one stream); returns a Track with one row per stream.")
      .def("latest", &PyTracker::latest, "Every stream's last result (frame 0 right after add_stream).")
      .def_property_readonly("stream_count", &PyTracker::stream_count)
      .def_property_readonly("backend", &PyTracker::backend);

  py::class_<VideoCsv>(m, "VideoCsv", "A video's TRACK.csv (track_video_csv) and its counts.")
      .def_readonly("text", &VideoCsv::text, "the TRACK.csv file's bytes, exactly as cca-track writes them")
      .def_readonly("frames", &VideoCsv::frames, "frames read (frame 0 included)")
      .def_readonly("rows", &VideoCsv::rows, "TRACK.csv rows: one per face and frame")
      .def_readonly("faces", &VideoCsv::faces, "faces found (face ids 0 .. faces - 1)")
      .def_readonly("lost", &VideoCsv::lost, "rows with success 0")
      .def_readonly("fps", &VideoCsv::fps)
      .def_readonly("backend", &VideoCsv::backend)
      .def_readonly("ended_early", &VideoCsv::ended_early,
                    "the video ended short of the frame count its header announces (truncated or damaged)")
      .def_readonly("end_message", &VideoCsv::end_message)
      .def("__repr__", [](const VideoCsv& c) {
        return "<cca_tracker.VideoCsv of " + std::to_string(c.frames) + " frames, " + std::to_string(c.rows) +
               " rows on " + c.backend + ">";
      });

  // Defaults: cca-track's (and the library's VideoOptions).
  const cca_tracker::VideoOptions video;
#define CCA_VIDEO_KEYWORDS                                                                                          \
  py::kw_only(), "device"_a = "", "detector"_a = "auto", "relocate"_a = true, "max_frames"_a = 0, "variant"_a = 3,  \
      "iterations"_a = 5, "alpha"_a = 0.99f, "first_step"_a = cca_tracker::Options{}.first_step,                    \
      "step"_a = cca_tracker::Options{}.step, "eyes_step"_a = cca_tracker::Options{}.eyes_step,                     \
      "refine_scale"_a = cca_tracker::Options{}.refine_scale, "refine_from"_a = cca_tracker::Options{}.refine_from, \
      "refine_animation_scale"_a = cca_tracker::Options{}.refine_animation_scale,                                   \
      "motion_prediction"_a = cca_tracker::Options{}.motion_prediction, "train_invariance"_a = true,                \
      "brightness_rows"_a = cca_tracker::Options{}.brightness_rows, "max_faces"_a = video.max_faces,                \
      "detect_every"_a = video.detect_every, "forget_after"_a = video.forget_after,                                 \
      "init_frames"_a = video.init_frames, "init_pitch"_a = video.init_pitch_deg,                                   \
      "init_pitch_sigma"_a = video.init_pitch_sigma_deg, "log"_a = py::none()
  m.def("track_video", &track_video, "path"_a, "init"_a = "auto", "backend"_a = "auto", "model"_a = py::none(),
        CCA_VIDEO_KEYWORDS,
        "Tracks a video file as cca-track does: init is 'auto' (detect the faces in frame 0, each shape fitted over "
        "the first init_frames frames, with a prior of init_pitch_sigma degrees on the pitch around init_pitch when "
        "it is above 0; with none there, every detect_every frames until one is found), an INIT.json "
        "path, or its content as a dict; backend cpu, vulkan or auto; "
        "model a path, a Model, or None (the locator); max_faces, detect_every, forget_after as cca-track's options. "
        "Returns a Track with one row per face and frame (face_id says which).");
  m.def("track_video_csv", &track_video_csv, "path"_a, "init"_a = "auto", "backend"_a = "auto", "model"_a = py::none(),
        CCA_VIDEO_KEYWORDS,
        "track_video's run written as TRACK.csv (docs/CONTRACT.md) by the library's writer: the same bytes as "
        "cca-track's --out for that video, init and options. Returns a VideoCsv (text as bytes, frames, rows, faces, "
        "lost, fps, ...).");
#undef CCA_VIDEO_KEYWORDS
}
