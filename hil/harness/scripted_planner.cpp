#include "hil/harness/scripted_planner.hpp"

#include <algorithm>
#include <cmath>

namespace hri::harness {

ScriptedPlanner::ScriptedPlanner(ScriptedPlannerConfig config) : cfg_(std::move(config)) {
  if (cfg_.waypoints.empty()) cfg_.waypoints.push_back(JointVector::Zero());
  cfg_.steps = std::clamp(cfg_.steps, 1, kMaxPlanSteps);
  cfg_.brake_steps = std::clamp(cfg_.brake_steps, 1, cfg_.steps);
}

JointReference ScriptedPlanner::nominal(std::uint64_t t_us) const {
  JointReference r;
  const std::size_t n = cfg_.waypoints.size();
  const double period = cfg_.move_s + cfg_.dwell_s;
  const double t = t_us > cfg_.t0_us ? (t_us - cfg_.t0_us) * 1e-6 : 0.0;
  const auto seg = static_cast<std::size_t>(std::floor(t / period));
  const double tau = t - seg * period;
  const JointVector& a = cfg_.waypoints[seg % n];
  const JointVector& b = cfg_.waypoints[(seg + 1) % n];
  if (tau >= cfg_.move_s || n == 1) {
    r.q = n == 1 ? a : b;
    return r;
  }
  const double T = cfg_.move_s, s = tau / T;
  const double p = 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
  const double dp = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T;
  const double ddp = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  r.q = a + (b - a) * p;
  r.qd = (b - a) * dp;
  r.qdd = (b - a) * ddp;
  return r;
}

bool ScriptedPlanner::nextPlan(const PlanRequest& req, JointPlan& out) {
  if (req.now_us > cfg_.t0_us + static_cast<std::uint64_t>(cfg_.stop_after_s * 1e6)) return false;
  JointPlan p;
  p.id = next_id_;
  p.start_time_us = req.start_us;
  p.dt_us = cfg_.dt_us;
  p.steps = static_cast<std::uint8_t>(cfg_.steps);
  if (req.base != nullptr) {
    const JointReference s = req.base->sample(req.start_us);
    p.q0 = s.q;
    p.qd0 = req.start_us >= req.base->plan.endTimeUs() ? JointVector::Zero() : s.qd;
  } else {
    p.q0 = nominal(req.start_us).q;  // first plan: from the pose the arm rests in
    p.qd0.setZero();
  }
  const double dt = cfg_.dt_us * 1e-6;
  const JointVector amax = cfg_.limits.qdd_max * 0.9;
  JointVector v = p.qd0;
  const int follow = cfg_.steps - cfg_.brake_steps;
  for (int k = 0; k < follow; ++k) {
    const JointReference n = nominal(req.start_us + static_cast<std::uint64_t>(k + 1) * cfg_.dt_us);
    p.u[k] = ((n.qd - v) / dt).cwiseMax(-amax).cwiseMin(amax);
    v += p.u[k] * dt;
  }
  const JointVector brake = -v / (cfg_.brake_steps * dt);
  for (int k = follow; k < cfg_.steps; ++k) p.u[k] = brake;
  ++next_id_;
  out = p;
  return true;
}

}  // namespace hri::harness
