#include "planning/separating_plane_solver.hpp"

#include <gtest/gtest.h>

#include <random>

#include "robot/capsule_clearance.hpp"

namespace hri::planning {
namespace {

std::vector<Eigen::Vector3d> cloud(const Eigen::Vector3d& c, double r, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.push_back(c + r * Eigen::Vector3d(U(rng), U(rng), U(rng)));
  return p;
}

TEST(SeparatingPlaneSolver, FirstPlaneWithoutPreviousSeparates) {
  std::mt19937 rng(1);
  SeparatingPlaneSolver s(16, 28);
  for (int t = 0; t < 50; ++t) {
    const auto hand = cloud({0.7, 0.1, 0.3}, 0.06, 16, rng);
    const auto robot = cloud({0.3, 0.0, 0.5}, 0.1, 28, rng);
    SeparatingPlane none, out;
    ASSERT_EQ(s.solve(hand.data(), 16, robot.data(), 28, none, out), qp::QpStatus::kOptimal);
    ASSERT_TRUE(out.valid);
    EXPECT_NEAR(out.a.norm(), 1.0, 1e-12);
    for (const auto& p : hand) EXPECT_LE(out.a.dot(p) - out.b, 1e-7);
    for (const auto& r : robot) EXPECT_GE(out.a.dot(r) - out.b - out.margin, -1e-7);
    EXPECT_GT(out.margin, 0.0);
  }
}

TEST(SeparatingPlaneSolver, MarginConvergesToTrueDistanceOnPointSets) {
  // Warm-started from its own result, the plane converges to (nearly) the max-margin plane, whose
  // margin is the distance between the convex hulls (GJK). Nearly: Eq. (lp) bounds ‖a‖ through the
  // linearised band 1-ε ≤ aᵀaᵖ ≤ 1, so the QP's d is not exactly the normalised margin; its fixed
  // point lies within 2% of the true distance (and never above it).
  std::mt19937 rng(2);
  for (int t = 0; t < 20; ++t) {
    const auto hand = cloud({0.6, 0.2 * (t % 3 - 1), 0.35}, 0.05, 16, rng);
    const auto robot = cloud({0.35, 0.0, 0.45}, 0.08, 20, rng);
    const double truth = robot::hullDistance(hand.data(), 16, robot.data(), 20);
    ASSERT_GT(truth, 0.0);
    SeparatingPlaneSolver s(16, 20);
    SeparatingPlane plane;
    for (int it = 0; it < 300; ++it) {
      SeparatingPlane next;
      ASSERT_EQ(s.solve(hand.data(), 16, robot.data(), 20, plane, next), qp::QpStatus::kOptimal);
      plane = next;
    }
    EXPECT_NEAR(plane.margin, truth, 0.02 * truth) << "trial " << t;
    EXPECT_LE(plane.margin, truth + 1e-7);  // never claims more than the true distance
  }
}

TEST(SeparatingPlaneSolver, OverlappingSetsGiveNegativeMargin) {
  std::mt19937 rng(3);
  const auto hand = cloud({0.5, 0.0, 0.4}, 0.1, 16, rng);
  const auto robot = cloud({0.5, 0.0, 0.4}, 0.1, 20, rng);
  SeparatingPlaneSolver s(16, 20);
  SeparatingPlane none, out;
  ASSERT_EQ(s.solve(hand.data(), 16, robot.data(), 20, none, out), qp::QpStatus::kOptimal);
  EXPECT_LT(out.margin, 0.0);  // not separable: the MPC rows cannot be met, the robot stops
}

TEST(SeparatingPlaneSolver, BadInputIsRejected) {
  SeparatingPlaneSolver s(4, 4);
  Eigen::Vector3d p[5];
  SeparatingPlane none, out;
  EXPECT_EQ(s.solve(p, 0, p, 1, none, out), qp::QpStatus::kInvalidInput);
  EXPECT_EQ(s.solve(p, 5, p, 1, none, out), qp::QpStatus::kInvalidInput);
  EXPECT_FALSE(out.valid);
}

}  // namespace
}  // namespace hri::planning
