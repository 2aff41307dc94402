#include "link/run_metrics.hpp"

#include <algorithm>

namespace hri::link {

void RunMetrics::sample(double t, const robot::JointVector& q, const robot::JointVector& qd,
                        bool after_plan_end) {
  if (after_plan_end) {
    ++d_.samples_after_plan_end;
    d_.max_speed_after_plan_end = std::max(d_.max_speed_after_plan_end, qd.cwiseAbs().maxCoeff());
  }
  safety_.sample(t, q, qd);  // the drives report no acceleration
}

RunMetricsData RunMetrics::data() const {
  RunMetricsData d = d_;
  const pipeline::SafetyFigures& f = safety_.figures();
  d.min_clearance_m = f.min_clearance_m;
  d.collisions_while_moving = f.collisions_while_moving;
  d.contacts_at_rest = f.contacts_at_rest;
  d.limit_violations = f.limit_violations;
  d.samples = f.samples;
  d.samples_with_hand = f.samples_with_hand;
  return d;
}

}  // namespace hri::link
