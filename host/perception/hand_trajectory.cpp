#include "perception/hand_trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

namespace hri::perception {

Status loadHandTrajectory(const std::string& file, std::vector<HandTrajectorySample>& samples) {
  std::ifstream in(file);
  if (!in) return Status::failure("cannot open trajectory file '" + file + "'");
  samples.clear();
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (std::isalpha(static_cast<unsigned char>(line[first]))) continue;  // header
    HandTrajectorySample s;
    int visible = 1;
    int depth_dropout = 0;
    const int fields = std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%d,%d", &s.t, &s.position.x(),
                                   &s.position.y(), &s.position.z(), &visible, &depth_dropout);
    if (fields < 4 || !std::isfinite(s.t) || !s.position.allFinite()) {
      return Status::failure(file + ":" + std::to_string(n) +
                             ": expected 't,x,y,z[,visible[,depth_dropout]]' with finite numbers");
    }
    if (!(s.position.norm() <= kMaxTrajectoryRangeM) || !(std::abs(s.t) <= kMaxTrajectoryTimeS)) {
      return Status::failure(file + ":" + std::to_string(n) + ": the hand must be within " +
                             std::to_string(static_cast<int>(kMaxTrajectoryRangeM)) +
                             " m of the base and |t| within " +
                             std::to_string(static_cast<int>(kMaxTrajectoryTimeS)) + " s");
    }
    if (!samples.empty() && s.t <= samples.back().t) {
      return Status::failure(file + ":" + std::to_string(n) + ": times must increase");
    }
    s.visible = visible != 0;
    s.depth_dropout = depth_dropout != 0;
    samples.push_back(s);
  }
  if (samples.empty()) return Status::failure("trajectory file '" + file + "' has no samples");
  return Status::success();
}

std::vector<HandTrajectorySample> defaultHandTrajectory(const Eigen::Matrix4d& camera_to_base,
                                                        const DefaultTrajectoryOptions& o) {
  std::vector<HandTrajectorySample> out;
  const int frames = std::max(1, o.frames);
  out.reserve(static_cast<std::size_t>(frames));
  const double pi = std::numbers::pi;
  for (int i = 0; i < frames; ++i) {
    const double t = i / o.rate_hz;
    const double phase = frames > 1 ? static_cast<double>(i) / (frames - 1) : 0.0;
    // Near -> far -> near over the sequence.
    const double depth = o.near_m + (o.far_m - o.near_m) * 0.5 * (1.0 - std::cos(2.0 * pi * phase));
    // Lateral motion scaled with depth so the hand stays in view.
    const Eigen::Vector3d in_camera(0.25 * depth * std::sin(3.0 * pi * phase),
                                    0.12 * depth * std::sin(2.0 * pi * phase + 0.5), depth);
    HandTrajectorySample s;
    s.t = t;
    s.position = (camera_to_base * in_camera.homogeneous()).head<3>();
    if (o.dropout_every > 0 && i % o.dropout_every >= o.dropout_every - o.dropout_length) {
      s.visible = false;
    }
    if (o.depth_dropout_every > 0 && s.visible &&
        i % o.depth_dropout_every >= o.depth_dropout_every - o.depth_dropout_length) {
      s.depth_dropout = true;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace hri::perception
