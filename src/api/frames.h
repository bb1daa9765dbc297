#pragma once
// Frames as the public API takes them, turned into what the tracker reads:
// an 8-bit grey cv::Mat of its own (so that the caller's memory is read only
// during the call), after checks that name what is wrong.

#include "cca_tracker/types.h"

#include <opencv2/core.hpp>

#include <string>

namespace cca_tracker::detail {

// Throws Error for an empty frame, or one of a type the tracker cannot read
// (8- or 16-bit with 1, 3 (BGR) or 4 (BGRA) channels); `what` names it.
void check_frame(const cv::Mat& frame, const std::string& what);
// A header over the caller's pixels, after checking them (throws Error).
cv::Mat view_of(const GreyImage& image, const std::string& what);
// A new 8-bit grey copy of a checked frame.
cv::Mat owned_grey(const cv::Mat& frame);

}  // namespace cca_tracker::detail
