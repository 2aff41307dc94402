#pragma once
// The plan on the wire (docs/protocol.md has the byte tables).
//
// A plan is serialised into a payload of 76 + 14 N bytes (little-endian):
//   0      u8   version (1)
//   1      u8   N (1..20)
//   2..5   u32  plan id
//   6..13  u64  start time, µs (executor time base)
//   14..17 u32  Δt, µs
//   18..   7 x i32 q0   [1 µrad]        then 7 x i32 q̇0 [1 µrad/s]
//   74..   N x 7 x i16 u [1e-3 rad/s^2] (step-major)
//   last 2 u16  CRC-16/CCITT-FALSE over all bytes before it
// and cut into frames with ids kPlanBaseId + index. Every frame carries
//   byte 0  CRC-8/SAE-J1850 over (id low byte, id high byte, bytes 1..len-1)
//   byte 1  alive counter: +1 per frame sent (mod 256); a plan's frames carry base + index
//   2..     payload chunk (6 bytes classic, 62 bytes FD), zero padded; frames are always full
// A re-sent copy of a plan reuses the same counters, so copies merge in the reassembler.
#include <array>
#include <cstddef>
#include <cstdint>

#include <hri/common/joint_plan.hpp>
#include <hri/protocol/can_frame.hpp>

namespace hri::protocol {

inline constexpr std::uint32_t kPlanBaseId =
    0x4C0;  // ..0x4FF: TPDO4 ids of unused nodes 0x40..0x7F
inline constexpr std::uint8_t kPlanVersion = 1;
inline constexpr std::size_t kPlanHeaderBytes = 18;
inline constexpr std::size_t kMaxPlanPayload = 76 + 14 * kMaxPlanSteps;  // 356
inline constexpr std::size_t kMaxPlanFrames = 64;
inline constexpr double kPositionLsb = 1e-6;      // rad
inline constexpr double kVelocityLsb = 1e-6;      // rad/s
inline constexpr double kAccelerationLsb = 1e-3;  // rad/s^2

enum class FrameFormat : std::uint8_t { kClassic, kFd };

constexpr std::size_t planPayloadBytes(int steps) {
  return 76 + 14 * static_cast<std::size_t>(steps);
}
constexpr std::size_t chunkBytes(FrameFormat f) {
  return f == FrameFormat::kFd ? 62 : 6;
}
constexpr std::size_t planFrameCount(int steps, FrameFormat f) {
  return (planPayloadBytes(steps) + chunkBytes(f) - 1) / chunkBytes(f);
}

struct PlanFrames {
  std::array<CanFrame, kMaxPlanFrames> frames{};
  std::size_t count = 0;
};

enum class EncodeStatus : std::uint8_t { kOk, kBadShape, kNotFinite, kOutOfRange };
const char* toString(EncodeStatus s);

// Quantises the plan (accelerations with error feedback, so the quantised velocities stay within
// one LSB·Δt of the exact ones and a rest-ending plan still ends at rest to ~1e-4 rad/s),
// writes the frames, and returns in `sent` the plan exactly as the receiver will rebuild it.
EncodeStatus encodePlan(const JointPlan& plan, FrameFormat format, std::uint8_t counter_base,
                        PlanFrames& out, JointPlan* sent = nullptr);

// Payload level (used by the encoder, the reassembler and tests).
EncodeStatus serializePlan(const JointPlan& plan, std::uint8_t* out, std::size_t& len,
                           JointPlan* sent);
enum class DecodeStatus : std::uint8_t {
  kOk,
  kTooShort,
  kBadVersion,
  kBadSteps,
  kBadLength,
  kBadCrc,
  kBadDt
};
const char* toString(DecodeStatus s);
DecodeStatus deserializePlan(const std::uint8_t* in, std::size_t len, JointPlan& out);

// Frame-level checks shared by all CRC-protected frames of this project.
std::uint8_t frameCrc(const CanFrame& f);
void sealFrame(CanFrame& f);  // writes byte 0
bool frameCrcOk(const CanFrame& f);

struct ReassemblyCounters {
  std::uint32_t frames = 0;
  std::uint32_t crc_errors = 0;      // per-frame CRC-8
  std::uint32_t format_errors = 0;   // wrong length / index beyond the plan
  std::uint32_t conflicts = 0;       // same index, different content
  std::uint32_t payload_errors = 0;  // CRC-16 or header of the complete payload
  std::uint32_t duplicates = 0;
  std::uint32_t completed = 0;
  std::uint32_t abandoned = 0;  // incomplete plan evicted by newer frames
};

// Collects plan frames; a plan comes out only when every frame is present, each passed its CRC-8
// and carries the expected counter (base + index), and the whole payload passed its CRC-16 and
// header checks. Two slots so that the tail of one plan may interleave with the next.
class PlanReassembler {
 public:
  enum class Result : std::uint8_t { kNotPlanFrame, kRejected, kPending, kDuplicate, kComplete };

  static bool isPlanFrame(const CanFrame& f) {
    return !f.extended && f.id >= kPlanBaseId && f.id < kPlanBaseId + kMaxPlanFrames;
  }
  Result accept(const CanFrame& f);
  const JointPlan& plan() const { return plan_; }  // valid after kComplete
  DecodeStatus lastDecodeStatus() const { return last_decode_; }
  const ReassemblyCounters& counters() const { return counters_; }
  void reset();

  // The most recently started transmission (what a transfer report describes): which frames
  // of it are here. `generation` changes with every new transmission.
  struct TransferView {
    bool valid = false;  // false: none, or its slot was dropped (conflict, bad header)
    bool done = false;   // complete and decoded
    std::uint8_t base = 0;
    std::uint32_t generation = 0;
    std::uint64_t received = 0;  // bit per frame index
    int frames = 0;              // the plan's frame count once its header is here, else 0
  };
  TransferView newestTransfer() const;

 private:
  struct Slot {
    bool used = false;
    bool done = false;
    std::uint8_t base = 0;
    std::uint8_t chunk = 0;
    std::uint32_t touched = 0;
    std::uint32_t generation = 0;
    std::uint64_t received = 0;                            // bit per frame index
    std::array<std::uint8_t, kMaxPlanFrames * 6> bytes{};  // classic: 64 x 6; FD: 6 x 62 fits
  };
  Slot* slotFor(std::uint8_t base, std::uint8_t chunk);
  Result tryComplete(Slot& s);

  std::array<Slot, 2> slots_{};
  std::uint32_t clock_ = 0;
  std::uint32_t generation_ = 0;
  JointPlan plan_{};
  DecodeStatus last_decode_ = DecodeStatus::kOk;
  ReassemblyCounters counters_{};
};

}  // namespace hri::protocol
