#pragma once
// JointVelocityExecutor: plays MPC plans on the arm (paper, "Low-Level Control").
// Portable core: init(config) once, then submitPlan()/process() with time passed in. No heap, no
// clock reads, no exceptions; the plan buffer is two fixed PlanTrajectory slots (active, next).
//
// Per control step:  q̇_c = q̇_des(t) + q̈_des(t)·δt   (δt: the real elapsed time since the
// previous step), then position-limit braking, velocity and acceleration limiting.
// Passive safety: no new plans -> the last plan is played to its end (it ends at rest), then zero
// is held; no valid plan -> ramp to zero at the maximum deceleration; drive fault or heartbeat
// loss -> quick stop (latched until resetFaults()).
#include <cstdint>

#include <hri/common/joint_limits.hpp>
#include <hri/common/joint_plan.hpp>

namespace hri::firmware {

struct ExecutorConfig {
  JointLimits limits = JointLimits::frankaPanda();
  double velocity_scale = 1.0;             // fraction of qd_max the executor allows
  double continuity_q_tol = 2e-3;          // rad: plan start vs the reference it replaces
  double continuity_qd_tol = 2e-2;         // rad/s
  double start_q_tol = 2e-2;               // rad: first plan vs the measured state
  double start_qd_tol = 5e-2;              // rad/s
  double rest_tol = 2e-3;                  // rad/s: |q̇_N| allowed for "ends at rest"
  double accel_tol = 5e-3;                 // rad/s^2 over qdd_max (fixed-point rounding)
  std::uint32_t plan_timeout_us = 300000;  // no plan for this long: a plan-loss event
  std::uint32_t max_dt_us = 20000;         // δt is clamped to this (a stalled loop must not jump)
};

enum class ExecutorMode : std::uint8_t { kNoPlan = 0, kTracking = 1, kHolding = 2, kQuickStop = 3 };
const char* toString(ExecutorMode m);

enum class PlanVerdict : std::uint8_t {
  kAccepted,
  kBadShape,   // 0 or > 20 steps, dt = 0
  kNotFinite,  // NaN / inf
  kStaleId,    // id not greater than the last accepted
  kExpired,    // ends before now
  kPositionLimit,
  kVelocityLimit,
  kAccelerationLimit,
  kNotEndingAtRest,
  kDiscontinuous,  // start state does not continue the current reference / measured state
  kQuickStopLatched,
  kDrivesNotReady,  // (ExecutorNode) drives not all in Operation Enabled with fresh feedback
  kCount
};
const char* toString(PlanVerdict v);

enum class QuickStopCause : std::uint8_t { kDriveFault, kHeartbeatLoss, kExternal };

struct ExecutorInput {
  std::uint64_t now_us = 0;
  JointVector q_measured = JointVector::Zero();
  JointVector qd_measured = JointVector::Zero();
};

struct ExecutorOutput {
  JointVector qd_command = JointVector::Zero();
  JointReference reference;  // what the plan asks for now (zero velocity when holding)
  ExecutorMode mode = ExecutorMode::kNoPlan;
  bool quick_stop = false;
  bool limited = false;  // a limit changed the command this step
};

struct ExecutorCounters {
  std::uint32_t steps = 0;
  std::uint32_t accepted = 0;
  std::uint32_t rejected[static_cast<int>(PlanVerdict::kCount)] = {};
  std::uint32_t plan_loss = 0;  // plan_timeout_us passed without a new plan (per episode)
  std::uint32_t drive_faults = 0;
  std::uint32_t heartbeat_losses = 0;
  std::uint32_t velocity_limited = 0;
  std::uint32_t accel_limited = 0;
  std::uint32_t position_limited = 0;
  std::uint32_t plans_completed = 0;  // played to their end
};

class JointVelocityExecutor {
 public:
  // Returns false (and keeps the defaults) when the configuration is unusable.
  bool init(const ExecutorConfig& config);
  PlanVerdict submitPlan(const JointPlan& plan, std::uint64_t now_us, const JointVector& q_measured,
                         const JointVector& qd_measured);
  void process(const ExecutorInput& in, ExecutorOutput& out);
  void quickStop(QuickStopCause cause);
  // Counts a plan refused before validation (e.g. by the node: drives not ready).
  void noteRejected(PlanVerdict v);
  // Leaves quick stop (only at rest command); the executor then ramps / holds until a new plan.
  void resetFaults();

  ExecutorMode mode() const { return mode_; }
  const ExecutorCounters& counters() const { return counters_; }
  std::uint32_t lastAcceptedId() const { return last_id_; }
  bool hasPlan() const { return has_active_; }
  const PlanTrajectory& activePlan() const { return active_; }
  std::uint8_t faultFlags() const { return fault_flags_; }
  // Keeps the latched faults (drive, heartbeat, plan loss until the next accepted plan).
  void clearTransientFaultFlags();

 private:
  PlanVerdict validate(const PlanTrajectory& t, std::uint64_t now_us, const JointVector& q_meas,
                       const JointVector& qd_meas) const;
  // Reference at time t from the plans held (next plan once its start time has come).
  bool referenceAt(std::uint64_t t_us, JointReference& ref) const;

  ExecutorConfig cfg_{};
  JointVector qd_max_ = JointVector::Zero();
  PlanTrajectory active_{};
  PlanTrajectory next_{};
  bool has_active_ = false;
  bool has_next_ = false;
  bool any_accepted_ = false;
  std::uint32_t last_id_ = 0;
  std::uint64_t last_plan_rx_us_ = 0;
  bool plan_loss_reported_ = false;
  bool started_ = false;
  std::uint64_t last_step_us_ = 0;
  JointVector last_command_ = JointVector::Zero();
  ExecutorMode mode_ = ExecutorMode::kNoPlan;
  std::uint8_t fault_flags_ = 0;
  ExecutorCounters counters_{};
};

}  // namespace hri::firmware
