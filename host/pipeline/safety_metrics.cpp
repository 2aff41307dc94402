#include "pipeline/safety_metrics.hpp"

#include <algorithm>

namespace hri::pipeline {

SafetyMetrics::Sample SafetyMetrics::sample(double t, const robot::JointVector& q,
                                            const robot::JointVector& qd,
                                            const robot::JointVector* qdd, const OwnMotion* own) {
  Sample s;
  ++f_.samples;
  const auto& lim = kin_.limits();
  const bool limit_violation =
      (q.array() < lim.lower.array() - 1e-6).any() ||
      (q.array() > lim.upper.array() + 1e-6).any() ||
      (qd.cwiseAbs().array() > lim.velocity.array() + 1e-6).any() ||
      (qdd != nullptr && (qdd->cwiseAbs().array() > lim.acceleration.array() + 1e-6).any()) ||
      !q.allFinite() || !qd.allFinite();
  if (own != nullptr && own->pushed) {
    f_.limit_violations_pushed += limit_violation;
  } else {
    f_.limit_violations += limit_violation;
  }
  const bool moving = own != nullptr ? own->moving : qd.cwiseAbs().maxCoeff() > 1e-3;
  if (arm_ != nullptr) {
    kin_.computeCapsules(q, caps_);
    sampleArm(t, moving);
  }
  if (truth_ == nullptr || !truth_->position(t, s.hand)) return s;
  s.hand_present = true;
  ++f_.samples_with_hand;
  if (arm_ == nullptr) kin_.computeCapsules(q, caps_);
  const robot::Clearance cl =
      robot::robotClearance(caps_, robot::HandShape::sphere(s.hand, radius_));
  // A failed computation counts as distance 0 (status != ok leaves it at 0): never optimistic.
  s.clearance = cl.distance;
  f_.min_clearance_m = std::min(f_.min_clearance_m, s.clearance);
  if (cl.inContact()) {
    if (moving) {
      ++f_.collisions_while_moving;
    } else {
      ++f_.contacts_at_rest;
    }
  }
  return s;
}

void SafetyMetrics::sampleArm(double t, bool moving) {
  if (!arm_->poseAt(t, pose_)) return;
  ++f_.samples_with_arm;
  for (int a = 0; a < pose_.arms; ++a) f_.arm_samples_out_of_reach += !pose_.arm[a].reached;
  geometry_.clear();
  for (int a = 0; a < pose_.arms; ++a) human::appendArm(pose_.arm[a], arm_->body(), a, geometry_);
  for (int c = 0; c < geometry_.count; ++c) {
    const human::BodyCapsule& part = geometry_.capsule[c];
    robot::HandShape shape;  // a capsule is the hull of its two end points swept by its radius
    shape.radius = part.radius;
    shape.addPoint(part.a);
    if (part.b != part.a) shape.addPoint(part.b);
    const robot::Clearance cl = robot::robotClearance(caps_, shape);
    PartFigures& pf = f_.part[static_cast<int>(part.part)];
    const double d = cl.ok() ? cl.distance : 0.0;  // never optimistic
    pf.min_clearance_m = std::min(pf.min_clearance_m, d);
    if (d <= 0.0) {
      if (moving) {
        ++pf.collisions_while_moving;
      } else {
        ++pf.contacts_at_rest;
      }
    }
  }
}

}  // namespace hri::pipeline
