#pragma once
// The figures of a campaign report (per behaviour: unsafe-run bounds, closest approach) and of a
// sweep report (heatmaps over the (v_max, d_max) grid), drawn through host/plot.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign_runs.hpp"

namespace hri::app {

// Writes campaign.png/.svg, or sweep_fluency and sweep_safety .png/.svg, into `dir`.
bool writeCampaignFigures(const std::string& dir, const nlohmann::json& report,
                          const std::vector<campaign::RunRecord>& records, std::string& error);

}  // namespace hri::app
