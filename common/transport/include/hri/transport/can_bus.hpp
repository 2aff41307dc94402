#pragma once
// The one small CAN interface of the harness and the Linux ports: send, receive with a timeout,
// acceptance filters. Implementations: LoopbackBus ports (in-process, test time) and SocketCanBus.
#include <cstddef>
#include <cstdint>

#include <hri/protocol/can_frame.hpp>

namespace hri::bus {

using protocol::CanFrame;

enum class BusStatus : std::uint8_t { kOk, kTimeout, kBusOff, kQueueFull, kError, kUnsupported };
const char* toString(BusStatus s);

// A frame passes when (frame.id & mask) == (id & mask); no filters = accept all.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};
bool passes(const CanFilter* filters, std::size_t n, const CanFrame& f);

// Buses are used through references, never owned or deleted through a CanBus*: the destructor
// is protected and not virtual, so that no deleting destructor (a reference to operator delete)
// is emitted for the interface and its implementations (hri-executor links no allocator).
// Implementations are final.
class CanBus {
 public:
  virtual BusStatus send(const CanFrame& f) = 0;
  // timeout_us = 0: poll. The loopback bus never blocks (its time is advanced by the test).
  virtual BusStatus receive(CanFrame& f, std::int64_t timeout_us) = 0;
  virtual bool setFilters(const CanFilter* filters, std::size_t n) = 0;
  virtual const char* name() const = 0;

 protected:
  CanBus() = default;
  ~CanBus() = default;
  CanBus(const CanBus&) = default;
  CanBus& operator=(const CanBus&) = default;
};

}  // namespace hri::bus
