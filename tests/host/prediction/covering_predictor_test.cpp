#include "prediction/covering_predictor.hpp"

#include <gtest/gtest.h>

#include <random>

#include "prediction/baseline_predictors.hpp"
#include "prediction/predictor_factory.hpp"
#include "support/allocation_counter.hpp"

namespace hri::prediction {
namespace {

bool contains(const Sphere& outer, const Sphere& inner) {
  return (inner.center - outer.center).norm() + inner.radius <= outer.radius + 1e-12;
}

TEST(EnclosingSphere, IsTheSmallestSphereHoldingBoth) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5), r(0.0, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const Sphere a{Eigen::Vector3d(u(rng), u(rng), u(rng)), r(rng)};
    const Sphere b{Eigen::Vector3d(u(rng), u(rng), u(rng)), r(rng)};
    const Sphere s = enclosingSphere(a, b);
    ASSERT_TRUE(contains(s, a)) << i;
    ASSERT_TRUE(contains(s, b)) << i;
    // Lower bound of any enclosing sphere: half the span along the centres' line, and each radius.
    const double lower =
        std::max({0.5 * ((a.center - b.center).norm() + a.radius + b.radius), a.radius, b.radius});
    ASSERT_NEAR(s.radius, lower, 1e-12) << i;
  }
  const Sphere big{Eigen::Vector3d::Zero(), 1.0}, small{Eigen::Vector3d(0.2, 0, 0), 0.1};
  EXPECT_EQ(enclosingSphere(big, small).center, big.center);
  EXPECT_EQ(enclosingSphere(small, big).radius, 1.0);
}

// A hand moving at constant speed along x, seen at 30 Hz.
template <class P>
void feedMovingHand(P& p, double speed, double duration) {
  for (double t = 0.0; t <= duration + 1e-9; t += 1.0 / 30.0) {
    p.observe(t, Eigen::Vector3d(0.3 + speed * t, 0.1, 0.8), true);
  }
}

TEST(CoveringPredictor, EachStepCoversBothForecastsAndTheirRadii) {
  CoveringPredictor cover(std::make_unique<ZeroVelocityPredictor>(),
                          std::make_unique<ConstantVelocityPredictor>());
  ZeroVelocityPredictor zero;
  ConstantVelocityPredictor cv;
  EXPECT_STREQ(cover.name(), "zero+cv");
  feedMovingHand(cover, 1.2, 1.5);
  feedMovingHand(zero, 1.2, 1.5);
  feedMovingHand(cv, 1.2, 1.5);
  constexpr int kSteps = 10;
  Eigen::Vector3d out[kSteps], pz[kSteps], pc[kSteps];
  ASSERT_TRUE(cover.predict(0.1, kSteps, out));
  ASSERT_TRUE(zero.predict(0.1, kSteps, pz));
  ASSERT_TRUE(cv.predict(0.1, kSteps, pc));
  for (int k = 0; k < kSteps; ++k) {
    const Sphere s{out[k], cover.uncertaintyRadius(k)};
    EXPECT_TRUE(contains(s, {pz[k], zero.uncertaintyRadius(k)})) << k;
    EXPECT_TRUE(contains(s, {pc[k], cv.uncertaintyRadius(k)})) << k;
  }
  // The forecasts part ways at 1.2 m/s: the last step's sphere spans the gap between them.
  EXPECT_GT(cover.uncertaintyRadius(kSteps - 1), 0.5 * (pc[kSteps - 1] - pz[kSteps - 1]).norm());
  // The hand's speed for the reaction margin is the faster forecast's (constant velocity here),
  // not the speed of the enclosing centre, which lies between the two.
  const Eigen::Vector3d last(0.3 + 1.2 * 1.5, 0.1, 0.8);
  EXPECT_NEAR(cover.firstStepSpeed(last, 0.1, out), cv.firstStepSpeed(last, 0.1, pc), 1e-9);
  EXPECT_GT(cover.firstStepSpeed(last, 0.1, out), 1.0);
  EXPECT_GT(cover.firstStepSpeed(last, 0.1, out), (out[0] - last).norm() / 0.1 + 0.1);
}

TEST(CoveringPredictor, KeepsThePrimaryWhereBothAgreeAndAllocatesNothing) {
  CoveringPredictor cover(std::make_unique<ZeroVelocityPredictor>(),
                          std::make_unique<ConstantVelocityPredictor>());
  ZeroVelocityPredictor zero;
  feedMovingHand(cover, 0.0, 1.5);  // a hand at rest: constant velocity forecasts no motion
  feedMovingHand(zero, 0.0, 1.5);
  Eigen::Vector3d out[5], pz[5];
  ASSERT_TRUE(zero.predict(0.1, 5, pz));
  {
    test::ScopedAllocationCounter counter;
    ASSERT_TRUE(cover.predict(0.1, 5, out));
    EXPECT_EQ(counter.count().allocations, 0u);
  }
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT((out[k] - pz[k]).norm(), 1e-6) << k;
    EXPECT_NEAR(cover.uncertaintyRadius(k), zero.uncertaintyRadius(k), 1e-6) << k;
  }
}

TEST(CoveringPredictor, FailsWhenThePrimaryCannotPredict) {
  CoveringPredictor cover(std::make_unique<ConstantVelocityPredictor>(),
                          std::make_unique<ZeroVelocityPredictor>());
  Eigen::Vector3d out[3];
  EXPECT_FALSE(cover.predict(0.1, 3, out));  // no history at all
}

TEST(PredictorFactory, BuildsCoveringPairsAndNamesWhatIsWrong) {
  std::string err;
  auto p = makePredictor("zero+cv", nullptr, &err);
  ASSERT_NE(p, nullptr) << err;
  EXPECT_STREQ(p->name(), "zero+cv");
  for (const char* bad : {"+cv", "zero+", "zero+cv+ca"}) {
    err.clear();
    EXPECT_EQ(makePredictor(bad, nullptr, &err), nullptr) << bad;
    EXPECT_NE(err.find("expected <primary>+<secondary>"), std::string::npos) << err;
  }
  err.clear();
  EXPECT_EQ(makePredictor("lstm+cv", nullptr, &err), nullptr);
  EXPECT_NE(err.find("'lstm+cv': predictor 'lstm' needs a weights file"), std::string::npos) << err;
  err.clear();
  EXPECT_EQ(makePredictor("cv+kalman", nullptr, &err), nullptr);
  EXPECT_NE(err.find("unknown predictor 'kalman'"), std::string::npos) << err;
}

}  // namespace
}  // namespace hri::prediction
