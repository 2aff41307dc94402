#pragma once
// The baselines the LSTM is measured against. All of them see the same raw observations and
// filter them (ObservationHistory::fit or a Kalman filter with outlier gating) before predicting.
#include "prediction/hand_predictor.hpp"
#include "prediction/kalman_predictors.hpp"  // the Kalman baselines (ca, kcv, imm)
#include "prediction/observation_history.hpp"
#include "prediction/uncertainty_table.hpp"

namespace hri::prediction {

// Shared plumbing: raw history, validity checks, uncertainty table.
class FilteredPredictorBase : public HandPredictor {
 public:
  // Predictions are refused when the last valid sample is older than this.
  static constexpr double kMaxStalenessS = 0.3;
  void reset() override { history_.reset(); }
  void observe(double t, const Eigen::Vector3d& p, bool valid) override {
    history_.observe(t, p, valid);
  }
  double uncertaintyRadius(int k) const override { return uncertainty_.at(k); }
  void setUncertainty(const UncertaintyTable& table) { uncertainty_ = table; }
  const ObservationHistory& history() const { return history_; }

 protected:
  // True when there is fresh data and the arguments are usable.
  bool ready(double dt, int steps, const Eigen::Vector3d* out, double min_span_s) const;

  ObservationHistory history_;
  UncertaintyTable uncertainty_;
};

// The hand stays where the filter says it is now.
class ZeroVelocityPredictor final : public FilteredPredictorBase {
 public:
  // Tuned on Human1: 0.1 s 9.08 mm, 0.2 s 8.92, 0.3 s 8.87, 0.5 s 8.95 ADE at 0.5 s.
  static constexpr double kFitHalfwidthS = 0.2;
  explicit ZeroVelocityPredictor(double fit_halfwidth_s = kFitHalfwidthS)
      : fit_halfwidth_s_(fit_halfwidth_s) {}
  const char* name() const override { return "zero"; }
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;

 private:
  double fit_halfwidth_s_;
};

// Position and velocity from a robust line fit over the last kFitHalfwidthS, extrapolated.
class ConstantVelocityPredictor final : public FilteredPredictorBase {
 public:
  // Tuned on the training person (Human1): 0.2 s 15.8 mm, 0.3 s 13.5, 0.5 s 11.5, 0.8 s 11.4
  // ADE at 0.5 s; longer windows lag behind reaches.
  static constexpr double kFitHalfwidthS = 0.5;
  explicit ConstantVelocityPredictor(double fit_halfwidth_s = kFitHalfwidthS)
      : fit_halfwidth_s_(fit_halfwidth_s) {}
  const char* name() const override { return "cv"; }
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;

 private:
  double fit_halfwidth_s_;
};

// Worst-case reach mode: the hand stays at its filtered position but may be anywhere within
// reach of a person moving at up to speed_mps, so the radius grows with the horizon step, up to
// max_radius_m. Uncapped, the radius passes 1 m within half a second and covers the whole arm:
// every MPC step is infeasible and the arm never moves. The cap bounds what the mode assumes
// about the far end of the horizon (docs/prediction.md, "Worst-case reach mode").
class ReachBoundPredictor final : public FilteredPredictorBase {
 public:
  static constexpr double kDefaultMaxRadiusM = 0.3;
  explicit ReachBoundPredictor(double speed_mps = kHumanReachSpeed, double base_radius_m = 0.05,
                               double max_radius_m = kDefaultMaxRadiusM)
      : speed_(speed_mps), base_(base_radius_m), cap_(max_radius_m) {}
  const char* name() const override { return "reach"; }
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;
  double uncertaintyRadius(int k) const override {
    const double r = base_ + speed_ * dt_ * (k + 1);
    return r < cap_ ? r : cap_;
  }
  double maxRadius() const { return cap_; }

 private:
  double speed_;
  double base_;
  double cap_;
  double dt_ = kDefaultStepS;  // the dt of the latest predict(), for uncertaintyRadius()
};

}  // namespace hri::prediction
