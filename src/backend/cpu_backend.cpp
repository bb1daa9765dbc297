#include "backend/cpu_backend.h"

#include <stdexcept>

namespace face {

CpuBackend::CpuBackend(std::shared_ptr<const SfiLayouts> layouts) : layouts_(std::move(layouts)) {
  if (!layouts_) throw std::invalid_argument("the CPU backend needs the SFI layouts");
}

int CpuBackend::add_stream(const TrainedFace& face) {
  streams_.push_back({face, {}});
  return static_cast<int>(streams_.size()) - 1;
}

void CpuBackend::replace_stream(int index, const TrainedFace& face) { stream(index).face = face; }

CpuBackend::Stream& CpuBackend::stream(int index) {
  if (index < 0 || index >= static_cast<int>(streams_.size()))
    throw std::out_of_range("no stream " + std::to_string(index) + " in the CPU backend");
  return streams_[index];
}

const CpuBackend::Stream& CpuBackend::stream(int index) const {
  return const_cast<CpuBackend*>(this)->stream(index);
}

void CpuBackend::set_frame(int index, const cv::Mat& grey) {
  grey_view(grey);  // checks the type
  stream(index).frame = grey;
}

int CpuBackend::sample(const Stream& s, SfiKind sfi, const PatchMaps& maps) {
  const SfiLayout& layout = (*layouts_)[sfi];
  if (s.face.reference[static_cast<int>(sfi)].empty())
    throw std::invalid_argument(layout.name + " is not used by this stream's variant");
  sample_.resize(layout.pixel_count());
  valid_.resize(layout.pixel_count());
  return warp_sfi(layout, maps, grey_view(s.frame), sample_, valid_);
}

void CpuBackend::solve(int stage_index, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                       std::span<Eigen::VectorXf> deltas) {
  for (size_t i = 0; i < streams.size(); ++i) {
    const Stream& s = stream(streams[i]);
    const LinearStage& stage = s.face.stages.at(stage_index);
    const SfiLayout& layout = (*layouts_)[stage.sfi];
    const int n = layout.pixel_count();
    sample_.resize(n);
    residual_.resize(n);
    warp_residual(layout, *maps[i], grey_view(s.frame), s.face.reference[static_cast<int>(stage.sfi)], sample_, residual_);
    deltas[i] = stage.regression.predict(Eigen::Map<const Eigen::RowVectorXf>(residual_.data(), n)).transpose();
  }
}

void CpuBackend::residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                std::span<ResidualStats> stats) {
  for (size_t i = 0; i < streams.size(); ++i) {
    const Stream& s = stream(streams[i]);
    const auto& reference = s.face.reference[static_cast<int>(sfi)];
    ResidualStats out;
    out.valid = sample(s, sfi, *maps[i]);
    for (size_t k = 0; k < reference.size(); ++k) {
      if (!valid_[k]) continue;
      const double e = sample_[k] - reference[k];
      out.residual_sq += e * e;
      out.reference_sum += reference[k];
      out.reference_sq += double(reference[k]) * reference[k];
    }
    stats[i] = out;
  }
}

void CpuBackend::update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                  float alpha) {
  for (size_t i = 0; i < streams.size(); ++i) {
    Stream& s = stream(streams[i]);
    sample(s, sfi, *maps[i]);
    auto& reference = s.face.reference[static_cast<int>(sfi)];
    for (size_t k = 0; k < reference.size(); ++k)
      if (valid_[k]) reference[k] = alpha * reference[k] + (1.0f - alpha) * sample_[k];
  }
}

std::vector<float> CpuBackend::reference(int index, SfiKind sfi) const {
  return stream(index).face.reference[static_cast<int>(sfi)];
}

}  // namespace face
