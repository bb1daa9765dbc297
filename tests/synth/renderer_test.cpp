// The face renderer against independent recomputations: coverage against
// point-in-triangle tests and shoelace areas, culling, the z-buffer at the
// nose, and the piecewise-affine texture lookup.

#include "../src/test_data.h"
#include "geometry/pose.h"
#include "model/face_geometry.h"
#include "model/mesh_orientation.h"
#include "synth/face_renderer.h"
#include "synth/face_texture.h"
#include "synth/texture_space.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace face::synth {
namespace {

constexpr int kWidth = 360, kHeight = 288;

struct Posed {
  std::vector<Vec3> in_camera;
  std::vector<Eigen::Vector2f> in_image;
};

// Vertices at a pose, computed here from the contract's formula rather than
// through FaceGeometry.
Posed posed(float rx, float ry, float rz, float depth = 3.66f) {
  const CandideModel& model = testing::candide();
  const Eigen::Matrix3f r = rotation_from_degrees(rx, ry, rz);
  const Eigen::Matrix3f flip = Eigen::Vector3f(1, -1, -1).asDiagonal();
  const Vec3 t(0.0f, 0.1f, depth);
  const Camera camera = Camera::default_for(kWidth, kHeight);
  Posed out;
  for (const Vec3& p : model.vertices) {
    const Vec3 x = r * flip * p + t;
    out.in_camera.push_back(x);
    out.in_image.emplace_back(camera.focal_px * x.x() / x.z() + camera.cx, camera.focal_px * x.y() / x.z() + camera.cy);
  }
  return out;
}

bool facing(const std::array<int, 3>& t, const std::vector<Vec3>& x) {
  return (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).dot(x[t[0]]) < 0.0f;
}

FaceRenderer flat_renderer(const cv::Scalar& colour) {
  const CandideModel& model = testing::candide();
  const TextureSpace space = TextureSpace::for_model(model);
  return FaceRenderer(outward_triangles(model), cv::Mat(space.height, space.width, CV_8UC3, colour),
                      texture_coords(model, space));
}

TEST(FaceRenderer, FlatTextureCoversExactlyTheVisibleTriangles) {
  const auto triangles = outward_triangles(testing::candide());
  for (float yaw : {0.0f, 25.0f}) {
    const Posed p = posed(5.0f, yaw, -4.0f);
    FaceRenderer renderer = flat_renderer(cv::Scalar(200, 100, 50));
    cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0)), ids;
    const int drawn = renderer.render(p.in_camera, Camera::default_for(kWidth, kHeight), frame, &ids);
    cv::Mat coloured;
    cv::inRange(frame, cv::Scalar(200, 100, 50), cv::Scalar(200, 100, 50), coloured);
    EXPECT_EQ(cv::countNonZero(coloured), drawn);

    // Independent: pixel centres strictly inside some visible triangle, and
    // the triangles' shoelace areas.
    cv::Mat inside(kHeight, kWidth, CV_8U, cv::Scalar(0));
    double area_sum = 0.0;
    for (const auto& t : triangles) {
      if (!facing(t, p.in_camera)) continue;
      std::vector<cv::Point2f> polygon;
      for (int v : t) polygon.emplace_back(p.in_image[v].x(), p.in_image[v].y());
      area_sum += std::abs(cv::contourArea(polygon));
      const cv::Rect box = cv::boundingRect(polygon) & cv::Rect(0, 0, kWidth, kHeight);
      for (int y = box.y; y < box.br().y + 1 && y < kHeight; ++y)
        for (int x = box.x; x < box.br().x + 1 && x < kWidth; ++x)
          if (cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), false) > 0)
            inside.at<uchar>(y, x) = 255;
    }
    const int expected = cv::countNonZero(inside);
    EXPECT_NEAR(drawn, expected, 0.005 * expected) << "yaw " << yaw;
    EXPECT_LE(drawn, area_sum * 1.01) << "yaw " << yaw;  // overlaps (nose, eyelids) count once
    EXPECT_GE(drawn, area_sum * 0.93) << "yaw " << yaw;
  }
}

TEST(FaceRenderer, CullsBackFacesAtYaw90) {
  const auto triangles = outward_triangles(testing::candide());
  const Posed frontal = posed(0, 0, 0), profile = posed(0, 90, 0);
  FaceRenderer renderer = flat_renderer(cv::Scalar(255, 255, 255));
  cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0)), ids;
  const int frontal_pixels = renderer.render(frontal.in_camera, Camera::default_for(kWidth, kHeight), frame, &ids);
  frame.setTo(0);
  const int profile_pixels = renderer.render(profile.in_camera, Camera::default_for(kWidth, kHeight), frame, &ids);
  int back_facing = 0;
  for (const auto& t : triangles) back_facing += !facing(t, profile.in_camera);
  ASSERT_GT(back_facing, static_cast<int>(triangles.size()) / 3);  // the far side exists ...
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const int t = ids.at<int>(y, x);
      if (t >= 0) {
        ASSERT_TRUE(facing(triangles[t], profile.in_camera)) << "pixel " << x << "," << y;
      }
    }
  EXPECT_GT(profile_pixels, 0);  // ... and is not drawn, while the near side is
  EXPECT_LT(profile_pixels, 0.7 * frontal_pixels);
}

TEST(FaceRenderer, NoseHidesTheFarCheekAtYaw30) {
  const CandideModel& model = testing::candide();
  const auto triangles = outward_triangles(model);
  const TextureSpace space = TextureSpace::for_model(model);
  // Texture: red on the nose-tip triangles (those around vertex 5), blue elsewhere.
  const TexelOwners owners = texel_owners(model, space, triangles);
  cv::Mat texture(space.height, space.width, CV_8UC3, cv::Scalar(255, 0, 0));
  auto on_nose_tip = [&](int t) { return t >= 0 && std::count(triangles[t].begin(), triangles[t].end(), 5) > 0; };
  for (int y = 0; y < texture.rows; ++y)
    for (int x = 0; x < texture.cols; ++x)
      if (on_nose_tip(owners.triangle.at<int>(y, x))) texture.at<cv::Vec3b>(y, x) = cv::Vec3b(0, 0, 255);
  const auto uv = texture_coords(model, space);
  FaceRenderer renderer(triangles, texture, uv);
  const Camera camera = Camera::default_for(kWidth, kHeight);
  for (float yaw : {30.0f, -30.0f}) {
    const Posed p = posed(0, yaw, 0, 2.2f);  // close up: the face about 200 pixels wide
    cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0)), ids;
    renderer.render(p.in_camera, camera, frame, &ids);
    // Independently, per pixel: the visible triangles whose inside holds the
    // pixel centre (clear of edges), and the nearest along the pixel's ray.
    cv::Mat nearest(kHeight, kWidth, CV_32S, cv::Scalar(-1)), depth(kHeight, kWidth, CV_32F, cv::Scalar(1e9f));
    cv::Mat non_nose(kHeight, kWidth, CV_32S, cv::Scalar(0));
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
      if (!facing(triangles[t], p.in_camera)) continue;
      std::vector<cv::Point2f> polygon;
      for (int v : triangles[t]) polygon.emplace_back(p.in_image[v].x(), p.in_image[v].y());
      const Vec3& a = p.in_camera[triangles[t][0]];
      const Vec3 n = (p.in_camera[triangles[t][1]] - a).cross(p.in_camera[triangles[t][2]] - a);
      const cv::Rect box = cv::boundingRect(polygon) & cv::Rect(0, 0, kWidth, kHeight);
      for (int y = box.y; y <= box.br().y && y < kHeight; ++y)
        for (int x = box.x; x <= box.br().x && x < kWidth; ++x) {
          const cv::Point2f centre(static_cast<float>(x), static_cast<float>(y));
          if (cv::pointPolygonTest(polygon, centre, true) < 0.05) continue;
          const Eigen::Vector3f ray((centre.x - camera.cx) / camera.focal_px, (centre.y - camera.cy) / camera.focal_px,
                                    1.0f);
          const float z = n.dot(a) / n.dot(ray);  // where the ray meets the triangle's plane
          if (!on_nose_tip(t)) ++non_nose.at<int>(y, x);
          if (z < depth.at<float>(y, x)) depth.at<float>(y, x) = z, nearest.at<int>(y, x) = t;
        }
    }
    int compared = 0, mismatched = 0, nose_over_something = 0, colour_checked = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const int t = nearest.at<int>(y, x);
        if (t < 0) continue;
        ++compared;
        mismatched += ids.at<int>(y, x) != t;
        if (on_nose_tip(t) && non_nose.at<int>(y, x) > 0) {
          ++nose_over_something;
          // Texels are blended bilinearly: expect pure red where the lookup's
          // 2×2 footprint (found from this pixel's own barycentrics) is all red.
          Eigen::Matrix3d corners;
          for (int k = 0; k < 3; ++k) corners.col(k) << p.in_image[triangles[t][k]].cast<double>(), 1.0;
          const Eigen::Vector3d w = corners.inverse() * Eigen::Vector3d(x, y, 1.0);
          Eigen::Vector2d texel = Eigen::Vector2d::Zero();
          for (int k = 0; k < 3; ++k) texel += w[k] * uv[triangles[t][k]].cast<double>();
          const int u0 = static_cast<int>(std::floor(texel.x())), v0 = static_cast<int>(std::floor(texel.y()));
          bool all_red = true;
          for (int dv = 0; dv < 2; ++dv)
            for (int du = 0; du < 2; ++du) all_red &= texture.at<cv::Vec3b>(v0 + dv, u0 + du)[2] == 255;
          if (!all_red) continue;
          ++colour_checked;
          const cv::Vec3b colour = frame.at<cv::Vec3b>(y, x);
          EXPECT_TRUE(colour[2] > 200 && colour[0] < 60) << "yaw " << yaw << " pixel " << x << "," << y;
        }
      }
    EXPECT_GT(compared, 10000);
    EXPECT_LE(mismatched, compared / 500) << "yaw " << yaw;  // near-coplanar ties only
    EXPECT_GE(nose_over_something, 10) << "yaw " << yaw << ": the nose tip should hide the far cheek";
    EXPECT_GE(colour_checked, 3) << "yaw " << yaw;
  }
}

TEST(FaceRenderer, TexelIsTheScreenBarycentricMixOfTheTriangleCorners) {
  const CandideModel& model = testing::candide();
  const TextureSpace space = TextureSpace::for_model(model);
  const cv::Mat texture = procedural_face_texture(model, space, 7);
  const auto uv = texture_coords(model, space);
  FaceRenderer renderer(outward_triangles(model), texture, uv);
  const Posed p = posed(-8.0f, 17.0f, 6.0f);
  cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0)), ids;
  renderer.render(p.in_camera, Camera::default_for(kWidth, kHeight), frame, &ids);
  cv::RNG rng(3);
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < 20000 && checked < 500; ++i) {
    const int x = rng.uniform(0, kWidth), y = rng.uniform(0, kHeight), t = ids.at<int>(y, x);
    if (t < 0) continue;
    const auto& tri = renderer.triangles()[t];
    Eigen::Matrix3d corners;
    for (int k = 0; k < 3; ++k) corners.col(k) << p.in_image[tri[k]].cast<double>(), 1.0;
    const Eigen::Vector3d w = corners.inverse() * Eigen::Vector3d(x, y, 1.0);
    const Eigen::Vector2f texel =
        (w[0] * uv[tri[0]].cast<double>() + w[1] * uv[tri[1]].cast<double>() + w[2] * uv[tri[2]].cast<double>())
            .cast<float>();
    // Bilinear lookup written out here.
    const int u0 = static_cast<int>(std::floor(texel.x())), v0 = static_cast<int>(std::floor(texel.y()));
    const float fu = texel.x() - static_cast<float>(u0), fv = texel.y() - static_cast<float>(v0);
    for (int c = 0; c < 3; ++c) {
      const auto at = [&](int du, int dv) { return static_cast<float>(texture.at<cv::Vec3b>(v0 + dv, u0 + du)[c]); };
      const float expected =
          (1 - fv) * ((1 - fu) * at(0, 0) + fu * at(1, 0)) + fv * ((1 - fu) * at(0, 1) + fu * at(1, 1));
      worst = std::max(worst, std::abs(static_cast<double>(frame.at<cv::Vec3b>(y, x)[c]) - expected));
    }
    ++checked;
  }
  EXPECT_EQ(checked, 500);
  EXPECT_LE(worst, 1.0);  // rounding to 8 bits, plus float noise in the weights
}

}  // namespace
}  // namespace face::synth
