#pragma once
// ClosedLoop: host planner -> host bus -> ExecutorNode -> arm bus -> SimulatedArm, all in one
// process on two LoopbackBuses, stepped in test time (tick() = one executor period). The same
// object runs in real time in `hri-executor-loopback`.
#include <cstdint>
#include <memory>
#include <string>

#include <hri/transport/host_plan_link.hpp>
#include <hri/transport/plan_source.hpp>
#include "firmware/core/executor_node.hpp"
#include "hil/armsim/simulated_arm.hpp"
#include "hil/bus/loopback_bus.hpp"

namespace hri::harness {

using transport::HostPlanLink;
using transport::HostPlanLinkConfig;
using transport::PlanRequest;
using transport::PlanSource;

struct ClosedLoopConfig {
  std::uint32_t period_us = 4000;    // executor / bus cycle (250 Hz)
  std::uint32_t replan_us = 100000;  // a new plan every 0.1 s
  std::uint32_t lead_us = 12000;     // plans start this long after they are made
  std::uint64_t t0_us = 1000000;
  bus::FaultInjection host_faults{};
  bus::FaultInjection arm_faults{};
  HostPlanLinkConfig link{};
  firmware::ExecutorNodeConfig node{};
  armsim::ArmModel arm{};
  // What moves the joints: null = the drives' own servo (ideal); else e.g. the MuJoCo Panda
  // (armsim::MujocoJointDynamics), at arm.q0 and at rest, owned by the caller.
  armsim::JointDynamics* dynamics = nullptr;
  std::string log_path;            // candump log of both buses, empty: none
  std::int64_t log_epoch_us = -1;  // stamp of the first logged frame; < 0: the wall clock
};

class ClosedLoop {
 public:
  ClosedLoop(const ClosedLoopConfig& config, PlanSource& source);
  void tick();
  void runFor(std::uint64_t duration_us) {
    const std::uint64_t end = now_ + duration_us;
    while (now_ < end) tick();
  }
  // The executor's own part of a tick (frame intake + step + send), for timing and heap checks.
  void executorCycle();

  std::uint64_t now() const { return now_; }
  bool planning() const { return planning_; }
  void stopPlanning() {
    planning_ = false;
    stopped_ = true;
  }
  firmware::ExecutorNode& node() { return node_; }
  armsim::SimulatedArm& arm() { return arm_; }
  HostPlanLink& link() { return link_; }
  bus::LoopbackBus& hostBus() { return host_bus_; }
  bus::LoopbackBus& armBus() { return arm_bus_; }
  std::uint32_t plansSent() const { return link_.plansSent(); }
  const ClosedLoopConfig& config() const { return cfg_; }

 private:
  void hostCycle();

  ClosedLoopConfig cfg_;
  PlanSource& source_;
  std::unique_ptr<bus::CandumpWriter> log_;
  bus::LoopbackBus host_bus_;
  bus::LoopbackBus arm_bus_;
  bus::LoopbackBus::Port& host_side_;
  bus::LoopbackBus::Port& exec_host_side_;
  bus::LoopbackBus::Port& exec_arm_side_;
  bus::LoopbackBus::Port& arm_side_;
  HostPlanLink link_;
  firmware::ExecutorNode node_;
  armsim::SimulatedArm arm_;
  firmware::ArmTxQueue arm_tx_;
  firmware::HostTxQueue host_tx_;
  std::uint64_t now_ = 0;
  std::uint64_t next_plan_us_ = 0;
  // A plan "being computed" (PlanSource::planningLatencyUs): sent at pending_send_us_.
  JointPlan pending_plan_{};
  std::uint64_t pending_send_us_ = 0;
  bool pending_ = false;
  bool planning_ = false;
  bool stopped_ = false;
};

}  // namespace hri::harness
