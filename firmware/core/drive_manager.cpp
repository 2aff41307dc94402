#include "firmware/core/drive_manager.hpp"

#include <hri/protocol/plan_codec.hpp>

namespace hri::firmware {

using canopen::DriveState;
using canopen::NmtState;

void DriveManager::init(const DriveManagerConfig& config, std::uint64_t now_us) {
  *this = DriveManager{};
  cfg_ = config;
  start_us_ = now_us;
}

int DriveManager::jointOf(std::uint8_t node) const {
  const int j = static_cast<int>(node) - cfg_.first_node;
  return (j >= 0 && j < kNumJoints) ? j : -1;
}

void DriveManager::onFrame(const protocol::CanFrame& f, std::uint64_t now_us) {
  std::uint8_t node = 0;
  canopen::DriveTpdo1 t1;
  std::int32_t vel = 0;
  NmtState nmt;
  canopen::Emcy emcy;
  if (canopen::parseTpdo1(f, node, t1)) {
    const int j = jointOf(node);
    if (j < 0) return;
    drives_[j].statusword = t1.statusword;
    drives_[j].state = canopen::decodeStatusword(t1.statusword);
    drives_[j].last_feedback_us = now_us;
    drives_[j].feedback_seen = true;
    q_[j] = t1.position * protocol::kPositionLsb;
    const bool fault = drives_[j].state == DriveState::kFault ||
                       drives_[j].state == DriveState::kFaultReactionActive;
    if (fault && !faulted_[j]) {
      faulted_[j] = true;
      fault_pending_ = true;
      ++fault_events_;
    }
    if (!fault) faulted_[j] = false;
  } else if (canopen::parseTpdo2(f, node, vel)) {
    const int j = jointOf(node);
    if (j >= 0) qd_[j] = vel * protocol::kVelocityLsb;
  } else if (canopen::parseHeartbeat(f, node, nmt)) {
    const int j = jointOf(node);
    if (j < 0) return;
    drives_[j].heartbeat_seen = true;
    drives_[j].last_heartbeat_us = now_us;
    drives_[j].nmt = nmt;
    if (nmt == NmtState::kBootUp) nmt_sent_ = false;  // a drive rebooted: start it again
  } else if (canopen::parseEmcy(f, node, emcy)) {
    const int j = jointOf(node);
    if (j < 0) return;
    drives_[j].last_emcy = emcy.error_code;
    ++drives_[j].emcy_count;
    if (emcy.error_code != 0 && !faulted_[j]) {
      faulted_[j] = true;
      fault_pending_ = true;
      ++fault_events_;
    }
  }
}

void DriveManager::process(std::uint64_t now_us, const JointVector& qd_command, bool quick_stop,
                           ArmTxQueue& tx) {
  // Heartbeat consumer.
  for (int j = 0; j < kNumJoints; ++j) {
    DriveStatus& d = drives_[j];
    const bool late = d.heartbeat_seen ? now_us > d.last_heartbeat_us + cfg_.heartbeat_consumer_us
                                       : now_us > start_us_ + cfg_.boot_timeout_us;
    if (late && !hb_lost_[j]) {
      hb_lost_[j] = true;
      heartbeat_pending_ = true;
      ++heartbeat_events_;
    }
    if (!late) hb_lost_[j] = false;
  }
  bool all_operational = true;
  for (const DriveStatus& d : drives_) all_operational &= d.nmt == NmtState::kOperational;
  if (!all_operational && (!nmt_sent_ || now_us >= last_nmt_us_ + cfg_.nmt_retry_us)) {
    tx.push(canopen::makeNmt(canopen::NmtCommand::kStart, 0));
    nmt_sent_ = true;
    last_nmt_us_ = now_us;
  }
  const bool reset = fault_reset_requested_;
  fault_reset_requested_ = false;
  for (int j = 0; j < kNumJoints; ++j) {
    const DriveStatus& d = drives_[j];
    canopen::DrivePdoCommand c;
    c.controlword = masters_[j].next(d.state, true, quick_stop, reset);
    const bool enabled = d.state == DriveState::kOperationEnabled && !quick_stop;
    c.target_velocity = enabled ? canopen::toFixed32(qd_command[j], protocol::kVelocityLsb) : 0;
    tx.push(canopen::makeRpdo1(static_cast<std::uint8_t>(cfg_.first_node + j), c));
  }
  tx.push(canopen::makeSync());
}

DriveEvent DriveManager::takeEvent() {
  DriveEvent e = DriveEvent::kNone;
  if (fault_pending_) {
    e = DriveEvent::kDriveFault;
  } else if (heartbeat_pending_) {
    e = DriveEvent::kHeartbeatLoss;
  }
  fault_pending_ = heartbeat_pending_ = false;
  return e;
}

bool DriveManager::allEnabled() const {
  for (const DriveStatus& d : drives_) {
    if (d.state != DriveState::kOperationEnabled) return false;
  }
  return true;
}

bool DriveManager::feedbackFresh(std::uint64_t now_us) const {
  for (const DriveStatus& d : drives_) {
    if (!d.feedback_seen || now_us > d.last_feedback_us + cfg_.feedback_timeout_us) {
      return false;
    }
  }
  return true;
}

}  // namespace hri::firmware
