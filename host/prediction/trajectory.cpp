#include "prediction/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hri::prediction {

namespace fs = std::filesystem;

TrajectoryLoadResult loadHumanAssembly(const std::string& root, double rate_hz) {
  TrajectoryLoadResult r;
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    r.error = "sampling rate must be positive (got " + std::to_string(rate_hz) + " Hz)";
    return r;
  }
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    r.error = "human-assembly data: '" + root + "' is not a directory";
    return r;
  }
  std::vector<fs::path> files;
  for (const auto& task : fs::directory_iterator(root, ec)) {
    if (!task.is_directory() || task.path().filename().string().rfind("Task", 0) != 0) continue;
    for (const auto& person : fs::directory_iterator(task.path(), ec)) {
      if (!person.is_directory()) continue;
      for (const auto& f : fs::directory_iterator(person.path(), ec)) {
        if (f.path().extension() == ".txt") files.push_back(f.path());
      }
    }
  }
  if (files.empty()) {
    r.error = "human-assembly data: no TaskN/HumanM/*.txt files under '" + root + "'";
    return r;
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f);
    if (!in) {
      r.error = "cannot open '" + f.string() + "'";
      return r;
    }
    const std::string person = f.parent_path().filename().string();
    const std::string task = f.parent_path().parent_path().filename().string();
    const std::string base = task + "/" + person + "/" + f.stem().string();
    HandTrajectory left{base + "/left", person, task, {}, {}, {}};
    HandTrajectory right{base + "/right", person, task, {}, {}, {}};
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      std::istringstream ls(line);
      std::vector<double> v;
      std::string tok;
      bool bad = false;
      while (ls >> tok) {
        char* end = nullptr;
        const double x = std::strtod(tok.c_str(), &end);
        // "nan" is a lost detection; infinities or garbage are errors.
        if (end == tok.c_str() || *end != '\0' || std::isinf(x)) bad = true;
        v.push_back(x);
      }
      if (v.empty()) continue;
      if (bad || (v.size() != 6 && v.size() != 18)) {
        r.error = f.string() + ":" + std::to_string(lineno) +
                  ": expected 6 or 18 numbers (wrists, elbows, shoulders xyz) or nan";
        return r;
      }
      const double t = static_cast<double>(left.t.size()) / rate_hz;
      for (int w = 0; w < 2; ++w) {
        HandTrajectory& h = w == 0 ? left : right;
        const Eigen::Vector3d p(v[3 * w], v[3 * w + 1], v[3 * w + 2]);
        h.t.push_back(t);
        h.p.push_back(p);
        h.valid.push_back(p.allFinite() ? 1 : 0);
      }
    }
    r.trajectories.push_back(std::move(left));
    r.trajectories.push_back(std::move(right));
  }
  r.ok = true;
  return r;
}

TrajectoryLoadResult loadCsvTrajectory(const std::string& path) {
  TrajectoryLoadResult r;
  std::ifstream in(path);
  if (!in) {
    r.error = "cannot open csv trajectory '" + path + "'";
    return r;
  }
  std::string line;
  if (!std::getline(in, line)) {
    r.error = path + ": empty file (expected header 't,x,y,z')";
    return r;
  }
  line.erase(std::remove_if(line.begin(), line.end(), [](char c) { return std::isspace(c); }),
             line.end());
  if (line != "t,x,y,z") {
    r.error = path + ":1: header must be 't,x,y,z' (got '" + line + "')";
    return r;
  }
  HandTrajectory traj{fs::path(path).filename().string(), "", "", {}, {}, {}};
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    double v[4];
    std::string extra;
    if (!(ls >> v[0] >> v[1] >> v[2] >> v[3]) || (ls >> extra)) {
      r.error = path + ":" + std::to_string(lineno) + ": expected 4 numbers t,x,y,z";
      return r;
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
        !std::isfinite(v[3])) {
      r.error = path + ":" + std::to_string(lineno) + ": non-finite value";
      return r;
    }
    if (!traj.t.empty() && v[0] <= traj.t.back()) {
      r.error = path + ":" + std::to_string(lineno) + ": time must increase";
      return r;
    }
    traj.t.push_back(v[0]);
    traj.p.emplace_back(v[1], v[2], v[3]);
    traj.valid.push_back(1);
  }
  if (traj.t.size() < 2) {
    r.error = path + ": fewer than 2 samples";
    return r;
  }
  r.trajectories.push_back(std::move(traj));
  r.ok = true;
  return r;
}

bool interpolateRaw(const HandTrajectory& traj, double t, Eigen::Vector3d* out) {
  if (traj.t.empty() || t < traj.t.front() || t > traj.t.back()) return false;
  const auto it = std::lower_bound(traj.t.begin(), traj.t.end(), t);
  const size_t i = static_cast<size_t>(it - traj.t.begin());
  if (traj.t[i] == t || i == 0) {
    *out = traj.p[i];
    return traj.valid[i] != 0;
  }
  if (!traj.valid[i] || !traj.valid[i - 1]) return false;
  const double a = (t - traj.t[i - 1]) / (traj.t[i] - traj.t[i - 1]);
  *out = traj.p[i - 1] + a * (traj.p[i] - traj.p[i - 1]);
  return true;
}

}  // namespace hri::prediction
