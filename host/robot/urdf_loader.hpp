#pragma once
// Loads a serial arm (n <= kMaxJoints moving joints) from a URDF file with Debian's urdfdom:
// joints, limits and collision capsules. Set-up code (uses the heap); errors come back as a message
// naming the file and the element that is wrong, never as an exception.
//
// Conventions on top of plain URDF (see docs/robot.md):
// - <collision><geometry><cylinder radius length/> is a capsule: the cylinder's axis segment (along
//   its local z, length long) swept by a ball of that radius (hemispherical caps included).
//   <sphere radius/> is a sphere. Boxes and meshes are rejected.
// - URDF has no acceleration or jerk limits: each moving joint carries them in a child element
//   <hri_limits acceleration="..." jerk="..."/> (urdfdom ignores it; we read it with tinyxml2).
// - Fixed joints are folded into the next moving joint's origin (or into the tool frame after
//   the last one); shapes of links attached by fixed joints go to the moving link they ride on.
#include <string>

#include "robot/robot_description.hpp"

namespace hri::robot {

struct UrdfLoadOptions {
  std::string base_link;  // empty: the URDF root link
  std::string tip_link;   // empty: the only leaf link below the base (an error if there are more)
  // Moving joints that branch off the base-tip chain (e.g. gripper fingers): an error by default;
  // when true they are skipped together with the shapes of the links below them.
  bool ignore_moving_side_branches = false;
};

// Not thread-safe: urdfdom reports through console_bridge's global output handler, which is
// swapped for the duration of a load to capture its messages. Load at set-up, from one thread.
//
// On failure returns false and sets *error to "<source>: <what>", e.g.
// "arm.urdf: joint 'j3': no <hri_limits acceleration=...>". `out` is only written on success.
bool loadUrdfFile(const std::string& path, RobotDescription& out, std::string* error,
                  const UrdfLoadOptions& options = {});
bool loadUrdfString(const std::string& xml, RobotDescription& out, std::string* error,
                    const UrdfLoadOptions& options = {},
                    const std::string& source_name = "<urdf string>");

}  // namespace hri::robot
