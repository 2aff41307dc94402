#pragma once
// The plan: what the MPC sends and the executor plays. Fully determined by its start state
// (q0, qd0), the step length dt and the piecewise-constant accelerations u_0..u_{N-1}: positions
// and velocities follow exactly from the double integrator, so no spline is needed.
#include <array>
#include <cstdint>

#include <hri/common/joint_types.hpp>

namespace hri {

inline constexpr int kMaxPlanSteps = 20;

struct JointPlan {
  std::uint32_t id = 0;             // strictly increasing per host
  std::uint64_t start_time_us = 0;  // executor time base
  std::uint32_t dt_us = 0;          // step length
  std::uint8_t steps = 0;           // N, 1..kMaxPlanSteps
  JointVector q0 = JointVector::Zero();
  JointVector qd0 = JointVector::Zero();
  std::array<JointVector, kMaxPlanSteps> u = zeroSteps();  // rad/s^2 per step

  static std::array<JointVector, kMaxPlanSteps> zeroSteps() {
    std::array<JointVector, kMaxPlanSteps> a;
    for (auto& v : a) v.setZero();
    return a;
  }
  std::uint64_t durationUs() const { return std::uint64_t{dt_us} * steps; }
  std::uint64_t endTimeUs() const { return start_time_us + durationUs(); }
};

// Desired state at one instant.
struct JointReference {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  JointVector qdd = JointVector::Zero();
};

// A plan with its step-boundary states rebuilt once (q_k, qd_k for k = 0..N), so that sampling
// is O(1). Rebuild after changing the plan.
struct PlanTrajectory {
  JointPlan plan;
  std::array<JointVector, kMaxPlanSteps + 1> q_k;
  std::array<JointVector, kMaxPlanSteps + 1> qd_k;

  void rebuild();
  // Exact state at t_us. Before the start: the start state held (qdd = u_0). After the end: the
  // end state with qdd = 0 (the executor then commands rest).
  JointReference sample(std::uint64_t t_us) const;
  const JointVector& endVelocity() const { return qd_k[plan.steps]; }
  const JointVector& endPosition() const { return q_k[plan.steps]; }
};

}  // namespace hri
