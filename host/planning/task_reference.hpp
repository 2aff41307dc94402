#pragma once
// TaskReference: the pick-and-place task the MPC tracks. Moves between configured joint-space poses
// along minimum-jerk (quintic) segments at a nominal speed; a segment starts when the robot has
// reached the previous pose and dwelt there (the gripper's time). The reference is the same for
// every behaviour (docs/behaviours.md): only v_max and d_max change how the robot follows it.
#include <vector>

#include "planning/joint_trajectory.hpp"

namespace hri::planning {

struct TaskConfig {
  std::vector<JointVector> poses;      // visited in order, cyclically; at least 2
  double nominal_joint_speed = 0.8;    // rad/s: peak joint speed of a segment's reference
  double dwell_s = 0.3;                // at each pose once reached
  double arrive_tolerance_rad = 0.02;  // ‖q − pose‖∞ to count as arrived
  double arrive_speed_rad_s = 0.05;    // and ‖q̇‖∞ below this
};

struct ReferenceSample {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  JointVector qdd = JointVector::Zero();
};

class TaskReference {
 public:
  void init(const TaskConfig& config, double t0, const JointVector& q_start);
  // Advances the task with the robot's state at time t (arrival, dwell, next segment).
  void update(double t, const JointState& robot);
  ReferenceSample evaluate(double t) const;
  int movesCompleted() const { return moves_completed_; }
  // Mean duration of completed moves, from segment start to arrival (s); 0 if none.
  double meanMoveTime() const { return moves_completed_ ? move_time_sum_ / moves_completed_ : 0.0; }
  const JointVector& goal() const { return goal_; }
  double segmentDuration() const { return duration_; }

 private:
  void startSegment(double t, const JointVector& from);
  TaskConfig c_;
  JointVector from_ = JointVector::Zero(), goal_ = JointVector::Zero();
  double t_start_ = 0.0, duration_ = 1.0;
  int next_pose_ = 0;
  bool dwelling_ = false;
  double dwell_until_ = 0.0;
  int moves_completed_ = 0;
  double move_time_sum_ = 0.0;
};

}  // namespace hri::planning
