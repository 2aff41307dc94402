#pragma once
// What planning does with the plan type of common/ (hri::PlanTrajectory: start state (q0, q̇0),
// step Δt and piecewise-constant accelerations u_0 … u_{N-1}, with the step states rolled out by
// the same double integrator the executor uses). The MPC fills one, the fallbacks below derive
// new ones, and the very same object goes on the wire (its JointPlan) and to the simulated arm.
#include <cstdint>

#include <hri/common/joint_plan.hpp>

#include "robot/robot_types.hpp"

namespace hri::planning {

inline constexpr int kJoints = robot::kMaxJoints;
inline constexpr int kMaxHorizon = kMaxPlanSteps;
using JointVector = robot::JointVector;
static_assert(kJoints == kNumJoints, "planning and common/ agree on the number of joints");

struct JointState {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
};

// Δt in whole microseconds, as the plan carries it (0.1 s -> 100000).
std::uint32_t planStepUs(double dt_s);
// Δt of the plan, s.
inline double stepSeconds(const PlanTrajectory& plan) {
  return plan.plan.dt_us / 1e6;
}
// State t seconds after the plan's start, clamped to [0, duration] (at rest after its end if it
// ends at rest; no steps: the start state held), and the acceleration in force at t.
JointState stateAt(const PlanTrajectory& plan, double t, JointVector* acceleration = nullptr);
// |q̇_N|∞ <= tolerance.
bool endsAtRest(const PlanTrajectory& plan, double tolerance = 1e-9);
// The same plan started one step later: u shifted, a zero acceleration appended. A plan that
// ends at rest still does (it is the paper's fallback when a QP fails).
PlanTrajectory shiftedByOneStep(const PlanTrajectory& plan);
// A plan that brakes from (q0, q̇0) to rest as fast as `max_deceleration` allows, per joint, and
// stays there: the stop of last resort when no valid plan exists.
PlanTrajectory brakingTrajectory(const JointState& start, const JointVector& max_deceleration,
                                 double dt, int steps);

}  // namespace hri::planning
