#pragma once
// VR pick-and-place recordings (../shared/data/vr-pick-place: "trial,t,x,y,z", gzip or plain, the
// right controller in Unity's world frame: y up, left-handed axes) replayed as the hand of a run.
// One trial is placed in the robot's workspace the way the human-assembly replays are: the
// person faces the robot across the table (Unity forward +z -> robot -x, Unity right +x -> robot
// +y, Unity up +y -> robot +z: a reflection, which turns the left-handed frame right-handed), and
// the trial's mean position goes 0.25 m in front of the middle of the robot's path, 5 cm above it.
// The motion itself (reaches, carrying, the person walking) is kept unscaled; the whole trial is
// then moved up so that no sample is below kVrMinHeightM over the table top (the robot's base
// plane), and away from the robot so that none is nearer than kVrMinFrontM in front of the base
// (a walking person's hand would otherwise pass through the table and the robot's base column).
// The first sample is also held for kVrLeadInS before t = 0 (a hand does not appear from nowhere).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hands/hand_scenario.hpp"

namespace hri::hands {

inline constexpr double kVrMinHeightM = 0.05;
inline constexpr double kVrLeadInS = 2.0;     // the first sample held this long before t = 0
inline constexpr double kVrMinFrontM = 0.30;  // clear of the base column and shoulder

// Unity world -> robot base frame, before the placement.
Eigen::Vector3d vrToRobotAxes(const Eigen::Vector3d& unity);

// Loads trial `trial` of `path` (0: the trial picked by `seed`, the first one for seed 0) into
// robot-frame samples (t from 0). The file is read by prediction::loadVrPickPlace (the reader of
// hri predict-eval and the trainer); a nan row is a gap. `chosen` is the trial loaded. false +
// error naming the file and line: unreadable, wrong header, not finite, time not increasing
// within a trial, millimetres, a folder, no such trial.
bool loadVrReplay(const std::string& path, int trial, unsigned seed, const Workspace& ws,
                  std::vector<double>& t, std::vector<Eigen::Vector3d>& p, int& chosen,
                  std::string& error);

}  // namespace hri::hands
