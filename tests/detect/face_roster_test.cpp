// FaceRoster's decisions on boxes with known answers: detections on a
// tracked face are not new faces, the room left limits new ones, a face lost
// too long ends, an ended face that comes back near where it left keeps its
// id (and a detection far from it is a new face), and a lost face is
// relocated to the detection near it, not to one on a face still tracked.
#include "detect/face_roster.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace face {
namespace {

RosterOptions options(int max_faces, int forget_after = 3) {
  RosterOptions o;
  o.max_faces = max_faces;
  o.forget_after = forget_after;
  o.detect_every = 5;
  return o;
}

cv::Rect2f box_at(float x, float y, float width = 100.0f) { return {x, y, width, width}; }

TEST(FaceRoster, DetectionsOnTrackedFacesAreNotNewFaces) {
  FaceRoster roster(options(3));
  const int a = roster.add(box_at(0, 0));
  EXPECT_EQ(a, 0);
  // One detection on face 0 (shifted a little, framed differently), two elsewhere.
  const std::vector<cv::Rect2f> found{box_at(10, 5, 80), box_at(400, 0), box_at(200, 200, 120)};
  const auto unclaimed = roster.unclaimed(found);
  ASSERT_EQ(unclaimed.size(), 2u);
  EXPECT_EQ(unclaimed[0].detection, 2) << "largest first";
  EXPECT_EQ(unclaimed[1].detection, 1);
  EXPECT_EQ(unclaimed[0].id, -1);
  EXPECT_EQ(unclaimed[1].id, -1);
}

TEST(FaceRoster, NewFacesAreLimitedToTheRoomLeft) {
  FaceRoster roster(options(2));
  roster.add(box_at(0, 0));
  const std::vector<cv::Rect2f> found{box_at(300, 0), box_at(600, 0, 130)};
  const auto unclaimed = roster.unclaimed(found);
  ASSERT_EQ(unclaimed.size(), 1u);
  EXPECT_EQ(unclaimed[0].detection, 1) << "the larger face gets the one place";
  roster.add(found[1]);
  EXPECT_FALSE(roster.search_due(5)) << "no room: no search";
  EXPECT_TRUE(roster.unclaimed(found).empty());
}

TEST(FaceRoster, SearchesEveryKFramesWhileThereIsRoom) {
  FaceRoster roster(options(2));
  roster.add(box_at(0, 0));
  EXPECT_TRUE(roster.search_due(0));
  EXPECT_FALSE(roster.search_due(3));
  EXPECT_TRUE(roster.search_due(10));
}

TEST(FaceRoster, AFaceLostTooLongEndsAndComesBackWithItsId) {
  FaceRoster roster(options(2, /*forget_after=*/3));
  const int a = roster.add(box_at(100, 100));
  const int b = roster.add(box_at(400, 100));
  for (int k = 1; k <= 3; ++k) {
    roster.observe(a, false, {});
    EXPECT_EQ(roster.face(a).status, FaceRoster::Status::kLost) << k;
  }
  roster.observe(a, false, {});
  EXPECT_EQ(roster.face(a).status, FaceRoster::Status::kEnded);
  EXPECT_EQ(roster.active_count(), 1);
  EXPECT_THROW(roster.observe(a, true, box_at(0, 0)), std::logic_error);
  roster.observe(b, true, box_at(410, 100));
  // Near where face 0 left (within 1.5 widths): it is face 0 coming back.
  const std::vector<cv::Rect2f> back{box_at(180, 120)};
  auto unclaimed = roster.unclaimed(back);
  ASSERT_EQ(unclaimed.size(), 1u);
  EXPECT_EQ(unclaimed[0].id, a);
  roster.resume(a);
  EXPECT_EQ(roster.face(a).status, FaceRoster::Status::kLost);
  roster.observe(a, true, back[0]);
  EXPECT_EQ(roster.face(a).status, FaceRoster::Status::kTracked);
}

TEST(FaceRoster, ADetectionFarFromWhereAFaceLeftIsANewFace) {
  FaceRoster roster(options(2, 1));
  const int a = roster.add(box_at(0, 0));
  roster.observe(a, false, {});
  roster.observe(a, false, {});
  ASSERT_EQ(roster.face(a).status, FaceRoster::Status::kEnded);
  const std::vector<cv::Rect2f> far{box_at(500, 300)};
  const auto unclaimed = roster.unclaimed(far);
  ASSERT_EQ(unclaimed.size(), 1u);
  EXPECT_EQ(unclaimed[0].id, -1);
}

TEST(FaceRoster, ALostFaceIsRelocatedNearWhereItWasNotOnAnotherTrackedFace) {
  FaceRoster roster(options(2));
  const int a = roster.add(box_at(100, 100));
  const int b = roster.add(box_at(220, 100));
  roster.observe(a, false, {});
  // The detection nearest face 0's old place lies on face 1 (40% of it), so it is face 1's.
  const std::vector<cv::Rect2f> found{box_at(160, 100), box_at(20, 110)};
  EXPECT_EQ(roster.relocation_for(a, found), 1);
  // Nothing within reach: no relocation.
  const std::vector<cv::Rect2f> away{box_at(215, 100), box_at(600, 300)};
  EXPECT_EQ(roster.relocation_for(a, away), std::nullopt);
  // A lost face does not block another lost face's relocation.
  roster.observe(b, false, {});
  EXPECT_EQ(roster.relocation_for(a, found), 0);
}

TEST(FaceRoster, BadOptionsAreRefused) {
  EXPECT_THROW(FaceRoster(options(0)), std::invalid_argument);
  RosterOptions o;
  o.detect_every = 0;
  EXPECT_THROW(FaceRoster{o}, std::invalid_argument);
}

}  // namespace
}  // namespace face
