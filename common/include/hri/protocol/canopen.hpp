#pragma once
// CANopen (CiA 301) and CiA 402 frames as the joint drives speak them, with the predefined
// connection set (default COB-IDs). PDO mapping used by this project (docs/protocol.md):
//   RPDO1 0x200+n: controlword 0x6040 (u16) + target velocity 0x60FF (i32, 1 µrad/s)
//   TPDO1 0x180+n: statusword 0x6041 (u16) + position actual 0x6064 (i32, 1 µrad)
//   TPDO2 0x280+n: velocity actual 0x606C (i32, 1 µrad/s)
// Mode of operation 0x6060 = 9 (cyclic synchronous velocity): RPDO targets apply at SYNC.
#include <cstdint>

#include <hri/protocol/can_frame.hpp>

namespace hri::canopen {

using protocol::CanFrame;

inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kSyncId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdo1Base = 0x180;
inline constexpr std::uint32_t kRpdo1Base = 0x200;
inline constexpr std::uint32_t kTpdo2Base = 0x280;
inline constexpr std::uint32_t kHeartbeatBase = 0x700;
inline constexpr std::int8_t kModeCyclicSyncVelocity = 9;
inline constexpr std::int8_t kModeProfileVelocity = 3;

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

// Controlword commands (CiA 402 table "device control commands").
inline constexpr std::uint16_t kCwShutdown = 0x0006;
inline constexpr std::uint16_t kCwSwitchOn = 0x0007;
inline constexpr std::uint16_t kCwEnableOperation = 0x000F;
inline constexpr std::uint16_t kCwDisableVoltage = 0x0000;
inline constexpr std::uint16_t kCwQuickStop = 0x0002;
inline constexpr std::uint16_t kCwFaultReset = 0x0080;

enum class DriveState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
  kUnknown,
};
const char* toString(DriveState s);
DriveState decodeStatusword(std::uint16_t sw);
std::uint16_t encodeStatusword(DriveState s);  // canonical word (what a drive reports)

// What a drive does with a controlword in a given state (the drive side of the state machine,
// used by the simulated drives; fault reset needs a 0 -> 1 edge of bit 7, see the caller).
DriveState nextDriveState(DriveState s, std::uint16_t controlword, bool fault_reset_edge);

// Host side: the controlword that moves a drive toward Operation Enabled (or quick stop). A fault
// is reset only when allowed, with the 0x00 -> 0x80 edge the standard asks for.
class Cia402Master {
 public:
  std::uint16_t next(DriveState state, bool want_enabled, bool quick_stop, bool allow_fault_reset);

 private:
  std::uint16_t last_ = 0;
};

struct Emcy {
  std::uint16_t error_code = 0;  // CiA 301 / 402 codes, 0x0000 = error reset
  std::uint8_t error_register = 0;
  std::uint8_t vendor[5] = {0, 0, 0, 0, 0};
};
struct DrivePdoCommand {
  std::uint16_t controlword = 0;
  std::int32_t target_velocity = 0;  // µrad/s
};
struct DriveTpdo1 {
  std::uint16_t statusword = 0;
  std::int32_t position = 0;  // µrad
};

CanFrame makeNmt(NmtCommand cmd, std::uint8_t node /* 0 = all */);
CanFrame makeSync();
CanFrame makeHeartbeat(std::uint8_t node, NmtState state);
CanFrame makeEmcy(std::uint8_t node, const Emcy& e);
CanFrame makeRpdo1(std::uint8_t node, const DrivePdoCommand& c);
CanFrame makeTpdo1(std::uint8_t node, const DriveTpdo1& t);
CanFrame makeTpdo2(std::uint8_t node, std::int32_t velocity);

// Parsers: false when the frame is not that object or is malformed (wrong length, node 0, ...).
// `node` receives the node id where the id carries one.
bool parseNmt(const CanFrame& f, NmtCommand& cmd, std::uint8_t& node);
bool isSync(const CanFrame& f);
bool parseHeartbeat(const CanFrame& f, std::uint8_t& node, NmtState& state);
bool parseEmcy(const CanFrame& f, std::uint8_t& node, Emcy& e);
bool parseRpdo1(const CanFrame& f, std::uint8_t& node, DrivePdoCommand& c);
bool parseTpdo1(const CanFrame& f, std::uint8_t& node, DriveTpdo1& t);
bool parseTpdo2(const CanFrame& f, std::uint8_t& node, std::int32_t& velocity);

// Saturating fixed-point conversion (NaN -> 0).
std::int32_t toFixed32(double value, double lsb);

}  // namespace hri::canopen
