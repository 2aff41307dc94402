// hri can-budget [--rate HZ] [--fd] [--buses K] ...: worst-case load of the arm CAN bus(es) for a
// configuration (the pure function hri::protocol::computeBusBudget; arithmetic in
// docs/protocol.md). Exit 0 when the busiest bus is at most --limit (60%), 1 when above.
#include <cmath>
#include <cstdio>
#include <string>

#include <hri/protocol/bus_budget.hpp>

#include "app/cli_parse.hpp"

namespace hri::app {

int runCanBudget(int argc, char** argv) {
  CLI::App cli{"Worst-case CAN bus load of the 7 joint drives (CiA 402 PDOs + SYNC + heartbeats)",
               "hri can-budget"};
  protocol::BusBudgetConfig c;
  double limit = 0.60;
  cli.add_option("--rate", c.cycle_hz, "bus cycle (SYNC) rate in Hz")
      ->check(hri::cli::inRange(1.0, 100000.0))
      ->capture_default_str();
  cli.add_flag("--fd", c.fd, "CAN FD with bit-rate switch (feedback in one 12-byte TPDO)");
  cli.add_option("--buses", c.buses, "arm buses, drives split evenly")
      ->check(hri::cli::inRange(1, 7))
      ->capture_default_str();
  cli.add_option("--drives", c.drives, "number of drives")
      ->check(hri::cli::inRange(1, 127))
      ->capture_default_str();
  cli.add_option("--bitrate", c.nominal_bps, "nominal bit rate, bit/s")
      ->check(hri::cli::inRange(10e3, 1e6))
      ->capture_default_str();
  cli.add_option("--data-bitrate", c.data_bps, "FD data-phase bit rate, bit/s")
      ->check(hri::cli::inRange(1e6, 8e6))
      ->capture_default_str();
  cli.add_option("--plan-rate", c.plan_hz,
                 "plans per second sharing the busiest bus (0: plans on a separate host bus)")
      ->check(hri::cli::inRange(0.0, 1000.0))
      ->capture_default_str();
  cli.add_option("--plan-steps", c.plan_steps, "steps per plan")
      ->check(hri::cli::inRange(1, 20))
      ->capture_default_str();
  cli.add_option("--plan-copies", c.plan_copies, "times each plan is sent")
      ->check(hri::cli::inRange(1, 5))
      ->capture_default_str();
  cli.add_option("--plan-resend", c.plan_resend,
                 "resent frames per plan at most this x its frame count, plus " +
                     std::to_string(c.plan_reports) + " transfer reports (0: no repeat requests)")
      ->check(CLI::Range(0.0, 4.0))
      ->capture_default_str();
  cli.add_option("--limit", limit, "highest acceptable worst-case load (fraction)")
      ->check(hri::cli::inRange(0.01, 1.0))
      ->capture_default_str();
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  if (!(c.plan_resend >= 0)) {  // NaN passes CLI::Range
    std::fprintf(stderr, "hri can-budget: error: --plan-resend must be in 0..4\n");
    return kExitBadInput;
  }
  if (c.plan_resend == 0) c.plan_reports = 0;

  const protocol::BusBudget b = protocol::computeBusBudget(c);
  if (!std::isfinite(b.worst_load)) {
    std::fprintf(stderr, "hri can-budget: error: configuration has no meaningful budget\n");
    return kExitBadInput;
  }
  std::printf("configuration   : %d drives on %d %s bus(es) at %.0f kbit/s%s, cycle %.1f Hz\n",
              c.drives, c.buses, c.fd ? "CAN FD" : "classic CAN", c.nominal_bps / 1e3,
              c.fd ? " (data phase)" : "", c.cycle_hz);
  if (c.fd) std::printf("data bit rate   : %.0f kbit/s\n", c.data_bps / 1e3);
  std::printf("busiest bus     : %d drives, %.0f bit-times per cycle (worst-case stuffing)\n",
              b.drives_on_busiest, b.cycle_bits_worst);
  std::printf("frames          : %.0f per second\n", b.frames_per_second);
  if (c.plan_hz > 0) {
    std::printf(
        "plans           : %.1f/s x %d copies + resend <= %.1f x frames and %d reports"
        ", N = %d, on this bus\n",
        c.plan_hz, c.plan_copies, c.plan_resend, c.plan_reports, c.plan_steps);
  }
  std::printf("load            : %.1f%% worst case, %.1f%% without stuff bits\n",
              100 * b.worst_load, 100 * b.nominal_load);
  const bool ok = b.worst_load <= limit;
  std::printf("verdict         : %s (limit %.0f%%)\n", ok ? "fits" : "DOES NOT FIT", 100 * limit);
  return ok ? kExitOk : kExitFailed;
}

}  // namespace hri::app
