#pragma once
// ScenarioCamera: a simulated hand (scripted or replayed HandScenario) seen by an ideal camera at
// a fixed rate: the true centre plus Gaussian noise, absent frames reported as not detected.
#include <random>

#include "hands/hand_scenario.hpp"
#include "hands/hand_source.hpp"

namespace hri::hands {

struct CameraTiming {
  double rate_hz = 30.0;
  double first_frame_t = 0.0;  // s, scenario time of the first frame (< 0: camera warm-up)
};

class ScenarioCamera final : public HandSource {
 public:
  // The noise stream is seeded from `seed` (the same formula for hri sim and hri run).
  ScenarioCamera(const HandScenario& scenario, const CameraTiming& timing, double noise_m,
                 unsigned seed);
  bool poll(double until_t, perception::HandMeasurement& m) override;
  int framesWithHand() const override { return with_hand_; }
  int framesDetected() const override { return with_hand_; }

 private:
  const HandScenario& scenario_;
  double period_;
  double next_t_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
  int with_hand_ = 0;
};

}  // namespace hri::hands
