// One source of joint limits: the limits the firmware enforces by default (common/'s
// JointLimits::frankaPanda(), the executor's default configuration) are the ones of the URDF the
// host plans with. A change to either that is not made to the other fails here.
#include <string>

#include <gtest/gtest.h>

#include <hri/common/joint_limits.hpp>

#include "firmware/core/executor_node.hpp"
#include "robot/panda.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri {
namespace {

robot::JointLimitVectors urdfLimits() {
  robot::RobotDescription d;
  std::string why;
  robot::RobotKinematics kin;
  EXPECT_TRUE(robot::panda::loadDescription(d, &why)) << why;
  EXPECT_TRUE(kin.init(d, &why)) << why;
  return kin.limits();
}

void expectSameLimits(const JointLimits& fw, const robot::JointLimitVectors& urdf) {
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_DOUBLE_EQ(fw.q_min[j], urdf.lower[j]) << "joint " << j + 1 << " lower";
    EXPECT_DOUBLE_EQ(fw.q_max[j], urdf.upper[j]) << "joint " << j + 1 << " upper";
    EXPECT_DOUBLE_EQ(fw.qd_max[j], urdf.velocity[j]) << "joint " << j + 1 << " velocity";
    EXPECT_DOUBLE_EQ(fw.qdd_max[j], urdf.acceleration[j]) << "joint " << j + 1 << " acceleration";
  }
}

TEST(FirmwareLimits, CommonPandaLimitsMatchTheUrdfTheHostLoads) {
  expectSameLimits(JointLimits::frankaPanda(), urdfLimits());
}

TEST(FirmwareLimits, ExecutorDefaultConfigurationEnforcesTheUrdfLimits) {
  const firmware::ExecutorNodeConfig node{};
  expectSameLimits(node.executor.limits, urdfLimits());
}

}  // namespace
}  // namespace hri
