#include "prediction/observation_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hri::prediction {
namespace {

TEST(ObservationHistory, LineFitRecoversPositionAndVelocity) {
  ObservationHistory h;
  const Eigen::Vector3d p0(0.3, -0.1, 0.8), v(0.2, -0.1, 0.05);
  for (int i = 0; i <= 15; ++i) ASSERT_TRUE(h.observe(i / 15.0, p0 + v * (i / 15.0), true));
  LineFit f;
  ASSERT_TRUE(h.fit(1.0, 0.3, &f));
  EXPECT_LT((f.position - (p0 + v)).norm(), 1e-9);
  EXPECT_LT((f.velocity - v).norm(), 1e-9);
}

TEST(ObservationHistory, JumpSampleIsRejected) {
  ObservationHistory h;
  const Eigen::Vector3d p0(0.3, -0.1, 0.8);
  for (int i = 0; i <= 15; ++i) {
    Eigen::Vector3d p = p0;
    if (i == 14) p.z() += 0.13;  // a depth jump as seen in the raw camera data
    h.observe(i / 15.0, p, true);
  }
  LineFit f;
  ASSERT_TRUE(h.fit(1.0, 0.3, &f));
  EXPECT_LT((f.position - p0).norm(), 1e-9);
  EXPECT_EQ(f.samples, 4);  // 5 samples in the window, the jump dropped
}

TEST(ObservationHistory, RejectsBadInputAndResetsAfterGap) {
  ObservationHistory h;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(h.observe(0.0, Eigen::Vector3d(0, 0, 1), true));
  EXPECT_FALSE(h.observe(0.0, Eigen::Vector3d(0, 0, 1), true));  // time not increasing
  EXPECT_FALSE(h.observe(nan, Eigen::Vector3d(0, 0, 1), true));
  EXPECT_FALSE(h.observe(0.1, Eigen::Vector3d(nan, 0, 1), true));  // NaN position
  EXPECT_TRUE(h.observe(0.2, Eigen::Vector3d(0, 0, 1), false));    // no detection: time only
  EXPECT_EQ(h.size(), 1);
  EXPECT_DOUBLE_EQ(h.lastTime(), 0.2);
  EXPECT_TRUE(h.observe(2.0, Eigen::Vector3d(1, 0, 1), true));  // after a long gap
  EXPECT_EQ(h.size(), 1);
  EXPECT_DOUBLE_EQ(h.oldestValidTime(), 2.0);
}

TEST(ObservationHistory, KeepsTheNewestSamplesWhenFull) {
  ObservationHistory h;
  for (int i = 0; i < ObservationHistory::kCapacity + 10; ++i) {
    h.observe(i * 0.01, Eigen::Vector3d(i, 0, 0), true);
  }
  EXPECT_EQ(h.size(), ObservationHistory::kCapacity);
  EXPECT_NEAR(h.oldestValidTime(), 0.1, 1e-12);
  LineFit f;
  ASSERT_TRUE(h.fit(h.lastValidTime(), 0.0, &f));
  EXPECT_DOUBLE_EQ(f.position.x(), ObservationHistory::kCapacity + 9);
}

}  // namespace
}  // namespace hri::prediction
