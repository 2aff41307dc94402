#include "hil/armsim/mujoco_joint_dynamics.hpp"

#include <cmath>

namespace hri::armsim {

bool MujocoJointDynamics::init(const plant::DrivenArmConfig& config, const JointVector& q0,
                               std::string& error) {
  if (!arm_.init(config, error) || !arm_.reset(q0, error)) return false;
  step_us_ = static_cast<std::uint64_t>(std::llround(arm_.stepS() * 1e6));
  return true;
}

}  // namespace hri::armsim
