#include "robot/capsule_clearance.hpp"

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hri::robot {
namespace {

using Eigen::Vector3d;

// ---- GJK distance between the convex hulls of two point sets --------------------------------
// Works on the Minkowski difference C = A - B: the hulls' distance is |closest point of C to 0|.

struct SupportPoint {
  Vector3d w;  // a - b
  Vector3d a;
  Vector3d b;
};

struct Simplex {
  int count = 0;
  std::array<SupportPoint, 4> vertex{};
  std::array<double, 4> weight{};  // barycentric weights of the closest point
};

int supportIndex(const Vector3d* points, int count, const Vector3d& direction) {
  int best = 0;
  double best_dot = points[0].dot(direction);
  for (int i = 1; i < count; ++i) {
    const double dot = points[i].dot(direction);
    if (dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  return best;
}

// Closest point to the origin on a segment / triangle, as barycentric weights of its corners.
void closestOnSegment(const Vector3d& a, const Vector3d& b, double* w) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  w[0] = 1.0 - t;
  w[1] = t;
}

// Ericson, Real-Time Collision Detection, 5.1.5, with the query point at the origin.
void closestOnTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c, double* w) {
  const Vector3d ab = b - a;
  const Vector3d ac = c - a;
  const double d1 = -ab.dot(a);
  const double d2 = -ac.dot(a);
  w[0] = w[1] = w[2] = 0.0;
  if (d1 <= 0.0 && d2 <= 0.0) {
    w[0] = 1.0;
    return;
  }
  const double d3 = -ab.dot(b);
  const double d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) {
    w[1] = 1.0;
    return;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 - d3 > 0.0 ? d1 / (d1 - d3) : 0.0;
    w[0] = 1.0 - t;
    w[1] = t;
    return;
  }
  const double d5 = -ab.dot(c);
  const double d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) {
    w[2] = 1.0;
    return;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 - d6 > 0.0 ? d2 / (d2 - d6) : 0.0;
    w[0] = 1.0 - t;
    w[2] = t;
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    const double t = den > 0.0 ? (d4 - d3) / den : 0.0;
    w[1] = 1.0 - t;
    w[2] = t;
    return;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {  // degenerate (collinear) triangle: best of its edges
    double best = std::numeric_limits<double>::infinity();
    const Vector3d* p[3] = {&a, &b, &c};
    for (int e = 0; e < 3; ++e) {
      double s[2];
      closestOnSegment(*p[e], *p[(e + 1) % 3], s);
      const double d = (s[0] * *p[e] + s[1] * *p[(e + 1) % 3]).squaredNorm();
      if (d < best) {
        best = d;
        w[0] = w[1] = w[2] = 0.0;
        w[e] = s[0];
        w[(e + 1) % 3] = s[1];
      }
    }
    return;
  }
  w[1] = vb / sum;
  w[2] = vc / sum;
  w[0] = 1.0 - w[1] - w[2];
}

Vector3d combine(const Simplex& s) {
  Vector3d v = Vector3d::Zero();
  for (int i = 0; i < s.count; ++i) v += s.weight[i] * s.vertex[i].w;
  return v;
}

// Keeps only the corners with positive weight (the smallest face holding the closest point).
void reduce(Simplex& s) {
  int kept = 0;
  for (int i = 0; i < s.count; ++i) {
    if (s.weight[i] > 0.0) {
      s.vertex[kept] = s.vertex[i];
      s.weight[kept] = s.weight[i];
      ++kept;
    }
  }
  s.count = kept;
}

// Sets the weights of the closest point of conv(s) to the origin and reduces s. Returns false if
// the origin lies inside the tetrahedron (the hulls intersect).
bool solveSimplex(Simplex& s) {
  const auto& p = s.vertex;
  switch (s.count) {
    case 1:
      s.weight[0] = 1.0;
      return true;
    case 2:
      closestOnSegment(p[0].w, p[1].w, s.weight.data());
      break;
    case 3:
      closestOnTriangle(p[0].w, p[1].w, p[2].w, s.weight.data());
      break;
    default: {
      static constexpr int kFace[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
      double best = std::numeric_limits<double>::infinity();
      bool outside_any = false;
      std::array<double, 4> best_w{};
      for (const auto& f : kFace) {
        const Vector3d& a = p[f[0]].w;
        const Vector3d n = (p[f[1]].w - a).cross(p[f[2]].w - a);
        const double side_origin = -a.dot(n);
        const double side_opposite = (p[f[3]].w - a).dot(n);
        // The origin is beyond this face if it lies on the other side from the 4th corner (or the
        // tetrahedron is flat, then every face is a candidate).
        if (side_origin * side_opposite > 0.0) continue;
        outside_any = true;
        double w[3];
        closestOnTriangle(a, p[f[1]].w, p[f[2]].w, w);
        const double d = (w[0] * a + w[1] * p[f[1]].w + w[2] * p[f[2]].w).squaredNorm();
        if (d < best) {
          best = d;
          best_w = {};
          best_w[f[0]] = w[0];
          best_w[f[1]] = w[1];
          best_w[f[2]] = w[2];
        }
      }
      if (!outside_any) return false;
      s.weight = best_w;
      break;
    }
  }
  reduce(s);
  return true;
}

}  // namespace

double hullDistance(const Vector3d* a, int a_count, const Vector3d* b, int b_count,
                    Vector3d* closest_a, Vector3d* closest_b) {
  auto support = [&](const Vector3d& d) {
    const int ia = supportIndex(a, a_count, d);
    const int ib = supportIndex(b, b_count, -d);
    return SupportPoint{a[ia] - b[ib], a[ia], b[ib]};
  };
  Simplex s;
  s.vertex[0] = SupportPoint{a[0] - b[0], a[0], b[0]};
  s.weight[0] = 1.0;
  s.count = 1;
  Vector3d v = s.vertex[0].w;
  bool intersect = false;
  // Polytopes: GJK ends in finitely many steps; the cap only guards against round-off cycling.
  for (int iteration = 0; iteration < 128; ++iteration) {
    const double vv = v.squaredNorm();
    if (vv <= 1e-28) {
      intersect = true;
      break;
    }
    const SupportPoint w = support(-v);
    // Gap between |v|^2 and the support bound v.w: nothing closer than |v| - gap/|v| exists.
    if (vv - v.dot(w.w) <= 1e-13 * vv) break;
    bool duplicate = false;
    for (int i = 0; i < s.count; ++i) duplicate = duplicate || s.vertex[i].w == w.w;
    if (duplicate) break;
    const Simplex previous = s;
    s.vertex[s.count++] = w;
    if (!solveSimplex(s)) {
      intersect = true;
      break;
    }
    const Vector3d next = combine(s);
    if (next.squaredNorm() >= vv) {  // no progress (round-off): keep the better simplex
      s = previous;
      break;
    }
    v = next;
  }
  Vector3d pa = Vector3d::Zero();
  Vector3d pb = Vector3d::Zero();
  for (int i = 0; i < s.count; ++i) {
    pa += s.weight[i] * s.vertex[i].a;
    pb += s.weight[i] * s.vertex[i].b;
  }
  if (closest_a) *closest_a = pa;
  if (closest_b) *closest_b = intersect ? pa : pb;
  return intersect ? 0.0 : (pa - pb).norm();
}

namespace {

// ---- libccd support functions of the swept shapes (for the penetration depth) ---------------

void addBall(const ccd_vec3_t* dir, double radius, Vector3d& p) {
  const Vector3d d(dir->v[0], dir->v[1], dir->v[2]);
  const double n = d.norm();
  if (n > 0.0) p += (radius / n) * d;
}

void capsuleSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& c = *static_cast<const WorldCapsule*>(obj);
  const Vector3d d(dir->v[0], dir->v[1], dir->v[2]);
  Vector3d p = d.dot(c.a) >= d.dot(c.b) ? c.a : c.b;
  addBall(dir, c.radius, p);
  ccdVec3Set(out, p.x(), p.y(), p.z());
}

void handSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& h = *static_cast<const HandShape*>(obj);
  const Vector3d d(dir->v[0], dir->v[1], dir->v[2]);
  Vector3d p = h.point[supportIndex(h.point.data(), h.count, d)];
  addBall(dir, h.radius, p);
  ccdVec3Set(out, p.x(), p.y(), p.z());
}

bool validRadius(double r) {
  return std::isfinite(r) && r >= 0.0;
}

bool validHand(const HandShape& h) {
  if (h.count < 1 || h.count > kMaxHandPoints || !validRadius(h.radius)) return false;
  for (int i = 0; i < h.count; ++i) {
    if (!h.point[i].allFinite()) return false;
  }
  return true;
}

bool validCapsule(const WorldCapsule& c) {
  return c.a.allFinite() && c.b.allFinite() && validRadius(c.radius);
}

Clearance invalid() {
  Clearance out;
  out.status = ClearanceStatus::kInvalidInput;
  out.distance = std::numeric_limits<double>::quiet_NaN();
  return out;
}

// Below this core distance the cores count as touching and libccd's EPA gives the depth.
constexpr double kCoreContact = 1e-9;

Clearance clearanceOfValid(const WorldCapsule& capsule, const HandShape& hand) {
  Clearance out;
  out.link = capsule.link;
  const Vector3d segment[2] = {capsule.a, capsule.b};
  Vector3d pa;
  Vector3d pb;
  const double core = hullDistance(segment, capsule.a == capsule.b ? 1 : 2, hand.point.data(),
                                   hand.count, &pa, &pb);
  const double radii = capsule.radius + hand.radius;
  if (core > kCoreContact) {
    const Vector3d normal = (pa - pb) / core;  // from hand towards robot
    out.distance = core - radii;
    out.robot_point = pa - capsule.radius * normal;
    out.hand_point = pb + hand.radius * normal;
    return out;
  }
  // Cores touch: depth = radii + depth of the cores >= radii. libccd's EPA on the swept shapes.
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = capsuleSupport;
  ccd.support2 = handSupport;
  ccd.max_iterations = 200;
  ccd.epa_tolerance = 1e-6;
  ccd_real_t depth = 0.0;
  ccd_vec3_t dir;
  ccd_vec3_t pos;
  double found = radii;
  Vector3d contact = pa;
  Vector3d direction = Vector3d::Zero();
  if (ccdGJKPenetration(&capsule, &hand, &ccd, &depth, &dir, &pos) == 0) {
    // EPA grows its polytope inside the Minkowski difference, so it never overestimates; the
    // radii are a proven lower bound here, so take the larger.
    if (depth > found) {
      found = depth;
      contact = Vector3d(pos.v[0], pos.v[1], pos.v[2]);
      direction = Vector3d(dir.v[0], dir.v[1], dir.v[2]);
    }
  }
  out.distance = -found;
  out.robot_point = contact - 0.5 * found * direction;
  out.hand_point = contact + 0.5 * found * direction;
  return out;
}

}  // namespace

HandShape HandShape::sphere(const Vector3d& center, double radius) {
  HandShape h;
  h.count = 1;
  h.point[0] = center;
  h.radius = radius;
  return h;
}

bool HandShape::addPoint(const Vector3d& p) {
  if (count >= kMaxHandPoints) return false;
  point[count++] = p;
  return true;
}

const char* toString(ClearanceStatus status) {
  switch (status) {
    case ClearanceStatus::kOk:
      return "ok";
    case ClearanceStatus::kInvalidInput:
      return "invalid input (non-finite coordinate, negative radius or bad point count)";
    case ClearanceStatus::kNoShapes:
      return "no robot collision shapes";
  }
  return "unknown";
}

Clearance capsuleClearance(const WorldCapsule& capsule, const HandShape& hand) {
  if (!validCapsule(capsule) || !validHand(hand)) return invalid();
  Clearance out = clearanceOfValid(capsule, hand);
  out.capsule = 0;
  return out;
}

Clearance robotClearance(const CapsuleSet& capsules, const HandShape& hand) {
  if (!validHand(hand) || capsules.count < 0 || capsules.count > kMaxCapsules) return invalid();
  for (int i = 0; i < capsules.count; ++i) {
    if (!validCapsule(capsules.capsule[i])) return invalid();
  }
  Clearance best;
  best.status = ClearanceStatus::kNoShapes;
  best.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < capsules.count; ++i) {
    Clearance c = clearanceOfValid(capsules.capsule[i], hand);
    if (c.distance < best.distance || best.status != ClearanceStatus::kOk) {
      best = c;
      best.capsule = i;
    }
  }
  return best;
}

}  // namespace hri::robot
