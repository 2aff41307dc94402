#include "hil/armsim/simulated_drive.hpp"

#include <cmath>

#include <hri/protocol/plan_codec.hpp>

namespace hri::armsim {

using canopen::DriveState;
using canopen::NmtState;

void SimulatedDrive::init(std::uint8_t node, const DriveModel& model, double q0) {
  *this = SimulatedDrive{};
  node_ = node;
  m_ = model;
  q_ = q0;
}

void SimulatedDrive::send(const protocol::CanFrame& f, DriveTxQueue& out) {
  if (!silent_) out.push(f);
}

void SimulatedDrive::enterFault(std::uint16_t code, DriveTxQueue* out) {
  if (state_ == DriveState::kFault || state_ == DriveState::kFaultReactionActive) return;
  state_ = DriveState::kFaultReactionActive;
  ramp_ref_ = qd_;
  canopen::Emcy e;
  e.error_code = code;
  e.error_register = 0x01;
  if (out) {
    send(canopen::makeEmcy(node_, e), *out);
  } else {
    pending_emcy_ = code;
  }
}

void SimulatedDrive::injectFault(std::uint16_t emcy_code) {
  fault_cause_ = true;
  enterFault(emcy_code, nullptr);
}

void SimulatedDrive::onFrame(const protocol::CanFrame& f, DriveTxQueue& out) {
  canopen::NmtCommand cmd;
  std::uint8_t node = 0;
  canopen::DrivePdoCommand c;
  if (canopen::parseNmt(f, cmd, node)) {
    if (node != 0 && node != node_) return;
    switch (cmd) {
      case canopen::NmtCommand::kStart:
        nmt_ = NmtState::kOperational;
        break;
      case canopen::NmtCommand::kStop:
        nmt_ = NmtState::kStopped;
        break;
      case canopen::NmtCommand::kEnterPreOperational:
        nmt_ = NmtState::kPreOperational;
        break;
      case canopen::NmtCommand::kResetNode:
      case canopen::NmtCommand::kResetCommunication:
        nmt_ = NmtState::kBootUp;
        boot_sent_ = false;
        break;
    }
    return;
  }
  if (nmt_ != NmtState::kOperational) return;  // PDOs and SYNC only when operational
  if (canopen::parseRpdo1(f, node, c) && node == node_) {
    rx_controlword_ = c.controlword;
    rx_target_ = c.target_velocity;
    rx_pending_ = true;
    return;
  }
  if (!canopen::isSync(f)) return;
  ++syncs_;
  const double target_before = target_;
  if (rx_pending_) {
    rx_pending_ = false;
    const bool edge = (rx_controlword_ & 0x80) && !(last_controlword_ & 0x80);
    const DriveState before = state_;
    if (!(state_ == DriveState::kFault && fault_cause_)) {
      state_ = canopen::nextDriveState(state_, rx_controlword_, edge);
    }
    if (before == DriveState::kOperationEnabled && state_ == DriveState::kQuickStopActive) {
      ramp_ref_ = qd_;
    }
    if (before == DriveState::kFault && state_ != DriveState::kFault) {
      send(canopen::makeEmcy(node_, canopen::Emcy{}), out);  // CiA 301: 0x0000 error reset
    }
    last_controlword_ = rx_controlword_;
    target_ = rx_target_ * protocol::kVelocityLsb;  // CSV: applied at SYNC
  }
  // The target's slope between SYNCs: the acceleration a drive feeds forward (physics joints).
  sync_slope_ = since_sync_s_ > 0 ? (target_ - target_before) / since_sync_s_ : 0.0;
  since_sync_s_ = 0;
  if (pending_emcy_ != 0) {
    canopen::Emcy e;
    e.error_code = pending_emcy_;
    e.error_register = 0x01;
    send(canopen::makeEmcy(node_, e), out);
    pending_emcy_ = 0;
  }
  const double qq = std::nearbyint(q_ / m_.encoder_lsb) * m_.encoder_lsb;
  const double vq = std::nearbyint(qd_ / m_.velocity_lsb) * m_.velocity_lsb;
  send(canopen::makeTpdo1(node_, {canopen::encodeStatusword(state_),
                                  canopen::toFixed32(qq, protocol::kPositionLsb)}),
       out);
  send(canopen::makeTpdo2(node_, canopen::toFixed32(vq, protocol::kVelocityLsb)), out);
}

void SimulatedDrive::tick(std::uint64_t now_us, DriveTxQueue& out) {
  if (state_ == DriveState::kNotReadyToSwitchOn) state_ = DriveState::kSwitchOnDisabled;
  if (nmt_ == NmtState::kBootUp) {
    if (!boot_sent_) {
      send(canopen::makeHeartbeat(node_, NmtState::kBootUp), out);
      boot_sent_ = true;
      nmt_ = NmtState::kPreOperational;
      next_heartbeat_us_ = now_us + m_.heartbeat_period_us;
    }
    return;
  }
  if (now_us >= next_heartbeat_us_) {
    send(canopen::makeHeartbeat(node_, nmt_), out);
    next_heartbeat_us_ += m_.heartbeat_period_us;
    if (next_heartbeat_us_ <= now_us) next_heartbeat_us_ = now_us + m_.heartbeat_period_us;
  }
}

bool SimulatedDrive::servoTarget(double h, double& ref, double& ref_accel) {
  since_sync_s_ += h;
  ref = 0;
  ref_accel = 0;
  switch (state_) {
    case DriveState::kOperationEnabled:
      ref = target_;
      ref_accel = sync_slope_;
      break;
    case DriveState::kQuickStopActive:
    case DriveState::kFaultReactionActive: {
      const double dv = m_.quick_stop_decel * h;
      const double before = ramp_ref_;
      ramp_ref_ = std::fabs(ramp_ref_) <= dv ? 0.0 : ramp_ref_ - std::copysign(dv, ramp_ref_);
      ref = ramp_ref_;
      ref_accel = (ramp_ref_ - before) / h;
      if (ramp_ref_ == 0.0 && std::fabs(qd_) < m_.standstill_velocity) {
        state_ = state_ == DriveState::kQuickStopActive ? DriveState::kSwitchOnDisabled
                                                        : DriveState::kFault;
      }
      break;
    }
    default:
      return false;  // power stage off, holding brake closed
  }
  if (std::fabs(ref) > m_.max_velocity) {
    ref = std::copysign(m_.max_velocity, ref);
    ref_accel = 0;
  }
  return true;
}

void SimulatedDrive::checkHardStops() {
  if (q_ < m_.q_min || q_ > m_.q_max) {
    q_ = std::fmax(m_.q_min, std::fmin(m_.q_max, q_));
    qd_ = accel_ = 0;
    fault_cause_ = true;
    enterFault(0x7320, nullptr);  // position error
  }
}

void SimulatedDrive::setMeasured(double q, double qd) {
  q_ = q;
  qd_ = qd;
  if (q_ < m_.q_min || q_ > m_.q_max) {  // the physics joint is not clamped here: it ramps down
    fault_cause_ = true;
    enterFault(0x7320, nullptr);
  }
}

void SimulatedDrive::advance(double dt_s) {
  double left = dt_s;
  while (left > 1e-12) {
    const double h = left < m_.substep_s ? left : m_.substep_s;
    left -= h;
    double ref = 0, ref_accel = 0;
    if (!servoTarget(h, ref, ref_accel)) {
      qd_ = accel_ = integral_ = 0;
      continue;
    }
    const double e = ref - qd_;
    double a_cmd = m_.kp * e + m_.ki * integral_;
    if (std::fabs(a_cmd) < m_.max_accel) {
      integral_ += e * h;  // anti-windup: integrate only while not saturated
    } else {
      a_cmd = std::copysign(m_.max_accel, a_cmd);
    }
    accel_ += (a_cmd - accel_) * (h / (m_.motor_lag_s + h));
    qd_ += accel_ * h;
    q_ += qd_ * h;
    checkHardStops();
  }
}

}  // namespace hri::armsim
