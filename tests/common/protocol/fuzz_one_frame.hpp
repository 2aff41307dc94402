#pragma once
// Shared by the random-bytes test and the libFuzzer target: turn bytes into a frame (id, flags,
// length taken from the input, any length) and run every parser on it. With `seal`, plan frames
// get a valid CRC-8 first so that the reassembler's deeper paths (counters, slots, header and
// CRC-16 checks) are explored too. Returns 1 when a plan came out complete; a plan that comes
// out must satisfy the decoder's own invariants.
#include <hri/protocol/canopen.hpp>
#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

#include <cstdlib>
#include <cstring>

namespace hri::protocol {

inline int fuzzOneFrame(PlanReassembler& r, const std::uint8_t* in, std::size_t n, bool seal) {
  if (n < 3) return 0;
  CanFrame f;
  f.id = (in[0] | (in[1] << 8)) & 0x7FF;
  f.fd = (in[2] & 0x80) != 0;
  f.len = static_cast<std::uint8_t>(in[2] & 0x7F);
  if (f.len > kFdMaxLen) f.len = kFdMaxLen;  // CanFrame's invariant
  const std::size_t avail = n - 3 < f.len ? n - 3 : f.len;
  std::memcpy(f.data.data(), in + 3, avail);
  if (seal && PlanReassembler::isPlanFrame(f) && f.len >= 2) sealFrame(f);
  std::uint8_t node;
  canopen::DrivePdoCommand c;
  canopen::DriveTpdo1 t;
  std::int32_t v;
  canopen::NmtState st;
  canopen::NmtCommand cmd;
  canopen::Emcy e;
  ExecutorStatus s;
  ExecutorCommand ec;
  (void)canopen::parseRpdo1(f, node, c);
  (void)canopen::parseTpdo1(f, node, t);
  (void)canopen::parseTpdo2(f, node, v);
  (void)canopen::parseHeartbeat(f, node, st);
  (void)canopen::parseNmt(f, cmd, node);
  (void)canopen::parseEmcy(f, node, e);
  (void)parseExecutorStatus(f, s);
  (void)parseExecutorCommand(f, ec);
  if (r.accept(f) == PlanReassembler::Result::kComplete) {
    const JointPlan& p = r.plan();
    if (p.steps < 1 || p.steps > kMaxPlanSteps || p.dt_us == 0) std::abort();
    return 1;
  }
  return 0;
}

}  // namespace hri::protocol
