// cca-landmarks VIDEO TRACK.csv --out AGREEMENT.csv: how far a track's
// Candide points are from dlib's 68 landmarks on every frame, next to dlib's
// own frame-to-frame jitter (landmark_agreement.h says what is measured).
#include "common/progress.h"
#include "common/tool_main.h"
#include "detect/detector_choice.h"
#include "io/atomic_file.h"
#include "io/track_csv.h"
#include "io/video.h"
#include "landmark_agreement.h"
#include "landmark_cache.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

struct Column {
  const char* name;
  double face::FrameAgreement::*value;
};
constexpr Column kColumns[] = {{"error", &face::FrameAgreement::error},
                               {"error_no_jaw", &face::FrameAgreement::error_no_jaw},
                               {"dlib_jitter", &face::FrameAgreement::dlib_jitter},
                               {"track_motion", &face::FrameAgreement::track_motion},
                               {"dlib_eye_opening", &face::FrameAgreement::dlib_eye_opening}};

[[noreturn]] void short_video(const std::string& video_path, int video_frames, int track_frames) {
  throw std::runtime_error("video '" + video_path + "' has " + std::to_string(video_frames) + " frames; the track has " +
                           std::to_string(track_frames));
}

std::vector<face::Landmarks68> run_dlib(const std::string& video_path, int frames, int upsample) {
  if (!face::dlib_built_in())
    throw std::runtime_error("cca-landmarks needs dlib's 68 landmarks, and this build has no dlib (install libdlib-dev "
                             "and libdlib-data, then reconfigure; CMake option CCA_WITH_DLIB)");
  face::DetectorChoice choice = face::make_detector(face::DetectorKind::kDlib, upsample);
  face::VideoReader video(video_path);
  // The container's count, when it has one, fails a short video before dlib runs.
  if (video.frame_count_hint() > 0 && video.frame_count_hint() < frames)
    short_video(video_path, video.frame_count_hint(), frames);
  std::vector<face::Landmarks68> out;
  face::tools::Progress progress("cca-landmarks", frames);
  cv::Mat frame;
  while (static_cast<int>(out.size()) < frames && video.read(frame)) {
    const auto found = choice.detector->detect(face::to_grey(frame));
    out.push_back(found ? found->landmarks68 : std::nullopt);
    progress.update(static_cast<int>(out.size()));
  }
  progress.finish();
  if (static_cast<int>(out.size()) < frames) short_video(video_path, static_cast<int>(out.size()), frames);
  return out;
}

void write_agreement_csv(const std::string& path, const std::vector<face::FrameAgreement>& frames) {
  face::AtomicTextFile file(path);
  std::ostream& out = file.stream();
  out << "frame,dlib_found,track_success";
  for (const Column& c : kColumns) out << "," << c.name;
  out << "\n";
  char cell[32];
  for (const auto& f : frames) {
    out << f.frame << "," << int(f.dlib_found) << "," << int(f.track_success);
    for (const Column& c : kColumns) {
      std::snprintf(cell, sizeof cell, "%.6f", f.*(c.value));
      out << "," << (std::isnan(f.*(c.value)) ? "nan" : cell);
    }
    out << "\n";
  }
  file.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs dlib's face detector and 68-landmark predictor on every frame of VIDEO and compares the 49 "
               "landmarks with a Candide counterpart (init/landmark_map.h) to the tracked vertices in TRACK.csv. "
               "Per frame: mean distance tracked-vs-dlib, with and without the jaw line, dlib's frame-to-frame "
               "jitter and the track's frame-to-frame motion of the same points, all divided by the distance between "
               "dlib's outer eye corners (landmarks 36 and 45); and dlib's eye opening (eye aspect ratio), for counting blinks."};
  std::string video_path, track_path, out_path, json_path, save_path, load_path;
  int frames = 0, upsample = 0;
  app.add_option("VIDEO", video_path, "the tracked video")->required()->check(CLI::ExistingFile);
  app.add_option("TRACK", track_path, "its TRACK.csv (docs/CONTRACT.md)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_path,
                 "AGREEMENT.csv to write: frame,dlib_found,track_success,error,error_no_jaw,dlib_jitter,track_motion,"
                 "dlib_eye_opening (nan where undefined)")
      ->required();
  app.add_option("--json", json_path, "also write a summary: mean, median, 95th percentile and max of each column");
  app.add_option("--frames", frames, "judge at most this many frames (0: all of the track)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--upsample", upsample, "frame doublings before dlib's detector (0 finds faces from ~80 px wide)")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  app.add_option("--save-landmarks", save_path, "also write dlib's landmarks for every frame to this CSV");
  app.add_option("--landmarks", load_path, "take dlib's landmarks from a CSV written by --save-landmarks instead of "
                                           "running dlib")
      ->check(CLI::ExistingFile);
  auto body = [&] {
    std::vector<face::TrackRow> track = face::read_track_csv(track_path);
    if (track.empty()) throw std::runtime_error(track_path + ": the track has no frames");
    for (size_t k = 0; k < track.size(); ++k)
      if (track[k].frame != static_cast<int>(k))
        throw std::runtime_error(track_path + ": row " + std::to_string(k) + " is frame " +
                                 std::to_string(track[k].frame) + "; expected one row per frame from 0");
    if (frames > 0 && static_cast<size_t>(frames) < track.size()) track.resize(static_cast<size_t>(frames));
    const int n = static_cast<int>(track.size());

    std::vector<face::Landmarks68> dlib;
    if (!load_path.empty()) {
      dlib = face::read_landmark_cache(load_path);
      if (static_cast<int>(dlib.size()) < n)
        throw std::runtime_error(load_path + " has landmarks for " + std::to_string(dlib.size()) +
                                 " frames; the track has " + std::to_string(n));
      dlib.resize(static_cast<size_t>(n));
    } else {
      dlib = run_dlib(video_path, n, upsample);
    }
    const auto agreement = face::measure_agreement(dlib, track);

    int found = 0, success = 0;
    for (const auto& f : agreement) {
      found += f.dlib_found;
      success += f.track_success;
    }
    nlohmann::json summary;
    summary["frames"] = n;
    summary["dlib_found"] = found;
    summary["track_success"] = success;
    summary["normalization"] = "distance between dlib landmarks 36 and 45 (outer eye corners)";
    std::printf("frames %d, dlib found a face in %d, track success in %d\n", n, found, success);
    std::printf("%-16s %7s %7s %7s %7s  (of the outer-eye-corner distance; the eye opening is a ratio)\n", "", "mean", "median", "p95", "max");
    for (const Column& c : kColumns) {
      const face::Statistic s = face::summarize(agreement, c.value);
      summary[c.name] = {{"frames", s.frames}, {"mean", s.mean},   {"median", s.median},
                         {"p95", s.p95},       {"max", s.max},     {"max_frame", s.max_frame}};
      std::printf("%-16s %7.4f %7.4f %7.4f %7.4f  (worst frame %d)\n", c.name, s.mean, s.median, s.p95, s.max,
                  s.max_frame);
    }
    // Each output is written whole or not at all (io/atomic_file.h).
    write_agreement_csv(out_path, agreement);
    if (!json_path.empty()) {
      face::AtomicTextFile json(json_path);
      json.stream() << summary.dump(1) << "\n";
      json.commit();
    }
    if (!save_path.empty()) face::write_landmark_cache(save_path, dlib);
    return 0;
  };
  CCA_TOOL_MAIN(app, argc, argv, "cca-landmarks", body);
}
