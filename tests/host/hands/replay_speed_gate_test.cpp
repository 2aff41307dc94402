// The replay's speed gate: real motion passes, sensor excursions and jumps do not.
#include "hands/replay_speed_gate.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hri::hands {
namespace {

constexpr double kDt = 1.0 / 15.0;

std::vector<double> times(int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = i * kDt;
  return t;
}

TEST(ReplaySpeedGate, ASteadyReachAt2MpsPassesUnchanged) {
  const auto t = times(30);
  std::vector<Eigen::Vector3d> p;
  for (double ti : t) p.emplace_back(2.0 * ti, 0.0, 0.0);
  const auto raw = p;
  EXPECT_EQ(gateImplausibleSpeeds(t, p), 0u);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], raw[i]);
}

TEST(ReplaySpeedGate, AnExcursionThatComesBackIsInterpolatedOver) {
  const auto t = times(30);
  std::vector<Eigen::Vector3d> p;
  // Moving slowly (0.15 m/s along y), four frames 0.47 m deeper, then back on the line.
  for (int i = 0; i < 30; ++i) p.emplace_back(i >= 10 && i <= 13 ? 0.47 : 0.0, 0.01 * i, 0.0);
  EXPECT_EQ(gateImplausibleSpeeds(t, p), 4u);
  for (int i = 0; i < 30; ++i) {
    EXPECT_NEAR(p[i].x(), 0.0, 1e-12) << i;
    EXPECT_NEAR(p[i].y(), 0.01 * i, 1e-12) << i;
  }
}

TEST(ReplaySpeedGate, ALastingJumpBecomesARampAtTheMaximumSpeed) {
  const auto t = times(30);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 30; ++i) p.emplace_back(i >= 10 ? 0.5 : 0.0, 0.0, 0.0);
  const std::size_t gated = gateImplausibleSpeeds(t, p);
  EXPECT_GE(gated, 1u);
  EXPECT_LE(gated, 3u);  // 0.5 m at 3 m/s is reachable after 3 frames
  for (int i = 1; i < 30; ++i) {
    EXPECT_LE((p[i] - p[i - 1]).norm(), kMaxReplayHandSpeedMps * kDt + 1e-12) << i;
  }
  EXPECT_NEAR(p[29].x(), 0.5, 1e-12);  // the new level is kept
}

TEST(ReplaySpeedGate, AJumpAtTheEndIsHeld) {
  const auto t = times(10);
  std::vector<Eigen::Vector3d> p(10, Eigen::Vector3d::Zero());
  p[9] = Eigen::Vector3d(0.4, 0.0, 0.0);
  EXPECT_EQ(gateImplausibleSpeeds(t, p), 1u);
  EXPECT_EQ(p[9], Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace hri::hands
