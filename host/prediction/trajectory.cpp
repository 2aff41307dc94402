#include "prediction/trajectory.hpp"

#include <zlib.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace hri::prediction {

namespace fs = std::filesystem;

namespace {
// Why a sample at time t cannot follow the samples at `times` ("" if it can).
std::string timeOrderError(const std::vector<double>& times, double t) {
  if (times.empty() || t > times.back()) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "time %s (%.6g s after %.6g s); it must increase",
                t == times.back() ? "repeated" : "goes backwards", t, times.back());
  return buf;
}

// Comma- or space-separated numbers with strtod ("nan" included, which operator>> rejects).
// False if a token is not a number.
bool parseNumbers(std::string line, std::vector<double>* out) {
  std::replace(line.begin(), line.end(), ',', ' ');
  std::istringstream ls(line);
  std::string tok;
  out->clear();
  while (ls >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
    out->push_back(x);
  }
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Reads lines from a gzip or plain text file (zlib reads both).
class LineReader {
 public:
  explicit LineReader(const std::string& path) : f_(gzopen(path.c_str(), "rb")) {}
  ~LineReader() {
    if (f_) gzclose(f_);
  }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  bool ok() const { return f_ != nullptr; }
  bool next(std::string* line) {
    line->clear();
    char buf[512];
    while (gzgets(f_, buf, sizeof buf) != nullptr) {
      line->append(buf);
      if (!line->empty() && line->back() == '\n') break;
    }
    while (!line->empty() && (line->back() == '\n' || line->back() == '\r')) line->pop_back();
    return !line->empty() || !gzeof(f_);
  }

 private:
  gzFile f_;
};
}  // namespace

std::string checkUnits(const HandTrajectory& traj, const std::string& where) {
  std::vector<double> speeds, steps;
  double far = 0.0;
  for (size_t i = 0; i < traj.t.size(); ++i) {
    if (!traj.valid[i]) continue;
    far = std::max(far, traj.p[i].cwiseAbs().maxCoeff());
    if (i > 0 && traj.valid[i - 1]) {
      const double dt = traj.t[i] - traj.t[i - 1];
      steps.push_back(dt);
      if (dt > 0) speeds.push_back((traj.p[i] - traj.p[i - 1]).norm() / dt);
    }
  }
  char buf[320];
  if (far > kMaxPositionM) {
    std::snprintf(buf, sizeof buf,
                  "%s: %s: a coordinate reaches %.4g m (more than %g m): this looks like "
                  "millimetres; positions must be in metres",
                  where.c_str(), traj.name.c_str(), far, kMaxPositionM);
    return buf;
  }
  const double v = median(speeds);
  if (v > kMaxMedianSpeedMps) {
    std::snprintf(buf, sizeof buf,
                  "%s: %s: median hand speed %.4g m/s (more than %g m/s): this looks like "
                  "millimetres, or time in the wrong unit",
                  where.c_str(), traj.name.c_str(), v, kMaxMedianSpeedMps);
    return buf;
  }
  const double step = median(steps);
  if (step > kMaxMedianStepS) {
    std::snprintf(buf, sizeof buf,
                  "%s: %s: median sampling step %.4g s (%.3g Hz; expected 10-240 Hz): this looks "
                  "like time in milliseconds; time must be in seconds",
                  where.c_str(), traj.name.c_str(), step, 1.0 / step);
    return buf;
  }
  return "";
}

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
    for (const HandTrajectory* h : {&left, &right}) {
      if (const std::string e = checkUnits(*h, f.string()); !e.empty()) {
        r.error = e + " (human-assembly at the assumed " + std::to_string(rate_hz) + " Hz)";
        return r;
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
    r.error = path + ":1: expected the header 't,x,y,z' (time s, position m; got '" + line + "'" +
              (line == "trial,t,x,y,z" ? ": that is the vr-pick-place format" : "") + ")";
    return r;
  }
  HandTrajectory traj{fs::path(path).filename().string(), "", "", {}, {}, {}};
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<double> v;
    if (!parseNumbers(line, &v) || v.size() != 4) {
      r.error = path + ":" + std::to_string(lineno) + ": expected 4 numbers t,x,y,z";
      return r;
    }
    // A lost detection is "nan" in all three coordinates; anything else non-finite is an error.
    const bool lost = std::isnan(v[1]) && std::isnan(v[2]) && std::isnan(v[3]);
    if (!std::isfinite(v[0]) ||
        (!lost && !(std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3])))) {
      r.error = path + ":" + std::to_string(lineno) +
                ": non-finite value (a lost detection is t,nan,nan,nan)";
      return r;
    }
    if (const std::string e = timeOrderError(traj.t, v[0]); !e.empty()) {
      r.error = path + ":" + std::to_string(lineno) + ": " + e;
      return r;
    }
    traj.t.push_back(v[0]);
    traj.p.emplace_back(v[1], v[2], v[3]);
    traj.valid.push_back(lost ? 0 : 1);
  }
  if (traj.t.size() < 2) {
    r.error = path + ": fewer than 2 samples";
    return r;
  }
  if (const std::string e = checkUnits(traj, path); !e.empty()) {
    r.error = e;
    return r;
  }
  r.trajectories.push_back(std::move(traj));
  r.ok = true;
  return r;
}

TrajectoryLoadResult loadVrPickPlace(const std::string& path) {
  TrajectoryLoadResult r;
  std::error_code ec;
  std::vector<fs::path> files;
  if (fs::is_directory(path, ec)) {
    for (const auto& f : fs::directory_iterator(path, ec)) {
      const std::string n = f.path().filename().string();
      const bool csv = n.size() > 4 && n.compare(n.size() - 4, 4, ".csv") == 0;
      const bool gz = n.size() > 7 && n.compare(n.size() - 7, 7, ".csv.gz") == 0;
      if (f.is_regular_file() && (csv || gz)) files.push_back(f.path());
    }
    if (files.empty()) {
      r.error = "vr-pick-place data: no *.csv or *.csv.gz files in '" + path + "'";
      return r;
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  for (const fs::path& f : files) {
    const std::string file = f.string();
    LineReader in(file);
    if (!in.ok()) {
      r.error = "cannot open vr-pick-place file '" + file + "'";
      return r;
    }
    // <room>_<kind>_<person>.csv[.gz]
    std::string stem = f.filename().string();
    stem = stem.substr(0, stem.find('.'));
    const size_t us = stem.rfind('_');
    const std::string person = us == std::string::npos ? stem : stem.substr(us + 1);
    const std::string task = us == std::string::npos ? "" : stem.substr(0, us);
    std::string line;
    int lineno = 1;
    if (!in.next(&line) || line != "trial,t,x,y,z") {
      r.error = file + ":1: expected the header 'trial,t,x,y,z' (got '" + line + "')";
      return r;
    }
    std::map<long, size_t> by_trial;  // trial number -> index in r.trajectories
    HandTrajectory* cur = nullptr;
    long cur_trial = -1;
    while (in.next(&line)) {
      ++lineno;
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      std::vector<double> v;
      if (!parseNumbers(line, &v) || v.size() != 5 || !std::isfinite(v[0]) ||
          v[0] != std::floor(v[0]) || !std::isfinite(v[1])) {
        r.error = file + ":" + std::to_string(lineno) +
                  ": expected 5 numbers trial,t,x,y,z (integer trial, time s, position m)";
        return r;
      }
      const long trial = static_cast<long>(v[0]);
      if (cur == nullptr || trial != cur_trial) {
        if (by_trial.count(trial)) {
          r.error = file + ":" + std::to_string(lineno) + ": trial " + std::to_string(trial) +
                    " appears again after another trial (rows of a trial must be together)";
          return r;
        }
        by_trial[trial] = r.trajectories.size();
        r.trajectories.push_back(HandTrajectory{
            task + "/" + person + "/trial" + std::to_string(trial), person, task, {}, {}, {}});
        cur = &r.trajectories.back();
        cur_trial = trial;
      }
      const bool lost = std::isnan(v[2]) && std::isnan(v[3]) && std::isnan(v[4]);
      if (!lost && !(std::isfinite(v[2]) && std::isfinite(v[3]) && std::isfinite(v[4]))) {
        r.error = file + ":" + std::to_string(lineno) +
                  ": non-finite position (a lost detection is nan,nan,nan)";
        return r;
      }
      if (const std::string e = timeOrderError(cur->t, v[1]); !e.empty()) {
        r.error =
            file + ":" + std::to_string(lineno) + ": trial " + std::to_string(trial) + ": " + e;
        return r;
      }
      cur->t.push_back(v[1]);
      cur->p.emplace_back(v[2], v[3], v[4]);
      cur->valid.push_back(lost ? 0 : 1);
    }
    for (const auto& [trial, idx] : by_trial) {
      if (const std::string e = checkUnits(r.trajectories[idx], file); !e.empty()) {
        r.error = e;
        return r;
      }
    }
  }
  r.ok = true;
  return r;
}

TrajectoryLoadResult loadTrajectories(const std::string& path, const std::string& format,
                                      double rate_hz, std::string* detected_format) {
  std::string f = format;
  std::error_code ec;
  if (f == "auto") {
    bool has_task = false;
    if (fs::is_directory(path, ec)) {
      for (const auto& e : fs::directory_iterator(path, ec)) {
        if (e.is_directory() && e.path().filename().string().rfind("Task", 0) == 0) has_task = true;
      }
    }
    if (has_task) {
      f = "human-assembly";
    } else {
      std::string first = path;
      if (fs::is_directory(path, ec)) {
        for (const auto& e : fs::directory_iterator(path, ec)) {
          if (e.is_regular_file()) first = e.path().string();
        }
      }
      LineReader in(first);
      std::string header;
      if (in.ok()) in.next(&header);
      f = header == "trial,t,x,y,z" ? "vr-pick-place" : "csv";
    }
  }
  if (detected_format) *detected_format = f;
  if (f == "human-assembly") return loadHumanAssembly(path, rate_hz);
  if (f == "vr-pick-place") return loadVrPickPlace(path);
  if (f == "csv") return loadCsvTrajectory(path);
  TrajectoryLoadResult r;
  r.error =
      "unknown data format '" + format + "' (expected human-assembly, csv, vr-pick-place or auto)";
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
