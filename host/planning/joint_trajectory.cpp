#include "planning/joint_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace hri::planning {

void JointTrajectory::rollout() {
  for (int k = 0; k < steps; ++k) {
    q[k + 1] = q[k] + dt * qd[k] + 0.5 * dt * dt * u[k];
    qd[k + 1] = qd[k] + dt * u[k];
  }
}

JointState JointTrajectory::sample(double t, JointVector* acceleration) const {
  JointState s;
  if (steps <= 0) {
    s.q = q[0];
    s.qd = qd[0];
    if (acceleration) acceleration->setZero();
    return s;
  }
  t = std::clamp(t, 0.0, duration());
  int k = std::min(static_cast<int>(t / dt), steps - 1);
  const double tau = t - k * dt;
  s.q = q[k] + tau * qd[k] + 0.5 * tau * tau * u[k];
  s.qd = qd[k] + tau * u[k];
  if (acceleration) *acceleration = u[k];
  return s;
}

JointTrajectory JointTrajectory::shifted() const {
  JointTrajectory out = *this;
  if (steps <= 0) return out;
  for (int k = 0; k + 1 < steps; ++k) out.u[k] = u[k + 1];
  out.u[steps - 1].setZero();
  out.q[0] = q[1];
  out.qd[0] = qd[1];
  out.rollout();
  return out;
}

bool JointTrajectory::endsAtRest(double tolerance) const {
  return qd[steps].lpNorm<Eigen::Infinity>() <= tolerance;
}

JointTrajectory brakingTrajectory(const JointState& start, const JointVector& max_deceleration,
                                  double dt, int steps) {
  JointTrajectory t;
  t.steps = steps;
  t.dt = dt;
  t.q[0] = start.q;
  t.qd[0] = start.qd;
  JointVector v = start.qd;
  for (int k = 0; k < steps; ++k) {
    for (int j = 0; j < kJoints; ++j) {
      // Decelerate at most max_deceleration, and exactly to zero within this step if possible.
      const double a = std::clamp(-v[j] / dt, -max_deceleration[j], max_deceleration[j]);
      t.u[k][j] = a;
      v[j] += a * dt;
    }
  }
  t.rollout();
  return t;
}

}  // namespace hri::planning
