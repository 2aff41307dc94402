// hri campaign: the long passive-safety campaign. For every behaviour, RUNS randomised runs cycling
// through the scenarios (random start times, offsets, hand speeds), and a table of unsafe runs with
// their exact 95 % bounds, contacts, clearance and fluency. Shardable (--shard K/N --out DIR, then
// `hri campaign merge`) and submittable to Slurm (--slurm N): docs/results.md.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/campaign_execution.hpp"
#include "app/cli_parse.hpp"
#include "planning/behaviour.hpp"

namespace hri::app {

int runCampaign(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "merge") == 0) {
    return mergeCampaign("hri campaign", "campaign", argc - 1, argv + 1);
  }
  CLI::App cli{
      "Randomised passive-safety campaign over all behaviours (hri campaign merge DIR... "
      "to merge shards)",
      "hri campaign"};
  campaign::CampaignSpec spec;
  spec.kind = "campaign";
  CampaignRunOptions o;
  addCampaignSpecOptions(cli, spec, "runs per behaviour");
  std::vector<std::string> only;
  cli.add_option("--behaviours", only, "run only these presets (default: all)");
  addCampaignRunOptions(cli, o);
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  for (const std::string& id : only) {
    if (planning::activeBehaviours().find(id) == nullptr) {
      std::fprintf(stderr, "hri campaign: error: --behaviours: unknown preset '%s'\n", id.c_str());
      return kExitBadInput;
    }
  }
  for (const planning::Behaviour& b : planning::activeBehaviours().presets) {
    if (only.empty() || std::find(only.begin(), only.end(), b.id) != only.end()) {
      spec.groups.push_back(b);
    }
  }
  return executeCampaign("hri campaign", spec, o, argc, argv);
}

}  // namespace hri::app
