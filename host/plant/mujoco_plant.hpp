#pragma once
// MujocoPlant: the arm port backed by physics. The firmware core's JointVelocityExecutor
// (unchanged) plays the plans at its own rate and commands joint velocities; each joint's drive
// velocity loop (DriveVelocityLoop: PI -> torque + gravity feed-forward, saturated) runs at the
// physics rate; MuJoCo integrates the Panda model (host/plant/model/panda.xml). The person is
// posed kinematically from a HumanGeometry; every robot-human contact is measured.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "arm/arm_port.hpp"
#include "firmware/core/joint_velocity_executor.hpp"
#include "plant/contact_event.hpp"
#include "plant/drive_velocity_loop.hpp"
#include "plant/human_geometry.hpp"
#include "plant/yielding_human.hpp"

namespace hri::plant {

class PlantVideo;

struct PlantConfig {
  std::string model_path;             // empty: the shipped model (config::kPandaMjcfFile)
  double physics_dt_s = 0.001;        // MuJoCo timestep, <= 1 ms
  double executor_rate_hz = 250;      // the executor's control rate (250 .. 1000 Hz)
  double drive_bandwidth_rad_s = 60;  // velocity loop: kp = M_jj * bandwidth, ki = kp * bw / 4
  bool gravity_feedforward = true;
  // Acceleration feed-forward of the velocity loop (docs/physics.md, "Drives"): none (PI only:
  // the integrator carries the braking torque and releases it as a ring-out when the plan stops),
  // command (the drive differentiates its velocity command and multiplies by the inertia it was
  // tuned on, a standard servo-drive feature; no extra wire data) or model (the same
  // acceleration through the arm's mass matrix M(q) now: a model-based controller's torque
  // offset).
  DriveFeedforward acceleration_feedforward = DriveFeedforward::kModel;
  firmware::ExecutorConfig executor{};
  // The person: free bodies with the ISO/TS 15066 effective masses that follow their script
  // through saturated muscles and yield to the robot (default), or mocap bodies of infinite mass
  // that go wherever the script says, through the robot if need be (kinematic_human).
  bool kinematic_human = false;
  YieldingHumanConfig human{};
};

// The model's name for the robot's joints, bodies and motors (panda_joint1, ...).
inline constexpr int kPlantJoints = 7;

class MujocoPlant : public arm::ArmPort {
 public:
  MujocoPlant();
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  // Loads the model with the person's parts added as mocap bodies; `human` may be null (no one
  // in the scene) and must outlive the plant. false + error naming the problem.
  bool init(const PlantConfig& config, const HumanGeometry* human, std::string& error);

  bool reset(const planning::JointState& s, std::string& error) override;
  planning::JointState read(double t) override;
  void write(const PlanTrajectory& plan, double t) override;
  void update(double dt) override;
  const char* name() const override { return "mujoco"; }

  // Contacts still open are closed into the figures.
  const PlantFigures& figures();
  const firmware::JointVelocityExecutor& executor() const { return executor_; }
  // Model facts for tests: body mass by name (-1: no such body), joint torque limit.
  double bodyMass(const std::string& body) const;
  double torqueLimit(int joint) const;
  const DriveVelocityLoop& drive(int joint) const { return drives_[joint]; }
  // World position of the tool centre point (site "tcp"), at the last physics step.
  Eigen::Vector3d tcpPosition() const;
  double time() const { return t_us_ * 1e-6; }
  std::uint64_t timeUs() const { return t_us_; }
  // The executor's last velocity command and the torques of the last physics step.
  const JointVector& velocityCommand() const { return qd_command_; }
  const JointVector& torques() const { return tau_; }
  // Pictures of the run (owned by the caller; null: none), rendered after physics steps when a
  // frame is due. The first failure stops the pictures and is kept in videoError().
  void attachVideo(PlantVideo* video) { video_ = video; }
  const std::string& videoError() const { return video_error_; }
  // The scene as loaded (robot, person, floor) as an MJCF file `mujoco-simulate` opens.
  bool saveScene(const std::string& path, std::string& error) const;
  // The robot's own motion now: the plan (the executor's reference) moves some joint faster than
  // 1e-3 rad/s. pushedByHuman: the plan is at rest and the person touched the arm within
  // kPushMemoryS, so its measured motion may be the push (SafetyMetrics counts apart).
  bool planMoving() const;
  bool pushedByHuman() const;

 private:
  struct Impl;
  void physicsStep();
  void poseHuman(double t);
  void driveHuman();  // the yielding person's muscle wrenches, after mj_step1
  void recordContacts();
  void closeContact(int slot);
  bool touchedRecently() const;  // a robot-human contact within kPushMemoryS before now

  std::unique_ptr<Impl> m_;
  PlantConfig cfg_{};
  const HumanGeometry* human_ = nullptr;
  firmware::JointVelocityExecutor executor_{};
  std::array<DriveVelocityLoop, kPlantJoints> drives_{};
  std::uint64_t t_us_ = 0, dt_us_ = 1000, exec_period_us_ = 4000, next_exec_us_ = 0;
  std::uint32_t next_plan_id_ = 1;
  JointVector qd_command_ = JointVector::Zero();
  JointVector qdd_command_ = JointVector::Zero();    // the command's rate of change, rad/s^2
  JointVector tuned_inertia_ = JointVector::Zero();  // M_jj at the start pose (drive tuning)
  JointVector tau_ = JointVector::Zero();
  JointReference reference_{};
  bool reference_valid_ = false;
  JointVector reference_qd_ = JointVector::Zero();  // the plan's velocity now (0 without a plan)
  bool touched_ever_ = false;
  std::uint64_t last_touch_us_ = 0;  // last physics step with a robot-human contact
  PlantFigures fig_{};
  PlantVideo* video_ = nullptr;
  std::string video_error_;
};

}  // namespace hri::plant
