// libFuzzer: the executor <-> host frames (status 0x190, command 0x210, plan transfer report
// 0x290) with valid CRC-8s most of the time, and a make(parse(f)) == f round trip; then the
// whole ExecutorNode fed the same frames on its host bus (plan frames included).
#include <cstdlib>
#include <cstring>

#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

#include "core/executor_node.hpp"

using namespace hri;
using namespace hri::protocol;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool sameBytes(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.len == b.len && std::memcmp(a.data.data(), b.data.data(), a.len) == 0;
}

// 1 selector byte + 8 data bytes per frame.
CanFrame frameFrom(const std::uint8_t* in) {
  static constexpr std::uint32_t kIds[] = {kExecutorStatusId, kExecutorCommandId,
                                           kPlanTransferReportId, kPlanBaseId};
  CanFrame f;
  f.id = kIds[in[0] & 3];
  if (f.id == kPlanBaseId) f.id += (in[0] >> 2) & 0x3F;
  f.len = (in[0] & 0x80) ? static_cast<std::uint8_t>(in[1] & 7) : 8;
  std::memcpy(f.data.data(), in + 1, 8);
  if ((in[0] & 0x40) == 0 && f.len >= 2) sealFrame(f);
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
  std::uint64_t now = 1000000;
  firmware::ArmTxQueue arm;
  firmware::HostTxQueue host;
  for (std::size_t off = 0; off + 9 <= size; off += 9) {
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
    node.step(now, arm, host);
    arm.clear();
    host.clear();
  }
  return 0;
}
