#include <hri/protocol/bus_budget.hpp>

#include <cmath>

#include <gtest/gtest.h>

namespace hri::protocol {
namespace {

TEST(BusBudget, ClassicFrameBitsMatchTheTextbookFigures) {
  EXPECT_EQ(classicFrameBits(8, false).nominal_bits, 111.0);
  EXPECT_EQ(classicFrameBits(8, true).nominal_bits, 135.0);
  EXPECT_EQ(classicFrameBits(0, true).nominal_bits, 55.0);
  EXPECT_EQ(classicFrameBits(6, true).nominal_bits, 115.0);
  EXPECT_EQ(classicFrameBits(4, true).nominal_bits, 95.0);
}

TEST(BusBudget, SevenDrivesAtOneKilohertzDoNotFitOneClassicBus) {
  BusBudgetConfig c;
  c.cycle_hz = 1000;
  const BusBudget b = computeBusBudget(c);
  // SYNC 55 + 7 x (115 + 115 + 95) = 2330 bits per cycle, plus heartbeats.
  EXPECT_DOUBLE_EQ(b.cycle_bits_worst, 2330.0);
  EXPECT_GT(b.worst_load, 2.3);
}

TEST(BusBudget, DefaultConfigurationStaysUnderSixtyPercent) {
  const BusBudget b = computeBusBudget(BusBudgetConfig{});
  EXPECT_NEAR(b.worst_load, (2330.0 * 250 + 7 * 10 * 65.0) / 1e6, 1e-12);
  EXPECT_LE(b.worst_load, 0.60);
  EXPECT_LT(b.nominal_load, b.worst_load);
}

TEST(BusBudget, MoreBusesAndFdReduceTheLoad) {
  BusBudgetConfig c;
  c.cycle_hz = 1000;
  const double one = computeBusBudget(c).worst_load;
  c.buses = 2;
  const BusBudget two = computeBusBudget(c);
  EXPECT_EQ(two.drives_on_busiest, 4);
  EXPECT_LT(two.worst_load, one);
  c.fd = true;
  EXPECT_LT(computeBusBudget(c).worst_load, two.worst_load);
}

TEST(BusBudget, FdFrameArithmetic) {
  // 64 data bytes: nominal 17 + 4 stuff + 12 = 33; data 5 + 512 + 4 + 21 + 7 + 1 = 550 + 129.
  const FrameBits b = fdFrameBits(64, true);
  EXPECT_EQ(b.nominal_bits, 33.0);
  EXPECT_EQ(b.data_bits, 550.0 + 129.0);
  EXPECT_EQ(fdFrameBits(10, false).data_bits, fdFrameBits(12, false).data_bits);
}

TEST(BusBudget, PlansSharingTheBusAreCounted) {
  BusBudgetConfig c;
  const double base = computeBusBudget(c).worst_load;
  c.plan_hz = 10;
  c.plan_resend = 0;
  c.plan_reports = 0;
  // 36 classic frames x 135 bits x 10 plans/s = 48 600 bit/s.
  EXPECT_NEAR(computeBusBudget(c).worst_load - base, 0.0486, 1e-12);
  // With repeat requests: at most 36 frames resent and 10 transfer reports (8 bytes) per plan:
  // (36 + 36 + 10) x 135 x 10 = 110 700 bit/s.
  c.plan_resend = 1.0;
  c.plan_reports = 10;
  EXPECT_NEAR(computeBusBudget(c).worst_load - base, 0.1107, 1e-12);
  // N = 20: 60 frames, resend budget 60.
  c.plan_steps = 20;
  EXPECT_NEAR(computeBusBudget(c).worst_load - base, (60 + 60 + 10) * 135 * 10 / 1e6, 1e-12);
}

TEST(BusBudget, SharedBusAt200HzWithRepeatRequestsFits) {
  // The documented shared-bus configuration (docs/protocol.md): 1 classic bus, 200 Hz, plans
  // N = 10 at 10/s sent once with up to one plan's worth of resent frames and 10 reports.
  BusBudgetConfig c;
  c.cycle_hz = 200;
  c.plan_hz = 10;
  const BusBudget b = computeBusBudget(c);
  // 2330 x 200 + 4550 + 110 700 = 581 250 bit/s.
  EXPECT_NEAR(b.worst_load, 0.58125, 1e-9);
  EXPECT_LT(b.worst_load, 0.60);
}

TEST(BusBudget, BadConfigurationGivesNan) {
  BusBudgetConfig c;
  c.buses = 0;
  EXPECT_TRUE(std::isnan(computeBusBudget(c).worst_load));
  c = BusBudgetConfig{};
  c.cycle_hz = -1;
  EXPECT_TRUE(std::isnan(computeBusBudget(c).worst_load));
}

}  // namespace
}  // namespace hri::protocol
