#pragma once
// SocketCanBus: CAN_RAW on a Linux interface (can0, vcan0, ...), CAN FD optional. Where the
// kernel has no SocketCAN (socket(AF_CAN) fails with EAFNOSUPPORT, as on the CI machines),
// open() fails with a message that says so; nothing else is attempted.
#include <string>

#include "bus/can_bus.hpp"

namespace hri::bus {

class SocketCanBus : public CanBus {
 public:
  SocketCanBus() = default;
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  // false and a readable reason in *error when the interface cannot be used.
  bool open(const std::string& ifname, bool fd, std::string* error);
  bool isOpen() const { return fd_ >= 0; }

  BusStatus send(const CanFrame& f) override;
  BusStatus receive(CanFrame& f, std::int64_t timeout_us) override;
  bool setFilters(const CanFilter* filters, std::size_t n) override;
  const char* name() const override { return ifname_.c_str(); }
  int fileDescriptor() const { return fd_; }

 private:
  int fd_ = -1;
  bool fd_frames_ = false;
  std::string ifname_;
};

}  // namespace hri::bus
