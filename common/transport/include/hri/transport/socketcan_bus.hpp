#pragma once
// SocketCanBus: CAN_RAW on a Linux interface (can0, vcan0, ...), CAN FD optional. Where the
// kernel has no SocketCAN (socket(AF_CAN) fails with EAFNOSUPPORT, as on the CI machines),
// open() fails with a message that says so; nothing else is attempted. The class itself uses no
// heap (the interface name is a fixed buffer, errors are written into the caller's buffer), so
// that hri-executor links no allocator; the std::string overload is for host programs.
#include <net/if.h>

#include <cstddef>
#include <string>

#include <hri/transport/can_bus.hpp>

namespace hri::bus {

class SocketCanBus final : public CanBus {
 public:
  SocketCanBus() = default;
  ~SocketCanBus();
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  // false and a readable reason in error[0..error_size) when the interface cannot be used.
  bool open(const char* ifname, bool fd, char* error, std::size_t error_size);
  bool open(const std::string& ifname, bool fd, std::string* error) {
    char why[256] = {};
    const bool ok = open(ifname.c_str(), fd, why, sizeof why);
    if (!ok && error) *error = why;
    return ok;
  }
  bool isOpen() const { return fd_ >= 0; }

  BusStatus send(const CanFrame& f) override;
  BusStatus receive(CanFrame& f, std::int64_t timeout_us) override;
  bool setFilters(const CanFilter* filters, std::size_t n) override;
  const char* name() const override { return ifname_; }
  int fileDescriptor() const { return fd_; }

 private:
  int fd_ = -1;
  bool fd_frames_ = false;
  char ifname_[IFNAMSIZ] = {};
};

}  // namespace hri::bus
