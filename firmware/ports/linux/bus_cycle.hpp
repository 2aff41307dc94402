#pragma once
// One executor period on CAN interfaces, as hri-executor's SocketCAN loop runs it: every frame
// waiting on the host bus (and the arm bus) into the node, one step, then what the node queued
// out to the drives and the host. Works on any bus::CanBus (SocketCAN on the board, the loopback
// bus in tests); allocates nothing.
#include <cstdint>

#include <hri/transport/can_bus.hpp>
#include "firmware/core/executor_node.hpp"

namespace hri::firmware::linux_port {

struct BusCycleQueues {
  ArmTxQueue arm_tx;
  HostTxQueue host_tx;
};

// arm == nullptr: one interface carries plans and drives (every frame goes to both intakes and
// the drive frames are sent on `host`). Returns the number of frames the buses refused.
std::uint32_t runBusCycle(ExecutorNode& node, bus::CanBus& host, bus::CanBus* arm,
                          std::uint64_t now_us, BusCycleQueues& queues);

}  // namespace hri::firmware::linux_port
