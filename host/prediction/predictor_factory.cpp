#include "prediction/predictor_factory.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "prediction/baseline_predictors.hpp"
#include "prediction/covering_predictor.hpp"
#include "prediction/lstm_predictor.hpp"

namespace hri::prediction {

namespace {
template <class P>
void applyUncertainty(P* p, const lstm::ModelFile* model) {
  if (model == nullptr) return;
  const auto it = model->uncertainty_p95.find(p->name());
  if (it == model->uncertainty_p95.end()) return;
  UncertaintyTable t;
  t.set(it->second.data(), static_cast<int>(it->second.size()));
  p->setUncertainty(t);
}
}  // namespace

std::unique_ptr<HandPredictor> makePredictor(const std::string& name, const lstm::ModelFile* model,
                                             std::string* error) {
  // "<primary>+<secondary>": the primary's forecast, enlarged per step to cover the secondary's.
  const size_t plus = name.find('+');
  if (plus != std::string::npos) {
    const std::string a = name.substr(0, plus), b = name.substr(plus + 1);
    if (a.empty() || b.empty() || b.find('+') != std::string::npos) {
      if (error) *error = "predictor '" + name + "': expected <primary>+<secondary>, e.g. lstm+cv";
      return nullptr;
    }
    std::string sub_error;
    auto primary = makePredictor(a, model, &sub_error);
    auto secondary = primary ? makePredictor(b, model, &sub_error) : nullptr;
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
    return std::make_unique<LstmPredictor>(*model);
  }
  if (name == "zero") {
    auto p = std::make_unique<ZeroVelocityPredictor>();
    applyUncertainty(p.get(), model);
    return p;
  }
  if (name == "cv") {
    auto p = std::make_unique<ConstantVelocityPredictor>();
    applyUncertainty(p.get(), model);
    return p;
  }
  if (name == "ca") {
    auto p = std::make_unique<ConstantAccelerationKalmanPredictor>();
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
    *error = "unknown predictor '" + name +
             "' (expected lstm, cv, ca, zero, reach, reach:<cap m> or <primary>+<secondary>)";
  }
  return nullptr;
}

}  // namespace hri::prediction
