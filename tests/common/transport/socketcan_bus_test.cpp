// SocketCAN needs a kernel with CAN; the CI machines have none (EAFNOSUPPORT). Here we check that
// opening fails cleanly with a message that names the problem; the vcan tests run in a VM later.
#include <hri/transport/socketcan_bus.hpp>

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include <gtest/gtest.h>

namespace hri::bus {
namespace {

bool kernelHasCan() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, 1 /* CAN_RAW */);
  if (fd >= 0) ::close(fd);
  return fd >= 0;
}

TEST(SocketCanBus, FailsCleanlyWithoutKernelSupportOrInterface) {
  SocketCanBus bus;
  std::string error;
  EXPECT_FALSE(bus.open("hri-no-such0", false, &error));
  EXPECT_FALSE(bus.isOpen());
  if (kernelHasCan()) {
    EXPECT_NE(error.find("no CAN interface 'hri-no-such0'"), std::string::npos) << error;
  } else {
    EXPECT_NE(error.find("SocketCAN is not available"), std::string::npos) << error;
  }
  CanFrame f;
  EXPECT_EQ(bus.send(f), BusStatus::kError);
  EXPECT_EQ(bus.receive(f, 0), BusStatus::kError);
}

TEST(SocketCanBus, RejectsBadInterfaceNames) {
  SocketCanBus bus;
  std::string error;
  EXPECT_FALSE(bus.open("", false, &error));
  EXPECT_NE(error.find("bad interface name"), std::string::npos);
  EXPECT_FALSE(bus.open("an-interface-name-that-is-far-too-long", false, &error));
  EXPECT_NE(error.find("bad interface name"), std::string::npos);
}

}  // namespace
}  // namespace hri::bus
