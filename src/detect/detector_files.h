#pragma once
// Where the detectors' model files are found at run time. Each is looked up
// in its environment variable first (which, when set, must name an existing
// file), then in the Debian package's install path.

#include <filesystem>

namespace face {

// $CCA_DLIB_SHAPE_PREDICTOR, then /usr/share/dlib/shape_predictor_68_face_landmarks.dat
// (Debian libdlib-data). Throws std::runtime_error naming what is missing.
std::filesystem::path locate_shape_predictor();

// $CCA_HAAR_CASCADE, then haarcascade_frontalface_default.xml in
// /usr/share/opencv4/haarcascades (Debian opencv-data) or /usr/share/opencv/haarcascades.
std::filesystem::path locate_haar_cascade();

}  // namespace face
