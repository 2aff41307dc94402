// hri behaviours: the presets B1-B4 (host/config/behaviours.toml, or hri --behaviours FILE) and
// what they set in the MPC.
#include <cstdio>

#include "app/cli_parse.hpp"
#include "planning/behaviour.hpp"
#include "robot/panda.hpp"

namespace hri::app {

int runBehaviours(int argc, char** argv) {
  CLI::App cli{"List the behaviour presets (paper, Table 'Behavioral conditions')",
               "hri behaviours"};
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  const planning::BehaviourTable& t = planning::activeBehaviours();
  if (t.presets.empty()) {
    std::fprintf(stderr, "hri behaviours: error: built-in behaviours.toml did not parse\n");
    return kExitFailed;
  }
  std::printf("presets: %s\n", t.source.c_str());
  planning::JointVector vel;
  for (int j = 0; j < 7; ++j) vel[j] = robot::panda::kVelocity[j];
  std::printf("%-4s %-32s %8s %8s %10s %14s\n", "id", "name", "v_max", "d_max", "d_safe",
              "qdot_max");
  std::printf("%-4s %-32s %8s %8s %10s %14s\n", "", "", "(m/s)", "(m)", "(m)", "(rad/s, j1)");
  for (const planning::Behaviour& b : t.presets) {
    const planning::BehaviourBounds bb = planning::boundsFor(b, t.mapping, vel);
    std::printf("%-4s %-32s %8.2f %8.2f %10.3f %14.2f\n", b.id.c_str(), b.name.c_str(), b.v_max,
                b.d_max, bb.d_safe, bb.joint_velocity[0]);
  }
  std::printf("custom: hri sim --vmax V --dmax D\n");
  return kExitOk;
}

}  // namespace hri::app
