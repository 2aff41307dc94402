#pragma once
// Entry point for the simulation (`hri sim --perception synthetic`): renders the camera view of a
// given hand trajectory in memory and runs the perception pipeline on it, so hand positions reach
// the planner camera-to-arm, with the camera's noise, holes and dropouts.
#include <cstdint>
#include <memory>
#include <vector>

#include "perception/hand_detector.hpp"
#include "perception/hand_localizer.hpp"
#include "perception/hand_measurement.hpp"
#include "perception/hand_trajectory.hpp"
#include "perception/synthetic_scene_renderer.hpp"

namespace hri::perception {

class SyntheticPerception {
 public:
  // `detector` must match scene.appearance (aruco for a marker, glove or dnn for a glove).
  Status init(const SyntheticSceneConfig& scene, std::unique_ptr<HandDetector> detector,
              const HandLocalizerConfig& config = {});
  // One camera frame of the hand at sample (robot base frame) -> one measurement.
  Status measure(const HandTrajectorySample& sample, HandMeasurement& measurement);
  const RgbdFrame& lastFrame() const { return frame_; }
  HandLocalizer& localizer() { return localizer_; }

 private:
  SyntheticSceneRenderer renderer_;
  HandLocalizer localizer_;
  RgbdFrame frame_;
  std::uint64_t frame_index_ = 0;
};

// Whole sequence at once: one measurement per trajectory sample.
Status perceiveSyntheticSequence(const SyntheticSceneConfig& scene,
                                 const std::vector<HandTrajectorySample>& trajectory,
                                 std::unique_ptr<HandDetector> detector,
                                 std::vector<HandMeasurement>& measurements);

}  // namespace hri::perception
