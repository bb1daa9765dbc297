// Warping a frame rendered from the model at state b, with the same b, gives
// back the texture itself (mapped into the SFI directly through texture
// space) within interpolation error. The texture is blurred so that the two
// resamplings (texture → frame → SFI, and texture → SFI) can agree; the face
// is drawn large so that the frame does not alias it.
#include "model/face_geometry.h"
#include "model/mesh_orientation.h"
#include "synth/face_renderer.h"
#include "synth/face_texture.h"
#include "synth/texture_space.h"
#include "test_data.h"
#include "sfi/sfi_sampler.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace face {
namespace {

TEST(RenderThenWarp, ReproducesTheTextureInEverySfi) {
  const CandideModel& model = testing::candide();
  const auto space = synth::TextureSpace::for_model(model);
  cv::Mat texture = synth::procedural_face_texture(model, space, 2);
  cv::GaussianBlur(texture, texture, {0, 0}, 2.5);
  const auto coords = synth::texture_coords(model, space);
  synth::FaceRenderer renderer(outward_triangles(model), texture, coords);
  cv::Mat grey_texture;
  cv::cvtColor(texture, grey_texture, cv::COLOR_BGR2GRAY);

  const FaceGeometry geometry(model, {});
  const Camera camera = Camera::default_for(640, 480);
  State b = State::Zero();
  b[kTz] = 3.0f;  // about 260 px across: one texel per frame pixel, roughly
  b[kRy] = 10.0f;
  b[kRx] = -5.0f;
  b[kRz] = 4.0f;
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(90, 100, 110));
  std::vector<Vec3> in_camera;
  geometry.vertices_in_camera(b, in_camera);
  renderer.render(in_camera, camera, frame);
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);

  const auto layouts = SfiLayouts::build(model);
  for (const SfiLayout& layout : layouts->layout) {
    PatchMaps maps;
    compute_patch_maps(layout, in_camera, camera, maps);
    std::vector<float> x(layout.pixel_count());
    std::vector<std::uint8_t> valid(layout.pixel_count());
    warp_sfi(layout, maps, grey_view(grey), x, valid);
    std::vector<float> errors;
    for (int i = 0; i < layout.pixel_count(); ++i) {
      if (!valid[i]) continue;
      // The texture's own value there: barycentric mix of the triangle's texels.
      const SfiPatch& patch = layout.patches[layout.patch_of_pixel[i]];
      const Eigen::Vector3d bary = patch.bary_from_sfi * Eigen::Vector3d(layout.col[i], layout.row[i], 1.0);
      const auto& tri = layout.triangles[patch.triangle];
      Eigen::Vector2f texel = Eigen::Vector2f::Zero();
      for (int k = 0; k < 3; ++k) texel += static_cast<float>(bary[k]) * coords[tri[k]];
      cv::Mat one;
      cv::getRectSubPix(grey_texture, {1, 1}, {texel.x(), texel.y()}, one, CV_32F);
      errors.push_back(std::abs(x[i] * 255.0f - one.at<float>(0, 0)));
    }
    ASSERT_GT(errors.size(), static_cast<size_t>(layout.pixel_count() * 3 / 4)) << layout.name;
    std::sort(errors.begin(), errors.end());
    double mean = 0;
    for (float e : errors) mean += e / static_cast<double>(errors.size());
    const float p95 = errors[errors.size() * 95 / 100];
    // Grey levels 0-255. The tail is the silhouette and the lid edges, where
    // the frame mixes in the background or the z-buffer picks another surface.
    EXPECT_LT(mean, 1.0) << layout.name;  // measured 0.2-0.5
    EXPECT_LT(p95, 2.0f) << layout.name;  // measured 0.5-0.6
  }
}

}  // namespace
}  // namespace face
