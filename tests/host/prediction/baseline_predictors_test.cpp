#include "prediction/baseline_predictors.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace hri::prediction {
namespace {

Eigen::Vector3d along(double t) {
  return Eigen::Vector3d(0.2 + 0.3 * t, -0.1 + 0.1 * t, 0.8 - 0.05 * t);
}

TEST(ConstantVelocityPredictor, ExtrapolatesLinearMotionExactly) {
  ConstantVelocityPredictor p;
  for (int i = 0; i <= 30; ++i) p.observe(i / 30.0, along(i / 30.0), true);
  Eigen::Vector3d out[5];
  ASSERT_TRUE(p.predict(0.1, 5, out));
  for (int k = 0; k < 5; ++k) EXPECT_LT((out[k] - along(1.0 + 0.1 * (k + 1))).norm(), 1e-9);
}

TEST(ConstantVelocityPredictor, ExtrapolatesFromTheLastObservationTime) {
  ConstantVelocityPredictor p;
  for (int i = 0; i <= 30; ++i) p.observe(i / 30.0, along(i / 30.0), true);
  p.observe(1.1, Eigen::Vector3d::Zero(), false);  // hand not detected in the latest frame
  Eigen::Vector3d out[1];
  ASSERT_TRUE(p.predict(0.1, 1, out));
  EXPECT_LT((out[0] - along(1.2)).norm(), 1e-9);
}

TEST(ZeroVelocityPredictor, HoldsTheFilteredPosition) {
  ZeroVelocityPredictor p;
  for (int i = 0; i <= 30; ++i) p.observe(i / 30.0, along(i / 30.0), true);
  Eigen::Vector3d out[3];
  ASSERT_TRUE(p.predict(0.1, 3, out));
  for (int k = 0; k < 3; ++k) EXPECT_LT((out[k] - along(1.0)).norm(), 1e-9);
}

TEST(Predictors, RefuseWithoutFreshHistoryOrBadArguments) {
  ZeroVelocityPredictor z;
  ConstantVelocityPredictor cv;
  ConstantAccelerationKalmanPredictor ca;
  Eigen::Vector3d out[4];
  for (HandPredictor* p : std::initializer_list<HandPredictor*>{&z, &cv, &ca}) {
    EXPECT_FALSE(p->predict(0.1, 4, out)) << p->name();
    for (int i = 0; i <= 30; ++i) p->observe(i / 30.0, along(i / 30.0), true);
    EXPECT_TRUE(p->predict(0.1, 4, out)) << p->name();
    EXPECT_FALSE(p->predict(0.0, 4, out)) << p->name();
    EXPECT_FALSE(p->predict(0.1, 0, out)) << p->name();
    EXPECT_FALSE(p->predict(0.1, 4, nullptr)) << p->name();
    p->observe(1.5, Eigen::Vector3d::Zero(), false);  // hand lost for 0.5 s
    EXPECT_FALSE(p->predict(0.1, 4, out)) << p->name();
    p->reset();
    EXPECT_FALSE(p->predict(0.1, 4, out)) << p->name();
  }
}

TEST(ConstantAccelerationKalmanPredictor, TracksAcceleratingMotion) {
  ConstantAccelerationKalmanPredictor p;
  const Eigen::Vector3d a(0.4, -0.2, 0.1), v0(0.1, 0.0, -0.1), p0(0.3, 0.0, 0.8);
  auto at = [&](double t) -> Eigen::Vector3d { return p0 + v0 * t + 0.5 * a * t * t; };
  for (int i = 0; i <= 60; ++i) p.observe(i / 30.0, at(i / 30.0), true);
  Eigen::Vector3d out[5];
  ASSERT_TRUE(p.predict(0.1, 5, out));
  for (int k = 0; k < 5; ++k) EXPECT_LT((out[k] - at(2.0 + 0.1 * (k + 1))).norm(), 2e-3) << k;
}

TEST(ConstantAccelerationKalmanPredictor, GatesASingleCameraJump) {
  ConstantAccelerationKalmanPredictor p;
  for (int i = 0; i <= 45; ++i) {
    Eigen::Vector3d q(0.3, 0.0, 0.8);
    if (i == 45) q.z() += 0.13;
    p.observe(i / 30.0, q, true);
  }
  Eigen::Vector3d out[1];
  ASSERT_TRUE(p.predict(0.1, 1, out));
  EXPECT_LT((out[0] - Eigen::Vector3d(0.3, 0.0, 0.8)).norm(), 5e-3);
}

TEST(ReachBoundPredictor, RadiusGrowsAtTwoMetresPerSecond) {
  ReachBoundPredictor p(2.0, 0.05, std::numeric_limits<double>::infinity());
  for (int i = 0; i <= 30; ++i) p.observe(i / 30.0, along(1.0), true);
  Eigen::Vector3d out[10];
  ASSERT_TRUE(p.predict(0.05, 10, out));
  EXPECT_NEAR(p.uncertaintyRadius(0), 0.05 + 2.0 * 0.05, 1e-12);
  EXPECT_NEAR(p.uncertaintyRadius(9), 0.05 + 2.0 * 0.5, 1e-12);
  EXPECT_LT((out[9] - along(1.0)).norm(), 1e-9);
}

TEST(ReachBoundPredictor, RadiusStopsGrowingAtTheCap) {
  ReachBoundPredictor p;  // default cap
  for (int i = 0; i <= 30; ++i) p.observe(i / 30.0, along(1.0), true);
  Eigen::Vector3d out[10];
  ASSERT_TRUE(p.predict(0.1, 10, out));
  EXPECT_NEAR(p.uncertaintyRadius(0), 0.05 + 2.0 * 0.1, 1e-12);  // below the cap: unchanged
  EXPECT_DOUBLE_EQ(p.uncertaintyRadius(9), ReachBoundPredictor::kDefaultMaxRadiusM);
  for (int k = 1; k < 10; ++k) EXPECT_GE(p.uncertaintyRadius(k), p.uncertaintyRadius(k - 1));
}

TEST(UncertaintyTable, DefaultsToReachAndExtendsTheLastIncrement) {
  UncertaintyTable t;
  EXPECT_NEAR(t.at(0), kHumanReachSpeed * 0.1, 1e-12);
  const double r[3] = {0.01, 0.02, 0.04};
  t.set(r, 3);
  EXPECT_DOUBLE_EQ(t.at(1), 0.02);
  EXPECT_NEAR(t.at(4), 0.08, 1e-12);
  EXPECT_GE(t.at(kMaxPredictionSteps + 5), t.at(4));
}

}  // namespace
}  // namespace hri::prediction
