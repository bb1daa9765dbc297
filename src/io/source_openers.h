#pragma once
// The FrameSource implementations behind open_frame_source (io/frame_source.h),
// one per kind of source; each reads its first frame before it returns.

#include "io/frame_source.h"

#include <memory>
#include <string>

namespace face::sources {

// A decoded frame or image as FrameSource hands it out, in place: 8-bit BGR
// (16-bit scaled down, grey and BGRA converted). Throws for other pixel
// types, naming `what`.
void make_bgr(cv::Mat& frame, const std::string& what);

std::unique_ptr<FrameSource> open_video_file(const std::string& path);
std::unique_ptr<FrameSource> open_capture(const std::string& spec, SourceKind kind, const SourceOptions& options);
std::unique_ptr<FrameSource> open_images(const std::string& spec, const SourceOptions& options);

}  // namespace face::sources
