#include "hands/synthetic_camera.hpp"

#include <memory>

#include "perception/aruco_hand_detector.hpp"

namespace hri::hands {

SyntheticCamera::SyntheticCamera(const HandScenario& scenario, const CameraTiming& timing)
    : scenario_(scenario), period_(1.0 / timing.rate_hz), next_t_(timing.first_frame_t) {}

bool SyntheticCamera::init(std::string& error) {
  const perception::Status st = camera_.init(perception::SyntheticSceneConfig{},
                                             std::make_unique<perception::ArucoHandDetector>());
  if (!st.ok()) error = "synthetic perception: " + st.message();
  return st.ok();
}

bool SyntheticCamera::poll(double until_t, perception::HandMeasurement& m) {
  if (next_t_ > until_t + 1e-9) return false;
  perception::HandTrajectorySample sample;
  sample.t = next_t_;
  sample.visible = scenario_.position(next_t_, sample.position);
  const perception::Status st = camera_.measure(sample, m);
  with_hand_ += sample.visible;
  if (!st.ok() || !m.detected) {
    m = perception::missingHandMeasurement(next_t_);
  } else {
    ++detected_;
  }
  m.t = next_t_;
  next_t_ += period_;
  return true;
}

}  // namespace hri::hands
