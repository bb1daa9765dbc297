// cca-eval TRACK.csv TRUTH.csv: how far a track is from the truth.
#include "common/tool_main.h"
#include "eval/track_metrics.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"Compares a TRACK.csv with a ground-truth TRUTH.csv (e.g. from cca-synth): vertex error as a "
               "fraction of the face width (mean, 95th percentile), lost frames, pose and animation-unit errors."};
  std::string track_path, truth_path;
  double lost = 0.1;
  bool json = false, per_frame = false;
  app.add_option("TRACK", track_path, "the track to judge (TRACK.csv)")->required()->check(CLI::ExistingFile);
  app.add_option("TRUTH", truth_path, "the ground truth (truth.csv)")->required()->check(CLI::ExistingFile);
  app.add_option("--lost", lost, "a frame is lost when its mean vertex error exceeds this fraction of the face width")
      ->capture_default_str();
  app.add_flag("--json", json, "print one JSON object instead of the table");
  app.add_flag("--per-frame", per_frame, "with --json, also list every frame's error");
  CCA_TOOL_MAIN(app, argc, argv, "cca-eval", [&] {
    const face::TrackMetrics m = face::compare_tracks(face::read_track_csv(track_path), face::read_track_csv(truth_path), lost);
    if (json) {
      nlohmann::json j;
      j["frames"] = m.frames;
      j["mean_vertex_error"] = m.mean_vertex_error;
      j["p95_vertex_error"] = m.p95_vertex_error;
      j["max_vertex_error"] = m.max_vertex_error;
      j["lost_frames"] = m.lost_frames;
      j["reported_failures"] = m.reported_failures;
      j["rotation_error_deg"] = m.rotation_error_deg;
      j["translation_error"] = m.translation_error;
      for (int k = 0; k < face::kAnimationSize; ++k)
        j["animation_error"][std::string(face::kTrackedUnits[k].csv_name)] = m.animation_error[k];
      if (per_frame) j["per_frame_error"] = m.per_frame_error;
      std::cout << j.dump(1) << "\n";
      return 0;
    }
    std::printf("frames                 %d\n", m.frames);
    std::printf("vertex error / width   mean %.4f   p95 %.4f   max %.4f\n", m.mean_vertex_error, m.p95_vertex_error, m.max_vertex_error);
    std::printf("lost frames (> %.2f)   %d\n", m.lost_threshold, m.lost_frames);
    std::printf("marked success = 0     %d\n", m.reported_failures);
    std::printf("rotation error (deg)   rx %.2f   ry %.2f   rz %.2f\n", m.rotation_error_deg[0], m.rotation_error_deg[1], m.rotation_error_deg[2]);
    std::printf("translation error      tx %.4f   ty %.4f   tz %.4f (model units)\n", m.translation_error[0], m.translation_error[1], m.translation_error[2]);
    for (int k = 0; k < face::kAnimationSize; ++k)
      std::printf("  %-22s %.4f\n", std::string(face::kTrackedUnits[k].csv_name).c_str(), m.animation_error[k]);
    return 0;
  });
}
