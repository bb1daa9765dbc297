#pragma once
// The CPU backend: the warp of sfi/warp.h and Eigen's r·G, or, where the CPU
// has AVX2 and FMA, the kernels of sfi/warp_avx2.h (warp, residual and r·G
// fused into one pass); each backend call is split over a pool of threads by
// stream. With CpuSimd::kOff and one thread it is the scalar reference every
// other backend is tested against.

#include "backend/cpu_backend_options.h"
#include "backend/host_frames.h"
#include "backend/thread_pool.h"
#include "backend/tracking_backend.h"
#include "sfi/sfi_sampler.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace face {

class CpuBackend final : public TrackingBackend {
 public:
  explicit CpuBackend(std::shared_ptr<const SfiLayouts> layouts, const CpuBackendOptions& options = {});

  // "cpu (avx2, 2 threads)" or "cpu (scalar, 1 thread)".
  std::string name() const override;
  bool uses_simd() const { return simd_; }
  int threads() const { return pool_.workers(); }

  using TrackingBackend::add_stream;  // and with its geometry
  int add_stream(const TrainedFace& face) override;
  void replace_stream(int stream, const TrainedFace& face) override;
  void set_frame(int stream, const cv::Mat& grey) override;
  void solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
             std::span<Eigen::VectorXf> deltas) override;
  void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                      std::span<ResidualStats> stats) override;
  void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                        float alpha) override;
  std::vector<float> reference(int stream, SfiKind sfi) const override;
  void set_geometry(int stream, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) override;
  cv::Mat frame_buffer(int stream, cv::Size size) override;
  // Tracks the whole batch before it returns (each worker takes whole streams).
  void submit(std::span<const FrameRequest> batch, const BatchSettings& settings) override;
  std::span<const FrameResult> collect() override;

 private:
  struct Stream {
    TrainedFace face;
    std::vector<Eigen::VectorXf> bias;  // per stage: predict(r) = r·G + bias, added after the fused r·G
    std::vector<Eigen::VectorXf> refinement_bias;  // the same for the refinements (empty: none)
    cv::Mat frame;
    std::optional<FaceGeometry> geometry;  // for the whole-frame path
    Camera camera;
    HostFrameBuffers frame_buffers;
    // x_ref after eq. 11 at the last submit's final state, until committed.
    std::array<std::vector<float>, kSfiKindCount> candidate;
    bool has_candidate = false;
  };
  // One per worker, so that workers never share a buffer.
  struct Scratch {
    std::vector<float> sample, residual;
    std::vector<std::uint8_t> valid;
    PatchMaps maps;
    Eigen::VectorXf delta;
    std::vector<Vec3> vertices;  // the mesh posed at a frame's final state
  };

  static Stream make_stream(const TrainedFace& face);
  Stream& stream(int index);
  const Stream& stream(int index) const;
  // Throws when the stream's variant has no `sfi`.
  void check_uses(const Stream& s, SfiKind sfi) const;
  // Samples `sfi` of stream s at `maps` into scratch.sample / scratch.valid.
  int sample(const Stream& s, SfiKind sfi, const PatchMaps& maps, Scratch& scratch) const;
  void solve_one(const Stream& s, StageModel model, const PatchMaps& maps, Scratch& scratch,
                 Eigen::VectorXf& delta) const;
  ResidualStats stats_one(const Stream& s, SfiKind sfi, const PatchMaps& maps, Scratch& scratch) const;
  // out ← α·reference + (1−α)·W(maps, frame) at the valid pixels, reference
  // elsewhere (out may be reference itself).
  void blend_one(const Stream& s, SfiKind sfi, const PatchMaps& maps, float alpha, Scratch& scratch,
                 std::span<const float> reference, std::span<float> out) const;
  // One stream's whole frame (the whole-frame path).
  FrameResult track_one(Stream& s, const FrameRequest& request, const BatchSettings& settings, Scratch& scratch) const;
  // Calls body(i, scratch) for i in [0, count) on the pool, each worker with its own scratch.
  template <typename Body>
  void for_each_item(std::size_t count, const Body& body);

  std::shared_ptr<const SfiLayouts> layouts_;
  std::array<std::vector<std::uint8_t>, kSfiKindCount> cells_;  // sfi_cells of each layout
  bool simd_;
  std::vector<Stream> streams_;
  std::vector<Scratch> scratch_;
  std::vector<FrameResult> results_;
  bool submitted_ = false;        // a batch waits for collect()
  ThreadPool pool_;  // last: its threads stop before the rest is destroyed
};

}  // namespace face
