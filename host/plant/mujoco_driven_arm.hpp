#pragma once
// MujocoDrivenArm: the MuJoCo Panda behind velocity targets, without an executor: each joint's
// DriveVelocityLoop (PI + gravity + acceleration feed-forward, saturated; the same tuning and
// feed-forward as MujocoPlant's) follows the velocity target it is given, MuJoCo steps the arm.
// For test equipment that has drives of its own (hri-armsim --plant mujoco: the simulated
// CiA 402 drives' targets in, the joints' physics out). No person in the scene. step() allocates
// nothing.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <hri/common/joint_types.hpp>

#include "plant/drive_velocity_loop.hpp"

namespace hri::plant {

struct DrivenArmConfig {
  std::string model_path;             // empty: the shipped model
  double physics_dt_s = 0.001;        // MuJoCo timestep, a whole number of us, <= 1 ms
  double drive_bandwidth_rad_s = 60;  // kp = M_jj * bandwidth, ki = kp * bandwidth / 4
  bool gravity_feedforward = true;
  DriveFeedforward acceleration_feedforward = DriveFeedforward::kModel;
};

class MujocoDrivenArm {
 public:
  MujocoDrivenArm();
  ~MujocoDrivenArm();
  MujocoDrivenArm(const MujocoDrivenArm&) = delete;
  MujocoDrivenArm& operator=(const MujocoDrivenArm&) = delete;

  bool init(const DrivenArmConfig& config, std::string& error);
  // At rest at q; the drives are tuned on the arm's inertia there.
  bool reset(const JointVector& q, std::string& error);
  // One physics step: per joint the velocity target, its rate of change (the acceleration
  // feed-forward) and whether the drive's power stage is on. Off: the joint's holding brake
  // locks it where it is (no torque, velocity 0; the velocity loop's integrator is cleared).
  void step(const JointVector& qd_target, const JointVector& qdd_target,
            const std::array<bool, kNumJoints>& powered);

  JointVector positions() const;
  JointVector velocities() const;
  const JointVector& torques() const { return tau_; }  // of the last step
  double stepS() const { return cfg_.physics_dt_s; }
  double time() const { return steps_ * cfg_.physics_dt_s; }
  std::uint64_t physicsSteps() const { return steps_; }
  std::uint64_t torqueSaturatedSteps() const { return saturated_steps_; }
  double torqueLimit(int joint) const { return drives_[joint].gains().torque_limit; }

 private:
  struct Impl;
  void holdBrakes();

  std::unique_ptr<Impl> m_;
  DrivenArmConfig cfg_{};
  std::array<DriveVelocityLoop, kNumJoints> drives_{};
  JointVector tuned_inertia_ = JointVector::Zero();
  JointVector tau_ = JointVector::Zero();
  JointVector brake_q_ = JointVector::Zero();
  std::array<bool, kNumJoints> braked_{};
  std::uint64_t steps_ = 0, saturated_steps_ = 0;
};

}  // namespace hri::plant
