#include "hil/bus/loopback_bus.hpp"

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

namespace hri::bus {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t b0 = 0) {
  CanFrame f;
  f.id = id;
  f.len = 1;
  f.data[0] = b0;
  return f;
}

TEST(LoopbackBus, DeliversToEveryOtherPortInOrderButNotToTheSender) {
  LoopbackBus bus;
  auto& a = bus.addPort();
  auto& b = bus.addPort();
  auto& c = bus.addPort();
  ASSERT_EQ(a.send(frame(0x100, 1)), BusStatus::kOk);
  ASSERT_EQ(a.send(frame(0x101, 2)), BusStatus::kOk);
  CanFrame f;
  EXPECT_EQ(a.receive(f, 0), BusStatus::kTimeout);
  for (auto* p : {&b, &c}) {
    ASSERT_EQ(p->receive(f, 0), BusStatus::kOk);
    EXPECT_EQ(f.id, 0x100u);
    ASSERT_EQ(p->receive(f, 0), BusStatus::kOk);
    EXPECT_EQ(f.id, 0x101u);
    EXPECT_EQ(p->receive(f, 0), BusStatus::kTimeout);
  }
}

TEST(LoopbackBus, DelayIsInBusTime) {
  LoopbackBus bus;
  auto& a = bus.addPort();
  auto& b = bus.addPort();
  FaultInjection fi;
  fi.delay_us = 500;
  bus.setFaults(fi);
  bus.setTime(1000);
  a.send(frame(0x1));
  CanFrame f;
  bus.setTime(1499);
  EXPECT_EQ(b.receive(f, 1000000), BusStatus::kTimeout);  // never blocks
  bus.setTime(1500);
  EXPECT_EQ(b.receive(f, 0), BusStatus::kOk);
}

TEST(LoopbackBus, FiltersSelectByIdAndMask) {
  LoopbackBus bus;
  auto& a = bus.addPort();
  auto& b = bus.addPort();
  const CanFilter only_tpdo1[] = {{0x180, 0x780}};
  ASSERT_TRUE(b.setFilters(only_tpdo1, 1));
  a.send(frame(0x181));
  a.send(frame(0x201));
  a.send(frame(0x187));
  CanFrame f;
  int n = 0;
  while (b.receive(f, 0) == BusStatus::kOk) {
    EXPECT_EQ(f.id & 0x780, 0x180u);
    ++n;
  }
  EXPECT_EQ(n, 2);
}

TEST(LoopbackBus, FaultInjectionRatesAreAsConfiguredAndDeterministic) {
  auto run = [](std::uint64_t seed, LoopbackStats& stats, std::vector<std::uint32_t>& order) {
    LoopbackBus bus;
    auto& a = bus.addPort();
    auto& b = bus.addPort();
    FaultInjection fi;
    fi.drop_rate = 0.1;
    fi.duplicate_rate = 0.05;
    fi.corrupt_rate = 0.05;
    fi.reorder_rate = 0.05;
    fi.reorder_delay_us = 300;
    fi.seed = seed;
    bus.setFaults(fi);
    for (std::uint32_t i = 0; i < 4000; ++i) {
      bus.setTime(i * 100);
      a.send(frame(0x100 + (i & 0xFF), 0));
      CanFrame f;
      while (b.receive(f, 0) == BusStatus::kOk) order.push_back(f.id);
    }
    stats = bus.stats();
  };
  LoopbackStats s1, s2;
  std::vector<std::uint32_t> o1, o2;
  run(3, s1, o1);
  run(3, s2, o2);
  EXPECT_EQ(o1, o2);  // same seed, same run
  EXPECT_NEAR(s1.dropped / 4000.0, 0.10, 0.02);
  EXPECT_NEAR(s1.duplicated / 4000.0, 0.05 * 0.9, 0.015);
  EXPECT_NEAR(s1.corrupted / 4000.0, 0.05, 0.015);
  EXPECT_GT(s1.reordered, 100u);
  bool out_of_order = false;
  for (std::size_t i = 1; i < o1.size(); ++i) {
    out_of_order |= ((o1[i] - 0x100) & 0xFF) < ((o1[i - 1] - 0x100) & 0xFF) &&
                    ((o1[i - 1] - o1[i]) & 0xFF) < 10;
  }
  EXPECT_TRUE(out_of_order);
  std::vector<std::uint32_t> o3;
  LoopbackStats s3;
  run(4, s3, o3);
  EXPECT_NE(o1, o3);
}

TEST(LoopbackBus, BusOffRefusesToSend) {
  LoopbackBus bus;
  auto& a = bus.addPort();
  auto& b = bus.addPort();
  bus.setBusOff(true);
  EXPECT_EQ(a.send(frame(0x1)), BusStatus::kBusOff);
  CanFrame f;
  EXPECT_EQ(b.receive(f, 0), BusStatus::kTimeout);
  bus.setBusOff(false);
  EXPECT_EQ(a.send(frame(0x1)), BusStatus::kOk);
  EXPECT_EQ(b.receive(f, 0), BusStatus::kOk);
  EXPECT_EQ(bus.stats().bus_off_rejects, 1u);
}

TEST(LoopbackBus, InvalidLengthIsRefused) {
  LoopbackBus bus;
  auto& a = bus.addPort();
  CanFrame f = frame(1);
  f.len = 9;
  EXPECT_EQ(a.send(f), BusStatus::kError);
  f.fd = true;
  f.len = 13;
  EXPECT_EQ(a.send(f), BusStatus::kError);
  f.len = 12;
  EXPECT_EQ(a.send(f), BusStatus::kOk);
}

TEST(LoopbackBus, SendAndReceiveAllocateNothing) {
  LoopbackBus bus;
  auto& a = bus.addPort();
  auto& b = bus.addPort();
  hri::test::ScopedAllocationCounter counter;
  CanFrame f;
  for (int i = 0; i < 1000; ++i) {
    a.send(frame(0x123));
    b.receive(f, 0);
  }
  EXPECT_EQ(counter.count().allocations, 0u);
}

}  // namespace
}  // namespace hri::bus
