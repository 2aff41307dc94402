#pragma once
// True clearance between the robot's collision capsules and the hand, for every reported distance
// and collision count (the planner itself only sees separating planes).
//
// Both shapes are "cores swept by balls": a capsule is a segment swept by its radius, the hand is
// the convex hull of up to kMaxHandPoints points swept by `radius` (one point: a sphere). So
//   distance(capsule, hand) = distance(segment, hull) - capsule.radius - hand.radius
// exactly whenever the two cores are apart, also when the swept shapes overlap (the result is then
// minus the penetration depth). The core distance comes from a GJK distance loop on the two
// polytopes (libccd 2.1 offers no distance query: only intersection tests and penetration depth).
// Only when the cores themselves touch is libccd's GJK+EPA (ccdGJKPenetration) run on the full
// swept shapes for the depth (accurate to its EPA tolerance, ~1e-5 m; that branch allocates).
//
// Sign convention: distance > 0 separated; distance <= 0 touching or penetrating, equal to minus
// the penetration depth (the smallest translation that separates the shapes).
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/robot_types.hpp"

namespace hri::robot {

inline constexpr int kMaxHandPoints = 64;

struct HandShape {
  int count = 0;
  std::array<Eigen::Vector3d, kMaxHandPoints> point{};
  double radius = 0.0;

  static HandShape sphere(const Eigen::Vector3d& center, double radius);
  // Appends a hull point; false when full.
  bool addPoint(const Eigen::Vector3d& p);
};

enum class ClearanceStatus {
  kOk,
  kInvalidInput,  // NaN/inf coordinates, negative radius, empty or over-full hand: distance is NaN
  kNoShapes,      // empty capsule set: distance is +inf
};

const char* toString(ClearanceStatus status);

struct Clearance {
  ClearanceStatus status = ClearanceStatus::kOk;
  double distance = 0.0;  // m, see the sign convention above
  int capsule = -1;       // index in the CapsuleSet of the closest capsule (robotClearance)
  int link = -1;          // its link
  Eigen::Vector3d robot_point = Eigen::Vector3d::Zero();  // closest points (separated case) or
  Eigen::Vector3d hand_point = Eigen::Vector3d::Zero();   // contact estimate (penetration)

  bool ok() const { return status == ClearanceStatus::kOk; }
  bool inContact() const { return ok() && distance <= 0.0; }
};

// One capsule against the hand.
Clearance capsuleClearance(const WorldCapsule& capsule, const HandShape& hand);
// Minimum over all capsules of the set (base capsules included); allocation-free unless a core
// intersection sends it into libccd's EPA.
Clearance robotClearance(const CapsuleSet& capsules, const HandShape& hand);

// Distance between two convex point sets' hulls (GJK). Exposed for the separating-plane tests
// ("margin agrees with the true distance on point sets"). 0 when the hulls intersect. Inputs must
// be finite, counts >= 1.
double hullDistance(const Eigen::Vector3d* a, int a_count, const Eigen::Vector3d* b, int b_count,
                    Eigen::Vector3d* closest_a = nullptr, Eigen::Vector3d* closest_b = nullptr);

}  // namespace hri::robot
