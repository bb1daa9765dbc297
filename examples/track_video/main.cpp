// track_video VIDEO [INIT.json|auto] [candide3.wfm]: decodes VIDEO with
// OpenCV, tracks the face through it with cca_tracker and prints one line per
// frame: frame, success, confidence, rx ry rz (degrees), tx ty tz, then the 9
// animation units in cca_tracker::animation_unit_names() order.
#include <cca_tracker/cca_tracker.h>

#include <opencv2/videoio.hpp>

#include <cstdio>
#include <string>

namespace {

void print(const cca_tracker::FrameResult& r) {
  std::printf("%d %d %.6f", r.frame, r.success ? 1 : 0, r.confidence);
  for (float p : r.pose) std::printf(" %.6g", p);
  for (float a : r.animation) std::printf(" %.6g", a);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: track_video VIDEO [INIT.json|auto] [candide3.wfm]\n");
    return 2;
  }
  try {
    const cca_tracker::Model model(argc > 3 ? argv[3] : "");  // "": the locator ($CCA_CANDIDE_MODEL, ...)
    cv::VideoCapture video(argv[1], cv::CAP_FFMPEG);
    cv::Mat frame;
    if (!video.isOpened() || !video.read(frame)) throw cca_tracker::Error(std::string("cannot read video ") + argv[1]);

    cca_tracker::Options options;
    options.backend = "auto";  // a Vulkan GPU when there is one, else the CPU
    cca_tracker::Tracker tracker(model, options);
    tracker.add_stream(cca_tracker::Start::parse(argc > 2 ? argv[2] : "auto"), frame);
    std::fprintf(stderr, "track_video: cca_tracker %s on %s\n", cca_tracker::version().c_str(),
                 tracker.backend_name().c_str());
    print(tracker.latest(0));
    while (video.read(frame)) print(tracker.track(frame));
    return 0;
  } catch (const cca_tracker::Error& e) {
    std::fprintf(stderr, "track_video: error: %s\n", e.what());
    return 1;
  }
}
