#include "detect/detector_files.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace face {
namespace {

std::filesystem::path locate(const char* variable, const std::vector<std::filesystem::path>& installed,
                             const std::string& what, const std::string& package) {
  if (const char* env = std::getenv(variable); env && *env) {
    if (std::filesystem::is_regular_file(env)) return env;
    throw std::runtime_error(what + " not found: $" + variable + " names '" + env + "', which does not exist");
  }
  std::string looked;
  for (const auto& path : installed) {
    if (std::filesystem::is_regular_file(path)) return path;
    looked += (looked.empty() ? "" : ", ") + path.string();
  }
  throw std::runtime_error(what + " not found at " + looked + "; install the Debian package " + package +
                           " or set $" + variable + " to the file");
}

}  // namespace

std::filesystem::path locate_shape_predictor() {
  return locate("CCA_DLIB_SHAPE_PREDICTOR", {"/usr/share/dlib/shape_predictor_68_face_landmarks.dat"},
                "dlib's 68-landmark shape predictor", "libdlib-data");
}

std::filesystem::path locate_haar_cascade() {
  const std::string file = "haarcascade_frontalface_default.xml";
  return locate("CCA_HAAR_CASCADE",
                {"/usr/share/opencv4/haarcascades/" + file, "/usr/share/opencv/haarcascades/" + file},
                "OpenCV's frontal-face Haar cascade", "opencv-data");
}

}  // namespace face
