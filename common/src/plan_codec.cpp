#include <hri/protocol/crc.hpp>
#include <hri/protocol/plan_codec.hpp>

#include <cmath>
#include <cstring>

namespace hri::protocol {
namespace {

bool toInt(double value, double lsb, double lo, double hi, std::int64_t& out) {
  if (!std::isfinite(value)) return false;
  const double scaled = std::nearbyint(value / lsb);
  if (scaled < lo || scaled > hi) return false;
  out = static_cast<std::int64_t>(scaled);
  return true;
}

}  // namespace

const char* toString(EncodeStatus s) {
  switch (s) {
    case EncodeStatus::kOk:
      return "ok";
    case EncodeStatus::kBadShape:
      return "plan has 0 or more than 20 steps, or dt = 0";
    case EncodeStatus::kNotFinite:
      return "plan holds NaN or infinity";
    case EncodeStatus::kOutOfRange:
      return "plan value outside its fixed-point range";
  }
  return "?";
}

const char* toString(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kTooShort:
      return "payload shorter than a plan header";
    case DecodeStatus::kBadVersion:
      return "unknown plan version";
    case DecodeStatus::kBadSteps:
      return "step count not in 1..20";
    case DecodeStatus::kBadLength:
      return "payload length does not match the step count";
    case DecodeStatus::kBadCrc:
      return "plan CRC-16 mismatch";
    case DecodeStatus::kBadDt:
      return "dt is zero";
  }
  return "?";
}

EncodeStatus serializePlan(const JointPlan& plan, std::uint8_t* out, std::size_t& len,
                           JointPlan* sent) {
  if (plan.steps == 0 || plan.steps > kMaxPlanSteps || plan.dt_us == 0) {
    return EncodeStatus::kBadShape;
  }
  if (!plan.q0.allFinite() || !plan.qd0.allFinite()) return EncodeStatus::kNotFinite;
  for (int k = 0; k < plan.steps; ++k) {
    if (!plan.u[k].allFinite()) return EncodeStatus::kNotFinite;
  }
  JointPlan q = plan;  // quantised copy
  out[0] = kPlanVersion;
  out[1] = plan.steps;
  putU32(out + 2, plan.id);
  putU64(out + 6, plan.start_time_us);
  putU32(out + 14, plan.dt_us);
  std::size_t p = kPlanHeaderBytes;
  constexpr double kI32 = 2147483647.0;
  for (int j = 0; j < kNumJoints; ++j) {
    std::int64_t v = 0;
    if (!toInt(plan.q0[j], kPositionLsb, -kI32, kI32, v)) return EncodeStatus::kOutOfRange;
    putU32(out + p + 4 * j, static_cast<std::uint32_t>(static_cast<std::int32_t>(v)));
    q.q0[j] = static_cast<double>(v) * kPositionLsb;
    if (!toInt(plan.qd0[j], kVelocityLsb, -kI32, kI32, v)) return EncodeStatus::kOutOfRange;
    putU32(out + p + 28 + 4 * j, static_cast<std::uint32_t>(static_cast<std::int32_t>(v)));
    q.qd0[j] = static_cast<double>(v) * kVelocityLsb;
  }
  p += 56;
  // Error feedback: quantise each step so the quantised velocity follows the exact one.
  const double dt = plan.dt_us * 1e-6;
  JointVector v_exact = plan.qd0;
  JointVector v_quant = q.qd0;
  for (int k = 0; k < plan.steps; ++k) {
    v_exact += plan.u[k] * dt;
    for (int j = 0; j < kNumJoints; ++j) {
      const double wanted = (v_exact[j] - v_quant[j]) / dt;
      std::int64_t a = 0;
      if (!toInt(wanted, kAccelerationLsb, -32767.0, 32767.0, a)) return EncodeStatus::kOutOfRange;
      putU16(out + p + 2 * j, static_cast<std::uint16_t>(static_cast<std::int16_t>(a)));
      q.u[k][j] = static_cast<double>(a) * kAccelerationLsb;
    }
    v_quant += q.u[k] * dt;
    p += 2 * kNumJoints;
  }
  for (int k = plan.steps; k < kMaxPlanSteps; ++k) q.u[k].setZero();
  putU16(out + p, crc16Ccitt(out, p));
  len = p + 2;
  if (sent != nullptr) *sent = q;
  return EncodeStatus::kOk;
}

DecodeStatus deserializePlan(const std::uint8_t* in, std::size_t len, JointPlan& out) {
  if (len < kPlanHeaderBytes) return DecodeStatus::kTooShort;
  if (in[0] != kPlanVersion) return DecodeStatus::kBadVersion;
  const int steps = in[1];
  if (steps < 1 || steps > kMaxPlanSteps) return DecodeStatus::kBadSteps;
  const std::size_t need = planPayloadBytes(steps);
  if (len < need) return DecodeStatus::kBadLength;
  if (crc16Ccitt(in, need - 2) != getU16(in + need - 2)) return DecodeStatus::kBadCrc;
  JointPlan p;
  p.steps = static_cast<std::uint8_t>(steps);
  p.id = getU32(in + 2);
  p.start_time_us = getU64(in + 6);
  p.dt_us = getU32(in + 14);
  if (p.dt_us == 0) return DecodeStatus::kBadDt;
  std::size_t o = kPlanHeaderBytes;
  for (int j = 0; j < kNumJoints; ++j) {
    p.q0[j] = static_cast<std::int32_t>(getU32(in + o + 4 * j)) * kPositionLsb;
    p.qd0[j] = static_cast<std::int32_t>(getU32(in + o + 28 + 4 * j)) * kVelocityLsb;
  }
  o += 56;
  for (int k = 0; k < steps; ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      p.u[k][j] = static_cast<std::int16_t>(getU16(in + o + 2 * j)) * kAccelerationLsb;
    }
    o += 2 * kNumJoints;
  }
  out = p;
  return DecodeStatus::kOk;
}

std::uint8_t frameCrc(const CanFrame& f) {
  const std::uint8_t id[2] = {static_cast<std::uint8_t>(f.id),
                              static_cast<std::uint8_t>(f.id >> 8)};
  std::uint8_t reg = crc8J1850Update(0xFF, id, 2);
  const std::size_t len = f.len > kFdMaxLen ? kFdMaxLen : f.len;
  if (len > 1) reg = crc8J1850Update(reg, f.data.data() + 1, len - 1);
  return static_cast<std::uint8_t>(reg ^ 0xFF);
}
void sealFrame(CanFrame& f) {
  f.data[0] = frameCrc(f);
}
bool frameCrcOk(const CanFrame& f) {
  return f.len >= 2 && f.data[0] == frameCrc(f);
}

EncodeStatus encodePlan(const JointPlan& plan, FrameFormat format, std::uint8_t counter_base,
                        PlanFrames& out, JointPlan* sent) {
  std::uint8_t payload[kMaxPlanPayload];
  std::size_t len = 0;
  const EncodeStatus st = serializePlan(plan, payload, len, sent);
  if (st != EncodeStatus::kOk) return st;
  const std::size_t chunk = chunkBytes(format);
  out.count = (len + chunk - 1) / chunk;
  for (std::size_t i = 0; i < out.count; ++i) {
    CanFrame& f = out.frames[i];
    f = CanFrame{};
    f.id = kPlanBaseId + static_cast<std::uint32_t>(i);
    f.fd = format == FrameFormat::kFd;
    f.brs = f.fd;
    f.len = static_cast<std::uint8_t>(chunk + 2);
    f.data[1] = static_cast<std::uint8_t>(counter_base + i);
    const std::size_t from = i * chunk;
    const std::size_t n = (len - from) < chunk ? (len - from) : chunk;
    std::memcpy(f.data.data() + 2, payload + from, n);
    sealFrame(f);
  }
  return EncodeStatus::kOk;
}

void PlanReassembler::reset() {
  slots_ = {};
  clock_ = 0;
  generation_ = 0;
}

PlanReassembler::Slot* PlanReassembler::slotFor(std::uint8_t base, std::uint8_t chunk) {
  for (Slot& s : slots_) {
    if (s.used && s.base == base && s.chunk == chunk) return &s;
  }
  Slot* victim = &slots_[0];
  for (Slot& s : slots_) {
    if (!s.used) {
      victim = &s;
      break;
    }
    if (s.touched < victim->touched) victim = &s;
  }
  if (victim->used && !victim->done) ++counters_.abandoned;
  victim->used = true;
  victim->done = false;
  victim->base = base;
  victim->chunk = chunk;
  victim->received = 0;
  victim->generation = ++generation_;
  return victim;
}

PlanReassembler::TransferView PlanReassembler::newestTransfer() const {
  const Slot* newest = nullptr;
  for (const Slot& s : slots_) {
    if (s.generation != 0 && (newest == nullptr || s.generation > newest->generation)) {
      newest = &s;
    }
  }
  TransferView v;
  if (newest == nullptr || !newest->used) return v;
  v.valid = true;
  v.done = newest->done;
  v.base = newest->base;
  v.generation = newest->generation;
  v.received = newest->received;
  if ((newest->received & 1u) != 0) {
    const int steps = newest->bytes[1];
    if (steps >= 1 && steps <= kMaxPlanSteps) {
      v.frames = static_cast<int>((planPayloadBytes(steps) + newest->chunk - 1) / newest->chunk);
    }
  }
  return v;
}

PlanReassembler::Result PlanReassembler::accept(const CanFrame& f) {
  if (!isPlanFrame(f)) return Result::kNotPlanFrame;
  ++counters_.frames;
  const std::size_t index = f.id - kPlanBaseId;
  const bool classic = !f.fd && f.len == 8;
  const bool fd = f.fd && f.len == 64;
  if (!classic && !fd) {
    ++counters_.format_errors;
    return Result::kRejected;
  }
  if (!frameCrcOk(f)) {
    ++counters_.crc_errors;
    return Result::kRejected;
  }
  const std::uint8_t chunk = static_cast<std::uint8_t>(f.len - 2);
  if ((index + 1) * chunk > sizeof(Slot{}.bytes)) {
    ++counters_.format_errors;
    return Result::kRejected;
  }
  const std::uint8_t base = static_cast<std::uint8_t>(f.data[1] - index);
  Slot* s = slotFor(base, chunk);
  s->touched = ++clock_;
  if (s->done) {
    ++counters_.duplicates;
    return Result::kDuplicate;
  }
  std::uint8_t* dst = s->bytes.data() + index * chunk;
  const std::uint64_t bit = std::uint64_t{1} << index;
  if (s->received & bit) {
    if (std::memcmp(dst, f.data.data() + 2, chunk) == 0) {
      ++counters_.duplicates;
      return Result::kDuplicate;
    }
    ++counters_.conflicts;
    s->used = false;
    return Result::kRejected;
  }
  std::memcpy(dst, f.data.data() + 2, chunk);
  s->received |= bit;
  return tryComplete(*s);
}

PlanReassembler::Result PlanReassembler::tryComplete(Slot& s) {
  if ((s.received & 1u) == 0) return Result::kPending;  // header not yet here
  const int steps = s.bytes[1];
  if (steps < 1 || steps > kMaxPlanSteps || s.bytes[0] != kPlanVersion) {
    ++counters_.payload_errors;
    last_decode_ =
        steps < 1 || steps > kMaxPlanSteps ? DecodeStatus::kBadSteps : DecodeStatus::kBadVersion;
    s.used = false;
    return Result::kRejected;
  }
  const std::size_t len = planPayloadBytes(steps);
  const std::size_t frames = (len + s.chunk - 1) / s.chunk;
  const std::uint64_t all = frames >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << frames) - 1;
  if ((s.received & ~all) != 0) {  // a frame beyond this plan's end: not one plan
    ++counters_.format_errors;
    s.used = false;
    return Result::kRejected;
  }
  if ((s.received & all) != all) return Result::kPending;
  last_decode_ = deserializePlan(s.bytes.data(), len, plan_);
  if (last_decode_ != DecodeStatus::kOk) {
    ++counters_.payload_errors;
    s.used = false;
    return Result::kRejected;
  }
  s.done = true;
  ++counters_.completed;
  return Result::kComplete;
}

}  // namespace hri::protocol
