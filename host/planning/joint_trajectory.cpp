#include "planning/joint_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace hri::planning {

std::uint32_t planStepUs(double dt_s) {
  return static_cast<std::uint32_t>(std::llround(dt_s * 1e6));
}

JointState stateAt(const PlanTrajectory& p, double t, JointVector* acceleration) {
  JointState s;
  const int steps = std::min<int>(p.plan.steps, kMaxHorizon);
  if (steps <= 0 || p.plan.dt_us == 0) {
    s.q = p.q_k[0];
    s.qd = p.qd_k[0];
    if (acceleration) acceleration->setZero();
    return s;
  }
  const double dt = stepSeconds(p);
  t = std::clamp(t, 0.0, steps * dt);
  const int k = std::min(static_cast<int>(t / dt), steps - 1);
  const double tau = t - k * dt;
  s.q = p.q_k[k] + tau * p.qd_k[k] + 0.5 * tau * tau * p.plan.u[k];
  s.qd = p.qd_k[k] + tau * p.plan.u[k];
  if (acceleration) *acceleration = p.plan.u[k];
  return s;
}

bool endsAtRest(const PlanTrajectory& p, double tolerance) {
  return p.qd_k[std::min<int>(p.plan.steps, kMaxHorizon)].lpNorm<Eigen::Infinity>() <= tolerance;
}

PlanTrajectory shiftedByOneStep(const PlanTrajectory& plan) {
  PlanTrajectory out = plan;
  const int steps = plan.plan.steps;
  if (steps <= 0) return out;
  for (int k = 0; k + 1 < steps; ++k) out.plan.u[k] = plan.plan.u[k + 1];
  out.plan.u[steps - 1].setZero();
  out.plan.q0 = plan.q_k[1];
  out.plan.qd0 = plan.qd_k[1];
  out.rebuild();
  return out;
}

PlanTrajectory brakingTrajectory(const JointState& start, const JointVector& max_deceleration,
                                 double dt, int steps) {
  PlanTrajectory t;
  t.plan.steps = static_cast<std::uint8_t>(std::clamp(steps, 0, kMaxHorizon));
  t.plan.dt_us = planStepUs(dt);
  t.plan.q0 = start.q;
  t.plan.qd0 = start.qd;
  JointVector v = start.qd;
  for (int k = 0; k < t.plan.steps; ++k) {
    for (int j = 0; j < kJoints; ++j) {
      // Decelerate at most max_deceleration, and exactly to zero within this step if possible.
      const double a = std::clamp(-v[j] / dt, -max_deceleration[j], max_deceleration[j]);
      t.plan.u[k][j] = a;
      v[j] += a * dt;
    }
  }
  t.rebuild();
  return t;
}

}  // namespace hri::planning
