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

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({3.0, 1.0, 2.0, 4.0, 5.0}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({0.0, 10.0}, 0.95), 9.5);
  EXPECT_DOUBLE_EQ(quantile({}, 0.95), 0.0);
}

}  // namespace
}  // namespace hri::prediction
