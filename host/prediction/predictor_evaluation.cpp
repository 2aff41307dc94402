#include "prediction/predictor_evaluation.hpp"

#include <algorithm>
#include <chrono>

namespace hri::prediction {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (pos - static_cast<double>(i)) * (values[i + 1] - values[i]);
}

bool targetAt(const HandTrajectory& traj, double t, double median_halfwidth_s,
              Eigen::Vector3d* out) {
  if (median_halfwidth_s <= 0.0) return interpolateRaw(traj, t, out);
  if (traj.t.empty() || t < traj.t.front() || t > traj.t.back()) return false;
  const auto lo = std::lower_bound(traj.t.begin(), traj.t.end(), t - median_halfwidth_s);
  const auto hi = std::upper_bound(traj.t.begin(), traj.t.end(), t + median_halfwidth_s);
  std::vector<double> axis[3];
  for (auto it = lo; it != hi; ++it) {
    const size_t i = static_cast<size_t>(it - traj.t.begin());
    if (!traj.valid[i]) continue;
    for (int a = 0; a < 3; ++a) axis[a].push_back(traj.p[i][a]);
  }
  if (axis[0].empty()) return false;
  for (int a = 0; a < 3; ++a) (*out)[a] = quantile(axis[a], 0.5);
  return true;
}

namespace {
// ADE / FDE / p95 from per-step errors (errors[k] over instants) and summed running means.
void summarise(const std::vector<std::vector<double>>& errors, const std::vector<double>& ade_sum,
               PredictorScores* s) {
  const double n = static_cast<double>(std::max<size_t>(s->instants, 1));
  for (size_t k = 0; k < errors.size(); ++k) {
    double sum = 0.0;
    for (double v : errors[k]) sum += v;
    s->ade.push_back(ade_sum[k] / n);
    s->fde.push_back(sum / n);
    s->p95.push_back(quantile(errors[k], 0.95));
  }
}
}  // namespace

PredictorScores oracleScores(const std::vector<HandTrajectory>& data,
                             const EvaluationConfig& config, double oracle_halfwidth_s) {
  const int steps = std::clamp(config.steps, 1, kMaxPredictionSteps);
  PredictorScores s;
  std::vector<std::vector<double>> errors(static_cast<size_t>(steps));
  std::vector<double> ade_sum(static_cast<size_t>(steps), 0.0);
  Eigen::Vector3d oracle[kMaxPredictionSteps], truth[kMaxPredictionSteps];
  for (const HandTrajectory& traj : data) {
    if (traj.t.empty()) continue;
    const double t0 = traj.t.front(), t_end = traj.t.back();
    double last_scored = -1e300;
    for (size_t n = 0; n < traj.t.size(); ++n) {
      const double t = traj.t[n];
      // The instants evaluatePredictor scores (where the predictors answer).
      if (t - t0 < config.warmup_s || t + steps * config.dt > t_end + 1e-9) continue;
      if (t - last_scored < config.score_spacing_s) continue;
      bool known = true;
      for (int k = 0; k < steps && known; ++k) {
        const double tk = t + (k + 1) * config.dt;
        known = targetAt(traj, tk, config.target_median_halfwidth_s, &truth[k]) &&
                targetAt(traj, tk, oracle_halfwidth_s, &oracle[k]);
      }
      if (!known) continue;
      last_scored = t;
      ++s.instants;
      double cum = 0.0;
      for (int k = 0; k < steps; ++k) {
        const double e = (oracle[k] - truth[k]).norm();
        errors[static_cast<size_t>(k)].push_back(e);
        cum += e;
        ade_sum[static_cast<size_t>(k)] += cum / (k + 1);
      }
    }
  }
  summarise(errors, ade_sum, &s);
  return s;
}

PredictorScores evaluatePredictor(HandPredictor& predictor, const std::vector<HandTrajectory>& data,
                                  const EvaluationConfig& config) {
  const int steps = std::clamp(config.steps, 1, kMaxPredictionSteps);
  PredictorScores s;
  std::vector<std::vector<double>> errors(static_cast<size_t>(steps));
  std::vector<double> ade_sum(static_cast<size_t>(steps), 0.0);
  Eigen::Vector3d pred[kMaxPredictionSteps], truth[kMaxPredictionSteps];
  double time_us = 0.0;
  for (const HandTrajectory& traj : data) {
    predictor.reset();
    if (traj.t.empty()) continue;
    const double t0 = traj.t.front(), t_end = traj.t.back();
    double last_scored = -1e300;
    for (size_t n = 0; n < traj.t.size(); ++n) {
      const double t = traj.t[n];
      predictor.observe(t, traj.p[n], traj.valid[n] != 0);
      if (t - t0 < config.warmup_s || t + steps * config.dt > t_end + 1e-9) continue;
      if (t - last_scored < config.score_spacing_s) continue;
      // Score only instants whose whole raw future is known.
      bool known = true;
      for (int k = 0; k < steps && known; ++k) {
        known =
            targetAt(traj, t + (k + 1) * config.dt, config.target_median_halfwidth_s, &truth[k]);
      }
      if (!known) continue;
      last_scored = t;
      const auto start = std::chrono::steady_clock::now();
      const bool ok = predictor.predict(config.dt, steps, pred);
      time_us += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count();
      if (!ok) {
        ++s.failures;
        continue;
      }
      ++s.instants;
      double cum = 0.0;
      for (int k = 0; k < steps; ++k) {
        const double e = (pred[k] - truth[k]).norm();
        errors[static_cast<size_t>(k)].push_back(e);
        cum += e;
        ade_sum[static_cast<size_t>(k)] += cum / (k + 1);
      }
    }
  }
  summarise(errors, ade_sum, &s);
  const size_t calls = s.instants + s.failures;
  s.inference_us = calls ? time_us / static_cast<double>(calls) : 0.0;
  return s;
}

}  // namespace hri::prediction
