#pragma once
// RunMetrics: the figures of `hri run`, from the arm's MEASURED joint state (drive TPDOs): the
// safety figures every arm port has (pipeline::SafetyMetrics: clearance against the hand's truth,
// collisions while moving, contacts at rest, limit violations), whether the arm came to rest after
// the last plan ended, and how far the measured arm lags the acknowledged plan.
#include <cstdint>
#include <limits>

#include "hands/hand_scenario.hpp"
#include "pipeline/safety_metrics.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri::link {

struct RunMetricsData {
  double min_clearance_m = std::numeric_limits<double>::infinity();
  int collisions_while_moving = 0;  // samples in contact while some joint moves > 1e-3 rad/s
  int contacts_at_rest = 0;
  int limit_violations = 0;  // measured q, q̇ outside the arm's limits
  int samples = 0, samples_with_hand = 0;
  double max_speed_after_plan_end = 0;  // rad/s, measured, once the last plan has ended
  int samples_after_plan_end = 0;
  double max_tracking_error_rad = 0;  // max |q_measured - q of the acknowledged plan|, per joint
};

class RunMetrics {
 public:
  // `truth` may be null (no clearance figures); it and `kin` must outlive the metrics.
  RunMetrics(const robot::RobotKinematics& kin, const hands::HandScenario* truth,
             double hand_radius)
      : safety_(kin, truth, hand_radius) {}
  // One sample: scenario time t, measured q, qd. after_plan_end: the host stopped and the last
  // acknowledged plan has ended (plus the drives' settling time).
  void sample(double t, const robot::JointVector& q, const robot::JointVector& qd,
              bool after_plan_end);
  void trackingError(double e) {
    if (e > d_.max_tracking_error_rad) d_.max_tracking_error_rad = e;
  }
  RunMetricsData data() const;

 private:
  pipeline::SafetyMetrics safety_;
  RunMetricsData d_;
};

}  // namespace hri::link
