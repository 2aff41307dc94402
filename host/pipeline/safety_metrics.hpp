#pragma once
// SafetyMetrics: the safety figures of a run, the same for every arm port (the simulator's ideal
// arm, the drives' measured state over CAN): robot-hand clearance (capsules vs the true hand
// sphere, libccd), samples in contact while some joint moves (collisions while moving) or with the
// arm still (contacts at rest), and samples outside the arm's joint limits.
#include <limits>

#include "hands/hand_scenario.hpp"
#include "human/human_motion.hpp"
#include "robot/capsule_clearance.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri::pipeline {

// Per body part of the true arm (human/): clearance and contacts, the same rules as the hand's.
struct PartFigures {
  double min_clearance_m = std::numeric_limits<double>::infinity();
  int collisions_while_moving = 0;
  int contacts_at_rest = 0;
};

struct SafetyFigures {
  double min_clearance_m = std::numeric_limits<double>::infinity();  // +inf without hand
  int collisions_while_moving = 0;  // samples in contact while some joint moves > 1e-3 rad/s
  int contacts_at_rest = 0;
  int limit_violations = 0;  // samples with q, q̇ (or q̈ when known) outside the limits, or NaN
  // ... of them, samples in which a person pushed the arm while its plan was at rest (a physics
  // plant only, see OwnMotion); not in limit_violations.
  int limit_violations_pushed = 0;
  int samples = 0, samples_with_hand = 0;
  // Against the true arm, when one is set (SafetyMetrics::setArm): index = human::ArmPart.
  bool has_arm = false;
  std::array<PartFigures, human::kArmParts> part{};
  int samples_with_arm = 0, arm_samples_out_of_reach = 0;  // hand beyond the pose model's reach
};

// What a physics plant knows about the robot's own motion (the ideal arm's motion is its plan):
// moving = the plan moves; pushed = the plan is at rest and the person touched the arm recently.
// With it, "moving" for contacts is the plan's motion, and limit violations while pushed are
// counted apart.
struct OwnMotion {
  bool moving = false;
  bool pushed = false;
};

class SafetyMetrics {
 public:
  // `truth` may be null (a live camera: no clearance figures); both must outlive the metrics.
  SafetyMetrics(const robot::RobotKinematics& kin, const hands::HandScenario* truth,
                double hand_radius_m)
      : kin_(kin), truth_(truth), radius_(hand_radius_m) {}
  struct Sample {
    bool hand_present = false;
    Eigen::Vector3d hand = Eigen::Vector3d::Zero();
    double clearance = std::numeric_limits<double>::quiet_NaN();  // NaN without hand
  };
  // The arm at run time t; qdd: the acceleration in force, if the port knows it.
  Sample sample(double t, const robot::JointVector& q, const robot::JointVector& qd,
                const robot::JointVector* qdd = nullptr, const OwnMotion* own = nullptr);
  const SafetyFigures& figures() const { return f_; }
  // The whole arm to measure against as well (must outlive the metrics; null: hand only).
  void setArm(const human::HumanMotion* arm) {
    arm_ = arm;
    f_.has_arm = arm != nullptr;
  }

 private:
  const robot::RobotKinematics& kin_;
  const hands::HandScenario* truth_;
  double radius_;
  robot::CapsuleSet caps_;
  SafetyFigures f_;
  const human::HumanMotion* arm_ = nullptr;
  human::HumanPose pose_;
  human::BodyGeometry geometry_;
  void sampleArm(double t, bool moving);
};

}  // namespace hri::pipeline
