#pragma once
// Forward kinematics, collision vertices r^i(q) and their position Jacobians for a serial arm of
// n <= kMaxJoints joints. After init() every query is fixed-size and allocation-free, so the MPC
// can call it inside its real-time cycle.
#include <string>

#include "robot/robot_description.hpp"
#include "robot/robot_types.hpp"

namespace hri::robot {

class RobotKinematics {
 public:
  // Copies the description into fixed-size storage. Returns false (and a message naming what was
  // wrong, if `error` is given) for an invalid description; the object is then left empty.
  bool init(const RobotDescription& description, std::string* error = nullptr);

  int jointCount() const { return joint_count_; }
  int vertexCount() const { return vertex_count_; }
  int capsuleCount() const { return capsule_count_; }
  const CollisionVertex& vertex(int i) const { return vertices_[i]; }
  const LinkCapsule& capsule(int i) const { return capsules_[i]; }
  const JointLimitVectors& limits() const { return limits_; }
  const Frame& tool() const { return tool_; }

  // World frames of links 0..n.
  void linkFrames(const JointVector& q, LinkFrames& out) const;

  // Tool (end-effector) frame, its position and its 3 x 7 position Jacobian.
  Frame endEffectorFrame(const JointVector& q) const;
  Eigen::Vector3d endEffector(const JointVector& q) const;
  void endEffectorJacobian(const JointVector& q, PositionJacobian& out) const;

  // Collision vertices r^i(q) (with radii) and d r^i / d q, in the order of vertex(i).
  void computeVertices(const JointVector& q, VertexSet& out) const;
  void computeVertexJacobians(const JointVector& q, VertexJacobians& out) const;
  // Both from one forward-kinematics pass (what the MPC linearisation needs).
  void computeVerticesAndJacobians(const JointVector& q, VertexSet& vertices,
                                   VertexJacobians& jacobians) const;

  // All collision capsules (base ones too) in the world frame, for true clearance (libccd).
  void computeCapsules(const JointVector& q, CapsuleSet& out) const;

  // Position Jacobian of a world point rigidly attached to `link`, given that link's frames.
  void pointJacobian(const LinkFrames& frames, int link, const Eigen::Vector3d& world_point,
                     PositionJacobian& out) const;

  // True when every used entry of q is finite and within [lower, upper] (+ tolerance).
  bool withinPositionLimits(const JointVector& q, double tolerance = 0.0) const;
  // True when the first n entries are finite.
  bool isFinite(const JointVector& q) const;

 private:
  struct JointData {
    JointType type = JointType::kRevolute;
    Frame origin;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    bool about_z = true;  // revolute about exactly +z: the fast path
  };

  int joint_count_ = 0;
  int vertex_count_ = 0;
  int capsule_count_ = 0;
  std::array<JointData, kMaxJoints> joints_{};
  std::array<CollisionVertex, kMaxVertices> vertices_{};
  std::array<LinkCapsule, kMaxCapsules> capsules_{};
  JointLimitVectors limits_;
  Frame tool_;
};

}  // namespace hri::robot
