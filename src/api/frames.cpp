#include "api/frames.h"

#include "io/video.h"

namespace cca_tracker::detail {

void check_frame(const cv::Mat& frame, const std::string& what) {
  if (frame.empty()) throw Error(what + " is empty");
  if (frame.dims != 2) throw Error(what + " has " + std::to_string(frame.dims) + " dimensions, not 2");
  const int channels = frame.channels();
  if (channels != 1 && channels != 3 && channels != 4)
    throw Error(what + " has " + std::to_string(channels) + " channels (grey, BGR or BGRA wanted)");
  if (frame.depth() != CV_8U && frame.depth() != CV_16U)
    throw Error(what + " has pixels of OpenCV depth " + std::to_string(frame.depth()) + " (8- or 16-bit wanted)");
}

cv::Mat view_of(const GreyImage& image, const std::string& what) {
  if (image.data == nullptr) throw Error(what + " has no pixels (data is null)");
  if (image.width <= 0 || image.height <= 0)
    throw Error(what + " is " + std::to_string(image.width) + "x" + std::to_string(image.height));
  const std::ptrdiff_t stride = image.stride == 0 ? image.width : image.stride;
  if (stride < image.width)
    throw Error(what + ": stride " + std::to_string(stride) + " is less than the width " + std::to_string(image.width));
  return cv::Mat(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data), static_cast<size_t>(stride));
}

cv::Mat owned_grey(const cv::Mat& frame) {
  cv::Mat grey = face::to_grey(frame);
  return grey.data == frame.data ? grey.clone() : grey;
}

}  // namespace cca_tracker::detail
