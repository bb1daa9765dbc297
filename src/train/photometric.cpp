#include "train/photometric.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>
#include <string>

namespace face {
namespace {

constexpr int kMaxBasis = 6;

// Band of the kRegions basis: 0 left, 1 middle, 2 right.
int band_of(float u) { return u < -1.0f / 3.0f ? 0 : (u > 1.0f / 3.0f ? 2 : 1); }

int basis_size(PhotometricBasis basis) {
  switch (basis) {
    case PhotometricBasis::kNone: return 0;
    case PhotometricBasis::kGainOffset: return 2;
    case PhotometricBasis::kGradient: return 6;
    case PhotometricBasis::kSideGradient: return 4;
    case PhotometricBasis::kRegions: return 6;
  }
  throw std::invalid_argument("unknown photometric basis");
}

// The basis images at pixel i.
void basis_at(PhotometricBasis basis, const SfiPhotometry& p, std::span<const float> x_ref, std::size_t i,
              std::array<double, kMaxBasis>& b) {
  const double x = x_ref[i], u = p.u[i], v = p.v[i];
  switch (basis) {
    case PhotometricBasis::kNone: return;
    case PhotometricBasis::kGainOffset: b[0] = 1.0, b[1] = x; return;
    case PhotometricBasis::kGradient: b = {1.0, u, v, x, u * x, v * x}; return;
    case PhotometricBasis::kSideGradient: b = {1.0, u, x, u * x, 0.0, 0.0}; return;
    case PhotometricBasis::kRegions: {
      b.fill(0.0);
      const int band = band_of(p.u[i]);
      b[2 * band] = 1.0;
      b[2 * band + 1] = x;
      return;
    }
  }
}

void check_sizes(const SfiPhotometry& p, std::size_t x_ref, std::size_t other, const char* what) {
  if (p.u.size() != x_ref || p.v.size() != x_ref || other != x_ref)
    throw std::invalid_argument(std::string("photometry: ") + what + " sizes disagree with the SFI's (" +
                                std::to_string(p.u.size()) + " pixels, x_ref " + std::to_string(x_ref) + ", " +
                                std::to_string(other) + ")");
}

}  // namespace

PhotometricBasis parse_photometric_basis(std::string_view name) {
  if (name == "none") return PhotometricBasis::kNone;
  if (name == "gain") return PhotometricBasis::kGainOffset;
  if (name == "gradient") return PhotometricBasis::kGradient;
  if (name == "side-gradient") return PhotometricBasis::kSideGradient;
  if (name == "regions") return PhotometricBasis::kRegions;
  throw std::invalid_argument("photometric basis must be none, gain, gradient, side-gradient or regions (got '" +
                              std::string(name) + "')");
}

std::string_view photometric_basis_name(PhotometricBasis basis) {
  switch (basis) {
    case PhotometricBasis::kNone: return "none";
    case PhotometricBasis::kGainOffset: return "gain";
    case PhotometricBasis::kGradient: return "gradient";
    case PhotometricBasis::kSideGradient: return "side-gradient";
    case PhotometricBasis::kRegions: return "regions";
  }
  throw std::invalid_argument("unknown photometric basis");
}

void PhotometricOptions::Check() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("photometric option " + what); };
  if (augment_states < 0 || augment_states > 5000) fail("augment_states must be in 0..5000");
  if (augment_states > 0 && augment_basis == PhotometricBasis::kNone) fail("augment_basis must not be none");
  if (!(augment_gain >= 0.0f && augment_gain < 1.0f)) fail("augment_gain must be in [0, 1)");
  if (!(augment_offset >= 0.0f && augment_offset <= 0.5f)) fail("augment_offset must be in [0, 0.5]");
  if (!(augment_gradient >= 0.0f && augment_gradient < 1.0f)) fail("augment_gradient must be in [0, 1)");
  basis_size(normalize);
}

PhotometricBasis basis_for(PhotometricBasis basis, SfiKind sfi) {
  if (sfi == SfiKind::kPose) return basis;
  if (basis == PhotometricBasis::kGradient) return PhotometricBasis::kSideGradient;
  if (basis == PhotometricBasis::kRegions) return PhotometricBasis::kGainOffset;
  return basis;
}

SfiPhotometry SfiPhotometry::build(const SfiLayout& layout, const CandideModel& model) {
  if (model.vertices.empty()) throw std::invalid_argument("photometry needs a model with vertices");
  Eigen::Vector3f lo = model.vertices[0], hi = lo;
  for (const Vec3& p : model.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3f mid = 0.5f * (lo + hi), half = (0.5f * (hi - lo)).cwiseMax(1e-6f);
  SfiPhotometry out;
  const int n = layout.pixel_count();
  out.u.resize(n);
  out.v.resize(n);
  for (int i = 0; i < n; ++i) {
    const SfiPatch& patch = layout.patches.at(layout.patch_of_pixel[i]);
    const Eigen::Vector3d bary = patch.bary_from_sfi * Eigen::Vector3d(layout.col[i], layout.row[i], 1.0);
    const auto& tri = layout.triangles.at(patch.triangle);
    Eigen::Vector3f point = Eigen::Vector3f::Zero();
    for (int k = 0; k < 3; ++k) point += static_cast<float>(bary[k]) * model.vertices.at(tri[k]);
    out.u[i] = (point.x() - mid.x()) / half.x();
    out.v[i] = (point.y() - mid.y()) / half.y();
  }
  return out;
}

void project_out_brightness(PhotometricBasis basis, const SfiPhotometry& photometry, std::span<const float> x_ref,
                            std::span<const std::uint8_t> valid, std::span<float> r) {
  const int k = basis_size(basis);
  if (k == 0) return;
  check_sizes(photometry, x_ref.size(), valid.size(), "valid mask");
  check_sizes(photometry, x_ref.size(), r.size(), "residual");
  Eigen::Matrix<double, kMaxBasis, kMaxBasis> btb = Eigen::Matrix<double, kMaxBasis, kMaxBasis>::Zero();
  Eigen::Matrix<double, kMaxBasis, 1> btr = Eigen::Matrix<double, kMaxBasis, 1>::Zero();
  std::array<double, kMaxBasis> b{};
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!valid[i]) continue;
    basis_at(basis, photometry, x_ref, i, b);
    for (int a = 0; a < k; ++a) {
      btr[a] += b[a] * r[i];
      for (int c = 0; c <= a; ++c) btb(a, c) += b[a] * b[c];
    }
  }
  const Eigen::MatrixXd gram = btb.topLeftCorner(k, k).selfadjointView<Eigen::Lower>();
  // A tiny ridge: a band without valid pixels has an all-zero basis image.
  const double ridge = 1e-9 * std::max(gram.trace() / k, 1e-12);
  const Eigen::VectorXd beta = (gram + ridge * Eigen::MatrixXd::Identity(k, k)).ldlt().solve(btr.head(k));
  if (!beta.allFinite()) throw std::runtime_error("photometry: the brightness fit is not finite");
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!valid[i]) continue;
    basis_at(basis, photometry, x_ref, i, b);
    double fit = 0.0;
    for (int a = 0; a < k; ++a) fit += beta[a] * b[a];
    r[i] = static_cast<float>(r[i] - fit);
  }
}

void projected_warp_residual(PhotometricBasis basis, const SfiPhotometry& photometry, const SfiLayout& layout,
                             const PatchMaps& maps, const GreyView& frame, std::span<const float> x_ref,
                             std::span<float> x, std::span<std::uint8_t> valid, std::span<float> r) {
  warp_sfi(layout, maps, frame, x, valid);
  check_sizes(photometry, x_ref.size(), r.size(), "residual");
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = valid[i] ? x[i] - x_ref[i] : 0.0f;
  project_out_brightness(basis, photometry, x_ref, valid, r);
}

namespace {

// One row's random brightness change: L(x) = (1 + g + s_u·u + s_v·v)·x + o,
// gain and offset per band for kRegions ([0] otherwise).
struct BrightnessChange {
  std::array<float, 3> gain{}, offset{};
  float slope_u = 0, slope_v = 0;

  // L(x_ref[i]) − x_ref[i] at a sampled pixel.
  float at(const PhotometricOptions& options, const SfiPhotometry& photometry, float x_ref, std::size_t i) const {
    const int b = options.augment_basis == PhotometricBasis::kRegions ? band_of(photometry.u[i]) : 0;
    const float change = gain[b] + slope_u * photometry.u[i] + slope_v * photometry.v[i];
    return change * x_ref + offset[b];
  }
};

std::vector<BrightnessChange> draw_changes(const PhotometricOptions& options, int count, unsigned seed) {
  std::mt19937 rng(seed);
  // Raw engine output, not std distributions: the same rows on every standard library.
  const auto uniform = [&](float bound) {
    return bound * (2.0f * static_cast<float>(rng() >> 8) / 16777216.0f - 1.0f);
  };
  const bool side = options.augment_basis == PhotometricBasis::kGradient ||
                    options.augment_basis == PhotometricBasis::kSideGradient;
  const bool vertical = options.augment_basis == PhotometricBasis::kGradient;
  std::vector<BrightnessChange> out(static_cast<std::size_t>(count));
  for (BrightnessChange& c : out) {
    for (int b = 0; b < 3; ++b) {
      c.gain[b] = uniform(options.augment_gain);
      c.offset[b] = uniform(options.augment_offset);
    }
    c.slope_u = side ? uniform(options.augment_gradient) : 0.0f;
    c.slope_v = vertical ? uniform(options.augment_gradient) : 0.0f;
  }
  return out;
}

// The rows' changes, and the pixels x_ref was sampled at (x_ref ≠ 0).
struct Changes {
  std::vector<BrightnessChange> changes;
  std::vector<std::uint8_t> valid;
  Changes(const PhotometricOptions& options, const SfiPhotometry& photometry, std::span<const float> x_ref, int count,
          unsigned seed) {
    options.Check();
    check_sizes(photometry, x_ref.size(), x_ref.size(), "x_ref");
    changes = draw_changes(options, count, seed);
    valid.resize(x_ref.size());
    for (std::size_t i = 0; i < x_ref.size(); ++i) valid[i] = x_ref[i] != 0.0f;
  }
};

}  // namespace

Eigen::MatrixXf brightness_training_rows(const PhotometricOptions& options, const SfiPhotometry& photometry,
                                         std::span<const float> x_ref, int count, unsigned seed) {
  const Changes drawn(options, photometry, x_ref, count, seed);
  const std::size_t n = x_ref.size();
  const std::vector<BrightnessChange>& changes = drawn.changes;
  const std::vector<std::uint8_t>& valid = drawn.valid;
  Eigen::MatrixXf rows(count, static_cast<Eigen::Index>(n));
  std::vector<float> r(n);
  for (int row = 0; row < count; ++row) {
    for (std::size_t i = 0; i < n; ++i)
      r[i] = valid[i] ? changes[static_cast<std::size_t>(row)].at(options, photometry, x_ref[i], i) : 0.0f;
    project_out_brightness(options.normalize, photometry, x_ref, valid, r);
    rows.row(row) = Eigen::Map<const Eigen::RowVectorXf>(r.data(), static_cast<Eigen::Index>(n));
  }
  return rows;
}

cca::LowRankRows brightness_training_factors(const PhotometricOptions& options, const SfiPhotometry& photometry,
                                             std::span<const float> x_ref, int count, unsigned seed,
                                             int outputs) {
  const Changes drawn(options, photometry, x_ref, count, seed);
  const std::size_t n = x_ref.size();
  const std::vector<BrightnessChange>& changes = drawn.changes;
  const std::vector<std::uint8_t>& valid = drawn.valid;
  // L(x) − x = Σ_a c_a·φ_a(x): the images φ_a and each row's c_a.
  const PhotometricBasis kind = options.augment_basis;
  const int bands = kind == PhotometricBasis::kRegions ? 3 : 1;
  const int slopes = kind == PhotometricBasis::kGradient ? 2 : kind == PhotometricBasis::kSideGradient ? 1 : 0;
  const int r = 2 * bands + slopes;  // gains, offsets, then slopes
  cca::LowRankRows out;
  out.basis = Eigen::MatrixXf::Zero(r, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    const auto col = static_cast<Eigen::Index>(i);
    const int b = bands == 3 ? band_of(photometry.u[i]) : 0;
    out.basis(b, col) = x_ref[i];
    out.basis(bands + b, col) = 1.0f;
    if (slopes > 0) out.basis(2 * bands, col) = photometry.u[i] * x_ref[i];
    if (slopes > 1) out.basis(2 * bands + 1, col) = photometry.v[i] * x_ref[i];
  }
  // The projection is linear and the same for every row: project the images.
  std::vector<float> image(n);
  for (int a = 0; a < r; ++a) {
    for (std::size_t i = 0; i < n; ++i) image[i] = out.basis(a, static_cast<Eigen::Index>(i));
    project_out_brightness(options.normalize, photometry, x_ref, valid, image);
    out.basis.row(a) = Eigen::Map<const Eigen::RowVectorXf>(image.data(), static_cast<Eigen::Index>(n));
  }
  out.coefficients.resize(count, r);
  for (int row = 0; row < count; ++row) {
    const BrightnessChange& c = changes[static_cast<std::size_t>(row)];
    for (int b = 0; b < bands; ++b) {
      out.coefficients(row, b) = c.gain[b];
      out.coefficients(row, bands + b) = c.offset[b];
    }
    if (slopes > 0) out.coefficients(row, 2 * bands) = c.slope_u;
    if (slopes > 1) out.coefficients(row, 2 * bands + 1) = c.slope_v;
  }
  out.targets = Eigen::MatrixXd::Zero(count, outputs);
  return out;
}

BrightnessTraining::BrightnessTraining(const PhotometricOptions& options, SfiKind sfi, const SfiLayout& layout,
                                       const CandideModel& model)
    : options_(options), layout_(&layout) {
  options_.Check();
  options_.normalize = basis_for(options_.normalize, sfi);
  options_.augment_basis = basis_for(options_.augment_basis, sfi);
  if (options_.normalize != PhotometricBasis::kNone || options_.augment_states > 0)
    photometry_ = SfiPhotometry::build(layout, model);
}

void BrightnessTraining::residual(const PatchMaps& maps, const GreyView& frame, std::span<const float> x_ref,
                                  std::span<float> x, std::span<float> r) const {
  if (options_.normalize == PhotometricBasis::kNone) {
    warp_residual(*layout_, maps, frame, x_ref, x, r);
    return;
  }
  thread_local std::vector<std::uint8_t> valid;
  valid.resize(x.size());
  projected_warp_residual(options_.normalize, photometry_, *layout_, maps, frame, x_ref, x, valid, r);
}

int BrightnessTraining::rows() const { return options_.augment_states; }

cca::LowRankRows BrightnessTraining::factored_rows(std::span<const float> x_ref, unsigned seed, int outputs) const {
  if (rows() == 0) {
    cca::LowRankRows none;  // no rows, over the SFI's pixels
    none.basis.resize(0, static_cast<Eigen::Index>(x_ref.size()));
    none.targets.resize(0, outputs);
    return none;
  }
  return brightness_training_factors(options_, photometry_, x_ref, rows(), seed, outputs);
}

}  // namespace face
