#pragma once
// The human-assembly recordings (camera frame, 15 Hz) as the simulator replays them: how one
// keypoint's samples are cleaned and how the camera frame is mapped into the workspace. The hand
// replay (hands/hand_scenario.cpp) and the recorded arm (human/recorded_arm.hpp) share both, so
// the recorded wrist is exactly the replayed hand.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace hri::hands {

inline constexpr double kHumanAssemblyRateHz = 15.0;
// Columns of a human-assembly row: [left wrist, right wrist, left elbow, right elbow, left
// shoulder, right shoulder] xyz; the repo's copy keeps the first 6. The replay follows the right
// arm.
inline constexpr int kRightWristColumn = 3;
inline constexpr int kRightElbowColumn = 9;
inline constexpr int kRightShoulderColumn = 15;
inline constexpr int kFullArmColumns = 18;

// One row of a recording: numbers separated by spaces or commas into `v` (cleared first); "nan"
// is a number (the recordings mark a lost detection that way). false if a token is not a number.
bool parseRecordingRow(std::string line, std::vector<double>& v);

// Cleans one keypoint's samples p (camera frame, at times t) in place: the centred per-axis
// median of 5 frames (removes jumps of up to 2 frames: depth read from the surface behind the
// joint), then the speed gate (hands/replay_speed_gate.hpp). Returns the samples the gate
// replaced.
std::size_t cleanRecordedKeypoint(const std::vector<double>& t, std::vector<Eigen::Vector3d>& p);

// Camera frame -> robot frame (docs/simulation.md): depth along -x, image right along -y, image
// down along -z, the cleaned right wrist's mean placed at `anchor` (0.25 m in front of the middle
// of the robot's path, 5 cm above it).
struct RecordingPlacement {
  Eigen::Vector3d camera_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  Eigen::Vector3d toRobot(const Eigen::Vector3d& c) const {
    const Eigen::Vector3d d = c - camera_mean;
    return anchor + Eigen::Vector3d(-d.z(), -d.x(), -d.y());
  }
};

// What a human-assembly hand replay was made from, for the recorded arm: the file, its columns,
// the placement, and the scenario time of recorded frame 0 (frame k is at frame0_t + k / 15 s).
struct HumanAssemblySource {
  std::string path;
  int columns = 0;
  RecordingPlacement placement;
  double frame0_t = 0.0;
};

}  // namespace hri::hands
