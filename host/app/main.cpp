// hri: the host command-line tool. `hri <command> --help` for each command's flags.
#include <cstdio>
#include <cstring>
#include <string>

#include "app/behaviours_option.hpp"
#include "app/command.hpp"
#include "cli/guarded_main.hpp"

namespace hri::app {
// One line per subcommand, defined in <name>_command.cpp.
int runQp(int argc, char** argv);
int runBehaviours(int argc, char** argv);
int runSim(int argc, char** argv);
int runExperiment1(int argc, char** argv);
int runCampaign(int argc, char** argv);
int runSweep(int argc, char** argv);
int runRobot(int argc, char** argv);
int runCanBudget(int argc, char** argv);
int runRun(int argc, char** argv);
int runPerceive(int argc, char** argv);
int runRenderScene(int argc, char** argv);
int runPredictEval(int argc, char** argv);
int runStudy(int argc, char** argv);
}  // namespace hri::app

namespace {
using hri::app::Command;
// In data-flow order: camera -> hand -> prediction -> planning -> simulation -> wire.
constexpr Command kCommands[] = {
    {"render-scene", "synthetic RGB-D sequence with ground truth (hri render-scene --out DIR)",
     hri::app::runRenderScene},
    {"perceive", "hand position from an RGB-D sequence (hri perceive --tum DIR --calib FILE)",
     hri::app::runPerceive},
    {"predict-eval", "score hand-motion predictors on recorded trajectories (ADE/FDE/p95 in mm)",
     hri::app::runPredictEval},
    {"robot", "load an arm (URDF; default Panda): joints, limits, capsules, FK, clearance",
     hri::app::runRobot},
    {"qp", "solve QP files with our active-set solver (hri qp solve PATH... [--warm])",
     hri::app::runQp},
    {"behaviours", "list the behaviour presets B1-B4", hri::app::runBehaviours},
    {"sim", "closed-loop simulation: simulated arm and human, Algorithm-1 planner",
     hri::app::runSim},
    {"experiment1", "the four behaviours on the standard scenario (paper's Experiment 1)",
     hri::app::runExperiment1},
    {"campaign", "randomised passive-safety campaign (all behaviours, many seeds)",
     hri::app::runCampaign},
    {"sweep", "design sweep over (v_max, d_max): a campaign per cell, heatmaps (--vmax LO:HI:N)",
     hri::app::runSweep},
    {"can-budget", "worst-case CAN load of the drive buses ([--rate HZ] [--fd] [--buses K])",
     hri::app::runCanBudget},
    {"run", "the real loop over CAN: planner -> hri-executor -> drives (hri run --bus IF|loopback)",
     hri::app::runRun},
    {"study", "Experiment 2 user study: plan, serve the questionnaires, analyse, simulate",
     hri::app::runStudy},
};

void usage(std::FILE* out) {
  std::fprintf(out, "usage: hri [--behaviours FILE] <command> [flags]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-14s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\n--behaviours FILE  behaviour presets from FILE instead of the built-in ones\n"
               "                   (format: share/hri-motion/behaviours.toml), for any command;\n"
               "                   given before the command\n");
}
}  // namespace

namespace {
int dispatch(int argc, char** argv) {
  if (const int code = hri::app::applyBehavioursOption(argc, argv)) return code;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? hri::app::kExitBadInput : hri::app::kExitOk;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) {
      std::string name = std::string("hri ") + c.name;
      argv[1] = name.data();
      return c.run(argc - 1, argv + 1);
    }
  }
  std::fprintf(stderr, "hri: error: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return hri::app::kExitBadInput;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string program = argc >= 2 ? std::string("hri ") + argv[1] : "hri";
  return hri::cli::guardedMain(program.c_str(), [&] { return dispatch(argc, argv); });
}
