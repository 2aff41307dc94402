#pragma once
// What `hri campaign` and `hri sweep` share: run a spec locally, as one shard (--shard K/N
// --out DIR), or as a Slurm array (--slurm N); merge shard folders; print the table, write the
// JSON report and the figures.
#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

#include "sim/campaign/campaign_runs.hpp"

namespace hri::app {

struct CampaignRunOptions {
  int threads = 2;
  std::string shard;  // "K/N"
  std::string out;    // shard folder
  int slurm = 0;      // > 0: submit as this many array tasks, wait, merge
  std::string report, figures;
  double target_bound = NAN;
};

void addCampaignRunOptions(CLI::App& cli, CampaignRunOptions& o);
// --runs, --duration, --predictor, --scenarios, --weights into the spec.
void addCampaignSpecOptions(CLI::App& cli, campaign::CampaignSpec& spec, const char* runs_help);

// argv: the command's own (argv[0] "hri campaign"), used to resubmit the same job to Slurm.
int executeCampaign(const char* name, const campaign::CampaignSpec& spec,
                    const CampaignRunOptions& o, int argc, char** argv);

// `hri <kind> merge DIR... --report FILE [--figures DIR] [--target-bound B]`.
int mergeCampaign(const char* name, const std::string& kind, int argc, char** argv);

}  // namespace hri::app
