#include "prediction/baseline_predictors.hpp"

#include <cmath>

namespace hri::prediction {

bool FilteredPredictorBase::ready(double dt, int steps, const Eigen::Vector3d* out,
                                  double min_span_s) const {
  if (out == nullptr || !(dt > 0.0) || !std::isfinite(dt) || steps <= 0) return false;
  if (history_.empty()) return false;
  if (history_.lastTime() - history_.lastValidTime() > kMaxStalenessS) return false;
  return history_.lastValidTime() - history_.oldestValidTime() >= min_span_s;
}

bool ZeroVelocityPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  if (!ready(dt, steps, out, 0.0)) return false;
  LineFit f;
  if (!history_.fit(history_.lastValidTime(), fit_halfwidth_s_, &f)) return false;
  for (int k = 0; k < steps; ++k) out[k] = f.position;
  return true;
}

bool ConstantVelocityPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  // Needs some span for a velocity; a single sample would give velocity zero silently.
  if (!ready(dt, steps, out, 0.1)) return false;
  const double t_ref = history_.lastValidTime();
  LineFit f;
  if (!history_.fit(t_ref, fit_halfwidth_s_, &f)) return false;
  const double t0 = history_.lastTime() - t_ref;
  for (int k = 0; k < steps; ++k) out[k] = f.position + f.velocity * (t0 + dt * (k + 1));
  return true;
}

bool ReachBoundPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  if (!ready(dt, steps, out, 0.0)) return false;
  LineFit f;
  if (!history_.fit(history_.lastValidTime(), ZeroVelocityPredictor::kFitHalfwidthS, &f)) {
    return false;
  }
  dt_ = dt;
  for (int k = 0; k < steps; ++k) out[k] = f.position;
  return true;
}

void ConstantAccelerationKalmanPredictor::reset() {
  initialised_ = false;
  updates_ = 0;
  rejections_ = 0;
  t_last_ = 0.0;
}

void ConstantAccelerationKalmanPredictor::initialise(double t, const Eigen::Vector3d& p) {
  x_.setZero();
  x_.row(0) = p.transpose();
  const double r2 = params_.measurement_sigma * params_.measurement_sigma;
  P_.setZero();
  P_(0, 0) = r2;
  P_(1, 1) = 1.0;   // (m/s)^2: a hand may be moving at ~1 m/s when first seen
  P_(2, 2) = 25.0;  // (m/s^2)^2
  t_state_ = t;
  updates_ = 1;
  rejections_ = 0;
  initialised_ = true;
}

void ConstantAccelerationKalmanPredictor::observe(double t, const Eigen::Vector3d& p, bool valid) {
  if (!std::isfinite(t) || (initialised_ && t <= t_last_)) return;
  t_last_ = t;
  if (!valid || !p.allFinite()) return;
  t_valid_ = t;
  if (!initialised_ || t - t_state_ > ObservationHistory::kMaxGapS) {
    initialise(t, p);
    return;
  }
  const double h = t - t_state_;
  Eigen::Matrix3d F;
  F << 1, h, 0.5 * h * h, 0, 1, h, 0, 0, 1;
  const double q = params_.jerk_psd;
  const double h2 = h * h, h3 = h2 * h, h4 = h3 * h, h5 = h4 * h;
  Eigen::Matrix3d Q;
  Q << h5 / 20, h4 / 8, h3 / 6, h4 / 8, h3 / 3, h2 / 2, h3 / 6, h2 / 2, h;
  Q *= q;
  const Eigen::Matrix3d x_pred = F * x_;
  const Eigen::Matrix3d P_pred = F * P_ * F.transpose() + Q;
  const double S = P_pred(0, 0) + params_.measurement_sigma * params_.measurement_sigma;
  const Eigen::Vector3d innovation = p - x_pred.row(0).transpose();
  if (updates_ >= 3 && innovation.norm() > params_.gate_sigma * std::sqrt(S)) {
    // A camera jump: keep the prediction; after several in a row the hand really moved.
    if (++rejections_ >= params_.max_rejections) initialise(t, p);
    return;
  }
  rejections_ = 0;
  const Eigen::Vector3d K = P_pred.col(0) / S;
  x_ = x_pred + K * innovation.transpose();
  P_ = P_pred - K * P_pred.row(0);
  t_state_ = t;
  ++updates_;
}

bool ConstantAccelerationKalmanPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  if (out == nullptr || !(dt > 0.0) || !std::isfinite(dt) || steps <= 0) return false;
  if (!initialised_ || updates_ < 3) return false;
  if (t_last_ - t_valid_ > FilteredPredictorBase::kMaxStalenessS) return false;
  for (int k = 0; k < steps; ++k) {
    const double h = t_last_ - t_state_ + dt * (k + 1);
    out[k] = (x_.row(0) + h * x_.row(1) + 0.5 * h * h * x_.row(2)).transpose();
  }
  return true;
}

}  // namespace hri::prediction
