#include <hri/common/joint_plan.hpp>

namespace hri {

void PlanTrajectory::rebuild() {
  // The host planner rolls out the same integrator with the same arithmetic (bit for bit).
  const double dt = plan.dt_us / 1e6;
  q_k[0] = plan.q0;
  qd_k[0] = plan.qd0;
  const int n = plan.steps > kMaxPlanSteps ? kMaxPlanSteps : plan.steps;
  for (int k = 0; k < n; ++k) {
    q_k[k + 1] = q_k[k] + dt * qd_k[k] + 0.5 * dt * dt * plan.u[k];
    qd_k[k + 1] = qd_k[k] + dt * plan.u[k];
  }
}

JointReference PlanTrajectory::sample(std::uint64_t t_us) const {
  JointReference r;
  if (plan.steps == 0 || plan.dt_us == 0) {
    r.q = plan.q0;
    return r;
  }
  if (t_us <= plan.start_time_us) {
    r.q = q_k[0];
    r.qd = qd_k[0];
    r.qdd = plan.u[0];
    return r;
  }
  const std::uint64_t rel = t_us - plan.start_time_us;
  const std::uint64_t k = rel / plan.dt_us;
  if (k >= plan.steps) {
    r.q = q_k[plan.steps];
    r.qd = qd_k[plan.steps];
    return r;
  }
  const double tau = static_cast<double>(rel - k * plan.dt_us) * 1e-6;
  const JointVector& u = plan.u[k];
  r.q = q_k[k] + qd_k[k] * tau + 0.5 * u * tau * tau;
  r.qd = qd_k[k] + u * tau;
  r.qdd = u;
  return r;
}

}  // namespace hri
