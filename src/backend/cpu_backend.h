#pragma once
// The CPU backend: the scalar reference warp of sfi/warp.h and Eigen's r·G.
// It is the reference every other backend is tested against.

#include "backend/tracking_backend.h"
#include "track/sfi_sampler.h"

#include <vector>

namespace face {

class CpuBackend final : public TrackingBackend {
 public:
  explicit CpuBackend(std::shared_ptr<const SfiLayouts> layouts);

  std::string name() const override { return "cpu"; }
  int add_stream(const TrainedFace& face) override;
  void replace_stream(int stream, const TrainedFace& face) override;
  void set_frame(int stream, const cv::Mat& grey) override;
  void solve(int stage, std::span<const int> streams, std::span<const PatchMaps* const> maps,
             std::span<Eigen::VectorXf> deltas) override;
  void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                      std::span<ResidualStats> stats) override;
  void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                        float alpha) override;
  std::vector<float> reference(int stream, SfiKind sfi) const override;

 private:
  struct Stream {
    TrainedFace face;
    cv::Mat frame;
  };
  Stream& stream(int index);
  const Stream& stream(int index) const;
  // Samples `sfi` of stream s at `maps` into sample_ / valid_.
  int sample(const Stream& s, SfiKind sfi, const PatchMaps& maps);

  std::shared_ptr<const SfiLayouts> layouts_;
  std::vector<Stream> streams_;
  std::vector<float> sample_, residual_;
  std::vector<std::uint8_t> valid_;
};

}  // namespace face
