#pragma once
// Writing what a run produced: the JSON report, the CSV time series and figures (PNG + SVG,
// drawn by matplotlib through host/plot; a figure path "p.png" writes p.png and p.svg).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/closed_loop_sim.hpp"

namespace hri::sim {

nlohmann::json reportJson(const SimReport& r);
// Each returns "" or an error naming the file.
std::string writeReport(const std::string& path, const SimReport& r);
std::string writeLogCsv(const std::string& path, const SimReport& r);
// EE speed and clearance over time, avoidance phases shaded (needs r.log).
std::string writeTimePlot(const std::string& path, const SimReport& r);
// EE speed against hand distance while the hand approaches (the paper's velocity profile figure).
std::string writeSpeedDistancePlot(const std::string& path, const SimReport& r);
// The same figures as requests for plot::drawFigures, to draw many in one go; the second has one
// panel per run.
nlohmann::json timePlotFigure(const std::string& path, const SimReport& r);
nlohmann::json speedDistanceFigure(const std::string& path, const std::vector<SimReport>& runs,
                                   const std::string& title);

}  // namespace hri::sim
