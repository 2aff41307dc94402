#pragma once
// ScriptedPlanner: a stand-in for the MPC. The nominal motion is a loop of minimum-jerk moves
// between waypoints (each starts and ends at rest). Each plan (N steps of Δt) continues the base
// plan's state at its start time, follows the nominal velocity at the step boundaries for the
// first N - brake_steps steps and then brakes linearly to rest: every plan is a way to stop.
#include <vector>

#include <hri/common/joint_limits.hpp>

#include <hri/transport/plan_source.hpp>

namespace hri::harness {

using transport::PlanRequest;
using transport::PlanSource;

struct ScriptedPlannerConfig {
  std::vector<JointVector> waypoints;  // visited in a loop, starting at waypoints[0]
  double move_s = 2.0;                 // duration of one min-jerk move
  double dwell_s = 0.3;                // rest at each waypoint
  int steps = 10;
  std::uint32_t dt_us = 100000;
  int brake_steps = 3;
  std::uint64_t t0_us = 0;    // nominal motion starts here
  double stop_after_s = 1e9;  // stop producing plans after this (plan loss on purpose)
  JointLimits limits = JointLimits::frankaPanda();
};

class ScriptedPlanner : public PlanSource {
 public:
  explicit ScriptedPlanner(ScriptedPlannerConfig config);
  bool nextPlan(const PlanRequest& request, JointPlan& out) override;
  // The nominal motion (what tracking is measured against).
  JointReference nominal(std::uint64_t t_us) const;
  std::uint32_t plansMade() const { return next_id_ - 1; }

 private:
  ScriptedPlannerConfig cfg_;
  std::uint32_t next_id_ = 1;
};

}  // namespace hri::harness
