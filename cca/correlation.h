#pragma once

// Canonical correlation analysis by Weenink's SVD method (paper eq. 6).
//
// With A1 (m×n) and A2 (m×p) the centred data, A1 = U1 D1 V1ᵀ and
// A2 = U2 D2 V2ᵀ (thin, rank-truncated, see cca/spectrum.h) and
// U1ᵀU2 = U D Vᵀ, the canonical correlations are diag(D) and
//   W1 = V1 D1⁻¹ U,   W2 = V2 D2⁻¹ V.
// The variates z1 = A1·W1 and z2 = A2·W2 then satisfy z1ᵀz1 = I, z2ᵀz2 = I
// and z1ᵀz2 = diag(ρ): unit norm rather than unit variance, as in the paper.
// When rank(A1) ≥ m − 1 (e.g. n ≫ m) the columns of U1 span every centred
// direction of the samples, so every correlation is 1 whatever A2 is.

#include <Eigen/Core>

#include "cca/options.h"

namespace cca {

struct CcaResult {
  Eigen::VectorXd correlations;  // k = min(rank1, rank2), descending, in [0, 1]
  Eigen::MatrixXd W1;            // n × k canonical basis vectors of set 1
  Eigen::MatrixXd W2;            // p × k canonical basis vectors of set 2
  int rank1 = 0;                 // numerical rank of A1
  int rank2 = 0;                 // numerical rank of A2
  Eigen::RowVectorXd mean1;      // column means removed from Q1 (0 if uncentred)
  Eigen::RowVectorXd mean2;      // column means removed from Q2 (0 if uncentred)
};

// q1: m×n, q2: m×p, one observation per row. Throws std::invalid_argument on
// mismatched or empty inputs, non-finite entries or bad options.
CcaResult canonical_correlation(const Eigen::MatrixXd& q1,
                                const Eigen::MatrixXd& q2,
                                const CorrelationOptions& options = {});

}  // namespace cca
