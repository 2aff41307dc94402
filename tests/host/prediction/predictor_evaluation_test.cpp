#include "prediction/predictor_evaluation.hpp"

#include <gtest/gtest.h>

#include "prediction/baseline_predictors.hpp"

namespace hri::prediction {
namespace {

HandTrajectory linearMotion(double speed) {
  HandTrajectory t;
  for (int i = 0; i < 90; ++i) {
    t.t.push_back(i / 30.0);
    t.p.emplace_back(speed * i / 30.0, 0.0, 0.8);
    t.valid.push_back(1);
  }
  return t;
}

TEST(PredictorEvaluation, ScoresAgainstTheRecordedFuture) {
  const std::vector<HandTrajectory> data{linearMotion(0.2)};
  EvaluationConfig c;
  c.dt = 0.1;
  c.steps = 5;
  ZeroVelocityPredictor zero;
  ConstantVelocityPredictor cv;
  const PredictorScores z = evaluatePredictor(zero, data, c);
  const PredictorScores v = evaluatePredictor(cv, data, c);
  ASSERT_EQ(z.ade.size(), 5u);
  EXPECT_GT(z.instants, 30u);
  EXPECT_EQ(z.instants, v.instants);
  EXPECT_EQ(z.failures, 0u);
  // Standing still at 0.2 m/s: error 0.02 m per 0.1 s step, ADE over 5 steps is 0.06 m.
  EXPECT_NEAR(z.fde[4], 0.10, 1e-9);
  EXPECT_NEAR(z.ade[4], 0.06, 1e-9);
  EXPECT_NEAR(z.p95[0], 0.02, 1e-9);
  EXPECT_LT(v.ade[4], 1e-9);
}

TEST(PredictorEvaluation, OracleIsExactOnCleanMotionAndPaysForTheJumps) {
  std::vector<HandTrajectory> data{linearMotion(0.2)};
  EvaluationConfig c;
  c.steps = 5;
  ZeroVelocityPredictor zero;
  const PredictorScores z = evaluatePredictor(zero, data, c);
  const PredictorScores clean = oracleScores(data, c, 0.1);
  EXPECT_EQ(clean.instants, z.instants);  // the same instants as the predictors
  ASSERT_EQ(clean.ade.size(), 5u);
  // Exact up to the median window's rounding at its ends (one sample = 6.7 mm here).
  EXPECT_LT(clean.ade[4], 1e-3);
  // A camera jump of 0.1 m in one sample: the raw target jumps, the oracle (median) does not.
  data[0].p[60].x() += 0.1;
  const PredictorScores jumpy = oracleScores(data, c, 0.1);
  // The instant whose 0.1 s target is that sample pays ~0.1 m; the median window around a few
  // neighbours shifts by one sample rank (6.7 mm) at most.
  const double total = jumpy.fde[0] * static_cast<double>(jumpy.instants);
  EXPECT_GT(total, 0.09);
  EXPECT_LT(total, 0.13);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({3.0, 1.0, 2.0, 4.0, 5.0}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({0.0, 10.0}, 0.95), 9.5);
  EXPECT_DOUBLE_EQ(quantile({}, 0.95), 0.0);
}

}  // namespace
}  // namespace hri::prediction
