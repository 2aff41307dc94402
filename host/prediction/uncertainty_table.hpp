#pragma once
// Per-step radius by which the planner inflates the predicted hand (metres). Filled from the
// validated per-step 95th-percentile error; until then a worst-case default: a hand moving at
// kHumanReachSpeed for (k+1) planner steps of kDefaultStepS.
#include <array>

#include "prediction/hand_predictor.hpp"

namespace hri::prediction {

inline constexpr double kHumanReachSpeed = 2.0;  // m/s, as formal shields assume
inline constexpr double kDefaultStepS = 0.1;

class UncertaintyTable {
 public:
  UncertaintyTable() {
    for (int k = 0; k < kMaxPredictionSteps; ++k)
      radius_[k] = kHumanReachSpeed * kDefaultStepS * (k + 1);
  }
  // Sets radii for steps 0..n-1; later steps grow with the last increment (never shrink).
  void set(const double* radii, int n) {
    if (n <= 0) return;
    if (n > kMaxPredictionSteps) n = kMaxPredictionSteps;
    for (int k = 0; k < n; ++k) radius_[k] = radii[k];
    const double inc = n >= 2 ? radius_[n - 1] - radius_[n - 2] : radius_[n - 1];
    for (int k = n; k < kMaxPredictionSteps; ++k) radius_[k] = radius_[k - 1] + (inc > 0 ? inc : 0);
  }
  double at(int k) const {
    if (k < 0) k = 0;
    if (k >= kMaxPredictionSteps) k = kMaxPredictionSteps - 1;
    return radius_[k];
  }

 private:
  std::array<double, kMaxPredictionSteps> radius_{};
};

}  // namespace hri::prediction
