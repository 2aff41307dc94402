// Jitter of the executor loop (absolute deadlines) at the default 250 Hz on the loopback bus,
// with the in-process drives and scripted planner: wake-up latency p50 / p99 / max in µs.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "firmware/ports/linux/periodic_loop.hpp"
#include "hil/harness/closed_loop.hpp"
#include "hil/harness/scripted_planner.hpp"

namespace {

void BM_ExecutorLoopJitter(benchmark::State& state) {
  using namespace hri;
  // HRI_LOOP_CYCLES overrides the short default of the ctest smoke run (2500 cycles = 10 s).
  const char* env = std::getenv("HRI_LOOP_CYCLES");
  const auto cycles = env ? std::strtoull(env, nullptr, 10) : 25ull;
  // SCHED_FIFO when permitted; no mlockall (a low RLIMIT_MEMLOCK would make later allocations
  // fail).
  hri::firmware::linux_port::configureRealtime(false, 80);
  for (auto _ : state) {
    JointVector home;
    home << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
    harness::ScriptedPlannerConfig pc;
    pc.waypoints = {home, home + JointVector::Constant(0.3)};
    pc.t0_us = 1200000;
    harness::ScriptedPlanner planner(pc);
    harness::ClosedLoopConfig lc;
    lc.arm.q0 = home;
    harness::ClosedLoop loop(lc, planner);
    const auto stats = hri::firmware::linux_port::runPeriodic(4000, cycles, [&](std::uint64_t) {
      loop.tick();
      return true;
    });
    state.counters["p50_us"] = stats.percentileUs(50);
    state.counters["p99_us"] = stats.percentileUs(99);
    state.counters["max_us"] = stats.maxUs();
    state.counters["misses"] = static_cast<double>(stats.misses());
  }
}
BENCHMARK(BM_ExecutorLoopJitter)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
