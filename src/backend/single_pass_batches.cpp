#include "backend/single_pass_batches.h"

#include <stdexcept>
#include <string>

namespace face {

SinglePassBatches::SinglePassBatches(std::shared_ptr<const SfiLayouts> layouts) : layouts_(std::move(layouts)) {
  if (!layouts_) throw std::invalid_argument("a backend needs the SFI layouts");
}

SinglePassBatches::Stream& SinglePassBatches::stream(int index) {
  if (index < 0) throw std::out_of_range("no stream " + std::to_string(index));
  if (static_cast<std::size_t>(index) >= streams_.size()) streams_.resize(static_cast<std::size_t>(index) + 1);
  return streams_[static_cast<std::size_t>(index)];
}

void SinglePassBatches::set_geometry(int index, const FaceGeometry& geometry, const Camera& camera,
                                     cv::Size frame_size) {
  Stream& s = stream(index);
  s.buffers.make(frame_size);
  s.geometry.emplace(geometry);
  s.camera = camera;
}

cv::Mat SinglePassBatches::frame_buffer(int index, cv::Size size) { return stream(index).buffers.next(index, size); }

void SinglePassBatches::set_frame(int index, const cv::Mat& grey) {
  take_frame(index, grey);
  Stream& s = stream(index);
  s.frame = grey;
  s.buffers.frame_set(grey);
}

void SinglePassBatches::update_references(int s, const State& b, float alpha) {
  const Stream& st = streams_[static_cast<std::size_t>(s)];
  const std::vector<int> one = {s};
  for (int k = 0; k < kSfiKindCount; ++k) {
    const auto sfi = static_cast<SfiKind>(k);
    if (trained(s).reference[k].empty()) continue;
    PatchMaps maps;
    patch_maps_at(*st.geometry, st.camera, b, (*layouts_)[sfi], maps);
    const PatchMaps* pointer = &maps;
    update_reference(sfi, one, {&pointer, 1}, alpha);
  }
}

void SinglePassBatches::submit(std::span<const FrameRequest> batch, const BatchSettings& settings) {
  if (submitted_) throw std::logic_error(name() + ": a batch is submitted before the previous one was collected");
  results_.assign(batch.size(), {});
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const FrameRequest& r = batch[i];
    Stream& st = stream(r.stream);
    if (!st.geometry) throw std::logic_error("stream " + std::to_string(r.stream) + " has no geometry (set_geometry)");
    if (st.frame.empty()) throw std::logic_error("stream " + std::to_string(r.stream) + " has no frame (set_frame)");
    if (r.commit_reference && st.last_alpha < 1.0f && !st.previous.empty()) {
      take_frame(r.stream, st.previous);
      update_references(r.stream, st.last_state, st.last_alpha);
      take_frame(r.stream, st.frame);
    }
    const std::vector<int> one = {r.stream};
    PatchMaps maps;
    std::vector<Eigen::VectorXf> delta(1);
    const State b = iterate_frame(*st.geometry, st.camera, *layouts_, trained(r.stream).stages, r.start, settings,
                                  maps, [&](StageModel model, const PatchMaps& at) -> const Eigen::VectorXf& {
                                    const PatchMaps* pointer = &at;
                                    solve(model, one, {&pointer, 1}, delta);
                                    return delta[0];
                                  });
    FrameResult& out = results_[i];
    out.state = b;
    const State& at = is_usable(b) ? b : r.start;
    patch_maps_at(*st.geometry, st.camera, at, (*layouts_)[SfiKind::kPose], maps);
    const PatchMaps* pointer = &maps;
    residual_stats(SfiKind::kPose, one, {&pointer, 1}, {&out.stats, 1});
    st.last_state = at;
    st.last_alpha = settings.alpha;
    st.previous = st.frame;
  }
  submitted_ = true;
}

std::span<const FrameResult> SinglePassBatches::collect() {
  if (!submitted_) throw std::logic_error(name() + ": collect without a submitted batch");
  submitted_ = false;
  return results_;
}

}  // namespace face
