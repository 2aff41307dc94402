#include "plot/figure_writer.hpp"

#include "config/data_dir.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace hri::plot {

namespace {
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string figureBase(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string ext = p.extension().string();
  return ext == ".png" || ext == ".svg" ? (p.parent_path() / p.stem()).string() : path;
}

std::string plotScriptPath() {
  const char* env = std::getenv("HRI_PLOT_SCRIPT");
  return env && *env ? std::string(env) : hri::config::dataPath(hri::config::kPlotScript);
}

std::string pythonInterpreter() {
  const char* env = std::getenv("HRI_PYTHON");
  if (env && *env) return env;
  // Debian's python3-matplotlib belongs to /usr/bin/python3; a python3 earlier on PATH (pyenv,
  // a virtualenv) usually lacks it.
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string drawFigures(const nlohmann::json& figures) {
  const std::string script = plotScriptPath();
  if (!std::filesystem::exists(script)) return script + ": plotting script not found";
  // The request goes through a file (not a pipe): a plotter that fails early cannot SIGPIPE us.
  std::string tmpl = (std::filesystem::temp_directory_path() / "hri-plot-XXXXXX").string();
  const int fd = mkstemp(tmpl.data());
  if (fd < 0) return "cannot create a temporary file for the plot request";
  close(fd);
  {
    std::ofstream out(tmpl);
    out << nlohmann::json{{"figures", figures}}.dump();
    if (!out) {
      std::filesystem::remove(tmpl);
      return tmpl + ": write failed";
    }
  }
  const std::string cmd =
      shellQuote(pythonInterpreter()) + " " + shellQuote(script) + " < " + shellQuote(tmpl);
  const int status = std::system(cmd.c_str());
  std::filesystem::remove(tmpl);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "drawing the figures failed (" + cmd.substr(0, cmd.find(" < ")) +
           "; needs python3-matplotlib, see docs/dependencies.md)";
  }
  return "";
}

}  // namespace hri::plot
