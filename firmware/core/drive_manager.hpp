#pragma once
// DriveManager: the CANopen master side for the 7 CiA 402 joint drives (nodes first_node..+6).
// NMT start (repeated until every drive reports Operational), the CiA 402 state machine to
// Operation Enabled, per bus cycle RPDO1 (controlword + target velocity) then SYNC, TPDO
// parsing, a heartbeat consumer (0x1016 semantics) and EMCY intake. Time passed in; no heap.
#include <array>
#include <cstdint>

#include <hri/common/joint_types.hpp>
#include <hri/protocol/canopen.hpp>
#include <hri/protocol/frame_queue.hpp>

namespace hri::firmware {

using ArmTxQueue = protocol::FrameQueue<32>;

struct DriveManagerConfig {
  std::uint8_t first_node = 1;
  std::uint32_t heartbeat_consumer_us = 300000;  // 3 x the drives' 100 ms producer time
  std::uint32_t boot_timeout_us = 2000000;       // first heartbeat must come within this
  std::uint32_t nmt_retry_us = 100000;
  std::uint32_t feedback_timeout_us = 50000;  // TPDOs older than this: feedback stale
};

struct DriveStatus {
  canopen::DriveState state = canopen::DriveState::kUnknown;
  canopen::NmtState nmt = canopen::NmtState::kBootUp;
  std::uint16_t statusword = 0;
  bool heartbeat_seen = false;
  std::uint64_t last_heartbeat_us = 0;
  bool feedback_seen = false;
  std::uint64_t last_feedback_us = 0;
  std::uint16_t last_emcy = 0;
  std::uint32_t emcy_count = 0;
};

enum class DriveEvent : std::uint8_t { kNone = 0, kDriveFault = 1, kHeartbeatLoss = 2 };

class DriveManager {
 public:
  void init(const DriveManagerConfig& config, std::uint64_t now_us);
  // Any frame from the arm bus; frames of other nodes are ignored.
  void onFrame(const protocol::CanFrame& f, std::uint64_t now_us);
  // One bus cycle: NMT (while starting), RPDO1 per drive, SYNC. qd_command in rad/s.
  void process(std::uint64_t now_us, const JointVector& qd_command, bool quick_stop,
               ArmTxQueue& tx);
  // Latched event since the last call (fault has priority), then cleared.
  DriveEvent takeEvent();
  void requestFaultReset() { fault_reset_requested_ = true; }

  bool allEnabled() const;
  bool feedbackFresh(std::uint64_t now_us) const;
  const JointVector& positions() const { return q_; }
  const JointVector& velocities() const { return qd_; }
  const DriveStatus& drive(int j) const { return drives_[j]; }
  std::uint32_t faultCount() const { return fault_events_; }
  std::uint32_t heartbeatLossCount() const { return heartbeat_events_; }

 private:
  int jointOf(std::uint8_t node) const;

  DriveManagerConfig cfg_{};
  std::array<DriveStatus, kNumJoints> drives_{};
  std::array<canopen::Cia402Master, kNumJoints> masters_{};
  JointVector q_ = JointVector::Zero();
  JointVector qd_ = JointVector::Zero();
  std::uint64_t start_us_ = 0;
  std::uint64_t last_nmt_us_ = 0;
  bool nmt_sent_ = false;
  bool fault_reset_requested_ = false;
  bool fault_pending_ = false;
  bool heartbeat_pending_ = false;
  std::array<bool, kNumJoints> hb_lost_{};
  std::array<bool, kNumJoints> faulted_{};
  std::uint32_t fault_events_ = 0;
  std::uint32_t heartbeat_events_ = 0;
};

}  // namespace hri::firmware
