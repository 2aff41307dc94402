#include "robot/robot_kinematics.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace hri::robot {
namespace {

// `joint` (the joint frame in the world) moved by q: the frame of link i.
Frame applyJointMotion(const Frame& joint, JointType type, const Eigen::Vector3d& axis,
                       bool about_z, double q) {
  Frame out = joint;
  if (type == JointType::kPrismatic) {
    out.translation += joint.rotation * (axis * q);
  } else if (about_z) {
    // R * RotZ(q) only mixes the first two columns: cheaper than a full 3x3 product (the common
    // case: DH-style URDFs such as the Panda's turn every joint about its z axis).
    const double c = std::cos(q), s = std::sin(q);
    out.rotation.col(0) = c * joint.rotation.col(0) + s * joint.rotation.col(1);
    out.rotation.col(1) = c * joint.rotation.col(1) - s * joint.rotation.col(0);
  } else {
    out.rotation = joint.rotation * Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
  return out;
}

}  // namespace

bool RobotKinematics::init(const RobotDescription& d, std::string* error) {
  *this = RobotKinematics{};
  const std::string problem = validateDescription(d);
  if (!problem.empty()) {
    if (error) *error = problem;
    return false;
  }
  joint_count_ = d.jointCount();
  for (int i = 0; i < joint_count_; ++i) {
    const JointDescription& j = d.joints[i];
    joints_[i] = JointData{j.type, j.origin, j.axis, j.axis == Eigen::Vector3d::UnitZ()};
    limits_.lower[i] = j.limits.lower;
    limits_.upper[i] = j.limits.upper;
    limits_.velocity[i] = j.limits.velocity;
    limits_.acceleration[i] = j.limits.acceleration;
    limits_.jerk[i] = j.limits.jerk;
    limits_.effort[i] = j.limits.effort;
  }
  tool_ = d.tool;
  for (const LinkCapsule& c : d.capsules) {
    capsules_[capsule_count_++] = c;
    // A plane constraint is linear in the point, so if both end points of a capsule axis keep
    // distance >= d_safe + radius from a plane, every point between them does: end points suffice.
    if (c.link == 0) continue;
    vertices_[vertex_count_++] = CollisionVertex{c.link, c.a, c.radius};
    if (c.b != c.a) vertices_[vertex_count_++] = CollisionVertex{c.link, c.b, c.radius};
  }
  return true;
}

void RobotKinematics::linkFrames(const JointVector& q, LinkFrames& out) const {
  out.count = joint_count_ + 1;
  out.frame[0] = Frame{};
  for (int i = 0; i < joint_count_; ++i) {
    const JointData& j = joints_[i];
    out.frame[i + 1] = applyJointMotion(out.frame[i] * j.origin, j.type, j.axis, j.about_z, q[i]);
  }
}

Frame RobotKinematics::endEffectorFrame(const JointVector& q) const {
  LinkFrames frames;
  linkFrames(q, frames);
  return frames.frame[joint_count_] * tool_;
}

Eigen::Vector3d RobotKinematics::endEffector(const JointVector& q) const {
  return endEffectorFrame(q).translation;
}

void RobotKinematics::endEffectorJacobian(const JointVector& q, PositionJacobian& out) const {
  LinkFrames frames;
  linkFrames(q, frames);
  const Eigen::Vector3d p = frames.frame[joint_count_].apply(tool_.translation);
  pointJacobian(frames, joint_count_, p, out);
}

void RobotKinematics::pointJacobian(const LinkFrames& frames, int link,
                                    const Eigen::Vector3d& world_point,
                                    PositionJacobian& out) const {
  out.setZero();
  for (int j = 0; j < link; ++j) {
    // Joint j+1 moves link j+1 and everything after it. Its axis in the world is the same before
    // and after its own motion, so take it from link j+1's frame.
    const Frame& f = frames.frame[j + 1];
    const Eigen::Vector3d axis = f.rotation * joints_[j].axis;
    if (joints_[j].type == JointType::kRevolute) {
      out.col(j) = axis.cross(world_point - f.translation);
    } else {
      out.col(j) = axis;
    }
  }
}

void RobotKinematics::computeVertices(const JointVector& q, VertexSet& out) const {
  LinkFrames frames;
  linkFrames(q, frames);
  out.count = vertex_count_;
  for (int i = 0; i < vertex_count_; ++i) {
    const CollisionVertex& v = vertices_[i];
    out.position[i] = frames.frame[v.link].apply(v.local);
    out.radius[i] = v.radius;
  }
}

void RobotKinematics::computeVertexJacobians(const JointVector& q, VertexJacobians& out) const {
  VertexSet vertices;
  computeVerticesAndJacobians(q, vertices, out);
}

void RobotKinematics::computeVerticesAndJacobians(const JointVector& q, VertexSet& vertices,
                                                  VertexJacobians& jacobians) const {
  LinkFrames frames;
  linkFrames(q, frames);
  // World axes and origins of the joints, once for all vertices.
  std::array<Eigen::Vector3d, kMaxJoints> axis;
  std::array<Eigen::Vector3d, kMaxJoints> origin;
  for (int j = 0; j < joint_count_; ++j) {
    axis[j] = frames.frame[j + 1].rotation * joints_[j].axis;
    origin[j] = frames.frame[j + 1].translation;
  }
  vertices.count = vertex_count_;
  jacobians.count = vertex_count_;
  for (int i = 0; i < vertex_count_; ++i) {
    const CollisionVertex& v = vertices_[i];
    const Eigen::Vector3d p = frames.frame[v.link].apply(v.local);
    vertices.position[i] = p;
    vertices.radius[i] = v.radius;
    PositionJacobian& jac = jacobians.jacobian[i];
    jac.setZero();
    for (int j = 0; j < v.link; ++j) {
      jac.col(j) = joints_[j].type == JointType::kRevolute
                       ? Eigen::Vector3d(axis[j].cross(p - origin[j]))
                       : axis[j];
    }
  }
}

void RobotKinematics::computeCapsules(const JointVector& q, CapsuleSet& out) const {
  LinkFrames frames;
  linkFrames(q, frames);
  out.count = capsule_count_;
  for (int i = 0; i < capsule_count_; ++i) {
    const LinkCapsule& c = capsules_[i];
    const Frame& f = frames.frame[c.link];
    out.capsule[i] = WorldCapsule{c.link, f.apply(c.a), f.apply(c.b), c.radius};
  }
}

bool RobotKinematics::isFinite(const JointVector& q) const {
  return q.head(joint_count_).allFinite();
}

bool RobotKinematics::withinPositionLimits(const JointVector& q, double tolerance) const {
  if (!isFinite(q)) return false;
  for (int i = 0; i < joint_count_; ++i) {
    if (q[i] < limits_.lower[i] - tolerance || q[i] > limits_.upper[i] + tolerance) return false;
  }
  return true;
}

}  // namespace hri::robot
