#include "backend/vulkan/resident_streams.h"

#include "face_interface.h"
#include "sfi/sfi_regions.h"

#include <stdexcept>
#include <string>

namespace face::vulkan {
namespace {

constexpr VkDeviceSize kTexel = 4 * sizeof(float);

// The stage's model rows for one stream, as FACE_BINDING_MODEL holds them.
std::vector<float> model_rows(const StageShape& shape, const LinearStage& stage, const std::vector<float>& reference) {
  const std::size_t stride = 4 * shape.texels;
  std::vector<float> out(shape.pixels * stride, 0.0f);
  for (std::uint32_t m = 0; m < shape.models; ++m) {
    const Eigen::MatrixXf& g = stage.model(m == 1).G;
    const std::size_t first = 4 * m * shaders::g_texels(shape.params);
    for (Eigen::Index j = 0; j < g.cols(); ++j)
      for (Eigen::Index i = 0; i < g.rows(); ++i) out[i * stride + first + j] = g(i, j);
  }
  for (std::uint32_t i = 0; i < shape.pixels; ++i) out[i * stride + stride - 1] = reference[i];
  return out;
}

// FACE_BINDING_PIXELS: one word per pixel.
std::vector<std::uint32_t> pixel_words(const SfiLayout& layout) {
  static_assert(kSfiCells <= (1 << FACE_PIXEL_CELL_BITS), "a cell index must fit its bits of the pixel word");
  const std::vector<std::uint8_t> cells = sfi_cells(layout);
  std::vector<std::uint32_t> out(layout.pixel_count());
  for (int i = 0; i < layout.pixel_count(); ++i)
    out[i] = shaders::face_pixel(static_cast<std::uint32_t>(layout.col[i]), static_cast<std::uint32_t>(layout.row[i]),
                                 cells[i], static_cast<std::uint32_t>(layout.patch_of_pixel[i]));
  return out;
}

// output_mean − input_mean·G in double (either mean may be empty: zero).
std::vector<float> padded_bias(const StageShape& shape, const cca::RegressionModel& model) {
  std::vector<float> out(4 * shape.out_vec4, 0.0f);
  for (std::uint32_t j = 0; j < shape.params; ++j) {
    double b = model.output_mean.size() ? model.output_mean[j] : 0.0;
    if (model.input_mean.size()) b -= model.input_mean.cast<double>().dot(model.G.col(j).cast<double>());
    out[j] = static_cast<float>(b);
  }
  return out;
}

void check_layout_fits(const SfiLayout& layout) {
  constexpr std::uint32_t kSide = 1u << FACE_PIXEL_COL_BITS;
  if (layout.width > int(kSide) || layout.height > int(1u << FACE_PIXEL_ROW_BITS) ||
      layout.patches.size() >= (1u << (32 - FACE_PIXEL_PATCH_SHIFT)))
    throw std::invalid_argument(layout.name + " is too large for the Vulkan backend's pixel words (" +
                                std::to_string(layout.width) + "×" + std::to_string(layout.height) + ", " +
                                std::to_string(layout.patches.size()) + " patches)");
}

}  // namespace

ResidentStreams::ResidentStreams(VulkanContext& context, std::shared_ptr<const SfiLayouts> layouts)
    : context_(context), layouts_(std::move(layouts)) {
  if (!layouts_) throw std::invalid_argument("the Vulkan backend needs the SFI layouts");
  std::vector<std::vector<std::uint32_t>> words;
  std::vector<VulkanContext::Upload> uploads;
  words.reserve(kSfiKindCount);
  for (int k = 0; k < kSfiKindCount; ++k) {
    const SfiLayout& layout = layouts_->layout[k];
    check_layout_fits(layout);
    pixels_.emplace_back(vkc::kUniformTexelBuffer, vkc::MemoryKind::kDeviceLocal, layout.name + " pixel words");
    words.push_back(pixel_words(layout));
    pixels_.back().reserve(context_, words.back().size() * sizeof(std::uint32_t), false);
  }
  for (int k = 0; k < kSfiKindCount; ++k) uploads.push_back({&pixels_[k].buffer(), 0, bytes_of(words[k])});
  context_.upload(uploads);
}

void ResidentStreams::define_stages(const TrainedFace& face) {
  if (face.stages.empty()) throw std::invalid_argument("a trained face without stages");
  for (const LinearStage& stage : face.stages) {
    const SfiLayout& layout = (*layouts_)[stage.sfi];
    const auto params = static_cast<std::uint32_t>(stage.params.size());
    if (params < 1 || params > 16)
      throw std::invalid_argument("the Vulkan backend handles 1 to 16 parameters per stage, not " +
                                  std::to_string(params));
    for (const StageShape& other : stages_)
      if (other.sfi == stage.sfi)
        throw std::invalid_argument("the Vulkan backend keeps x_ref in the model rows of the one stage that samples " +
                                    layout.name + "; this variant samples it in two stages");
    for (std::size_t k = 1; k < stage.params.size(); ++k)
      if (stage.params[k] != stage.params[0] + static_cast<int>(k))
        throw std::invalid_argument("the Vulkan backend needs each stage's state entries to be contiguous");
    const std::uint32_t models = stage.has_refinement() ? 2 : 1;
    const StageShape shape{stage.sfi, params, models, shaders::model_texels(params, models), shaders::g_texels(params),
                           static_cast<std::uint32_t>(layout.pixel_count()),
                           static_cast<std::uint32_t>(layout.patches.size()),
                           static_cast<std::uint32_t>(stage.params[0])};
    // Streams share these buffers (stream s from texel s · pixels · texels): the name says what, not whose.
    const std::string stage_name = "stage " + std::to_string(stages_.size()) + " (" + layout.name + ")";
    stages_.push_back(shape);
    model_.emplace_back(vkc::kUniformTexelBuffer | vkc::kStorageTexelBuffer, vkc::MemoryKind::kDeviceLocal,
                        stage_name + " G and x_ref, all streams");
    bias_.emplace_back(vkc::kUniformTexelBuffer, vkc::MemoryKind::kDeviceLocal, stage_name + " bias, all streams");
    candidate_.emplace_back(vkc::kStorageBuffer, vkc::MemoryKind::kDeviceLocal,
                            stage_name + " candidate x_ref, all streams");
  }
}

void ResidentStreams::check_matches(const TrainedFace& face) const {
  const auto fail = [](const std::string& why) {
    throw std::invalid_argument("all streams of a backend must use the same variant: " + why);
  };
  if (face.stages.size() != stages_.size()) fail("another number of stages");
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const LinearStage& stage = face.stages[k];
    const StageShape& shape = stages_[k];
    if (stage.sfi != shape.sfi || stage.params.size() != shape.params ||
        stage.params[0] != static_cast<int>(shape.param_first))
      fail("stage " + std::to_string(k) + " differs");
    if (stage.regression.G.rows() != shape.pixels || stage.regression.G.cols() != shape.params)
      fail("G of stage " + std::to_string(k) + " has the wrong size");
    if (stage.has_refinement() != (shape.models == 2))
      fail("stage " + std::to_string(k) + (shape.models == 2 ? " lacks" : " has") +
           " a refinement (TrackerOptions::refinement), unlike the first stream's");
    if (stage.has_refinement() &&
        (stage.refinement.G.rows() != shape.pixels || stage.refinement.G.cols() != shape.params))
      fail("the refinement's G of stage " + std::to_string(k) + " has the wrong size");
    if (face.reference[static_cast<int>(shape.sfi)].size() != shape.pixels)
      fail("x_ref of " + (*layouts_)[shape.sfi].name + " has the wrong size");
  }
}

int ResidentStreams::add_stream(const TrainedFace& face) {
  if (stages_.empty()) define_stages(face);
  check_matches(face);
  upload(streams_, face, true);
  return streams_++;
}

void ResidentStreams::replace_stream(int stream, const TrainedFace& face) {
  if (stream < 0 || stream >= streams_)
    throw std::out_of_range("no stream " + std::to_string(stream) + " in the Vulkan backend");
  check_matches(face);
  upload(stream, face, false);
}

void ResidentStreams::upload(int stream, const TrainedFace& face, bool grow) {
  const auto s = static_cast<VkDeviceSize>(stream);
  std::vector<std::vector<float>> rows;
  std::vector<std::vector<float>> biases;
  std::vector<VulkanContext::Upload> uploads;
  rows.reserve(stages_.size());
  biases.reserve(stages_.size());
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const StageShape& shape = stages_[k];
    const VkDeviceSize model_bytes = VkDeviceSize(shape.pixels) * shape.texels * kTexel;
    const VkDeviceSize bias_bytes = VkDeviceSize(shape.models) * shape.out_vec4 * kTexel;
    if (grow) {
      model_[k].reserve(context_, (s + 1) * model_bytes, true);
      bias_[k].reserve(context_, (s + 1) * bias_bytes, true);
      candidate_[k].reserve(context_, (s + 1) * shape.pixels * sizeof(float), true);
    }
    rows.push_back(model_rows(shape, face.stages[k], face.reference[static_cast<int>(shape.sfi)]));
    uploads.push_back({&model_[k].buffer(), s * model_bytes, bytes_of(rows.back())});
    biases.push_back(padded_bias(shape, face.stages[k].regression));
    if (shape.models == 2) {
      const std::vector<float> refinement = padded_bias(shape, face.stages[k].refinement);
      biases.back().insert(biases.back().end(), refinement.begin(), refinement.end());
    }
    uploads.push_back({&bias_[k].buffer(), s * bias_bytes, bytes_of(biases.back())});
  }
  context_.upload(uploads);
}

int ResidentStreams::stage_of(SfiKind sfi) const {
  for (std::size_t k = 0; k < stages_.size(); ++k)
    if (stages_[k].sfi == sfi) return static_cast<int>(k);
  throw std::invalid_argument((*layouts_)[sfi].name + " is not used by this backend's variant");
}

std::vector<float> ResidentStreams::download_reference(int stream, SfiKind sfi) {
  if (stream < 0 || stream >= streams_)
    throw std::out_of_range("no stream " + std::to_string(stream) + " in the Vulkan backend");
  if (stages_.empty()) return {};
  int stage = -1;
  for (std::size_t k = 0; k < stages_.size(); ++k)
    if (stages_[k].sfi == sfi) stage = static_cast<int>(k);
  if (stage < 0) return {};  // like the CPU backend: an SFI the variant does not use has no x_ref
  const StageShape& shape = stages_[stage];
  const std::size_t stride = 4 * shape.texels;
  std::vector<float> rows(shape.pixels * stride);
  context_.download(model_[stage].buffer(), VkDeviceSize(stream) * rows.size() * sizeof(float),
                    std::as_writable_bytes(std::span<float>(rows)));
  std::vector<float> out(shape.pixels);
  for (std::uint32_t i = 0; i < shape.pixels; ++i) out[i] = rows[i * stride + stride - 1];
  return out;
}

std::uint64_t ResidentStreams::bytes_per_stream() const {
  std::uint64_t bytes = 0;
  for (const StageShape& shape : stages_)
    bytes += (std::uint64_t(shape.pixels) * shape.texels + shape.models * shape.out_vec4) * kTexel +
             shape.pixels * sizeof(float);
  return bytes;
}

}  // namespace face::vulkan
