// The several-face sequences are for testing a tracker that finds its faces
// itself: the detectors of src/detect (Haar always, dlib where built in) must
// find every wholly visible face where its truth is — in frame 0, and where a
// face comes back into view (behind the crossing face, or back from outside
// the frame). The detectors' single-face API runs on a crop round each face.

#include "../src/test_data.h"
#include "detect/detector_choice.h"
#include "io/video.h"
#include "synth/sequence.h"
#include "several_faces_options.h"
#include "init/landmark_map.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>
#include <memory>

namespace face::synth {
namespace {

using testing::candide;

struct Box {
  Eigen::Vector2f lo, hi;
  Eigen::Vector2f centre() const { return 0.5f * (lo + hi); }
  float width() const { return hi.x() - lo.x(); }
};

Box box_of(const std::vector<Eigen::Vector2f>& mesh) {
  Box b{mesh[0], mesh[0]};
  for (const auto& v : mesh) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

// The frames to look at: 0, and each face's first frame wholly in view again
// after it was not (hidden in part, or partly or wholly out of the frame).
std::map<int, std::vector<int>> moments_of_full_view(SyntheticSequence& sequence) {
  std::map<int, std::vector<int>> out;
  std::map<int, bool> was_whole;
  for (int f = 0; f < sequence.frame_count(); ++f) {
    const SynthFrame frame = sequence.frame(f);
    for (int id = 0; id < sequence.face_count(); ++id) {
      const auto it = std::find_if(frame.faces.begin(), frame.faces.end(), [&](const FaceTruth& t) { return t.id == id; });
      const bool whole = it != frame.faces.end() && it->visible_fraction > 0.999f;
      if (whole && (f == 0 || !was_whole[id])) out[id].push_back(f);
      was_whole[id] = whole;
    }
  }
  return out;
}

// Each sequence and its moments once for all the detectors: finding the
// moments renders every frame.
struct Scanned {
  SyntheticSequence sequence;
  std::map<int, std::vector<int>> moments;
};

Scanned& scanned(int faces, Scenario scenario, std::uint32_t seed, int frames) {
  static std::map<std::uint32_t, std::unique_ptr<Scanned>> made;
  auto& slot = made[seed];
  if (!slot) {
    slot = std::make_unique<Scanned>(Scanned{SyntheticSequence(candide(), several(faces, scenario, seed, frames)), {}});
    slot->moments = moments_of_full_view(slot->sequence);
  }
  return *slot;
}

class SeveralFacesDetected : public ::testing::TestWithParam<DetectorKind> {
 protected:
  void SetUp() override {
    if (GetParam() == DetectorKind::kDlib && !dlib_built_in()) GTEST_SKIP() << "built without dlib (CCA_WITH_DLIB)";
    detector_ = make_detector(GetParam()).detector;
  }

  // Detects each face on a crop half a face width larger than its mesh's box
  // all round, and checks the detection against the truth.
  void expect_found(SyntheticSequence& sequence, int f, int id) {
    const SynthFrame frame = sequence.frame(f);
    const auto it = std::find_if(frame.faces.begin(), frame.faces.end(), [&](const FaceTruth& t) { return t.id == id; });
    ASSERT_NE(it, frame.faces.end());
    const Box truth = box_of(it->vertices_in_image);
    const float margin = 0.5f * truth.width();
    const cv::Rect crop = cv::Rect(cv::Point(static_cast<int>(truth.lo.x() - margin), static_cast<int>(truth.lo.y() - margin)),
                                   cv::Point(static_cast<int>(truth.hi.x() + margin), static_cast<int>(truth.hi.y() + margin))) &
                          cv::Rect(0, 0, frame.bgr.cols, frame.bgr.rows);
    const auto found = detector_->detect(to_grey(frame.bgr(crop)).clone());
    ASSERT_TRUE(found) << detector_->name() << " finds no face " << id << " in frame " << f;
    const Eigen::Vector2f offset(static_cast<float>(crop.x), static_cast<float>(crop.y));
    const Eigen::Vector2f centre =
        offset + Eigen::Vector2f(static_cast<float>(found->box.x) + 0.5f * static_cast<float>(found->box.width),
                                 static_cast<float>(found->box.y) + 0.5f * static_cast<float>(found->box.height));
    const float width_ratio = static_cast<float>(found->box.width) / truth.width();
    std::printf("%s, frame %3d, face %d: box centre off by %.3f face widths, box %.2f face widths wide\n",
                std::string(detector_->name()).c_str(), f, id, (centre - truth.centre()).norm() / truth.width(),
                width_ratio);
    // Each detector frames a face its own way (dlib from the brows down, so
    // about 0.2 face widths below the mesh's box, which has the forehead);
    // these bounds only ask that it is this face (others are a face width
    // away or more).
    EXPECT_LT((centre - truth.centre()).norm(), 0.35f * truth.width()) << "frame " << f << ", face " << id;
    EXPECT_GT(width_ratio, 0.6f);
    EXPECT_LT(width_ratio, 1.4f);
    if (found->landmarks68) {
      // Landmarks on the truth's vertices (the weighted-up ones: eyes, nose,
      // lips; brows and jaw sit off Candide's by more, detect/auto_init tests).
      double sum = 0.0;
      int n = 0;
      for (const LandmarkMatch& m : kLandmarkToCandide)
        if (m.weight >= 1.0f) {
          sum += ((*found->landmarks68)[m.landmark] + offset - it->vertices_in_image[m.vertex]).norm();
          ++n;
        }
      const double mean = sum / n / truth.width();
      std::printf("  landmarks off their vertices by %.3f face widths on average\n", mean);
      EXPECT_LT(mean, 0.08) << "landmarks, frame " << f << ", face " << id;
    }
  }

  std::unique_ptr<FaceDetector> detector_;
};

TEST_P(SeveralFacesDetected, EveryWholeFaceOfTheCrossing) {
  auto& [sequence, moments] = scanned(2, Scenario::kCross, 21, 100);
  ASSERT_EQ(moments.at(0), std::vector<int>{0});
  ASSERT_EQ(moments.at(1).size(), 2u) << "face 1: whole at the start and again after the crossing";
  for (const auto& [id, frames] : moments)
    for (int f : frames) expect_found(sequence, f, id);
}

TEST_P(SeveralFacesDetected, EveryWholeFaceOfThreeWithOneLeaving) {
  auto& [sequence, moments] = scanned(3, Scenario::kCrossLeaveReturn, 22, 150);
  ASSERT_EQ(moments.at(2).size(), 2u) << "face 2: whole at the start and again once back";
  for (const auto& [id, frames] : moments)
    for (int f : frames) expect_found(sequence, f, id);
}

INSTANTIATE_TEST_SUITE_P(Detectors, SeveralFacesDetected, ::testing::Values(DetectorKind::kHaar, DetectorKind::kDlib),
                         [](const auto& test) { return test.param == DetectorKind::kHaar ? "Haar" : "Dlib"; });

}  // namespace
}  // namespace face::synth
