#include <hri/transport/socketcan_bus.hpp>

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace hri::bus {

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::open(const char* ifname, bool fd, char* error, std::size_t error_size) {
  // Every failure closes the socket and leaves the reason in the caller's buffer (truncated).
  auto fail = [&](const char* what, const char* detail) {
    if (error != nullptr && error_size > 0) {
      std::snprintf(error, error_size, what, ifname == nullptr ? "" : ifname, detail);
    }
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return false;
  };
  const std::size_t len = ifname == nullptr ? 0 : std::strlen(ifname);
  if (len == 0 || len >= IFNAMSIZ) return fail("bad interface name '%s'%s", "");
  fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd_ < 0) {
    const int e = errno;
    if (e == EAFNOSUPPORT) {
      return fail(
          "SocketCAN is not available in this kernel (socket(AF_CAN) failed: %.0s%s); load the "
          "can, can-raw and vcan modules, or use the loopback bus",
          std::strerror(e));
    }
    return fail("socket(AF_CAN) failed%.0s: %s", std::strerror(e));
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, ifname, len + 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    return fail("no CAN interface '%s': %s", std::strerror(errno));
  }
  if (fd) {
    const int on = 1;
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      return fail("interface '%s' does not take CAN FD frames: %s", std::strerror(errno));
    }
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    return fail("bind to '%s' failed: %s", std::strerror(errno));
  }
  fd_frames_ = fd;
  std::memcpy(ifname_, ifname, len + 1);
  return true;
}

BusStatus SocketCanBus::send(const CanFrame& f) {
  if (fd_ < 0) return BusStatus::kError;
  if (!protocol::isValidLength(f.len, f.fd) || (f.fd && !fd_frames_)) return BusStatus::kError;
  canfd_frame raw{};
  raw.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0);
  raw.len = f.len;
  raw.flags = f.brs ? CANFD_BRS : 0;
  std::memcpy(raw.data, f.data.data(), f.len);
  const std::size_t size = f.fd ? CANFD_MTU : CAN_MTU;
  const ssize_t n = ::write(fd_, &raw, size);
  if (n == static_cast<ssize_t>(size)) return BusStatus::kOk;
  if (n < 0 && (errno == ENOBUFS || errno == EAGAIN)) return BusStatus::kQueueFull;
  if (n < 0 && errno == ENETDOWN) return BusStatus::kBusOff;
  return BusStatus::kError;
}

BusStatus SocketCanBus::receive(CanFrame& f, std::int64_t timeout_us) {
  if (fd_ < 0) return BusStatus::kError;
  pollfd p{fd_, POLLIN, 0};
  const int ms = timeout_us <= 0 ? 0 : static_cast<int>((timeout_us + 999) / 1000);
  const int r = ::poll(&p, 1, ms);
  if (r == 0) return BusStatus::kTimeout;
  if (r < 0) return errno == EINTR ? BusStatus::kTimeout : BusStatus::kError;
  canfd_frame raw{};
  const ssize_t n = ::read(fd_, &raw, sizeof raw);
  if (n != CAN_MTU && n != CANFD_MTU) return BusStatus::kError;
  if (raw.can_id & CAN_ERR_FLAG) return BusStatus::kBusOff;  // error frames only if enabled
  f = CanFrame{};
  f.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
  f.id = raw.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.fd = n == CANFD_MTU;
  f.brs = f.fd && (raw.flags & CANFD_BRS);
  f.len = raw.len > (f.fd ? 64 : 8) ? (f.fd ? 64 : 8) : raw.len;
  std::memcpy(f.data.data(), raw.data, f.len);
  return BusStatus::kOk;
}

bool SocketCanBus::setFilters(const CanFilter* filters, std::size_t n) {
  if (fd_ < 0 || n > 32) return false;
  can_filter raw[32];
  for (std::size_t i = 0; i < n; ++i) {
    raw[i].can_id = filters[i].id;
    raw[i].can_mask = filters[i].mask;
  }
  return ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, n ? raw : nullptr,
                      static_cast<socklen_t>(n * sizeof(can_filter))) == 0;
}

}  // namespace hri::bus
