// Measures from answers, and synthetic studies with known effects.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "study/study_design.hpp"
#include "study/study_measures.hpp"
#include "study/study_plan.hpp"
#include "study/study_simulation.hpp"

namespace hri::study {
namespace {

std::map<std::string, double> byKey(const std::vector<MeasureRow>& rows) {
  std::map<std::string, double> m;
  for (const MeasureRow& r : rows) m[r.participant + "/" + r.condition + "/" + r.measure] = r.value;
  return m;
}

TEST(StudyMeasures, GlobalAndWeightedTlxFromTheAnswersAndNothingFromAnIncompleteForm) {
  const std::vector<Participant> ps = makePlan(2, 1);
  const std::string a = ps[0].code, b = ps[1].code;
  std::vector<Answer> answers;
  const std::array<double, 6> r = {60, 0, 30, 90, 45, 15};
  for (int s = 0; s < 6; ++s) answers.push_back({a, "DN", tlxRatingItem(s), r[s], ""});
  answers.push_back({a, "DN", "smooth_rough", 3, ""});
  // Weights: the higher-index subscale wins every pair -> weights 0,1,2,3,4,5.
  for (const TlxPair& p : tlxPairs())
    answers.push_back({a, kWeightsForm, tlxPairItem(p), double(p.b), ""});
  for (int s = 0; s < 5; ++s)
    answers.push_back({b, "AF", tlxRatingItem(s), 50, ""});  // one missing
  answers.push_back({b, "AF", "strong_weak", 1, ""});
  const auto m = byKey(measureRows(ps, answers));
  EXPECT_DOUBLE_EQ(m.at(a + "/DN/tlx_global"), 40.0);
  EXPECT_DOUBLE_EQ(m.at(a + "/DN/tlx_weighted"),
                   (0 * 60 + 0 + 2 * 30 + 3 * 90 + 4 * 45 + 5 * 15) / 15.0);
  EXPECT_DOUBLE_EQ(m.at(a + "/DN/smooth_rough"), 3);
  EXPECT_EQ(m.count(b + "/AF/tlx_global"), 0u);
  EXPECT_EQ(m.count(b + "/AF/tlx_weighted"), 0u);
  EXPECT_DOUBLE_EQ(m.at(b + "/AF/strong_weak"), 1);
  EXPECT_EQ(m.size(), 4u);
  EXPECT_EQ(missingItems(answers, b, "AF").size(), conditionFormItems().size() - 6);
  EXPECT_TRUE(missingItems(answers, a, kWeightsForm).empty());
}

std::string writeEffects(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

TEST(StudySimulation, EffectsFilesAreCheckedAndNamed) {
  Effects e;
  std::string error;
  EXPECT_FALSE(loadEffects("/nonexistent.json", e, error));
  EXPECT_FALSE(loadEffects(writeEffects("e1", R"({"measures": {"bogus": {}}})"), e, error));
  EXPECT_NE(error.find("unknown measure 'bogus'"), std::string::npos) << error;
  EXPECT_FALSE(loadEffects(writeEffects("e2", R"({"measures": {"strong_weak": {"intercept": 2,
      "velocity": 0, "distance": 0, "interaction": 0, "participant_sd": 0.5}}})"),
                           e, error));
  EXPECT_NE(error.find("measures.strong_weak: missing key 'residual_sd'"), std::string::npos)
      << error;
  EXPECT_FALSE(loadEffects(writeEffects("e3", R"({"measures": {"strong_weak": {"means":
      {"DN": 1, "DF": 1, "AN": 1, "AF": "x"}, "sd": 1, "icc": 0.5}}})"),
                           e, error));
  EXPECT_NE(error.find("means: key 'AF' must be a finite number"), std::string::npos) << error;
  EXPECT_FALSE(loadEffects(writeEffects("e4", R"({"measures": {"strong_weak": {"means":
      {"DN": 1, "DF": 1, "AN": 1, "AF": 1}, "sd": 1, "icc": 1.0}}})"),
                           e, error));
  EXPECT_NE(error.find("icc"), std::string::npos) << error;
  EXPECT_FALSE(loadEffects(writeEffects("e5", R"({"measures": {"tlx_weighted": {"means":
      {"DN": 1, "DF": 1, "AN": 1, "AF": 1}, "sd": 1, "icc": 0.5}}})"),
                           e, error));
  EXPECT_NE(error.find("tlx_weighted needs tlx_global"), std::string::npos) << error;
  EXPECT_FALSE(loadEffects(writeEffects("e6", R"({"measures": {}, "extra": 1})"), e, error));
}

TEST(StudySimulation, ConditionMeansBecomeMainEffectsAndTheDifferenceOfDifferences) {
  Effects e;
  std::string error;
  ASSERT_TRUE(loadEffects(writeEffects("m", R"({"measures": {"strong_weak": {"means":
      {"DN": 2.0, "DF": 2.2, "AN": 1.6, "AF": 2.0}, "sd": 0.8, "icc": 0.25}}})"),
                          e, error))
      << error;
  const MeasureEffects& m = e.measures.at("strong_weak");
  EXPECT_NEAR(m.intercept, 1.95, 1e-12);
  EXPECT_NEAR(m.velocity, 1.8 - 2.1, 1e-12);
  EXPECT_NEAR(m.distance, 2.1 - 1.8, 1e-12);
  EXPECT_NEAR(m.interaction, (2.0 - 1.6) - (2.2 - 2.0), 1e-12);
  EXPECT_NEAR(m.participant_sd, 0.4, 1e-12);
  EXPECT_NEAR(m.residual_sd * m.residual_sd + m.participant_sd * m.participant_sd, 0.64, 1e-12);
}

TEST(StudySimulation, ManySyntheticParticipantsShowTheirConditionMeans) {
  Effects e;
  std::string error;
  ASSERT_TRUE(loadEffects(writeEffects("big", R"({"measures": {
      "tlx_global": {"means": {"DN": 30, "DF": 26, "AN": 28, "AF": 20}, "sd": 10, "icc": 0.5},
      "tlx_weighted": {"means": {"DN": 33, "DF": 27, "AN": 31, "AF": 21}, "sd": 12, "icc": 0.5},
      "confident_hesitant": {"means": {"DN": 2.6, "DF": 2.5, "AN": 2.2, "AF": 2.3}, "sd": 0.9,
                             "icc": 0.6}}})"),
                          e, error))
      << error;
  const int n = 4000;
  const std::vector<Participant> ps = makePlan(n, 5);
  const std::vector<MeasureRow> rows = measureRows(ps, simulateAnswers(ps, e, 5));
  std::map<std::string, std::pair<double, int>> sums;
  for (const MeasureRow& r : rows) {
    auto& s = sums[r.measure + "/" + r.condition];
    s.first += r.value;
    ++s.second;
  }
  const std::map<std::string, double> expected = {
      {"tlx_global/DN", 30},   {"tlx_global/AF", 20},          {"tlx_weighted/DN", 33},
      {"tlx_weighted/DF", 27}, {"confident_hesitant/AN", 2.2}, {"confident_hesitant/AF", 2.3}};
  for (const auto& [key, mean] : expected) {
    const auto& s = sums.at(key);
    ASSERT_EQ(s.second, n) << key;
    const double sd = key.rfind("tlx_weighted", 0) == 0 ? 12 : key.rfind("tlx", 0) == 0 ? 10 : 0.9;
    EXPECT_NEAR(s.first / n, mean, 5 * sd / std::sqrt(n)) << key;  // 5 standard errors
  }
}

TEST(StudySimulation, RoundedAnswersLieOnTheFormsScales) {
  Effects e;
  std::string error;
  ASSERT_TRUE(loadEffects(writeEffects("round", R"({"round": true, "measures": {
      "tlx_global": {"means": {"DN": 30, "DF": 26, "AN": 28, "AF": 20}, "sd": 40, "icc": 0.5},
      "solid_fragile": {"means": {"DN": 2, "DF": 2, "AN": 2, "AF": 2}, "sd": 3, "icc": 0.5}}})"),
                          e, error))
      << error;
  const std::vector<Participant> ps = makePlan(50, 2);
  for (const Answer& a : simulateAnswers(ps, e, 2)) {
    const std::string form = a.form;
    EXPECT_FALSE(checkAnswer(form, a.item, a.value)) << a.item << " " << a.value;
  }
}

}  // namespace
}  // namespace hri::study
