#pragma once
// Kalman filters over kinematic hand models and their interacting-multiple-model (IMM) mix, the
// classical baselines of target tracking. One filter per axis (the models are the same on every
// axis, the IMM's mixing is not), state (position, velocity, acceleration):
// - stationary: the position is a random walk, velocity and acceleration are zero;
// - constant velocity: white acceleration noise;
// - constant acceleration: white jerk noise.
// Any sample rate and irregular steps (the transition is built from each step's length);
// innovation gating against single-frame camera jumps; fixed-size Eigen, no allocation.
#include <array>

#include "prediction/hand_predictor.hpp"
#include "prediction/uncertainty_table.hpp"

namespace hri::prediction {

enum class MotionModel { kStationary = 0, kConstantVelocity = 1, kConstantAcceleration = 2 };

struct KalmanNoise {
  // Per-axis measurement noise (m): from the data (estimateMeasurementNoise) or set per source.
  double measurement_sigma_m = 0.02;
  double position_walk_psd = 1e-6;  // m^2/s, stationary model (1 mm drift in 1 s)
  double accel_psd = 0.5;           // m^2/s^3, constant-velocity model
  double jerk_psd = 0.02;           // m^2/s^5, constant-acceleration model
  double gate_sigma = 4.0;          // innovation gate (combined prediction)
  int max_rejections = 3;           // gated samples in a row after which the filter restarts
  double switch_rate_hz = 1.0;      // IMM: expected model switches per second
};

class KinematicKalmanPredictor : public HandPredictor {
 public:
  static constexpr int kMaxModels = 3;
  // models[0..n): the filters to mix (one model: a plain Kalman filter). name must outlive this.
  KinematicKalmanPredictor(const char* name, const MotionModel* models, int n,
                           const KalmanNoise& noise);
  const char* name() const override { return name_; }
  void reset() override;
  void observe(double t, const Eigen::Vector3d& p, bool valid) override;
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;
  double uncertaintyRadius(int k) const override { return uncertainty_.at(k); }
  void setUncertainty(const UncertaintyTable& table) { uncertainty_ = table; }
  const KalmanNoise& noise() const { return noise_; }
  // Model probability of filter i (IMM mode weight), for tests and diagnostics.
  double modelProbability(int i) const { return mu_[i]; }

 private:
  using State = Eigen::Matrix3d;  // rows: p, v, a; columns: axes
  using Cov = Eigen::Matrix3d;
  void initialise(double t, const Eigen::Vector3d& p);
  void transition(MotionModel m, double h, Eigen::Matrix3d* F, Eigen::Matrix3d* Q) const;

  const char* name_;
  std::array<MotionModel, kMaxModels> models_{};
  int n_models_ = 0;
  KalmanNoise noise_;
  UncertaintyTable uncertainty_;
  std::array<State, kMaxModels> x_{};
  std::array<std::array<Cov, 3>, kMaxModels> P_{};  // [model][axis]
  std::array<double, kMaxModels> mu_{};
  double t_state_ = 0.0, t_last_ = 0.0, t_valid_ = 0.0;
  int updates_ = 0, rejections_ = 0;
  bool initialised_ = false;
};

// The constant-acceleration filter alone (tuned on Human1 with sigma 0.02 m, jerk 0.02 m^2/s^5).
class ConstantAccelerationKalmanPredictor final : public KinematicKalmanPredictor {
 public:
  ConstantAccelerationKalmanPredictor() : ConstantAccelerationKalmanPredictor(KalmanNoise{}) {}
  explicit ConstantAccelerationKalmanPredictor(const KalmanNoise& noise)
      : KinematicKalmanPredictor("ca", &kModel, 1, noise) {}

 private:
  static constexpr MotionModel kModel = MotionModel::kConstantAcceleration;
};

}  // namespace hri::prediction
