#include "sfi/warp_avx2.h"

#include "cca/cpu_features.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

// The kernels carry their instruction set as a function attribute instead of
// this file being compiled with -mavx2: the std:: and Eigen inline functions
// instantiated here then stay plain x86-64, so the linker can never pick an
// AVX2 copy of one of them for code that runs on CPUs without AVX2.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CCA_HAS_AVX2_WARP 1
#include <immintrin.h>
#define CCA_AVX2 __attribute__((target("avx2,fma")))
#else
#define CCA_HAS_AVX2_WARP 0
#endif

namespace face {

#if CCA_HAS_AVX2_WARP
namespace {

constexpr int kLanes = 8;

// Byte j of kLaneBytes[m] is bit j of m: a lane mask as eight 0/1 bytes
// (in memory order on little-endian x86).
constexpr std::array<std::uint64_t, 256> make_lane_bytes() {
  std::array<std::uint64_t, 256> out{};
  for (int m = 0; m < 256; ++m)
    for (int j = 0; j < kLanes; ++j)
      if ((m >> j) & 1) out[m] |= std::uint64_t{1} << (8 * j);
  return out;
}
constexpr std::array<std::uint64_t, 256> kLaneBytes = make_lane_bytes();

// SFI pixels first .. first + 7, of which the first `count` exist.
struct Group {
  int first = 0, count = kLanes;
  __m256i exists;  // all ones in the lanes < count
};

CCA_AVX2 inline __m256i lane_numbers() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }

CCA_AVX2 inline Group group_at(int first, int pixel_count) {
  Group g;
  g.first = first;
  g.count = std::min(kLanes, pixel_count - first);
  g.exists = _mm256_cmpgt_epi32(_mm256_set1_epi32(g.count), lane_numbers());
  return g;
}

// The group's entries of an SFI-length array; in the last group the lanes
// past the end read as 0 without touching memory.
CCA_AVX2 inline __m256 load(const float* data, const Group& g) {
  return g.count == kLanes ? _mm256_loadu_ps(data + g.first) : _mm256_maskload_ps(data + g.first, g.exists);
}

CCA_AVX2 inline void store(float* data, const Group& g, __m256 value) {
  if (g.count == kLanes)
    _mm256_storeu_ps(data + g.first, value);
  else
    _mm256_maskstore_ps(data + g.first, g.exists, value);
}

CCA_AVX2 inline float horizontal_sum(__m256 v) {
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_movehdup_ps(s));
  return _mm_cvtss_f32(s);
}

// Where a group's pixels land in the frame, and which of them belong to a
// visible patch (u and v are 0 in the others).
struct LaneCoordinates {
  __m256 u, v, visible;
};

// Walks the patches alongside consecutive groups; patch runs are sorted
// (sfi/sfi_layout.h), so each patch is visited once or, when it straddles
// groups, once per group it touches.
class PatchCursor {
 public:
  PatchCursor(const SfiLayout& layout, const PatchMaps& maps)
      : patches_(layout.patches), table_(maps.table.data()), col_(layout.col.data()), row_(layout.row.data()) {}

  CCA_AVX2 LaneCoordinates next(const Group& g) {
    const __m256 col = load(col_, g), row = load(row_, g);
    const __m256i pixel = _mm256_add_epi32(_mm256_set1_epi32(g.first), lane_numbers());
    LaneCoordinates out{_mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps()};
    const int group_end = g.first + kLanes;
    while (next_ < patches_.size() && patches_[next_].begin < group_end) {
      const SfiPatch& patch = patches_[next_];
      const float* a = table_ + next_ * kPatchMapFloats;
      if (a[3] != 0.0f) {
        const __m256 in_patch = _mm256_castsi256_ps(
            _mm256_and_si256(_mm256_cmpgt_epi32(pixel, _mm256_set1_epi32(patch.begin - 1)),
                             _mm256_cmpgt_epi32(_mm256_set1_epi32(patch.end), pixel)));
        // (a00·col + a01·row) + a02 with rounded products and sums, exactly
        // as warp.cpp computes it: an FMA here could move a sample on the
        // frame's edge to the other side of it.
        const __m256 u = _mm256_add_ps(
            _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(a[0]), col), _mm256_mul_ps(_mm256_set1_ps(a[1]), row)),
            _mm256_set1_ps(a[2]));
        const __m256 v = _mm256_add_ps(
            _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(a[4]), col), _mm256_mul_ps(_mm256_set1_ps(a[5]), row)),
            _mm256_set1_ps(a[6]));
        out.u = _mm256_blendv_ps(out.u, u, in_patch);
        out.v = _mm256_blendv_ps(out.v, v, in_patch);
        out.visible = _mm256_or_ps(out.visible, in_patch);
      }
      if (patch.end > group_end) break;  // the patch goes on into the next group
      ++next_;
    }
    return out;
  }

 private:
  const std::vector<SfiPatch>& patches_;
  const float* table_;
  const float* col_;
  const float* row_;
  std::size_t next_ = 0;
};

// Bilinear samples with warp.cpp's validity rule and rounding.
class FrameSampler {
 public:
  explicit FrameSampler(const GreyView& frame)
      : data_(frame.data),
        width_(frame.width),
        height_(frame.height),
        stride_(static_cast<int>(frame.stride)),
        max_u_(static_cast<float>(frame.width - 1)),
        max_v_(static_cast<float>(frame.height - 1)) {}

  // The samples (0 where invalid); `valid` gets the lane mask.
  CCA_AVX2 __m256 sample(const LaneCoordinates& c, __m256& valid) const {
    const __m256 zero = _mm256_setzero_ps();
    // Ordered comparisons are false for NaN, as in the scalar test.
    valid = _mm256_and_ps(
        _mm256_and_ps(c.visible, _mm256_and_ps(_mm256_cmp_ps(c.u, zero, _CMP_GE_OQ), _mm256_cmp_ps(c.v, zero, _CMP_GE_OQ))),
        _mm256_and_ps(_mm256_cmp_ps(c.u, _mm256_set1_ps(max_u_), _CMP_LE_OQ),
                      _mm256_cmp_ps(c.v, _mm256_set1_ps(max_v_), _CMP_LE_OQ)));
    const __m256i keep = _mm256_castps_si256(valid);
    // The base pixel clamped as in warp.cpp (samples on the last row or
    // column keep a 2×2 footprint), and 0 in invalid lanes so that every
    // gather stays inside the frame.
    const __m256i u0 = _mm256_and_si256(_mm256_min_epi32(_mm256_cvttps_epi32(c.u), _mm256_set1_epi32(width_ - 2)), keep);
    const __m256i v0 = _mm256_and_si256(_mm256_min_epi32(_mm256_cvttps_epi32(c.v), _mm256_set1_epi32(height_ - 2)), keep);
    const __m256i offset = _mm256_add_epi32(_mm256_mullo_epi32(v0, _mm256_set1_epi32(stride_)), u0);
    // Top row: the taps are the low two of the four bytes read at the base.
    // Bottom row: the four bytes are read from two before the base, so that
    // they end at its right tap: reading from the base would run two bytes
    // past the frame's last pixel.
    const __m256i top = _mm256_i32gather_epi32(reinterpret_cast<const int*>(data_), offset, 1);
    const __m256i bottom = _mm256_i32gather_epi32(reinterpret_cast<const int*>(data_ + stride_ - 2), offset, 1);
    const __m256i byte = _mm256_set1_epi32(0xFF);
    const __m256 p00 = _mm256_cvtepi32_ps(_mm256_and_si256(top, byte));
    const __m256 p01 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(top, 8), byte));
    const __m256 p10 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(bottom, 16), byte));
    const __m256 p11 = _mm256_cvtepi32_ps(_mm256_srli_epi32(bottom, 24));
    const __m256 fu = _mm256_sub_ps(c.u, _mm256_cvtepi32_ps(u0));
    const __m256 fv = _mm256_sub_ps(c.v, _mm256_cvtepi32_ps(v0));
    const __m256 top_value = _mm256_add_ps(p00, _mm256_mul_ps(fu, _mm256_sub_ps(p01, p00)));
    const __m256 bottom_value = _mm256_add_ps(p10, _mm256_mul_ps(fu, _mm256_sub_ps(p11, p10)));
    const __m256 value = _mm256_mul_ps(_mm256_add_ps(top_value, _mm256_mul_ps(fv, _mm256_sub_ps(bottom_value, top_value))),
                                       _mm256_set1_ps(kWarpGreyScale));
    return _mm256_and_ps(value, valid);
  }

 private:
  const std::uint8_t* data_;
  int width_, height_, stride_;
  float max_u_, max_v_;
};

// Samples every group of the layout and hands it to visit(group, x, valid),
// x being 0 where invalid. Returns the valid count.
template <typename Visit>
CCA_AVX2 inline int for_each_group(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, Visit& visit) {
  PatchCursor cursor(layout, maps);
  const FrameSampler sampler(frame);
  const int n = layout.pixel_count();
  int valid_count = 0;
  for (int first = 0; first < n; first += kLanes) {
    const Group g = group_at(first, n);
    __m256 valid;
    const __m256 x = sampler.sample(cursor.next(g), valid);
    visit(g, x, valid);
    valid_count += __builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(valid)));
  }
  return valid_count;
}

struct StoreSamples {
  float* x;
  std::uint8_t* valid_bytes;
  CCA_AVX2 void operator()(const Group& g, __m256 samples, __m256 valid) {
    store(x, g, samples);
    const auto bits = static_cast<std::size_t>(_mm256_movemask_ps(valid));
    std::memcpy(valid_bytes + g.first, &kLaneBytes[bits], static_cast<std::size_t>(g.count));
  }
};

// r·G with one accumulator per column of G (column-major, n rows), so that
// a group costs one load and one FMA per column.
template <int P>
struct AccumulateResidualTimesG {
  const float* x_ref;
  const float* g;
  std::ptrdiff_t n;
  __m256 sum[P];
  CCA_AVX2 void operator()(const Group& grp, __m256 x, __m256 valid) {
    const __m256 r = _mm256_and_ps(_mm256_sub_ps(x, load(x_ref, grp)), valid);
    for (int k = 0; k < P; ++k) sum[k] = _mm256_fmadd_ps(r, load(g + k * n, grp), sum[k]);
  }
};

template <int P>
CCA_AVX2 int fused_kernel(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, const float* x_ref,
                          const float* g, float* r_times_g) {
  AccumulateResidualTimesG<P> visit{x_ref, g, layout.pixel_count(), {}};
  for (__m256& s : visit.sum) s = _mm256_setzero_ps();
  const int valid_count = for_each_group(layout, maps, frame, visit);
  for (int k = 0; k < P; ++k) r_times_g[k] = horizontal_sum(visit.sum[k]);
  return valid_count;
}

// α·x_ref + (1 − α)·x with rounded products and sum, as the scalar backend
// computes it, where valid; x_ref unchanged elsewhere.
struct BlendReference {
  const float* x_ref;
  float* out;  // may be x_ref itself
  float alpha;
  CCA_AVX2 void operator()(const Group& g, __m256 x, __m256 valid) {
    const __m256 old = load(x_ref, g);
    const __m256 blended = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(alpha), old),
                                         _mm256_mul_ps(_mm256_set1_ps(1.0f - alpha), x));
    store(out, g, _mm256_blendv_ps(old, blended, valid));
  }
};

using FusedKernel = int (*)(const SfiLayout&, const PatchMaps&, const GreyView&, const float*, const float*, float*);

template <int... P>
constexpr std::array<FusedKernel, sizeof...(P)> fused_kernels(std::integer_sequence<int, P...>) {
  return {&fused_kernel<P + 1>...};
}
constexpr std::array<FusedKernel, kMaxFusedParams> kFusedKernels =
    fused_kernels(std::make_integer_sequence<int, kMaxFusedParams>());

}  // namespace
#endif  // CCA_HAS_AVX2_WARP

bool avx2_warp_available() { return CCA_HAS_AVX2_WARP && cca::cpu_has_avx2_fma(); }

namespace {

void check_avx2_frame(const GreyView& frame) {
  if (!avx2_warp_available()) throw std::logic_error("the AVX2 warp was called on a CPU without AVX2 and FMA");
  check_warp_frame(frame);
  const std::int64_t last_byte = (std::int64_t{frame.height} - 1) * frame.stride + frame.width;
  if (last_byte > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument("the AVX2 warp takes frames below 2 GiB (32-bit gather offsets)");
}

}  // namespace

int warp_sfi_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, std::span<float> x,
                  std::span<std::uint8_t> valid) {
  check_avx2_frame(frame);
  check_warp_maps(layout, maps);
  check_warp_buffer(x.size(), layout, "the SFI buffer");
  check_warp_buffer(valid.size(), layout, "the mask buffer");
#if CCA_HAS_AVX2_WARP
  StoreSamples visit{x.data(), valid.data()};
  return for_each_group(layout, maps, frame, visit);
#else
  return 0;
#endif
}

int warp_blend_reference_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, float alpha,
                              std::span<float> x_ref) {
  return warp_blend_reference_avx2(layout, maps, frame, alpha, x_ref, x_ref);
}

int warp_blend_reference_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame, float alpha,
                              std::span<const float> x_ref, std::span<float> out) {
  check_avx2_frame(frame);
  check_warp_maps(layout, maps);
  check_warp_buffer(x_ref.size(), layout, "the reference SFI");
  check_warp_buffer(out.size(), layout, "the blended reference");
#if CCA_HAS_AVX2_WARP
  BlendReference visit{x_ref.data(), out.data(), alpha};
  return for_each_group(layout, maps, frame, visit);
#else
  return 0;
#endif
}

int warp_residual_times_g_avx2(const SfiLayout& layout, const PatchMaps& maps, const GreyView& frame,
                               std::span<const float> x_ref, const Eigen::MatrixXf& G, std::span<float> r_times_g) {
  check_avx2_frame(frame);
  check_warp_maps(layout, maps);
  check_warp_buffer(x_ref.size(), layout, "the reference SFI");
  check_warp_buffer(static_cast<std::size_t>(G.rows()), layout, "G's column");
  if (G.cols() < 1 || G.cols() > kMaxFusedParams || static_cast<std::size_t>(G.cols()) != r_times_g.size())
    throw std::invalid_argument("the fused warp takes G with 1 to " + std::to_string(kMaxFusedParams) +
                                " columns and an output of that length (G has " + std::to_string(G.cols()) +
                                ", the output " + std::to_string(r_times_g.size()) + ")");
#if CCA_HAS_AVX2_WARP
  return kFusedKernels[static_cast<std::size_t>(G.cols() - 1)](layout, maps, frame, x_ref.data(), G.data(),
                                                                r_times_g.data());
#else
  return 0;
#endif
}

}  // namespace face
