#include "firmware/core/joint_velocity_executor.hpp"

#include <cmath>

#include <hri/protocol/executor_messages.hpp>

namespace hri::firmware {

const char* toString(ExecutorMode m) {
  switch (m) {
    case ExecutorMode::kNoPlan:
      return "no-plan";
    case ExecutorMode::kTracking:
      return "tracking";
    case ExecutorMode::kHolding:
      return "holding";
    case ExecutorMode::kQuickStop:
      return "quick-stop";
  }
  return "?";
}

const char* toString(PlanVerdict v) {
  switch (v) {
    case PlanVerdict::kAccepted:
      return "accepted";
    case PlanVerdict::kBadShape:
      return "bad shape (steps not in 1..20 or dt = 0)";
    case PlanVerdict::kNotFinite:
      return "NaN or infinity in the plan";
    case PlanVerdict::kStaleId:
      return "plan id not newer than the last accepted";
    case PlanVerdict::kExpired:
      return "plan already over";
    case PlanVerdict::kPositionLimit:
      return "plan leaves the position limits";
    case PlanVerdict::kVelocityLimit:
      return "plan exceeds the velocity limits";
    case PlanVerdict::kAccelerationLimit:
      return "plan exceeds the acceleration limits";
    case PlanVerdict::kNotEndingAtRest:
      return "plan does not end at rest";
    case PlanVerdict::kDiscontinuous:
      return "plan start does not continue the current motion";
    case PlanVerdict::kQuickStopLatched:
      return "quick stop latched";
    case PlanVerdict::kDrivesNotReady:
      return "drives not enabled or feedback stale";
    case PlanVerdict::kCount:
      break;
  }
  return "?";
}

bool JointVelocityExecutor::init(const ExecutorConfig& config) {
  const JointLimits& l = config.limits;
  const bool ok = l.q_min.allFinite() && l.q_max.allFinite() && l.qd_max.allFinite() &&
                  l.qdd_max.allFinite() && (l.q_max.array() > l.q_min.array()).all() &&
                  (l.qd_max.array() > 0).all() && (l.qdd_max.array() > 0).all() &&
                  config.velocity_scale > 0 && config.velocity_scale <= 1 && config.max_dt_us > 0;
  *this = JointVelocityExecutor{};
  if (ok) cfg_ = config;
  qd_max_ = cfg_.limits.qd_max * cfg_.velocity_scale;
  return ok;
}

PlanVerdict JointVelocityExecutor::validate(const PlanTrajectory& t, std::uint64_t now_us,
                                            const JointVector& q_meas,
                                            const JointVector& qd_meas) const {
  const JointPlan& p = t.plan;
  if (p.steps == 0 || p.steps > kMaxPlanSteps || p.dt_us == 0) return PlanVerdict::kBadShape;
  if (!p.q0.allFinite() || !p.qd0.allFinite()) return PlanVerdict::kNotFinite;
  for (int k = 0; k < p.steps; ++k) {
    if (!p.u[k].allFinite()) return PlanVerdict::kNotFinite;
  }
  if (any_accepted_ && p.id <= last_id_) return PlanVerdict::kStaleId;
  if (p.endTimeUs() <= now_us) return PlanVerdict::kExpired;
  const JointLimits& l = cfg_.limits;
  const double dt = p.dt_us * 1e-6;
  for (int k = 0; k < p.steps; ++k) {
    if (((p.u[k].array().abs() - l.qdd_max.array()) > cfg_.accel_tol).any()) {
      return PlanVerdict::kAccelerationLimit;
    }
  }
  for (int k = 0; k <= p.steps; ++k) {
    if (((t.qd_k[k].array().abs() - qd_max_.array()) > 1e-6).any()) {
      return PlanVerdict::kVelocityLimit;
    }
    if ((t.q_k[k].array() < l.q_min.array()).any() || (t.q_k[k].array() > l.q_max.array()).any()) {
      return PlanVerdict::kPositionLimit;
    }
  }
  // Inside a step the position is extreme where the velocity crosses zero.
  for (int k = 0; k < p.steps; ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      const double v0 = t.qd_k[k][j], v1 = t.qd_k[k + 1][j], u = p.u[k][j];
      if (v0 * v1 < 0 && u != 0) {
        const double tau = -v0 / u;
        if (tau > 0 && tau < dt) {
          const double q = t.q_k[k][j] + v0 * tau + 0.5 * u * tau * tau;
          if (q < l.q_min[j] || q > l.q_max[j]) return PlanVerdict::kPositionLimit;
        }
      }
    }
  }
  if ((t.endVelocity().array().abs() > cfg_.rest_tol).any()) return PlanVerdict::kNotEndingAtRest;
  // Continuity: the plan must continue what is being played at its start time; with nothing
  // being played, it must start from where the arm is.
  JointReference ref;
  if (referenceAt(p.start_time_us, ref)) {
    if (((p.q0 - ref.q).array().abs() > cfg_.continuity_q_tol).any() ||
        ((p.qd0 - ref.qd).array().abs() > cfg_.continuity_qd_tol).any()) {
      return PlanVerdict::kDiscontinuous;
    }
  } else {
    const JointReference now = t.sample(now_us);
    if (((now.q - q_meas).array().abs() > cfg_.start_q_tol).any() ||
        ((now.qd - qd_meas).array().abs() > cfg_.start_qd_tol).any()) {
      return PlanVerdict::kDiscontinuous;
    }
  }
  return PlanVerdict::kAccepted;
}

bool JointVelocityExecutor::referenceAt(std::uint64_t t_us, JointReference& ref) const {
  if (has_next_ && t_us >= next_.plan.start_time_us) {
    ref = next_.sample(t_us);
    return true;
  }
  if (has_active_) {
    ref = active_.sample(t_us);
    if (t_us >= active_.plan.endTimeUs()) ref.qd.setZero();  // held at rest after the end
    return true;
  }
  return false;
}

PlanVerdict JointVelocityExecutor::submitPlan(const JointPlan& plan, std::uint64_t now_us,
                                              const JointVector& q_measured,
                                              const JointVector& qd_measured) {
  PlanVerdict v = PlanVerdict::kAccepted;
  if (mode_ == ExecutorMode::kQuickStop) {
    v = PlanVerdict::kQuickStopLatched;
  } else {
    // Validated against everything held (a pending plan included), then it replaces the
    // pending slot; the active plan keeps playing until the new one's start time.
    PlanTrajectory candidate;
    candidate.plan = plan;
    if (plan.steps >= 1 && plan.steps <= kMaxPlanSteps) candidate.rebuild();
    v = validate(candidate, now_us, q_measured, qd_measured);
    if (v == PlanVerdict::kAccepted) {
      next_ = candidate;
      has_next_ = true;
      any_accepted_ = true;
      last_id_ = plan.id;
      last_plan_rx_us_ = now_us;
      plan_loss_reported_ = false;
      fault_flags_ &= static_cast<std::uint8_t>(~protocol::kFaultPlanLoss);
      ++counters_.accepted;
    }
  }
  if (v != PlanVerdict::kAccepted) noteRejected(v);
  return v;
}

void JointVelocityExecutor::noteRejected(PlanVerdict v) {
  ++counters_.rejected[static_cast<int>(v)];
  fault_flags_ |= protocol::kFaultPlanRejected;
}

void JointVelocityExecutor::quickStop(QuickStopCause cause) {
  if (mode_ != ExecutorMode::kQuickStop) {
    if (cause == QuickStopCause::kDriveFault) ++counters_.drive_faults;
    if (cause == QuickStopCause::kHeartbeatLoss) ++counters_.heartbeat_losses;
  }
  fault_flags_ |=
      cause == QuickStopCause::kHeartbeatLoss ? protocol::kFaultHeartbeat : protocol::kFaultDrive;
  mode_ = ExecutorMode::kQuickStop;
  has_active_ = has_next_ = false;
}

void JointVelocityExecutor::clearTransientFaultFlags() {
  fault_flags_ &= protocol::kFaultDrive | protocol::kFaultHeartbeat | protocol::kFaultPlanLoss;
}

void JointVelocityExecutor::resetFaults() {
  if (mode_ == ExecutorMode::kQuickStop) mode_ = ExecutorMode::kNoPlan;
  fault_flags_ = 0;
}

void JointVelocityExecutor::process(const ExecutorInput& in, ExecutorOutput& out) {
  ++counters_.steps;
  const JointLimits& l = cfg_.limits;
  if (!started_) {
    started_ = true;
    last_step_us_ = in.now_us;
    last_command_ = in.qd_measured.allFinite() ? in.qd_measured : JointVector::Zero();
    last_plan_rx_us_ = in.now_us;
  }
  std::uint64_t elapsed = in.now_us > last_step_us_ ? in.now_us - last_step_us_ : 0;
  if (elapsed > cfg_.max_dt_us) elapsed = cfg_.max_dt_us;
  last_step_us_ = in.now_us > last_step_us_ ? in.now_us : last_step_us_;
  const double dt = elapsed * 1e-6;

  // Switch to the next plan once its start time has come.
  if (has_next_ && in.now_us >= next_.plan.start_time_us && mode_ != ExecutorMode::kQuickStop) {
    active_ = next_;
    has_active_ = true;
    has_next_ = false;
  }
  if (any_accepted_ && !plan_loss_reported_ &&
      in.now_us > last_plan_rx_us_ + cfg_.plan_timeout_us && mode_ != ExecutorMode::kQuickStop) {
    plan_loss_reported_ = true;
    ++counters_.plan_loss;
    fault_flags_ |= protocol::kFaultPlanLoss;
  }

  JointVector target = JointVector::Zero();
  out.reference = JointReference{};
  out.reference.q = in.q_measured;
  if (mode_ == ExecutorMode::kQuickStop) {
    // target zero, ramped at max deceleration below
  } else if (has_active_ && in.now_us < active_.plan.endTimeUs()) {
    mode_ = ExecutorMode::kTracking;
    out.reference = active_.sample(in.now_us);
    target = out.reference.qd + out.reference.qdd * dt;  // the paper's law
  } else if (has_active_) {
    if (mode_ == ExecutorMode::kTracking) ++counters_.plans_completed;
    mode_ = ExecutorMode::kHolding;
    out.reference = active_.sample(in.now_us);
    out.reference.qd.setZero();
  } else {
    mode_ = ExecutorMode::kNoPlan;
  }

  // Limits: braking distance to the position limits, velocity, then acceleration.
  bool limited = false;
  for (int j = 0; j < kNumJoints; ++j) {
    double v = std::isfinite(target[j]) ? target[j] : 0.0;
    const double q = in.q_measured[j];
    if (std::isfinite(q)) {
      const double up = std::sqrt(2.0 * l.qdd_max[j] * std::fmax(l.q_max[j] - q, 0.0));
      const double down = -std::sqrt(2.0 * l.qdd_max[j] * std::fmax(q - l.q_min[j], 0.0));
      if (v > up || v < down) {
        v = std::fmin(std::fmax(v, down), up);
        ++counters_.position_limited;
        limited = true;
      }
    }
    if (std::fabs(v) > qd_max_[j]) {
      v = std::copysign(qd_max_[j], v);
      ++counters_.velocity_limited;
      limited = true;
    }
    const double dv_max = l.qdd_max[j] * dt;
    const double dv = v - last_command_[j];
    if (dv > dv_max + 1e-12 || dv < -dv_max - 1e-12) {
      v = last_command_[j] + std::copysign(dv_max, dv);
      if (mode_ == ExecutorMode::kTracking) ++counters_.accel_limited;
      if (mode_ == ExecutorMode::kTracking) limited = true;
    }
    out.qd_command[j] = v;
  }
  if (limited && mode_ == ExecutorMode::kTracking) fault_flags_ |= protocol::kFaultLimited;
  last_command_ = out.qd_command;
  out.mode = mode_;
  out.quick_stop = mode_ == ExecutorMode::kQuickStop;
  out.limited = limited;
}

}  // namespace hri::firmware
