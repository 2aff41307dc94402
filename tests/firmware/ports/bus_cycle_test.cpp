// hri-executor's SocketCAN loop body (runBusCycle) on loopback buses with simulated drives: it
// starts the drives, plays a plan sent as frames, and allocates nothing after start-up (the
// loop of the real program, minus the socket system calls).
#include "firmware/ports/linux/bus_cycle.hpp"

#include <gtest/gtest.h>

#include <hri/protocol/plan_codec.hpp>

#include "firmware/core/test_plans.hpp"
#include "hil/armsim/simulated_arm.hpp"
#include "hil/bus/loopback_bus.hpp"
#include "support/allocation_counter.hpp"

namespace hri::firmware::linux_port {
namespace {

constexpr std::uint64_t kPeriodUs = 4000;

JointVector home() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  return q;
}

// shared = true: plans and drives on one interface (hri-executor --host-bus X --arm-bus X).
struct Rig {
  explicit Rig(bool shared_bus)
      : shared(shared_bus),
        exec_host(host_bus.addPort()),
        planner_port(host_bus.addPort()),
        exec_arm(arm_bus.addPort()),
        drives_port(shared ? host_bus.addPort() : arm_bus.addPort()) {
    armsim::ArmModel model;
    model.q0 = home();
    arm.init(model, drives_port, now);
    node.init(ExecutorNodeConfig{}, now);
  }
  std::uint32_t cycle() {
    host_bus.setTime(now);
    arm_bus.setTime(now);
    const std::uint32_t errors =
        runBusCycle(node, exec_host, shared ? nullptr : &exec_arm, now, queues);
    arm.process(now);
    now += kPeriodUs;
    return errors;
  }
  void sendPlan(const JointPlan& p) {
    ASSERT_EQ(protocol::encodePlan(p, protocol::FrameFormat::kClassic, 0, frames),
              protocol::EncodeStatus::kOk);
    for (std::size_t i = 0; i < frames.count; ++i) {
      ASSERT_EQ(planner_port.send(frames.frames[i]), bus::BusStatus::kOk);
    }
  }

  bool shared;
  std::uint64_t now = 1000000;
  bus::LoopbackBus host_bus{"host"};
  bus::LoopbackBus arm_bus{"arm"};
  bus::LoopbackBus::Port& exec_host;
  bus::LoopbackBus::Port& planner_port;
  bus::LoopbackBus::Port& exec_arm;
  bus::LoopbackBus::Port& drives_port;
  armsim::SimulatedArm arm;
  ExecutorNode node;
  BusCycleQueues queues;
  protocol::PlanFrames frames;
};

void playsAPlanWithoutAllocating(bool shared) {
  Rig rig(shared);
  std::uint32_t errors = 0;
  for (int i = 0; i < 125; ++i) errors += rig.cycle();  // 0.5 s: NMT, CiA 402 enable
  ASSERT_TRUE(rig.node.drives().allEnabled());

  const JointPlan plan =
      test::restEndingPlan(1, rig.now + 20000, rig.node.drives().positions(), 1.0);
  rig.sendPlan(plan);
  std::size_t allocations = 0;
  bool tracked = false;
  for (int i = 0; i < 400; ++i) {  // 1.6 s: the 1 s plan and rest
    hri::test::ScopedAllocationCounter counter;
    errors += rig.cycle();
    allocations += counter.count().allocations;
    tracked |= rig.node.lastOutput().mode == ExecutorMode::kTracking;
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(errors, 0u);
  EXPECT_EQ(rig.node.lastVerdict(), PlanVerdict::kAccepted);
  EXPECT_TRUE(tracked);
  EXPECT_EQ(rig.node.executor().mode(), ExecutorMode::kHolding);
  EXPECT_EQ(rig.node.executor().counters().plans_completed, 1u);
  // Every joint moves 0.16 rad (0.2 s at 1 rad/s², cruise at 0.2 rad/s, brake): the drives
  // followed.
  EXPECT_GT((rig.arm.positions() - home()).cwiseAbs().minCoeff(), 0.1);
  EXPECT_LT(rig.arm.velocities().cwiseAbs().maxCoeff(), 1e-3);
}

TEST(BusCycle, SeparateBusesPlayAPlanWithoutAllocating) {
  playsAPlanWithoutAllocating(false);
}

TEST(BusCycle, OneSharedBusPlaysAPlanWithoutAllocating) {
  playsAPlanWithoutAllocating(true);
}

}  // namespace
}  // namespace hri::firmware::linux_port
