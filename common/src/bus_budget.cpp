#include <hri/protocol/bus_budget.hpp>

#include <cmath>

namespace hri::protocol {
namespace {

int fdLength(int n) {
  if (n <= 8) return n;
  const int sizes[] = {12, 16, 20, 24, 32, 48, 64};
  for (int s : sizes) {
    if (n <= s) return s;
  }
  return 64;
}

}  // namespace

FrameBits classicFrameBits(int n, bool worst) {
  // SOF 1, id 11, RTR 1, IDE 1, r0 1, DLC 4, data 8n, CRC 15, CRC del 1, ACK 2, EOF 7, IFS 3.
  FrameBits b;
  b.nominal_bits = 47.0 + 8.0 * n;
  // Stuffing applies to the 34 + 8n bits from SOF to the end of the CRC.
  if (worst) b.nominal_bits += std::floor((34.0 + 8.0 * n - 1.0) / 4.0);
  return b;
}

FrameBits fdFrameBits(int n, bool worst) {
  n = fdLength(n);
  FrameBits b;
  // Nominal rate: SOF 1, id 11, RRS 1, IDE 1, FDF 1, res 1, BRS 1 (17 bits, stuffed) and, after
  // the switch back, ACK 1, ACK del 1, EOF 7, IFS 3 (12 bits).
  b.nominal_bits = 17.0 + 12.0;
  if (worst) b.nominal_bits += std::floor((17.0 - 1.0) / 4.0);
  // Data rate: ESI 1, DLC 4, data 8n (dynamically stuffed), then stuff count 4 + CRC 17/21 with
  // a fixed stuff bit every 4 bits, CRC delimiter 1.
  const double crc = n <= 16 ? 17.0 : 21.0;
  const double dynamic = 5.0 + 8.0 * n;
  b.data_bits = dynamic + 4.0 + crc + std::ceil((4.0 + crc) / 4.0) + 1.0;
  if (worst) b.data_bits += std::floor((dynamic - 1.0) / 4.0);
  return b;
}

BusBudget computeBusBudget(const BusBudgetConfig& c) {
  BusBudget out;
  if (c.buses < 1 || c.drives < 1 || !(c.cycle_hz > 0) || !(c.nominal_bps > 0) ||
      (c.fd && !(c.data_bps > 0))) {
    out.worst_load = NAN;
    out.nominal_load = NAN;
    return out;
  }
  const int per_bus = (c.drives + c.buses - 1) / c.buses;
  out.drives_on_busiest = per_bus;
  const double ratio = c.fd ? c.nominal_bps / c.data_bps : 0.0;
  auto time = [&](const FrameBits& b) { return b.nominal_bits + b.data_bits * ratio; };
  for (int pass = 0; pass < 2; ++pass) {
    const bool worst = pass == 0;
    // Per cycle: SYNC + per drive RPDO1 and feedback.
    double per_cycle = time(classicFrameBits(0, worst));
    double per_drive = 0;
    double frames = 1;
    if (c.fd) {
      per_drive = time(fdFrameBits(6, worst)) + time(fdFrameBits(10, worst));
      frames += 2.0 * per_bus;
    } else {
      per_drive = time(classicFrameBits(6, worst)) * 2 + time(classicFrameBits(4, worst));
      frames += 3.0 * per_bus;
    }
    per_cycle += per_drive * per_bus;
    double bits_per_s = per_cycle * c.cycle_hz;
    double fps = frames * c.cycle_hz;
    bits_per_s += c.heartbeat_hz * per_bus * time(classicFrameBits(1, worst));
    fps += c.heartbeat_hz * per_bus;
    if (c.plan_hz > 0) {
      const int steps = c.plan_steps < 1 ? 1 : (c.plan_steps > 20 ? 20 : c.plan_steps);
      const double payload = 76.0 + 14.0 * steps;
      const double chunk = c.fd ? 62.0 : 6.0;
      const double per_copy = std::ceil(payload / chunk);
      const double resend = c.plan_resend > 0 ? std::floor(c.plan_resend * per_copy + 0.5) : 0.0;
      const double nframes = per_copy * c.plan_copies + resend;
      const FrameBits fb = c.fd ? fdFrameBits(64, worst) : classicFrameBits(8, worst);
      const double reports = c.plan_reports > 0 ? c.plan_reports : 0;
      bits_per_s += c.plan_hz * (nframes * time(fb) + reports * time(classicFrameBits(8, worst)));
      fps += c.plan_hz * (nframes + reports);
    }
    const double load = bits_per_s / c.nominal_bps;
    if (worst) {
      out.worst_load = load;
      out.cycle_bits_worst = per_cycle;
      out.frames_per_second = fps;
    } else {
      out.nominal_load = load;
    }
  }
  return out;
}

}  // namespace hri::protocol
