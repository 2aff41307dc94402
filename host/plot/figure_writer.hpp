#pragma once
// Figures are drawn by host/plot/hri_plot.py (matplotlib): the C++ side describes each figure as
// JSON (kind, output base name, data) and hands the list to one python3 process.
#include <string>

#include <nlohmann/json.hpp>

namespace hri::plot {

// The base name of a figure path: "out/p.png", "out/p.svg" and "out/p" all give "out/p"; the
// figure is written as BASE.png and BASE.svg.
std::string figureBase(const std::string& path);

// $HRI_PLOT_SCRIPT if set, else the script in the source tree.
std::string plotScriptPath();

// $HRI_PYTHON if set, else /usr/bin/python3 (where Debian installs matplotlib), else python3.
std::string pythonInterpreter();

// Draws `figures` (a JSON array of figure requests). "" or an error message.
std::string drawFigures(const nlohmann::json& figures);

}  // namespace hri::plot
