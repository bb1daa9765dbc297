#include "cca/row_gram.h"

#include "cca/cpu_features.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CCA_HAS_AVX2_GRAM 1
#include <immintrin.h>
#define CCA_GRAM_AVX2 __attribute__((target("avx2,fma")))
#else
#define CCA_HAS_AVX2_GRAM 0
#endif

namespace cca {
namespace {

// The listed rows as runs of consecutive indices, so that packing a column
// copies runs instead of gathering one entry at a time (the ridge solver
// leaves out a few zero rows of an otherwise contiguous range).
struct RowRun {
  Eigen::Index first = 0, count = 0;
};

std::vector<RowRun> RunsOf(std::span<const Eigen::Index> rows) {
  std::vector<RowRun> runs;
  for (const Eigen::Index row : rows) {
    if (!runs.empty() && runs.back().first + runs.back().count == row) {
      ++runs.back().count;
    } else {
      runs.push_back({row, 1});
    }
  }
  return runs;
}

// Columns first .. first + count − 1 of A(rows, :), rounded to float once
// (as both kernels see them), column j at out + j·stride.
void CenteredBlock(const Eigen::MatrixXf& x, const Eigen::RowVectorXd& mean,
                   const std::vector<RowRun>& runs, Eigen::Index first,
                   Eigen::Index count, float* out, Eigen::Index stride) {
  for (Eigen::Index j = 0; j < count; ++j) {
    const float* column = x.col(first + j).data();
    float* packed = out + j * stride;
    const double mu = mean(first + j);
    for (const RowRun& run : runs) {
      const float* from = column + run.first;
      if (mu == 0.0) {  // uncentred (the tracker): a plain copy
        std::copy(from, from + run.count, packed);
      } else {
        for (Eigen::Index r = 0; r < run.count; ++r) {
          packed[r] = static_cast<float>(static_cast<double>(from[r]) - mu);
        }
      }
      packed += run.count;
    }
  }
}

Eigen::MatrixXd PortableGram(const Eigen::MatrixXf& x,
                             const Eigen::RowVectorXd& mean,
                             std::span<const Eigen::Index> rows) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index n = x.cols();
  const std::vector<RowRun> runs = RunsOf(rows);
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXf block(m, std::min(kRowGramBlock, n));
  Eigen::MatrixXf partial(m, m);
  for (Eigen::Index j = 0; j < n; j += kRowGramBlock) {
    const Eigen::Index count = std::min(kRowGramBlock, n - j);
    CenteredBlock(x, mean, runs, j, count, block.data(), m);
    partial.setZero();
    partial.selfadjointView<Eigen::Lower>().rankUpdate(block.leftCols(count));
    gram.triangularView<Eigen::Lower>() += partial.cast<double>();
  }
  return gram;
}

#if CCA_HAS_AVX2_GRAM

// A tile of the Gram is 16 rows (two 8-float vectors) by 6 columns: 12
// accumulators, 2 row vectors and a broadcast fill 15 of the 16 ymm
// registers. Named variables, not arrays: GCC writes an accumulator array
// back to the stack on every step.
constexpr int kTileRows = 16;
constexpr int kTileCols = 6;

CCA_GRAM_AVX2 inline void AddToDouble(__m256 sum, double* out) {
  const __m256d first = _mm256_cvtps_pd(_mm256_castps256_ps128(sum));
  const __m256d second = _mm256_cvtps_pd(_mm256_extractf128_ps(sum, 1));
  _mm256_storeu_pd(out, _mm256_add_pd(_mm256_loadu_pd(out), first));
  _mm256_storeu_pd(out + 4, _mm256_add_pd(_mm256_loadu_pd(out + 4), second));
}

// One column of a tile: (low, high) += (a_low, a_high)·p[k].
CCA_GRAM_AVX2 inline __attribute__((always_inline)) void Accumulate(
    const float* k, __m256 a_low, __m256 a_high, __m256& low, __m256& high) {
  const __m256 b = _mm256_broadcast_ss(k);
  low = _mm256_fmadd_ps(a_low, b, low);
  high = _mm256_fmadd_ps(a_high, b, high);
}

// gram(i0 .. i0+15, k0 .. k0+5) += Σ_j p_j[i]·p_j[k] over the block's `count`
// packed columns p_j (32-byte aligned, `stride` floats apart), summed in
// float, then added in double to the entries inside the size × size Gram
// (the packed rows past `size` are zero padding).
CCA_GRAM_AVX2 void Tile(const float* packed, Eigen::Index stride,
                        Eigen::Index count, Eigen::Index i0, Eigen::Index k0,
                        double* gram, Eigen::Index size) {
  __m256 l0 = _mm256_setzero_ps(), h0 = l0, l1 = l0, h1 = l0, l2 = l0, h2 = l0,
         l3 = l0, h3 = l0, l4 = l0, h4 = l0, l5 = l0, h5 = l0;
  const float* column = packed;
  for (Eigen::Index j = 0; j < count; ++j, column += stride) {
    const __m256 a_low = _mm256_load_ps(column + i0);
    const __m256 a_high = _mm256_load_ps(column + i0 + 8);
    const float* k = column + k0;
    Accumulate(k, a_low, a_high, l0, h0);
    Accumulate(k + 1, a_low, a_high, l1, h1);
    Accumulate(k + 2, a_low, a_high, l2, h2);
    Accumulate(k + 3, a_low, a_high, l3, h3);
    Accumulate(k + 4, a_low, a_high, l4, h4);
    Accumulate(k + 5, a_low, a_high, l5, h5);
  }
  double* out = gram + k0 * size + i0;
  const __m256 sums[2 * kTileCols] = {l0, h0, l1, h1, l2, h2, l3, h3, l4, h4, l5, h5};
  const Eigen::Index rows = std::min<Eigen::Index>(kTileRows, size - i0);
  const Eigen::Index cols = std::min<Eigen::Index>(kTileCols, size - k0);
  if (rows == kTileRows && cols == kTileCols) {
    for (int c = 0; c < kTileCols; ++c) {
      AddToDouble(sums[2 * c], out + c * size);
      AddToDouble(sums[2 * c + 1], out + c * size + 8);
    }
    return;
  }
  // The last row band or column tile: only the entries inside the Gram.
  alignas(32) float parts[2 * kTileCols][8];
  for (int v = 0; v < 2 * kTileCols; ++v) _mm256_store_ps(parts[v], sums[v]);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) {
      out[c * size + r] += static_cast<double>(parts[2 * c + r / 8][r % 8]);
    }
  }
}

// 32-byte aligned float storage, zero-filled.
struct AlignedFloats {
  explicit AlignedFloats(Eigen::Index size)
      : storage(new float[static_cast<std::size_t>(size) + 8]()) {
    const auto address = reinterpret_cast<std::uintptr_t>(storage.get());
    data = storage.get() + ((32 - address % 32) % 32) / sizeof(float);
  }
  std::unique_ptr<float[]> storage;
  float* data;
};

Eigen::MatrixXd Avx2Gram(const Eigen::MatrixXf& x,
                         const Eigen::RowVectorXd& mean,
                         std::span<const Eigen::Index> rows) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index n = x.cols();
  const std::vector<RowRun> runs = RunsOf(rows);
  // Packed rows padded with zeros to whole 16-row tiles plus 8, so that the
  // last 6-column tile of every row band reads inside: no masked loads; Tile
  // writes only the entries inside the m × m Gram.
  const Eigen::Index stride =
      (m + kTileRows - 1) / kTileRows * kTileRows + 8;
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(m, m);
  AlignedFloats packed(stride * std::min(kRowGramBlock, n));
  for (Eigen::Index j = 0; j < n; j += kRowGramBlock) {
    const Eigen::Index count = std::min(kRowGramBlock, n - j);
    CenteredBlock(x, mean, runs, j, count, packed.data, stride);
    for (Eigen::Index i0 = 0; i0 < m; i0 += kTileRows) {
      // Tiles left of and on the diagonal: columns 0 .. i0 + 15.
      const Eigen::Index last = std::min(i0 + kTileRows, m);
      for (Eigen::Index k0 = 0; k0 < last; k0 += kTileCols) {
        Tile(packed.data, stride, count, i0, k0, gram.data(), m);
      }
    }
  }
  // The diagonal tiles also wrote a few entries above the diagonal.
  gram.triangularView<Eigen::StrictlyUpper>().setZero();
  return gram;
}

#endif  // CCA_HAS_AVX2_GRAM

}  // namespace

bool avx2_row_gram_available() { return CCA_HAS_AVX2_GRAM && cpu_has_avx2_fma(); }

Eigen::MatrixXd row_gram_float_blocks(const Eigen::MatrixXf& x,
                                      const Eigen::RowVectorXd& mean,
                                      RowGramKernel kernel) {
  std::vector<Eigen::Index> rows(static_cast<std::size_t>(x.rows()));
  std::iota(rows.begin(), rows.end(), Eigen::Index{0});
  return row_gram_float_blocks(x, mean, rows, kernel);
}

Eigen::MatrixXd row_gram_float_blocks(const Eigen::MatrixXf& x,
                                      const Eigen::RowVectorXd& mean,
                                      std::span<const Eigen::Index> rows,
                                      RowGramKernel kernel) {
  if (mean.size() != x.cols()) {
    throw std::invalid_argument(
        "row_gram_float_blocks: mean has " + std::to_string(mean.size()) +
        " entries, the data " + std::to_string(x.cols()) + " columns");
  }
  for (const Eigen::Index row : rows) {
    if (row < 0 || row >= x.rows()) {
      throw std::invalid_argument("row_gram_float_blocks: row " +
                                  std::to_string(row) + " of " +
                                  std::to_string(x.rows()));
    }
  }
  if (kernel == RowGramKernel::kAvx2 && !avx2_row_gram_available()) {
    throw std::logic_error(
        "row_gram_float_blocks: the AVX2 kernel was asked for on a CPU "
        "without AVX2 and FMA");
  }
  const auto size = static_cast<Eigen::Index>(rows.size());
  if (size == 0 || x.cols() == 0) return Eigen::MatrixXd::Zero(size, size);
#if CCA_HAS_AVX2_GRAM
  if (kernel != RowGramKernel::kPortable && avx2_row_gram_available()) {
    return Avx2Gram(x, mean, rows);
  }
#endif
  return PortableGram(x, mean, rows);
}

}  // namespace cca
