#pragma once
// RunMetrics: the safety figures of `hri run`, from the arm's MEASURED joint state (drive TPDOs)
// and the true simulated hand: robot-hand clearance (capsules vs the hand sphere, libccd),
// collisions while moving, and whether the arm came to rest after the last plan ended.
#include <cstdint>
#include <limits>

#include "robot/capsule_clearance.hpp"
#include "robot/robot_kinematics.hpp"
#include "sim/hand_scenario.hpp"

namespace hri::link {

struct RunMetricsData {
  double min_clearance_m = std::numeric_limits<double>::infinity();
  int collisions_while_moving = 0;  // samples in contact while some joint moves > 1e-3 rad/s
  int contacts_at_rest = 0;
  int samples = 0, samples_with_hand = 0;
  double max_speed_after_plan_end = 0;  // rad/s, measured, once the last plan has ended
  int samples_after_plan_end = 0;
  double max_tracking_error_rad = 0;  // max |q_measured - q of the acknowledged plan|, per joint
};

class RunMetrics {
 public:
  RunMetrics(const robot::RobotKinematics& kin, const sim::HandScenario& hand, double hand_radius)
      : kin_(kin), hand_(hand), radius_(hand_radius) {}
  // One sample: scenario time t, measured q, qd. after_plan_end: the host stopped and the last
  // acknowledged plan has ended (plus the drives' settling time).
  void sample(double t, const robot::JointVector& q, const robot::JointVector& qd,
              bool after_plan_end);
  void trackingError(double e) {
    if (e > d_.max_tracking_error_rad) d_.max_tracking_error_rad = e;
  }
  const RunMetricsData& data() const { return d_; }

 private:
  const robot::RobotKinematics& kin_;
  const sim::HandScenario& hand_;
  double radius_;
  robot::CapsuleSet caps_;
  RunMetricsData d_;
};

}  // namespace hri::link
