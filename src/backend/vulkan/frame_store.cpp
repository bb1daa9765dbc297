#include "backend/vulkan/frame_store.h"

#include <algorithm>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <optional>
#include <stdexcept>
#include <string>

namespace face::vulkan {
namespace {

std::uint64_t frame_bytes(int width, int height) { return static_cast<std::uint64_t>(width) * height; }

// Bytes between the two copies of a frame: odd, and past the first copy.
std::uint32_t pair_shift_for(std::uint64_t bytes) { return static_cast<std::uint32_t>((bytes + 1u) / 2u * 2u + 1u); }

void copy_rows(const cv::Mat& grey, std::byte* out) {
  const auto row_bytes = static_cast<std::size_t>(grey.cols);
  if (grey.isContinuous()) {
    std::memcpy(out, grey.data, row_bytes * grey.rows);
    return;
  }
  for (int r = 0; r < grey.rows; ++r) std::memcpy(out + row_bytes * r, grey.ptr(r), row_bytes);
}

// One row of quads: q[x] = a[x] | a[x+1] << 8 | b[x] << 16 | b[x+1] << 24 for x < n,
// where a and b are rows y and y+1 of n + 1 pixels.
void quad_row(const std::uint8_t* a, const std::uint8_t* b, std::uint32_t* q, int n) {
  int x = 0;
#if defined(__SSE2__)
  for (; x + 16 <= n; x += 16) {  // reads a[x .. x+16], b[x .. x+16]: inside the rows
    const __m128i a0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + x));
    const __m128i a1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + x + 1));
    const __m128i b0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + x));
    const __m128i b1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + x + 1));
    const __m128i top_lo = _mm_unpacklo_epi8(a0, a1), top_hi = _mm_unpackhi_epi8(a0, a1);
    const __m128i bottom_lo = _mm_unpacklo_epi8(b0, b1), bottom_hi = _mm_unpackhi_epi8(b0, b1);
    auto* out = reinterpret_cast<__m128i*>(q + x);
    _mm_storeu_si128(out + 0, _mm_unpacklo_epi16(top_lo, bottom_lo));
    _mm_storeu_si128(out + 1, _mm_unpackhi_epi16(top_lo, bottom_lo));
    _mm_storeu_si128(out + 2, _mm_unpacklo_epi16(top_hi, bottom_hi));
    _mm_storeu_si128(out + 3, _mm_unpackhi_epi16(top_hi, bottom_hi));
  }
#endif
  for (; x < n; ++x)
    q[x] = std::uint32_t(a[x]) | std::uint32_t(a[x + 1]) << 8 | std::uint32_t(b[x]) << 16 |
           std::uint32_t(b[x + 1]) << 24;
}

// quad[y·w + x] for x < w−1, y < h−1: all a bilinear sample with base
// (x, y) needs. The last row and column are never a base (the warp clamps
// it to w−2, h−2) and stay unwritten.
void build_quads(const cv::Mat& grey, std::byte* out) {
  const int w = grey.cols;
  for (int y = 0; y + 1 < grey.rows; ++y)
    quad_row(grey.ptr<std::uint8_t>(y), grey.ptr<std::uint8_t>(y + 1),
             reinterpret_cast<std::uint32_t*>(out) + static_cast<std::size_t>(y) * w, w - 1);
}

}  // namespace

FrameStore::FrameStore(FrameLayout layout)
    : layout_(layout), buffer_(vkc::kUniformTexelBuffer, vkc::MemoryKind::kHostVisible, "face frames") {
  if (layout == FrameLayout::kAuto) throw std::invalid_argument("the frame store needs a chosen layout");
}

VkFormat FrameStore::texel_format() const {
  switch (layout_) {
    case FrameLayout::kPairs: return VK_FORMAT_R8G8_UNORM;
    case FrameLayout::kQuads: return VK_FORMAT_R8G8B8A8_UNORM;  // read through FACE_BINDING_FRAME_WORDS
    default: return VK_FORMAT_R8_UNORM;
  }
}

void FrameStore::add_stream() { frames_.emplace_back(); }

namespace {

void check_frame_size(int cols, int rows) {
  if (cols < 2 || rows < 2 || cols > 0xFFFF || rows > 0xFFFF)
    throw std::invalid_argument("frame of " + std::to_string(cols) + "×" + std::to_string(rows) +
                                " pixels: the Vulkan backend needs 2 to 65535 pixels on each side");
}

}  // namespace

void FrameStore::set(int stream, const cv::Mat& grey) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("the tracker needs 8-bit grey frames");
  check_frame_size(grey.cols, grey.rows);
  Frame& frame = frames_.at(stream);
  if (grey.cols != frame.width || grey.rows != frame.height) {
    frame.width = grey.cols;
    frame.height = grey.rows;
    frame.placed = false;  // regions of the new size at the next flush
  }
  frame.grey = grey;
  frame.dirty = true;
}

cv::Mat FrameStore::next_buffer(VulkanContext& context, int stream, cv::Size size) {
  check_frame_size(size.width, size.height);
  Frame& frame = frames_.at(stream);
  if (size.width != frame.width || size.height != frame.height) {
    frame.grey.release();  // a frame of the old size is no longer the stream's
    frame.dirty = false;
    frame.width = size.width;
    frame.height = size.height;
    frame.placed = false;
  }
  if (!frame.placed) place(context, frame);
  if (layout_ == FrameLayout::kBytes) {
    frame.handed_out = buffer_.generation();
    return cv::Mat(size, CV_8UC1, region_data(frame, frame.next()));
  }
  cv::Mat& host = frame.host[frame.next()];
  host.create(size, CV_8UC1);
  return host;
}

std::uint64_t FrameStore::region_bytes(int width, int height) const {
  const std::uint64_t bytes = frame_bytes(width, height);
  switch (layout_) {
    case FrameLayout::kPairs: return bytes == 0 ? 0 : pair_shift_for(bytes) + bytes;
    case FrameLayout::kQuads: return 4 * bytes;
    default: return bytes;
  }
}

std::uint8_t* FrameStore::region_data(const Frame& frame, int region) const {
  return reinterpret_cast<std::uint8_t*>(buffer_.buffer().bytes().data() + frame.offset[region]);
}

void FrameStore::copy_in(Frame& frame, int region) const {
  std::byte* base = buffer_.buffer().bytes().data() + frame.offset[region];
  if (layout_ == FrameLayout::kQuads) {
    build_quads(frame.grey, base);
  } else {
    copy_rows(frame.grey, base);
    if (layout_ == FrameLayout::kPairs) copy_rows(frame.grey, base + frame.pair_shift);
  }
}

void FrameStore::place(VulkanContext& context, Frame& frame) {
  const std::uint64_t region = (region_bytes(frame.width, frame.height) + 3u) / 4u * 4u;  // pairs need even bases
  if (end_ + 2 * region > 0xFFFFFFFFull) throw std::length_error("the streams' frames need more than 4 GiB");
  frame.pair_shift = layout_ == FrameLayout::kPairs ? pair_shift_for(frame_bytes(frame.width, frame.height)) : 0u;
  frame.offset = {end_, end_ + region};
  end_ += 2 * region;
  frame.current = -1;
  frame.dirty = !frame.grey.empty();  // set at this size before it had regions
  frame.placed = true;
  grow(context);
}

void FrameStore::grow(VulkanContext& context) {
  const std::uint64_t generation = buffer_.generation();
  std::optional<vkc::Buffer> old = buffer_.grow(context, std::max<std::uint64_t>(end_, 4));
  if (!old) return;
  // Only the current regions: nobody writes them (next_buffer() hands out
  // the others, which a decoder may be filling now), and a batch or single
  // pass may read them again without a new set().
  const std::byte* from = old->bytes().data();
  std::byte* to = buffer_.buffer().bytes().data();
  for (Frame& f : frames_) {
    if (!f.placed || f.current < 0 || f.dirty) continue;
    const std::uint64_t offset = f.offset[f.current];
    std::memcpy(to + offset, from + offset, region_bytes(f.width, f.height));
    if (layout_ == FrameLayout::kBytes) f.grey = cv::Mat(f.height, f.width, CV_8UC1, to + offset);
  }
  // Frames set but not flushed yet may lie in the old buffer (decoded in
  // place): they are copied from there at the flush, and then it goes.
  outgrown_.push_back({generation, std::move(*old)});
}

void FrameStore::release_outgrown() {
  std::erase_if(outgrown_, [&](const Outgrown& o) {
    return std::none_of(frames_.begin(), frames_.end(), [&](const Frame& f) { return f.handed_out == o.generation; });
  });
}

void FrameStore::flush(VulkanContext& context) {
  for (Frame& f : frames_)
    if (f.dirty && !f.placed) place(context, f);
  for (Frame& f : frames_) {
    if (!f.dirty) continue;
    const int region = f.next();
    // Decoded in place (next_buffer): already where the batch reads it.
    const bool in_place = layout_ == FrameLayout::kBytes && f.grey.data == region_data(f, region) &&
                          f.grey.isContinuous();
    if (!in_place) copy_in(f, region);
    if (layout_ == FrameLayout::kBytes) f.grey = cv::Mat(f.height, f.width, CV_8UC1, region_data(f, region));
    f.current = region;
    f.dirty = false;
    f.handed_out = 0;
  }
}

std::uint64_t FrameStore::bytes(int stream) const {
  const Frame& f = frames_.at(stream);
  return f.placed ? 2 * region_bytes(f.width, f.height) : 0;
}

shaders::FaceSlot FrameStore::slot(int stream) const {
  const Frame& f = frames_.at(stream);
  if (f.grey.empty() || !f.placed || f.current < 0 || f.dirty)
    throw std::logic_error("stream " + std::to_string(stream) + " has no frame on the device (set_frame, then flush)");
  const std::uint64_t offset = f.offset[f.current];
  const auto base = static_cast<std::uint32_t>(layout_ == FrameLayout::kQuads ? offset / 4 : offset);
  return {base, static_cast<std::uint32_t>(f.width) | static_cast<std::uint32_t>(f.height) << 16, f.pair_shift, 0u};
}

}  // namespace face::vulkan
