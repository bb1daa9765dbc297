#include "init/landmark_sequence_fit.h"

#include "geometry/pose.h"
#include "model/face_geometry.h"
#include "init/landmark_map.h"
#include "init/levenberg_marquardt.h"
#include "train/state_limits.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace face {
namespace {

constexpr int kFrameUnknowns = kPoseSize + kAnimationSize;

// The matched vertices of landmark_map.h as linear functions of the shape and
// animation units: p = base + S·shape + A·animation, model frame.
struct MatchedModel {
  int shape_count = 0;
  std::vector<Eigen::Vector3d> base;
  std::vector<Eigen::MatrixXd> shape;                          // 3 × shape_count per match
  std::vector<Eigen::Matrix<double, 3, kAnimationSize>> anim;  // per match
  std::vector<double> weight;
  Eigen::VectorXd shape_scale;  // per shape unit: rms displacement of its vertices per unit, over the face width

  explicit MatchedModel(const CandideModel& model) : shape_count(static_cast<int>(model.shape_units.size())) {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const Vec3& v : model.vertices) lo = std::min(lo, double(v.x())), hi = std::max(hi, double(v.x()));
    const double face_width = hi - lo;
    std::vector<int> slot(model.vertices.size(), -1);
    for (const LandmarkMatch& m : kLandmarkToCandide) {
      slot.at(m.vertex) = static_cast<int>(base.size());
      base.push_back(model.vertices.at(m.vertex).cast<double>());
      shape.push_back(Eigen::MatrixXd::Zero(3, shape_count));
      anim.push_back(Eigen::Matrix<double, 3, kAnimationSize>::Zero());
      weight.push_back(m.weight);
    }
    shape_scale.resize(shape_count);
    for (int j = 0; j < shape_count; ++j) {
      const DeformationUnit& u = model.shape_units[j];
      double sum_sq = 0;
      for (size_t i = 0; i < u.vertex.size(); ++i) {
        sum_sq += u.delta[i].cast<double>().squaredNorm();
        if (const int s = slot.at(u.vertex[i]); s >= 0) shape[s].col(j) += u.delta[i].cast<double>();
      }
      shape_scale[j] = u.vertex.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(u.vertex.size())) / face_width;
    }
    for (int k = 0; k < kAnimationSize; ++k) {
      const DeformationUnit& u = model.animation_units.at(kTrackedUnits[k].unit_index);
      for (size_t i = 0; i < u.vertex.size(); ++i)
        if (const int s = slot.at(u.vertex[i]); s >= 0) anim[s].col(k) += u.delta[i].cast<double>();
    }
  }
  int size() const { return static_cast<int>(base.size()); }
};

struct Problem {
  const MatchedModel& model;
  Camera camera;
  std::vector<std::vector<Eigen::Vector2f>> targets;  // per used frame, per match
  double data_scale;                                 // 1 / (face px · landmark sigma)
  double shape_weight;                               // √K / shape_sigma, times shape_scale per unit
  Eigen::Matrix<double, kAnimationSize, 1> animation_weight;
  std::vector<int> smooth;                           // used-frame i such that i, i+1, i+2 are consecutive frames
  Eigen::Matrix<double, kPoseSize, 1> smooth_weight = Eigen::Matrix<double, kPoseSize, 1>::Zero();
  std::vector<double> robust;  // per match: the robust loss's weight (1: trusted)
  double pitch_weight = 0;     // 1 / (pitch_sigma_deg·√K) per frame (0: no pitch prior)
  double pitch_center = 0;     // degrees

  int frames() const { return static_cast<int>(targets.size()); }
  int unknowns() const { return model.shape_count + kFrameUnknowns * frames(); }
  int frame_rows() const { return 2 * model.size() + kAnimationSize + 1; }
  int rows() const { return frame_rows() * frames() + model.shape_count + kPoseSize * static_cast<int>(smooth.size()); }
  int frame_offset(int i) const { return model.shape_count + kFrameUnknowns * i; }

  // Frame k's rows: weighted landmark errors, then its animation prior.
  void frame_residuals(const Eigen::VectorXd& theta, int k, Eigen::Ref<Eigen::VectorXd> out) const {
    const Eigen::VectorXd shape = theta.head(model.shape_count);
    const auto f = theta.segment<kFrameUnknowns>(model.shape_count + kFrameUnknowns * k);
    // R = Rx·Ry·Rz (geometry/pose.h), in double: the Jacobian's small steps need it.
    const double to_rad = 3.14159265358979323846 / 180.0;
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(f[0] * to_rad, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(f[1] * to_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(f[2] * to_rad, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    const Eigen::Vector3d t(f[3], f[4], f[5]);
    const Eigen::Matrix<double, kAnimationSize, 1> a = f.tail<kAnimationSize>();
    for (int m = 0; m < model.size(); ++m) {
      const Eigen::Vector3d p = model.base[m] + model.shape[m] * shape + model.anim[m] * a;
      const Eigen::Vector3d x = r * Eigen::Vector3d(p.x(), -p.y(), -p.z()) + t;
      const double z = std::max(x.z(), 1e-6);
      const double u = camera.focal_px * x.x() / z + camera.cx, v = camera.focal_px * x.y() / z + camera.cy;
      const double w = model.weight[m] * robust[m] * data_scale;
      out[2 * m] = (u - targets[k][m].x()) * w;
      out[2 * m + 1] = (v - targets[k][m].y()) * w;
    }
    out.segment<kAnimationSize>(2 * model.size()) = a.cwiseProduct(animation_weight);
    out[2 * model.size() + kAnimationSize] = (f[0] - pitch_center) * pitch_weight;
  }

  Eigen::VectorXd residuals(const Eigen::VectorXd& theta) const {
    Eigen::VectorXd r(rows());
    for (int k = 0; k < frames(); ++k) frame_residuals(theta, k, r.segment(k * frame_rows(), frame_rows()));
    const int shape_row = frame_rows() * frames();
    r.segment(shape_row, model.shape_count) = theta.head(model.shape_count).cwiseProduct(model.shape_scale) * shape_weight;
    for (size_t s = 0; s < smooth.size(); ++s) {
      const int i = smooth[s];
      const auto pose = [&](int k) { return theta.segment<kPoseSize>(frame_offset(k)); };
      r.segment<kPoseSize>(shape_row + model.shape_count + kPoseSize * static_cast<int>(s)) =
          (pose(i) - 2.0 * pose(i + 1) + pose(i + 2)).cwiseProduct(smooth_weight);
    }
    return r;
  }

  // Forward differences, block by block: frame k's unknowns touch only its rows.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& theta, const Eigen::VectorXd& r) const {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows(), unknowns());
    Eigen::VectorXd rk(frame_rows());
    for (int c = 0; c < unknowns(); ++c) {
      const bool is_shape = c < model.shape_count;
      const int within = is_shape ? -1 : (c - model.shape_count) % kFrameUnknowns;
      const double step = within >= 0 && within < 3 ? 1e-4 : 1e-6;  // degrees; model units and unit values
      Eigen::VectorXd t = theta;
      t[c] += step;
      if (is_shape) {
        j.col(c) = (residuals(t) - r) / step;
        continue;
      }
      const int k = (c - model.shape_count) / kFrameUnknowns;
      frame_residuals(t, k, rk);
      j.col(c).segment(k * frame_rows(), frame_rows()) = (rk - r.segment(k * frame_rows(), frame_rows())) / step;
    }
    // The smoothness rows are linear in the poses.
    const int first_smooth_row = frame_rows() * frames() + model.shape_count;
    for (size_t s = 0; s < smooth.size(); ++s)
      for (int p = 0; p < kPoseSize; ++p) {
        const int row = first_smooth_row + kPoseSize * static_cast<int>(s) + p;
        const double w = smooth_weight[p];
        j(row, frame_offset(smooth[s]) + p) = w;
        j(row, frame_offset(smooth[s] + 1) + p) = -2.0 * w;
        j(row, frame_offset(smooth[s] + 2) + p) = w;
      }
    return j;
  }
};

}  // namespace

void LandmarkSequenceFitOptions::Check() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("landmark sequence fit: " + what); };
  if (!(landmark_sigma > 0.0f)) fail("landmark_sigma must be positive");
  if (!(shape_sigma > 0.0f)) fail("shape_sigma must be positive");
  if (!(head_height_sigma_scale > 0.0f)) fail("head_height_sigma_scale must be positive");
  for (float s : animation_sigma)
    if (!(s > 0.0f)) fail("every animation_sigma must be positive");
  if (iterations < 1) fail("iterations must be at least 1");
  if (robust_rounds < 0 || robust_rounds > 10) fail("robust_rounds must be in 0..10");
  if (!(pitch_sigma_deg >= 0.0f)) fail("pitch_sigma_deg must not be negative");
  if (!(std::abs(pitch_center_deg) <= 90.0f)) fail("pitch_center_deg must be in [-90, 90]");
  if (!(rotation_smoothness_deg >= 0.0f) || !(translation_smoothness >= 0.0f))
    fail("the smoothness spreads must not be negative");
}

LandmarkSequenceFit fit_landmark_sequence(std::span<const std::optional<std::vector<Eigen::Vector2f>>> landmarks68,
                                          const CandideModel& model, const Camera& camera, cv::Size frame_size,
                                          const LandmarkSequenceFitOptions& options) {
  options.Check();
  if (landmarks68.empty() || !landmarks68[0]) throw std::invalid_argument("the landmark fit needs frame 0's landmarks");
  MatchedModel matched(model);
  for (int j = 0; j < matched.shape_count; ++j)
    if (model.shape_units[j].name.rfind("Head height", 0) == 0) matched.shape_scale[j] /= options.head_height_sigma_scale;
  std::vector<int> used;
  for (size_t k = 0; k < landmarks68.size(); ++k) {
    if (!landmarks68[k]) continue;
    if (landmarks68[k]->size() != 68)
      throw std::invalid_argument("frame " + std::to_string(k) + " has " + std::to_string(landmarks68[k]->size()) +
                                  " landmarks, not 68");
    used.push_back(static_cast<int>(k));
  }

  // Each frame alone first (init/init_fit.h): frame 0 gives the shape, the
  // others their pose and expression with that shape.
  InitSpec spec;
  spec.camera = camera;
  spec.landmarks68 = *landmarks68[0];
  const InitialFace first = resolve_init(spec, model, frame_size);
  Problem problem{matched, camera, {}, 0.0, 0.0, {}, {}, Eigen::Matrix<double, kPoseSize, 1>::Zero(), {}, 0.0};
  Eigen::VectorXd theta(matched.shape_count + kFrameUnknowns * static_cast<int>(used.size()));
  for (int j = 0; j < matched.shape_count; ++j) theta[j] = first.shape_units.at(j);
  for (size_t i = 0; i < used.size(); ++i) {
    const auto& points = *landmarks68[used[i]];
    std::vector<Eigen::Vector2f> targets;
    for (const LandmarkMatch& m : kLandmarkToCandide) targets.push_back(points.at(m.landmark));
    problem.targets.push_back(std::move(targets));
    State b = first.state;
    if (i > 0) {
      InitSpec frame = spec;
      frame.landmarks68 = points;
      frame.shape_units = first.shape_units;
      b = resolve_init(frame, model, frame_size).state;
    }
    theta.segment<kFrameUnknowns>(matched.shape_count + kFrameUnknowns * static_cast<int>(i)) = b.cast<double>();
  }
  // The face's width in pixels, from frame 0's landmark spread.
  float lo = 1e30f, hi = -1e30f;
  for (const auto& p : *landmarks68[0]) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  const double face_px = std::max(hi - lo, 4.0f);
  problem.data_scale = 1.0 / (face_px * options.landmark_sigma);
  // Against the frames' mean error, not their sum (see the header).
  problem.shape_weight = std::sqrt(static_cast<double>(used.size())) / options.shape_sigma;
  for (int k = 0; k < kAnimationSize; ++k) problem.animation_weight[k] = 1.0 / options.animation_sigma[k];
  // Counted once for the whole window, not once per frame (the frames' pitches are one head's).
  if (options.pitch_sigma_deg > 0.0f)
    problem.pitch_weight = 1.0 / (options.pitch_sigma_deg * std::sqrt(static_cast<double>(used.size())));
  problem.pitch_center = options.pitch_center_deg;
  if (options.rotation_smoothness_deg > 0.0f && options.translation_smoothness > 0.0f) {
    for (size_t i = 0; i + 2 < used.size(); ++i)
      if (used[i + 2] == used[i] + 2) problem.smooth.push_back(static_cast<int>(i));
    const double rotation = 1.0 / options.rotation_smoothness_deg, translation = 1.0 / options.translation_smoothness;
    problem.smooth_weight << rotation, rotation, rotation, translation, translation, translation / 3.0;
  }

  const auto solve = [&] {
    theta = levenberg_marquardt([&](const Eigen::VectorXd& t) { return problem.residuals(t); },
                                [&](const Eigen::VectorXd& t, const Eigen::VectorXd& r) { return problem.jacobian(t, r); },
                                theta, options.iterations, 1e-12);
  };
  problem.robust.assign(static_cast<size_t>(matched.size()), 1.0);
  solve();
  // A landmark that sits off its vertex in every frame (a detector's idea of
  // the jaw line or the brows against Candide's) is a different point, not
  // noise: Cauchy weights on each landmark's mean error over the frames,
  // scaled by the median landmark's, then fitted again.
  for (int round = 0; round < options.robust_rounds; ++round) {
    std::vector<double> mean_error(static_cast<size_t>(matched.size()), 0.0);
    Eigen::VectorXd rk(problem.frame_rows());
    for (int k = 0; k < problem.frames(); ++k) {
      problem.frame_residuals(theta, k, rk);
      for (int m = 0; m < matched.size(); ++m)
        mean_error[m] += std::hypot(rk[2 * m], rk[2 * m + 1]) /
                         (matched.weight[m] * problem.robust[m] * problem.data_scale * problem.frames());
    }
    std::vector<double> sorted = mean_error;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double scale = std::max(2.0 * sorted[sorted.size() / 2], 0.25);  // pixels
    for (int m = 0; m < matched.size(); ++m) problem.robust[m] = 1.0 / std::sqrt(1.0 + std::pow(mean_error[m] / scale, 2));
    solve();
  }

  LandmarkSequenceFit out;
  out.frames_used = static_cast<int>(used.size());
  out.states.assign(landmarks68.size(), State::Constant(std::numeric_limits<float>::quiet_NaN()));
  const Eigen::VectorXd r = problem.residuals(theta);
  double all_sq = 0;
  for (size_t i = 0; i < used.size(); ++i) {
    const State b = clamp_animation(
        theta.segment<kFrameUnknowns>(matched.shape_count + kFrameUnknowns * static_cast<int>(i)).cast<float>());
    out.states[used[i]] = b;
    all_sq += r.segment(static_cast<Eigen::Index>(i) * problem.frame_rows(), 2 * matched.size()).squaredNorm();
  }
  const double px = 1.0 / problem.data_scale;  // weighted residual units back to pixels
  out.rms_px = static_cast<float>(std::sqrt(all_sq / static_cast<double>(matched.size() * used.size())) * px);

  // Frame 0 through resolve_init with everything given: its checks (in the
  // frame, in front of the camera) and nothing fitted.
  InitSpec start;
  start.camera = camera;
  start.pose = pose_of(out.states[0]);
  std::vector<float> shape(matched.shape_count);
  for (int j = 0; j < matched.shape_count; ++j) shape[j] = static_cast<float>(theta[j]);
  start.shape_units = shape;
  for (int k = 0; k < kAnimationSize; ++k) start.animation_units[k] = out.states[0][kPoseSize + k];
  out.face = resolve_init(start, model, frame_size);
  out.face.fit_rms_px =
      static_cast<float>(r.head(2 * matched.size()).norm() / std::sqrt(double(matched.size())) * px);
  return out;
}

}  // namespace face
