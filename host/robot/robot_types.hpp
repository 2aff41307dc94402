#pragma once
// Compile-time capacities and the fixed-size value types of the robot model. Everything the planner
// touches per cycle is one of these types: no heap, sizes known at compile time.
#include <array>

#include <Eigen/Core>

namespace hri::robot {

inline constexpr int kMaxJoints = 7;              // a 7-DoF arm at most (n <= 7)
inline constexpr int kMaxLinks = kMaxJoints + 1;  // link 0 is the base, link i moves with joint i
inline constexpr int kMaxCapsules = 24;           // collision capsules/spheres, all links together
inline constexpr int kMaxVertices = 32;           // collision vertices r^i (capsule end points)

// Joint-space vector. For an arm with n < kMaxJoints joints, entries n..6 are ignored on input and
// zero on output (Jacobian columns too), so the planner can always work with 7 columns.
using JointVector = Eigen::Matrix<double, kMaxJoints, 1>;
// d r / d q of a point: 3 x kMaxJoints.
using PositionJacobian = Eigen::Matrix<double, 3, kMaxJoints>;

// A rigid frame as rotation + translation (plain fixed-size members: no alignment requirements).
struct Frame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& local) const {
    return rotation * local + translation;
  }
  Frame operator*(const Frame& child) const {
    Frame out;
    out.rotation = rotation * child.rotation;
    out.translation = rotation * child.translation + translation;
    return out;
  }
};

// One collision vertex of the model: a point fixed in a link frame, with the radius of the capsule
// it comes from. The planner keeps every plane at distance >= d_safe + radius from the point.
struct CollisionVertex {
  int link = 0;  // 1..n (vertices are only made for moving links)
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// A capsule fixed in a link frame: the segment [a, b] swept by a ball of `radius` (a == b: sphere).
struct LinkCapsule {
  int link = 0;  // 0 = base (fixed), 1..n
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// The same capsule placed in the world (base) frame at some q.
struct WorldCapsule {
  int link = 0;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// World frames of links 0..n at some q (frame[0] is the base, identity).
struct LinkFrames {
  int count = 0;
  std::array<Frame, kMaxLinks> frame{};
};

// Vertex positions r^i(q) in the world frame, with their radii (same order as the model's
// vertices).
struct VertexSet {
  int count = 0;
  std::array<Eigen::Vector3d, kMaxVertices> position{};
  std::array<double, kMaxVertices> radius{};
};

// d r^i / d q for every vertex (same order as VertexSet).
struct VertexJacobians {
  int count = 0;
  std::array<PositionJacobian, kMaxVertices> jacobian{};
};

// All collision capsules in the world frame at some q (base capsules included).
struct CapsuleSet {
  int count = 0;
  std::array<WorldCapsule, kMaxCapsules> capsule{};
};

// Per-joint limits as joint vectors (entries >= n unused). Position limits may be +-infinity for a
// continuous joint; velocity, acceleration and jerk limits are finite and positive.
struct JointLimitVectors {
  JointVector lower = JointVector::Zero();
  JointVector upper = JointVector::Zero();
  JointVector velocity = JointVector::Zero();
  JointVector acceleration = JointVector::Zero();
  JointVector jerk = JointVector::Zero();
  JointVector effort = JointVector::Zero();
};

}  // namespace hri::robot
