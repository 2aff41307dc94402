#pragma once
// SimulatedArm: 7 SimulatedDrives on one CAN bus port (nodes 1..7). process(now) advances the
// physics to now, handles every frame that has arrived and sends the drives' answers. The joints
// move by the drives' own servo model (ideal), or by a JointDynamics (e.g. MuJoCo) in whole
// steps of its own.
#include <array>
#include <cstdint>

#include <hri/common/joint_limits.hpp>

#include <hri/transport/can_bus.hpp>
#include "hil/armsim/joint_dynamics.hpp"
#include "hil/armsim/simulated_drive.hpp"

namespace hri::armsim {

struct ArmModel {
  DriveModel drive{};
  std::uint8_t first_node = 1;
  int joints = kNumJoints;
  JointVector q0 = JointVector::Zero();
  bool hard_stops_from_limits = true;  // hard stops slightly outside the Panda limits
};

class SimulatedArm {
 public:
  // dynamics: null = each drive's own servo; else owned by the caller, at model.q0 and at rest,
  // outliving the arm.
  void init(const ArmModel& model, bus::CanBus& bus, std::uint64_t now_us,
            JointDynamics* dynamics = nullptr);
  void process(std::uint64_t now_us);
  SimulatedDrive& drive(int j) { return drives_[j]; }
  const SimulatedDrive& drive(int j) const { return drives_[j]; }
  int joints() const { return joints_; }
  JointVector positions() const;
  JointVector velocities() const;
  std::uint64_t sendErrors() const { return send_errors_; }
  JointDynamics* dynamics() const { return dynamics_; }

 private:
  std::array<SimulatedDrive, kNumJoints> drives_{};
  int joints_ = kNumJoints;
  void stepDynamics();

  bus::CanBus* bus_ = nullptr;
  JointDynamics* dynamics_ = nullptr;
  std::uint64_t last_us_ = 0;
  std::uint64_t pending_us_ = 0;  // time not yet stepped by the dynamics (< one step)
  DriveTxQueue out_{};
  std::uint64_t send_errors_ = 0;
};

}  // namespace hri::armsim
