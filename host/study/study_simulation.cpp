#include "study/study_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "study/study_design.hpp"
#include "study/study_measures.hpp"

namespace hri::study {
namespace {

bool finiteNumber(const nlohmann::json& j, const std::string& key, double& out,
                  std::string& error) {
  if (!j.contains(key)) {
    error = "missing key '" + key + "'";
    return false;
  }
  if (!j[key].is_number() || !std::isfinite(j[key].get<double>())) {
    error = "key '" + key + "' must be a finite number";
    return false;
  }
  out = j[key].get<double>();
  return true;
}

bool parseMeasure(const nlohmann::json& j, MeasureEffects& m, std::string& error) {
  if (!j.is_object()) {
    error = "must be an object";
    return false;
  }
  for (const auto& [key, value] : j.items()) {
    static const char* known[] = {"intercept", "velocity", "distance",       "interaction",
                                  "means",     "sd",       "participant_sd", "residual_sd",
                                  "icc",       "note"};
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      error = "unknown key '" + key + "'";
      return false;
    }
  }
  if (j.contains("means")) {
    const nlohmann::json& means = j["means"];
    double mu[4];
    for (int c = 0; c < 4; ++c) {
      if (!means.is_object() || !finiteNumber(means, kConditions[c].code, mu[c], error)) {
        if (!means.is_object()) error = "'means' must be an object";
        error = "means: " + error;
        return false;
      }
    }
    // DN, DF, AN, AF -> +-0.5 coded coefficients.
    m.intercept = (mu[0] + mu[1] + mu[2] + mu[3]) / 4;
    m.velocity = (mu[2] + mu[3]) / 2 - (mu[0] + mu[1]) / 2;
    m.distance = (mu[1] + mu[3]) / 2 - (mu[0] + mu[2]) / 2;
    m.interaction = (mu[3] - mu[2]) - (mu[1] - mu[0]);
  } else {
    for (auto [key, dst] : {std::pair<const char*, double*>{"intercept", &m.intercept},
                            {"velocity", &m.velocity},
                            {"distance", &m.distance},
                            {"interaction", &m.interaction}}) {
      if (!finiteNumber(j, key, *dst, error)) return false;
    }
  }
  if (j.contains("sd") || j.contains("icc")) {
    double sd = 0, icc = 0;
    if (!finiteNumber(j, "sd", sd, error) || !finiteNumber(j, "icc", icc, error)) return false;
    if (!(sd > 0) || !(icc >= 0 && icc < 1)) {
      error = "needs sd > 0 and 0 <= icc < 1";
      return false;
    }
    m.participant_sd = std::sqrt(icc) * sd;
    m.residual_sd = std::sqrt(1 - icc) * sd;
  } else {
    if (!finiteNumber(j, "participant_sd", m.participant_sd, error) ||
        !finiteNumber(j, "residual_sd", m.residual_sd, error)) {
      return false;
    }
    if (!(m.participant_sd >= 0) || !(m.residual_sd > 0)) {
      error = "needs participant_sd >= 0 and residual_sd > 0";
      return false;
    }
  }
  return true;
}

}  // namespace

bool loadEffects(const std::string& path, Effects& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    error = path + ": not JSON: " + e.what();
    return false;
  }
  if (!j.is_object() || !j.contains("measures") || !j["measures"].is_object() ||
      j["measures"].empty()) {
    error = path + ": needs a non-empty object 'measures'";
    return false;
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "measures" && key != "round" && key != "note") {
      error = path + ": unknown key '" + key + "' (known: measures, round, note)";
      return false;
    }
  }
  out = Effects{};
  if (j.contains("round")) {
    if (!j["round"].is_boolean()) {
      error = path + ": key 'round' must be true or false";
      return false;
    }
    out.round = j["round"].get<bool>();
  }
  const std::vector<std::string> names = measureNames();
  for (const auto& [name, value] : j["measures"].items()) {
    bool known = false;
    for (const std::string& n : names) known = known || n == name;
    if (!known) {
      error = path + ": unknown measure '" + name + "'";
      return false;
    }
    MeasureEffects m;
    if (!parseMeasure(value, m, error)) {
      error = path + ": measures." + name + ": " + error;
      return false;
    }
    out.measures[name] = m;
  }
  if (out.measures.count("tlx_weighted") && !out.measures.count("tlx_global")) {
    error = path + ": tlx_weighted needs tlx_global (both come from the same six ratings)";
    return false;
  }
  return true;
}

std::vector<Answer> simulateAnswers(const std::vector<Participant>& participants,
                                    const Effects& effects, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::bernoulli_distribution coin(0.5);
  const std::string stamp = utcNow();
  std::vector<Answer> out;
  auto emit = [&](const std::string& code, const std::string& form, const std::string& item,
                  double v) {
    out.push_back({code, form, item, v, stamp});
  };
  auto roundTo = [&](double v, double step, double lo, double hi) {
    if (!effects.round) return v;
    return std::clamp(std::round(v / step) * step, lo, hi);
  };
  const auto tlx_g = effects.measures.find("tlx_global");
  const auto tlx_w = effects.measures.find("tlx_weighted");
  for (const Participant& p : participants) {
    // One standard-normal participant deviation per measure, shared by the four conditions.
    // tlx_weighted reuses tlx_global's draws (scaled by its own SDs): both scores come from the
    // same six ratings, so they are nearly the same number for one person and condition.
    std::map<std::string, double> z_participant;
    for (const auto& [name, m] : effects.measures) z_participant[name] = normal(rng);
    if (z_participant.count("tlx_weighted"))
      z_participant["tlx_weighted"] = z_participant["tlx_global"];
    std::array<int, 6> weights{};
    if (tlx_g != effects.measures.end()) {
      for (const TlxPair& pair : tlxPairs()) {
        const int chosen = coin(rng) ? pair.a : pair.b;
        ++weights[chosen];
        emit(p.code, kWeightsForm, tlxPairItem(pair), chosen);
      }
    }
    for (const std::string& cond : p.order) {
      const Condition* c = findCondition(cond);
      const double v = c->velocity - 0.5, d = c->distance - 0.5;
      auto value = [&](const std::string& name, double z_residual) {
        const MeasureEffects& m = effects.measures.at(name);
        return m.intercept + m.velocity * v + m.distance * d + m.interaction * v * d +
               m.participant_sd * z_participant[name] + m.residual_sd * z_residual;
      };
      if (tlx_g != effects.measures.end()) {
        // Six ratings whose mean is the global score; with a weighted score too, the ratings are
        // spread along (w - 2.5) so that sum(w r) / 15 is exactly the weighted score
        // (sum w (w - 2.5) >= 1.5 for integer weights summing to 15).
        const double z = normal(rng);
        const double g = value("tlx_global", z);
        double spread = 0;
        if (tlx_w != effects.measures.end()) {
          double denom = 0;
          for (int w : weights) denom += w * (w - 2.5);
          spread = 15.0 * (value("tlx_weighted", z) - g) / denom;
        }
        for (int s = 0; s < 6; ++s) {
          emit(p.code, cond, tlxRatingItem(s), roundTo(g + spread * (weights[s] - 2.5), 5, 0, 100));
        }
      }
      for (const SemanticItem& s : kSemanticItems) {
        if (!effects.measures.count(s.item)) continue;
        emit(p.code, cond, s.item, roundTo(value(s.item, normal(rng)), 1, 1, kSemanticPoints));
      }
    }
  }
  return out;
}

}  // namespace hri::study
