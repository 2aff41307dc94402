#include "prediction/predictor_factory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "prediction/baseline_predictors.hpp"
#include "prediction/covering_predictor.hpp"
#include "prediction/expert_selection_predictor.hpp"
#include "prediction/lstm_predictor.hpp"
#include "prediction/motion_gated_predictor.hpp"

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
// "select[:E1/E2/...][:tau=S][:beta=B][:hold=M][:prior=E][:prior_margin=M][:dwell=S]"
// (ExpertSelectionPredictor; default experts kDefaultSelectionExperts, default parameters
// ExpertSelectionConfig's; the prior is named by its entry in the expert list).
std::unique_ptr<HandPredictor> makeSelection(const std::string& name, const lstm::ModelFile* model,
                                             std::string* error, const PredictorOptions& options) {
  const auto fail = [&](const std::string& what) -> std::unique_ptr<HandPredictor> {
    if (error) {
      *error = "predictor '" + name + "': " + what +
               " (expected select[:EXPERT/EXPERT...][:tau=S][:beta=B][:hold=M][:prior=EXPERT]"
               "[:prior_margin=M][:dwell=S], e.g. select:zero/kcv/imm/lstm:tau=2:hold=0.2)";
    }
    return nullptr;
  };
  std::string experts = kDefaultSelectionExperts;
  ExpertSelectionConfig config;
  size_t pos = name.find(':');
  bool have_experts = false;
  std::string prior;
  while (pos != std::string::npos) {
    const size_t end = name.find(':', pos + 1);
    const std::string token =
        name.substr(pos + 1, end == std::string::npos ? std::string::npos : end - pos - 1);
    pos = end;
    const size_t eq = token.find('=');
    if (eq == std::string::npos) {
      if (have_experts || token.empty()) return fail("one expert list expected");
      experts = token;
      have_experts = true;
      continue;
    }
    const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
    if (key == "prior") {
      if (value.empty() || !prior.empty()) return fail("one prior expert expected");
      prior = value;
      continue;
    }
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if (value.empty() || stop != value.c_str() + value.size() || !std::isfinite(v)) {
      return fail("'" + token + "' is not key=<number>");
    }
    if (key == "tau") {
      config.memory_s = v;
    } else if (key == "beta") {
      config.softmax_beta = v;
    } else if (key == "hold") {
      config.hold_margin = v;
    } else if (key == "prior_margin") {
      config.prior_margin = v;
    } else if (key == "dwell") {
      config.min_dwell_s = v;
    } else {
      return fail("unknown parameter '" + key + "'");
    }
  }
  std::vector<std::unique_ptr<HandPredictor>> list;
  int prior_index = -1;
  size_t start = 0;
  while (start <= experts.size()) {
    const size_t slash = experts.find('/', start);
    const std::string e =
        experts.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    start = slash == std::string::npos ? experts.size() + 1 : slash + 1;
    if (e.empty() || e.rfind("select", 0) == 0) return fail("expert '" + e + "'");
    if (e == prior && prior_index < 0) prior_index = static_cast<int>(list.size());
    std::string sub_error;
    auto p = makePredictor(e, model, &sub_error, options);
    if (!p) return fail(sub_error);
    list.push_back(std::move(p));
  }
  if (!prior.empty()) {
    if (prior_index < 0) return fail("prior '" + prior + "' is not in the expert list");
    config.prior = prior_index;
  }
  const std::string bad = ExpertSelectionPredictor::check(config, static_cast<int>(list.size()));
  if (!bad.empty()) return fail(bad);
  return std::make_unique<ExpertSelectionPredictor>(name, std::move(list), config);
}

// Position of c in s at or after from, outside [...] (an expert with its own parameters, e.g.
// gate:zero/[select:zero/kcv:tau=4]); npos if none.
size_t findOutsideBrackets(const std::string& s, char c, size_t from) {
  int depth = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '[') ++depth;
    if (s[i] == ']') --depth;
    if (i >= from && depth == 0 && s[i] == c) return i;
  }
  return std::string::npos;
}
std::string unbracket(const std::string& s) {
  return s.size() >= 2 && s.front() == '[' && s.back() == ']' ? s.substr(1, s.size() - 2) : s;
}

// "gate[:REST/MOVING][:k=K][:v=V][:w=S][:off=R][:hold=S][:vmax=V]" (MotionGatedPredictor; default
// experts kDefaultGateExperts, default parameters MotionGateConfig's; the noise is the source's,
// or human-assembly's when none is given). An expert with parameters of its own goes in [...].
std::unique_ptr<HandPredictor> makeGate(const std::string& name, const lstm::ModelFile* model,
                                        std::string* error, const PredictorOptions& options) {
  const auto fail = [&](const std::string& what) -> std::unique_ptr<HandPredictor> {
    if (error) {
      *error = "predictor '" + name + "': " + what +
               " (expected gate[:REST/MOVING][:k=K][:v=M/S][:w=S][:off=R][:hold=S][:vmax=V], e.g. "
               "gate:zero/kcv:k=4:v=0.05)";
    }
    return nullptr;
  };
  std::string experts = kDefaultGateExperts;
  MotionGateConfig config;
  if (options.noise.sigma_m > 0.0 && options.noise.median_step_s > 0.0) {
    config.sigma_m = options.noise.sigma_m;
    config.step_s = options.noise.median_step_s;
  } else {
    config.sigma_m = kReferenceSigmaM;
    config.step_s = kReferenceStepS;
  }
  size_t pos = findOutsideBrackets(name, ':', 0);
  bool have_experts = false;
  while (pos != std::string::npos) {
    const size_t end = findOutsideBrackets(name, ':', pos + 1);
    const std::string token =
        name.substr(pos + 1, end == std::string::npos ? std::string::npos : end - pos - 1);
    pos = end;
    const size_t eq = findOutsideBrackets(token, '=', 0);
    if (eq == std::string::npos) {
      if (have_experts || token.empty()) return fail("one expert pair expected");
      experts = token;
      have_experts = true;
      continue;
    }
    const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if (value.empty() || stop != value.c_str() + value.size() || !std::isfinite(v)) {
      return fail("'" + token + "' is not key=<number>");
    }
    if (key == "k") {
      config.k_sigma = v;
    } else if (key == "v") {
      config.min_speed_mps = v;
    } else if (key == "w") {
      config.window_s = v;
    } else if (key == "off") {
      config.off_ratio = v;
    } else if (key == "hold") {
      config.hold_s = v;
    } else if (key == "vmax") {
      config.max_speed_mps = v;
    } else {
      return fail("unknown parameter '" + key + "'");
    }
  }
  const size_t slash = findOutsideBrackets(experts, '/', 0);
  if (slash == std::string::npos ||
      findOutsideBrackets(experts, '/', slash + 1) != std::string::npos) {
    return fail("two experts REST/MOVING expected");
  }
  const std::string rest_name = unbracket(experts.substr(0, slash)),
                    moving_name = unbracket(experts.substr(slash + 1));
  for (const std::string& e : {rest_name, moving_name}) {
    if (e.empty() || e.rfind("gate", 0) == 0) return fail("expert '" + e + "'");
  }
  std::string sub_error;
  auto rest = makePredictor(rest_name, model, &sub_error, options);
  if (!rest) return fail(sub_error);
  auto moving = makePredictor(moving_name, model, &sub_error, options);
  if (!moving) return fail(sub_error);
  const std::string bad = MotionGatedPredictor::check(config);
  if (!bad.empty()) return fail(bad);
  return std::make_unique<MotionGatedPredictor>(name, std::move(rest), std::move(moving), config);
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
  // "<primary>+<secondary>": the primary's forecast, enlarged per step to cover the secondary's
  // (the enclosing sphere); "<primary>^<secondary>": the same cover centred on the primary.
  const size_t cover = name.find_first_of("+^");
  if (cover != std::string::npos) {
    const std::string a = name.substr(0, cover), b = name.substr(cover + 1);
    if (a.empty() || b.empty() || b.find_first_of("+^") != std::string::npos) {
      if (error) {
        *error = "predictor '" + name +
                 "': expected <primary>+<secondary> or <primary>^<secondary>, e.g. lstm+cv";
      }
      return nullptr;
    }
    std::string sub_error;
    auto primary = makePredictor(a, model, &sub_error, options);
    auto secondary = primary ? makePredictor(b, model, &sub_error, options) : nullptr;
    if (!secondary) {
      if (error) *error = "predictor '" + name + "': " + sub_error;
      return nullptr;
    }
    return std::make_unique<CoveringPredictor>(
        std::move(primary), std::move(secondary),
        name[cover] == '^' ? CoverShape::kAnchored : CoverShape::kEnclosing);
  }
  if (name == "select" || name.rfind("select:", 0) == 0) {
    return makeSelection(name, model, error, options);
  }
  if (name == "gate" || name.rfind("gate:", 0) == 0) return makeGate(name, model, error, options);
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
    *error = "unknown predictor '" + name +
             "' (expected lstm, cv, ca, kcv, imm, zero, reach, reach:<cap m>, select[:...], "
             "gate[:...], "
             "<primary>+<secondary> or <primary>^<secondary>)";
  }
  return nullptr;
}

}  // namespace hri::prediction
