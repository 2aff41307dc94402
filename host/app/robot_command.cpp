// hri robot [--urdf FILE] [--base L] [--tip L] [--q Q1,..,Qn] [--hand X,Y,Z [--hand-radius R]]:
// load an arm (default: the shipped Panda), print its joints, limits and collision model, the
// tool position at q and, given a hand position, the true clearance. A quick check of a URDF.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli_parse.hpp"
#include "robot/capsule_clearance.hpp"
#include "robot/panda.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/urdf_loader.hpp"

namespace hri::app {
namespace {

const char* typeName(robot::JointType t) {
  return t == robot::JointType::kRevolute ? "revolute" : "prismatic";
}

}  // namespace

int runRobot(int argc, char** argv) {
  CLI::App cli{"Load a robot model (URDF) and print joints, limits, collision model, FK",
               "hri robot"};
  std::string urdf;
  robot::UrdfLoadOptions options;
  std::vector<double> q_values;
  std::vector<double> hand_values;
  double hand_radius = 0.05;
  cli.add_option("--urdf", urdf, "URDF file (default: the shipped Panda)")
      ->check(CLI::ExistingFile);
  cli.add_option("--base", options.base_link, "base link (default: the URDF root)");
  cli.add_option("--tip", options.tip_link, "tip link (default: the only leaf)");
  cli.add_flag("--ignore-side-branches", options.ignore_moving_side_branches,
               "skip moving joints off the base-tip chain (e.g. gripper fingers)");
  cli.add_option("--q", q_values,
                 "joint positions, one per joint (default: Panda ready pose, "
                 "else mid-range)")
      ->delimiter(',')
      ->check(hri::cli::inRange(-100.0, 100.0));
  cli.add_option("--hand", hand_values, "hand centre X,Y,Z in the base frame (m)")
      ->delimiter(',')
      ->expected(3)
      ->check(hri::cli::inRange(-100.0, 100.0));
  cli.add_option("--hand-radius", hand_radius, "hand sphere radius (m)")
      ->check(hri::cli::nonNegative());
  if (auto code = parseOrExit(cli, argc, argv)) return *code;

  robot::RobotDescription d;
  std::string error;
  const bool loaded = urdf.empty() ? robot::panda::loadDescription(d, &error)
                                   : robot::loadUrdfFile(urdf, d, &error, options);
  robot::RobotKinematics kin;
  if (!loaded || !kin.init(d, &error)) {
    std::fprintf(stderr, "hri robot: error: %s\n", error.c_str());
    return kExitBadInput;
  }
  const int n = kin.jointCount();

  robot::JointVector q = robot::JointVector::Zero();
  if (!q_values.empty()) {
    if (static_cast<int>(q_values.size()) != n) {
      std::fprintf(stderr, "hri robot: error: --q has %zu values, the robot has %d joints\n",
                   q_values.size(), n);
      return kExitBadInput;
    }
    for (int i = 0; i < n; ++i) q[i] = q_values[i];
    if (!kin.isFinite(q)) {
      std::fprintf(stderr, "hri robot: error: --q has a non-finite value\n");
      return kExitBadInput;
    }
  } else if (urdf.empty()) {
    q = robot::panda::readyPose();
  } else {
    for (int i = 0; i < n; ++i) {
      const double lo = kin.limits().lower[i], hi = kin.limits().upper[i];
      q[i] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
    }
  }
  robot::HandShape hand;
  if (!hand_values.empty()) {
    const Eigen::Vector3d c(hand_values[0], hand_values[1], hand_values[2]);
    if (!c.allFinite()) {
      std::fprintf(stderr, "hri robot: error: --hand has a non-finite value\n");
      return kExitBadInput;
    }
    hand = robot::HandShape::sphere(c, hand_radius);
  }

  std::printf("robot '%s': %d joints, base '%s', tip '%s', source %s\n", d.name.c_str(), n,
              d.base_link.c_str(), d.tip_link.c_str(),
              urdf.empty() ? "embedded panda.urdf" : urdf.c_str());
  std::printf("%-16s %-9s %9s %9s %9s %9s %10s %9s\n", "joint", "type", "lower", "upper", "vel",
              "acc", "jerk", "q");
  bool inside = true;
  for (int i = 0; i < n; ++i) {
    const robot::JointDescription& j = d.joints[i];
    const bool ok = q[i] >= j.limits.lower && q[i] <= j.limits.upper;
    inside = inside && ok;
    std::printf("%-16s %-9s %9.4f %9.4f %9.4f %9.3f %10.1f %9.4f%s\n", j.name.c_str(),
                typeName(j.type), j.limits.lower, j.limits.upper, j.limits.velocity,
                j.limits.acceleration, j.limits.jerk, q[i], ok ? "" : "  OUTSIDE LIMITS");
  }
  std::printf("collision: %d capsules/spheres, %d vertices (capsule end points)\n",
              kin.capsuleCount(), kin.vertexCount());
  robot::CapsuleSet caps;
  kin.computeCapsules(q, caps);
  for (int i = 0; i < caps.count; ++i) {
    const robot::WorldCapsule& c = caps.capsule[i];
    std::printf("  capsule %2d  link %d (%s)  r %.3f  (%.4f %.4f %.4f) - (%.4f %.4f %.4f)\n", i,
                c.link, d.link_names[c.link].c_str(), c.radius, c.a.x(), c.a.y(), c.a.z(), c.b.x(),
                c.b.y(), c.b.z());
  }
  const robot::Frame tool = kin.endEffectorFrame(q);
  std::printf("tool at q: position (%.4f, %.4f, %.4f) m, z axis (%.3f, %.3f, %.3f)\n",
              tool.translation.x(), tool.translation.y(), tool.translation.z(), tool.rotation(0, 2),
              tool.rotation(1, 2), tool.rotation(2, 2));
  if (hand.count > 0) {
    const robot::Clearance c = robot::robotClearance(caps, hand);
    if (!c.ok()) {
      std::fprintf(stderr, "hri robot: error: clearance: %s\n", robot::toString(c.status));
      return kExitBadInput;
    }
    std::printf("clearance to hand sphere r %.3f: %.4f m (capsule %d, link %d)%s\n", hand.radius,
                c.distance, c.capsule, c.link, c.inContact() ? "  IN CONTACT" : "");
  }
  if (!inside) {
    std::printf("q is outside the joint limits\n");
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace hri::app
