// libFuzzer: CiA 402 / CANopen on the arm bus. Every CANopen parser with a round trip, the
// drive-side state machine and the host-side Cia402Master on arbitrary controlwords and
// statuswords, and the executor's DriveManager fed arbitrary arm-bus frames.
#include <cstdlib>
#include <cstring>

#include <hri/protocol/canopen.hpp>

#include "firmware/core/drive_manager.hpp"

using namespace hri;
using namespace hri::canopen;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool sameBytes(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.len == b.len && std::memcmp(a.data.data(), b.data.data(), a.len) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static firmware::DriveManager drives;
  static bool init = false;
  if (!init) {
    drives.init(firmware::DriveManagerConfig{}, 0);
    init = true;
  }
  static Cia402Master master;
  std::uint64_t now = 0;
  firmware::ArmTxQueue tx;
  // 11 bytes per frame: id (2), len (1), data (8).
  for (std::size_t off = 0; off + 11 <= size; off += 11) {
    const std::uint8_t* in = data + off;
    CanFrame f;
    f.id = (in[0] | (in[1] << 8)) & 0x7FF;
    f.len = static_cast<std::uint8_t>(in[2] % 9);
    std::memcpy(f.data.data(), in + 3, 8);
    std::uint8_t node = 0;
    NmtCommand cmd;
    NmtState st;
    Emcy e;
    DrivePdoCommand c;
    DriveTpdo1 t;
    std::int32_t v;
    if (parseNmt(f, cmd, node)) check(sameBytes(makeNmt(cmd, node), f));
    if (parseHeartbeat(f, node, st)) {  // bit 7 is the node-guarding toggle bit: not kept
      const CanFrame g = makeHeartbeat(node, st);
      check(g.id == f.id && g.len == 1 && g.data[0] == (f.data[0] & 0x7F));
    }
    if (parseEmcy(f, node, e)) check(sameBytes(makeEmcy(node, e), f));
    if (parseRpdo1(f, node, c)) check(sameBytes(makeRpdo1(node, c), f));
    if (parseTpdo1(f, node, t)) check(sameBytes(makeTpdo1(node, t), f));
    if (parseTpdo2(f, node, v)) check(sameBytes(makeTpdo2(node, v), f));
    (void)isSync(f);
    // State machines on the same bytes.
    const std::uint16_t word = static_cast<std::uint16_t>(in[3] | (in[4] << 8));
    const DriveState s = decodeStatusword(word);
    const DriveState n = nextDriveState(s, word, (in[5] & 1) != 0);
    check(toString(n) != nullptr);
    (void)master.next(s, in[5] & 2, in[5] & 4, in[5] & 8);
    drives.onFrame(f, now);
    now += 1000 * (in[2] >> 4);
    if (in[2] & 8) {
      JointVector qd = JointVector::Zero();
      drives.process(now, qd, (in[5] & 16) != 0, tx);
      tx.clear();
      (void)drives.takeEvent();
    }
  }
  return 0;
}
