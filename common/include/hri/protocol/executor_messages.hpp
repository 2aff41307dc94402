#pragma once
// Frames between the executor and the host (besides plans). The executor is CANopen node 0x10 on
// the host bus: status 0x190 (TPDO1 slot), EMCY 0x090, heartbeat 0x710; host commands 0x210.
// Status and command frames carry the same CRC-8 + alive counter header as plan frames.
//   status  0 crc | 1 counter | 2 mode | 3 fault flags | 4..5 last accepted plan id (low 16) |
//           6..7 executor time, ms (low 16)
//   command 0 crc | 1 counter | 2 command (1 = reset faults) | 3..7 zero
//   plan transfer report 0x290 (executor -> host, the receiver-driven repeat request of a plan)
//           0 crc | 1 counter | 2 counter base of the plan's frames | 3 bits 0-5 first frame
//           index of the bitmap, bit 6 header seen, bit 7 complete | 4..7 u32 bitmap of the
//           frames received, bit i = frame (first + i)
#include <cstddef>
#include <cstdint>

#include <hri/protocol/can_frame.hpp>

namespace hri::protocol {

inline constexpr std::uint8_t kExecutorNode = 0x10;
inline constexpr std::uint32_t kExecutorStatusId = 0x180 + kExecutorNode;
inline constexpr std::uint32_t kExecutorEmcyId = 0x080 + kExecutorNode;
inline constexpr std::uint32_t kExecutorHeartbeatId = 0x700 + kExecutorNode;
inline constexpr std::uint32_t kExecutorCommandId = 0x200 + kExecutorNode;
inline constexpr std::uint32_t kPlanTransferReportId = 0x280 + kExecutorNode;  // TPDO2 slot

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
inline constexpr std::uint16_t kEmcyErrorReset = 0x0000;  // CiA 301 "error reset or no error"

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

// Which frames of one plan transmission (identified by its counter base) the executor holds.
// The bitmap covers 32 frames from `first` (the lowest missing index, so a plan of up to 36
// frames is described whole; longer plans in two rounds).
inline constexpr std::uint8_t kReportHeaderSeen = 0x40;
inline constexpr std::uint8_t kReportComplete = 0x80;
struct PlanTransferReport {
  std::uint8_t base = 0;
  std::uint8_t first = 0;  // 0..63
  bool header_seen = false;
  bool complete = false;
  std::uint32_t received = 0;
  bool has(std::size_t index) const {
    return complete ||
           (index >= first && index < first + 32u && ((received >> (index - first)) & 1u) != 0);
  }
};
CanFrame makePlanTransferReport(const PlanTransferReport& r, std::uint8_t counter);
bool parsePlanTransferReport(const CanFrame& f, PlanTransferReport& r);  // id, length, CRC

}  // namespace hri::protocol
