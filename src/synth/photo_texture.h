#pragma once
// A face texture taken from a photo: the Candide mesh is placed on the photo by
// its 113 vertices_2d (INIT.json format), and each texel takes the photo pixel
// at the same barycentric point of the triangle that owns it in texture space
// (texture_space.h), i.e. the photo triangle under the vertices maps onto the
// texture triangle.

#include "model/candide_model.h"
#include "synth/texture_space.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <filesystem>
#include <vector>

namespace face::synth {

cv::Mat photo_texture(const CandideModel& model, const TextureSpace& space, const cv::Mat& photo_bgr,
                      const std::vector<Eigen::Vector2f>& vertices_in_photo);

// Reads the photo and its INIT.json, whose vertices_2d place the mesh on the
// photo, or else its landmarks68 through the landmark fit (init/init_fit.h).
// Throws std::runtime_error with one clear line when either file is missing or
// malformed, or the JSON has neither, or its landmarks cannot be fitted.
cv::Mat photo_texture_from_files(const CandideModel& model, const TextureSpace& space,
                                 const std::filesystem::path& photo, const std::filesystem::path& init_json);

// The photo as an 8-bit BGR image; throws std::runtime_error naming it when it
// is missing or unreadable.
cv::Mat read_photo(const std::filesystem::path& photo);

}  // namespace face::synth
