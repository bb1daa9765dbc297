#pragma once
// What stays on the device: per stage and stream its model rows (G, the
// refinement's G and x_ref interleaved per pixel, so that they come in the
// same fetches; see FACE_BINDING_MODEL) and its biases; per SFI the pixel
// words shared by all streams. Streams are stored one after another in growable device-local
// buffers, so stream s of a stage starts at texel s · pixels · texels.

#include "backend/vulkan/growable_buffer.h"
#include "sfi/sfi_sampler.h"
#include "train/trained_face.h"

#include <cstdint>
#include <vector>

namespace face::vulkan {

// The shape of one stage, fixed by the first stream (all share the variant).
struct StageShape {
  SfiKind sfi;
  std::uint32_t params = 0;
  std::uint32_t models = 1;    // 2: G and its refinement's (LinearStage::refinement)
  std::uint32_t texels = 0;    // model texels per pixel: shaders::model_texels(params, models)
  std::uint32_t out_vec4 = 0;  // ceil(params / 4): vec4 results per slot
  std::uint32_t pixels = 0;
  std::uint32_t patches = 0;
  std::uint32_t param_first = 0;  // the stage's state entries are param_first .. + params − 1
};

class ResidentStreams {
 public:
  ResidentStreams(VulkanContext& context, std::shared_ptr<const SfiLayouts> layouts);

  // Uploads the stream's model rows and bias; returns its index.
  int add_stream(const TrainedFace& face);
  // Uploads a retrained stream's G, x_ref and bias over its old ones.
  void replace_stream(int stream, const TrainedFace& face);
  int stream_count() const { return streams_; }

  const SfiLayouts& layouts() const { return *layouts_; }
  const std::vector<StageShape>& stages() const { return stages_; }
  // The stage that samples `sfi` (each SFI is sampled by one stage: x_ref
  // lives in its model rows); throws std::invalid_argument when the variant does not use it.
  int stage_of(SfiKind sfi) const;

  const GrowableBuffer& pixels(SfiKind sfi) const { return pixels_[static_cast<int>(sfi)]; }
  const GrowableBuffer& model(int stage) const { return model_.at(stage); }
  // The stage's biases: per stream out_vec4 texels, the refinement's (if any) right after G's.
  const GrowableBuffer& bias(int stage) const { return bias_.at(stage); }
  // The stage's candidate references of a batch (FACE_BINDING_CANDIDATE).
  const GrowableBuffer& candidate(int stage) const { return candidate_.at(stage); }

  std::vector<float> download_reference(int stream, SfiKind sfi);
  // Device bytes per stream (model rows and bias; the pixel words are shared).
  std::uint64_t bytes_per_stream() const;

 private:
  void define_stages(const TrainedFace& face);
  void check_matches(const TrainedFace& face) const;
  // Writes `face`'s rows into stream slot `stream`, growing the buffers first if `grow`.
  void upload(int stream, const TrainedFace& face, bool grow);

  VulkanContext& context_;
  std::shared_ptr<const SfiLayouts> layouts_;
  std::vector<GrowableBuffer> pixels_;  // per SfiKind
  std::vector<StageShape> stages_;
  std::vector<GrowableBuffer> model_, bias_, candidate_;
  int streams_ = 0;
};

}  // namespace face::vulkan
