#pragma once

// Truncated thin SVDs through the Gram matrix of the short side.
//
// Why the Gram route: the tracker's data matrices are m×n with m (training
// states, 200–800) ≪ n (pixels, 2400–7000). A·Aᵀ costs n·m² flops as a
// symmetric rank update and its m×m eigendecomposition is cheap, and no n×n
// matrix is ever formed. Measured for 317×6912 (one core, Release, default
// -march, best-of-3 CPU time): Gram 45 ms + SelfAdjointEigenSolver 25–34 ms,
// against 105 ms HouseholderQR of Aᵀ + 37 ms SVD of R (before applying Q) and
// 830 ms BDCSVD of Aᵀ.
//
// Why it is accurate enough: the computed Gram eigenvalues carry an absolute
// error of about c·ε·σ_max² (ε = 2.2e-16), so σ_i has a relative error of
// about c·ε·(σ_max/σ_i)² and nothing below ≈ √(c·ε)·σ_max ≈ 1e-7·σ_max can be
// told from zero; hence kGramToleranceFloor and the default tolerance 1e-6,
// where σ is still good to ~1e-4. The tracker's inputs are float, whose
// rounding (6e-8 per entry) already buries those directions, and a regression
// wants them cut or damped anyway. The short-side vectors come from the
// symmetric eigensolver and are orthonormal to ε; the long-side ones,
// A·x·σ⁻¹, lose orthogonality as ε·(σ_max/σ_i)².

#include <Eigen/Core>

namespace cca {

// A ≈ U·diag(sigma)·Vᵀ restricted to the singular values kept.
struct ThinSvd {
  Eigen::MatrixXd U;      // rows(A) × rank, orthonormal columns
  Eigen::VectorXd sigma;  // rank, descending, all > 0
  Eigen::MatrixXd V;      // cols(A) × rank
};

// Eigenvectors and square-rooted eigenvalues of a Gram matrix B·Bᵀ: B's left
// singular vectors and singular values, descending.
struct GramSpectrum {
  Eigen::MatrixXd vectors;  // size × rank
  Eigen::VectorXd sigma;    // rank, descending, all > 0
};

// Reads only the lower triangle of `gram`. Keeps σ ≥ t·σ_max with
// t = max(relative_tolerance, kGramToleranceFloor); an all-zero Gram has rank 0.
GramSpectrum spectrum_from_gram(const Eigen::MatrixXd& gram,
                                double relative_tolerance);

// Thin SVD through the Gram matrix of the short side of `a`.
ThinSvd thin_svd(const Eigen::MatrixXd& a, double relative_tolerance);

// Number of leading values of `sigma` (descending) that hold `energy_kept` of
// Σσ², then capped at max_rank (0 = no cap).
Eigen::Index truncated_rank(const Eigen::VectorXd& sigma, double energy_kept,
                            int max_rank);

}  // namespace cca
