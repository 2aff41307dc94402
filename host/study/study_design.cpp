#include "study/study_design.hpp"

#include <cmath>

namespace hri::study {

const Condition* findCondition(std::string_view code) {
  for (const Condition& c : kConditions) {
    if (code == c.code) return &c;
  }
  return nullptr;
}

std::array<std::array<int, 4>, 4> balancedLatinSquare() {
  // Williams design for even n: first row 0, 1, n-1, 2, n-2, ...; row r adds r modulo n.
  constexpr std::array<int, 4> first = {0, 1, 3, 2};
  std::array<std::array<int, 4>, 4> rows{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) rows[r][c] = (first[c] + r) % 4;
  }
  return rows;
}

std::array<TlxPair, 15> tlxPairs() {
  std::array<TlxPair, 15> pairs{};
  int k = 0;
  for (int a = 0; a < 6; ++a) {
    for (int b = a + 1; b < 6; ++b) pairs[k++] = {a, b};
  }
  return pairs;
}

std::string tlxRatingItem(int subscale) {
  return std::string("tlx_") + kTlxSubscales[subscale];
}

std::string tlxPairItem(const TlxPair& p) {
  return std::string("pair_") + kTlxSubscales[p.a] + "__" + kTlxSubscales[p.b];
}

std::vector<std::string> conditionFormItems() {
  std::vector<std::string> items;
  for (int s = 0; s < 6; ++s) items.push_back(tlxRatingItem(s));
  for (const SemanticItem& s : kSemanticItems) items.emplace_back(s.item);
  return items;
}

std::vector<std::string> weightsFormItems() {
  std::vector<std::string> items;
  for (const TlxPair& p : tlxPairs()) items.push_back(tlxPairItem(p));
  return items;
}

std::optional<std::string> checkAnswer(std::string_view form, std::string_view item, double value) {
  if (!std::isfinite(value)) return "value must be a finite number";
  if (form == kWeightsForm) {
    for (const TlxPair& p : tlxPairs()) {
      if (item != tlxPairItem(p)) continue;
      if (value != p.a && value != p.b) {
        return "pair " + std::string(item) + " takes " + std::to_string(p.a) + " or " +
               std::to_string(p.b);
      }
      return std::nullopt;
    }
    return "unknown item '" + std::string(item) + "' in form weights";
  }
  if (findCondition(form) == nullptr) return "unknown form '" + std::string(form) + "'";
  for (int s = 0; s < 6; ++s) {
    if (item != tlxRatingItem(s)) continue;
    if (value < 0 || value > 100 || std::fmod(value, 5.0) != 0.0) {
      return std::string(item) + " takes 0..100 in steps of 5";
    }
    return std::nullopt;
  }
  for (const SemanticItem& s : kSemanticItems) {
    if (item != s.item) continue;
    if (value < 1 || value > kSemanticPoints || std::floor(value) != value) {
      return std::string(item) + " takes 1.." + std::to_string(kSemanticPoints);
    }
    return std::nullopt;
  }
  return "unknown item '" + std::string(item) + "' in form " + std::string(form);
}

double tlxGlobal(const std::array<double, 6>& ratings) {
  double sum = 0;
  for (double r : ratings) sum += r;
  return sum / 6.0;
}

double tlxWeighted(const std::array<double, 6>& ratings, const std::array<int, 6>& weights) {
  double sum = 0;
  for (int s = 0; s < 6; ++s) sum += ratings[s] * weights[s];
  return sum / 15.0;
}

}  // namespace hri::study
