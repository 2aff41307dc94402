#include "prediction/kalman_predictors.hpp"

#include <algorithm>
#include <cmath>

#include "prediction/baseline_predictors.hpp"
#include "prediction/observation_history.hpp"

namespace hri::prediction {

KinematicKalmanPredictor::KinematicKalmanPredictor(const char* name, const MotionModel* models,
                                                   int n, const KalmanNoise& noise)
    : name_(name), n_models_(std::clamp(n, 1, kMaxModels)), noise_(noise) {
  for (int i = 0; i < n_models_; ++i) models_[i] = models[i];
}

void KinematicKalmanPredictor::reset() {
  initialised_ = false;
  updates_ = 0;
  rejections_ = 0;
  t_last_ = 0.0;
}

void KinematicKalmanPredictor::transition(MotionModel m, double h, Eigen::Matrix3d* F,
                                          Eigen::Matrix3d* Q) const {
  const double h2 = h * h, h3 = h2 * h;
  switch (m) {
    case MotionModel::kStationary:
      *F << 1, 0, 0, 0, 0, 0, 0, 0, 0;
      *Q << noise_.position_walk_psd * h, 0, 0, 0, 0, 0, 0, 0, 0;
      break;
    case MotionModel::kConstantVelocity:
      *F << 1, h, 0, 0, 1, 0, 0, 0, 0;
      *Q << h3 / 3, h2 / 2, 0, h2 / 2, h, 0, 0, 0, 0;
      *Q *= noise_.accel_psd;
      break;
    case MotionModel::kConstantAcceleration: {
      const double h4 = h3 * h, h5 = h4 * h;
      *F << 1, h, 0.5 * h2, 0, 1, h, 0, 0, 1;
      *Q << h5 / 20, h4 / 8, h3 / 6, h4 / 8, h3 / 3, h2 / 2, h3 / 6, h2 / 2, h;
      *Q *= noise_.jerk_psd;
      break;
    }
  }
}

void KinematicKalmanPredictor::initialise(double t, const Eigen::Vector3d& p) {
  const double r2 = noise_.measurement_sigma_m * noise_.measurement_sigma_m;
  for (int i = 0; i < n_models_; ++i) {
    x_[i].setZero();
    x_[i].row(0) = p.transpose();
    Cov P = Cov::Zero();
    P(0, 0) = r2;
    // A hand may be moving at ~1 m/s when first seen; the models without a state keep it at 0.
    if (models_[i] != MotionModel::kStationary) P(1, 1) = 1.0;             // (m/s)^2
    if (models_[i] == MotionModel::kConstantAcceleration) P(2, 2) = 25.0;  // (m/s^2)^2
    for (int a = 0; a < 3; ++a) P_[i][a] = P;
    mu_[i] = 1.0 / n_models_;
  }
  t_state_ = t;
  updates_ = 1;
  rejections_ = 0;
  initialised_ = true;
}

void KinematicKalmanPredictor::observe(double t, const Eigen::Vector3d& p, bool valid) {
  if (!std::isfinite(t) || (initialised_ && t <= t_last_)) return;
  t_last_ = t;
  if (!valid || !p.allFinite()) return;
  t_valid_ = t;
  if (!initialised_ || t - t_state_ > ObservationHistory::kMaxGapS) {
    initialise(t, p);
    return;
  }
  const double h = t - t_state_;
  const double r2 = noise_.measurement_sigma_m * noise_.measurement_sigma_m;
  const int n = n_models_;
  // IMM mixing: probability of switching from model i to j during this step.
  const double p_switch = n > 1 ? 1.0 - std::exp(-noise_.switch_rate_hz * h) : 0.0;
  double c[kMaxModels];
  double mix[kMaxModels][kMaxModels];  // mix[i][j] = P(model i before | model j now)
  for (int j = 0; j < n; ++j) {
    c[j] = 0.0;
    for (int i = 0; i < n; ++i) {
      const double pij = i == j ? 1.0 - p_switch : p_switch / (n - 1);
      mix[i][j] = pij * mu_[i];
      c[j] += mix[i][j];
    }
    for (int i = 0; i < n; ++i) mix[i][j] /= c[j];
  }
  std::array<State, kMaxModels> x_pred{};
  std::array<std::array<Cov, 3>, kMaxModels> P_pred{};
  for (int j = 0; j < n; ++j) {
    State x0 = State::Zero();
    for (int i = 0; i < n; ++i) x0 += mix[i][j] * x_[i];
    Eigen::Matrix3d F, Q;
    transition(models_[j], h, &F, &Q);
    x_pred[j] = F * x0;
    for (int a = 0; a < 3; ++a) {
      Cov P0 = Cov::Zero();
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = x_[i].col(a) - x0.col(a);
        P0 += mix[i][j] * (P_[i][a] + d * d.transpose());
      }
      P_pred[j][a] = F * P0 * F.transpose() + Q;
    }
  }
  // Gate on the combined prediction: a camera jump is rejected by every model at once.
  Eigen::Vector3d z_comb = Eigen::Vector3d::Zero();
  double s_comb = 0.0;
  for (int j = 0; j < n; ++j) {
    z_comb += c[j] * x_pred[j].row(0).transpose();
    for (int a = 0; a < 3; ++a) s_comb += c[j] * (P_pred[j][a](0, 0) + r2) / 3.0;
  }
  if (updates_ >= 3 && (p - z_comb).norm() > noise_.gate_sigma * std::sqrt(s_comb)) {
    // Keep the prediction; after several rejections in a row the hand really moved.
    if (++rejections_ >= noise_.max_rejections) initialise(t, p);
    return;
  }
  rejections_ = 0;
  double log_l[kMaxModels], best = -1e300;
  for (int j = 0; j < n; ++j) {
    log_l[j] = 0.0;
    for (int a = 0; a < 3; ++a) {
      const Cov& Pp = P_pred[j][a];
      const double S = Pp(0, 0) + r2;
      const double y = p[a] - x_pred[j](0, a);
      log_l[j] += -0.5 * (y * y / S + std::log(S));
      const Eigen::Vector3d K = Pp.col(0) / S;
      x_[j].col(a) = x_pred[j].col(a) + K * y;
      P_[j][a] = Pp - K * Pp.row(0);
    }
    best = std::max(best, log_l[j]);
  }
  double total = 0.0;
  for (int j = 0; j < n; ++j) {
    mu_[j] = c[j] * std::exp(log_l[j] - best);
    total += mu_[j];
  }
  for (int j = 0; j < n; ++j) mu_[j] = std::max(mu_[j] / total, 1e-6);
  t_state_ = t;
  ++updates_;
}

bool KinematicKalmanPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  if (out == nullptr || !(dt > 0.0) || !std::isfinite(dt) || steps <= 0) return false;
  if (!initialised_ || updates_ < 3) return false;
  if (t_last_ - t_valid_ > FilteredPredictorBase::kMaxStalenessS) return false;
  // The probability-weighted forecasts of the models, each extrapolated with its own kinematics.
  for (int k = 0; k < steps; ++k) {
    const double h = t_last_ - t_state_ + dt * (k + 1);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double wsum = 0.0;
    for (int j = 0; j < n_models_; ++j) {
      const State& x = x_[j];
      Eigen::Vector3d f = x.row(0).transpose();
      if (models_[j] != MotionModel::kStationary) f += h * x.row(1).transpose();
      if (models_[j] == MotionModel::kConstantAcceleration) f += 0.5 * h * h * x.row(2).transpose();
      sum += mu_[j] * f;
      wsum += mu_[j];
    }
    out[k] = sum / wsum;
  }
  return true;
}

}  // namespace hri::prediction
