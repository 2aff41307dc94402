#pragma once
// The report of a campaign or sweep from its run records: per group (behaviour or cell) the
// safety counts with their exact binomial statistics and the fluency figures. A pure function of
// the records, so a merged set of shards gives the same report as one unsharded run. Wall-time
// figures (MPC solve times, run rate) live under "timing" keys: not part of that comparison.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign_runs.hpp"

namespace hri::campaign {

// {"count", "runs", "rate", "ci95": [lo, hi] (two-sided Clopper-Pearson),
//  "upper95_one_sided"}.
nlohmann::json failureStats(long count, long runs);

// `records` of all groups, each run exactly once (any order). target_bound: also say how many
// failure-free runs a one-sided 95 % upper bound of that size needs, and per group how many more.
nlohmann::json buildReport(const CampaignSpec& spec, std::vector<RunRecord> records,
                           std::optional<double> target_bound);

// Removes every "timing" member, at any depth: what is left is the comparable report.
nlohmann::json withoutTiming(nlohmann::json j);

}  // namespace hri::campaign
