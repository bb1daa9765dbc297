#include "synth/photo_texture.h"

#include "io/init_json.h"
#include "model/face_geometry.h"
#include "model/mesh_orientation.h"
#include "synth/face_renderer.h"
#include "synth/paint.h"
#include "init/init_fit.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>

namespace face::synth {

cv::Mat photo_texture(const CandideModel& model, const TextureSpace& space, const cv::Mat& photo_bgr,
                      const std::vector<Eigen::Vector2f>& vertices_in_photo) {
  if (photo_bgr.type() != CV_8UC3 || photo_bgr.cols < 2 || photo_bgr.rows < 2)
    throw std::invalid_argument("the photo must be an 8-bit colour image");
  if (static_cast<int>(vertices_in_photo.size()) != model.vertex_count())
    throw std::invalid_argument("the photo has " + std::to_string(vertices_in_photo.size()) +
                                " vertices_2d; the model has " + std::to_string(model.vertex_count()) + " vertices");
  const auto triangles = outward_triangles(model);
  const TexelOwners owners = texel_owners(model, space, triangles);
  cv::Mat texture(space.height, space.width, CV_32FC3, cv::Scalar::all(0));
  cv::Mat known(space.height, space.width, CV_32F, cv::Scalar(0));
  for (int y = 0; y < space.height; ++y)
    for (int x = 0; x < space.width; ++x) {
      const int t = owners.triangle.at<int>(y, x);
      if (t < 0) continue;
      const cv::Vec3f w = owners.barycentric.at<cv::Vec3f>(y, x);
      const Eigen::Vector2f p = w[0] * vertices_in_photo[triangles[t][0]] + w[1] * vertices_in_photo[triangles[t][1]] +
                                w[2] * vertices_in_photo[triangles[t][2]];
      const Eigen::Vector3f colour = sample_bilinear(photo_bgr, p.x(), p.y());
      texture.at<cv::Vec3f>(y, x) = cv::Vec3f(colour.x(), colour.y(), colour.z());
      known.at<float>(y, x) = 1.0f;
    }
  // Texels no triangle owns are only read by bilinear lookups at the mesh's
  // edge; give them their neighbours' colour rather than black.
  fill_unknown(texture, known, 2.0);
  cv::Mat out;
  texture.convertTo(out, CV_8UC3);
  return out;
}

cv::Mat read_photo(const std::filesystem::path& photo) {
  if (!std::filesystem::is_regular_file(photo))
    throw std::runtime_error("texture photo '" + photo.string() + "' does not exist");
  const cv::Mat image = cv::imread(photo.string(), cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error("cannot read '" + photo.string() + "' as an image");
  return image;
}

cv::Mat photo_texture_from_files(const CandideModel& model, const TextureSpace& space,
                                 const std::filesystem::path& photo, const std::filesystem::path& init_json) {
  const InitSpec init = read_init_json(init_json);
  if (!init.vertices_2d && !init.landmarks68)
    throw std::runtime_error("'" + init_json.string() + "' has neither vertices_2d nor landmarks68 to place the mesh on the photo");
  const cv::Mat image = read_photo(photo);
  if (init.vertices_2d) return photo_texture(model, space, image, *init.vertices_2d);
  // The mesh the landmark fit puts on the photo (init/init_fit.h).
  InitialFace fitted;
  try {
    fitted = resolve_init(init, model, image.size());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("the landmarks68 of '" + init_json.string() + "' cannot place the mesh: " + e.what());
  }
  std::vector<Eigen::Vector2f> vertices;
  FaceGeometry(model, fitted.shape_units).vertices_in_image(fitted.state, fitted.camera, vertices);
  return photo_texture(model, space, image, vertices);
}

}  // namespace face::synth
