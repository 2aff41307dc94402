#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

namespace hri::protocol {

CanFrame makeExecutorStatus(const ExecutorStatus& s, std::uint8_t counter) {
  CanFrame f;
  f.id = kExecutorStatusId;
  f.len = 8;
  f.data[1] = counter;
  f.data[2] = s.mode;
  f.data[3] = s.fault_flags;
  putU16(f.data.data() + 4, s.last_plan_id);
  putU16(f.data.data() + 6, s.time_ms);
  sealFrame(f);
  return f;
}

bool parseExecutorStatus(const CanFrame& f, ExecutorStatus& s) {
  if (f.fd || f.extended || f.id != kExecutorStatusId || f.len != 8 || !frameCrcOk(f)) {
    return false;
  }
  s.mode = f.data[2];
  s.fault_flags = f.data[3];
  s.last_plan_id = getU16(f.data.data() + 4);
  s.time_ms = getU16(f.data.data() + 6);
  return true;
}

CanFrame makeExecutorCommand(ExecutorCommand c, std::uint8_t counter) {
  CanFrame f;
  f.id = kExecutorCommandId;
  f.len = 8;
  f.data[1] = counter;
  f.data[2] = static_cast<std::uint8_t>(c);
  sealFrame(f);
  return f;
}

bool parseExecutorCommand(const CanFrame& f, ExecutorCommand& c) {
  if (f.fd || f.extended || f.id != kExecutorCommandId || f.len != 8 || !frameCrcOk(f)) {
    return false;
  }
  if (f.data[2] > 1) return false;
  for (int i = 3; i < 8; ++i) {
    if (f.data[i] != 0) return false;
  }
  c = static_cast<ExecutorCommand>(f.data[2]);
  return true;
}

CanFrame makePlanTransferReport(const PlanTransferReport& r, std::uint8_t counter) {
  CanFrame f;
  f.id = kPlanTransferReportId;
  f.len = 8;
  f.data[1] = counter;
  f.data[2] = r.base;
  f.data[3] = static_cast<std::uint8_t>((r.first & 0x3F) | (r.header_seen ? kReportHeaderSeen : 0) |
                                        (r.complete ? kReportComplete : 0));
  putU32(f.data.data() + 4, r.received);
  sealFrame(f);
  return f;
}

bool parsePlanTransferReport(const CanFrame& f, PlanTransferReport& r) {
  if (f.fd || f.extended || f.id != kPlanTransferReportId || f.len != 8 || !frameCrcOk(f)) {
    return false;
  }
  r.base = f.data[2];
  r.first = static_cast<std::uint8_t>(f.data[3] & 0x3F);
  r.header_seen = (f.data[3] & kReportHeaderSeen) != 0;
  r.complete = (f.data[3] & kReportComplete) != 0;
  r.received = getU32(f.data.data() + 4);
  return true;
}

}  // namespace hri::protocol
