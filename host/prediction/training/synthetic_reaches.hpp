#pragma once
// Synthetic hand trajectories for training and validating the LSTM on motion the LEGO-assembly
// recordings lack: minimum-jerk reaches at human speeds (peak 0.3-2 m/s) between random points of
// a table-top box, separated by pauses with a slow drift, sampled like a camera (15 or 30 Hz) with
// the recordings' noise: Gaussian jitter plus occasional single-frame jumps (depth taken from the
// wrong surface). Host tool code; deterministic for a seed (own splitmix64 stream).
#include <cstdint>
#include <vector>

#include "prediction/trajectory.hpp"

namespace hri::prediction::training {

struct SyntheticReachConfig {
  int trajectories = 200;
  double duration_s = 20.0;     // per trajectory
  double min_peak_speed = 0.3;  // m/s, peak of each minimum-jerk reach (uniform in between)
  double max_peak_speed = 2.0;
  double min_distance_m = 0.08;  // reach length (uniform in between, inside the box)
  double max_distance_m = 0.6;
  double max_pause_s = 1.5;        // pause after each reach, uniform in [0, max]
  double box_m = 0.7;              // side of the cube the reaches stay in
  double noise_sigma_m = 0.002;    // per-axis Gaussian jitter (median 3D step ~4.5 mm at rest)
  double jump_probability = 0.02;  // per sample: a single-frame jump
  double max_jump_m = 0.10;        // its size, uniform in [0.02, max] along a random direction
  std::uint64_t seed = 1;
};

// Trajectories named "synthetic/<i>", person "synthetic", all samples valid.
std::vector<HandTrajectory> makeSyntheticReaches(const SyntheticReachConfig& config);

}  // namespace hri::prediction::training
