#pragma once
// Whole frames for a backend that has only the single passes (a prototype,
// a test double): each request's frame runs on the host, stream after
// stream, with host patch maps, through the backend's own solve,
// residual_stats and update_reference. The reference update of eq. 11 is
// kept for the next submit and applied then, at the previous frame's final
// state and on that frame, only where the request commits it: the same
// arithmetic as CpuBackend's whole frames.

#include "backend/host_frames.h"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace face {

class SinglePassBatches : public TrackingBackend {
 public:
  void set_geometry(int stream, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) override;
  cv::Mat frame_buffer(int stream, cv::Size size) override;
  // Keeps the frame (the deferred update needs the previous one) and hands it on to take_frame().
  void set_frame(int stream, const cv::Mat& grey) final;
  void submit(std::span<const FrameRequest> batch, const BatchSettings& settings) override;
  std::span<const FrameResult> collect() override;

 protected:
  explicit SinglePassBatches(std::shared_ptr<const SfiLayouts> layouts);
  // The derived backend's set_frame.
  virtual void take_frame(int stream, const cv::Mat& grey) = 0;
  // The stream's stages and references as the derived backend holds them.
  virtual const TrainedFace& trained(int stream) const = 0;

 private:
  struct Stream {
    std::optional<FaceGeometry> geometry;
    Camera camera;
    HostFrameBuffers buffers;
    cv::Mat frame, previous;         // the frame set, and the last submitted one
    State last_state = State::Zero();
    float last_alpha = 1.0f;         // < 1: an update of last_state on `previous` waits for a commit
  };
  Stream& stream(int index);
  // Eq. 11 for every SFI of stream s's stages at `b` on the frame it has now.
  void update_references(int s, const State& b, float alpha);

  std::shared_ptr<const SfiLayouts> layouts_;
  std::vector<Stream> streams_;
  std::vector<FrameResult> results_;
  bool submitted_ = false;
};

}  // namespace face
