#include "prediction/lstm_predictor.hpp"

#include <cmath>

namespace hri::prediction {

namespace lstm {

// The ring must hold the whole input window plus its fits at any input rate (no silent fallback).
static_assert(ObservationHistory::kMinSpanS >= kWindow * kGridS + kGridFitHalfwidthS,
              "the observation ring is shorter than the LSTM's input window");

bool encodeHistory(const ObservationHistory& history, double scale_m, EncodedInput* out) {
  if (history.empty()) return false;
  const double t_ref = history.lastValidTime();
  // Half a grid step of slack: the oldest grid point's fit still has samples around it.
  if (t_ref - history.oldestValidTime() < kWindow * kGridS - 0.5 * kGridS) return false;
  Eigen::Vector3d newer = Eigen::Vector3d::Zero();
  for (int j = 0; j <= kWindow; ++j) {
    LineFit f;
    if (!history.fit(t_ref - j * kGridS, kGridFitHalfwidthS, &f)) return false;
    if (j == 0) {
      out->anchor = f.position;
    } else {
      out->x.col(kWindow - j) = (newer - f.position) / scale_m;
    }
    newer = f.position;
  }
  out->t_ref = t_ref;
  return true;
}

void decodeIncrements(const EncodedInput& in, const OutputSequence& y, double scale_m,
                      Eigen::Matrix<double, 3, kSteps>* positions) {
  Eigen::Vector3d p = in.anchor;
  for (int k = 0; k < kSteps; ++k) {
    p += scale_m * y.col(k);
    positions->col(k) = p;
  }
}

}  // namespace lstm

LstmPredictor::LstmPredictor(const lstm::ModelFile& model, double cv_halfwidth_s)
    : short_history_(cv_halfwidth_s), weights_(model.weights), scale_m_(model.scale_m) {
  const auto it = model.uncertainty_p95.find("lstm");
  if (it != model.uncertainty_p95.end()) {
    UncertaintyTable t;
    t.set(it->second.data(), static_cast<int>(it->second.size()));
    setUncertainty(t);
  }
  const auto cv = model.uncertainty_p95.find("cv");
  if (cv != model.uncertainty_p95.end()) {
    UncertaintyTable t;
    t.set(cv->second.data(), static_cast<int>(cv->second.size()));
    short_history_.setUncertainty(t);
  }
}

void LstmPredictor::reset() {
  FilteredPredictorBase::reset();
  short_history_.reset();
  used_fallback_ = false;
}

void LstmPredictor::observe(double t, const Eigen::Vector3d& p, bool valid) {
  FilteredPredictorBase::observe(t, p, valid);
  short_history_.observe(t, p, valid);
}

double LstmPredictor::uncertaintyRadius(int k) const {
  return used_fallback_ ? short_history_.uncertaintyRadius(k) : uncertainty_.at(k);
}

bool LstmPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  if (!ready(dt, steps, out, 0.0)) return false;
  if (!lstm::encodeHistory(history_, scale_m_, &input_)) {
    used_fallback_ = short_history_.predict(dt, steps, out);
    return used_fallback_;
  }
  used_fallback_ = false;
  const double lag = history_.lastTime() - input_.t_ref;
  // Beyond the trained horizon the last segment is extrapolated, at most for the staleness gap.
  if (lag + dt * steps > kHorizonS + kMaxStalenessS + 1e-9) return false;
  evaluator_.run(weights_, input_.x, &output_);
  lstm::decodeIncrements(input_, output_, scale_m_, &positions_);
  for (int k = 0; k < steps; ++k) {
    // Piecewise-linear in time through anchor (0 s) and the grid outputs.
    const double q = lag + dt * (k + 1);
    int seg = static_cast<int>(std::floor(q / lstm::kGridS));
    if (seg > lstm::kSteps - 1) seg = lstm::kSteps - 1;
    const double a = (q - seg * lstm::kGridS) / lstm::kGridS;
    const Eigen::Vector3d p0 = seg == 0 ? input_.anchor : Eigen::Vector3d(positions_.col(seg - 1));
    out[k] = p0 + a * (positions_.col(seg) - p0);
  }
  return true;
}

}  // namespace hri::prediction
