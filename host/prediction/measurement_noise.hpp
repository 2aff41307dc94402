#pragma once
// Measurement noise of a hand-tracking source, estimated from its recordings, so the filters are
// set for the sensor at hand (a 15 Hz depth camera with jumps or 90 Hz VR tracking) instead of
// for the one recording they were tuned on.
#include <vector>

#include "prediction/trajectory.hpp"

namespace hri::prediction {

struct SourceNoise {
  double sigma_m = 0.0;  // per-axis measurement noise (m), robust; 0 when it could not be estimated
  // Per-axis RMS of the same residuals, jumps included: the Gaussian noise a Kalman filter has to
  // assume to ride through a camera's single-frame jumps (about sigma_m for clean tracking).
  double rms_m = 0.0;
  double median_step_s = 0.0;  // median sampling step (s)
  std::size_t residuals = 0;   // samples that entered the estimate
};

// Each valid sample with valid neighbours on both sides is compared with the straight line
// through those neighbours; for white noise of per-axis sigma the per-axis residual has variance
// sigma^2 (1 + a^2 + (1 - a)^2), a the sample's relative position in time. sigma is the robust
// (median-based) scale of the normalised residuals over all axes, so single-frame jumps do not
// inflate it; motion that is not a straight line over two steps adds to it (an upper bound).
SourceNoise estimateMeasurementNoise(const std::vector<HandTrajectory>& data);

}  // namespace hri::prediction
