#include "backend/cpu_backend.h"

#include "sfi/warp_avx2.h"

#include <stdexcept>

namespace face {
namespace {

void check_batch(std::size_t streams, std::size_t maps, std::size_t outputs, const char* call) {
  if (maps != streams || outputs != streams)
    throw std::invalid_argument(std::string("CpuBackend::") + call + " got " + std::to_string(streams) + " streams, " +
                                std::to_string(maps) + " patch maps and " + std::to_string(outputs) + " outputs");
}

}  // namespace

CpuBackend::CpuBackend(std::shared_ptr<const SfiLayouts> layouts, const CpuBackendOptions& options)
    : layouts_(std::move(layouts)), simd_(options.resolved_simd()), pool_(options.resolved_threads()) {
  if (!layouts_) throw std::invalid_argument("the CPU backend needs the SFI layouts");
  scratch_.resize(static_cast<std::size_t>(pool_.workers()));
}

std::string CpuBackend::name() const {
  const int n = threads();
  return std::string("cpu (") + (simd_ ? "avx2" : "scalar") + ", " + std::to_string(n) + (n == 1 ? " thread)" : " threads)");
}

CpuBackend::Stream CpuBackend::make_stream(const TrainedFace& face) {
  Stream s{face, {}, {}};
  for (const LinearStage& stage : face.stages) s.bias.push_back(stage.regression.bias().transpose());
  return s;
}

int CpuBackend::add_stream(const TrainedFace& face) {
  streams_.push_back(make_stream(face));
  return static_cast<int>(streams_.size()) - 1;
}

void CpuBackend::replace_stream(int index, const TrainedFace& face) {
  Stream& s = stream(index);
  cv::Mat frame = s.frame;
  s = make_stream(face);
  s.frame = frame;
}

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

template <typename Body>
void CpuBackend::for_each_item(std::size_t count, const Body& body) {
  pool_.run(count, [&](int worker, std::size_t begin, std::size_t end) {
    Scratch& scratch = scratch_[static_cast<std::size_t>(worker)];
    for (std::size_t i = begin; i < end; ++i) body(i, scratch);
  });
}

void CpuBackend::check_uses(const Stream& s, SfiKind sfi) const {
  if (s.face.reference[static_cast<int>(sfi)].empty())
    throw std::invalid_argument((*layouts_)[sfi].name + " is not used by this stream's variant");
}

int CpuBackend::sample(const Stream& s, SfiKind sfi, const PatchMaps& maps, Scratch& scratch) const {
  const SfiLayout& layout = (*layouts_)[sfi];
  scratch.sample.resize(layout.pixel_count());
  scratch.valid.resize(layout.pixel_count());
  return warp_sfi(layout, maps, grey_view(s.frame), scratch.sample, scratch.valid);
}

void CpuBackend::solve_one(const Stream& s, int stage_index, const PatchMaps& maps, Scratch& scratch,
                           Eigen::VectorXf& delta) const {
  const LinearStage& stage = s.face.stages.at(stage_index);
  const SfiLayout& layout = (*layouts_)[stage.sfi];
  const std::vector<float>& reference = s.face.reference[static_cast<int>(stage.sfi)];
  const Eigen::MatrixXf& G = stage.regression.G;
  if (simd_ && G.cols() <= kMaxFusedParams) {
    delta.resize(G.cols());
    warp_residual_times_g_avx2(layout, maps, grey_view(s.frame), reference, G,
                               std::span<float>(delta.data(), static_cast<std::size_t>(delta.size())));
    delta += s.bias[static_cast<std::size_t>(stage_index)];
    return;
  }
  const int n = layout.pixel_count();
  scratch.sample.resize(n);
  scratch.residual.resize(n);
  warp_residual(layout, maps, grey_view(s.frame), reference, scratch.sample, scratch.residual);
  delta = stage.regression.predict(Eigen::Map<const Eigen::RowVectorXf>(scratch.residual.data(), n)).transpose();
}

void CpuBackend::solve(int stage_index, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                       std::span<Eigen::VectorXf> deltas) {
  check_batch(streams.size(), maps.size(), deltas.size(), "solve");
  for_each_item(streams.size(), [&](std::size_t i, Scratch& scratch) {
    solve_one(stream(streams[i]), stage_index, *maps[i], scratch, deltas[i]);
  });
}

void CpuBackend::residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                std::span<ResidualStats> stats) {
  check_batch(streams.size(), maps.size(), stats.size(), "residual_stats");
  for_each_item(streams.size(), [&](std::size_t i, Scratch& scratch) {
    const Stream& s = stream(streams[i]);
    check_uses(s, sfi);
    const auto& reference = s.face.reference[static_cast<int>(sfi)];
    if (simd_) {
      const ResidualSums sums = warp_residual_sums_avx2((*layouts_)[sfi], *maps[i], grey_view(s.frame), reference);
      stats[i] = {sums.valid, sums.residual_sq, sums.reference_sum, sums.reference_sq};
      return;
    }
    ResidualStats out;
    out.valid = sample(s, sfi, *maps[i], scratch);
    for (size_t k = 0; k < reference.size(); ++k) {
      if (!scratch.valid[k]) continue;
      const double e = scratch.sample[k] - reference[k];
      out.residual_sq += e * e;
      out.reference_sum += reference[k];
      out.reference_sq += double(reference[k]) * reference[k];
    }
    stats[i] = out;
  });
}

void CpuBackend::update_reference(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                  float alpha) {
  check_batch(streams.size(), maps.size(), streams.size(), "update_reference");
  // Workers write the references, so a stream listed twice would be a data race.
  std::vector<bool> listed(streams_.size(), false);
  for (int index : streams) {
    stream(index);  // checks the index
    if (listed[static_cast<std::size_t>(index)])
      throw std::invalid_argument("stream " + std::to_string(index) + " is listed twice in one update_reference");
    listed[static_cast<std::size_t>(index)] = true;
  }
  for_each_item(streams.size(), [&](std::size_t i, Scratch& scratch) {
    Stream& s = stream(streams[i]);
    check_uses(s, sfi);
    auto& reference = s.face.reference[static_cast<int>(sfi)];
    if (simd_) {
      warp_blend_reference_avx2((*layouts_)[sfi], *maps[i], grey_view(s.frame), alpha, reference);
      return;
    }
    sample(s, sfi, *maps[i], scratch);
    for (size_t k = 0; k < reference.size(); ++k)
      if (scratch.valid[k]) reference[k] = alpha * reference[k] + (1.0f - alpha) * scratch.sample[k];
  });
}

std::vector<float> CpuBackend::reference(int index, SfiKind sfi) const {
  return stream(index).face.reference[static_cast<int>(sfi)];
}

}  // namespace face
