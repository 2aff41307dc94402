// hri sweep: a grid of campaigns over the (v_max, d_max) plane, the same R randomised runs in every
// cell (paired), one row of safety and fluency figures per cell and heatmaps. Shardable over all
// (cell, run) pairs (--shard K/N --out DIR, then `hri sweep merge`), or on Slurm (--slurm N).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/campaign_execution.hpp"
#include "app/cli_parse.hpp"
#include "planning/behaviour.hpp"

namespace hri::app {

namespace {
// "LO:HI:STEPS" -> STEPS values from LO to HI (STEPS = 1: LO alone), rounded to 1e-6.
bool parseAxis(const std::string& flag, const std::string& text, std::vector<double>& values,
               std::string& error) {
  error = flag + ": expected LO:HI:STEPS (e.g. 0.2:1.2:6), got '" + text + "'";
  const std::size_t a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos) return false;
  double lo = 0, hi = 0;
  int steps = 0;
  auto num = [](const std::string& s, auto& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
  };
  if (!num(text.substr(0, a), lo) || !num(text.substr(a + 1, b - a - 1), hi) ||
      !num(text.substr(b + 1), steps)) {
    return false;
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo || steps < 1 || steps > 100 ||
      (steps == 1 && hi != lo)) {
    error = flag +
            ": need finite LO <= HI and 1 <= STEPS <= 100 (STEPS 1 only with LO = HI), "
            "got '" +
            text + "'";
    return false;
  }
  values.clear();
  for (int i = 0; i < steps; ++i) {
    const double v = steps == 1 ? lo : lo + (hi - lo) * i / (steps - 1);
    values.push_back(std::round(v * 1e6) / 1e6);
  }
  error.clear();
  return true;
}
}  // namespace

int runSweep(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "merge") == 0) {
    return mergeCampaign("hri sweep", "sweep", argc - 1, argv + 1);
  }
  CLI::App cli{
      "Design sweep: a campaign per (v_max, d_max) cell (hri sweep merge DIR... to merge "
      "shards)",
      "hri sweep"};
  campaign::CampaignSpec spec;
  spec.kind = "sweep";
  spec.runs_per_group = 200;
  CampaignRunOptions o;
  std::string vmax_text, dmax_text;
  cli.add_option("--vmax", vmax_text, "v_max axis LO:HI:STEPS, m/s (e.g. 0.2:1.2:6)")->required();
  cli.add_option("--dmax", dmax_text, "d_max axis LO:HI:STEPS, m (e.g. 0.05:0.3:6)")->required();
  addCampaignSpecOptions(cli, spec, "runs per cell");
  addCampaignRunOptions(cli, o);
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  std::string error;
  if (!parseAxis("--vmax", vmax_text, spec.vmax_axis, error) ||
      !parseAxis("--dmax", dmax_text, spec.dmax_axis, error)) {
    std::fprintf(stderr, "hri sweep: error: %s\n", error.c_str());
    return kExitBadInput;
  }
  if (spec.vmax_axis.size() * spec.dmax_axis.size() * spec.runs_per_group > 100000000) {
    std::fprintf(stderr, "hri sweep: error: more than 1e8 runs\n");
    return kExitBadInput;
  }
  for (double v : spec.vmax_axis) {  // vmax-major: the figures rely on this order
    for (double d : spec.dmax_axis) {
      char id[48];
      std::snprintf(id, sizeof(id), "v%g_d%g", v, d);
      const planning::Behaviour b{id, "custom", v, d};
      if (!planning::validateBehaviour(b, error)) {
        std::fprintf(stderr, "hri sweep: error: cell %s: %s\n", id, error.c_str());
        return kExitBadInput;
      }
      spec.groups.push_back(b);
    }
  }
  return executeCampaign("hri sweep", spec, o, argc, argv);
}

}  // namespace hri::app
