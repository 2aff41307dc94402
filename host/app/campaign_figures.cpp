#include "app/campaign_figures.hpp"

#include <cmath>
#include <filesystem>

#include "planning/behaviour.hpp"
#include "plot/figure_writer.hpp"

namespace hri::app {

namespace {
nlohmann::json campaignFigure(const std::string& dir, const nlohmann::json& report,
                              const std::vector<campaign::RunRecord>& records) {
  nlohmann::json groups = nlohmann::json::array();
  for (const nlohmann::json& g : report["behaviours"]) {
    nlohmann::json entry = g;
    entry.erase("unsafe_run_list");
    entry["run_min_clearance_m"] = nlohmann::json::array();
    groups.push_back(entry);
  }
  for (const campaign::RunRecord& r : records) {
    if (std::isfinite(r.min_clearance_m)) {
      groups[static_cast<std::size_t>(r.group)]["run_min_clearance_m"].push_back(r.min_clearance_m);
    }
  }
  const nlohmann::json& spec = report["spec"];
  char title[160];
  std::snprintf(title, sizeof(title), "Campaign: %d runs per behaviour, %g s each, predictor %s",
                spec["runs_per_group"].get<int>(), spec["duration_s"].get<double>(),
                spec["predictor"].get<std::string>().c_str());
  nlohmann::json fig = {
      {"kind", "campaign"}, {"out", dir + "/campaign"}, {"title", title}, {"groups", groups}};
  if (report.contains("target_bound")) fig["target_bound"] = report["target_bound"]["bound"];
  return fig;
}

// One heatmap panel: value(cell) on the dmax x vmax grid (rows: dmax).
template <typename Value>
nlohmann::json metric(const nlohmann::json& cells, std::size_t nv, std::size_t nd,
                      const char* title, const char* unit, const char* fmt, Value value,
                      const char* cmap = "viridis", bool log = false) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < nd; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t j = 0; j < nv; ++j) row.push_back(value(cells[j * nd + i]));
    rows.push_back(row);
  }
  return {{"title", title}, {"unit", unit}, {"fmt", fmt},
          {"cmap", cmap},   {"log", log},   {"values", rows}};
}

nlohmann::json sweepFigures(const std::string& dir, const nlohmann::json& report) {
  const nlohmann::json& spec = report["spec"];
  const nlohmann::json& cells = report["cells"];
  // Cells are ordered vmax-major (see hri sweep), the axes as in the spec.
  std::vector<double> vx, dy;
  for (const nlohmann::json& c : cells) {
    const double v = c["vmax"].get<double>(), d = c["dmax"].get<double>();
    if (vx.empty() || vx.back() != v) vx.push_back(v);
    if (vx.size() == 1) dy.push_back(d);
  }
  const std::size_t nv = vx.size(), nd = dy.size();
  auto num = [](const char* key) { return [key](const nlohmann::json& c) { return c[key]; }; };
  auto pct = [](const nlohmann::json& v) {
    return v.is_number() ? nlohmann::json(100.0 * v.get<double>()) : nlohmann::json();
  };
  nlohmann::json fluency = nlohmann::json::array({
      metric(cells, nv, nd, "Task time per move", "s", ".2f", num("task_time_per_move_s"),
             "viridis_r"),
      metric(cells, nv, nd, "First deviation (median run)", "hand distance (m)", ".2f",
             num("first_deviation_median_m")),
      metric(cells, nv, nd, "Peak / nominal EE speed while avoiding", "ratio", ".2f",
             num("peak_over_nominal_speed_median")),
      metric(
          cells, nv, nd, "Infeasible MPC cycles", "% of cycles", ".1f",
          [&](const nlohmann::json& c) { return pct(c["infeasible_share"]); }, "magma_r"),
      metric(cells, nv, nd, "Closest approach (median run)", "m", ".3f",
             num("median_run_min_clearance_m")),
      metric(cells, nv, nd, "Moves completed per run", "moves", ".2f",
             [&](const nlohmann::json& c) {
               return c["moves_completed"].get<double>() / c["runs"].get<double>();
             }),
  });
  nlohmann::json safety = nlohmann::json::array({
      metric(
          cells, nv, nd, "Unsafe runs", "runs", ".0f",
          [](const nlohmann::json& c) { return c["unsafe_runs"]["count"]; }, "Reds"),
      metric(
          cells, nv, nd, "Unsafe-run probability, 95 % upper bound", "per run (one-sided CP)",
          ".2g", [](const nlohmann::json& c) { return c["unsafe_runs"]["upper95_one_sided"]; },
          "Reds", true),
      metric(
          cells, nv, nd, "Runs with contact (any, mostly at rest)", "% of runs", ".1f",
          [&](const nlohmann::json& c) { return pct(c["contact_runs"]["rate"]); }, "Oranges"),
      metric(cells, nv, nd, "Closest approach (all runs)", "m", ".3f", num("min_clearance_m"),
             "viridis"),
      metric(
          cells, nv, nd, "MPC cycle p99 (median run; machine-dependent)", "ms", ".2f",
          [](const nlohmann::json& c) { return c["timing"]["mpc_p99_ms_median_run"]; }, "cividis"),
  });
  nlohmann::json marks = nlohmann::json::array();
  for (const planning::Behaviour& b : planning::activeBehaviours().presets) {
    marks.push_back({{"id", b.id}, {"vmax", b.v_max}, {"dmax", b.d_max}});
  }
  char title[200];
  std::snprintf(title, sizeof(title),
                "Sweep: %d runs per cell, %g s each, predictor %s (red frames: presets B1-B4)",
                spec["runs_per_group"].get<int>(), spec["duration_s"].get<double>(),
                spec["predictor"].get<std::string>().c_str());
  const nlohmann::json axes = {{"vmax", vx}, {"dmax", dy}};
  nlohmann::json a = {{"kind", "sweep"},
                      {"out", dir + "/sweep_fluency"},
                      {"title", title},
                      {"metrics", fluency},
                      {"marks", marks}};
  nlohmann::json b = {{"kind", "sweep"},
                      {"out", dir + "/sweep_safety"},
                      {"title", title},
                      {"metrics", safety},
                      {"marks", marks}};
  a.update(axes);
  b.update(axes);
  return nlohmann::json::array({a, b});
}
}  // namespace

bool writeCampaignFigures(const std::string& dir, const nlohmann::json& report,
                          const std::vector<campaign::RunRecord>& records, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    error = dir + ": " + ec.message();
    return false;
  }
  const nlohmann::json figures =
      report["kind"] == "sweep" ? sweepFigures(dir, report)
                                : nlohmann::json::array({campaignFigure(dir, report, records)});
  error = plot::drawFigures(figures);
  return error.empty();
}

}  // namespace hri::app
