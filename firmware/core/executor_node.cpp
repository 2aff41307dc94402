#include "firmware/core/executor_node.hpp"

#include <hri/protocol/canopen.hpp>

namespace hri::firmware {

bool ExecutorNode::init(const ExecutorNodeConfig& config, std::uint64_t now_us) {
  *this = ExecutorNode{};
  cfg_ = config;
  if (cfg_.bus_cycle_divider == 0) cfg_.bus_cycle_divider = 1;
  const bool ok = executor_.init(config.executor);
  drives_.init(config.drives, now_us);
  emcy_.init(config.emcy, protocol::kExecutorNode);
  transfer_.init(config.transfer);
  next_status_us_ = now_us;
  next_heartbeat_us_ = now_us;
  return ok && config.bus_cycle_divider > 0;
}

void ExecutorNode::onHostFrame(const protocol::CanFrame& f, std::uint64_t now_us) {
  ++counters_.host_frames;
  protocol::ExecutorCommand cmd;
  if (protocol::parseExecutorCommand(f, cmd)) {
    if (cmd == protocol::ExecutorCommand::kResetFaults) reset_requested_ = true;
    return;
  }
  if (protocol::PlanReassembler::isPlanFrame(f)) transfer_.onPlanFrame(now_us);
  if (reassembler_.accept(f) != protocol::PlanReassembler::Result::kComplete) return;
  ++counters_.plans_received;
  if (now_us > reassembler_.plan().start_time_us) ++counters_.plans_late;
  if (!drives_.allEnabled() || !drives_.feedbackFresh(now_us)) {
    last_verdict_ = PlanVerdict::kDrivesNotReady;
    executor_.noteRejected(last_verdict_);
  } else {
    last_verdict_ = executor_.submitPlan(reassembler_.plan(), now_us, drives_.positions(),
                                         drives_.velocities());
  }
  if (last_verdict_ != PlanVerdict::kAccepted) ++counters_.plans_rejected;
}

void ExecutorNode::onArmFrame(const protocol::CanFrame& f, std::uint64_t now_us) {
  drives_.onFrame(f, now_us);
}

void ExecutorNode::raiseEmcy(std::uint16_t code, std::uint8_t flags, std::uint8_t detail) {
  canopen::Emcy e;
  e.error_code = code;
  e.error_register = code == protocol::kEmcyErrorReset ? 0x00 : 0x01;  // generic error
  e.vendor[0] = flags;
  e.vendor[1] = detail;
  e.vendor[2] = static_cast<std::uint8_t>(executor_.mode());
  emcy_.raise(e);
}

void ExecutorNode::push(const protocol::CanFrame& f, HostTxQueue& tx) {
  if (!tx.push(f)) ++counters_.tx_overflows;
}

void ExecutorNode::step(std::uint64_t now_us, ArmTxQueue& arm_tx, HostTxQueue& host_tx) {
  if (!booted_) {
    // CiA 301: boot-up (heartbeat with state 0x00) on entering pre-operational; the node then
    // starts itself (NMT master self-start) and its heartbeats say operational.
    booted_ = true;
    push(canopen::makeHeartbeat(protocol::kExecutorNode, canopen::NmtState::kBootUp), host_tx);
    next_heartbeat_us_ = now_us + cfg_.heartbeat_period_us;
  }
  if (reset_requested_) {
    reset_requested_ = false;
    executor_.resetFaults();
    drives_.requestFaultReset();
    reported_flags_ = 0;
  }
  switch (drives_.takeEvent()) {
    case DriveEvent::kDriveFault:
      executor_.quickStop(QuickStopCause::kDriveFault);
      break;
    case DriveEvent::kHeartbeatLoss:
      executor_.quickStop(QuickStopCause::kHeartbeatLoss);
      break;
    case DriveEvent::kNone:
      break;
  }
  ExecutorInput in;
  in.now_us = now_us;
  in.q_measured = drives_.positions();
  in.qd_measured = drives_.velocities();
  executor_.process(in, out_);

  if (step_count_++ % cfg_.bus_cycle_divider == 0) {
    const std::size_t before = arm_tx.overflows();
    drives_.process(now_us, out_.qd_command, out_.quick_stop, arm_tx);
    counters_.tx_overflows += static_cast<std::uint32_t>(arm_tx.overflows() - before);
  }
  // New fault flags: one EMCY each (edge), the status frame carries the latched set.
  const std::uint8_t flags = executor_.faultFlags();
  const std::uint8_t fresh = static_cast<std::uint8_t>(flags & ~reported_flags_);
  if (fresh & protocol::kFaultDrive) raiseEmcy(protocol::kEmcyDriveFault, flags, 0);
  if (fresh & protocol::kFaultHeartbeat) raiseEmcy(protocol::kEmcyHeartbeat, flags, 0);
  if (fresh & protocol::kFaultPlanLoss) raiseEmcy(protocol::kEmcyPlanLoss, flags, 0);
  if (fresh & protocol::kFaultPlanRejected) {
    raiseEmcy(protocol::kEmcyPlanRejected, flags, static_cast<std::uint8_t>(last_verdict_));
  }
  // CiA 301 "error reset / no error" once the latched faults are all gone (host reset command,
  // or a new plan after a plan loss). Transient flags (rejected, limited) clear every status
  // period and do not count.
  constexpr std::uint8_t kLatched =
      protocol::kFaultDrive | protocol::kFaultHeartbeat | protocol::kFaultPlanLoss;
  const std::uint8_t latched = flags & kLatched;
  if (latched_faults_ != 0 && latched == 0) raiseEmcy(protocol::kEmcyErrorReset, flags, 0);
  latched_faults_ = latched;
  reported_flags_ = flags;
  protocol::CanFrame tx_frame;
  if (emcy_.process(now_us, tx_frame)) {
    push(tx_frame, host_tx);
    ++counters_.emcy_sent;
  }
  if (transfer_.process(reassembler_.newestTransfer(), now_us, report_counter_, tx_frame)) {
    ++report_counter_;
    push(tx_frame, host_tx);
  }
  if (now_us >= next_status_us_) {
    protocol::ExecutorStatus s;
    s.mode = static_cast<std::uint8_t>(static_cast<std::uint8_t>(out_.mode) |
                                       (drives_.allEnabled() ? protocol::kStatusDrivesEnabled : 0));
    s.fault_flags = flags;
    s.last_plan_id = static_cast<std::uint16_t>(executor_.lastAcceptedId());
    s.time_ms = static_cast<std::uint16_t>(now_us / 1000);
    push(protocol::makeExecutorStatus(s, status_counter_++), host_tx);
    next_status_us_ += cfg_.status_period_us;
    if (next_status_us_ <= now_us) next_status_us_ = now_us + cfg_.status_period_us;
    // Transient flags (plan rejected, limited) are reported once per status period.
    executor_.clearTransientFaultFlags();
    reported_flags_ &= executor_.faultFlags();
  }
  if (now_us >= next_heartbeat_us_) {
    push(canopen::makeHeartbeat(protocol::kExecutorNode, canopen::NmtState::kOperational), host_tx);
    next_heartbeat_us_ += cfg_.heartbeat_period_us;
    if (next_heartbeat_us_ <= now_us) next_heartbeat_us_ = now_us + cfg_.heartbeat_period_us;
  }
}

}  // namespace hri::firmware
