#pragma once
// A stationary/moving detector gating two experts: the rest expert (e.g. zero velocity) forecasts
// while the hand's filtered speed is within what the sensor's noise explains, the moving expert
// (e.g. the constant-velocity Kalman filter) once the speed clearly exceeds it. Why: on slow,
// noisy motion zero velocity is the best forecast and on reaches a velocity model is, and the
// expert selection's error score (2-8 s memory) tells the two regimes apart too late (at the
// start of each reach) or on noise; the speed itself changes within a fraction of a second.
// Allocation-free after construction.
#include <array>
#include <memory>
#include <string>

#include "prediction/hand_predictor.hpp"
#include "prediction/observation_history.hpp"

namespace hri::prediction {

struct MotionGateConfig {
  // Speed threshold = max(min_speed_mps, k_sigma * the speed noise of the fit): the standard
  // deviation per axis of the fitted velocity's slope for white position noise sigma_m at the
  // source's step (after the front end's binning), over the fit window.
  double k_sigma = 4.0;
  double min_speed_mps = 0.05;
  double window_s = 0.2;   // causal fit window for the speed (s)
  double off_ratio = 0.7;  // moving -> rest when the speed drops below off_ratio x threshold
  double hold_s = 0.2;     // ... and has stayed below it this long (s of observation time)
  // A step between samples faster than this is no hand's (a depth jump): while it is in the fit
  // window (and whenever the fitted speed exceeds it) the gate does not switch to moving.
  // 0: no cap.
  double max_speed_mps = 0.0;
  double sigma_m = 0.00163;  // per-axis position noise of the source (m)
  double step_s = 1.0 / 15;  // its sampling step (s)
};

class MotionGatedPredictor final : public HandPredictor {
 public:
  MotionGatedPredictor(std::string name, std::unique_ptr<HandPredictor> rest,
                       std::unique_ptr<HandPredictor> moving, const MotionGateConfig& config);
  // Empty if the configuration is usable, else what is wrong.
  static std::string check(const MotionGateConfig& config);
  // Per-axis standard deviation (m/s) of the slope of a least-squares line over window_s for
  // white noise sigma_m at step_s (samples closer than the front end's bin are averaged), for
  // `samples` entries in the window (0: as many as a full window holds).
  static double speedNoise(const MotionGateConfig& config, int samples = 0);

  const char* name() const override { return name_.c_str(); }
  void reset() override;
  void observe(double t, const Eigen::Vector3d& p, bool valid) override;
  // The moving expert's forecast while moving (the rest expert's if it cannot forecast yet).
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;
  double uncertaintyRadius(int k) const override;
  double firstStepSpeed(const Eigen::Vector3d& from, double dt,
                        const Eigen::Vector3d* out) const override;

  bool moving() const { return moving_; }
  // Speed threshold for a full window (fewer samples: higher, as their fit is noisier).
  double threshold() const { return threshold_; }
  double speed() const { return speed_; }  // latest filtered speed (m/s)
  HandPredictor& rest() { return *rest_; }
  HandPredictor& movingExpert() { return *moving_expert_; }

 private:
  std::string name_;
  std::unique_ptr<HandPredictor> rest_, moving_expert_;
  MotionGateConfig config_;
  double threshold_ = 0.0;
  std::array<double, ObservationHistory::kCapacity + 1> thresholds_{};
  ObservationHistory history_;
  bool moving_ = false;
  double below_since_t_ = 0.0;
  bool below_ = false;
  double speed_ = 0.0;
  bool have_prev_ = false, have_jump_ = false;
  double prev_t_ = 0.0, last_jump_t_ = 0.0;
  Eigen::Vector3d prev_p_ = Eigen::Vector3d::Zero();
  HandPredictor* used_ = nullptr;  // the expert of the latest predict()
};

}  // namespace hri::prediction
