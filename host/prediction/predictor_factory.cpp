#include "prediction/predictor_factory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "prediction/baseline_predictors.hpp"
#include "prediction/covering_predictor.hpp"
#include "prediction/lstm_predictor.hpp"

namespace hri::prediction {

namespace {
// Line-fit windows for a source (never shorter than about three samples).
double cvHalfwidth(const PredictorOptions& o) {
  return std::max(ConstantVelocityPredictor::kFitHalfwidthS * fitWindowScale(o.noise),
                  2.5 * o.noise.median_step_s);
}
double zeroHalfwidth(const PredictorOptions& o) {
  return std::max(ZeroVelocityPredictor::kFitHalfwidthS * fitWindowScale(o.noise),
                  2.5 * o.noise.median_step_s);
}

template <class P>
void applyUncertainty(P* p, const lstm::ModelFile* model) {
  if (model == nullptr) return;
  const auto it = model->uncertainty_p95.find(p->name());
  if (it == model->uncertainty_p95.end()) return;
  UncertaintyTable t;
  t.set(it->second.data(), static_cast<int>(it->second.size()));
  p->setUncertainty(t);
}

// The Kalman filters' noise for a source: the RMS of its residuals (jumps included: a Gaussian
// filter set to the robust sigma gates real motion and lets jumps through), or the robust sigma
// when only that is known (--noise <mm>), or the human-assembly tuning.
KalmanNoise kalmanNoise(const PredictorOptions& o) {
  KalmanNoise n;
  if (o.noise.rms_m > 0.0) {
    n.measurement_sigma_m = o.noise.rms_m;
  } else if (o.noise.sigma_m > 0.0) {
    n.measurement_sigma_m = o.noise.sigma_m;
  }
  return n;
}
}  // namespace

double fitWindowScale(const SourceNoise& noise) {
  if (!(noise.sigma_m > 0.0) || !(noise.median_step_s > 0.0)) return 1.0;
  const double r = (noise.sigma_m * noise.sigma_m * noise.median_step_s) /
                   (kReferenceSigmaM * kReferenceSigmaM * kReferenceStepS);
  return std::clamp(std::pow(r, 0.2), 0.1, 1.0);
}

std::unique_ptr<HandPredictor> makePredictor(const std::string& name, const lstm::ModelFile* model,
                                             std::string* error, const PredictorOptions& options) {
  // "<primary>+<secondary>": the primary's forecast, enlarged per step to cover the secondary's.
  const size_t plus = name.find('+');
  if (plus != std::string::npos) {
    const std::string a = name.substr(0, plus), b = name.substr(plus + 1);
    if (a.empty() || b.empty() || b.find('+') != std::string::npos) {
      if (error) *error = "predictor '" + name + "': expected <primary>+<secondary>, e.g. lstm+cv";
      return nullptr;
    }
    std::string sub_error;
    auto primary = makePredictor(a, model, &sub_error, options);
    auto secondary = primary ? makePredictor(b, model, &sub_error, options) : nullptr;
    if (!secondary) {
      if (error) *error = "predictor '" + name + "': " + sub_error;
      return nullptr;
    }
    return std::make_unique<CoveringPredictor>(std::move(primary), std::move(secondary));
  }
  if (name == "lstm") {
    if (model == nullptr) {
      if (error) *error = "predictor 'lstm' needs a weights file";
      return nullptr;
    }
    return std::make_unique<LstmPredictor>(*model, cvHalfwidth(options));
  }
  if (name == "zero") {
    auto p = std::make_unique<ZeroVelocityPredictor>(zeroHalfwidth(options));
    applyUncertainty(p.get(), model);
    return p;
  }
  if (name == "cv") {
    auto p = std::make_unique<ConstantVelocityPredictor>(cvHalfwidth(options));
    applyUncertainty(p.get(), model);
    return p;
  }
  if (name == "ca") {
    auto p = std::make_unique<ConstantAccelerationKalmanPredictor>(kalmanNoise(options));
    applyUncertainty(p.get(), model);
    return p;
  }
  if (name == "kcv" || name == "imm") {
    static constexpr MotionModel kCv[] = {MotionModel::kConstantVelocity};
    static constexpr MotionModel kImm[] = {MotionModel::kStationary, MotionModel::kConstantVelocity,
                                           MotionModel::kConstantAcceleration};
    auto p = name == "kcv"
                 ? std::make_unique<KinematicKalmanPredictor>("kcv", kCv, 1, kalmanNoise(options))
                 : std::make_unique<KinematicKalmanPredictor>("imm", kImm, 3, kalmanNoise(options));
    applyUncertainty(p.get(), model);
    return p;
  }
  if (name == "reach") return std::make_unique<ReachBoundPredictor>();
  if (name.rfind("reach:", 0) == 0) {  // reach:<cap in m>, "inf" for no cap
    const std::string v = name.substr(6);
    double cap = 0.0;
    if (v == "inf") {
      cap = std::numeric_limits<double>::infinity();
    } else {
      char* end = nullptr;
      cap = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(cap) || cap < 0.05 ||
          cap > 5.0) {
        if (error) {
          *error = "predictor '" + name + "': the reach cap must be a number of metres in " +
                   "[0.05, 5] or 'inf'";
        }
        return nullptr;
      }
    }
    return std::make_unique<ReachBoundPredictor>(kHumanReachSpeed, 0.05, cap);
  }
  if (error) {
    *error =
        "unknown predictor '" + name +
        "' (expected lstm, cv, ca, kcv, imm, zero, reach, reach:<cap m> or <primary>+<secondary>)";
  }
  return nullptr;
}

}  // namespace hri::prediction
