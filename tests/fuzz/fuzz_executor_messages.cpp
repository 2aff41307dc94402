// libFuzzer: the executor <-> host frames (status 0x190, command 0x210, plan transfer report
// 0x290) with valid CRC-8s most of the time, and a make(parse(f)) == f round trip; then the
// whole ExecutorNode fed the same frames on its host bus (plan frames included: the seed corpus
// holds the frames of whole plans, so mutations reach the reassembler's CRC-16 and the
// executor's plan validation).
#include <cstdlib>
#include <cstring>

#include <hri/protocol/canopen.hpp>
#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

#include "firmware/core/executor_node.hpp"

using namespace hri;
using namespace hri::protocol;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool sameBytes(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.len == b.len && std::memcmp(a.data.data(), b.data.data(), a.len) == 0;
}

// 10 bytes per frame: kind (bits 0-1: status, command, report, plan; bits 2-7: plan frame
// index), flags (bit 0: leave the CRC-8 as it is, bit 1: a short frame), 8 data bytes.
constexpr std::size_t kRecord = 10;
CanFrame frameFrom(const std::uint8_t* in) {
  static constexpr std::uint32_t kIds[] = {kExecutorStatusId, kExecutorCommandId,
                                           kPlanTransferReportId, kPlanBaseId};
  CanFrame f;
  f.id = kIds[in[0] & 3];
  if (f.id == kPlanBaseId) f.id += in[0] >> 2;
  f.len = (in[1] & 2) ? static_cast<std::uint8_t>(in[2] & 7) : 8;
  std::memcpy(f.data.data(), in + 2, 8);
  if ((in[1] & 1) == 0 && f.len >= 2) sealFrame(f);
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static firmware::ExecutorNode node;
  static bool init = false;
  if (!init) {
    node.init(firmware::ExecutorNodeConfig{}, 1000000);
    init = true;
  }
  static std::uint64_t now = 1000000;  // the node lives across inputs: time only goes forward
  firmware::ArmTxQueue arm;
  firmware::HostTxQueue host;
  for (std::size_t off = 0; off + kRecord <= size; off += kRecord) {
    const CanFrame f = frameFrom(data + off);
    ExecutorStatus s;
    if (parseExecutorStatus(f, s)) check(sameBytes(makeExecutorStatus(s, f.data[1]), f));
    ExecutorCommand c;
    if (parseExecutorCommand(f, c)) check(sameBytes(makeExecutorCommand(c, f.data[1]), f));
    PlanTransferReport r;
    if (parsePlanTransferReport(f, r)) {
      const CanFrame g = makePlanTransferReport(r, f.data[1]);
      PlanTransferReport r2;
      check(parsePlanTransferReport(g, r2));
      check(r2.base == r.base && r2.first == r.first && r2.complete == r.complete &&
            r2.header_seen == r.header_seen && r2.received == r.received);
    }
    node.onHostFrame(f, now);
    now += 1000;
    // Seven drives in Operation Enabled at q = 0, so plans reach the executor's validation.
    for (std::uint8_t n = 1; n <= 7; ++n) {
      node.onArmFrame(canopen::makeHeartbeat(n, canopen::NmtState::kOperational), now);
      node.onArmFrame(
          canopen::makeTpdo1(
              n, {canopen::encodeStatusword(canopen::DriveState::kOperationEnabled), 0}),
          now);
      node.onArmFrame(canopen::makeTpdo2(n, 0), now);
    }
    node.step(now, arm, host);
    arm.clear();
    host.clear();
  }
  return 0;
}
