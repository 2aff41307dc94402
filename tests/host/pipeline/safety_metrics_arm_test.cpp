// SafetyMetrics against the true arm: clearance and contacts per body part, counted with the same
// rules as the hand's (moving: some joint faster than 1e-3 rad/s).
#include <gtest/gtest.h>

#include <string>

#include "human/human_motion.hpp"
#include "pipeline/safety_metrics.hpp"
#include "robot/panda.hpp"

namespace hri::pipeline {
namespace {

TEST(SafetyMetricsArm, ForearmContactIsCountedOnTheForearm) {
  robot::RobotDescription d;
  robot::RobotKinematics kin;
  std::string why;
  ASSERT_TRUE(robot::panda::loadDescription(d, &why) && kin.init(d, &why)) << why;
  robot::JointVector q;
  q << 0.0, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
  const Eigen::Vector3d ee = kin.endEffector(q);
  const human::BodyDimensions body = human::referenceAdult();
  // The hand 0.2 m beyond the end effector (seen from a shoulder on the far side), so that the
  // forearm, not the hand, passes through the gripper.
  const Eigen::Vector3d shoulder = ee + Eigen::Vector3d(0.45, 0.0, 0.25);
  const Eigen::Vector3d dir = (ee - shoulder).normalized();
  const double to_hand = human::maxReach(body) - 0.01;
  hands::ScriptedHand hand("through", {{0.0, shoulder + to_hand * dir}});
  human::HandDrivenArm arm(hand, shoulder, body);
  human::HumanPose pose;
  ASSERT_TRUE(arm.poseAt(0.0, pose));
  ASSERT_TRUE(pose.arm[0].reached);

  SafetyMetrics m(kin, &hand, 0.06);
  m.setArm(&arm);
  const robot::JointVector moving = robot::JointVector::Constant(0.1);
  const robot::JointVector still = robot::JointVector::Zero();
  m.sample(0.0, q, moving);
  m.sample(0.01, q, still);
  const SafetyFigures& f = m.figures();
  ASSERT_TRUE(f.has_arm);
  EXPECT_EQ(f.samples_with_arm, 2);
  const PartFigures& fore = f.part[static_cast<int>(human::ArmPart::kForearm)];
  EXPECT_EQ(fore.collisions_while_moving, 1);
  EXPECT_EQ(fore.contacts_at_rest, 1);
  EXPECT_LT(fore.min_clearance_m, 0.0);
  const PartFigures& shoulder_part = f.part[static_cast<int>(human::ArmPart::kShoulder)];
  EXPECT_EQ(shoulder_part.collisions_while_moving, 0);
  EXPECT_GT(shoulder_part.min_clearance_m, 0.1);
  // Without an arm only the hand is measured.
  SafetyMetrics hand_only(kin, &hand, 0.06);
  hand_only.sample(0.0, q, moving);
  EXPECT_FALSE(hand_only.figures().has_arm);
  EXPECT_EQ(hand_only.figures().part[1].collisions_while_moving, 0);
}

// A physics plant says what the robot's own motion is: contacts while the plan is at rest are at
// rest even when the pushed arm moves, and limit violations while pushed are counted apart.
TEST(SafetyMetricsArm, OwnMotionDecidesMovingAndPushedLimitViolationsAreApart) {
  robot::RobotDescription d;
  robot::RobotKinematics kin;
  std::string why;
  ASSERT_TRUE(robot::panda::loadDescription(d, &why) && kin.init(d, &why)) << why;
  robot::JointVector q;
  q << 0.0, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
  hands::ScriptedHand hand("on-the-gripper", {{0.0, kin.endEffector(q)}});
  SafetyMetrics m(kin, &hand, 0.06);
  const robot::JointVector pushed_fast = robot::JointVector::Constant(5.0);  // over the limits
  const OwnMotion at_rest_pushed{false, true}, own_moving{true, false};
  m.sample(0.0, q, pushed_fast, nullptr, &at_rest_pushed);
  EXPECT_EQ(m.figures().collisions_while_moving, 0);
  EXPECT_EQ(m.figures().contacts_at_rest, 1);
  EXPECT_EQ(m.figures().limit_violations, 0);
  EXPECT_EQ(m.figures().limit_violations_pushed, 1);
  m.sample(0.01, q, pushed_fast, nullptr, &own_moving);  // the robot's own motion: counted
  EXPECT_EQ(m.figures().collisions_while_moving, 1);
  EXPECT_EQ(m.figures().limit_violations, 1);
  EXPECT_EQ(m.figures().limit_violations_pushed, 1);
  m.sample(0.02, q, pushed_fast);  // no plant information: the measured motion, as before
  EXPECT_EQ(m.figures().collisions_while_moving, 2);
  EXPECT_EQ(m.figures().limit_violations, 2);
}

}  // namespace
}  // namespace hri::pipeline
