#include "backend/cpu_backend.h"

#include "backend/host_frames.h"
#include "sfi/warp_avx2.h"

#include <stdexcept>
#include <utility>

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
  for (int k = 0; k < kSfiKindCount; ++k) cells_[k] = sfi_cells(layouts_->layout[k]);
  scratch_.resize(static_cast<std::size_t>(pool_.workers()));
}

std::string CpuBackend::name() const {
  const int n = threads();
  return std::string("cpu (") + (simd_ ? "avx2" : "scalar") + ", " + std::to_string(n) + (n == 1 ? " thread)" : " threads)");
}

CpuBackend::Stream CpuBackend::make_stream(const TrainedFace& face) {
  Stream s;
  s.face = face;
  for (const LinearStage& stage : face.stages) {
    s.bias.push_back(stage.regression.bias().transpose());
    s.refinement_bias.push_back(stage.has_refinement() ? stage.refinement.bias().transpose() : Eigen::VectorXf());
  }
  return s;
}

int CpuBackend::add_stream(const TrainedFace& face) {
  streams_.push_back(make_stream(face));
  return static_cast<int>(streams_.size()) - 1;
}

void CpuBackend::replace_stream(int index, const TrainedFace& face) {
  Stream& s = stream(index);
  Stream fresh = make_stream(face);
  fresh.frame = s.frame;
  fresh.geometry = std::move(s.geometry);
  fresh.camera = s.camera;
  fresh.frame_buffers = s.frame_buffers;
  s = std::move(fresh);  // the old candidate references go: they belong to the old model
}

void CpuBackend::set_geometry(int index, const FaceGeometry& geometry, const Camera& camera, cv::Size frame_size) {
  Stream& s = stream(index);
  s.frame_buffers.make(frame_size);
  s.geometry.emplace(geometry);
  s.camera = camera;
}

cv::Mat CpuBackend::frame_buffer(int index, cv::Size size) {
  return stream(index).frame_buffers.next(index, size);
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
  Stream& s = stream(index);
  s.frame = grey;
  s.frame_buffers.frame_set(grey);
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
  if (simd_) return warp_sfi_avx2(layout, maps, grey_view(s.frame), scratch.sample, scratch.valid);
  return warp_sfi(layout, maps, grey_view(s.frame), scratch.sample, scratch.valid);
}

void CpuBackend::solve_one(const Stream& s, StageModel which, const PatchMaps& maps, Scratch& scratch,
                           Eigen::VectorXf& delta) const {
  const LinearStage& stage = solved_stage(s.face, which);
  const SfiLayout& layout = (*layouts_)[stage.sfi];
  const std::vector<float>& reference = s.face.reference[static_cast<int>(stage.sfi)];
  const cca::RegressionModel& model = stage.model(which.refinement);
  const Eigen::MatrixXf& G = model.G;
  if (simd_ && G.cols() <= kMaxFusedParams) {
    delta.resize(G.cols());
    warp_residual_times_g_avx2(layout, maps, grey_view(s.frame), reference, G,
                               std::span<float>(delta.data(), static_cast<std::size_t>(delta.size())));
    delta += (which.refinement ? s.refinement_bias : s.bias)[static_cast<std::size_t>(which.stage)];
    return;
  }
  const int n = layout.pixel_count();
  scratch.sample.resize(n);
  scratch.residual.resize(n);
  warp_residual(layout, maps, grey_view(s.frame), reference, scratch.sample, scratch.residual);
  delta = model.predict(Eigen::Map<const Eigen::RowVectorXf>(scratch.residual.data(), n)).transpose();
}

ResidualStats CpuBackend::stats_one(const Stream& s, SfiKind sfi, const PatchMaps& maps, Scratch& scratch) const {
  check_uses(s, sfi);
  const auto& reference = s.face.reference[static_cast<int>(sfi)];
  const std::vector<std::uint8_t>& cells = cells_[static_cast<int>(sfi)];
  sample(s, sfi, maps, scratch);
  ResidualStats out;
  for (size_t k = 0; k < reference.size(); ++k)
    if (scratch.valid[k]) out.add(cells[k], scratch.sample[k] - reference[k], reference[k]);
  return out;
}

void CpuBackend::blend_one(const Stream& s, SfiKind sfi, const PatchMaps& maps, float alpha, Scratch& scratch,
                           std::span<const float> reference, std::span<float> out) const {
  check_uses(s, sfi);
  if (simd_) {
    warp_blend_reference_avx2((*layouts_)[sfi], maps, grey_view(s.frame), alpha, reference, out);
    return;
  }
  sample(s, sfi, maps, scratch);
  for (size_t k = 0; k < reference.size(); ++k)
    out[k] = scratch.valid[k] ? alpha * reference[k] + (1.0f - alpha) * scratch.sample[k] : reference[k];
}

void CpuBackend::solve(StageModel model, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                       std::span<Eigen::VectorXf> deltas) {
  check_batch(streams.size(), maps.size(), deltas.size(), "solve");
  for_each_item(streams.size(), [&](std::size_t i, Scratch& scratch) {
    solve_one(stream(streams[i]), model, *maps[i], scratch, deltas[i]);
  });
}

void CpuBackend::residual_stats(SfiKind sfi, std::span<const int> streams, std::span<const PatchMaps* const> maps,
                                std::span<ResidualStats> stats) {
  check_batch(streams.size(), maps.size(), stats.size(), "residual_stats");
  for_each_item(streams.size(), [&](std::size_t i, Scratch& scratch) {
    stats[i] = stats_one(stream(streams[i]), sfi, *maps[i], scratch);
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
    std::vector<float>& reference = s.face.reference[static_cast<int>(sfi)];
    blend_one(s, sfi, *maps[i], alpha, scratch, reference, reference);
  });
}

std::vector<float> CpuBackend::reference(int index, SfiKind sfi) const {
  return stream(index).face.reference[static_cast<int>(sfi)];
}

FrameResult CpuBackend::track_one(Stream& s, const FrameRequest& request, const BatchSettings& settings,
                                  Scratch& scratch) const {
  if (request.commit_reference && s.has_candidate) std::swap(s.face.reference, s.candidate);
  s.has_candidate = false;
  const FaceGeometry& geometry = *s.geometry;
  const State b = iterate_frame(geometry, s.camera, *layouts_, s.face.stages, request.start, settings, scratch.maps,
                                [&](StageModel model, const PatchMaps& maps) -> const Eigen::VectorXf& {
                                  solve_one(s, model, maps, scratch, scratch.delta);
                                  return scratch.delta;
                                });
  FrameResult result;
  result.state = b;
  // A numeric fault: the residual is measured at the start instead.
  const State& at = is_usable(b) ? b : request.start;
  // The mesh is posed once at `at` for the statistics and every candidate.
  geometry.vertices_in_camera(at, scratch.vertices);
  compute_patch_maps((*layouts_)[SfiKind::kPose], scratch.vertices, s.camera, scratch.maps);
  result.stats = stats_one(s, SfiKind::kPose, scratch.maps, scratch);
  if (settings.alpha < 1.0f) {
    for (int sfi = 0; sfi < kSfiKindCount; ++sfi) {
      if (s.face.reference[sfi].empty()) continue;
      const auto kind = static_cast<SfiKind>(sfi);
      if (kind != SfiKind::kPose) compute_patch_maps((*layouts_)[kind], scratch.vertices, s.camera, scratch.maps);
      s.candidate[sfi].resize(s.face.reference[sfi].size());
      blend_one(s, kind, scratch.maps, settings.alpha, scratch, s.face.reference[sfi], s.candidate[sfi]);
    }
    s.has_candidate = true;
  }
  return result;
}

void CpuBackend::submit(std::span<const FrameRequest> batch, const BatchSettings& settings) {
  if (submitted_) throw std::logic_error("CpuBackend::submit: the previous batch was not collected");
  if (settings.iterations < 0) throw std::invalid_argument("a batch needs iterations ≥ 0");
  std::vector<bool> listed(streams_.size(), false);
  for (const FrameRequest& r : batch) {
    Stream& s = stream(r.stream);
    if (listed[static_cast<std::size_t>(r.stream)])
      throw std::invalid_argument("stream " + std::to_string(r.stream) + " is listed twice in one batch");
    listed[static_cast<std::size_t>(r.stream)] = true;
    if (!s.geometry) throw std::logic_error("stream " + std::to_string(r.stream) + " has no geometry (set_geometry)");
    if (s.frame.empty()) throw std::logic_error("stream " + std::to_string(r.stream) + " has no frame (set_frame)");
  }
  results_.resize(batch.size());
  for_each_item(batch.size(), [&](std::size_t i, Scratch& scratch) {
    results_[i] = track_one(stream(batch[i].stream), batch[i], settings, scratch);
  });
  submitted_ = true;
}

std::span<const FrameResult> CpuBackend::collect() {
  if (!submitted_) throw std::logic_error("CpuBackend::collect without a submitted batch");
  submitted_ = false;
  return results_;
}

}  // namespace face
