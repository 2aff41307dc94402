#pragma once
// The hand side of a run, chosen by the same flags in `hri sim` and `hri run`: what the planner
// sees (a HandSource) and, where it is known, the truth the safety figures are measured against.
//   camera ""            a simulated hand (`scenario`) seen by a simulated camera (`perception`:
//                        ideal = true centre + noise, synthetic = rendered RGB-D through
//                        perception)
//   camera "tum:DIR"     a TUM RGB-D recording through perception; truth: DIR/groundtruth_hand.csv
//   camera "openni2[:URI]" a live OpenNI2 camera through perception; no truth
#include <memory>
#include <string>

#include "hands/hand_scenario.hpp"
#include "hands/hand_source.hpp"

namespace hri::hands {

struct HandInputConfig {
  std::string camera;  // see above
  std::string calib;   // camera calibration file (tum:, openni2)
  std::string detector = "aruco";
  std::string scenario = "intrusion";
  std::string perception = "ideal";
  double rate_hz = 30.0;       // simulated camera
  double first_frame_t = 0.0;  // s, run time of the first frame (< 0: camera warm-up)
  double noise_m = 0.003;      // ideal camera
  unsigned seed = 0;
};

struct HandInput {
  std::unique_ptr<HandScenario> truth;  // null: not known (a live camera)
  std::unique_ptr<HandSource> source;
};

// false + error naming the flag or file that is wrong.
bool openHandInput(const HandInputConfig& config, const Workspace& workspace, HandInput& out,
                   std::string& error);

}  // namespace hri::hands
