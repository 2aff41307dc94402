// The design: a balanced Latin square, the questionnaire's scales and NASA-TLX scoring.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "study/study_design.hpp"

namespace hri::study {
namespace {

TEST(StudyDesign, LatinSquareIsBalancedForFirstOrderCarryOver) {
  const auto rows = balancedLatinSquare();
  std::set<std::pair<int, int>> neighbours;
  for (int r = 0; r < 4; ++r) {
    std::set<int> in_row(rows[r].begin(), rows[r].end());
    EXPECT_EQ(in_row.size(), 4u) << "row " << r;
    for (int c = 0; c + 1 < 4; ++c) neighbours.insert({rows[r][c], rows[r][c + 1]});
  }
  for (int c = 0; c < 4; ++c) {
    std::set<int> in_col;
    for (int r = 0; r < 4; ++r) in_col.insert(rows[r][c]);
    EXPECT_EQ(in_col.size(), 4u) << "column " << c;
  }
  // 4 rows x 3 neighbour pairs = 12 = every ordered pair of distinct conditions exactly once.
  EXPECT_EQ(neighbours.size(), 12u);
}

TEST(StudyDesign, ConditionsAreTheTwoByTwoOfTheBehaviours) {
  std::set<std::pair<int, int>> cells;
  for (const Condition& c : kConditions) cells.insert({c.velocity, c.distance});
  EXPECT_EQ(cells.size(), 4u);
  EXPECT_STREQ(findCondition("DN")->behaviour, "B1");  // low v_max, short d_max
  EXPECT_STREQ(findCondition("AF")->behaviour, "B4");  // high v_max, long d_max
  EXPECT_EQ(findCondition("XX"), nullptr);
}

TEST(StudyDesign, FifteenDistinctPairsCoverEverySubscaleFiveTimes) {
  std::set<std::string> names;
  int count[6] = {};
  for (const TlxPair& p : tlxPairs()) {
    names.insert(tlxPairItem(p));
    ++count[p.a];
    ++count[p.b];
  }
  EXPECT_EQ(names.size(), 15u);
  for (int c : count) EXPECT_EQ(c, 5);
}

TEST(StudyDesign, AnswersOffTheScaleAreRejectedWithTheReason) {
  EXPECT_FALSE(checkAnswer("DN", "tlx_effort", 35));
  EXPECT_FALSE(checkAnswer("AF", "tlx_frustration", 100));
  EXPECT_TRUE(checkAnswer("DN", "tlx_effort", 37));  // not a step of 5
  EXPECT_TRUE(checkAnswer("DN", "tlx_effort", 105));
  EXPECT_TRUE(checkAnswer("DN", "tlx_effort", -5));
  EXPECT_TRUE(checkAnswer("DN", "tlx_effort", NAN));
  EXPECT_FALSE(checkAnswer("DN", "confident_hesitant", 4));
  EXPECT_TRUE(checkAnswer("DN", "confident_hesitant", 5));
  EXPECT_TRUE(checkAnswer("DN", "confident_hesitant", 2.5));
  EXPECT_TRUE(checkAnswer("DN", "confident_hesitant", 0));
  EXPECT_NE(checkAnswer("XY", "confident_hesitant", 1)->find("unknown form 'XY'"),
            std::string::npos);
  EXPECT_NE(checkAnswer("DN", "nonsense", 1)->find("unknown item 'nonsense'"), std::string::npos);
  const TlxPair p = tlxPairs()[14];  // effort vs frustration
  EXPECT_FALSE(checkAnswer(kWeightsForm, tlxPairItem(p), p.b));
  EXPECT_TRUE(checkAnswer(kWeightsForm, tlxPairItem(p), 0));  // mental demand is not in the pair
  EXPECT_TRUE(checkAnswer(kWeightsForm, "tlx_effort", 50));   // ratings are not in the weights form
}

TEST(StudyDesign, TlxScores) {
  const std::array<double, 6> r = {60, 0, 30, 90, 45, 15};
  EXPECT_DOUBLE_EQ(tlxGlobal(r), 40.0);
  // Weights sum to 15: (60*5 + 0*0 + 30*2 + 90*4 + 45*3 + 15*1) / 15 = 870 / 15.
  EXPECT_DOUBLE_EQ(tlxWeighted(r, {5, 0, 2, 4, 3, 1}), 58.0);
  // Equal ratings: every weighting gives the same score.
  EXPECT_DOUBLE_EQ(tlxWeighted({20, 20, 20, 20, 20, 20}, {0, 1, 2, 3, 4, 5}), 20.0);
}

}  // namespace
}  // namespace hri::study
