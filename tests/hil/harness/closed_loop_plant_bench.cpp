// The in-process closed loop (scripted planner -> plan frames -> executor 250 Hz -> CiA 402
// frames -> simulated drives) on the ideal drives and on --plant mujoco (MuJoCo at 1 kHz behind
// the drives): CPU time per simulated second (one iteration = 1 s of the loop, after start-up),
// and the tracking error max |q - q_ref| over the run (counter track_err_rad).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "hil/armsim/mujoco_joint_dynamics.hpp"
#include "hil/harness/closed_loop.hpp"
#include "hil/harness/scripted_planner.hpp"

namespace {

using namespace hri;

void BM_ClosedLoopSimulatedSecond(benchmark::State& state) {
  const bool mujoco = state.range(0) == 1;
  JointVector home, away;
  home << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  away << 0.6, 0.2, -0.4, -1.4, 0.5, 2.2, 0.2;
  harness::ScriptedPlannerConfig pc;
  pc.waypoints = {home, away};
  pc.t0_us = 1200000;
  harness::ScriptedPlanner planner(pc);
  armsim::MujocoJointDynamics physics;
  harness::ClosedLoopConfig lc;
  lc.arm.q0 = home;
  if (mujoco) {
    std::string error;
    if (!physics.init(plant::DrivenArmConfig{}, home, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    lc.dynamics = &physics;
  }
  harness::ClosedLoop loop(lc, planner);
  loop.runFor(1500000);  // start-up: drives enabled, first plans
  double err = 0;
  for (auto _ : state) {
    const std::uint64_t end = loop.now() + 1000000;
    while (loop.now() < end) {
      loop.tick();
      const auto& out = loop.node().lastOutput();
      if (out.mode == firmware::ExecutorMode::kTracking) {
        err = std::fmax(err, (loop.arm().positions() - out.reference.q).cwiseAbs().maxCoeff());
      }
    }
  }
  state.counters["track_err_rad"] = err;
  state.counters["accepted"] = loop.node().executor().counters().accepted;
}
BENCHMARK(BM_ClosedLoopSimulatedSecond)
    ->ArgName("mujoco")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
