// Sequences with several faces: the truth of each face against what is
// rendered, checked against independent expectations — the contract's
// projection of the truth state, and each face rendered alone (its own
// one-person scene; on a canvas larger than the frame to count the pixels
// outside it). Where faces overlap the nearer one's pixels must win, and
// visible_fraction must be the share of a face's own pixels that the frame
// shows.

#include "../src/test_data.h"
#include "geometry/pose.h"
#include "io/init_json.h"
#include "io/track_csv.h"
#include "synth/sequence.h"
#include "several_faces_options.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <unistd.h>

namespace face::synth {
namespace {

using testing::candide;

// One face of a sequence drawn by itself: the same person, background and
// camera in a scene of its own; and the mesh alone on a canvas kMargin pixels
// larger all round.
class Alone {
 public:
  static constexpr int kMargin = 400;

  Alone(const Scene& scene, int id)
      : scene_(candide(), scene.person(id).shape_units(), scene.person(id).texture(), scene.background().clone(),
               scene.camera()),
        large_(candide(), scene.person(id).shape_units(), scene.person(id).texture(),
               cv::Mat(scene.frame_size() + cv::Size(2 * kMargin, 2 * kMargin), CV_8UC3, cv::Scalar::all(0)),
               shifted(scene.camera())) {}

  struct View {
    cv::Mat frame, mask;  // the face alone in the frame, and where its mesh is
    int all_pixels = 0;   // its mesh's pixels, whether in the frame or not
  };

  View render(const State& b) {
    View out;
    scene_.render(b, out.frame, &out.mask);
    cv::Mat canvas, mask;
    large_.render(b, canvas, &mask);
    out.all_pixels = cv::countNonZero(mask);
    // The mesh must lie inside the large canvas for the count to be whole.
    const cv::Rect inner(1, 1, mask.cols - 2, mask.rows - 2);
    EXPECT_EQ(cv::countNonZero(mask(inner)), out.all_pixels) << "the face reaches the large canvas's edge";
    return out;
  }

 private:
  static Camera shifted(Camera c) {
    c.cx += kMargin;
    c.cy += kMargin;
    return c;
  }
  Scene scene_, large_;
};

// Pixels where two BGR frames are equal, within `mask`.
cv::Mat equal_pixels(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat difference, any;
  cv::absdiff(a, b, difference);
  cv::transform(difference, any, cv::Matx13f(1, 1, 1));
  return (any == 0) & mask;
}

Eigen::Vector2f centroid(const std::vector<Eigen::Vector2f>& mesh) {
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  for (const auto& v : mesh) sum += v;
  return sum / static_cast<float>(mesh.size());
}

float mesh_width(const std::vector<Eigen::Vector2f>& mesh) {
  float lo = mesh[0].x(), hi = lo;
  for (const auto& v : mesh) {
    lo = std::min(lo, v.x());
    hi = std::max(hi, v.x());
  }
  return hi - lo;
}

// What a check over a sequence saw, per face.
struct Seen {
  float least_visible = 1.0f, most_visible = 0.0f;
  int frames_in_view = 0;
};

// Checks frame f's truth against the independent renderings; returns what it saw.
void check_frame(SyntheticSequence& sequence, std::vector<Alone>& alone, int f, std::map<int, Seen>& seen) {
  const CandideModel& model = candide();
  const SynthFrame frame = sequence.frame(f);
  std::vector<Alone::View> views;
  for (int id = 0; id < sequence.face_count(); ++id) views.push_back(alone[id].render(sequence.state(id, f)));

  int previous_id = -1;
  for (const FaceTruth& face : frame.faces) {
    SCOPED_TRACE("frame " + std::to_string(f) + ", face " + std::to_string(face.id));
    EXPECT_GT(face.id, previous_id) << "rows in face_id order";
    previous_id = face.id;
    EXPECT_EQ(face.state, sequence.state(face.id, f));

    // The mesh: X = R·F·p + t, u = f·X/Z + c, p the person's deformed model.
    const State& b = face.state;
    std::vector<int> units;
    for (const auto& u : kTrackedUnits) units.push_back(u.unit_index);
    const std::vector<float> values(b.data() + kPoseSize, b.data() + kStateSize);
    const std::vector<Vec3> p = model.deformed(sequence.scene().person(face.id).shape_units(), units, values);
    const Eigen::Matrix3f r = rotation_from_degrees(b[kRx], b[kRy], b[kRz]);
    const Camera& camera = sequence.scene().camera();
    ASSERT_EQ(face.vertices_in_image.size(), p.size());
    for (size_t v = 0; v < p.size(); ++v) {
      const Vec3 x = r * Vec3(p[v].x(), -p[v].y(), -p[v].z()) + Vec3(b[kTx], b[kTy], b[kTz]);
      const Eigen::Vector2f expected(camera.focal_px * x.x() / x.z() + camera.cx,
                                     camera.focal_px * x.y() / x.z() + camera.cy);
      ASSERT_LT((face.vertices_in_image[v] - expected).norm(), 1e-3f) << "vertex " << v;
    }

    // Where the truth says the face is seen, the frame shows exactly this face.
    const Alone::View& own = views[face.id];
    const int claimed = cv::countNonZero(face.visible_mask);
    EXPECT_EQ(cv::countNonZero(face.visible_mask & ~own.mask), 0) << "seen outside its own mesh";
    EXPECT_EQ(cv::countNonZero(equal_pixels(frame.bgr, own.frame, face.visible_mask)), claimed);
    // visible_fraction: the frame's pixels showing this face, over all of its own pixels.
    const int shown = cv::countNonZero(equal_pixels(frame.bgr, own.frame, own.mask));
    const float expected = static_cast<float>(shown) / static_cast<float>(own.all_pixels);
    EXPECT_NEAR(face.visible_fraction, expected, 0.01f) << shown << " of " << own.all_pixels << " pixels shown";
    Seen& s = seen[face.id];
    s.least_visible = std::min(s.least_visible, face.visible_fraction);
    s.most_visible = std::max(s.most_visible, face.visible_fraction);
    ++s.frames_in_view;
  }
  // A row exactly for each face with a pixel in the frame.
  for (int id = 0; id < sequence.face_count(); ++id) {
    const bool has_row = std::any_of(frame.faces.begin(), frame.faces.end(), [&](const FaceTruth& t) { return t.id == id; });
    EXPECT_EQ(has_row, cv::countNonZero(views[id].mask) > 0) << "frame " << f << ", face " << id;
  }
  // Where two faces overlap, the nearer one's pixels win.
  for (int a = 0; a < sequence.face_count(); ++a)
    for (int c = a + 1; c < sequence.face_count(); ++c) {
      const cv::Mat overlap = views[a].mask & views[c].mask;
      const int n = cv::countNonZero(overlap);
      if (n < 50) continue;
      const bool a_nearer = sequence.state(a, f)[kTz] < sequence.state(c, f)[kTz];
      const Alone::View &near = views[a_nearer ? a : c], &far = views[a_nearer ? c : a];
      EXPECT_GE(cv::countNonZero(equal_pixels(frame.bgr, near.frame, overlap)), 0.99 * n)
          << "frame " << f << ": faces " << a << " and " << c << " overlap on " << n << " pixels";
      EXPECT_LE(cv::countNonZero(equal_pixels(frame.bgr, far.frame, overlap)), 0.01 * n);
    }
}

TEST(SeveralFaces, TwoFacesCrossingHaveTruthThatMatchesTheirPixels) {
  SyntheticSequence sequence(candide(), several(2, Scenario::kCross, 11));
  ASSERT_EQ(sequence.face_count(), 2);
  std::vector<Alone> alone;
  for (int id = 0; id < 2; ++id) alone.emplace_back(sequence.scene(), id);
  std::map<int, Seen> seen;
  for (int f = 0; f < sequence.frame_count(); f += 3) check_frame(sequence, alone, f, seen);
  // Both in view throughout; face 0 walks in front, face 1 behind it is partly hidden, never wholly.
  EXPECT_EQ(seen[0].frames_in_view, 34);
  EXPECT_EQ(seen[1].frames_in_view, 34);
  EXPECT_GT(seen[0].least_visible, 0.999f);
  EXPECT_LT(seen[1].least_visible, 0.8f);
  EXPECT_GT(seen[1].least_visible, 0.2f);
  // The paths cross: each ends on the other's side.
  const SynthFrame first = sequence.frame(0), last = sequence.frame(99);
  EXPECT_LT(centroid(first.faces[0].vertices_in_image).x(), centroid(first.faces[1].vertices_in_image).x());
  EXPECT_GT(centroid(last.faces[0].vertices_in_image).x(), centroid(last.faces[1].vertices_in_image).x());
  EXPECT_GT(last.faces[1].visible_fraction, 0.999f);
}

TEST(SeveralFaces, ThreeFacesWithOneLeavingHaveTruthThatMatchesTheirPixels) {
  SyntheticSequence sequence(candide(), several(3, Scenario::kCrossLeaveReturn, 12, 150));
  std::vector<Alone> alone;
  for (int id = 0; id < 3; ++id) alone.emplace_back(sequence.scene(), id);
  std::map<int, Seen> seen;
  for (int f = 0; f < sequence.frame_count(); f += 3) check_frame(sequence, alone, f, seen);
  EXPECT_LT(seen[1].least_visible, 0.8f);     // hidden in part by face 0
  EXPECT_GT(seen[2].least_visible, 0.0f);     // the rows while leaving: partly out
  EXPECT_LT(seen[2].least_visible, 0.5f);
  EXPECT_LT(seen[2].frames_in_view, 50 - 3);  // out for a while
}

TEST(SeveralFaces, TheFaceThatLeavesComesBackNearWhereItLeft) {
  SyntheticSequence sequence(candide(), several(3, Scenario::kCrossLeaveReturn, 12, 150));
  std::vector<std::vector<FaceTruth>> rows_of_face(3);
  std::vector<int> frames_of_face2;
  for (int f = 0; f < sequence.frame_count(); ++f) {
    const SynthFrame frame = sequence.frame(f);
    for (const FaceTruth& face : frame.faces) {
      rows_of_face[face.id].push_back(face);
      if (face.id == 2) frames_of_face2.push_back(f);
    }
  }
  EXPECT_EQ(rows_of_face[0].size(), 150u);
  EXPECT_EQ(rows_of_face[1].size(), 150u);
  // One gap, at least 10 frames long.
  int gaps = 0, gap_at = -1;
  for (size_t k = 1; k < frames_of_face2.size(); ++k)
    if (frames_of_face2[k] != frames_of_face2[k - 1] + 1) {
      ++gaps;
      gap_at = static_cast<int>(k);
      EXPECT_GE(frames_of_face2[k] - frames_of_face2[k - 1] - 1, 10);
    }
  ASSERT_EQ(gaps, 1);
  const FaceTruth &left = rows_of_face[2][gap_at - 1], &back = rows_of_face[2][gap_at];
  const float width = mesh_width(rows_of_face[2][0].vertices_in_image);
  EXPECT_LT((centroid(left.vertices_in_image) - centroid(back.vertices_in_image)).norm(), 0.5f * width);
  EXPECT_LT(left.visible_fraction, 0.2f);  // its last and first rows: mostly outside
  EXPECT_LT(back.visible_fraction, 0.2f);
  // And it ends where it started, whole, frontal enough.
  const FaceTruth& end = rows_of_face[2].back();
  EXPECT_GT(end.visible_fraction, 0.999f);
  EXPECT_LT((centroid(end.vertices_in_image) - centroid(rows_of_face[2][0].vertices_in_image)).norm(), 0.2f * width);
  // Ids by construction: every face moves smoothly, no jump from one person to another.
  for (const auto& rows : rows_of_face)
    for (size_t k = 1; k < rows.size(); ++k)
      if (&rows[k] != &back) {
        EXPECT_LT((centroid(rows[k].vertices_in_image) - centroid(rows[k - 1].vertices_in_image)).norm(), 0.15f * width);
      }
}

TEST(SeveralFaces, OccluderLightAndNoiseStillApply) {
  SynthOptions clean = several(2, Scenario::kCross, 13);
  SynthOptions degraded = clean;
  degraded.degradation.occlusion = true;
  degraded.degradation.occlusion_start = 0.2f;
  degraded.degradation.occlusion_end = 0.4f;
  degraded.degradation.lighting.gain_swing = 0.3f;
  degraded.degradation.lighting.gain_swing_period_s = 2.0f;
  degraded.degradation.noise_sigma = 2.0f;
  SyntheticSequence a(candide(), clean), b(candide(), degraded);
  float most_hidden = 0.0f;
  for (int f = 0; f < 100; f += 2) {
    const SynthFrame plain = a.frame(f), lit = b.frame(f);
    ASSERT_EQ(lit.faces.size(), 2u);
    const float hidden = lit.faces[0].occluded_fraction;
    EXPECT_EQ(hidden, lit.occluded_fraction);
    if (f < 20 || f > 40) {
      EXPECT_EQ(hidden, 0.0f) << "frame " << f;
    }
    most_hidden = std::max(most_hidden, hidden);
    // The occluder crosses face 0 only; face 1, higher and farther, keeps clear of it or nearly.
    EXPECT_LT(lit.faces[1].occluded_fraction, 0.3f);
    // The light's gain, on both faces alike (away from the occluder).
    if (hidden == 0.0f && f % 10 == 5) {
      for (const FaceTruth& face : lit.faces) {
        const double ratio = cv::mean(lit.bgr, face.visible_mask)[1] / cv::mean(plain.bgr, face.visible_mask)[1];
        const double gain = 1.0 + 0.3 * std::sin(2.0 * 3.14159265358979 * (f / 25.0) / 2.0);
        EXPECT_NEAR(ratio, gain, 0.03) << "frame " << f << ", face " << face.id;
      }
      // And the noise over the whole frame: lit − gain·plain has σ ≈ 2 grey levels.
      cv::Mat lit_grey, plain_grey, residual;
      cv::cvtColor(lit.bgr, lit_grey, cv::COLOR_BGR2GRAY);
      cv::cvtColor(plain.bgr, plain_grey, cv::COLOR_BGR2GRAY);
      lit_grey.convertTo(lit_grey, CV_32F);
      plain_grey.convertTo(plain_grey, CV_32F, 1.0 + 0.3 * std::sin(2.0 * 3.14159265358979 * (f / 25.0) / 2.0));
      cv::Scalar mean, sigma;
      cv::meanStdDev(lit_grey - plain_grey, mean, sigma);
      EXPECT_NEAR(sigma[0], 2.0, 0.5) << "frame " << f;
    }
  }
  EXPECT_GT(most_hidden, 0.15f);
}

TEST(SeveralFaces, EveryFaceIsADifferentPerson) {
  SyntheticSequence sequence(candide(), several(3, Scenario::kStill, 14));
  const Scene& scene = sequence.scene();
  for (int a = 0; a < 3; ++a)
    for (int c = a + 1; c < 3; ++c) {
      EXPECT_GT(cv::norm(scene.person(a).texture(), scene.person(c).texture(), cv::NORM_L1) /
                    static_cast<double>(scene.person(a).texture().total()),
                10.0);
      float shape_difference = 0.0f;
      for (size_t k = 0; k < scene.person(a).shape_units().size(); ++k)
        shape_difference = std::max(shape_difference,
                                    std::abs(scene.person(a).shape_units()[k] - scene.person(c).shape_units()[k]));
      EXPECT_GT(shape_difference, 0.01f);
      float motion_difference = 0.0f;
      for (int f = 0; f < 100; ++f)
        motion_difference = std::max(motion_difference, std::abs((sequence.state(a, f)[kRy] - sequence.state(a, 0)[kRy]) -
                                                                 (sequence.state(c, f)[kRy] - sequence.state(c, 0)[kRy])));
      EXPECT_GT(motion_difference, 2.0f);
    }
}

TEST(SeveralFaces, WritesTruthRowsPerFaceAndAnInitPerFace) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cca_several_faces_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SynthOptions options = several(3, Scenario::kCrossLeaveReturn, 15, 150);
  options.out_dir = dir;
  options.codec = OutputCodec::kMjpeg;
  write_synthetic_sequence(candide(), options);
  SyntheticSequence expected(candide(), options);

  std::ifstream in(dir / "truth.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find(",y_112,face_id,visible_fraction,occluded,occluded_fraction"), std::string::npos);
  const std::vector<TrackRow> rows = read_track_csv(dir / "truth.csv");
  size_t k = 0;
  for (int f = 0; f < expected.frame_count(); ++f) {
    const SynthFrame frame = expected.frame(f);
    for (const FaceTruth& face : frame.faces) {
      ASSERT_LT(k, rows.size());
      const TrackRow& row = rows[k++];
      ASSERT_EQ(row.frame, f);
      ASSERT_EQ(row.face_id, face.id) << "frame " << f;
      EXPECT_NEAR(row.visible_fraction, face.visible_fraction, 1e-5f);
      EXPECT_LT((row.state - face.state).cwiseAbs().maxCoeff(), 1e-5f);
      EXPECT_LT((row.vertices_in_image[0] - face.vertices_in_image[0]).norm(), 1e-3f);
    }
  }
  EXPECT_EQ(k, rows.size());
  // init.json is face 0's; init_<id>.json each face's frame 0 with its own shape.
  const auto same = [](const std::filesystem::path& a, const std::filesystem::path& b) {
    std::ifstream x(a), y(b);
    return std::string(std::istreambuf_iterator<char>(x), {}) == std::string(std::istreambuf_iterator<char>(y), {});
  };
  EXPECT_TRUE(same(dir / "init.json", dir / "init_0.json"));
  for (int id = 0; id < 3; ++id) {
    const InitSpec init = read_init_json(dir / ("init_" + std::to_string(id) + ".json"));
    ASSERT_TRUE(init.pose && init.shape_units && init.vertices_2d);
    EXPECT_NEAR(init.pose->tx, expected.state(id, 0)[kTx], 1e-5f);
    EXPECT_EQ(*init.shape_units, expected.scene().person(id).shape_units());
    EXPECT_LT(((*init.vertices_2d)[7] - rows[id].vertices_in_image[7]).norm(), 1e-3f);  // rows 0-2: frame 0
  }
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 6);  // video, truth, init, init_0..2: no temporaries
  std::filesystem::remove_all(dir);
}

TEST(SeveralFaces, FacesThatDoNotFitAreRejectedBeforeAnyWork) {
  SynthOptions o = several(3, Scenario::kStill, 1);
  o.width = 360;
  o.height = 288;
  try {
    SyntheticSequence sequence(candide(), o);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("do not fit"), std::string::npos) << e.what();
  }
  const auto rejects = [](auto change) {
    SynthOptions bad = several(2, Scenario::kCross, 1);
    change(bad);
    EXPECT_THROW(bad.Check(), std::invalid_argument);
  };
  rejects([](SynthOptions& b) { b.faces = 0; });
  rejects([](SynthOptions& b) { b.faces = 4; });
  rejects([](SynthOptions& b) { b.scenario = Scenario::kNone; });
  rejects([](SynthOptions& b) { b.scenario = Scenario::kCrossLeaveReturn; });
  rejects([](SynthOptions& b) { b.trajectory.frames = 40; });
}

}  // namespace
}  // namespace face::synth
