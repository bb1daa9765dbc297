// Pose and projection against OpenCV's projectPoints and the contract's
// conventions worked out by hand.
#include "geometry/camera.h"
#include "geometry/pose.h"
#include "model/face_geometry.h"
#include "test_data.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <random>

namespace face {
namespace {

TEST(Pose, FrontalUprightFaceIsIdentityRotation) {
  const Eigen::Affine3f m = camera_from_model({0, 0, 0, 0.1f, -0.2f, 5.0f});
  // Model +x (the face's left) → camera +x; model +y (up) → camera -y (up in the
  // image); model +z (out of the face) → camera -z (towards the camera).
  EXPECT_TRUE(m.linear().isApprox(Eigen::Vector3f(1, -1, -1).asDiagonal().toDenseMatrix()));
  EXPECT_TRUE(m.translation().isApprox(Eigen::Vector3f(0.1f, -0.2f, 5.0f)));
}

TEST(Pose, RotationOrderIsXThenYThenZ) {
  const Eigen::Matrix3f r = rotation_from_degrees(10, 20, 30);
  const Eigen::Matrix3f expected =
      rotation_from_degrees(10, 0, 0) * rotation_from_degrees(0, 20, 0) * rotation_from_degrees(0, 0, 30);
  EXPECT_TRUE(r.isApprox(expected));
  // Right-handed: +90° about z takes camera x to camera y.
  EXPECT_TRUE((rotation_from_degrees(0, 0, 90) * Eigen::Vector3f::UnitX()).isApprox(Eigen::Vector3f::UnitY(), 1e-6f));
}

TEST(Projection, MatchesOpenCvProjectPoints) {
  const Camera camera{412.0f, 171.3f, 139.8f};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(-35.0f, 35.0f), shift(-0.5f, 0.5f), depth(3.0f, 9.0f);
  const FaceGeometry geometry(testing::candide(), {});
  for (int trial = 0; trial < 20; ++trial) {
    State b = State::Zero();
    b << angle(rng), angle(rng), angle(rng), shift(rng), shift(rng), depth(rng), 0, 0, 0, 0, 0, 0, 0, 0, 0;
    std::vector<Eigen::Vector2f> ours;
    geometry.vertices_in_image(b, camera, ours);

    const Eigen::Affine3f m = camera_from_model(pose_of(b));
    cv::Mat rotation, rvec;
    cv::eigen2cv(Eigen::Matrix3d(m.linear().cast<double>()), rotation);
    cv::Rodrigues(rotation, rvec);
    const cv::Mat tvec = (cv::Mat_<double>(3, 1) << m.translation().x(), m.translation().y(), m.translation().z());
    const cv::Mat k = (cv::Mat_<double>(3, 3) << camera.focal_px, 0, camera.cx, 0, camera.focal_px, camera.cy, 0, 0, 1);
    std::vector<cv::Point3f> object;
    for (const Vec3& p : testing::candide().vertices) object.emplace_back(p.x(), p.y(), p.z());
    std::vector<cv::Point2f> theirs;
    cv::projectPoints(object, rvec, tvec, k, cv::noArray(), theirs);
    for (size_t v = 0; v < theirs.size(); ++v) {
      EXPECT_NEAR(ours[v].x(), theirs[v].x, 2e-3f) << "trial " << trial << " vertex " << v;
      EXPECT_NEAR(ours[v].y(), theirs[v].y, 2e-3f) << "trial " << trial << " vertex " << v;
    }
  }
}

TEST(Projection, RotationsMoveTheNoseTheWayTheConventionSays) {
  const Camera camera = Camera::default_for(360, 288);
  const FaceGeometry geometry(testing::candide(), {});
  constexpr int kNoseTip = 5, kForeheadTop = 0;
  auto image_of = [&](float rx, float ry, float rz) {
    State b = State::Zero();
    b[kRx] = rx; b[kRy] = ry; b[kRz] = rz; b[kTz] = 6.0f;
    std::vector<Eigen::Vector2f> p;
    geometry.vertices_in_image(b, camera, p);
    return p;
  };
  const auto frontal = image_of(0, 0, 0);
  EXPECT_NEAR(frontal[kNoseTip].x(), camera.cx, 1e-4f);  // on the midline
  EXPECT_LT(frontal[kForeheadTop].y(), frontal[kNoseTip].y());  // upright: forehead above
  // By hand: F·nose = (0, 0.222, −0.21); Ry(+θ) takes x to −0.21·sin θ, so +ry
  // turns the nose towards image left (the face's right).
  EXPECT_LT(image_of(0, 20, 0)[kNoseTip].x(), camera.cx - 2.0f);
  // Rx(+θ) takes y to 0.222·cos θ + 0.21·sin θ: +rx moves the nose tip down.
  EXPECT_GT(image_of(20, 0, 0)[kNoseTip].y(), frontal[kNoseTip].y() + 2.0f);
  // Rz(+θ) turns camera x towards camera y, clockwise on screen (y down): the
  // forehead, above the centre, swings to image right by 1.061·sin θ.
  EXPECT_GT(image_of(0, 0, 20)[kForeheadTop].x(), camera.cx + 10.0f);
}

TEST(Camera, DefaultIsTheContracts) {
  const Camera c = Camera::default_for(360, 288);
  EXPECT_EQ(c.focal_px, 360.0f);
  EXPECT_EQ(c.cx, 179.5f);
  EXPECT_EQ(c.cy, 143.5f);
}

}  // namespace
}  // namespace face
