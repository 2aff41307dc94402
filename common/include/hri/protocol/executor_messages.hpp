#pragma once
// Frames between the executor and the host (besides plans). The executor is CANopen node 0x10 on
// the host bus: status 0x190 (TPDO1 slot), EMCY 0x090, heartbeat 0x710; host commands 0x210.
// Status and command frames carry the same CRC-8 + alive counter header as plan frames.
//   status  0 crc | 1 counter | 2 mode | 3 fault flags | 4..5 last accepted plan id (low 16) |
//           6..7 executor time, ms (low 16)
//   command 0 crc | 1 counter | 2 command (1 = reset faults) | 3..7 zero
#include <cstdint>

#include <hri/protocol/can_frame.hpp>

namespace hri::protocol {

inline constexpr std::uint8_t kExecutorNode = 0x10;
inline constexpr std::uint32_t kExecutorStatusId = 0x180 + kExecutorNode;
inline constexpr std::uint32_t kExecutorEmcyId = 0x080 + kExecutorNode;
inline constexpr std::uint32_t kExecutorHeartbeatId = 0x700 + kExecutorNode;
inline constexpr std::uint32_t kExecutorCommandId = 0x200 + kExecutorNode;

// Status byte 2: executor mode (0 no plan, 1 tracking, 2 holding, 3 quick stop) in bits 0..3,
// bit 7 set when all drives are in Operation Enabled.
inline constexpr std::uint8_t kStatusDrivesEnabled = 0x80;
inline constexpr std::uint8_t kStatusModeMask = 0x0F;

// Fault flags (status byte 3) and EMCY vendor byte 0.
enum FaultFlag : std::uint8_t {
  kFaultPlanLoss = 1u << 0,
  kFaultDrive = 1u << 1,
  kFaultHeartbeat = 1u << 2,
  kFaultPlanRejected = 1u << 3,
  kFaultLimited = 1u << 4,
};
// EMCY error codes used by the executor (CiA 301 classes).
inline constexpr std::uint16_t kEmcyPlanLoss = 0x8130;    // life guard / heartbeat error class
inline constexpr std::uint16_t kEmcyDriveFault = 0xFF01;  // device specific
inline constexpr std::uint16_t kEmcyHeartbeat = 0x8130;
inline constexpr std::uint16_t kEmcyPlanRejected = 0xFF02;

struct ExecutorStatus {
  std::uint8_t mode = 0;
  std::uint8_t fault_flags = 0;
  std::uint16_t last_plan_id = 0;
  std::uint16_t time_ms = 0;
};
enum class ExecutorCommand : std::uint8_t { kNone = 0, kResetFaults = 1 };

CanFrame makeExecutorStatus(const ExecutorStatus& s, std::uint8_t counter);
bool parseExecutorStatus(const CanFrame& f, ExecutorStatus& s);  // checks id, length, CRC
CanFrame makeExecutorCommand(ExecutorCommand c, std::uint8_t counter);
bool parseExecutorCommand(const CanFrame& f, ExecutorCommand& c);

}  // namespace hri::protocol
