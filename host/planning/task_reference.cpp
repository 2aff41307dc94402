#include "planning/task_reference.hpp"

#include <algorithm>
#include <cmath>

namespace hri::planning {

void TaskReference::init(const TaskConfig& config, double t0, const JointVector& q_start) {
  c_ = config;
  moves_completed_ = 0;
  move_time_sum_ = 0.0;
  dwelling_ = false;
  // Start toward the pose nearest after the start (index 0 if q_start is elsewhere).
  next_pose_ = 0;
  if (!c_.poses.empty() &&
      (q_start - c_.poses[0]).lpNorm<Eigen::Infinity>() < c_.arrive_tolerance_rad) {
    next_pose_ = 1 % static_cast<int>(c_.poses.size());
  }
  startSegment(t0, q_start);
}

void TaskReference::startSegment(double t, const JointVector& from) {
  from_ = from;
  goal_ = c_.poses.empty() ? from : c_.poses[next_pose_];
  t_start_ = t;
  // Quintic peak speed is 1.875·Δq/T: the slowest joint sets T at the nominal speed.
  const double dq = (goal_ - from_).lpNorm<Eigen::Infinity>();
  duration_ = std::max(0.5, 1.875 * dq / c_.nominal_joint_speed);
}

void TaskReference::update(double t, const JointState& robot) {
  if (c_.poses.size() < 2) return;
  if (dwelling_) {
    if (t >= dwell_until_) {
      dwelling_ = false;
      next_pose_ = (next_pose_ + 1) % static_cast<int>(c_.poses.size());
      startSegment(t, goal_);
    }
    return;
  }
  const bool arrived = (robot.q - goal_).lpNorm<Eigen::Infinity>() < c_.arrive_tolerance_rad &&
                       robot.qd.lpNorm<Eigen::Infinity>() < c_.arrive_speed_rad_s;
  if (arrived && t >= t_start_ + duration_) {
    ++moves_completed_;
    move_time_sum_ += t - t_start_;
    dwelling_ = true;
    dwell_until_ = t + c_.dwell_s;
  }
}

ReferenceSample TaskReference::evaluate(double t) const {
  ReferenceSample r;
  const double s = std::clamp((t - t_start_) / duration_, 0.0, 1.0);
  // Minimum jerk: p(s) = 10s³ − 15s⁴ + 6s⁵
  const double p = s * s * s * (10 - 15 * s + 6 * s * s);
  const double dp =
      (t - t_start_ < 0 || s >= 1.0) ? 0.0 : 30 * s * s * (1 - s) * (1 - s) / duration_;
  const double ddp = (t - t_start_ < 0 || s >= 1.0)
                         ? 0.0
                         : 60 * s * (1 - s) * (1 - 2 * s) / (duration_ * duration_);
  const JointVector delta = goal_ - from_;
  r.q = from_ + p * delta;
  r.qd = dp * delta;
  r.qdd = ddp * delta;
  return r;
}

}  // namespace hri::planning
