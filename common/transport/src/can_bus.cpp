#include <hri/transport/can_bus.hpp>

namespace hri::bus {

const char* toString(BusStatus s) {
  switch (s) {
    case BusStatus::kOk:
      return "ok";
    case BusStatus::kTimeout:
      return "timeout";
    case BusStatus::kBusOff:
      return "bus off";
    case BusStatus::kQueueFull:
      return "queue full";
    case BusStatus::kError:
      return "error";
    case BusStatus::kUnsupported:
      return "unsupported";
  }
  return "?";
}

bool passes(const CanFilter* filters, std::size_t n, const CanFrame& f) {
  if (n == 0) return true;
  for (std::size_t i = 0; i < n; ++i) {
    if ((f.id & filters[i].mask) == (filters[i].id & filters[i].mask)) return true;
  }
  return false;
}

}  // namespace hri::bus
