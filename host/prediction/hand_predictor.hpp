#pragma once
// The planner's view of a hand-motion predictor. The MPC calls observe() with every perception
// sample and predict() once per 0.1 s cycle; predict() must not allocate.
#include <Eigen/Core>

namespace hri::prediction {

// Longest horizon any predictor here is asked for (steps of the planner's dt).
inline constexpr int kMaxPredictionSteps = 20;

class HandPredictor {
 public:
  virtual ~HandPredictor() = default;
  virtual const char* name() const = 0;
  virtual void reset() = 0;
  // One observation: time (s), position in the robot frame (m); valid=false: no detection.
  virtual void observe(double t, const Eigen::Vector3d& p, bool valid) = 0;
  // Positions at t_last + (k+1)·dt for k < steps into out[0..steps); false if too little history.
  // Allocation-free.
  virtual bool predict(double dt, int steps, Eigen::Vector3d* out) = 0;
  // Radius to inflate the hand by at step k (validated per-step error bound, e.g. p95), metres.
  virtual double uncertaintyRadius(int k) const = 0;
  // Speed (m/s) the latest predict() (its output `out`) gives the hand over its first step from
  // `from` (the latest observation). The planner inflates the current hand by its travel at this
  // speed during one reaction time. A predictor that combines several forecasts returns the
  // fastest of them.
  virtual double firstStepSpeed(const Eigen::Vector3d& from, double dt,
                                const Eigen::Vector3d* out) const {
    return (out[0] - from).norm() / dt;
  }
};

}  // namespace hri::prediction
