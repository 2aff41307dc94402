// The loop body of hri-executor (ExecutorLoop::cycle, as runSocketCan calls it) on loopback ports:
// after start-up, cycles that receive plans, command the drives and report status allocate
// nothing, with one shared interface and with separate host and arm buses.
#include "firmware/ports/linux/executor_loop.hpp"

#include <gtest/gtest.h>

#include <hri/transport/host_plan_link.hpp>
#include "hil/armsim/simulated_arm.hpp"
#include "hil/bus/loopback_bus.hpp"
#include "hil/harness/scripted_planner.hpp"
#include "support/allocation_counter.hpp"

namespace hri::firmware::linux_port {
namespace {

JointVector home() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  return q;
}

struct Rig {
  explicit Rig(bool shared)
      : host_bus("host0"),
        arm_bus("arm0"),
        host_side(host_bus.addPort()),
        exec_host(host_bus.addPort()),
        exec_arm(shared ? exec_host : arm_bus.addPort()),
        arm_side(shared ? host_bus.addPort() : arm_bus.addPort()),
        link(host_side, transport::HostPlanLinkConfig{}) {
    harness::ScriptedPlannerConfig pc;
    JointVector away;
    away << 0.6, 0.2, -0.4, -1.4, 0.5, 2.2, 0.2;
    pc.waypoints = {home(), away};
    pc.t0_us = now + 200000;
    planner = std::make_unique<harness::ScriptedPlanner>(pc);
    armsim::ArmModel m;
    m.q0 = home();
    arm.init(m, arm_side, now);
    EXPECT_TRUE(loop.init(ExecutorNodeConfig{}, exec_host, shared ? nullptr : &exec_arm, now));
  }
  // One 4 ms period: host (plans every 100 ms once the drives are enabled), executor, drives.
  void tick() {
    host_bus.setTime(now);
    arm_bus.setTime(now);
    link.poll();
    if (link.drivesEnabled() && now >= next_plan) {
      transport::PlanRequest req{now, now + 12000, link.ackedPlan()};
      JointPlan p;
      if (planner->nextPlan(req, p)) link.sendPlan(p);
      next_plan = now + 100000;
    }
    loop.cycle(now);
    arm.process(now);
    now += 4000;
  }
  std::uint64_t now = 1000000;
  std::uint64_t next_plan = 0;
  bus::LoopbackBus host_bus, arm_bus;
  bus::LoopbackBus::Port& host_side;
  bus::LoopbackBus::Port& exec_host;
  bus::CanBus& exec_arm;
  bus::LoopbackBus::Port& arm_side;
  transport::HostPlanLink link;
  std::unique_ptr<harness::ScriptedPlanner> planner;
  armsim::SimulatedArm arm;
  ExecutorLoop loop;
};

void expectHeapFreeAfterStartUp(bool shared) {
  Rig rig(shared);
  for (int i = 0; i < 500; ++i) rig.tick();  // start-up: NMT, CiA 402 enable, first plans
  ASSERT_TRUE(rig.link.drivesEnabled());
  const std::uint32_t accepted = rig.loop.node().executor().counters().accepted;
  ASSERT_GT(accepted, 0u);
  std::size_t allocations = 0;
  {
    hri::test::ScopedAllocationCounter counter;
    for (int i = 0; i < 1000; ++i) rig.tick();  // 4 s: 40 plans
    allocations = counter.count().allocations;
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(rig.loop.node().executor().counters().accepted, accepted + 35);
  EXPECT_EQ(rig.loop.node().counters().plans_rejected, 0u);
  EXPECT_EQ(rig.loop.sendErrors(), 0u);
}

TEST(ExecutorLoop, SeparateBusesAllocateNothingAfterStartUp) {
  expectHeapFreeAfterStartUp(false);
}
TEST(ExecutorLoop, SharedBusAllocatesNothingAfterStartUp) {
  expectHeapFreeAfterStartUp(true);
}

}  // namespace
}  // namespace hri::firmware::linux_port
