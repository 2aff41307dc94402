#include "prediction/observation_history.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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
    h.observe(i * 0.02, Eigen::Vector3d(i, 0, 0), true);  // 50 Hz: one entry per sample
  }
  EXPECT_EQ(h.size(), ObservationHistory::kCapacity);
  EXPECT_NEAR(h.oldestValidTime(), 0.2, 1e-12);
  LineFit f;
  ASSERT_TRUE(h.fit(h.lastValidTime(), 0.0, &f));
  EXPECT_DOUBLE_EQ(f.position.x(), ObservationHistory::kCapacity + 9);
}

// The front end: at 240 Hz the ring still spans more than 2 s (entries are 60 Hz averages); at
// 15 Hz every sample stays its own entry.
TEST(ObservationHistory, SpansTheSameTimeAtAnyInputRate) {
  for (const double rate : {10.0, 15.0, 90.0, 120.0, 240.0}) {
    ObservationHistory h;
    for (int i = 0; i < static_cast<int>(5.0 * rate); ++i) {
      h.observe(i / rate, Eigen::Vector3d(0.3 * i / rate, 0, 0), true);
    }
    EXPECT_GE(h.lastValidTime() - h.oldestValidTime(), ObservationHistory::kMinSpanS - 0.02)
        << rate << " Hz";
    if (rate <= ObservationHistory::kInternalRateHz) {
      EXPECT_EQ(h.size(), std::min(ObservationHistory::kCapacity, static_cast<int>(5.0 * rate)));
    }
    // Averaging keeps a straight line straight: velocity and position at the latest entry.
    LineFit f;
    ASSERT_TRUE(h.fit(h.lastValidTime(), 0.2, &f));
    EXPECT_NEAR(f.velocity.x(), 0.3, 1e-9) << rate << " Hz";
    EXPECT_NEAR(f.position.x(), 0.3 * h.lastValidTime(), 1e-9) << rate << " Hz";
  }
}

TEST(ObservationHistory, AveragesFastSamplesAndALostDetectionSeparatesThem) {
  ObservationHistory h;
  h.observe(0.000, Eigen::Vector3d(0, 0, 0), true);
  h.observe(0.005, Eigen::Vector3d(2, 0, 0), true);  // same entry: mean (1, 0, 0) at 2.5 ms
  EXPECT_EQ(h.size(), 1);
  EXPECT_NEAR(h.lastValidTime(), 0.0025, 1e-12);
  h.observe(0.008, Eigen::Vector3d::Zero(), false);  // lost: closes the entry
  h.observe(0.010, Eigen::Vector3d(4, 0, 0), true);
  EXPECT_EQ(h.size(), 2);
  LineFit f;
  ASSERT_TRUE(h.fit(0.0025, 0.001, &f));
  EXPECT_NEAR(f.position.x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace hri::prediction
