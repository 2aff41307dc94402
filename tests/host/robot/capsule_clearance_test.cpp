// True clearance (GJK core distance + libccd EPA) against closed forms: segment-point,
// capsule-sphere, segment-box; penetration depths; the Panda against a hand; bad input.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "robot/capsule_clearance.hpp"
#include "robot/panda.hpp"
#include "robot/robot_kinematics.hpp"
#include "support/allocation_counter.hpp"

namespace hri::robot {
namespace {

using Eigen::Vector3d;

double segmentPointDistance(const Vector3d& a, const Vector3d& b, const Vector3d& p) {
  const Vector3d ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// An oriented box: centre, rotation, half extents.
struct Box {
  Vector3d center;
  Eigen::Matrix3d rotation;
  Vector3d half;

  double distanceTo(const Vector3d& p) const {
    const Vector3d local = rotation.transpose() * (p - center);
    return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
  }
  HandShape corners(double radius = 0.0) const {
    HandShape h;
    h.radius = radius;
    for (int i = 0; i < 8; ++i) {
      const Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
      h.addPoint(center + rotation * s.cwiseProduct(half));
    }
    return h;
  }
};

// Distance from a segment to a box: the point-box distance is convex along the segment, so a
// golden-section search finds its minimum to round-off.
double segmentBoxDistance(const Vector3d& a, const Vector3d& b, const Box& box) {
  auto f = [&](double t) { return box.distanceTo(a + t * (b - a)); };
  double lo = 0.0, hi = 1.0;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    if (f(m1) < f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

Vector3d randomVector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vector3d(u(rng), u(rng), u(rng));
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

TEST(CapsuleClearance, CapsuleSphereMatchesClosedFormWhenSeparated) {
  std::mt19937 rng(3);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const WorldCapsule c{3, randomVector(rng, 0.5), randomVector(rng, 0.5), 0.06};
    const Vector3d center = randomVector(rng, 1.0);
    const double radius = 0.05;
    const double expected = segmentPointDistance(c.a, c.b, center) - c.radius - radius;
    const Clearance got = capsuleClearance(c, HandShape::sphere(center, radius));
    ASSERT_TRUE(got.ok());
    EXPECT_NEAR(got.distance, expected, 1e-9) << trial;
    EXPECT_EQ(got.link, 3);
    if (expected > 0) {
      // Witness points lie on the two surfaces and are `distance` apart.
      EXPECT_NEAR((got.robot_point - got.hand_point).norm(), expected, 1e-9);
      EXPECT_NEAR((got.hand_point - center).norm(), radius, 1e-9);
      EXPECT_NEAR(segmentPointDistance(c.a, c.b, got.robot_point), c.radius, 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(CapsuleClearance, ShallowOverlapGivesExactNegativeDistance) {
  // The cores stay apart, so distance = core distance - radii exactly, also below zero.
  const WorldCapsule c{1, Vector3d(0, 0, 0), Vector3d(1, 0, 0), 0.1};
  for (double gap : {0.15, 0.1, 0.05, 0.01}) {
    const Clearance got = capsuleClearance(c, HandShape::sphere(Vector3d(0.4, gap, 0), 0.08));
    ASSERT_TRUE(got.ok());
    EXPECT_NEAR(got.distance, gap - 0.18, 1e-12);
    EXPECT_EQ(got.inContact(), gap <= 0.18);
  }
  // Beyond an end: the cap is a hemisphere.
  const Clearance cap = capsuleClearance(c, HandShape::sphere(Vector3d(1.3, 0, 0.4), 0.1));
  EXPECT_NEAR(cap.distance, 0.5 - 0.2, 1e-12);
}

TEST(CapsuleClearance, DeepPenetrationDepthComesFromLibccd) {
  // Sphere centre on the capsule axis: the cores touch, depth = r_capsule + r_sphere (the sphere
  // must move out sideways).
  const WorldCapsule c{2, Vector3d(-0.3, 0.1, 0.2), Vector3d(0.3, 0.1, 0.2), 0.07};
  const Clearance got = capsuleClearance(c, HandShape::sphere(Vector3d(0.05, 0.1, 0.2), 0.05));
  ASSERT_TRUE(got.ok());
  EXPECT_NEAR(got.distance, -0.12, 1e-4);
  EXPECT_TRUE(got.inContact());

  // A segment through a box along its long axis: separating needs a sideways move by the smaller
  // half extent plus the capsule radius.
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Box box{Vector3d(0.2, -0.1, 0.5), rotation, Vector3d(0.1, 0.03, 0.05)};
  const Vector3d axis = box.rotation.col(0);
  const WorldCapsule through{4, box.center - 0.3 * axis, box.center + 0.3 * axis, 0.02};
  const Clearance deep = capsuleClearance(through, box.corners());
  ASSERT_TRUE(deep.ok());
  EXPECT_NEAR(deep.distance, -(0.03 + 0.02), 1e-4);
}

TEST(CapsuleClearance, ContinuousAcrossTheCoreContactSwitch) {
  // The exact branch (cores apart) and the EPA branch (cores touching) must agree at the switch.
  const WorldCapsule c{2, Vector3d(-0.3, 0.1, 0.2), Vector3d(0.3, 0.1, 0.2), 0.07};
  for (double offset : {0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4}) {
    const Clearance got =
        capsuleClearance(c, HandShape::sphere(Vector3d(0.05, 0.1 + offset, 0.2), 0.05));
    ASSERT_TRUE(got.ok());
    EXPECT_NEAR(got.distance, offset - 0.12, 1e-6) << offset;
  }
}

TEST(CapsuleClearance, SegmentBoxMatchesGoldenSectionOracle) {
  std::mt19937 rng(5);
  int separated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Box box{randomVector(rng, 0.3), randomRotation(rng),
                  randomVector(rng, 0.1).cwiseAbs() + Vector3d::Constant(0.01)};
    const WorldCapsule c{5, randomVector(rng, 0.6), randomVector(rng, 0.6), 0.03};
    const double hand_radius = 0.01;
    const double core = segmentBoxDistance(c.a, c.b, box);
    if (core < 1e-6) continue;  // intersecting: covered by the depth tests
    ++separated;
    const Clearance got = capsuleClearance(c, box.corners(hand_radius));
    ASSERT_TRUE(got.ok());
    EXPECT_NEAR(got.distance, core - c.radius - hand_radius, 1e-7) << trial;
  }
  EXPECT_GT(separated, 150);
}

TEST(CapsuleClearance, CapsuleCapsuleForAForearmShapedHand) {
  // A hand shape of two points + radius is a capsule (e.g. the forearm). Oracle: the distance from
  // a point moving along one segment to the other segment is convex in the parameter.
  std::mt19937 rng(21);
  int separated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const WorldCapsule c{6, randomVector(rng, 0.5), randomVector(rng, 0.5), 0.04};
    HandShape forearm;
    forearm.radius = 0.05;
    const Vector3d p = randomVector(rng, 0.5), q = randomVector(rng, 0.5);
    forearm.addPoint(p);
    forearm.addPoint(q);
    auto f = [&](double t) { return segmentPointDistance(p, q, c.a + t * (c.b - c.a)); };
    double lo = 0.0, hi = 1.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 200; ++i) {
      const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      if (f(m1) < f(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    const double core = std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
    if (core < 1e-6) continue;
    ++separated;
    const Clearance got = capsuleClearance(c, forearm);
    ASSERT_TRUE(got.ok());
    EXPECT_NEAR(got.distance, core - 0.09, 1e-9) << trial;
  }
  EXPECT_GT(separated, 250);
}

TEST(CapsuleClearance, HullDistanceOfPointSetsHasACertificate) {
  // For separated hulls the result is certified by its own closest points: the direction between
  // them separates the sets by exactly the distance (a lower bound), and the points are in the
  // sets' hulls (checked through a box, whose hull membership is easy).
  std::mt19937 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    const Box box{randomVector(rng, 0.2), randomRotation(rng), Vector3d(0.05, 0.08, 0.03)};
    const HandShape hull = box.corners();
    std::array<Vector3d, 5> robot;
    const Vector3d offset = Vector3d(0.4, 0, 0) + randomVector(rng, 0.1);
    for (Vector3d& p : robot) p = offset + randomVector(rng, 0.1);
    Vector3d pa, pb;
    const double d = hullDistance(robot.data(), 5, hull.point.data(), 8, &pa, &pb);
    ASSERT_GT(d, 0.0);
    EXPECT_NEAR((pa - pb).norm(), d, 1e-12);
    EXPECT_LT(box.distanceTo(pb), 1e-9);  // pb is in the box
    const Vector3d n = (pa - pb) / d;
    double min_robot = std::numeric_limits<double>::infinity();
    for (const Vector3d& p : robot) min_robot = std::min(min_robot, n.dot(p));
    double max_hand = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < 8; ++i) max_hand = std::max(max_hand, n.dot(hull.point[i]));
    EXPECT_NEAR(min_robot - max_hand, d, 1e-9) << trial;
  }
  // Overlapping hulls: 0.
  const Vector3d a[2] = {Vector3d(-1, 0, 0), Vector3d(1, 0, 0)};
  const Vector3d b[4] = {Vector3d(0, -1, -1), Vector3d(0, 1, -1), Vector3d(0, 0, 1),
                         Vector3d(0.1, 0, 0)};
  EXPECT_EQ(hullDistance(a, 2, b, 4), 0.0);
}

TEST(CapsuleClearance, RobotClearanceIsTheMinimumOverCapsules) {
  RobotDescription d;
  ASSERT_TRUE(panda::loadDescription(d));
  RobotKinematics k;
  ASSERT_TRUE(k.init(d));
  CapsuleSet caps;
  k.computeCapsules(panda::readyPose(), caps);
  const Vector3d tcp = k.endEffector(panda::readyPose());
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d center = tcp + Vector3d(0.1, 0, -0.1) + randomVector(rng, 0.4);
    const HandShape hand = HandShape::sphere(center, 0.05);
    double expected = std::numeric_limits<double>::infinity();
    int expected_capsule = -1;
    for (int i = 0; i < caps.count; ++i) {
      const WorldCapsule& c = caps.capsule[i];
      const double di = segmentPointDistance(c.a, c.b, center) - c.radius - 0.05;
      if (di < expected) {
        expected = di;
        expected_capsule = i;
      }
    }
    const Clearance got = robotClearance(caps, hand);
    ASSERT_TRUE(got.ok());
    if (expected > -1e-3) {  // deep cases go through EPA; their value is tested above
      EXPECT_NEAR(got.distance, expected, 1e-9) << trial;
      EXPECT_EQ(got.capsule, expected_capsule);
      EXPECT_EQ(got.link, caps.capsule[expected_capsule].link);
    }
  }
  // Right below the TCP, the closest thing is the gripper (link 7 carries the hand capsules).
  const Clearance below = robotClearance(caps, HandShape::sphere(tcp - Vector3d(0, 0, 0.1), 0.04));
  EXPECT_EQ(below.link, 7);
  EXPECT_GT(below.distance, 0.0);
}

TEST(CapsuleClearance, BadInputIsReportedNotComputed) {
  const WorldCapsule c{1, Vector3d::Zero(), Vector3d(1, 0, 0), 0.1};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Clearance r = capsuleClearance(c, HandShape::sphere(Vector3d(nan, 0, 0), 0.1));
  EXPECT_EQ(r.status, ClearanceStatus::kInvalidInput);
  EXPECT_TRUE(std::isnan(r.distance));
  EXPECT_FALSE(r.inContact());
  r = capsuleClearance(c, HandShape::sphere(Vector3d(0, 1, 0), -0.1));
  EXPECT_EQ(r.status, ClearanceStatus::kInvalidInput);
  r = capsuleClearance(WorldCapsule{1, Vector3d::Zero(), Vector3d(nan, 0, 0), 0.1},
                       HandShape::sphere(Vector3d(0, 1, 0), 0.1));
  EXPECT_EQ(r.status, ClearanceStatus::kInvalidInput);
  r = capsuleClearance(c, HandShape{});  // no points
  EXPECT_EQ(r.status, ClearanceStatus::kInvalidInput);
  HandShape full;
  for (int i = 0; i < kMaxHandPoints; ++i) EXPECT_TRUE(full.addPoint(Vector3d(i, 0, 0)));
  EXPECT_FALSE(full.addPoint(Vector3d::Zero()));

  CapsuleSet none;
  r = robotClearance(none, HandShape::sphere(Vector3d::Zero(), 0.1));
  EXPECT_EQ(r.status, ClearanceStatus::kNoShapes);
  EXPECT_TRUE(std::isinf(r.distance));
  CapsuleSet one;
  one.count = 1;
  one.capsule[0] = WorldCapsule{1, Vector3d::Zero(), Vector3d(1, 0, 0), nan};
  EXPECT_EQ(robotClearance(one, HandShape::sphere(Vector3d::Zero(), 0.1)).status,
            ClearanceStatus::kInvalidInput);
  EXPECT_NE(std::string(toString(ClearanceStatus::kInvalidInput)).find("invalid"),
            std::string::npos);
}

TEST(CapsuleClearance, SeparatedCaseAllocatesNothing) {
  RobotDescription d;
  ASSERT_TRUE(panda::loadDescription(d));
  RobotKinematics k;
  ASSERT_TRUE(k.init(d));
  CapsuleSet caps;
  JointVector q = panda::readyPose();
  const Box box{Vector3d(0.6, 0.3, 0.3), Eigen::Matrix3d::Identity(), Vector3d(0.05, 0.05, 0.05)};
  const HandShape hull = box.corners(0.01);
  double sum = 0.0;
  {
    test::ScopedAllocationCounter counter;
    for (int n = 0; n < 20; ++n) {
      q[0] += 0.01;
      k.computeCapsules(q, caps);
      sum += robotClearance(caps, HandShape::sphere(Vector3d(0.6, 0.0, 0.3), 0.05)).distance;
      sum += robotClearance(caps, hull).distance;
    }
    EXPECT_EQ(counter.count().allocations, 0u);
  }
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace hri::robot
