#pragma once
// Plans for executor tests: start state, then accelerate / cruise / brake to rest on one joint.
#include <hri/common/joint_plan.hpp>

namespace hri::firmware::test {

inline JointPlan restEndingPlan(std::uint32_t id, std::uint64_t start_us, const JointVector& q0,
                                double accel, int steps = 10, std::uint32_t dt_us = 100000) {
  JointPlan p;
  p.id = id;
  p.start_time_us = start_us;
  p.dt_us = dt_us;
  p.steps = static_cast<std::uint8_t>(steps);
  p.q0 = q0;
  const int ramp = steps / 4 > 0 ? steps / 4 : 1;
  for (int k = 0; k < ramp; ++k) p.u[k].setConstant(accel);
  for (int k = steps - ramp; k < steps; ++k) p.u[k].setConstant(-accel);
  return p;
}

}  // namespace hri::firmware::test
