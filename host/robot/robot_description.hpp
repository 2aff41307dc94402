#pragma once
// The robot as loaded from a URDF file (or built in code): a serial chain of n <= 7 moving joints,
// their limits, the tool frame and the collision capsules. Set-up data: it may use the heap (names,
// vectors); RobotKinematics copies what it needs into fixed-size storage.
#include <string>
#include <vector>

#include "robot/robot_types.hpp"

namespace hri::robot {

enum class JointType { kRevolute, kPrismatic };

struct JointLimits {
  double lower = 0.0;         // rad or m (-inf for a continuous joint)
  double upper = 0.0;         // rad or m (+inf for a continuous joint)
  double velocity = 0.0;      // rad/s or m/s, > 0
  double acceleration = 0.0;  // rad/s^2 or m/s^2, > 0
  double jerk = 0.0;          // rad/s^3 or m/s^3, > 0
  double effort = 0.0;        // Nm or N (informative)
};

struct JointDescription {
  std::string name;
  JointType type = JointType::kRevolute;
  // Pose of the joint frame in the frame of the previous moving link (link i-1) at q_i = 0, fixed
  // joints in between already folded in. Link i's frame is this frame moved by q_i about/along
  // axis.
  Frame origin;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  JointLimits limits;
};

struct RobotDescription {
  std::string name;
  std::string base_link;                 // URDF link of frame 0
  std::string tip_link;                  // URDF link of the end effector (tool) frame
  std::vector<std::string> link_names;   // size n+1: URDF link that carries moving frame i
  std::vector<JointDescription> joints;  // size n, base to tip
  Frame tool;                            // tip frame in the frame of link n
  std::vector<LinkCapsule> capsules;     // in their link frames

  int jointCount() const { return static_cast<int>(joints.size()); }
};

// Checks sizes (n <= kMaxJoints, capsule/vertex capacity), finiteness, unit axes and limit order.
// Returns an empty string when valid, else a message naming the offending joint or capsule.
std::string validateDescription(const RobotDescription& description);

// Number of collision vertices the model yields: two per capsule on a moving link (one for a
// sphere); base capsules yield none (the planner cannot move them).
int countVertices(const RobotDescription& description);

}  // namespace hri::robot
