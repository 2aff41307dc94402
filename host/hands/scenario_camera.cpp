#include "hands/scenario_camera.hpp"

namespace hri::hands {

ScenarioCamera::ScenarioCamera(const HandScenario& scenario, const CameraTiming& timing,
                               double noise_m, unsigned seed)
    : scenario_(scenario),
      period_(1.0 / timing.rate_hz),
      next_t_(timing.first_frame_t),
      rng_(seed * 7919u + 17u),
      noise_(0.0, noise_m) {}

bool ScenarioCamera::poll(double until_t, perception::HandMeasurement& m) {
  if (next_t_ > until_t + 1e-9) return false;
  Eigen::Vector3d p;
  const bool present = scenario_.position(next_t_, p);
  m = perception::missingHandMeasurement(next_t_);
  if (present) {
    ++with_hand_;
    m.detected = true;
    m.confidence = 1.0;
    m.position = p + Eigen::Vector3d(noise_(rng_), noise_(rng_), noise_(rng_));
  }
  next_t_ += period_;
  return true;
}

}  // namespace hri::hands
