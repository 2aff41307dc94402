#pragma once
// HostPlanLink: the host end of the plan protocol on a CAN bus. Encodes plans (optionally
// sending each one `copies` times with identical frames, which the reassembler merges, to ride
// through frame loss), keeps the last sent plans as the executor will rebuild them, and reads
// the executor's status frames to learn which plan it plays (acknowledged id) and whether the
// drives are enabled.
#include <array>
#include <cstdint>

#include <hri/common/joint_plan.hpp>
#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

#include <hri/transport/can_bus.hpp>

namespace hri::transport {

struct HostPlanLinkConfig {
  protocol::FrameFormat format = protocol::FrameFormat::kClassic;
  int copies = 1;
};

class HostPlanLink {
 public:
  HostPlanLink(bus::CanBus& bus, const HostPlanLinkConfig& config);
  void poll();  // drain received frames (status, EMCY)
  protocol::EncodeStatus sendPlan(const JointPlan& plan);
  bool sendResetFaults();
  // The sent plan the executor last acknowledged, or null.
  const PlanTrajectory* ackedPlan() const;
  bool haveStatus() const { return have_status_; }
  const protocol::ExecutorStatus& status() const { return status_; }
  bool drivesEnabled() const {
    return have_status_ && (status_.mode & protocol::kStatusDrivesEnabled) != 0;
  }
  std::uint32_t emcyCount() const { return emcy_; }
  std::uint16_t lastEmcyCode() const { return last_emcy_; }
  std::uint32_t plansSent() const { return sent_; }
  std::uint32_t sendErrors() const { return send_errors_; }

 private:
  bus::CanBus& bus_;
  HostPlanLinkConfig cfg_;
  std::array<PlanTrajectory, 16> history_{};
  std::array<bool, 16> used_{};
  std::size_t next_slot_ = 0;
  std::uint8_t counter_ = 0;
  std::uint8_t command_counter_ = 0;
  protocol::PlanFrames frames_{};
  protocol::ExecutorStatus status_{};
  bool have_status_ = false;
  std::uint32_t emcy_ = 0;
  std::uint16_t last_emcy_ = 0;
  std::uint32_t sent_ = 0;
  std::uint32_t send_errors_ = 0;
};

}  // namespace hri::transport
