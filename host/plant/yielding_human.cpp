#include "plant/yielding_human.hpp"

#include <cmath>

namespace hri::plant {

namespace {
Eigen::Vector3d saturated(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}
}  // namespace

BodyWrench trackingWrench(const YieldingHumanConfig& cfg, double mass_kg, double inertia_kgm2,
                          double lever_m, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                          const Eigen::Quaterniond& q, const Eigen::Vector3d& w,
                          const Eigen::Vector3d& x_target, const Eigen::Vector3d& v_target,
                          const Eigen::Quaterniond& q_target) {
  const double wn = cfg.natural_frequency_rad_s;
  BodyWrench out;
  out.force =
      saturated(mass_kg * (wn * wn * (x_target - x) + 2.0 * wn * (v_target - v)), cfg.max_force_n);
  // Orientation error as a rotation vector (shortest way round).
  Eigen::Quaterniond e = q_target * q.conjugate();
  if (e.w() < 0) e.coeffs() = -e.coeffs();
  const Eigen::AngleAxisd aa(e.normalized());
  const Eigen::Vector3d rot = aa.angle() * aa.axis();
  out.torque = saturated(inertia_kgm2 * (wn * wn * rot - 2.0 * wn * w), cfg.max_force_n * lever_m);
  if (!out.force.allFinite() || !out.torque.allFinite()) out = BodyWrench{};
  return out;
}

}  // namespace hri::plant
