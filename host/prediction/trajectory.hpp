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
// csv: header "t,x,y,z" then one row per sample (seconds, metres), time strictly increasing;
// a row "t,nan,nan,nan" is a lost detection (a gap).
TrajectoryLoadResult loadCsvTrajectory(const std::string& path);
// VR pick-and-place (data/vr-pick-place): a file or a folder of "<room>_<kind>_<person>.csv[.gz]"
// with header "trial,t,x,y,z"; every trial is one trajectory (person from the file name, task =
// "<room>_<kind>"), time strictly increasing within a trial. Reads gzip or plain text.
TrajectoryLoadResult loadVrPickPlace(const std::string& path);
// Format by name: "human-assembly", "csv", "vr-pick-place", or "auto" (a folder with TaskN/
// subfolders is human-assembly; a file or folder whose first header is "trial,t,x,y,z" is
// vr-pick-place; a "t,x,y,z" file is csv). rate_hz applies to human-assembly only.
TrajectoryLoadResult loadTrajectories(const std::string& path, const std::string& format,
                                      double rate_hz, std::string* detected_format = nullptr);

// Plausibility of units and timing (every loader runs it): positions beyond kMaxPositionM from
// the origin, or a median speed above kMaxMedianSpeedMps, look like millimetres; a median
// sampling step above kMaxMedianStepS looks like milliseconds (or a wrong --rate). `where` names
// the file for the message. Empty string when plausible.
inline constexpr double kMaxPositionM = 5.0;
inline constexpr double kMaxMedianSpeedMps = 10.0;
inline constexpr double kMaxMedianStepS = 0.2;
std::string checkUnits(const HandTrajectory& traj, const std::string& where);

// Linear interpolation of the raw samples at time t (false outside the recording or next to a
// missing sample).
bool interpolateRaw(const HandTrajectory& traj, double t, Eigen::Vector3d* out);

}  // namespace hri::prediction
