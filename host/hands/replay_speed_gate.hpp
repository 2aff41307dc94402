#pragma once
// A physical speed gate for replayed recordings: samples that imply a hand faster than a human
// hand can move are the sensor's errors (depth from the surface behind the wrist), not motion.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace hri::hands {

// Peak hand speeds in human reaching are about 1.5-2.5 m/s (fast aimed movements, e.g.
// Flash & Hogan 1985; ISO 13855 assumes 1.6-2 m/s for hand approach), so 3 m/s is above any
// motion a seated person makes and below the recordings' depth jumps (4-7 m/s).
inline constexpr double kMaxReplayHandSpeedMps = 3.0;
// A jump that comes back to where the hand was within this time is an excursion of the sensor.
inline constexpr double kMaxReplayExcursionS = 0.5;

// Gates p (at times t, increasing) in place, in two passes:
//  1. excursions: a step faster than max_speed whose samples come back (with another step faster
//     than max_speed) within max_excursion_s to a point reachable from the sample before the
//     first jump at max_speed: the samples in between are gated;
//  2. speed from the last accepted sample: a sample farther than max_speed x (elapsed time) from
//     the last accepted one is gated (a lasting jump becomes a ramp at max_speed).
// Gated samples are filled by linear interpolation in time between the accepted samples around
// them (held at the ends). Returns how many were gated. The first sample is always accepted.
std::size_t gateImplausibleSpeeds(const std::vector<double>& t, std::vector<Eigen::Vector3d>& p,
                                  double max_speed = kMaxReplayHandSpeedMps,
                                  double max_excursion_s = kMaxReplayExcursionS);

}  // namespace hri::hands
