#include "firmware/ports/linux/periodic_loop.hpp"

#include <gtest/gtest.h>

#include "hil/harness/closed_loop.hpp"
#include "hil/harness/scripted_planner.hpp"
#include "support/allocation_counter.hpp"

namespace hri::firmware::linux_port {
namespace {

TEST(JitterStats, PercentilesFromTheHistogram) {
  JitterStats s;
  for (int i = 0; i < 100; ++i) s.add(i * 1000, i == 99);
  EXPECT_EQ(s.samples(), 100u);
  EXPECT_EQ(s.misses(), 1u);
  EXPECT_EQ(s.percentileUs(50), 49.0);
  EXPECT_EQ(s.percentileUs(99), 98.0);
  EXPECT_EQ(s.maxUs(), 99.0);
}

TEST(PeriodicLoop, RunsOnAbsoluteDeadlines) {
  int calls = 0;
  std::uint64_t first = 0, last = 0;
  const JitterStats s = runPeriodic(2000, 50, [&](std::uint64_t now) {
    if (calls++ == 0) first = now;
    last = now;
    return true;
  });
  EXPECT_EQ(calls, 50);
  EXPECT_EQ(s.samples(), 50u);
  // 49 periods of 2 ms: deadlines are absolute, so the loop never runs early. The first call
  // may itself be late (a loaded machine: 1.04 ms once), which shortens last - first by as much;
  // the largest lateness the loop measured bounds that. The upper bound is generous because the
  // shared CI machine can stall a process for 100 ms.
  EXPECT_GE(last - first + static_cast<std::uint64_t>(s.maxUs()) + 1u, 49u * 2000u);
  EXPECT_LT(last - first, 49u * 2000u + 2000000u);
}

TEST(PeriodicLoop, StopsWhenTheBodySaysSo) {
  int calls = 0;
  runPeriodic(1000, 0, [&](std::uint64_t) { return ++calls < 5; });
  EXPECT_EQ(calls, 5);
}

TEST(PeriodicLoop, ExecutorLoopAllocatesNothingAfterStartUp) {
  harness::ScriptedPlannerConfig pc;
  JointVector home;
  home << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  pc.waypoints = {home, home + JointVector::Constant(0.2)};
  pc.t0_us = 1200000;
  harness::ScriptedPlanner planner(pc);
  harness::ClosedLoopConfig lc;
  lc.arm.q0 = home;
  harness::ClosedLoop loop(lc, planner);
  loop.runFor(1000000);  // start-up in test time
  std::size_t allocations = 0;
  runPeriodic(1000, 100, [&](std::uint64_t) {
    loop.hostBus().setTime(loop.now());
    loop.armBus().setTime(loop.now());
    hri::test::ScopedAllocationCounter counter;
    loop.executorCycle();
    allocations += counter.count().allocations;
    return true;
  });
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hri::firmware::linux_port
