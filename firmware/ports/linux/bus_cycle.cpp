#include "firmware/ports/linux/bus_cycle.hpp"

namespace hri::firmware::linux_port {

std::uint32_t runBusCycle(ExecutorNode& node, bus::CanBus& host, bus::CanBus* arm,
                          std::uint64_t now_us, BusCycleQueues& queues) {
  protocol::CanFrame f;
  while (host.receive(f, 0) == bus::BusStatus::kOk) {
    node.onHostFrame(f, now_us);
    if (arm == nullptr) node.onArmFrame(f, now_us);
  }
  if (arm != nullptr) {
    while (arm->receive(f, 0) == bus::BusStatus::kOk) node.onArmFrame(f, now_us);
  }
  node.step(now_us, queues.arm_tx, queues.host_tx);
  bus::CanBus& arm_bus = arm != nullptr ? *arm : host;
  std::uint32_t errors = 0;
  while (queues.arm_tx.pop(f)) errors += arm_bus.send(f) != bus::BusStatus::kOk;
  while (queues.host_tx.pop(f)) errors += host.send(f) != bus::BusStatus::kOk;
  return errors;
}

}  // namespace hri::firmware::linux_port
