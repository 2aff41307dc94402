#include <hri/protocol/canopen.hpp>

#include <cmath>

namespace hri::canopen {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t len) {
  CanFrame f;
  f.id = id;
  f.len = len;
  return f;
}
bool classic(const CanFrame& f) {
  return !f.fd && !f.extended;
}
// Node id from a "base + node" COB-ID, 1..127.
bool nodeOf(const CanFrame& f, std::uint32_t base, std::uint8_t& node) {
  if (!classic(f) || f.id <= base || f.id > base + 127) return false;
  node = static_cast<std::uint8_t>(f.id - base);
  return true;
}

}  // namespace

const char* toString(DriveState s) {
  switch (s) {
    case DriveState::kNotReadyToSwitchOn:
      return "not ready to switch on";
    case DriveState::kSwitchOnDisabled:
      return "switch on disabled";
    case DriveState::kReadyToSwitchOn:
      return "ready to switch on";
    case DriveState::kSwitchedOn:
      return "switched on";
    case DriveState::kOperationEnabled:
      return "operation enabled";
    case DriveState::kQuickStopActive:
      return "quick stop active";
    case DriveState::kFaultReactionActive:
      return "fault reaction active";
    case DriveState::kFault:
      return "fault";
    case DriveState::kUnknown:
      return "unknown";
  }
  return "?";
}

DriveState decodeStatusword(std::uint16_t sw) {
  if ((sw & 0x4F) == 0x00) return DriveState::kNotReadyToSwitchOn;
  if ((sw & 0x4F) == 0x40) return DriveState::kSwitchOnDisabled;
  if ((sw & 0x6F) == 0x21) return DriveState::kReadyToSwitchOn;
  if ((sw & 0x6F) == 0x23) return DriveState::kSwitchedOn;
  if ((sw & 0x6F) == 0x27) return DriveState::kOperationEnabled;
  if ((sw & 0x6F) == 0x07) return DriveState::kQuickStopActive;
  if ((sw & 0x4F) == 0x0F) return DriveState::kFaultReactionActive;
  if ((sw & 0x4F) == 0x08) return DriveState::kFault;
  return DriveState::kUnknown;
}

std::uint16_t encodeStatusword(DriveState s) {
  constexpr std::uint16_t kVoltage = 0x0010, kRemote = 0x0200;
  switch (s) {
    case DriveState::kNotReadyToSwitchOn:
      return kRemote;
    case DriveState::kSwitchOnDisabled:
      return 0x0040 | kRemote;
    case DriveState::kReadyToSwitchOn:
      return 0x0021 | kVoltage | kRemote;
    case DriveState::kSwitchedOn:
      return 0x0023 | kVoltage | kRemote;
    case DriveState::kOperationEnabled:
      return 0x0027 | kVoltage | kRemote;
    case DriveState::kQuickStopActive:
      return 0x0007 | kVoltage | kRemote;
    case DriveState::kFaultReactionActive:
      return 0x000F | kVoltage | kRemote;
    case DriveState::kFault:
      return 0x0008 | kRemote;
    case DriveState::kUnknown:
      return 0xFFFF;
  }
  return 0xFFFF;
}

DriveState nextDriveState(DriveState s, std::uint16_t cw, bool fault_reset_edge) {
  const bool disable_voltage = (cw & 0x0002) == 0;  // xxxx xx0x
  const bool quick_stop = (cw & 0x0006) == 0x0002;  // xxxx x01x
  const bool shutdown = (cw & 0x0087) == 0x0006;    // 0xxx x110
  const bool switch_on = (cw & 0x008F) == 0x0007;   // 0xxx 0111
  const bool enable = (cw & 0x008F) == 0x000F;      // 0xxx 1111
  switch (s) {
    case DriveState::kNotReadyToSwitchOn:
      return DriveState::kSwitchOnDisabled;
    case DriveState::kSwitchOnDisabled:
      return shutdown ? DriveState::kReadyToSwitchOn : s;
    case DriveState::kReadyToSwitchOn:
      if (disable_voltage || quick_stop) return DriveState::kSwitchOnDisabled;
      if (enable) return DriveState::kOperationEnabled;
      if (switch_on) return DriveState::kSwitchedOn;
      return s;
    case DriveState::kSwitchedOn:
      if (disable_voltage || quick_stop) return DriveState::kSwitchOnDisabled;
      if (shutdown) return DriveState::kReadyToSwitchOn;
      if (enable) return DriveState::kOperationEnabled;
      return s;
    case DriveState::kOperationEnabled:
      if (disable_voltage) return DriveState::kSwitchOnDisabled;
      if (quick_stop) return DriveState::kQuickStopActive;
      if (shutdown) return DriveState::kReadyToSwitchOn;
      if (switch_on) return DriveState::kSwitchedOn;
      return s;
    case DriveState::kQuickStopActive:
      if (disable_voltage) return DriveState::kSwitchOnDisabled;
      return s;  // the drive leaves it by itself once stopped
    case DriveState::kFaultReactionActive:
      return s;
    case DriveState::kFault:
      return fault_reset_edge ? DriveState::kSwitchOnDisabled : s;
    case DriveState::kUnknown:
      return s;
  }
  return s;
}

std::uint16_t Cia402Master::next(DriveState state, bool want_enabled, bool quick_stop,
                                 bool allow_fault_reset) {
  std::uint16_t cw = kCwDisableVoltage;
  switch (state) {
    case DriveState::kFault:
      // Rising edge of bit 7: alternate 0x00 and 0x80 while a reset is allowed.
      cw = (allow_fault_reset && !(last_ & kCwFaultReset)) ? kCwFaultReset : kCwDisableVoltage;
      break;
    case DriveState::kOperationEnabled:
      cw = quick_stop ? kCwQuickStop : (want_enabled ? kCwEnableOperation : kCwShutdown);
      break;
    case DriveState::kQuickStopActive:
      cw = kCwQuickStop;
      break;
    case DriveState::kSwitchOnDisabled:
      cw = (want_enabled && !quick_stop) ? kCwShutdown : kCwDisableVoltage;
      break;
    case DriveState::kReadyToSwitchOn:
      cw = (want_enabled && !quick_stop) ? kCwSwitchOn : kCwShutdown;
      break;
    case DriveState::kSwitchedOn:
      cw = (want_enabled && !quick_stop) ? kCwEnableOperation : kCwShutdown;
      break;
    default:
      cw = kCwDisableVoltage;
      break;
  }
  last_ = cw;
  return cw;
}

CanFrame makeNmt(NmtCommand cmd, std::uint8_t node) {
  CanFrame f = frame(kNmtId, 2);
  f.data[0] = static_cast<std::uint8_t>(cmd);
  f.data[1] = node;
  return f;
}
CanFrame makeSync() {
  return frame(kSyncId, 0);
}
CanFrame makeHeartbeat(std::uint8_t node, NmtState state) {
  CanFrame f = frame(kHeartbeatBase + node, 1);
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}
CanFrame makeEmcy(std::uint8_t node, const Emcy& e) {
  CanFrame f = frame(kEmcyBase + node, 8);
  protocol::putU16(f.data.data(), e.error_code);
  f.data[2] = e.error_register;
  for (int i = 0; i < 5; ++i) f.data[3 + i] = e.vendor[i];
  return f;
}
CanFrame makeRpdo1(std::uint8_t node, const DrivePdoCommand& c) {
  CanFrame f = frame(kRpdo1Base + node, 6);
  protocol::putU16(f.data.data(), c.controlword);
  protocol::putU32(f.data.data() + 2, static_cast<std::uint32_t>(c.target_velocity));
  return f;
}
CanFrame makeTpdo1(std::uint8_t node, const DriveTpdo1& t) {
  CanFrame f = frame(kTpdo1Base + node, 6);
  protocol::putU16(f.data.data(), t.statusword);
  protocol::putU32(f.data.data() + 2, static_cast<std::uint32_t>(t.position));
  return f;
}
CanFrame makeTpdo2(std::uint8_t node, std::int32_t velocity) {
  CanFrame f = frame(kTpdo2Base + node, 4);
  protocol::putU32(f.data.data(), static_cast<std::uint32_t>(velocity));
  return f;
}

bool parseNmt(const CanFrame& f, NmtCommand& cmd, std::uint8_t& node) {
  if (!classic(f) || f.id != kNmtId || f.len != 2) return false;
  const std::uint8_t c = f.data[0];
  if (c != 0x01 && c != 0x02 && c != 0x80 && c != 0x81 && c != 0x82) return false;
  if (f.data[1] > 127) return false;
  cmd = static_cast<NmtCommand>(c);
  node = f.data[1];
  return true;
}
bool isSync(const CanFrame& f) {
  return classic(f) && f.id == kSyncId && f.len <= 1;
}
bool parseHeartbeat(const CanFrame& f, std::uint8_t& node, NmtState& state) {
  if (!nodeOf(f, kHeartbeatBase, node) || f.len != 1) return false;
  const std::uint8_t s = f.data[0] & 0x7F;  // bit 7: toggle bit (node guarding only)
  if (s != 0x00 && s != 0x04 && s != 0x05 && s != 0x7F) return false;
  state = static_cast<NmtState>(s);
  return true;
}
bool parseEmcy(const CanFrame& f, std::uint8_t& node, Emcy& e) {
  if (!nodeOf(f, kEmcyBase, node) || f.len != 8) return false;
  e.error_code = protocol::getU16(f.data.data());
  e.error_register = f.data[2];
  for (int i = 0; i < 5; ++i) e.vendor[i] = f.data[3 + i];
  return true;
}
bool parseRpdo1(const CanFrame& f, std::uint8_t& node, DrivePdoCommand& c) {
  if (!nodeOf(f, kRpdo1Base, node) || f.len != 6) return false;
  c.controlword = protocol::getU16(f.data.data());
  c.target_velocity = static_cast<std::int32_t>(protocol::getU32(f.data.data() + 2));
  return true;
}
bool parseTpdo1(const CanFrame& f, std::uint8_t& node, DriveTpdo1& t) {
  if (!nodeOf(f, kTpdo1Base, node) || f.len != 6) return false;
  t.statusword = protocol::getU16(f.data.data());
  t.position = static_cast<std::int32_t>(protocol::getU32(f.data.data() + 2));
  return true;
}
bool parseTpdo2(const CanFrame& f, std::uint8_t& node, std::int32_t& velocity) {
  if (!nodeOf(f, kTpdo2Base, node) || f.len != 4) return false;
  velocity = static_cast<std::int32_t>(protocol::getU32(f.data.data()));
  return true;
}

std::int32_t toFixed32(double value, double lsb) {
  if (!std::isfinite(value)) return 0;
  const double s = std::nearbyint(value / lsb);
  if (s >= 2147483647.0) return 2147483647;
  if (s <= -2147483647.0) return -2147483647;
  return static_cast<std::int32_t>(s);
}

}  // namespace hri::canopen
