#pragma once
// HandSource: where the planning pipeline's hand measurements come from (a camera through
// perception, or a simulated camera). Each measurement carries the source's own time stamp; the
// caller drains every frame due up to its clock and hands them to PlanningPipeline::observe.
#include "perception/hand_measurement.hpp"

namespace hri::hands {

class HandSource {
 public:
  virtual ~HandSource() = default;
  // The next frame with a time stamp <= until_t (source time, s); false when none is due yet.
  virtual bool poll(double until_t, perception::HandMeasurement& m) = 0;
  // Frames with a hand in the scene (when the source knows the truth) and frames detected.
  virtual int framesWithHand() const = 0;
  virtual int framesDetected() const = 0;
  // Frames passed over unread because newer ones were due (a host slower than its camera).
  virtual int framesDropped() const { return 0; }
};

}  // namespace hri::hands
