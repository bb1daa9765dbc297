#pragma once
// What the host-side backends (the CPU backend, SinglePassBatches) share for
// whole frames: a stream's two frame buffers that take turns
// (TrackingBackend::frame_buffer), and eq. 10's iterations over one stream's
// frame, with Δb from the backend's own solve.

#include "backend/tracking_backend.h"
#include "sfi/sfi_sampler.h"
#include "train/state_limits.h"

#include <array>
#include <stdexcept>
#include <string>

namespace face {

// Two host images of the stream's frame size that take turns: next() is the
// one that does not hold the stream's current frame, which a batch (or a
// reference update waiting for its commit) may still read. Per stream, so a
// stream that sits out batches never has its frame handed out again.
class HostFrameBuffers {
 public:
  void make(cv::Size size) {
    if (size.width < 2 || size.height < 2) throw std::invalid_argument("frames need at least 2×2 pixels");
    for (cv::Mat& b : buffers_) b.create(size, CV_8UC1);
  }
  cv::Mat next(int stream, cv::Size size) const {
    const cv::Mat& buffer = buffers_[1 - current_];
    if (buffer.empty()) throw std::logic_error("stream " + std::to_string(stream) + " has no frame size (set_geometry)");
    if (buffer.size() != size)
      throw std::invalid_argument("stream " + std::to_string(stream) + "'s frames are " + std::to_string(buffer.cols) +
                                  "×" + std::to_string(buffer.rows) + ", not " + std::to_string(size.width) + "×" +
                                  std::to_string(size.height));
    return buffer;
  }
  // The stream's frame is now `grey`: when it lies in one of the buffers, the other one is next.
  void frame_set(const cv::Mat& grey) {
    for (int i = 0; i < 2; ++i)
      if (!buffers_[i].empty() && grey.data == buffers_[i].data) current_ = i;
  }

 private:
  std::array<cv::Mat, 2> buffers_;
  int current_ = 1;  // buffer 0 is handed out first
};

// Every iteration of every stage from `start`: the patch maps of the stage's
// SFI at b, Δb = solve(StageModel, maps) (the stage's entries, in order;
// its refinement's from settings.refine_from on, where it has one),
// b ← clamp_animation(b − s·Δb) with s = settings.step_at(the stage's SFI,
// iteration). Returns the final b (possibly not usable).
template <typename Solve>
State iterate_frame(const FaceGeometry& geometry, const Camera& camera, const SfiLayouts& layouts,
                    const std::vector<LinearStage>& stages, const State& start, const BatchSettings& settings,
                    PatchMaps& maps, Solve&& solve) {
  State b = start;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const LinearStage& stage = stages[k];
    for (int it = 0; it < settings.iterations; ++it) {
      patch_maps_at(geometry, camera, b, layouts[stage.sfi], maps);
      const StageModel model(static_cast<int>(k), stage.has_refinement() && it >= settings.refine_from);
      const Eigen::VectorXf& delta = solve(model, static_cast<const PatchMaps&>(maps));
      const float s = settings.step_at(stage.sfi, it);
      for (std::size_t p = 0; p < stage.params.size(); ++p)
        b[stage.params[p]] -= s * delta[static_cast<Eigen::Index>(p)];
      b = clamp_animation(b);
    }
  }
  return b;
}

}  // namespace face
