// Frames from image files: every image of a folder in name order, or the
// files a printf-style pattern such as frames/%06d.png names, counted up from
// the first that exists (0 to 4) until one is missing. Images have no clock:
// frame i is at i / images_fps.
#include "io/source_openers.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <regex>
#include <stdexcept>
#include <vector>

namespace face::sources {
namespace {

namespace fs = std::filesystem;

bool is_image_name(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* known : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm", ".pnm", ".webp"})
    if (ext == known) return true;
  return false;
}

std::vector<fs::path> images_in(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && is_image_name(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error("folder '" + folder.string() + "' has no image (png, jpg, bmp, tif, pgm, ppm, webp)");
  return files;
}

// A pattern's file names: prefix, the index zero-padded to `width`, suffix.
class NamePattern {
 public:
  explicit NamePattern(const std::string& pattern) {
    static const std::regex conversion(R"(%(0?)([0-9]*)d)");
    std::smatch m;
    if (!std::regex_search(pattern, m, conversion))
      throw std::runtime_error("'" + pattern + "' is not a file pattern (it needs one %d, e.g. frames/%06d.png)");
    prefix_ = m.prefix();
    suffix_ = m.suffix();
    if (prefix_.find('%') != std::string::npos || suffix_.find('%') != std::string::npos)
      throw std::runtime_error("file pattern '" + pattern + "' has more than one %: give exactly one %d");
    width_ = m[2].length() > 0 ? std::stoi(m[2]) : 0;
    pad_ = m[1].length() > 0 ? '0' : ' ';
  }
  fs::path name(int index) const {
    std::string digits = std::to_string(index);
    if (static_cast<int>(digits.size()) < width_) digits.insert(0, width_ - digits.size(), pad_);
    return prefix_ + digits + suffix_;
  }

 private:
  std::string prefix_, suffix_;
  int width_ = 0;
  char pad_ = '0';
};

cv::Mat read_bgr(const fs::path& path) {
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error("cannot read image '" + path.string() + "'");
  make_bgr(image, "image '" + path.string() + "'");
  return image;
}

class ImageSource final : public FrameSource {
 public:
  ImageSource(const std::string& spec, const SourceOptions& options) : FrameSource(spec, SourceKind::kImages) {
    if (!(options.images_fps > 0.0)) throw std::invalid_argument("the frame rate of images must be positive");
    fps_ = options.images_fps;
    if (fs::is_directory(spec)) {
      files_ = images_in(spec);
    } else {
      pattern_.emplace(spec);
      next_ = 0;
      while (next_ <= 4 && !fs::exists(pattern_->name(next_))) ++next_;
      if (next_ > 4)
        throw std::runtime_error("no file matches '" + spec + "' (looked for " + pattern_->name(0).string() + " to " +
                                 pattern_->name(4).string() + ")");
    }
    first_ = read_bgr(next_path());
    size_ = first_.size();
  }

  bool read(SourceFrame& frame) override {
    if (!first_.empty()) {
      frame.bgr = std::move(first_);
      first_.release();
    } else {
      const fs::path path = next_path();
      if (path.empty() || (pattern_ && !fs::exists(path))) return false;
      frame.bgr = read_bgr(path);
    }
    ++next_;
    frame.timestamp_s = frames_read_ / fps_;
    accept(frame.bgr);
    return true;
  }
  int frame_count_hint() const override { return files_.empty() ? -1 : static_cast<int>(files_.size()); }

 private:
  // The file for the frame after the ones read (empty past a folder's last).
  fs::path next_path() const {
    if (pattern_) return pattern_->name(next_);
    return next_ < static_cast<int>(files_.size()) ? files_[next_] : fs::path{};
  }

  std::vector<fs::path> files_;
  std::optional<NamePattern> pattern_;
  int next_ = 0;  // index of the next file (a folder's position, or the pattern's number)
  cv::Mat first_;
};

}  // namespace

std::unique_ptr<FrameSource> open_images(const std::string& spec, const SourceOptions& options) {
  return std::make_unique<ImageSource>(spec, options);
}

}  // namespace face::sources
