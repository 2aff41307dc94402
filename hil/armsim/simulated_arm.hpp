#pragma once
// SimulatedArm: 7 SimulatedDrives on one CAN bus port (nodes 1..7). process(now) advances the
// physics to now, handles every frame that has arrived and sends the drives' answers.
#include <array>
#include <cstdint>

#include <hri/common/joint_limits.hpp>

#include <hri/transport/can_bus.hpp>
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
  void init(const ArmModel& model, bus::CanBus& bus, std::uint64_t now_us);
  void process(std::uint64_t now_us);
  SimulatedDrive& drive(int j) { return drives_[j]; }
  const SimulatedDrive& drive(int j) const { return drives_[j]; }
  int joints() const { return joints_; }
  JointVector positions() const;
  JointVector velocities() const;
  std::uint64_t sendErrors() const { return send_errors_; }

 private:
  std::array<SimulatedDrive, kNumJoints> drives_{};
  int joints_ = kNumJoints;
  bus::CanBus* bus_ = nullptr;
  std::uint64_t last_us_ = 0;
  DriveTxQueue out_{};
  std::uint64_t send_errors_ = 0;
};

}  // namespace hri::armsim
