// cca-track --max-faces on cca-synth sequences of two and three people with
// their truth per face: every face is found and tracked with an id that lasts
// through a crossing (one face passing in front of the other) and through
// leaving the frame and coming back, one row per face and frame in frame
// order, each face's mesh near its own truth.
#include "../src/test_data.h"
#include "tool_runner.h"
#include "io/track_csv.h"
#include "synthetic_faces.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace face {
namespace {

using testing::ToolRun;

// frame → face id → row.
using Rows = std::map<int, std::map<int, TrackRow>>;

Rows by_frame_and_face(const std::vector<TrackRow>& rows) {
  Rows out;
  for (const TrackRow& r : rows) out[r.frame][r.face_id] = r;
  return out;
}

class MultiFaceCli : public testing::ToolTest {
 protected:
  Rows synth_and_track(int faces, int frames, const std::string& track_flags, const std::string& init = "auto") {
    const ToolRun synth = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("seq") +
                                                 "' --faces " + std::to_string(faces) + " --frames " +
                                                 std::to_string(frames) + " --seed " + std::to_string(faces + 1));
    EXPECT_EQ(synth.status, 0) << synth.err;
    truth_ = by_frame_and_face(read_track_csv(path("seq/truth.csv")));
    const ToolRun r = run(CCA_TRACK_EXE, "--model '" + testing::model_path() + "' '" + path("seq/video.mp4") +
                                             "' --init " + init + " --max-faces " + std::to_string(faces) + " --out '" +
                                             path("track.csv") + "' --backend cpu " + track_flags);
    EXPECT_EQ(r.status, 0) << r.err;
    err_ = r.err;
    const auto rows = read_track_csv(path("track.csv"));
    for (std::size_t k = 1; k < rows.size(); ++k)
      EXPECT_TRUE(rows[k].frame > rows[k - 1].frame ||
                  (rows[k].frame == rows[k - 1].frame && rows[k].face_id > rows[k - 1].face_id))
          << "rows in frame order, then face id: row " << k;
    return by_frame_and_face(rows);
  }

  // Which tracked face is each true face: the nearest at its first fully
  // visible frame. Then on every frame where the true face is fully visible
  // and a tracked face lies on it, that must be the same one (ids never
  // swap), and its errors are collected.
  void check_identities(const Rows& track, std::map<int, std::vector<double>>& errors) {
    std::map<int, int> id_of;
    for (const auto& [frame, faces] : truth_)
      for (const auto& [truth_id, truth] : faces) {
        if (truth.visible_fraction < 0.95f || !track.count(frame)) continue;
        // Only a tracked face within a fifth of a face width is this face at all
        // (it may be away, or not found again yet).
        int nearest = -1;
        double best = 0.2;
        for (const auto& [id, row] : track.at(frame)) {
          const double e = testing::mesh_error(row.vertices_in_image, truth.vertices_in_image).rms;
          if (row.success && e < best) best = e, nearest = id;
        }
        if (nearest < 0) continue;
        const auto [it, first] = id_of.emplace(truth_id, nearest);
        EXPECT_EQ(it->second, nearest) << "true face " << truth_id << " became track face " << nearest << " at frame "
                                       << frame << " (was " << it->second << ")";
        errors[truth_id].push_back(best);
      }
    std::set<int> ids;
    for (const auto& [truth_id, id] : id_of) ids.insert(id);
    EXPECT_EQ(ids.size(), id_of.size()) << "two true faces share a track id";
    ids_ = id_of;
  }
  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 1.0 : s / static_cast<double>(v.size());
  }

  Rows truth_;
  std::map<int, int> ids_;
  std::string err_;
};

TEST_F(MultiFaceCli, TwoFacesThatCrossKeepTheirIds) {
  const Rows track = synth_and_track(2, 100, "");
  std::map<int, std::vector<double>> errors;
  check_identities(track, errors);
  ASSERT_EQ(errors.size(), 2u) << err_;
  for (const auto& [id, e] : errors) {
    EXPECT_GT(e.size(), 85u) << "face " << id << " tracked on too few of its visible frames";
    // Measured: rms 0.039-0.042 of the face width, the automatic start's own
    // error on these faces (from the exact start the same face tracks at 0.014).
    EXPECT_LT(mean(e), 0.055) << "face " << id;
  }
  for (const auto& [frame, faces] : track) EXPECT_EQ(faces.size(), 2u) << "frame " << frame;
}

TEST_F(MultiFaceCli, FromExactStartsTwoCrossingFacesTrackWithinTwoPercent) {
  // One INIT.json of both faces, from cca-synth's init_<id>.json (the tracking
  // alone, without the automatic start's error).
  const ToolRun synth = run(CCA_SYNTH_EXE, "--model '" + testing::model_path() + "' --out '" + path("exact") +
                                               "' --faces 2 --frames 100 --seed 3");
  ASSERT_EQ(synth.status, 0) << synth.err;
  std::ofstream(path("faces.json")) << "{\"faces\": [" << slurp(path("exact/init_0.json")) << ","
                                    << slurp(path("exact/init_1.json")) << "]}";
  std::filesystem::rename(path("exact"), path("seq"));
  truth_ = by_frame_and_face(read_track_csv(path("seq/truth.csv")));
  const ToolRun r = run(CCA_TRACK_EXE, "--model '" + testing::model_path() + "' '" + path("seq/video.mp4") +
                                           "' --init '" + path("faces.json") + "' --max-faces 2 --out '" +
                                           path("track.csv") + "' --backend cpu");
  ASSERT_EQ(r.status, 0) << r.err;
  const Rows track = by_frame_and_face(read_track_csv(path("track.csv")));
  std::map<int, std::vector<double>> errors;
  check_identities(track, errors);
  ASSERT_EQ(errors.size(), 2u) << r.err;
  for (const auto& [id, e] : errors) {
    EXPECT_EQ(ids_.at(id), id) << "the INIT.json's order gives the ids";
    EXPECT_GT(e.size(), 85u) << "face " << id;
    EXPECT_LT(mean(e), 0.02) << "face " << id;
  }
}

TEST_F(MultiFaceCli, AFaceThatLeavesAndComesBackKeepsItsId) {
  // Ended after 10 lost frames: the face that walks out has no rows while it
  // is away, and its id again when the search every 5 frames finds it back.
  const Rows track = synth_and_track(3, 150, "--detect-every 5 --forget-after 10");
  std::map<int, std::vector<double>> errors;
  check_identities(track, errors);
  ASSERT_EQ(errors.size(), 3u) << err_;
  // The one that leaves: the true face with a gap in its rows.
  int leaver = -1, left_at = -1, back_at = -1;
  for (int id = 0; id < 3 && leaver < 0; ++id) {
    int last = -1;
    for (const auto& [frame, faces] : truth_)
      if (faces.count(id)) {
        if (last >= 0 && frame > last + 1) leaver = id, left_at = last, back_at = frame;
        last = frame;
      }
  }
  ASSERT_GE(leaver, 0) << "the three-face scenario has a face that leaves";
  const int id = ids_.at(leaver);
  bool before = false, after = false, away = false;
  for (const auto& [frame, faces] : track) {
    const bool here = faces.count(id) && faces.at(id).success;
    before |= here && frame < left_at;
    after |= here && frame > back_at;
    away |= !faces.count(id) && frame > left_at && frame < back_at;
  }
  EXPECT_TRUE(before && after) << "face " << id << " tracked before it left and after it came back";
  EXPECT_TRUE(away) << "face " << id << " was ended while it was away (no rows)";
  for (const auto& [truth_id, e] : errors) {
    EXPECT_GT(e.size(), 50u) << "face " << truth_id;
    // Measured: 0.027-0.068 (the automatic start's error per face).
    EXPECT_LT(mean(e), 0.09) << "face " << truth_id;
  }
}

}  // namespace
}  // namespace face
