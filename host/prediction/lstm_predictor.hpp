#pragma once
// HandPredictor backed by the encoder-decoder LSTM. Inputs are built from the robustly filtered
// history (the same code the trainer uses, so training and inference see identical windows).
#include <string>

#include "prediction/baseline_predictors.hpp"
#include "prediction/lstm_network.hpp"
#include "prediction/lstm_weights_file.hpp"

namespace hri::prediction {

namespace lstm {
// Half-width of the robust line fit that produces each grid point of the input window.
inline constexpr double kGridFitHalfwidthS = 0.2;

struct EncodedInput {
  InputWindow x;           // normalised increments, oldest -> newest
  Eigen::Vector3d anchor;  // filtered position at t_ref (m)
  double t_ref = 0.0;      // time of the latest valid sample
};

// Window of filtered positions at t_ref - j·kGridS (j = 0..kWindow) turned into increments.
// False when the history spans less than the window.
bool encodeHistory(const ObservationHistory& history, double scale_m, EncodedInput* out);
// Absolute positions at t_ref + (k+1)·kGridS from the network's increments.
void decodeIncrements(const EncodedInput& in, const OutputSequence& y, double scale_m,
                      Eigen::Matrix<double, 3, kSteps>* positions);
}  // namespace lstm

// Until the history spans the network's 1 s input window (a hand that just came into view), it
// forecasts with the constant-velocity baseline on the same observations and reports that
// baseline's validated error radii: a newly seen hand is then forecast like any other instead of
// being treated as "anywhere" (which made every behaviour deviate at the same distance).
class LstmPredictor final : public FilteredPredictorBase {
 public:
  // The model must outlive nothing: it is copied in (about 100 kB).
  // cv_halfwidth_s: the window of the short-history constant-velocity forecast.
  explicit LstmPredictor(const lstm::ModelFile& model,
                         double cv_halfwidth_s = ConstantVelocityPredictor::kFitHalfwidthS);
  const char* name() const override { return "lstm"; }
  void reset() override;
  void observe(double t, const Eigen::Vector3d& p, bool valid) override;
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;
  double uncertaintyRadius(int k) const override;
  // Whether the latest successful predict() came from the short-history fallback.
  bool usedFallback() const { return used_fallback_; }
  // Horizon the network was trained for; longer requests are refused.
  static constexpr double kHorizonS = lstm::kSteps * lstm::kGridS;

 private:
  ConstantVelocityPredictor short_history_;
  bool used_fallback_ = false;
  lstm::NetworkWeights weights_;
  double scale_m_;
  lstm::NetworkEvaluator evaluator_;
  lstm::EncodedInput input_;
  lstm::OutputSequence output_;
  Eigen::Matrix<double, 3, lstm::kSteps> positions_;
};

}  // namespace hri::prediction
