// The SFI layouts and the CPU warp against answers computed independently:
// image transforms with known effect, a linear-ramp frame whose exact samples
// are known, and the frame border.
#include "model/face_geometry.h"
#include "sfi/patch_maps.h"
#include "sfi/sfi_layout.h"
#include "sfi/warp.h"
#include "test_data.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <random>

namespace face {
namespace {

GreyView view_of(const cv::Mat& m) { return {m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)}; }

cv::Mat smooth_noise(int width, int height, unsigned seed) {
  cv::Mat noise(height, width, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, {0, 0}, 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  return noise;
}

struct Warped {
  std::vector<float> x;
  std::vector<std::uint8_t> valid;
  int valid_count = 0;
};

Warped warp_at(const SfiLayout& layout, const State& b, const Camera& camera, const cv::Mat& frame) {
  const FaceGeometry geometry(testing::candide(), {});
  std::vector<Vec3> in_camera;
  geometry.vertices_in_camera(b, in_camera);
  PatchMaps maps;
  compute_patch_maps(layout, in_camera, camera, maps);
  Warped w{std::vector<float>(layout.pixel_count()), std::vector<std::uint8_t>(layout.pixel_count())};
  w.valid_count = warp_sfi(layout, maps, view_of(frame), w.x, w.valid);
  return w;
}

// Equal up to float32 rounding of the sample positions (which differs between
// two poses that land on the same pixels): bounds on the largest and the mean
// absolute difference, grey levels in [0, 1].
void expect_same_sfi(const Warped& a, const Warped& b, float max_abs, float mean_abs) {
  ASSERT_EQ(a.x.size(), b.x.size());
  const Eigen::Map<const Eigen::ArrayXf> xa(a.x.data(), static_cast<Eigen::Index>(a.x.size()));
  const Eigen::Map<const Eigen::ArrayXf> xb(b.x.data(), static_cast<Eigen::Index>(b.x.size()));
  EXPECT_LE((xa - xb).abs().maxCoeff(), max_abs);
  EXPECT_LE((xa - xb).abs().mean(), mean_abs);
}

// Where SFI pixel i lands in the image, from the barycentric coordinates and
// the projected vertices (not through the patch maps).
Eigen::Vector2f image_point(const SfiLayout& layout, int i, const std::vector<Eigen::Vector2f>& vertices) {
  const SfiPatch& patch = layout.patches[layout.patch_of_pixel[i]];
  const Eigen::Vector3f bary = (patch.bary_from_sfi * Eigen::Vector3d(layout.col[i], layout.row[i], 1.0)).cast<float>();
  const auto& tri = layout.triangles[patch.triangle];
  return bary[0] * vertices[tri[0]] + bary[1] * vertices[tri[1]] + bary[2] * vertices[tri[2]];
}

State frontal_at(float tz) {
  State b = State::Zero();
  b[kTz] = tz;
  return b;
}

class EachSfi : public ::testing::TestWithParam<SfiKind> {
 protected:
  SfiLayout layout = build_sfi_layout(testing::candide(), paper_sfi_spec(GetParam()));
};

TEST_P(EachSfi, LayoutHasThePapersSizeAndCoversTheFace) {
  const int expected[3][2] = {{96, 72}, {86, 28}, {88, 42}};
  EXPECT_EQ(layout.width, expected[static_cast<int>(GetParam())][0]);
  EXPECT_EQ(layout.height, expected[static_cast<int>(GetParam())][1]);
  EXPECT_GT(layout.pixel_count(), layout.width * layout.height / 2);
  // Runs are contiguous and every pixel's barycentric coordinates are inside its triangle.
  int next = 0;
  for (const SfiPatch& p : layout.patches) {
    EXPECT_EQ(p.begin, next);
    next = p.end;
  }
  EXPECT_EQ(next, layout.pixel_count());
  for (int i = 0; i < layout.pixel_count(); ++i) {
    const Eigen::Vector3d bary = layout.patches[layout.patch_of_pixel[i]].bary_from_sfi *
                                 Eigen::Vector3d(layout.col[i], layout.row[i], 1.0);
    ASSERT_GT(bary.minCoeff(), -1e-4);
    ASSERT_NEAR(bary.sum(), 1.0, 1e-9);
  }
}

TEST_P(EachSfi, RampFrameGivesTheExactImageCoordinate) {
  // A frame whose grey level is its column index (pixel centres at integers):
  // bilinear sampling of a linear ramp is exact, so x·255 is the column the
  // SFI pixel maps to.
  cv::Mat ramp(200, 256, CV_8UC1);
  for (int r = 0; r < ramp.rows; ++r)
    for (int c = 0; c < ramp.cols; ++c) ramp.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(c);
  const Camera camera = Camera::default_for(ramp.cols, ramp.rows);
  State b = frontal_at(9.0f);
  b[kRy] = 12.0f;
  b[kRz] = -7.0f;
  const Warped w = warp_at(layout, b, camera, ramp);
  std::vector<Eigen::Vector2f> vertices;
  FaceGeometry(testing::candide(), {}).vertices_in_image(b, camera, vertices);
  int checked = 0;
  for (int i = 0; i < layout.pixel_count(); ++i) {
    if (!w.valid[i]) continue;
    ASSERT_NEAR(w.x[i] * 255.0f, image_point(layout, i, vertices).x(), 2e-3f) << "pixel " << i;
    ++checked;
  }
  EXPECT_GT(checked, layout.pixel_count() * 3 / 4);
}

TEST_P(EachSfi, ShiftingTheFrameAndThePrincipalPointTogetherChangesNothing) {
  const cv::Mat frame = smooth_noise(320, 240, 11);
  const Camera camera = Camera::default_for(frame.cols, frame.rows);
  State b = frontal_at(5.0f);
  b[kRx] = 5.0f;
  b[kRy] = -15.0f;
  const Warped before = warp_at(layout, b, camera, frame);
  const int dx = 17, dy = -9;
  cv::Mat shifted(frame.size(), frame.type(), cv::Scalar(0));
  frame(cv::Rect(0, -dy, frame.cols - dx, frame.rows + dy)).copyTo(shifted(cv::Rect(dx, 0, frame.cols - dx, frame.rows + dy)));
  const Warped after = warp_at(layout, b, {camera.focal_px, camera.cx + dx, camera.cy + dy}, shifted);
  EXPECT_EQ(before.valid, after.valid);
  expect_same_sfi(before, after, 5e-5f, 5e-6f);
}

TEST_P(EachSfi, RotatingTheFrameNinetyDegreesIsARollOfNinety) {
  // cv::ROTATE_90_CLOCKWISE takes (u, v) to (H−1−v, u), which is Rz(+90°)
  // applied after the pose, for principal points at the image centres.
  const cv::Mat frame = smooth_noise(240, 240, 5);
  cv::Mat rotated;
  cv::rotate(frame, rotated, cv::ROTATE_90_CLOCKWISE);
  const Camera camera = Camera::default_for(240, 240);
  State b = frontal_at(4.5f);
  b[kRz] = 8.0f;
  b[kTx] = 0.1f;
  const Warped before = warp_at(layout, b, camera, frame);
  State turned = b;
  turned[kRz] += 90.0f;
  const Eigen::Vector3f t = rotation_from_degrees(0, 0, 90) * Eigen::Vector3f(b[kTx], b[kTy], b[kTz]);
  turned[kTx] = t.x(); turned[kTy] = t.y(); turned[kTz] = t.z();
  const Warped after = warp_at(layout, turned, camera, rotated);
  EXPECT_EQ(before.valid_count, after.valid_count);
  expect_same_sfi(before, after, 2e-4f, 2e-5f);
}

TEST_P(EachSfi, PixelsMappedOutsideTheFrameAreInvalid) {
  const cv::Mat frame = smooth_noise(160, 120, 3);
  const Camera camera = Camera::default_for(frame.cols, frame.rows);
  State b = frontal_at(6.0f);
  b[kTx] = 2.9f;  // the face centre sits on the right border
  const Warped w = warp_at(layout, b, camera, frame);
  std::vector<Eigen::Vector2f> vertices;
  FaceGeometry(testing::candide(), {}).vertices_in_image(b, camera, vertices);
  const float max_u = static_cast<float>(frame.cols - 1), max_v = static_cast<float>(frame.rows - 1);
  int inside = 0, outside = 0;
  for (int i = 0; i < layout.pixel_count(); ++i) {
    const Eigen::Vector2f p = image_point(layout, i, vertices);
    const bool in_frame = p.x() >= 0 && p.y() >= 0 && p.x() <= max_u && p.y() <= max_v;
    // Keep away from the border itself, where rounding decides.
    const bool clearly_out = p.x() > max_u + 1e-3f;
    if (clearly_out) { EXPECT_EQ(w.valid[i], 0) << "pixel " << i; ++outside; }
    else if (in_frame && p.x() < max_u - 1e-3f) { EXPECT_EQ(w.valid[i], 1) << "pixel " << i; ++inside; }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
}

INSTANTIATE_TEST_SUITE_P(PaperSfis, EachSfi,
                         ::testing::Values(SfiKind::kPose, SfiKind::kUpperFace, SfiKind::kLowerFace));

TEST(Warp, FarSideTurnsInvalidWhenTheHeadTurns) {
  const SfiLayout layout = build_sfi_layout(testing::candide(), paper_sfi_spec(SfiKind::kPose));
  const cv::Mat frame = smooth_noise(320, 240, 9);
  const Camera camera = Camera::default_for(frame.cols, frame.rows);
  const Warped frontal = warp_at(layout, frontal_at(5.0f), camera, frame);
  State turned = frontal_at(5.0f);
  turned[kRy] = 70.0f;  // +ry shows the face's left (+x) side; the right side turns away
  const Warped side = warp_at(layout, turned, camera, frame);
  EXPECT_EQ(frontal.valid_count, layout.pixel_count());
  EXPECT_LT(side.valid_count, frontal.valid_count * 8 / 10);
  int right_valid = 0, right_total = 0;
  for (int i = 0; i < layout.pixel_count(); ++i) {
    if (layout.col[i] >= 24) continue;  // the panel of the face's right half
    ++right_total;
    right_valid += side.valid[i];
  }
  EXPECT_LT(right_valid, right_total / 4);
}

TEST(Warp, RejectsMismatchedBuffers) {
  const SfiLayout layout = build_sfi_layout(testing::candide(), paper_sfi_spec(SfiKind::kUpperFace));
  const cv::Mat frame = smooth_noise(64, 64, 1);
  PatchMaps maps;
  std::vector<Vec3> in_camera;
  FaceGeometry(testing::candide(), {}).vertices_in_camera(frontal_at(5.0f), in_camera);
  compute_patch_maps(layout, in_camera, Camera::default_for(64, 64), maps);
  std::vector<float> x(10);
  std::vector<std::uint8_t> valid(10);
  EXPECT_THROW(warp_sfi(layout, maps, view_of(frame), x, valid), std::invalid_argument);
}

}  // namespace
}  // namespace face
