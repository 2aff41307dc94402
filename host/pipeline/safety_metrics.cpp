#include "pipeline/safety_metrics.hpp"

#include <algorithm>

namespace hri::pipeline {

SafetyMetrics::Sample SafetyMetrics::sample(double t, const robot::JointVector& q,
                                            const robot::JointVector& qd,
                                            const robot::JointVector* qdd) {
  Sample s;
  ++f_.samples;
  const auto& lim = kin_.limits();
  const bool limit_violation =
      (q.array() < lim.lower.array() - 1e-6).any() ||
      (q.array() > lim.upper.array() + 1e-6).any() ||
      (qd.cwiseAbs().array() > lim.velocity.array() + 1e-6).any() ||
      (qdd != nullptr && (qdd->cwiseAbs().array() > lim.acceleration.array() + 1e-6).any()) ||
      !q.allFinite() || !qd.allFinite();
  f_.limit_violations += limit_violation;
  if (truth_ == nullptr || !truth_->position(t, s.hand)) return s;
  s.hand_present = true;
  ++f_.samples_with_hand;
  kin_.computeCapsules(q, caps_);
  const robot::Clearance cl =
      robot::robotClearance(caps_, robot::HandShape::sphere(s.hand, radius_));
  // A failed computation counts as distance 0 (status != ok leaves it at 0): never optimistic.
  s.clearance = cl.distance;
  f_.min_clearance_m = std::min(f_.min_clearance_m, s.clearance);
  if (cl.inContact()) {
    if (qd.cwiseAbs().maxCoeff() > 1e-3) {
      ++f_.collisions_while_moving;
    } else {
      ++f_.contacts_at_rest;
    }
  }
  return s;
}

}  // namespace hri::pipeline
