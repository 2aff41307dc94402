#include "perception/synthetic_perception.hpp"

namespace hri::perception {

Status SyntheticPerception::init(const SyntheticSceneConfig& scene,
                                 std::unique_ptr<HandDetector> detector,
                                 const HandLocalizerConfig& config) {
  if (Status s = renderer_.init(scene); !s.ok()) return s;
  frame_index_ = 0;
  return localizer_.init(scene.calibration, std::move(detector), config);
}

Status SyntheticPerception::measure(const HandTrajectorySample& sample, HandMeasurement& m) {
  m = missingHandMeasurement(sample.t);
  if (Status s = renderer_.render(sample, frame_index_++, frame_); !s.ok()) return s;
  return localizer_.process(frame_, m);
}

Status perceiveSyntheticSequence(const SyntheticSceneConfig& scene,
                                 const std::vector<HandTrajectorySample>& trajectory,
                                 std::unique_ptr<HandDetector> detector,
                                 std::vector<HandMeasurement>& measurements) {
  SyntheticPerception perception;
  if (Status s = perception.init(scene, std::move(detector)); !s.ok()) return s;
  measurements.clear();
  measurements.reserve(trajectory.size());
  for (const HandTrajectorySample& sample : trajectory) {
    HandMeasurement m;
    if (Status s = perception.measure(sample, m); !s.ok()) return s;
    measurements.push_back(m);
  }
  return Status::success();
}

}  // namespace hri::perception
