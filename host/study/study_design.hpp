#pragma once
// The paper's Experiment 2 design: a repeated-measures 2 x 2 (velocity profile x interaction
// distance), the four behaviours as conditions, and the questionnaire asked after each condition.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hri::study {

// One condition: a behaviour preset (docs/behaviours.md) seen as velocity x distance levels.
// Deceleration = low v_max (avoiding can only slow the arm down), acceleration = high v_max.
struct Condition {
  const char* code;       // DN, DF, AN, AF: Deceleration/Acceleration + Near/Far
  const char* behaviour;  // B1..B4
  const char* label;      // as in the paper's tables
  int velocity;           // 0 deceleration, 1 acceleration
  int distance;           // 0 short (near), 1 long (far)
};
inline constexpr std::array<Condition, 4> kConditions = {{
    {"DN", "B1", "Deceleration + near", 0, 0},
    {"DF", "B2", "Deceleration + far", 0, 1},
    {"AN", "B3", "Acceleration + near", 1, 0},
    {"AF", "B4", "Acceleration + far", 1, 1},
}};
const Condition* findCondition(std::string_view code);

// Balanced Latin square for 4 conditions: every condition once per row and per column, and every
// ordered pair of neighbours exactly once over the four rows (first-order carry-over balanced).
// Row r is the order of condition indices for participants assigned to r.
std::array<std::array<int, 4>, 4> balancedLatinSquare();

// NASA-TLX (Hart & Staveland 1988): six subscales rated 0..100 in steps of 5, and 15 pairwise
// comparisons "which contributed more to the workload" giving each subscale a weight 0..5.
inline constexpr std::array<const char*, 6> kTlxSubscales = {
    "mental_demand", "physical_demand", "temporal_demand", "performance", "effort", "frustration"};
inline constexpr std::array<const char*, 6> kTlxLabels = {
    "Mental demand", "Physical demand", "Temporal demand", "Performance", "Effort", "Frustration"};
struct TlxPair {
  int a, b;  // subscale indices, a < b
};
std::array<TlxPair, 15> tlxPairs();
std::string tlxRatingItem(int subscale);    // "tlx_<subscale>"
std::string tlxPairItem(const TlxPair& p);  // "pair_<a>__<b>"; value: the chosen subscale index

// The paper's 10 bipolar adjective scales on a four-point scale: 1 = the first-named pole,
// 4 = the second (the direction the paper's descriptive table implies, docs/study.md).
struct SemanticItem {
  const char* item;  // answer/measure name
  const char* left;
  const char* right;
};
inline constexpr std::array<SemanticItem, 10> kSemanticItems = {{
    {"aggressive_gentle", "aggressive", "gentle"},
    {"authoritarian_polite", "authoritarian", "polite"},
    {"confident_hesitant", "confident", "hesitant"},
    {"solid_fragile", "solid", "fragile"},
    {"strong_weak", "strong", "weak"},
    {"smooth_rough", "smooth", "rough"},
    {"rigid_flexible", "rigid", "flexible"},
    {"tender_sensitive", "tender", "sensitive"},
    {"inspires_confidence", "inspires confidence", "does not inspire confidence"},
    {"sympathetic_antipathetic", "sympathetic", "antipathetic"},
}};
inline constexpr int kSemanticPoints = 4;

// Forms: one per condition (code as the form name: TLX ratings + semantic items) and one per
// participant, "weights" (the 15 pairwise comparisons, asked once after the last condition).
inline constexpr const char* kWeightsForm = "weights";
std::vector<std::string> conditionFormItems();
std::vector<std::string> weightsFormItems();

// Checks one answer: form and item exist and value is on the item's scale. Error text otherwise.
std::optional<std::string> checkAnswer(std::string_view form, std::string_view item, double value);

// Scores. ratings: the six subscales 0..100. weights: each subscale's count of wins (sum 15).
double tlxGlobal(const std::array<double, 6>& ratings);
double tlxWeighted(const std::array<double, 6>& ratings, const std::array<int, 6>& weights);

}  // namespace hri::study
