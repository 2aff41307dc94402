// Cortex-M4F test image (qemu-system-arm -M mps2-an386, semihosting): the firmware core on the
// bare-metal target. The ExecutorNode brings seven ideal CiA 402 drives (below) to Operation
// Enabled, accepts a plan sent as frames by the common/ plan codec, plays it at the control period
// with the paper's law, ends at rest; the frame codecs round-trip and reject corruption. Every
// failed check is printed; the exit code is the number of failures (0 = pass). The worst stack
// depth of ExecutorNode::step() and of the frame intake is measured by stack painting.
#include <cmath>
#include <cstdint>
#include <limits>

#include <hri/protocol/canopen.hpp>
#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

#include "firmware/core/executor_node.hpp"
#include "firmware/ports/cortex_m/semihosting.hpp"

extern "C" std::uint32_t __stack_bottom;

namespace {

using hri::JointPlan;
using hri::JointVector;
using hri::kNumJoints;
using hri::canopen::DriveState;
using hri::canopen::NmtState;
using hri::firmware::ExecutorMode;
using hri::firmware::PlanVerdict;
using hri::firmware::cortex_m::semihostWrite;
using hri::firmware::cortex_m::semihostWriteUnsigned;
using hri::protocol::CanFrame;

int g_failures = 0;
int g_checks = 0;

void check(bool ok, const char* what) {
  ++g_checks;
  if (ok) return;
  ++g_failures;
  semihostWrite("FAIL: ");
  semihostWrite(what);
  semihostWrite("\n");
}

// --- stack painting ------------------------------------------------------------------------
constexpr std::uint32_t kPaint = 0xC0FFEE5Au;

inline std::uint32_t* stackPointer() {
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}
// Paints the free stack below this function's own frame (with a margin).
__attribute__((noinline)) void paintFreeStack() {
  std::uint32_t* const limit = stackPointer() - 16;
  for (volatile std::uint32_t* p = &__stack_bottom; p < limit; ++p) *p = kPaint;
}
// Bytes used below `base` since the last paint: the lowest word that is no longer paint.
std::uint32_t stackUsedBelow(const std::uint32_t* base) {
  const volatile std::uint32_t* p = &__stack_bottom;
  while (p < base && *p == kPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(base) -
                                    reinterpret_cast<std::uintptr_t>(p));
}
std::uint32_t g_step_stack = 0;
std::uint32_t g_intake_stack = 0;

// --- seven ideal CiA 402 drives on the arm bus ----------------------------------------------
// NMT slave (boot-up, then heartbeat every 100 ms), drive-side CiA 402 state machine, RPDO1
// applied and TPDO1/TPDO2 sent at SYNC, and an ideal servo: the position integrates the target
// velocity between SYNCs, so the executor's command is what the joints do.
struct IdealDrive {
  std::uint8_t node = 0;
  NmtState nmt = NmtState::kBootUp;
  DriveState state = DriveState::kSwitchOnDisabled;
  std::uint16_t last_controlword = 0;
  double q = 0, qd = 0, qd_target = 0;
  std::uint64_t last_sync_us = 0;
  std::uint64_t next_heartbeat_us = 0;
  bool booted = false;
};

class IdealArm {
 public:
  void init(const JointVector& q0, std::uint64_t now_us) {
    for (int j = 0; j < kNumJoints; ++j) {
      drives_[j] = IdealDrive{};
      drives_[j].node = static_cast<std::uint8_t>(1 + j);
      drives_[j].q = q0[j];
      drives_[j].last_sync_us = now_us;
      drives_[j].next_heartbeat_us = now_us;
    }
  }
  // Frames from the executor; answers go to `out` (fed back to the node).
  template <class Queue>
  void onFrame(const CanFrame& f, std::uint64_t now_us, Queue& out) {
    hri::canopen::NmtCommand cmd;
    std::uint8_t node = 0;
    hri::canopen::DrivePdoCommand c;
    if (hri::canopen::parseNmt(f, cmd, node)) {
      for (IdealDrive& d : drives_) {
        if ((node == 0 || node == d.node) && d.booted && cmd == hri::canopen::NmtCommand::kStart)
          d.nmt = NmtState::kOperational;
      }
    } else if (hri::canopen::parseRpdo1(f, node, c)) {
      if (node < 1 || node > kNumJoints) return;
      IdealDrive& d = drives_[node - 1];
      if (d.nmt != NmtState::kOperational) return;
      const bool edge = (c.controlword & 0x80) != 0 && (d.last_controlword & 0x80) == 0;
      d.state = hri::canopen::nextDriveState(d.state, c.controlword, edge);
      d.last_controlword = c.controlword;
      d.qd_target = d.state == DriveState::kOperationEnabled
                        ? c.target_velocity * hri::protocol::kVelocityLsb
                        : 0.0;
    } else if (hri::canopen::isSync(f)) {
      for (IdealDrive& d : drives_) {
        d.q += d.qd * static_cast<double>(now_us - d.last_sync_us) * 1e-6;
        d.last_sync_us = now_us;
        d.qd = d.qd_target;
        if (d.nmt != NmtState::kOperational) continue;
        const auto pos = hri::canopen::toFixed32(d.q, hri::protocol::kPositionLsb);
        out.push(hri::canopen::makeTpdo1(d.node, {hri::canopen::encodeStatusword(d.state), pos}));
        out.push(hri::canopen::makeTpdo2(
            d.node, hri::canopen::toFixed32(d.qd, hri::protocol::kVelocityLsb)));
      }
    }
  }
  template <class Queue>
  void heartbeats(std::uint64_t now_us, Queue& out) {
    for (IdealDrive& d : drives_) {
      if (now_us < d.next_heartbeat_us) continue;
      out.push(hri::canopen::makeHeartbeat(d.node, d.booted ? d.nmt : NmtState::kBootUp));
      if (!d.booted) d.nmt = NmtState::kPreOperational;
      d.booted = true;
      d.next_heartbeat_us = now_us + 100000;
    }
  }
  double position(int j) const { return drives_[j].q; }
  double velocity(int j) const { return drives_[j].qd; }
  bool allEnabled() const {
    for (const IdealDrive& d : drives_) {
      if (d.state != DriveState::kOperationEnabled) return false;
    }
    return true;
  }

 private:
  IdealDrive drives_[kNumJoints];
};

// Large objects live in .bss, not on the 32 KiB stack.
hri::firmware::ExecutorNode g_node;
IdealArm g_arm;
hri::firmware::ArmTxQueue g_arm_tx;
hri::firmware::HostTxQueue g_host_tx;
hri::protocol::FrameQueue<32> g_arm_rx;
hri::protocol::PlanFrames g_frames;
JointPlan g_sent;
hri::protocol::PlanReassembler g_reassembler;

constexpr std::uint64_t kT0 = 1000000;
constexpr std::uint64_t kPeriodUs = 4000;  // 250 Hz, the executor's default

struct LoopStats {
  int status_frames = 0;
  bool status_drives_enabled = false;
  std::uint8_t last_status_mode = 0xFF;
  double max_law_error = 0;       // |q̇_c - (q̇_des + q̈_des δt)| while tracking, rad/s
  double max_rpdo_error = 0;      // |RPDO target - q̇_c|, rad/s
  double max_tracking_error = 0;  // |q_drive - q_des| while tracking, rad
  int tracking_steps = 0;
};

// One control period: drive answers in, step, frames out to the drives and the host.
void cycle(std::uint64_t now, std::uint64_t prev, LoopStats& s) {
  g_arm.heartbeats(now, g_arm_rx);
  CanFrame f;
  while (g_arm_rx.pop(f)) {
    std::uint32_t* const base = stackPointer();
    paintFreeStack();
    g_node.onArmFrame(f, now);
    const std::uint32_t used = stackUsedBelow(base);
    if (used > g_intake_stack) g_intake_stack = used;
  }
  g_arm_tx.clear();
  std::uint32_t* const base = stackPointer();
  paintFreeStack();
  g_node.step(now, g_arm_tx, g_host_tx);
  const std::uint32_t used = stackUsedBelow(base);
  if (used > g_step_stack) g_step_stack = used;

  const hri::firmware::ExecutorOutput& out = g_node.lastOutput();
  for (std::size_t i = 0; i < g_arm_tx.size(); ++i) {
    std::uint8_t node = 0;
    hri::canopen::DrivePdoCommand c;
    if (hri::canopen::parseRpdo1(g_arm_tx[i], node, c) && node >= 1 && node <= kNumJoints &&
        c.controlword == hri::canopen::kCwEnableOperation) {
      const double cmd = c.target_velocity * hri::protocol::kVelocityLsb;
      s.max_rpdo_error = std::fmax(s.max_rpdo_error, std::fabs(cmd - out.qd_command[node - 1]));
    }
    g_arm.onFrame(g_arm_tx[i], now, g_arm_rx);
  }
  // After the SYNC the drives' positions are integrated up to now.
  if (out.mode == ExecutorMode::kTracking && prev != 0) {
    const double dt = static_cast<double>(now - prev) * 1e-6;
    for (int j = 0; j < kNumJoints; ++j) {
      const double law = out.reference.qd[j] + out.reference.qdd[j] * dt;
      s.max_law_error = std::fmax(s.max_law_error, std::fabs(out.qd_command[j] - law));
      s.max_tracking_error =
          std::fmax(s.max_tracking_error, std::fabs(g_arm.position(j) - out.reference.q[j]));
    }
    ++s.tracking_steps;
  }
  while (g_host_tx.pop(f)) {
    hri::protocol::ExecutorStatus st;
    if (hri::protocol::parseExecutorStatus(f, st)) {
      ++s.status_frames;
      s.status_drives_enabled = (st.mode & hri::protocol::kStatusDrivesEnabled) != 0;
      s.last_status_mode = st.mode & hri::protocol::kStatusModeMask;
    }
  }
}

JointVector homePose() {
  JointVector q;
  q << 0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0;
  return q;
}

// 10 steps of 0.1 s: accelerate 2 steps, cruise, brake 2 steps to rest; a different signed
// acceleration per joint.
JointPlan testPlan(std::uint32_t id, std::uint64_t start_us, const JointVector& q0) {
  JointPlan p;
  p.id = id;
  p.start_time_us = start_us;
  p.dt_us = 100000;
  p.steps = 10;
  p.q0 = q0;
  for (int j = 0; j < kNumJoints; ++j) {
    const double a = (j % 2 == 0 ? 1.0 : -1.0) * (0.5 + 0.15 * j);
    p.u[0][j] = p.u[1][j] = a;
    p.u[8][j] = p.u[9][j] = -a;
  }
  return p;
}

void runExecutorThroughAPlan() {
  check(g_node.init(hri::firmware::ExecutorNodeConfig{}, kT0), "node init");
  g_arm.init(homePose(), kT0);
  LoopStats s;
  std::uint64_t now = kT0, prev = 0;
  // Start-up: NMT start, CiA 402 to Operation Enabled (0.3 s).
  for (; now < kT0 + 300000; prev = now, now += kPeriodUs) cycle(now, prev, s);
  check(g_arm.allEnabled(), "all drives in Operation Enabled after 0.3 s");
  check(s.status_drives_enabled, "status frame reports the drives enabled");
  check(g_node.executor().mode() == ExecutorMode::kNoPlan, "no plan yet: mode no plan");

  // The host's plan, as frames from the plan codec.
  const JointPlan plan = testPlan(1, now + 8000, homePose());
  check(hri::protocol::encodePlan(plan, hri::protocol::FrameFormat::kClassic, 7, g_frames,
                                  &g_sent) == hri::protocol::EncodeStatus::kOk,
        "plan encodes");
  check(g_frames.count == hri::protocol::planFrameCount(10, hri::protocol::FrameFormat::kClassic),
        "plan frame count (216 bytes / 6 per frame = 36)");
  for (std::size_t i = 0; i < g_frames.count; ++i) {
    std::uint32_t* const base = stackPointer();
    paintFreeStack();
    g_node.onHostFrame(g_frames.frames[i], now);
    const std::uint32_t used = stackUsedBelow(base);
    if (used > g_intake_stack) g_intake_stack = used;
  }
  check(g_node.counters().plans_received == 1, "plan reassembled from its frames");
  check(g_node.lastVerdict() == PlanVerdict::kAccepted, "plan accepted");
  // The same plan again (same id): refused as stale, the first keeps playing.
  for (std::size_t i = 0; i < g_frames.count; ++i) {
    CanFrame f = g_frames.frames[i];
    f.data[1] = static_cast<std::uint8_t>(f.data[1] + 100);  // new counters: not a duplicate
    hri::protocol::sealFrame(f);
    g_node.onHostFrame(f, now);
  }
  check(g_node.lastVerdict() == PlanVerdict::kStaleId, "a second plan with the same id refused");

  // Play it at the control period (1 s plan), then 0.3 s more.
  const std::uint64_t end = g_sent.endTimeUs();
  for (; now < end + 300000; prev = now, now += kPeriodUs) cycle(now, prev, s);
  check(s.tracking_steps >= 245, "tracked the plan for its whole second (>= 245 steps)");
  check(s.max_law_error < 1e-9, "command equals q_des' + q_des'' dt (paper's law) within 1e-9");
  check(s.max_rpdo_error <= 1e-6, "RPDO target velocity = command within 1 LSB (1 urad/s)");
  check(s.max_tracking_error < 1e-3, "ideal drives track the plan within 1 mrad");
  check(g_node.executor().mode() == ExecutorMode::kHolding, "after the plan: mode holding");
  check(s.last_status_mode == static_cast<std::uint8_t>(ExecutorMode::kHolding),
        "status frame reports holding");
  check(g_node.executor().counters().plans_completed == 1, "plan counted as completed");
  double max_cmd = 0, max_qd = 0, max_end_error = 0;
  hri::PlanTrajectory t;
  t.plan = g_sent;
  t.rebuild();
  for (int j = 0; j < kNumJoints; ++j) {
    max_cmd = std::fmax(max_cmd, std::fabs(g_node.lastOutput().qd_command[j]));
    max_qd = std::fmax(max_qd, std::fabs(g_arm.velocity(j)));
    max_end_error = std::fmax(max_end_error, std::fabs(g_arm.position(j) - t.endPosition()[j]));
  }
  check(max_cmd == 0.0, "exactly zero velocity commanded at rest");
  check(max_qd == 0.0, "drives at rest");
  check(max_end_error < 2e-3, "joints at the plan's end position within 2 mrad");
  bool moved = false;
  for (int j = 0; j < kNumJoints; ++j) moved |= std::fabs(t.endPosition()[j] - homePose()[j]) > 0.1;
  check(moved, "the plan moved the joints (> 0.1 rad)");
  check(s.status_frames >= 150, "status frames every 10 ms");

  // A plan with NaN never reaches the bus.
  JointPlan bad = testPlan(2, now + 8000, homePose());
  bad.u[3][2] = std::numeric_limits<double>::quiet_NaN();
  check(hri::protocol::encodePlan(bad, hri::protocol::FrameFormat::kClassic, 0, g_frames) ==
            hri::protocol::EncodeStatus::kNotFinite,
        "encoder refuses a NaN plan");
}

void checkFrameCodecs() {
  using namespace hri::canopen;
  std::uint8_t node = 0;
  DrivePdoCommand c;
  const CanFrame rpdo = makeRpdo1(3, {kCwEnableOperation, -1234567});
  check(rpdo.id == 0x203 && rpdo.len == 6, "RPDO1 id 0x203, 6 bytes");
  check(rpdo.data[0] == 0x0F && rpdo.data[1] == 0x00, "RPDO1 controlword little-endian");
  check(parseRpdo1(rpdo, node, c) && node == 3 && c.controlword == kCwEnableOperation &&
            c.target_velocity == -1234567,
        "RPDO1 round trip");
  DriveTpdo1 t1;
  const CanFrame tpdo1 = makeTpdo1(5, {encodeStatusword(DriveState::kOperationEnabled), 765432});
  check(tpdo1.id == 0x185 && parseTpdo1(tpdo1, node, t1) && node == 5 &&
            decodeStatusword(t1.statusword) == DriveState::kOperationEnabled &&
            t1.position == 765432,
        "TPDO1 round trip");
  std::int32_t v = 0;
  const CanFrame tpdo2 = makeTpdo2(7, -42);
  check(tpdo2.id == 0x287 && parseTpdo2(tpdo2, node, v) && node == 7 && v == -42,
        "TPDO2 round trip");
  check(!parseTpdo1(tpdo2, node, t1), "TPDO2 is not parsed as TPDO1");
  NmtState nmt;
  check(parseHeartbeat(makeHeartbeat(2, NmtState::kOperational), node, nmt) && node == 2 &&
            nmt == NmtState::kOperational,
        "heartbeat round trip");
  Emcy e;
  e.error_code = 0x2310;
  e.error_register = 0x03;
  Emcy e2;
  check(parseEmcy(makeEmcy(4, e), node, e2) && node == 4 && e2.error_code == 0x2310 &&
            e2.error_register == 0x03,
        "EMCY round trip");

  hri::protocol::ExecutorStatus st;
  st.mode = 2 | hri::protocol::kStatusDrivesEnabled;
  st.fault_flags = hri::protocol::kFaultPlanLoss;
  st.last_plan_id = 0xBEEF;
  st.time_ms = 1234;
  CanFrame sf = hri::protocol::makeExecutorStatus(st, 9);
  hri::protocol::ExecutorStatus st2;
  check(sf.id == 0x190 && hri::protocol::parseExecutorStatus(sf, st2) && st2.mode == st.mode &&
            st2.fault_flags == st.fault_flags && st2.last_plan_id == 0xBEEF && st2.time_ms == 1234,
        "status frame round trip");
  sf.data[4] ^= 0x10;
  check(!hri::protocol::parseExecutorStatus(sf, st2), "status frame with a flipped bit rejected");

  // Plan: frames reassemble into exactly the plan the encoder said it sent; a flipped bit in
  // one frame is caught by the frame CRC and the plan does not come out.
  const JointPlan p = testPlan(9, 5000000, homePose());
  check(hri::protocol::encodePlan(p, hri::protocol::FrameFormat::kClassic, 0, g_frames, &g_sent) ==
            hri::protocol::EncodeStatus::kOk,
        "plan encodes (codec check)");
  g_reassembler.reset();
  auto result = hri::protocol::PlanReassembler::Result::kPending;
  for (std::size_t i = 0; i < g_frames.count; ++i)
    result = g_reassembler.accept(g_frames.frames[i]);
  const JointPlan& r = g_reassembler.plan();
  check(result == hri::protocol::PlanReassembler::Result::kComplete, "plan reassembled");
  bool same = r.id == g_sent.id && r.start_time_us == g_sent.start_time_us &&
              r.dt_us == g_sent.dt_us && r.steps == g_sent.steps && r.q0 == g_sent.q0 &&
              r.qd0 == g_sent.qd0;
  for (int k = 0; k < r.steps; ++k) same &= r.u[k] == g_sent.u[k];
  check(same, "reassembled plan equals the plan sent");
  check(std::fabs(r.u[0][1] - p.u[0][1]) < 1e-3, "acceleration within 1 LSB of the original");

  g_reassembler.reset();
  result = hri::protocol::PlanReassembler::Result::kPending;
  bool rejected = false;
  for (std::size_t i = 0; i < g_frames.count; ++i) {
    CanFrame f = g_frames.frames[i];
    if (i == 5) f.data[4] ^= 0x01;
    result = g_reassembler.accept(f);
    rejected |= result == hri::protocol::PlanReassembler::Result::kRejected;
  }
  check(rejected && result != hri::protocol::PlanReassembler::Result::kComplete,
        "plan with a corrupted frame does not complete");
  check(g_reassembler.counters().crc_errors == 1, "corrupted frame counted as a CRC error");
}

}  // namespace

int main() {
  semihostWrite("hri executor image (Cortex-M4F, mps2-an386)\n");
  checkFrameCodecs();
  runExecutorThroughAPlan();
  semihostWrite("stack: ExecutorNode::step worst ");
  semihostWriteUnsigned(g_step_stack);
  semihostWrite(" bytes, frame intake worst ");
  semihostWriteUnsigned(g_intake_stack);
  semihostWrite(" bytes\n");
  semihostWriteUnsigned(static_cast<std::uint32_t>(g_checks - g_failures));
  semihostWrite(" of ");
  semihostWriteUnsigned(static_cast<std::uint32_t>(g_checks));
  semihostWrite(g_failures == 0 ? " checks passed: PASS\n" : " checks passed: FAIL\n");
  return g_failures;
}
