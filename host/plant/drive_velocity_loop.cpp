#include "plant/drive_velocity_loop.hpp"

#include <cmath>

namespace hri::plant {

const char* toString(DriveFeedforward f) {
  switch (f) {
    case DriveFeedforward::kNone:
      return "none";
    case DriveFeedforward::kCommand:
      return "command";
    case DriveFeedforward::kModel:
      return "model";
  }
  return "?";
}

bool parseDriveFeedforward(const std::string& s, DriveFeedforward& out) {
  for (const DriveFeedforward f :
       {DriveFeedforward::kNone, DriveFeedforward::kCommand, DriveFeedforward::kModel}) {
    if (s == toString(f)) {
      out = f;
      return true;
    }
  }
  return false;
}

void DriveVelocityLoop::init(const DriveGains& gains) {
  g_ = gains;
  integral_ = 0;
}

double DriveVelocityLoop::step(double qd_command, double qd_measured, double torque_feedforward,
                               double dt, bool* saturated) {
  const double e = std::isfinite(qd_command) ? qd_command - qd_measured : -qd_measured;
  const double candidate = integral_ + e * dt;
  const double tau = g_.kp * e + g_.ki * candidate + torque_feedforward;
  const bool clip = std::fabs(tau) > g_.torque_limit;
  // Conditional integration: only while unsaturated, or while the error drives out of it.
  if (!clip || (tau > 0) != (e > 0)) integral_ = candidate;
  if (saturated != nullptr) *saturated = clip;
  return clip ? std::copysign(g_.torque_limit, tau) : tau;
}

}  // namespace hri::plant
