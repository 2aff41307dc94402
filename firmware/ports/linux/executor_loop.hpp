#pragma once
// ExecutorLoop: one cycle of hri-executor on real buses (frame intake from the host and arm buses,
// ExecutorNode::step, send), separated from main() so that tests can run the very loop body of the
// program on loopback ports under the counting allocation hooks. Everything is a member: after
// init() a cycle allocates nothing.
#include <cstdint>
#include <cstdio>

#include <hri/transport/can_bus.hpp>
#include "firmware/core/executor_node.hpp"
#include "firmware/ports/linux/bus_cycle.hpp"

namespace hri::firmware::linux_port {

class ExecutorLoop {
 public:
  // arm == nullptr: one interface serves both (every frame goes to both handlers).
  bool init(const ExecutorNodeConfig& config, bus::CanBus& host, bus::CanBus* arm,
            std::uint64_t now_us);
  void cycle(std::uint64_t now_us);
  const ExecutorNode& node() const { return node_; }
  std::uint64_t sendErrors() const { return send_errors_; }
  // One line of counters (plans, rejections by cause, frame errors, faults), for the end of a run.
  void printCounters(std::FILE* out) const;

 private:
  ExecutorNode node_;
  bus::CanBus* host_ = nullptr;
  bus::CanBus* arm_ = nullptr;
  BusCycleQueues queues_;
  std::uint64_t send_errors_ = 0;
};

}  // namespace hri::firmware::linux_port
