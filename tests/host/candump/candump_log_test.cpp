#include "candump/candump_log.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>

#include <gtest/gtest.h>

#include "hil/bus/loopback_bus.hpp"

namespace hri::bus {
namespace {

TEST(Candump, FormatsClassicAndFdLikeCandump) {
  CanFrame f;
  f.id = 0x201;
  f.len = 6;
  const std::uint8_t d[] = {0x0F, 0x00, 0x40, 0x42, 0x0F, 0x00};
  std::copy(d, d + 6, f.data.begin());
  EXPECT_EQ(formatCandump(1234567890123456ull, "can0", f),
            "(1234567890.123456) can0 201#0F0040420F00");
  CanFrame s;
  s.id = 0x80;
  EXPECT_EQ(formatCandump(5, "vcan0", s), "(0000000000.000005) vcan0 080#");
  CanFrame fd;
  fd.id = 0x4C0;
  fd.fd = true;
  fd.brs = true;
  fd.len = 12;
  fd.data[11] = 0xAB;
  EXPECT_EQ(formatCandump(1000000, "can1", fd),
            "(0000000001.000000) can1 4C0##10000000000000000000000AB");
}

TEST(Candump, ParsesWhatItWritesAndRejectsMalformedLines) {
  CanFrame f;
  f.id = 0x123;
  f.len = 3;
  f.data[0] = 0xDE;
  f.data[1] = 0xAD;
  f.data[2] = 0x01;
  std::uint64_t t = 0;
  std::string iface;
  CanFrame g;
  ASSERT_TRUE(parseCandump(formatCandump(42424242, "can0", f), t, iface, g));
  EXPECT_EQ(t, 42424242u);
  EXPECT_EQ(iface, "can0");
  EXPECT_EQ(g.id, 0x123u);
  EXPECT_EQ(g.len, 3);
  EXPECT_EQ(g.data[1], 0xAD);
  std::string why;
  EXPECT_FALSE(parseCandump("(1.000000) can0 123", t, iface, g, &why));
  EXPECT_EQ(why, "no '#' between id and data");
  EXPECT_FALSE(parseCandump("(1.000000) can0 12#00", t, iface, g, &why));
  EXPECT_FALSE(parseCandump("(1.000000) can0 800#00", t, iface, g, &why));
  EXPECT_FALSE(parseCandump("(1.000000) can0 123#0", t, iface, g, &why));
  EXPECT_FALSE(parseCandump("(1.000000) can0 123#000000000000000000", t, iface, g, &why));
  EXPECT_EQ(why, "too many data bytes");
  EXPECT_FALSE(parseCandump("(1.000000) can0 123##1000000000000000000", t, iface, g, &why));
  EXPECT_EQ(why, "invalid CAN FD length");
  EXPECT_FALSE(parseCandump("garbage", t, iface, g, &why));
}

TEST(Candump, LoopbackBusLogsEveryTransmittedFrame) {
  const std::string path = std::string(HRI_BINARY_DIR) + "/candump_test.log";
  {
    CandumpWriter w;
    ASSERT_TRUE(w.open(path));
    w.setFirstFrameEpoch(1700000000123456ull);  // the bus starts at 1.0 s of test time
    LoopbackBus bus("vcan0");
    bus.setLog(&w);
    auto& a = bus.addPort();
    bus.addPort();
    for (int i = 0; i < 5; ++i) {
      bus.setTime(1000000 + i * 1000);
      CanFrame f;
      f.id = 0x700 + i;
      f.len = 1;
      f.data[0] = 0x05;
      a.send(f);
    }
    EXPECT_EQ(w.lines(), 5u);
  }
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (n == 0) {
      EXPECT_EQ(line, "(1700000000.123456) vcan0 700#05");  // exactly candump -l
    }
    std::uint64_t t;
    std::string iface;
    CanFrame g;
    ASSERT_TRUE(parseCandump(line, t, iface, g)) << line;
    EXPECT_EQ(iface, "vcan0");
    EXPECT_EQ(g.id, 0x700u + n);
    EXPECT_EQ(t, 1700000000123456ull + n * 1000u);  // epoch, spacing of the bus time
    ++n;
  }
  EXPECT_EQ(n, 5);
  std::remove(path.c_str());
  CandumpWriter bad;
  EXPECT_FALSE(bad.open("/nonexistent-dir/x.log"));
}

TEST(Candump, DefaultTimeBaseIsTheWallClockLikeCandump) {
  const std::string path = std::string(HRI_BINARY_DIR) + "/candump_epoch_test.log";
  const auto before = static_cast<std::uint64_t>(std::time(nullptr));
  {
    CandumpWriter w;
    ASSERT_TRUE(w.open(path));
    CanFrame f;
    f.id = 0x710;
    f.len = 1;
    w.write(1000000, "vcan0", f);  // harness time 1.0 s
    w.write(1250000, "vcan0", f);
  }
  const auto after = static_cast<std::uint64_t>(std::time(nullptr));
  std::ifstream in(path);
  std::string line;
  std::uint64_t t[2] = {0, 0};
  for (std::uint64_t& ti : t) {
    ASSERT_TRUE(std::getline(in, line));
    std::string iface;
    CanFrame g;
    ASSERT_TRUE(parseCandump(line, ti, iface, g)) << line;
  }
  EXPECT_GE(t[0] / 1000000, before);
  EXPECT_LE(t[0] / 1000000, after);
  EXPECT_EQ(t[1] - t[0], 250000u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace hri::bus
