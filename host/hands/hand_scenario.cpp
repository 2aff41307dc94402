#include "hands/hand_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

#include "config/data_dir.hpp"
#include "hands/ha_replay.hpp"
#include "hands/vr_replay.hpp"

namespace hri::hands {

Workspace workspaceOf(const robot::RobotKinematics& kin, const robot::JointVector& pick_pose,
                      const robot::JointVector& place_pose) {
  Workspace ws;
  ws.pick = kin.endEffector(pick_pose);
  ws.place = kin.endEffector(place_pose);
  ws.middle = kin.endEffector(0.5 * (pick_pose + place_pose));
  return ws;
}

bool ScriptedHand::position(double t, Eigen::Vector3d& p) const {
  if (w_.empty() || t < appear_t_) return false;
  if (t <= w_.front().t) {
    p = w_.front().p;
    return true;
  }
  for (std::size_t i = 1; i < w_.size(); ++i) {
    if (t <= w_[i].t) {
      const double span = w_[i].t - w_[i - 1].t;
      const double s = span > 0 ? (t - w_[i - 1].t) / span : 1.0;
      p = w_[i - 1].p + s * (w_[i].p - w_[i - 1].p);
      return true;
    }
  }
  p = w_.back().p;
  return true;
}

bool ReplayHand::position(double t, Eigen::Vector3d& p) const {
  if (t_.size() < 2 || t < t_.front() || t > t_.back()) return false;
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = std::clamp<std::size_t>(it - t_.begin(), 1, t_.size() - 1);
  const double s = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
  p = p_[i - 1] + s * (p_[i] - p_[i - 1]);
  return true;
}

const std::vector<std::string>& scenarioNames() {
  static const std::vector<std::string> names = {"none",  "reach-across", "pass-by",
                                                 "hover", "intrusion",    "replay"};
  return names;
}

namespace {

// Appends a straight move from the last waypoint to `to` at `speed`, then a hold.
void moveTo(std::vector<Waypoint>& w, const Eigen::Vector3d& to, double speed, double hold) {
  const Waypoint& last = w.back();
  const double t = last.t + (to - last.p).norm() / std::max(speed, 1e-3);
  w.push_back({t, to});
  if (hold > 0) w.push_back({t + hold, to});
}

// Human-assembly rows: 6+ numbers, right wrist at columns 3..5 (camera frame, z = depth); a CSV
// with header t,x,y,z is read as robot-frame positions.
bool loadReplay(const std::string& path, const Workspace& ws, std::vector<double>& t,
                std::vector<Eigen::Vector3d>& p, std::size_t& gated, HumanAssemblySource& source,
                std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open file";
    return false;
  }
  std::string line;
  bool csv = false;
  std::vector<Eigen::Vector3d> cam;
  std::vector<double> cam_t;
  int lineno = 0;
  int frame = 0;
  int columns = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (lineno == 1 && line.rfind("t,", 0) == 0) {
      csv = true;
      continue;
    }
    std::vector<double> v;
    const bool numbers = parseRecordingRow(line, v);  // "nan": a lost detection
    if (!numbers || (csv ? v.size() != 4 : v.size() < 6)) {
      error = path + ": line " + std::to_string(lineno) + ": expected " +
              (csv ? "4 numbers t,x,y,z" : "at least 6 numbers (left and right wrist xyz)");
      return false;
    }
    const bool finite = std::all_of(v.begin(), v.begin() + (csv ? 4 : 6),
                                    [](double d) { return std::isfinite(d); });
    // A lost detection (t,nan,nan,nan) is a gap: the replayed hand is interpolated across it.
    if (csv && std::isfinite(v[0]) && std::isnan(v[1]) && std::isnan(v[2]) && std::isnan(v[3])) {
      continue;
    }
    if (csv && !finite) {
      error = path + ": line " + std::to_string(lineno) + ": not a finite number";
      return false;
    }
    if (csv && !t.empty() && v[0] <= t.back()) {
      error = path + ": line " + std::to_string(lineno) + ": time " +
              (v[0] == t.back() ? "repeated" : "goes backwards") + "; it must increase";
      return false;
    }
    if (csv && std::max({std::abs(v[1]), std::abs(v[2]), std::abs(v[3])}) > 5.0) {
      error = path + ": line " + std::to_string(lineno) +
              ": a position more than 5 m from the origin: this looks like millimetres; "
              "positions must be in metres";
      return false;
    }
    if (csv) {
      t.push_back(v[0]);
      p.emplace_back(v[1], v[2], v[3]);
    } else {
      columns =
          frame == 0 ? static_cast<int>(v.size()) : std::min(columns, static_cast<int>(v.size()));
      const int w = kRightWristColumn;
      if (std::isfinite(v[w]) && std::isfinite(v[w + 1]) && std::isfinite(v[w + 2])) {
        // A lost frame leaves a gap in time.
        cam_t.push_back(static_cast<double>(frame) / kHumanAssemblyRateHz);
        cam.emplace_back(v[w], v[w + 1], v[w + 2]);
      }
    }
    ++frame;
  }
  if (csv) {
    if (t.size() < 2) {
      error = path + ": fewer than 2 samples";
      return false;
    }
    return true;
  }
  if (cam.size() < 2) {
    error = path + ": fewer than 2 samples";
    return false;
  }
  // The recording is raw camera data: single frames jump by up to 0.28 m (depth from the surface
  // behind the wrist, i.e. > 4 m/s and back). Those are the camera's errors, not the hand's
  // motion: the simulated hand follows the cleaned wrist (hands/ha_replay.hpp); the simulator
  // adds its own camera noise to what the predictor sees.
  gated = cleanRecordedKeypoint(cam_t, cam);
  RecordingPlacement place;
  for (const auto& c : cam) place.camera_mean += c;
  place.camera_mean /= static_cast<double>(cam.size());
  place.anchor = ws.middle + Eigen::Vector3d(0.25, 0.0, 0.05);
  for (std::size_t i = 0; i < cam.size(); ++i) {
    t.push_back(cam_t[i] - cam_t.front());
    p.push_back(place.toRobot(cam[i]));
  }
  source.path = path;
  source.columns = columns;
  source.placement = place;
  source.frame0_t = -cam_t.front();
  return true;
}

}  // namespace

std::unique_ptr<HandScenario> makeScenario(const std::string& name, const Workspace& ws,
                                           const ScenarioOptions& o, std::string& error) {
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const bool randomise = o.seed != 0;
  auto jitter = [&](double scale) {
    return randomise ? Eigen::Vector3d(scale * U(rng), scale * U(rng), scale * U(rng))
                     : Eigen::Vector3d::Zero();
  };
  auto pick = [&](double nominal, double lo, double hi) {
    return randomise ? lo + (hi - lo) * 0.5 * (U(rng) + 1.0) : nominal;
  };
  const Eigen::Vector3d& m = ws.middle;
  if (name == "none") return std::make_unique<ScriptedHand>("none", std::vector<Waypoint>{}, 1e9);
  if (name == "reach-across") {
    // From the person's side of the table across the robot's path and back.
    std::vector<Waypoint> w{{0.0, m + Eigen::Vector3d(0.45, -0.25, 0.10) + jitter(0.05)}};
    w.push_back({pick(1.2, 0.3, 3.0), w.back().p});
    const double v = pick(0.6, 0.3, o.max_hand_speed);
    moveTo(w, m + Eigen::Vector3d(0.0, 0.05, 0.02) + jitter(0.05), v, pick(1.5, 0.5, 2.5));
    moveTo(w, w.front().p, v, 0.0);
    return std::make_unique<ScriptedHand>("reach-across", w);
  }
  if (name == "pass-by") {
    std::vector<Waypoint> w{{0.0, m + Eigen::Vector3d(0.22, -0.7, 0.05) + jitter(0.04)}};
    w.push_back({pick(1.5, 0.3, 3.0), w.back().p});
    const double v = pick(0.5, 0.3, o.max_hand_speed);
    moveTo(w, m + Eigen::Vector3d(0.22, 0.7, 0.05) + jitter(0.04), v, 1.0);
    moveTo(w, w.front().p, v, 0.0);
    return std::make_unique<ScriptedHand>("pass-by", w);
  }
  if (name == "hover") {
    // The hand comes in from the person's side and hovers near the workpiece at the place pose,
    // drifting slowly (a hand never appears out of nowhere: it always travels at ≤ max speed).
    const Eigen::Vector3d c = ws.place + Eigen::Vector3d(0.10, 0.0, 0.12) + jitter(0.03);
    std::vector<Waypoint> w{{0.0, c + Eigen::Vector3d(0.6, 0.0, 0.1)}};
    w.push_back({pick(0.5, 0.0, 2.0), w.back().p});
    moveTo(w, c, pick(0.5, 0.3, o.max_hand_speed), 0.0);
    const double t0 = w.back().t;
    for (int i = 1; i <= 40; ++i) {
      w.push_back(
          {t0 + 0.5 * i, c + 0.03 * Eigen::Vector3d(std::sin(0.9 * i), std::cos(1.3 * i), 0.0)});
    }
    return std::make_unique<ScriptedHand>("hover", w);
  }
  if (name == "intrusion") {
    // Still, then a sudden dart into the middle of the robot's path.
    std::vector<Waypoint> w{{0.0, m + Eigen::Vector3d(0.6, 0.0, 0.15) + jitter(0.05)}};
    w.push_back({pick(2.0, 0.5, 4.0), w.back().p});
    moveTo(w, m + Eigen::Vector3d(0.02, 0.0, 0.0) + jitter(0.05), pick(1.5, 1.0, o.max_hand_speed),
           1.0);
    moveTo(w, w.front().p, 0.5, 0.0);
    return std::make_unique<ScriptedHand>("intrusion", w);
  }
  if (name.rfind("replay-vr:", 0) == 0) {  // replay-vr:FILE or replay-vr:FILE#TRIAL
    std::string path = name.substr(10);
    int trial = 0;
    const std::size_t hash = path.rfind('#');
    if (hash != std::string::npos) {
      char* end = nullptr;
      const long n = std::strtol(path.c_str() + hash + 1, &end, 10);
      if (end == path.c_str() + hash + 1 || *end != '\0' || n < 1 || n > 1000000) {
        error = "scenario '" + name + "': the trial after '#' must be a positive integer";
        return nullptr;
      }
      trial = static_cast<int>(n);
      path.resize(hash);
    }
    std::vector<double> t;
    std::vector<Eigen::Vector3d> p;
    int chosen = 0;
    if (!loadVrReplay(path, trial, o.seed, ws, t, p, chosen, error)) return nullptr;
    return std::make_unique<ReplayHand>("replay-vr:" + path + "#" + std::to_string(chosen),
                                        std::move(t), std::move(p));
  }
  std::string path;
  if (name == "replay") {
    path = config::dataPath(config::kDefaultReplayFile);
  } else if (name.rfind("replay:", 0) == 0) {
    path = name.substr(7);
  } else {
    error = "unknown scenario '" + name +
            "' (known: none, reach-across, pass-by, hover, intrusion, "
            "replay, replay:<file>, replay-vr:<file>[#trial])";
    return nullptr;
  }
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  std::size_t gated = 0;
  HumanAssemblySource source;
  if (!loadReplay(path, ws, t, p, gated, source, error)) return nullptr;
  if (randomise) {  // start somewhere else in the recording
    const double shift = pick(0.0, 0.0, std::max(0.0, t.back() - 10.0));
    for (double& ti : t) ti -= shift;
    source.frame0_t -= shift;
  }
  auto hand = std::make_unique<ReplayHand>(name, std::move(t), std::move(p), gated);
  if (!source.path.empty()) hand->setHumanAssemblySource(std::move(source));
  return hand;
}

}  // namespace hri::hands
