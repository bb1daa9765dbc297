#pragma once
// The per-pixel work of tracking, for many independent streams at once: the
// warp W(g(b), Y) with the residual and the product with G (eq. 10), residual
// statistics for the confidence, and the reference update (eq. 11). The host
// keeps everything per-vertex (posing the mesh, the patch maps) and hands the
// backend one patch-map table per stream and call, so a backend never needs
// to know about faces beyond SFI layouts.
//
// Implementations: the CPU reference (backend/cpu_backend.h) and Vulkan
// compute shaders (backend/vulkan/), which tests compare with each other.

#include "sfi/patch_maps.h"
#include "track/trained_face.h"

#include <opencv2/core.hpp>

#include <memory>
#include <span>
#include <string>

namespace face {

struct ResidualStats {
  int valid = 0;             // pixels that could be sampled
  double residual_sq = 0;    // Σ (x − x_ref)² over them
  double reference_sum = 0;  // Σ x_ref and Σ x_ref² over them (for its variance)
  double reference_sq = 0;
};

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
  // The stream's current 8-bit grey frame; it must stay alive and unchanged
  // until the next set_frame for that stream.
  virtual void set_frame(int stream, const cv::Mat& grey) = 0;

  // For each i: deltas[i] = (W(maps[i], frame) − x_ref)·G of `stage` for
  // stream streams[i] (deltas[i] has that stage's parameter count).
  virtual void solve(int stage, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                     std::span<Eigen::VectorXf> deltas) = 0;
  // Residual statistics of SFI `sfi` at maps[i] for each stream.
  virtual void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                              std::span<ResidualStats> stats) = 0;
  // x_ref ← α·x_ref + (1−α)·W(maps[i], frame) at the valid pixels (eq. 11).
  virtual void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                float alpha) = 0;
  // The stream's current reference of `sfi` (a copy; for tests and tools).
  virtual std::vector<float> reference(int stream, SfiKind sfi) const = 0;
};

}  // namespace face
