#pragma once
// The work of tracking, for many independent streams at once. Two levels:
//
// - Whole frames (submit/collect): for a batch of streams, every iteration
//   of every stage of eq. 10 (pose the mesh, patch maps, warp, residual, r·G,
//   the update of b with its clamps), then the SFI_1 statistics and a
//   candidate reference update (eq. 11) at the final state. On a GPU that is
//   one submit per batch and nothing for the host between iterations; the
//   host keeps what is per stream and cheap (loss decisions, relocation,
//   retraining) and says with the next batch whether each stream's candidate
//   references become its references (it trusts the frame) or not.
// - Single passes at host-computed patch maps (solve, residual_stats,
//   update_reference): the kernels on their own, for tests, for the rare
//   host-side checks of the loss logic, and as the reference the whole-frame
//   path is tested against.
//
// Implementations: the CPU reference (backend/cpu_backend.h) and Vulkan
// compute shaders (backend/vulkan/), which tests compare with each other.

#include "backend/residual_stats.h"
#include "geometry/camera.h"
#include "model/face_geometry.h"
#include "sfi/patch_maps.h"
#include "train/trained_face.h"

#include <opencv2/core.hpp>

#include <memory>
#include <span>
#include <string>

namespace face {

// One stream's part of a whole-frame batch.
struct FrameRequest {
  int stream = 0;
  State start = State::Zero();  // where the iterations start
  // The stream's previous frame was trusted: the candidate references that
  // frame's submit computed become the stream's references (eq. 11) before
  // this frame is tracked. Ignored for a stream's first batch.
  bool commit_reference = false;
};

// What a whole-frame batch gives back for one stream.
struct FrameResult {
  State state = State::Zero();  // after the last iteration, animation clamped (may be non-finite)
  // SFI_1 against the references this frame used, at `state`, or at the
  // request's start where `state` is not finite or its tz ≤ 0.
  ResidualStats stats;
};

struct BatchSettings {
  int iterations = 5;    // eq. 10 iterations per stage
  float alpha = 0.99f;   // candidate x_ref = α·x_ref + (1−α)·x at the final state; 1: none
  // Fraction of Δb applied at a stage's first iteration, and at the later
  // ones (TrackerOptions::first_step, step).
  float first_step = 1.0f;
  float step = 1.0f;
  // The eyes-and-brows stage's (SFI_2) fraction at every iteration; 0: as
  // the other stages (TrackerOptions::eyes_step).
  float eyes_step = 0.0f;
  // A stage's iterations from this one on use its refinement's G, where it
  // has one (TrackerOptions::refinement).
  int refine_from = RefinementOptions{}.from_iteration;

  // The fraction of Δb that a stage on `sfi` applies at its iteration `iteration`.
  float step_at(SfiKind sfi, int iteration) const {
    if (sfi == SfiKind::kUpperFace && eyes_step > 0.0f) return eyes_step;
    return iteration == 0 ? first_step : step;
  }
  bool operator==(const BatchSettings&) const = default;
};

// One of a stage's models: its G, or its refinement's (LinearStage).
struct StageModel {
  // A stage index alone names the stage's G.
  StageModel(int stage_index, bool refine = false) : stage(stage_index), refinement(refine) {}  // NOLINT
  int stage;
  bool refinement;
};

// The stage of `face` that `which` names, for the host backends' solve:
// throws std::out_of_range for no such stage, std::invalid_argument for a
// refinement the stage lacks.
const LinearStage& solved_stage(const TrainedFace& face, StageModel which);

class TrackingBackend {
 public:
  virtual ~TrackingBackend() = default;
  virtual std::string name() const = 0;

  // Registers a stream's trained stages and references (kept resident, e.g.
  // on the device). All streams of a backend use the same variant. Returns
  // the stream's index.
  virtual int add_stream(const TrainedFace& face) = 0;
  // Replaces a stream's stages and references after it was retrained.
  virtual void replace_stream(int stream, const TrainedFace& face);
  // The person's mesh and camera, which the whole-frame path poses (the
  // single passes take patch maps and never need them), and the size of the
  // stream's frames, for which its frame buffers are made now.
  virtual void set_geometry(int stream, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) = 0;
  int add_stream(const TrainedFace& face, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) {
    const int index = add_stream(face);
    set_geometry(index, geometry, camera, frame_size);
    return index;
  }

  // Where stream `stream`'s next frame can be written (8-bit grey, `size`:
  // the stream's frame size): memory the backend reads without a copy
  // (mapped device memory on Vulkan). Two such buffers per stream take
  // turns: the one returned never holds the stream's current frame, so a
  // decoder can fill it while a batch works on that frame, also when the
  // stream sits out batches. Hand the result to set_frame. It stays valid
  // until the stream's next frame is submitted, also when streams are added
  // meanwhile.
  virtual cv::Mat frame_buffer(int stream, cv::Size size) = 0;
  // The stream's current 8-bit grey frame; it must stay alive and unchanged
  // until the next set_frame for that stream.
  virtual void set_frame(int stream, const cv::Mat& grey) = 0;

  // For each i: deltas[i] = (W(maps[i], frame) − x_ref)·G + bias of the
  // stage's model for stream streams[i] (deltas[i] has the stage's parameter
  // count). Throws std::invalid_argument for a refinement the stream lacks.
  virtual void solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                     std::span<Eigen::VectorXf> deltas) = 0;
  // Residual statistics of SFI `sfi` at maps[i] for each stream.
  virtual void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                              std::span<ResidualStats> stats) = 0;
  // x_ref ← α·x_ref + (1−α)·W(maps[i], frame) at the valid pixels (eq. 11).
  virtual void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                float alpha) = 0;
  // The stream's current reference of `sfi` (a copy; for tests and tools).
  virtual std::vector<float> reference(int stream, SfiKind sfi) const = 0;

  // Tracks one frame of every stream in `batch` (each stream once, each with
  // a frame set and its geometry); returns without waiting where the device
  // can run on its own. One batch at a time: collect() before the next.
  virtual void submit(std::span<const FrameRequest> batch, const BatchSettings& settings) = 0;
  // Waits for the submitted batch; one result per request, in its order,
  // valid until the next submit.
  virtual std::span<const FrameResult> collect() = 0;
};

}  // namespace face
