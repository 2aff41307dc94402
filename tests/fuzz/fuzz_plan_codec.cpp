// libFuzzer: the plan payload decoder with a valid CRC-16 (the input's own CRC is replaced, so
// the decoder's body is reached), the encoder on arbitrary plans (NaN, huge values), a
// decode -> encode -> decode round trip, frames -> reassembler, and the CiA 402 statusword.
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <hri/protocol/canopen.hpp>
#include <hri/protocol/crc.hpp>
#include <hri/protocol/plan_codec.hpp>

using namespace hri;
using namespace hri::protocol;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool samePlan(const JointPlan& a, const JointPlan& b) {
  if (a.id != b.id || a.steps != b.steps || a.dt_us != b.dt_us ||
      a.start_time_us != b.start_time_us || a.q0 != b.q0 || a.qd0 != b.qd0) {
    return false;
  }
  for (int k = 0; k < a.steps; ++k) {
    if (a.u[k] != b.u[k]) return false;
  }
  return true;
}

void decodePath(const std::uint8_t* data, std::size_t size) {
  std::uint8_t buf[kMaxPlanPayload + 8] = {};
  const std::size_t n = size < sizeof buf ? size : sizeof buf;
  std::memcpy(buf, data, n);
  if (n >= 2 && (data[0] & 0x80) == 0) buf[0] = kPlanVersion;  // mostly a known version
  if (n >= kPlanHeaderBytes) {
    const int steps = buf[1];
    if (steps >= 1 && steps <= kMaxPlanSteps) {
      const std::size_t need = planPayloadBytes(steps);
      if (n >= need && (data[1] & 0x40) == 0) putU16(buf + need - 2, crc16Ccitt(buf, need - 2));
    }
  }
  JointPlan p;
  if (deserializePlan(buf, n, p) != DecodeStatus::kOk) return;
  check(p.steps >= 1 && p.steps <= kMaxPlanSteps && p.dt_us > 0);
  check(p.q0.allFinite() && p.qd0.allFinite());
  // What was decoded encodes again (it is on the fixed-point grid) and decodes to itself.
  std::uint8_t out[kMaxPlanPayload];
  std::size_t len = 0;
  JointPlan sent;
  const EncodeStatus st = serializePlan(p, out, len, &sent);
  if (st != EncodeStatus::kOk) {
    // The one asymmetry: the decoder takes the most negative integers (-32768 LSB, INT32_MIN),
    // the encoder keeps its range symmetric (±32767, ±2^31-1). Anything else must encode.
    bool most_negative = false;
    for (int j = 0; j < kNumJoints; ++j) {
      most_negative |= getU32(buf + kPlanHeaderBytes + 4 * j) == 0x80000000u;
      most_negative |= getU32(buf + kPlanHeaderBytes + 28 + 4 * j) == 0x80000000u;
    }
    for (int k = 0; k < p.steps; ++k) {
      for (int j = 0; j < kNumJoints; ++j) {
        most_negative |= getU16(buf + 74 + 14 * k + 2 * j) == 0x8000u;
      }
    }
    check(st == EncodeStatus::kOutOfRange && most_negative);
    return;
  }
  check(len == planPayloadBytes(p.steps));
  JointPlan again;
  check(deserializePlan(out, len, again) == DecodeStatus::kOk);
  check(samePlan(again, sent));
  // Through the frames and the reassembler.
  PlanFrames frames;
  const FrameFormat fmt = (data[0] & 1) ? FrameFormat::kFd : FrameFormat::kClassic;
  check(encodePlan(p, fmt, data[0], frames) == EncodeStatus::kOk);
  PlanReassembler r;
  PlanReassembler::Result last = PlanReassembler::Result::kPending;
  for (std::size_t i = frames.count; i-- > 0;) last = r.accept(frames.frames[i]);  // any order
  check(last == PlanReassembler::Result::kComplete);
  check(samePlan(r.plan(), sent));
}

// Arbitrary doubles (NaN, inf, 1e300) into the encoder: a status, never a crash or a wrap.
void encodePath(const std::uint8_t* data, std::size_t size) {
  if (size < 8) return;
  JointPlan p;
  p.steps = static_cast<std::uint8_t>(data[0] & 0x1F);  // 0..31: also bad shapes
  p.dt_us = getU32(data + 1) % 300000;
  p.id = data[5];
  std::size_t off = 8;
  auto next = [&]() {
    double v = 0;
    if (off + 8 <= size) {
      std::memcpy(&v, data + off, 8);
      off += 8;
    }
    return v;
  };
  for (int j = 0; j < kNumJoints; ++j) p.q0[j] = next();
  for (int j = 0; j < kNumJoints; ++j) p.qd0[j] = next();
  for (int k = 0; k < kMaxPlanSteps; ++k) {
    for (int j = 0; j < kNumJoints; ++j) p.u[k][j] = next();
  }
  std::uint8_t out[kMaxPlanPayload];
  std::size_t len = 0;
  JointPlan sent;
  if (serializePlan(p, out, len, &sent) != EncodeStatus::kOk) return;
  JointPlan back;
  check(deserializePlan(out, len, back) == DecodeStatus::kOk);
  check(samePlan(back, sent));
}

void statuswordPath(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return;
  const std::uint16_t sw = getU16(data);
  const canopen::DriveState s = canopen::decodeStatusword(sw);
  check(canopen::toString(s) != nullptr);
  if (s != canopen::DriveState::kUnknown) {
    check(canopen::decodeStatusword(canopen::encodeStatusword(s)) == s);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  statuswordPath(data, size);
  if (data[0] & 0x40) {
    encodePath(data, size);
  } else {
    decodePath(data, size);
  }
  return 0;
}
