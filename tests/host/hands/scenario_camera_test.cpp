// The simulated camera of hri sim and hri run: frames at its own rate and time stamps, the true
// hand plus noise when it is in the scene, a missed frame (NaN, not detected) when it is not.
#include "hands/scenario_camera.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hri::hands {
namespace {

ScriptedHand handFrom(double appear_t) {
  return ScriptedHand(
      "test", {{0.0, Eigen::Vector3d(0.5, 0.0, 0.3)}, {2.0, Eigen::Vector3d(0.5, 0.4, 0.3)}},
      appear_t);
}

TEST(ScenarioCamera, FramesAtItsRateStampedWithItsOwnTime) {
  const ScriptedHand hand = handFrom(-1e9);
  ScenarioCamera cam(hand, CameraTiming{30.0, -0.5}, 0.003, 1);
  perception::HandMeasurement m;
  std::vector<double> stamps;
  while (cam.poll(0.2, m)) stamps.push_back(m.t);
  ASSERT_EQ(stamps.size(), 22u);  // -0.5 .. 0.2 s at 30 Hz: 21 periods + the first frame
  EXPECT_DOUBLE_EQ(stamps.front(), -0.5);
  for (std::size_t i = 1; i < stamps.size(); ++i)
    EXPECT_NEAR(stamps[i] - stamps[i - 1], 1 / 30.0, 1e-12);
  EXPECT_LE(stamps.back(), 0.2 + 1e-9);
  EXPECT_FALSE(cam.poll(0.2, m)) << "nothing more is due until the clock moves on";
  EXPECT_TRUE(cam.poll(0.25, m));
}

TEST(ScenarioCamera, TrueHandPlusNoiseAndMissedFramesWhenAbsent) {
  const ScriptedHand hand = handFrom(1.01);  // enters the scene at t = 1.01 s
  ScenarioCamera cam(hand, CameraTiming{30.0, 0.0}, 0.003, 7);
  perception::HandMeasurement m;
  int absent = 0, present = 0;
  double max_err = 0;
  while (cam.poll(2.0, m)) {
    Eigen::Vector3d truth;
    if (!hand.position(m.t, truth)) {
      ++absent;
      EXPECT_FALSE(m.detected);
      EXPECT_TRUE(std::isnan(m.position.x()));
      continue;
    }
    ++present;
    ASSERT_TRUE(m.detected);
    max_err = std::max(max_err, (m.position - truth).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(absent, 31);  // t = 0 .. 1.0 s
  EXPECT_EQ(present, cam.framesWithHand());
  EXPECT_EQ(cam.framesDetected(), cam.framesWithHand());
  EXPECT_GT(max_err, 0.0) << "the camera is noisy";
  EXPECT_LT(max_err, 6 * 0.003) << "within six standard deviations";
}

TEST(ScenarioCamera, NoiseIsReproducibleForASeed) {
  const ScriptedHand hand = handFrom(-1e9);
  ScenarioCamera a(hand, CameraTiming{}, 0.003, 3), b(hand, CameraTiming{}, 0.003, 3),
      c(hand, CameraTiming{}, 0.003, 4);
  perception::HandMeasurement ma, mb, mc;
  ASSERT_TRUE(a.poll(0.0, ma) && b.poll(0.0, mb) && c.poll(0.0, mc));
  EXPECT_EQ(ma.position, mb.position);
  EXPECT_NE(ma.position, mc.position);
}

}  // namespace
}  // namespace hri::hands
