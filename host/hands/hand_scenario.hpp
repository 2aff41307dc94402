#pragma once
// Simulated human hands: scripted scenarios and replays of recorded motion, the truth the safety
// figures are measured against. The planner never sees a scenario directly: only camera frames
// (hands/scenario_camera.hpp, hands/synthetic_camera.hpp) through the planning pipeline.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "hands/ha_replay.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri::hands {

// Where the task happens, in the robot's base frame (from the pick and place poses' FK).
struct Workspace {
  Eigen::Vector3d pick = Eigen::Vector3d::Zero();    // end effector at the pick pose
  Eigen::Vector3d place = Eigen::Vector3d::Zero();   // ... at the place pose
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();  // ... halfway (joint space)
};
Workspace workspaceOf(const robot::RobotKinematics& kin, const robot::JointVector& pick_pose,
                      const robot::JointVector& place_pose);

class HandScenario {
 public:
  virtual ~HandScenario() = default;
  // The hand's centre at time t; false when no hand is in the scene.
  virtual bool position(double t, Eigen::Vector3d& p) const = 0;
  virtual std::string name() const = 0;
  // Recorded samples replaced because they implied an impossible hand speed (replays only).
  virtual std::size_t gatedSamples() const { return 0; }
};

// A hand moving through waypoints: at each, it arrives at `t` and may hold; between, it moves in
// straight lines at constant speed. Before the first waypoint it is at the first one (it was in
// the scene before the arm started), unless it appears only at appear_t.
struct Waypoint {
  double t;
  Eigen::Vector3d p;
};
class ScriptedHand : public HandScenario {
 public:
  ScriptedHand(std::string name, std::vector<Waypoint> waypoints, double appear_t = -1e9)
      : name_(std::move(name)), w_(std::move(waypoints)), appear_t_(appear_t) {}
  bool position(double t, Eigen::Vector3d& p) const override;
  std::string name() const override { return name_; }

 private:
  std::string name_;
  std::vector<Waypoint> w_;
  double appear_t_;
};

// A recorded trajectory (t, p) replayed with linear interpolation, absent outside its time span.
class ReplayHand : public HandScenario {
 public:
  ReplayHand(std::string name, std::vector<double> t, std::vector<Eigen::Vector3d> p,
             std::size_t gated_samples = 0)
      : name_(std::move(name)), t_(std::move(t)), p_(std::move(p)), gated_(gated_samples) {}
  bool position(double t, Eigen::Vector3d& p) const override;
  std::string name() const override { return name_; }
  std::size_t gatedSamples() const override { return gated_; }
  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  // A human-assembly replay: where it came from (a recorded arm replays its other keypoints
  // with the same placement and time base); null for CSV and VR replays.
  const HumanAssemblySource* humanAssemblySource() const {
    return ha_.path.empty() ? nullptr : &ha_;
  }
  void setHumanAssemblySource(HumanAssemblySource s) { ha_ = std::move(s); }

 private:
  std::string name_;
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> p_;
  std::size_t gated_;
  HumanAssemblySource ha_;
};

// Names accepted by makeScenario (besides "replay:<file>").
// Experiment 1's standard scenario: the hand passes in front of the moving arm, across its path
// (docs/results.md says why not reach-across, whose hand parks on the path and blocks it).
inline constexpr const char* kExperiment1Scenario = "pass-by";
const std::vector<std::string>& scenarioNames();

struct ScenarioOptions {
  unsigned seed = 0;            // 0: the nominal script; otherwise randomised start, offsets, speed
  double max_hand_speed = 1.5;  // m/s, upper end of the randomised speeds
};

// "none", "reach-across", "pass-by", "hover", "intrusion", "replay" (the shipped human-assembly
// trial), "replay:<file>" (human-assembly text file or t,x,y,z CSV), "replay-vr:<file>[#trial]"
// (a VR pick-and-place file, hands/vr_replay.hpp; without #trial the seed picks one). nullptr +
// error if unknown or unreadable.
std::unique_ptr<HandScenario> makeScenario(const std::string& name, const Workspace& ws,
                                           const ScenarioOptions& options, std::string& error);

}  // namespace hri::hands
