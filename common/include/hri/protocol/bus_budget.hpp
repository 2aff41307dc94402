#pragma once
// Worst-case CAN bus load of the arm bus(es): a pure function (docs/protocol.md has the
// arithmetic). Classic frame, 11-bit id, n data bytes: 47 + 8n bits incl. 3 bits interframe
// space, plus at most floor((34 + 8n - 1) / 4) stuff bits (111 / 135 bits for n = 8).
// CAN FD with bit-rate switch: arbitration and tail at the nominal rate, data phase at the data
// rate, with dynamic stuffing worst case and the fixed stuff bits of the FD CRC field.
#include <cstdint>

namespace hri::protocol {

struct FrameBits {
  double nominal_bits = 0;  // at the nominal (arbitration) rate
  double data_bits = 0;     // at the data rate (FD only; 0 for classic)
};
FrameBits classicFrameBits(int data_bytes, bool worst_case_stuffing);
FrameBits fdFrameBits(int data_bytes, bool worst_case_stuffing);  // rounds up to a valid FD length

struct BusBudgetConfig {
  double cycle_hz = 250;  // SYNC / PDO cycle
  int buses = 1;          // arm buses; drives split as evenly as possible
  bool fd = false;
  int drives = 7;
  double nominal_bps = 1e6;
  double data_bps = 5e6;     // FD data phase
  double heartbeat_hz = 10;  // per drive (producer time 100 ms)
  double plan_hz = 0;        // plans sharing bus 0 (0: plans on a separate host bus)
  int plan_steps = 10;
  int plan_copies = 1;
  // Repeat requests for lost frames (docs/protocol.md): the host resends at most
  // plan_resend x a plan's frame count per plan, the executor sends at most plan_reports
  // transfer reports (8 bytes) per plan, on the same bus. 0 / 0: plans sent blind.
  double plan_resend = 1.0;
  int plan_reports = 10;
};
struct BusBudget {
  double worst_load = 0;    // of the busiest bus, 0..1+
  double nominal_load = 0;  // without stuff bits
  int drives_on_busiest = 0;
  double cycle_bits_worst = 0;   // bits-equivalent at the nominal rate per cycle on the busiest bus
  double frames_per_second = 0;  // busiest bus
};
// Per cycle on each bus: one SYNC (0 bytes), per drive one RPDO1 (6 bytes), one TPDO1 (6 bytes)
// and, classic only, one TPDO2 (4 bytes); with FD the feedback is one 10 -> 12 byte TPDO.
BusBudget computeBusBudget(const BusBudgetConfig& c);

}  // namespace hri::protocol
