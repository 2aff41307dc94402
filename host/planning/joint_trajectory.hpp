#pragma once
// The plan the MPC produces: start state (q0, q̇0), step Δt and piecewise-constant accelerations
// u_0 … u_{N-1}. Positions and velocities follow exactly from the double integrator, so a plan is
// fully described by its start state and U (what goes on the wire), and it can be sampled at any t.
#include <array>

#include "robot/robot_types.hpp"

namespace hri::planning {

inline constexpr int kJoints = robot::kMaxJoints;
inline constexpr int kMaxHorizon = 20;
using JointVector = robot::JointVector;

struct JointState {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
};

struct JointTrajectory {
  int steps = 0;
  double dt = 0.1;
  std::array<JointVector, kMaxHorizon> u{};
  std::array<JointVector, kMaxHorizon + 1> q{};  // q[0] is the start state
  std::array<JointVector, kMaxHorizon + 1> qd{};

  // Recomputes q[1..N], qd[1..N] from q[0], qd[0] and u.
  void rollout();
  // State at time t ∈ [0, steps·dt] after the start (clamped; at rest after the end if it ends at
  // rest), and the acceleration in force at t.
  JointState sample(double t, JointVector* acceleration = nullptr) const;
  double duration() const { return steps * dt; }
  // The same plan started one step later: u shifted, a zero acceleration appended. A plan that
  // ends at rest still does (it is the paper's fallback when a QP fails).
  JointTrajectory shifted() const;
  bool endsAtRest(double tolerance = 1e-9) const;
};

// A plan that brakes from (q0, q̇0) to rest as fast as `max_deceleration` allows, per joint, and
// stays there: the stop of last resort when no valid plan exists.
JointTrajectory brakingTrajectory(const JointState& start, const JointVector& max_deceleration,
                                  double dt, int steps);

}  // namespace hri::planning
