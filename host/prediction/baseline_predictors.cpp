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

}  // namespace hri::prediction
