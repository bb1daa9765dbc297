#include "track/photometric_backend.h"

#include <stdexcept>
#include <string>

namespace face {
namespace {

void check_batch(std::size_t streams, std::size_t maps, std::size_t outputs, const char* call) {
  if (maps != streams || outputs != streams)
    throw std::invalid_argument(std::string("PhotometricCpuBackend::") + call + " got " + std::to_string(streams) +
                                " streams, " + std::to_string(maps) + " patch maps and " + std::to_string(outputs) +
                                " outputs");
}

}  // namespace

PhotometricCpuBackend::PhotometricCpuBackend(std::shared_ptr<const SfiLayouts> layouts, const CandideModel& model,
                                             const PhotometricBackendOptions& options)
    : SinglePassBatches(layouts), layouts_(std::move(layouts)), options_(options) {
  for (int k = 0; k < kSfiKindCount; ++k) photometry_[k] = SfiPhotometry::build(layouts_->layout[k], model);
}

std::string PhotometricCpuBackend::name() const {
  return "cpu photometric prototype (scalar, 1 thread, solve " + std::string(photometric_basis_name(options_.solve)) +
         ", stats " + std::string(photometric_basis_name(options_.stats)) + ")";
}

int PhotometricCpuBackend::add_stream(const TrainedFace& face) {
  streams_.push_back({face, {}});
  return static_cast<int>(streams_.size()) - 1;
}

void PhotometricCpuBackend::replace_stream(int index, const TrainedFace& face) { stream(index).face = face; }

PhotometricCpuBackend::Stream& PhotometricCpuBackend::stream(int index) {
  if (index < 0 || index >= static_cast<int>(streams_.size()))
    throw std::out_of_range("no stream " + std::to_string(index) + " in the photometric CPU backend");
  return streams_[index];
}

const PhotometricCpuBackend::Stream& PhotometricCpuBackend::stream(int index) const {
  return const_cast<PhotometricCpuBackend*>(this)->stream(index);
}

void PhotometricCpuBackend::take_frame(int index, const cv::Mat& grey) {
  grey_view(grey);  // checks the type
  stream(index).frame = grey;
}

const std::vector<float>& PhotometricCpuBackend::residual(const Stream& s, SfiKind sfi, const PatchMaps& maps,
                                                          PhotometricBasis basis) {
  const std::vector<float>& reference = s.face.reference[static_cast<int>(sfi)];
  if (reference.empty()) throw std::invalid_argument((*layouts_)[sfi].name + " is not used by this stream's variant");
  const std::size_t n = reference.size();
  sample_.resize(n);
  valid_.resize(n);
  residual_.resize(n);
  projected_warp_residual(basis_for(basis, sfi), photometry_[static_cast<int>(sfi)], (*layouts_)[sfi], maps, grey_view(s.frame),
                          reference, sample_, valid_, residual_);
  return residual_;
}

void PhotometricCpuBackend::solve(StageModel model, std::span<const int> streams,
                                  std::span<const PatchMaps* const> maps, std::span<Eigen::VectorXf> deltas) {
  check_batch(streams.size(), maps.size(), deltas.size(), "solve");
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const Stream& s = stream(streams[i]);
    const LinearStage& stage = solved_stage(s.face, model);
    const std::vector<float>& r = residual(s, stage.sfi, *maps[i], options_.solve);
    const Eigen::Map<const Eigen::RowVectorXf> row(r.data(), static_cast<Eigen::Index>(r.size()));
    deltas[i] = stage.model(model.refinement).predict(row).transpose();
  }
}

void PhotometricCpuBackend::residual_stats(SfiKind sfi, std::span<const int> streams,
                                           std::span<const PatchMaps* const> maps, std::span<ResidualStats> stats) {
  check_batch(streams.size(), maps.size(), stats.size(), "residual_stats");
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const Stream& s = stream(streams[i]);
    const std::vector<float>& r = residual(s, sfi, *maps[i], options_.stats);
    const std::vector<float>& reference = s.face.reference[static_cast<int>(sfi)];
    const std::vector<std::uint8_t> cells = sfi_cells((*layouts_)[sfi]);
    ResidualStats out;
    for (std::size_t k = 0; k < r.size(); ++k)
      if (valid_[k]) out.add(cells[k], r[k], reference[k]);
    stats[i] = out;
  }
}

void PhotometricCpuBackend::update_reference(SfiKind sfi, std::span<const int> streams,
                                             std::span<const PatchMaps* const> maps, float alpha) {
  check_batch(streams.size(), maps.size(), streams.size(), "update_reference");
  for (std::size_t i = 0; i < streams.size(); ++i) {
    Stream& s = stream(streams[i]);
    // x_ref ← α·x_ref + (1−α)·x̃ with x̃ = x_ref + r̃: the sample less the brightness change.
    const std::vector<float> r = residual(s, sfi, *maps[i], options_.solve);
    auto& reference = s.face.reference[static_cast<int>(sfi)];
    for (std::size_t k = 0; k < reference.size(); ++k)
      if (valid_[k]) reference[k] += (1.0f - alpha) * r[k];
  }
}

std::vector<float> PhotometricCpuBackend::reference(int index, SfiKind sfi) const {
  return stream(index).face.reference[static_cast<int>(sfi)];
}

}  // namespace face
