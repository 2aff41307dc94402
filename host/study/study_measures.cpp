#include "study/study_measures.hpp"

#include <array>
#include <cstdio>
#include <map>
#include <optional>

#include "study/study_design.hpp"

namespace hri::study {

std::vector<std::string> measureNames() {
  std::vector<std::string> names = {"tlx_global", "tlx_weighted"};
  for (const SemanticItem& s : kSemanticItems) names.emplace_back(s.item);
  return names;
}

std::vector<MeasureRow> measureRows(const std::vector<Participant>& participants,
                                    const std::vector<Answer>& answers) {
  // (code, form) -> item -> value
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> by_form;
  for (const Answer& a : answers) by_form[{a.code, a.form}][a.item] = a.value;
  std::vector<MeasureRow> rows;
  for (const Participant& p : participants) {
    std::optional<std::array<int, 6>> weights;
    if (auto w = by_form.find({p.code, kWeightsForm}); w != by_form.end()) {
      std::array<int, 6> counts{};
      int answered = 0;
      for (const TlxPair& pair : tlxPairs()) {
        auto it = w->second.find(tlxPairItem(pair));
        if (it == w->second.end()) continue;
        ++answered;
        ++counts[it->second == pair.a ? pair.a : pair.b];
      }
      if (answered == 15) weights = counts;
    }
    for (const std::string& cond : p.order) {
      auto f = by_form.find({p.code, cond});
      if (f == by_form.end()) continue;
      const auto& items = f->second;
      std::array<double, 6> ratings{};
      int rated = 0;
      for (int s = 0; s < 6; ++s) {
        auto it = items.find(tlxRatingItem(s));
        if (it == items.end()) continue;
        ratings[s] = it->second;
        ++rated;
      }
      if (rated == 6) {
        rows.push_back({p.code, cond, "tlx_global", tlxGlobal(ratings)});
        if (weights) rows.push_back({p.code, cond, "tlx_weighted", tlxWeighted(ratings, *weights)});
      }
      for (const SemanticItem& s : kSemanticItems) {
        auto it = items.find(s.item);
        if (it != items.end()) rows.push_back({p.code, cond, s.item, it->second});
      }
    }
  }
  return rows;
}

std::string measureCsvHeader(bool with_study) {
  return with_study ? "study,participant,condition,measure,value\n"
                    : "participant,condition,measure,value\n";
}

std::string measureCsvLines(const std::vector<MeasureRow>& rows, int study) {
  std::string out;
  char buf[64];
  for (const MeasureRow& r : rows) {
    if (study >= 0) out += std::to_string(study) + ",";
    std::snprintf(buf, sizeof(buf), "%.17g", r.value);
    out += r.participant + "," + r.condition + "," + r.measure + "," + buf + "\n";
  }
  return out;
}

std::vector<std::string> missingItems(const std::vector<Answer>& answers, const std::string& code,
                                      const std::string& form) {
  const std::vector<std::string> items =
      form == kWeightsForm ? weightsFormItems() : conditionFormItems();
  std::vector<std::string> missing;
  for (const std::string& item : items) {
    bool found = false;
    for (const Answer& a : answers) {
      if (a.code == code && a.form == form && a.item == item) found = true;
    }
    if (!found) missing.push_back(item);
  }
  return missing;
}

}  // namespace hri::study
