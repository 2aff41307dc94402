#pragma once
// Recorded hand trajectories (host-side data handling for training and evaluation).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace hri::prediction {

struct HandTrajectory {
  std::string name;                  // e.g. "Task1/Human2/trial1/right"
  std::string person;                // e.g. "Human2" ("" for csv)
  std::string task;                  // e.g. "Task1"
  std::vector<double> t;             // s, increasing
  std::vector<Eigen::Vector3d> p;    // m, raw samples (NaN where not detected)
  std::vector<unsigned char> valid;  // 0: the camera lost the wrist ("nan" in the file)
};

struct TrajectoryLoadResult {
  bool ok = false;
  std::string error;
  std::vector<HandTrajectory> trajectories;
};

// human-assembly layout: root/TaskN/HumanM/trialK.txt, 6 or 18 numbers per line (left wrist xyz,
// right wrist xyz, ...; "nan" marks a lost detection). Each wrist becomes one trajectory; time =
// index / rate_hz.
TrajectoryLoadResult loadHumanAssembly(const std::string& root, double rate_hz);
// csv: header "t,x,y,z" then one row per sample (seconds, metres), time strictly increasing.
TrajectoryLoadResult loadCsvTrajectory(const std::string& path);

// Linear interpolation of the raw samples at time t (false outside the recording or next to a
// missing sample).
bool interpolateRaw(const HandTrajectory& traj, double t, Eigen::Vector3d* out);

}  // namespace hri::prediction
