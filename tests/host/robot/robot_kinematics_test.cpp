// Forward kinematics, vertex Jacobians and allocation-freedom of RobotKinematics on the shipped
// Panda URDF, checked against an independent DH product, hand-derived poses and finite
// differences; plus a small 3-joint arm (revolute + prismatic) to cover n < 7.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "robot/panda.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/urdf_loader.hpp"
#include "support/allocation_counter.hpp"

namespace hri::robot {
namespace {

constexpr double kPi = panda::kPi;

RobotKinematics loadPanda() {
  RobotDescription d;
  std::string error;
  EXPECT_TRUE(panda::loadDescription(d, &error)) << error;
  RobotKinematics k;
  EXPECT_TRUE(k.init(d, &error)) << error;
  return k;
}

// Craig's modified DH: RotX(alpha) TransX(a) RotZ(theta) TransZ(d), written out as a 4x4.
Eigen::Matrix4d dhTransform(double a, double d, double alpha, double theta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta),
               st = std::sin(theta);
  Eigen::Matrix4d t;
  t << ct, -st, 0, a,                  //
      st * ca, ct * ca, -sa, -sa * d,  //
      st * sa, ct * sa, ca, ca * d,    //
      0, 0, 0, 1;
  return t;
}

// Link frames 1..7, flange and TCP of the Panda from the DH table alone.
std::array<Eigen::Matrix4d, 10> dhChain(const JointVector& q) {
  std::array<Eigen::Matrix4d, 10> t;
  t[0] = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) {
    const auto& r = panda::kDh[i];
    t[i + 1] = t[i] * dhTransform(r.a, r.d, r.alpha, r.theta + q[i]);
  }
  t[8] = t[7] * dhTransform(0, panda::kFlangeD, 0, 0);
  t[9] = t[8] * dhTransform(0, panda::kHandTcpD, 0, panda::kHandYaw);
  return t;
}

JointVector randomPose(std::mt19937& rng, const RobotKinematics& k) {
  JointVector q = JointVector::Zero();
  for (int i = 0; i < k.jointCount(); ++i) {
    std::uniform_real_distribution<double> u(k.limits().lower[i], k.limits().upper[i]);
    q[i] = u(rng);
  }
  return q;
}

TEST(RobotKinematicsPanda, FlangeAndTcpAtZeroPoseMatchHandDerivation) {
  // q = 0: every link points straight up or sideways, so positions add up by hand:
  // z = 0.333 + 0.316 + 0.384 - 0.107 (flange points down), x = 0.0825 - 0.0825 + 0.088.
  const RobotKinematics k = loadPanda();
  const Eigen::Vector3d tcp = k.endEffector(JointVector::Zero());
  EXPECT_NEAR(tcp.x(), 0.088, 1e-12);
  EXPECT_NEAR(tcp.y(), 0.0, 1e-12);
  EXPECT_NEAR(tcp.z(), 0.333 + 0.316 + 0.384 - 0.107 - 0.1034, 1e-12);
  // Flange = link 7 origin + 0.107 along z7, which points down at q = 0.
  LinkFrames frames;
  k.linkFrames(JointVector::Zero(), frames);
  const Eigen::Vector3d flange = frames.frame[7].apply(Eigen::Vector3d(0, 0, 0.107));
  EXPECT_NEAR((flange - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 0.0, 1e-12);
}

TEST(RobotKinematicsPanda, TcpAtReadyPoseMatchesPlanarDerivation) {
  // Ready pose q = (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4): joints 1, 3, 5 at zero keep the arm in
  // the x-z plane and joints 2, 4, 6 all turn about the world y axis (2 about +y, 4 and 6 about
  // -y). With phi the accumulated angle about +y (a vector (x, z) turned by phi becomes
  // (x cos + z sin, -x sin + z cos)):
  //   shoulder at (0, 0.333); phi = q2 = -pi/4 turns the upper arm (0.0825, 0.316);
  //   phi = q2 - q4 = pi/2 turns the forearm (-0.0825, 0.384);
  //   phi = q2 - q4 - q6 = 0 leaves the wrist (0.088, -0.107 - 0.1034) as it is.
  auto turn = [](double phi, double x, double z) {
    return Eigen::Vector2d(x * std::cos(phi) + z * std::sin(phi),
                           -x * std::sin(phi) + z * std::cos(phi));
  };
  const JointVector q = panda::readyPose();
  Eigen::Vector2d p(0.0, 0.333);
  p += turn(q[1], 0.0825, 0.316);
  p += turn(q[1] - q[3], -0.0825, 0.384);
  p += turn(q[1] - q[3] - q[5], 0.088, -0.107 - 0.1034);
  // The well-known value: about (0.307, 0, 0.487) for the Franka Hand TCP.
  EXPECT_NEAR(p.x(), 0.3069, 1e-4);
  EXPECT_NEAR(p.y(), 0.4869, 1e-4);

  const RobotKinematics k = loadPanda();
  const Frame tcp = k.endEffectorFrame(q);
  EXPECT_NEAR(tcp.translation.x(), p.x(), 1e-12);
  EXPECT_NEAR(tcp.translation.y(), 0.0, 1e-12);
  EXPECT_NEAR(tcp.translation.z(), p.y(), 1e-12);
  // The gripper points straight down at the ready pose.
  EXPECT_NEAR((tcp.rotation.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
}

TEST(RobotKinematicsPanda, UrdfFramesEqualDhProductAtRandomPoses) {
  const RobotKinematics k = loadPanda();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = randomPose(rng, k);
    const auto dh = dhChain(q);
    LinkFrames frames;
    k.linkFrames(q, frames);
    ASSERT_EQ(frames.count, 8);
    for (int i = 0; i <= 7; ++i) {
      EXPECT_LT((frames.frame[i].rotation - dh[i].topLeftCorner<3, 3>()).norm(), 1e-12) << i;
      EXPECT_LT((frames.frame[i].translation - dh[i].topRightCorner<3, 1>()).norm(), 1e-12) << i;
    }
    const Frame tcp = k.endEffectorFrame(q);
    EXPECT_LT((tcp.rotation - dh[9].topLeftCorner<3, 3>()).norm(), 1e-12);
    EXPECT_LT((tcp.translation - dh[9].topRightCorner<3, 1>()).norm(), 1e-12);
  }
}

TEST(RobotKinematicsPanda, LimitsComeFromThePublishedTable) {
  const RobotKinematics k = loadPanda();
  ASSERT_EQ(k.jointCount(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(k.limits().lower[i], panda::kPositionLower[i]) << i;
    EXPECT_EQ(k.limits().upper[i], panda::kPositionUpper[i]) << i;
    EXPECT_EQ(k.limits().velocity[i], panda::kVelocity[i]) << i;
    EXPECT_EQ(k.limits().acceleration[i], panda::kAcceleration[i]) << i;
    EXPECT_EQ(k.limits().jerk[i], panda::kJerk[i]) << i;
    EXPECT_EQ(k.limits().effort[i], panda::kEffort[i]) << i;
  }
  EXPECT_TRUE(k.withinPositionLimits(panda::readyPose()));
  EXPECT_FALSE(k.withinPositionLimits(JointVector::Zero()));  // q4 = 0 is beyond -0.0698
  JointVector bad = panda::readyPose();
  bad[2] = std::nan("");
  EXPECT_FALSE(k.withinPositionLimits(bad));
  EXPECT_FALSE(k.isFinite(bad));
}

TEST(RobotKinematicsPanda, VerticesAreCapsuleEndPointsInWorld) {
  const RobotKinematics k = loadPanda();
  EXPECT_EQ(k.vertexCount(), 20);  // 10 moving capsules x 2 end points
  EXPECT_LE(k.vertexCount(), kMaxVertices);
  const JointVector q = panda::readyPose();
  LinkFrames frames;
  k.linkFrames(q, frames);
  VertexSet v;
  k.computeVertices(q, v);
  ASSERT_EQ(v.count, k.vertexCount());
  for (int i = 0; i < v.count; ++i) {
    const CollisionVertex& cv = k.vertex(i);
    EXPECT_GE(cv.link, 1);
    EXPECT_GT(cv.radius, 0.0);
    EXPECT_EQ(v.radius[i], cv.radius);
    EXPECT_LT((v.position[i] - frames.frame[cv.link].apply(cv.local)).norm(), 1e-15);
  }
  // Every vertex is an end point of one of the world capsules, with the same radius.
  CapsuleSet caps;
  k.computeCapsules(q, caps);
  EXPECT_EQ(caps.count, 11);  // + the base capsule
  for (int i = 0; i < v.count; ++i) {
    bool found = false;
    for (int c = 0; c < caps.count; ++c) {
      const WorldCapsule& w = caps.capsule[c];
      found = found || (w.radius == v.radius[i] && ((w.a - v.position[i]).norm() < 1e-12 ||
                                                    (w.b - v.position[i]).norm() < 1e-12));
    }
    EXPECT_TRUE(found) << i;
  }
}

void expectJacobiansMatchFiniteDifferences(const RobotKinematics& k, const JointVector& q) {
  VertexSet v;
  VertexJacobians jac;
  k.computeVerticesAndJacobians(q, v, jac);
  ASSERT_EQ(jac.count, v.count);
  const double h = 1e-6;
  for (int j = 0; j < kMaxJoints; ++j) {
    JointVector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    VertexSet vp, vm;
    k.computeVertices(qp, vp);
    k.computeVertices(qm, vm);
    for (int i = 0; i < v.count; ++i) {
      const Eigen::Vector3d fd = (vp.position[i] - vm.position[i]) / (2 * h);
      EXPECT_LT((jac.jacobian[i].col(j) - fd).norm(), 1e-8) << "vertex " << i << " joint " << j;
    }
    PositionJacobian ee;
    k.endEffectorJacobian(q, ee);
    const Eigen::Vector3d fd = (k.endEffector(qp) - k.endEffector(qm)) / (2 * h);
    EXPECT_LT((ee.col(j) - fd).norm(), 1e-8) << "end effector, joint " << j;
  }
  // computeVertexJacobians alone gives the same.
  VertexJacobians alone;
  k.computeVertexJacobians(q, alone);
  for (int i = 0; i < v.count; ++i) EXPECT_EQ(alone.jacobian[i], jac.jacobian[i]);
}

TEST(RobotKinematicsPanda, JacobiansMatchFiniteDifferences) {
  const RobotKinematics k = loadPanda();
  expectJacobiansMatchFiniteDifferences(k, panda::readyPose());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial)
    expectJacobiansMatchFiniteDifferences(k, randomPose(rng, k));
}

TEST(RobotKinematicsPanda, VertexJacobianColumnsBeyondTheLinkAreZero) {
  // A vertex on link L does not move with joints after L.
  const RobotKinematics k = loadPanda();
  VertexSet v;
  VertexJacobians jac;
  k.computeVerticesAndJacobians(panda::readyPose(), v, jac);
  for (int i = 0; i < v.count; ++i) {
    const int link = k.vertex(i).link;
    for (int j = link; j < kMaxJoints; ++j) EXPECT_EQ(jac.jacobian[i].col(j).norm(), 0.0);
  }
}

TEST(RobotKinematicsPanda, QueriesAllocateNothing) {
  const RobotKinematics k = loadPanda();
  JointVector q = panda::readyPose();
  VertexSet v;
  VertexJacobians jac;
  CapsuleSet caps;
  LinkFrames frames;
  PositionJacobian ee;
  double sink = 0.0;
  {
    test::ScopedAllocationCounter counter;
    for (int n = 0; n < 10; ++n) {
      q[0] += 0.01;
      k.linkFrames(q, frames);
      k.computeVertices(q, v);
      k.computeVertexJacobians(q, jac);
      k.computeVerticesAndJacobians(q, v, jac);
      k.computeCapsules(q, caps);
      k.endEffectorJacobian(q, ee);
      sink += k.endEffector(q).x() + k.endEffectorFrame(q).translation.y();
    }
    EXPECT_EQ(counter.count().allocations, 0u);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

// A planar arm in the x-y plane: revolute, revolute, then a prismatic joint along the link.
constexpr const char* kPlanarRrp = R"(<?xml version="1.0"?>
<robot name="rrp">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/>
    <hri_limits acceleration="2" jerk="20"/></joint>
  <link name="l1"><collision><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit velocity="1.5" effort="1"/>
    <hri_limits acceleration="3" jerk="30"/></joint>
  <link name="l2"><collision><origin xyz="0.2 0 0"/><geometry><sphere radius="0.04"/></geometry>
    </collision></link>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0 0"/><axis xyz="2 0 0"/><limit lower="0" upper="0.2" velocity="0.5" effort="1"/>
    <hri_limits acceleration="1" jerk="10"/></joint>
  <link name="l3"/>
  <joint name="tool" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.1 0 0"/></joint>
  <link name="tip"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
</robot>)";

TEST(RobotKinematicsSmallArm, ThreeJointsClosedFormAndJacobians) {
  RobotDescription d;
  std::string error;
  ASSERT_TRUE(loadUrdfString(kPlanarRrp, d, &error)) << error;
  RobotKinematics k;
  ASSERT_TRUE(k.init(d, &error)) << error;
  EXPECT_EQ(k.jointCount(), 3);
  EXPECT_EQ(k.vertexCount(), 2 + 1 + 1);
  EXPECT_TRUE(std::isinf(k.limits().lower[1]));  // continuous joint
  JointVector q = JointVector::Zero();
  q << 0.4, -1.1, 0.15, 9, 9, 9, 9;  // entries beyond n are ignored
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c12 = std::cos(q[0] + q[1]), s12 = std::sin(q[0] + q[1]);
  const double reach = 0.3 + q[2] + 0.1;  // prismatic extension plus tool
  const Eigen::Vector3d expected(0.5 * c1 + reach * c12, 0.5 * s1 + reach * s12, 0.0);
  EXPECT_LT((k.endEffector(q) - expected).norm(), 1e-12);
  PositionJacobian jac;
  k.endEffectorJacobian(q, jac);
  PositionJacobian expected_jac = PositionJacobian::Zero();
  expected_jac.col(0) << -0.5 * s1 - reach * s12, 0.5 * c1 + reach * c12, 0;
  expected_jac.col(1) << -reach * s12, reach * c12, 0;
  expected_jac.col(2) << c12, s12, 0;
  EXPECT_LT((jac - expected_jac).norm(), 1e-12);
  expectJacobiansMatchFiniteDifferences(k, q);
}

TEST(RobotKinematicsSmallArm, SkewAxesMatchAnAngleAxisChain) {
  // Revolute joints about axes that are not z (the general path), built in code.
  RobotDescription d;
  d.name = "skew";
  const Eigen::Vector3d axes[2] = {Eigen::Vector3d(1, 2, 3).normalized(),
                                   Eigen::Vector3d(0, -1, 0)};
  Frame origins[2];
  origins[0].translation = Eigen::Vector3d(0.1, 0, 0.2);
  origins[1].rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  origins[1].translation = Eigen::Vector3d(0, 0.4, 0.1);
  for (int i = 0; i < 2; ++i) {
    JointDescription j;
    j.name = "s" + std::to_string(i);
    j.origin = origins[i];
    j.axis = axes[i];
    j.limits = JointLimits{-3, 3, 1, 1, 1, 1};
    d.joints.push_back(j);
  }
  d.tool.translation = Eigen::Vector3d(0.3, 0.05, -0.1);
  d.capsules.push_back(LinkCapsule{2, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, 0, 0), 0.05});
  RobotKinematics k;
  std::string error;
  ASSERT_TRUE(k.init(d, &error)) << error;
  JointVector q = JointVector::Zero();
  q[0] = 0.7;
  q[1] = -1.2;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 2; ++i) {
    Eigen::Isometry3d o = Eigen::Isometry3d::Identity();
    o.linear() = origins[i].rotation;
    o.translation() = origins[i].translation;
    t = t * o * Eigen::AngleAxisd(q[i], axes[i]);
  }
  EXPECT_LT((k.endEffector(q) - t * d.tool.translation).norm(), 1e-12);
  expectJacobiansMatchFiniteDifferences(k, q);
}

TEST(RobotKinematicsInit, RejectsInvalidDescriptions) {
  RobotDescription d;
  ASSERT_TRUE(panda::loadDescription(d));
  RobotKinematics k;
  std::string error;
  RobotDescription nan_axis = d;
  nan_axis.joints[3].axis = Eigen::Vector3d(std::nan(""), 0, 1);
  EXPECT_FALSE(k.init(nan_axis, &error));
  EXPECT_NE(error.find("panda_joint4"), std::string::npos) << error;
  EXPECT_EQ(k.jointCount(), 0);

  RobotDescription too_many = d;
  too_many.joints.push_back(d.joints.back());
  EXPECT_FALSE(k.init(too_many, &error));
  EXPECT_NE(error.find("at most 7"), std::string::npos) << error;

  RobotDescription bad_limits = d;
  bad_limits.joints[1].limits.acceleration = 0.0;
  EXPECT_FALSE(k.init(bad_limits, &error));
  EXPECT_NE(error.find("panda_joint2"), std::string::npos) << error;

  RobotDescription bad_radius = d;
  bad_radius.capsules[2].radius = -0.1;
  EXPECT_FALSE(k.init(bad_radius, &error));
  EXPECT_NE(error.find("collision shape 2"), std::string::npos) << error;
}

}  // namespace
}  // namespace hri::robot
