#include <hri/protocol/canopen.hpp>
#include <hri/protocol/executor_messages.hpp>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace hri::canopen {
namespace {

std::string wire(const CanFrame& f) {  // candump style id#data
  static const char* d = "0123456789ABCDEF";
  std::string s;
  for (int sh = 8; sh >= 0; sh -= 4) s += d[(f.id >> sh) & 15];
  s += '#';
  for (int i = 0; i < f.len; ++i) {
    s += d[f.data[i] >> 4];
    s += d[f.data[i] & 15];
  }
  return s;
}

TEST(CanOpenGolden, Nmt) {
  EXPECT_EQ(wire(makeNmt(NmtCommand::kStart, 0)), "000#0100");
  EXPECT_EQ(wire(makeNmt(NmtCommand::kResetCommunication, 5)), "000#8205");
}
TEST(CanOpenGolden, Sync) {
  EXPECT_EQ(wire(makeSync()), "080#");
}
TEST(CanOpenGolden, Heartbeat) {
  EXPECT_EQ(wire(makeHeartbeat(3, NmtState::kOperational)), "703#05");
  EXPECT_EQ(wire(makeHeartbeat(7, NmtState::kBootUp)), "707#00");
}
TEST(CanOpenGolden, Emcy) {
  Emcy e;
  e.error_code = 0x2310;  // continuous over-current
  e.error_register = 0x03;
  e.vendor[0] = 0xAA;
  EXPECT_EQ(wire(makeEmcy(2, e)), "082#102303AA00000000");
}
TEST(CanOpenGolden, Rpdo1ControlwordAndTargetVelocity) {
  // controlword 0x000F, target velocity 1 rad/s = 1 000 000 µrad/s = 0x000F4240
  EXPECT_EQ(wire(makeRpdo1(1, {kCwEnableOperation, 1000000})), "201#0F0040420F00");
  EXPECT_EQ(wire(makeRpdo1(7, {kCwQuickStop, -1})), "207#0200FFFFFFFF");
}
TEST(CanOpenGolden, Tpdo1StatuswordAndPosition) {
  EXPECT_EQ(wire(makeTpdo1(4, {0x0237, -2})), "184#3702FEFFFFFF");
}
TEST(CanOpenGolden, Tpdo2Velocity) {
  EXPECT_EQ(wire(makeTpdo2(6, 256)), "286#00010000");
}
TEST(CanOpenGolden, ExecutorStatusAndCommand) {
  protocol::ExecutorStatus s{1, 0x08, 0x1234, 0xBEEF};
  EXPECT_EQ(wire(protocol::makeExecutorStatus(s, 5)), "190#CD0501083412EFBE");
  EXPECT_EQ(wire(protocol::makeExecutorCommand(protocol::ExecutorCommand::kResetFaults, 9)),
            "210#1509010000000000");
}

// Bytes and CRC-8 computed independently (Python).
TEST(CanOpenGolden, PlanTransferReport) {
  protocol::PlanTransferReport r;
  r.base = 0x24;
  r.first = 5;
  r.header_seen = true;
  r.received = 0x0000FFFE;
  EXPECT_EQ(wire(protocol::makePlanTransferReport(r, 3)), "290#93032445FEFF0000");
  protocol::PlanTransferReport done;
  done.base = 0x24;
  done.header_seen = true;
  done.complete = true;
  done.received = 0xFFFFFFFF;
  EXPECT_EQ(wire(protocol::makePlanTransferReport(done, 4)), "290#F90424C0FFFFFFFF");
  protocol::PlanTransferReport back;
  ASSERT_TRUE(protocol::parsePlanTransferReport(protocol::makePlanTransferReport(r, 3), back));
  EXPECT_EQ(back.base, 0x24);
  EXPECT_EQ(back.first, 5);
  EXPECT_TRUE(back.header_seen);
  EXPECT_FALSE(back.complete);
  EXPECT_FALSE(back.has(5));  // bit 0 of 0xFFFE: frame 5 missing
  EXPECT_TRUE(back.has(6));
  EXPECT_FALSE(back.has(4));  // below the window: not described
  EXPECT_FALSE(back.has(21));
  CanFrame bad = protocol::makePlanTransferReport(r, 3);
  bad.data[5] ^= 1;
  EXPECT_FALSE(protocol::parsePlanTransferReport(bad, back));  // CRC
  EXPECT_FALSE(protocol::parsePlanTransferReport(protocol::makeExecutorStatus({}, 0), back));
}

TEST(CanOpenParse, RoundTripsAndRejectsWrongShapes) {
  std::uint8_t node = 0;
  DrivePdoCommand c;
  ASSERT_TRUE(parseRpdo1(makeRpdo1(3, {0x0F, -123456}), node, c));
  EXPECT_EQ(node, 3);
  EXPECT_EQ(c.controlword, 0x0F);
  EXPECT_EQ(c.target_velocity, -123456);
  CanFrame f = makeRpdo1(3, {0x0F, 1});
  f.len = 5;
  EXPECT_FALSE(parseRpdo1(f, node, c));
  f = makeRpdo1(3, {0x0F, 1});
  f.fd = true;
  EXPECT_FALSE(parseRpdo1(f, node, c));
  DriveTpdo1 t;
  EXPECT_FALSE(parseTpdo1(makeRpdo1(3, {0, 0}), node, t));  // other object
  NmtState st;
  CanFrame hb = makeHeartbeat(1, NmtState::kOperational);
  hb.data[0] = 0x33;
  EXPECT_FALSE(parseHeartbeat(hb, node, st));
  NmtCommand cmd;
  CanFrame nmt = makeNmt(NmtCommand::kStart, 0);
  nmt.data[0] = 0x07;
  EXPECT_FALSE(parseNmt(nmt, cmd, node));
  protocol::ExecutorStatus s;
  CanFrame sf = protocol::makeExecutorStatus({2, 0, 9, 1}, 0);
  sf.data[5] ^= 0x40;
  EXPECT_FALSE(protocol::parseExecutorStatus(sf, s));
}

TEST(Cia402, StatuswordDecodingFollowsTheStandardMasks) {
  EXPECT_EQ(decodeStatusword(0x0040), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(decodeStatusword(0x0231), DriveState::kReadyToSwitchOn);
  EXPECT_EQ(decodeStatusword(0x0233), DriveState::kSwitchedOn);
  EXPECT_EQ(decodeStatusword(0x0237), DriveState::kOperationEnabled);
  EXPECT_EQ(decodeStatusword(0x0217), DriveState::kQuickStopActive);
  EXPECT_EQ(decodeStatusword(0x021F), DriveState::kFaultReactionActive);
  EXPECT_EQ(decodeStatusword(0x0218), DriveState::kFault);
  for (int s = 0; s <= static_cast<int>(DriveState::kFault); ++s) {
    const auto st = static_cast<DriveState>(s);
    EXPECT_EQ(decodeStatusword(encodeStatusword(st)), st) << toString(st);
  }
}

TEST(Cia402, MasterDrivesADriveToOperationEnabled) {
  Cia402Master m;
  DriveState s = DriveState::kSwitchOnDisabled;
  std::uint16_t prev = 0;
  for (int i = 0; i < 5 && s != DriveState::kOperationEnabled; ++i) {
    const std::uint16_t cw = m.next(s, true, false, false);
    s = nextDriveState(s, cw, (cw & 0x80) && !(prev & 0x80));
    prev = cw;
  }
  EXPECT_EQ(s, DriveState::kOperationEnabled);
  EXPECT_EQ(m.next(s, true, false, false), kCwEnableOperation);
  EXPECT_EQ(m.next(s, true, true, false), kCwQuickStop);
  EXPECT_EQ(nextDriveState(s, kCwQuickStop, false), DriveState::kQuickStopActive);
}

TEST(Cia402, FaultResetNeedsAnEdgeAndPermission) {
  Cia402Master m;
  EXPECT_EQ(m.next(DriveState::kFault, true, false, false), kCwDisableVoltage);
  const std::uint16_t a = m.next(DriveState::kFault, true, false, true);
  const std::uint16_t b = m.next(DriveState::kFault, true, false, true);
  EXPECT_EQ(a, kCwFaultReset);
  EXPECT_EQ(b, kCwDisableVoltage);  // edge again on the next cycle
  EXPECT_EQ(nextDriveState(DriveState::kFault, kCwFaultReset, true), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(nextDriveState(DriveState::kFault, kCwFaultReset, false), DriveState::kFault);
}

TEST(CanOpen, FixedPointSaturatesAndMapsNanToZero) {
  EXPECT_EQ(toFixed32(1.5, 1e-6), 1500000);
  EXPECT_EQ(toFixed32(-1e9, 1e-6), -2147483647);
  EXPECT_EQ(toFixed32(NAN, 1e-6), 0);
}

}  // namespace
}  // namespace hri::canopen
