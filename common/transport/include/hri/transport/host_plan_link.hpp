#pragma once
// HostPlanLink: the host end of the plan protocol on a CAN bus. Encodes plans (optionally
// sending each one `copies` times with identical frames, which the reassembler merges, to ride
// through frame loss), keeps the last sent plans as the executor will rebuild them, and reads
// the executor's status frames to learn which plan it plays (acknowledged id) and whether the
// drives are enabled. Lost frames: the executor's transfer reports (0x290) say which frames of
// the newest plan it holds; the link resends the missing ones of its current plan (at most
// resend_budget x the plan's frame count per plan) and counts the plans that never arrived.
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
  double resend_budget = 1.0;  // resent frames per plan <= this x its frame count; 0: never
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
  // Plans the executor confirmed whole (transfer report "complete", or acknowledged in status).
  std::uint32_t plansDelivered() const { return delivered_; }
  std::uint32_t framesResent() const { return frames_resent_; }
  std::uint32_t transferReports() const { return reports_; }
  std::uint32_t emcyErrorResets() const { return emcy_resets_; }

 private:
  bus::CanBus& bus_;
  HostPlanLinkConfig cfg_;
  std::array<PlanTrajectory, 16> history_{};
  std::array<bool, 16> used_{};
  std::array<bool, 16> delivered_slot_{};
  std::array<std::uint8_t, 16> base_{};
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
  std::size_t current_ = 0;  // history slot of the last plan sent
  std::uint32_t resend_left_ = 0;
  std::uint32_t delivered_ = 0;
  std::uint32_t frames_resent_ = 0;
  std::uint32_t reports_ = 0;
  std::uint32_t emcy_resets_ = 0;

  void markDelivered(std::size_t slot);
  void resendMissing(const protocol::PlanTransferReport& r);
};

}  // namespace hri::transport
