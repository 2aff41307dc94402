#pragma once
// ArmFeedback: the arm's measured joint state as the host reads it from the drives' own TPDOs on
// the arm bus (TPDO1: statusword + position actual 0x6064, TPDO2: velocity actual 0x606C). The host
// never takes the arm state from its own plans for safety figures: clearance is computed from this.
#include <array>
#include <cstdint>

#include <hri/common/joint_types.hpp>
#include <hri/protocol/can_frame.hpp>

#include <hri/transport/can_bus.hpp>

namespace hri::link {

class ArmFeedback {
 public:
  explicit ArmFeedback(std::uint8_t first_node = 1) : first_node_(first_node) {}
  // Takes every frame; returns true if it was a drive TPDO of this arm.
  bool onFrame(const protocol::CanFrame& f, std::uint64_t now_us);
  // Reads every pending frame of `bus` (poll), returns how many were drive TPDOs.
  int drain(bus::CanBus& bus, std::uint64_t now_us);
  // All joints reported position and velocity at least once.
  bool complete() const { return (seen_q_ & seen_qd_) == 0x7F; }
  const JointVector& positions() const { return q_; }
  const JointVector& velocities() const { return qd_; }
  std::uint16_t statusword(int joint) const { return statusword_[joint]; }
  std::uint64_t lastUpdateUs() const { return last_us_; }
  std::uint64_t frames() const { return frames_; }
  // Acceptance filters for a socket that only needs the drive TPDOs (0x180-0x1FF, 0x280-0x2FF).
  static const bus::CanFilter* filters(std::size_t& n);

 private:
  std::uint8_t first_node_;
  JointVector q_ = JointVector::Zero();
  JointVector qd_ = JointVector::Zero();
  std::array<std::uint16_t, kNumJoints> statusword_{};
  std::uint8_t seen_q_ = 0, seen_qd_ = 0;
  std::uint64_t last_us_ = 0;
  std::uint64_t frames_ = 0;
};

}  // namespace hri::link
