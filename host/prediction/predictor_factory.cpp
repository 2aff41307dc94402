#include "prediction/predictor_factory.hpp"

#include "prediction/baseline_predictors.hpp"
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
  if (error) *error = "unknown predictor '" + name + "' (expected lstm, cv, ca, zero or reach)";
  return nullptr;
}

}  // namespace hri::prediction
