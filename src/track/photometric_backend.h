#pragma once
// A CPU-only prototype backend for brightness normalization: the scalar
// warp of sfi/warp.h, one thread, with a PhotometricBasis projected out of the
// residual before r·G (train/photometric.h), and out of the residual that the
// loss test and the reference update see. With both bases kNone it computes
// what CpuBackend's scalar path does. It exists to measure whether the
// normalization is worth porting to the other backends' kernels.

#include "backend/single_pass_batches.h"
#include "train/photometric.h"
#include "sfi/sfi_sampler.h"

#include <array>
#include <memory>
#include <vector>

namespace face {

struct PhotometricBackendOptions {
  PhotometricBasis solve = PhotometricBasis::kNone;  // projected out before r·G and in the reference update
  PhotometricBasis stats = PhotometricBasis::kNone;  // projected out of the residual the loss test measures
};

class PhotometricCpuBackend final : public SinglePassBatches {
 public:
  PhotometricCpuBackend(std::shared_ptr<const SfiLayouts> layouts, const CandideModel& model,
                        const PhotometricBackendOptions& options);

  std::string name() const override;
  using TrackingBackend::add_stream;  // and with its geometry
  int add_stream(const TrainedFace& face) override;
  void replace_stream(int stream, const TrainedFace& face) override;

  void solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
             std::span<Eigen::VectorXf> deltas) override;
  void residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                      std::span<ResidualStats> stats) override;
  void update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                        float alpha) override;
  std::vector<float> reference(int stream, SfiKind sfi) const override;

 protected:
  void take_frame(int stream, const cv::Mat& grey) override;
  const TrainedFace& trained(int index) const override { return stream(index).face; }

 private:
  struct Stream {
    TrainedFace face;
    cv::Mat frame;
  };
  Stream& stream(int index);
  const Stream& stream(int index) const;
  // residual_ = W(maps, frame) − x_ref at valid pixels (0 elsewhere), `basis` projected out.
  const std::vector<float>& residual(const Stream& s, SfiKind sfi, const PatchMaps& maps, PhotometricBasis basis);

  std::shared_ptr<const SfiLayouts> layouts_;
  PhotometricBackendOptions options_;
  std::array<SfiPhotometry, kSfiKindCount> photometry_;
  std::vector<Stream> streams_;
  std::vector<float> sample_, residual_;
  std::vector<std::uint8_t> valid_;
};

}  // namespace face
