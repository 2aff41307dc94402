#pragma once
// MujocoJointDynamics: the simulated drives' joints moved by the MuJoCo Panda
// (plant::MujocoDrivenArm: each drive's target velocity into its DriveVelocityLoop, PI + gravity
// + acceleration feed-forward, physics at 1 kHz). Built only where MuJoCo is found
// (HRI_ARMSIM_HAS_MUJOCO).
#include <cstdint>
#include <string>

#include "hil/armsim/joint_dynamics.hpp"
#include "plant/mujoco_driven_arm.hpp"

namespace hri::armsim {

class MujocoJointDynamics : public JointDynamics {
 public:
  // Loads the model and puts the arm at rest at q0 (drives tuned there). false + error.
  bool init(const plant::DrivenArmConfig& config, const JointVector& q0, std::string& error);

  std::uint64_t stepUs() const override { return step_us_; }
  void step(const JointVector& qd_target, const JointVector& qdd_target,
            const std::array<bool, kNumJoints>& powered) override {
    arm_.step(qd_target, qdd_target, powered);
  }
  // Issue 14's "moving" threshold. After a stop the velocity loops' integrators close the lag
  // the arm had behind its command through the model's (soft) joint friction: a creep of a few
  // 1e-3 rad/s that dies out over about a second, which a 1e-3 rad/s threshold would wait for.
  double restVelocity() const override { return 1e-2; }
  JointVector positions() const override { return arm_.positions(); }
  JointVector velocities() const override { return arm_.velocities(); }
  const plant::MujocoDrivenArm& arm() const { return arm_; }

 private:
  plant::MujocoDrivenArm arm_;
  std::uint64_t step_us_ = 1000;
};

}  // namespace hri::armsim
