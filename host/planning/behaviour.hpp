#pragma once
// Behaviours: the pair (v_max, d_max) that selects how the robot moves around people (paper,
// "Behavior Parameterization"), the four presets B1-B4, and what they mean for the MPC.
#include <optional>
#include <string>
#include <vector>

#include "planning/joint_trajectory.hpp"

namespace hri::planning {

struct Behaviour {
  std::string id;      // "B1" ... or "custom"
  std::string name;    // "Reactive and cautious"
  double v_max = 0.0;  // m/s
  double d_max = 0.0;  // m
};

// Accepted ranges of the [mapping] keys, (0, max]: both scale a safety bound (docs/behaviours.md).
inline constexpr double kMaxJointSpeedPerEeSpeed = 10.0;  // rad/s per m/s
inline constexpr double kMaxDSafePerDMax = 10.0;

struct BehaviourMapping {
  double joint_speed_per_ee_speed = 1.5;  // rad/s per m/s
  double d_safe_per_d_max = 1.0;
};

struct BehaviourTable {
  BehaviourMapping mapping;
  std::vector<Behaviour> presets;
  std::string source;  // where the table came from (file name, or the built-in one)
  const Behaviour* find(const std::string& id) const;
};

// Parses the TOML text of host/config/behaviours.toml; error names the source and the key.
std::optional<BehaviourTable> parseBehaviours(const std::string& toml_text,
                                              const std::string& source, std::string& error);
// The table compiled into the binary from host/config/behaviours.toml.
const BehaviourTable& builtinBehaviours();
// Reads a behaviours file (the format of host/config/behaviours.toml, at most 1 MiB) and parses
// it with the same checks; error names the file and the key.
std::optional<BehaviourTable> loadBehavioursFile(const std::string& path, std::string& error);
// The presets the programs use: those given to setActiveBehaviours (hri --behaviours FILE),
// otherwise the built-in ones. Set once at start-up, before any use.
const BehaviourTable& activeBehaviours();
void setActiveBehaviours(BehaviourTable table);
// Checks v_max, d_max: finite, positive, below sane caps (v_max ≤ 2 m/s: ISO/TS 15066's
// collaborative range; d_max ≤ 1 m).
bool validateBehaviour(const Behaviour& b, std::string& error);

// What a behaviour sets in the MPC.
struct BehaviourBounds {
  JointVector joint_velocity;  // symmetric bound, ≤ the arm's limits
  double ee_speed = 0.0;       // m/s
  double d_safe = 0.0;         // m
};
BehaviourBounds boundsFor(const Behaviour& b, const BehaviourMapping& mapping,
                          const JointVector& arm_velocity_limits);

}  // namespace hri::planning
