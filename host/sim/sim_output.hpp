#pragma once
// Writing what a run produced: the JSON report, the CSV time series and PNG figures.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/closed_loop_sim.hpp"

namespace hri::sim {

nlohmann::json reportJson(const SimReport& r);
// Each returns "" or an error naming the file.
std::string writeReport(const std::string& path, const SimReport& r);
std::string writeLogCsv(const std::string& path, const SimReport& r);
// EE speed and clearance over time, avoidance phases shaded.
std::string writeTimePlot(const std::string& path, const SimReport& r);
// EE speed against hand distance while the hand approaches (the paper's velocity profile figure).
std::string writeSpeedDistancePlot(const std::string& path, const SimReport& r);

}  // namespace hri::sim
