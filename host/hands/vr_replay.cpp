#include "hands/vr_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "prediction/trajectory.hpp"

namespace hri::hands {

Eigen::Vector3d vrToRobotAxes(const Eigen::Vector3d& u) {
  return {-u.z(), u.x(), u.y()};
}

bool loadVrReplay(const std::string& path, int trial, unsigned seed, const Workspace& ws,
                  std::vector<double>& t, std::vector<Eigen::Vector3d>& p, int& chosen,
                  std::string& error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = path + ": a folder; replay-vr takes one VR pick-and-place file (FILE[#trial])";
    return false;
  }
  // The recordings' own reader (header, numbers, time order per trial, units): the same checks
  // as hri predict-eval and the trainer.
  const prediction::TrajectoryLoadResult r = prediction::loadVrPickPlace(path);
  if (!r.ok) {
    error = r.error;
    return false;
  }
  // Trial number -> its samples; lost detections (nan rows) are gaps the replay bridges.
  std::map<int, std::pair<std::vector<double>, std::vector<Eigen::Vector3d>>> trials;
  for (const prediction::HandTrajectory& h : r.trajectories) {
    const int number = std::atoi(h.name.c_str() + h.name.rfind("/trial") + 6);  // loader's name
    auto& [tt, pp] = trials[number];
    for (std::size_t i = 0; i < h.t.size(); ++i) {
      if (!h.valid[i]) continue;
      tt.push_back(h.t[i]);
      pp.push_back(h.p[i]);
    }
  }
  if (trials.empty()) {
    error = path + ": no samples";
    return false;
  }
  if (trial <= 0) {  // seed 0: the first trial; otherwise one picked by the seed
    auto it = trials.begin();
    std::advance(it, seed == 0 ? 0 : static_cast<long>(seed % trials.size()));
    trial = it->first;
  }
  const auto found = trials.find(trial);
  if (found == trials.end() || found->second.first.size() < 2) {
    error = path + ": no trial " + std::to_string(trial) + " with 2 or more samples";
    return false;
  }
  chosen = trial;
  const auto& [tt, pp] = found->second;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& u : pp) mean += vrToRobotAxes(u);
  mean /= static_cast<double>(pp.size());
  const Eigen::Vector3d anchor = ws.middle + Eigen::Vector3d(0.25, 0.0, 0.05);
  t.clear();
  p.clear();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9);
  for (std::size_t i = 0; i < tt.size(); ++i) {
    t.push_back(tt[i] - tt.front());
    p.push_back(anchor + vrToRobotAxes(pp[i]) - mean);
    low = low.cwiseMin(p.back());
  }
  // A standing, walking person's hand spans more than the table: it may not go through the table
  // top (z = 0, the robot's base plane) nor stand in the robot's base column.
  const Eigen::Vector3d lift(std::max(0.0, kVrMinFrontM - low.x()), 0.0,
                             std::max(0.0, kVrMinHeightM - low.z()));
  for (Eigen::Vector3d& q : p) q += lift;
  // The person was there before the trial's first sample: the hand holds it from kVrLeadInS
  // before, so the camera (and its warm-up) sees it before the first plan, as a real one would.
  t.insert(t.begin(), -kVrLeadInS);
  p.insert(p.begin(), p.front());
  return true;
}

}  // namespace hri::hands
