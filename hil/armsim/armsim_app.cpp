#include "hil/armsim/armsim_app.hpp"

#include <sched.h>
#include <time.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <vector>

#include <hri/transport/socketcan_bus.hpp>

#include "hil/armsim/simulated_arm.hpp"
#ifdef HRI_ARMSIM_HAS_MUJOCO
#include "hil/armsim/mujoco_joint_dynamics.hpp"
#endif
#include "cli/parse_flags.hpp"
#include "cli/range_validator.hpp"

namespace hri::armsim {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void onStopSignal(int) {
  g_stop = 1;
}

std::uint64_t nowUs() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u +
         static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

int runArmsimMain(int argc, char** argv) {
  CLI::App app{"hri-armsim: simulated CiA 402 joint drives on a SocketCAN interface", "hri-armsim"};
  std::string ifname;
  int joints = kNumJoints;
  double rate_hz = 2000, duration_s = 0, fault_at_s = -1;
  int fault_joint = -1, silent_joint = -1, rt_priority = 0;
  double silent_at_s = -1;
  app.add_option("--bus", ifname, "SocketCAN interface (e.g. vcan0)")->required();
  app.add_option("--joints", joints, "number of drives (nodes 1..joints)")
      ->check(hri::cli::inRange(1, 7));
  app.add_option("--rate", rate_hz, "simulation / polling rate in Hz")
      ->check(hri::cli::inRange(10.0, 20000.0));
  app.add_option("--duration", duration_s, "stop after this many seconds (0: forever)")
      ->check(hri::cli::inRange(0.0, 1e7));
  app.add_option("--fault-joint", fault_joint, "joint (0-based) to fault")
      ->check(hri::cli::inRange(0, 6));
  app.add_option("--fault-at", fault_at_s, "seconds after start to inject the fault")
      ->check(hri::cli::inRange(0.0, 1e7));
  app.add_option("--silent-joint", silent_joint, "joint (0-based) that stops answering")
      ->check(hri::cli::inRange(0, 6));
  app.add_option("--silent-at", silent_at_s, "seconds after start when it stops answering")
      ->check(hri::cli::inRange(0.0, 1e7));
  std::vector<double> q0{0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8};
  app.add_option("--q0", q0, "initial joint positions, rad (7 values)")
      ->expected(kNumJoints)
      ->check(hri::cli::inRange(-10.0, 10.0));
  app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority (0: normal scheduling)")
      ->check(hri::cli::inRange(0, 99));
  std::string plant_name = "ideal", feedforward_name = "model";
  app.add_option("--plant", plant_name,
                 "what moves the joints: ideal (each drive's servo model) or mujoco (the Panda "
                 "in MuJoCo behind the drives' velocity loops)")
      ->check(CLI::IsMember({"ideal", "mujoco"}));
  app.add_option("--drive-feedforward", feedforward_name,
                 "with --plant mujoco: the velocity loops' acceleration feed-forward "
                 "(none|command|model)")
      ->check(CLI::IsMember({"none", "command", "model"}));
  if (auto code = hri::cli::parseOrExit(app, argc, argv)) return *code;
#ifndef HRI_ARMSIM_HAS_MUJOCO
  if (plant_name == "mujoco") {
    std::fprintf(stderr, "hri-armsim: --plant mujoco: this build has no MuJoCo\n");
    return 2;
  }
#endif
  bus::SocketCanBus bus;
  std::string error;
  if (!bus.open(ifname, false, &error)) {
    std::fprintf(stderr, "hri-armsim: %s\n", error.c_str());
    return 1;
  }
  if (rt_priority > 0) {
    sched_param sp{};
    sp.sched_priority = rt_priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
      std::printf("hri-armsim: SCHED_FIFO not permitted: running with normal scheduling\n");
    }
  }
  ArmModel model;
  model.joints = joints;
  for (int j = 0; j < kNumJoints; ++j) model.q0[j] = q0[j];
  JointDynamics* dynamics = nullptr;
#ifdef HRI_ARMSIM_HAS_MUJOCO
  MujocoJointDynamics mujoco;
  if (plant_name == "mujoco") {
    plant::DrivenArmConfig pc;
    plant::parseDriveFeedforward(feedforward_name, pc.acceleration_feedforward);
    if (!mujoco.init(pc, model.q0, error)) {
      std::fprintf(stderr, "hri-armsim: --plant mujoco: %s\n", error.c_str());
      return 2;
    }
    dynamics = &mujoco;
  }
#endif
  SimulatedArm arm;
  const std::uint64_t start = nowUs();
  arm.init(model, bus, start, dynamics);
  const auto poll_us = static_cast<std::int64_t>(1e6 / rate_hz);
  bool faulted = false, silenced = false;
  std::uint64_t last_moving_us = 0;
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGINT, onStopSignal);
  std::printf("hri-armsim: %d drives on %s, plant %s\n", arm.joints(), ifname.c_str(),
              plant_name.c_str());
  std::fflush(stdout);
  while (g_stop == 0) {
    const std::uint64_t now = nowUs();
    if (duration_s > 0 && now - start > duration_s * 1e6) break;
    if (!faulted && fault_joint >= 0 && fault_at_s >= 0 && now - start > fault_at_s * 1e6) {
      arm.drive(fault_joint).injectFault();
      faulted = true;
      std::printf("hri-armsim: drive fault injected on joint %d\n", fault_joint);
      std::fflush(stdout);
    }
    if (!silenced && silent_joint >= 0 && silent_at_s >= 0 && now - start > silent_at_s * 1e6) {
      arm.drive(silent_joint).setSilent(true);
      silenced = true;
      std::printf("hri-armsim: joint %d stops answering\n", silent_joint);
      std::fflush(stdout);
    }
    arm.process(now);
    if (arm.velocities().cwiseAbs().maxCoeff() > 1e-3) last_moving_us = now;
    timespec ts{0, static_cast<long>(poll_us * 1000)};
    ::nanosleep(&ts, nullptr);
  }
  // Final state, for the HIL checks: the arm's true velocities and every drive's CiA 402 state.
  std::printf("hri-armsim: done, send errors %llu, max |qd| %.3e rad/s, states",
              static_cast<unsigned long long>(arm.sendErrors()),
              arm.velocities().cwiseAbs().maxCoeff());
  for (int j = 0; j < arm.joints(); ++j) {  // "j1 switch on disabled, j2 ...": states have spaces
    std::printf("%s j%d %s", j == 0 ? "" : ",", j + 1, canopen::toString(arm.drive(j).state()));
  }
  std::printf("\nhri-armsim: last moving (|qd| > 1e-3 rad/s) at monotonic %.3f s, now %.3f s\n",
              last_moving_us * 1e-6, nowUs() * 1e-6);
  return 0;
}

}  // namespace hri::armsim
