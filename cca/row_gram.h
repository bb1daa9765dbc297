#pragma once

// The m×m Gram A·Aᵀ of wide float data A = X − 1·μ (m×n, m ≤ n) with the
// products summed in float over blocks of kRowGramBlock columns and the
// blocks summed in double: the ridge solver's Gram (cca/ridge.h). Each block
// sum carries a relative rounding error of about √kRowGramBlock·6e-8 ≈ 7e-7
// of Σ|a_i·a_k| (worst case kRowGramBlock·6e-8 ≈ 8e-6), which the ridge's
// conditioning tolerates; the spectral route needs double (cca/spectrum.h).
//
// Two kernels with the same blocks and the same float-then-double sums,
// differing only in the order of the float additions: a portable one on
// Eigen's float product, and an AVX2 + FMA one for x86-64 CPUs that have it
// (chosen at run time), whose instruction set is a function attribute so no
// Eigen or std:: inline function is ever compiled for AVX2 (see
// src/sfi/warp_avx2.cpp for why that matters).

#include <Eigen/Core>
#include <span>

namespace cca {

// Columns summed in float before a block is added to the double result.
inline constexpr Eigen::Index kRowGramBlock = 128;

enum class RowGramKernel {
  kAuto,      // kAvx2 where available, else kPortable
  kPortable,  // Eigen's float rank update per block
  kAvx2,      // throws std::logic_error where !avx2_row_gram_available()
};

// True when this build has the AVX2 kernel (x86-64, GCC or Clang) and the CPU
// runs AVX2 and FMA.
bool avx2_row_gram_available();

// Lower triangle of A·Aᵀ (m×m, the strict upper triangle is zero), for
// μ = `mean` (n entries; pass zeros for an uncentred Gram). Throws
// std::invalid_argument when mean.size() != x.cols().
Eigen::MatrixXd row_gram_float_blocks(const Eigen::MatrixXf& x,
                                      const Eigen::RowVectorXd& mean,
                                      RowGramKernel kernel = RowGramKernel::kAuto);
// The same for the rows of A listed in `rows` (each in [0, m)), in that
// order: the Gram of A(rows, :), rows.size() square.
Eigen::MatrixXd row_gram_float_blocks(const Eigen::MatrixXf& x,
                                      const Eigen::RowVectorXd& mean,
                                      std::span<const Eigen::Index> rows,
                                      RowGramKernel kernel = RowGramKernel::kAuto);

}  // namespace cca
