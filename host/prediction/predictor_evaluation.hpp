#pragma once
// Replays recorded trajectories through a predictor and scores it against the RAW future
// samples (linearly interpolated between the two recorded samples around each target time).
#include <cstddef>
#include <vector>

#include "prediction/hand_predictor.hpp"
#include "prediction/trajectory.hpp"

namespace hri::prediction {

struct EvaluationConfig {
  double dt = 0.1;        // planner step (s)
  int steps = 5;          // horizon in steps
  double warmup_s = 1.2;  // history every predictor gets before it is scored (LSTM needs 1.0 s)
  // 0: score against the raw future samples (the figure that counts). > 0: against the centred
  // per-axis median of the raw samples within this half-width (a diagnostic that separates
  // motion-prediction skill from unpredictable camera noise).
  double target_median_halfwidth_s = 0.0;
  // Scored instants at least this far apart (0: every raw sample); predictors still observe
  // every sample. Keeps 90 Hz recordings affordable.
  double score_spacing_s = 0.0;
};

struct PredictorScores {
  // Per horizon step k (0-based, time (k+1)·dt), metres.
  std::vector<double> ade;    // mean over instants of the mean error over steps 0..k
  std::vector<double> fde;    // mean error at step k
  std::vector<double> p95;    // 95th percentile of the error at step k
  double inference_us = 0.0;  // mean wall time of one predict() call
  std::size_t instants = 0;   // scored prediction instants
  std::size_t failures = 0;   // instants where predict() returned false (not scored)
};

PredictorScores evaluatePredictor(HandPredictor& predictor, const std::vector<HandTrajectory>& data,
                                  const EvaluationConfig& config);

// Noise floor of the scoring (a diagnostic, not a predictor): at the same instants, the error of
// an oracle that knows the future exactly up to the camera noise, i.e. the centred per-axis
// median of the raw samples within +-oracle_halfwidth_s around each target time, scored against
// the configured target. No causal predictor of the hand's motion can remove this part.
PredictorScores oracleScores(const std::vector<HandTrajectory>& data,
                             const EvaluationConfig& config, double oracle_halfwidth_s);

// Target at time t as configured (raw interpolation or centred median); false if unknown.
bool targetAt(const HandTrajectory& traj, double t, double median_halfwidth_s,
              Eigen::Vector3d* out);

// q-quantile (0..1) of the values, linear between order statistics; 0 for no values.
double quantile(std::vector<double> values, double q);

}  // namespace hri::prediction
