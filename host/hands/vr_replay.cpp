#include "hands/vr_replay.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

namespace hri::hands {

Eigen::Vector3d vrToRobotAxes(const Eigen::Vector3d& u) {
  return {-u.z(), u.x(), u.y()};
}

namespace {

struct GzCloser {
  void operator()(gzFile_s* f) const {
    if (f != nullptr) gzclose(f);
  }
};

// One line without its end; false at the end of the file. Lines longer than the buffer are
// an error (no row of this format is).
bool readLine(gzFile f, std::string& line, bool& too_long) {
  char buf[256];
  line.clear();
  too_long = false;
  if (gzgets(f, buf, sizeof(buf)) == nullptr) return false;
  line = buf;
  if (!line.empty() && line.back() == '\n') {
    line.pop_back();
  } else if (!gzeof(f)) {
    too_long = true;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace

bool loadVrReplay(const std::string& path, int trial, unsigned seed, const Workspace& ws,
                  std::vector<double>& t, std::vector<Eigen::Vector3d>& p, int& chosen,
                  std::string& error) {
  std::unique_ptr<gzFile_s, GzCloser> f(gzopen(path.c_str(), "rb"));  // reads plain text too
  if (!f) {
    error = path + ": cannot open file";
    return false;
  }
  std::string line;
  bool too_long = false;
  if (!readLine(f.get(), line, too_long) || line != "trial,t,x,y,z") {
    error = path + ": line 1: expected the header 'trial,t,x,y,z' (a VR pick-and-place file)";
    return false;
  }
  std::map<int, std::pair<std::vector<double>, std::vector<Eigen::Vector3d>>> trials;
  for (int lineno = 2; readLine(f.get(), line, too_long); ++lineno) {
    const std::string where = path + ": line " + std::to_string(lineno) + ": ";
    if (too_long) {
      error = where + "line too long";
      return false;
    }
    if (line.empty()) continue;
    double v[5];
    const char* s = line.c_str();
    for (int i = 0; i < 5; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(s, &end);
      const char want = i < 4 ? ',' : '\0';
      if (end == s || *end != want || !std::isfinite(v[i])) {
        error = where + "expected 5 finite numbers trial,t,x,y,z";
        return false;
      }
      s = end + (i < 4 ? 1 : 0);
    }
    if (v[0] < 1 || v[0] != std::floor(v[0]) || v[0] > 1e6) {
      error = where + "the trial number must be a positive integer";
      return false;
    }
    const Eigen::Vector3d u(v[2], v[3], v[4]);
    if (u.cwiseAbs().maxCoeff() > 20.0) {
      error = where + "a position more than 20 m from the origin: this looks like millimetres";
      return false;
    }
    auto& [tt, pp] = trials[static_cast<int>(v[0])];
    if (!tt.empty() && v[1] <= tt.back()) {
      error = where + "time " + (v[1] == tt.back() ? "repeated" : "goes backwards") +
              " within trial " + std::to_string(static_cast<int>(v[0]));
      return false;
    }
    tt.push_back(v[1]);
    pp.push_back(u);
  }
  if (trials.empty()) {
    error = path + ": no samples";
    return false;
  }
  if (trial <= 0) {  // seed 0: the first trial; otherwise one picked by the seed
    auto it = trials.begin();
    std::advance(it, seed == 0 ? 0 : static_cast<long>(seed % trials.size()));
    trial = it->first;
  }
  const auto found = trials.find(trial);
  if (found == trials.end() || found->second.first.size() < 2) {
    error = path + ": no trial " + std::to_string(trial) + " with 2 or more samples";
    return false;
  }
  chosen = trial;
  const auto& [tt, pp] = found->second;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& u : pp) mean += vrToRobotAxes(u);
  mean /= static_cast<double>(pp.size());
  const Eigen::Vector3d anchor = ws.middle + Eigen::Vector3d(0.25, 0.0, 0.05);
  t.clear();
  p.clear();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9);
  for (std::size_t i = 0; i < tt.size(); ++i) {
    t.push_back(tt[i] - tt.front());
    p.push_back(anchor + vrToRobotAxes(pp[i]) - mean);
    low = low.cwiseMin(p.back());
  }
  // A standing, walking person's hand spans more than the table: it may not go through the table
  // top (z = 0, the robot's base plane) nor stand in the robot's base column.
  const Eigen::Vector3d lift(std::max(0.0, kVrMinFrontM - low.x()), 0.0,
                             std::max(0.0, kVrMinHeightM - low.z()));
  for (Eigen::Vector3d& q : p) q += lift;
  // The person was there before the trial's first sample: the hand holds it from kVrLeadInS
  // before, so the camera (and its warm-up) sees it before the first plan, as a real one would.
  t.insert(t.begin(), -kVrLeadInS);
  p.insert(p.begin(), p.front());
  return true;
}

}  // namespace hri::hands
