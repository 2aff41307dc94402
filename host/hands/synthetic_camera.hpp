#pragma once
// SyntheticCamera: a simulated hand rendered as RGB-D frames (L515-like noise, ArUco marker on the
// hand) and found again by the perception pipeline: what the planner gets is what was detected.
#include <string>

#include "hands/hand_scenario.hpp"
#include "hands/hand_source.hpp"
#include "hands/scenario_camera.hpp"
#include "perception/synthetic_perception.hpp"

namespace hri::hands {

class SyntheticCamera final : public HandSource {
 public:
  SyntheticCamera(const HandScenario& scenario, const CameraTiming& timing);
  // false + error when the renderer or detector cannot be set up.
  bool init(std::string& error);
  bool poll(double until_t, perception::HandMeasurement& m) override;
  int framesWithHand() const override { return with_hand_; }
  int framesDetected() const override { return detected_; }

 private:
  const HandScenario& scenario_;
  double period_;
  double next_t_;
  perception::SyntheticPerception camera_;
  int with_hand_ = 0, detected_ = 0;
};

}  // namespace hri::hands
