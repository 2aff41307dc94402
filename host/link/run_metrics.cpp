#include "link/run_metrics.hpp"

#include <algorithm>

namespace hri::link {

void RunMetrics::sample(double t, const robot::JointVector& q, const robot::JointVector& qd,
                        bool after_plan_end) {
  ++d_.samples;
  const double speed = qd.cwiseAbs().maxCoeff();
  if (after_plan_end) {
    ++d_.samples_after_plan_end;
    d_.max_speed_after_plan_end = std::max(d_.max_speed_after_plan_end, speed);
  }
  Eigen::Vector3d hand;
  if (!hand_.position(t, hand)) return;
  ++d_.samples_with_hand;
  kin_.computeCapsules(q, caps_);
  const robot::Clearance cl = robot::robotClearance(caps_, robot::HandShape::sphere(hand, radius_));
  if (!cl.ok()) return;
  d_.min_clearance_m = std::min(d_.min_clearance_m, cl.distance);
  if (cl.inContact()) {
    if (speed > 1e-3) {
      ++d_.collisions_while_moving;
    } else {
      ++d_.contacts_at_rest;
    }
  }
}

}  // namespace hri::link
