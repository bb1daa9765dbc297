#include "init/init_fit.h"

#include "model/face_geometry.h"
#include "init/landmark_map.h"
#include "init/levenberg_marquardt.h"
#include "train/state_limits.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace face {
namespace {

struct Target {
  int vertex;
  Eigen::Vector2f point;
  float weight;
};

// Unknowns: the 6 pose entries, then (optionally) 14 shape units, then
// (optionally) the 9 animation units.
struct FitProblem {
  const CandideModel& model;
  Camera camera;
  std::vector<Target> targets;
  std::vector<float> fixed_shape;  // used when shape is not fitted
  State fixed_state;               // animation values used when not fitted
  bool fit_shape, fit_animation;
  float scale_px;  // residuals are divided by this (the face's size in pixels)

  int size() const {
    return kPoseSize + (fit_shape ? static_cast<int>(model.shape_units.size()) : 0) + (fit_animation ? kAnimationSize : 0);
  }

  void unpack(const Eigen::VectorXd& theta, std::vector<float>& shape, State& b) const {
    b = fixed_state;
    for (int k = 0; k < kPoseSize; ++k) b[k] = static_cast<float>(theta[k]);
    int next = kPoseSize;
    shape = fixed_shape;
    if (fit_shape)
      for (size_t k = 0; k < shape.size(); ++k) shape[k] = static_cast<float>(theta[next++]);
    if (fit_animation)
      for (int k = 0; k < kAnimationSize; ++k) b[kPoseSize + k] = static_cast<float>(theta[next++]);
  }

  // Weighted reprojection errors (face-size units) and priors pulling shape
  // and animation towards neutral, so few or noisy points cannot distort them.
  Eigen::VectorXd residuals(const Eigen::VectorXd& theta) const {
    std::vector<float> shape;
    State b;
    unpack(theta, shape, b);
    const FaceGeometry geometry(model, shape);
    std::vector<Eigen::Vector2f> image;
    geometry.vertices_in_image(b, camera, image);
    Eigen::VectorXd r(2 * targets.size() + (size() - kPoseSize));
    int k = 0;
    for (const Target& t : targets) {
      const Eigen::Vector2f e = (image[t.vertex] - t.point) * (t.weight / scale_px);
      r[k++] = e.x();
      r[k++] = e.y();
    }
    constexpr double kPrior = 0.02;
    for (int j = kPoseSize; j < size(); ++j) r[k++] = kPrior * theta[j];
    return r;
  }
};

Eigen::VectorXd solve(const FitProblem& problem, const Eigen::VectorXd& theta) {
  const auto residuals = [&](const Eigen::VectorXd& t) { return problem.residuals(t); };
  const auto jacobian = [&](const Eigen::VectorXd& t0, const Eigen::VectorXd& r) {
    Eigen::MatrixXd j(r.size(), t0.size());
    for (int c = 0; c < t0.size(); ++c) {
      // Steps sized per unknown: degrees, model units, unit multipliers.
      const double step = c < 3 ? 1e-3 : 1e-5;
      Eigen::VectorXd t = t0;
      t[c] += step;
      j.col(c) = (problem.residuals(t) - r) / step;
    }
    return j;
  };
  return levenberg_marquardt(residuals, jacobian, theta, 100, 1e-14);
}

}  // namespace

InitialFace resolve_init(const InitSpec& spec, const CandideModel& model, cv::Size frame_size) {
  InitialFace out;
  out.camera = spec.camera.value_or(Camera::default_for(frame_size.width, frame_size.height));
  out.shape_units = spec.shape_units.value_or(std::vector<float>(model.shape_units.size(), 0.0f));
  out.shape_units.resize(model.shape_units.size(), 0.0f);
  for (int k = 0; k < kAnimationSize; ++k) out.state[kPoseSize + k] = spec.animation_units[k].value_or(0.0f);

  std::vector<Target> targets;
  if (spec.vertices_2d) {
    if (static_cast<int>(spec.vertices_2d->size()) != model.vertex_count())
      throw std::invalid_argument("vertices_2d has " + std::to_string(spec.vertices_2d->size()) +
                                  " points; the model has " + std::to_string(model.vertex_count()) + " vertices");
    for (int v = 0; v < model.vertex_count(); ++v) targets.push_back({v, (*spec.vertices_2d)[v], 1.0f});
  } else if (spec.landmarks68) {
    for (const LandmarkMatch& m : kLandmarkToCandide) targets.push_back({m.vertex, (*spec.landmarks68)[m.landmark], m.weight});
  }

  if (spec.pose) {
    const Pose& p = *spec.pose;
    out.state.head<kPoseSize>() << p.rx, p.ry, p.rz, p.tx, p.ty, p.tz;
  }
  const bool fit_pose = !spec.pose;
  const bool fit_shape = !spec.shape_units && !targets.empty();
  bool fit_animation = !targets.empty();
  for (const auto& a : spec.animation_units) fit_animation = fit_animation && !a;
  if (fit_pose && targets.empty())
    throw std::invalid_argument("INIT.json gives neither a pose nor vertices_2d / landmarks68 to fit one from");

  if (fit_pose || fit_shape || fit_animation) {
    // Starting pose from the points' spread and centroid, frontal.
    Eigen::Vector2f lo(1e30f, 1e30f), hi(-1e30f, -1e30f), centroid = Eigen::Vector2f::Zero();
    float model_lo = 1e30f, model_hi = -1e30f;
    for (const Target& t : targets) {
      lo = lo.cwiseMin(t.point);
      hi = hi.cwiseMax(t.point);
      centroid += t.point;
      model_lo = std::min(model_lo, model.vertices[t.vertex].x());
      model_hi = std::max(model_hi, model.vertices[t.vertex].x());
    }
    centroid /= static_cast<float>(targets.size());
    const float spread_px = hi.x() - lo.x();
    if (!(spread_px > 4.0f) || !(hi.y() - lo.y() > 4.0f))
      throw std::invalid_argument("the 2-D points are degenerate (they span less than 4 pixels)");
    FitProblem problem{model, out.camera, targets, out.shape_units, out.state, fit_shape, fit_animation, spread_px};
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(problem.size());
    if (fit_pose) {
      const float tz = out.camera.focal_px * (model_hi - model_lo) / spread_px;
      theta.head<kPoseSize>() << 0, 0, 0, (centroid.x() - out.camera.cx) * tz / out.camera.focal_px,
          (centroid.y() - out.camera.cy) * tz / out.camera.focal_px, tz;
    } else {
      for (int k = 0; k < kPoseSize; ++k) theta[k] = out.state[k];
    }
    // Pose is fitted first on its own: shape and animation only refine it.
    FitProblem pose_only = problem;
    pose_only.fit_shape = pose_only.fit_animation = false;
    theta.head<kPoseSize>() = solve(pose_only, theta.head<kPoseSize>());
    theta = solve(problem, theta);
    if (!fit_pose) for (int k = 0; k < kPoseSize; ++k) theta[k] = out.state[k];
    problem.unpack(theta, out.shape_units, out.state);
    out.state = clamp_animation(out.state);
    const Eigen::VectorXd r = problem.residuals(theta).head(2 * targets.size());
    out.fit_rms_px = static_cast<float>(r.norm() / std::sqrt(double(targets.size())) * spread_px);
  }
  if (!out.state.allFinite() || out.state[kTz] <= 0.0f)
    throw std::invalid_argument("the fitted face is not in front of the camera");
  std::vector<Eigen::Vector2f> image;
  FaceGeometry(model, out.shape_units).vertices_in_image(out.state, out.camera, image);
  int inside = 0;
  for (const auto& p : image)
    inside += p.x() >= 0 && p.y() >= 0 && p.x() <= static_cast<float>(frame_size.width - 1) &&
              p.y() <= static_cast<float>(frame_size.height - 1);
  if (inside < model.vertex_count() / 2)
    throw std::invalid_argument("the initial face lies outside the frame (" + std::to_string(inside) + " of " +
                                std::to_string(model.vertex_count()) + " vertices inside)");
  return out;
}

}  // namespace face
