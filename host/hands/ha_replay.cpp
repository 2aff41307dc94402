#include "hands/ha_replay.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "hands/replay_speed_gate.hpp"

namespace hri::hands {

bool parseRecordingRow(std::string line, std::vector<double>& v) {
  std::replace(line.begin(), line.end(), ',', ' ');
  std::istringstream ss(line);
  v.clear();
  std::string token;
  while (ss >> token) {
    char* end = nullptr;  // strtod also reads "nan"
    v.push_back(std::strtod(token.c_str(), &end));
    if (end != token.c_str() + token.size()) return false;
  }
  return true;
}

std::size_t cleanRecordedKeypoint(const std::vector<double>& t, std::vector<Eigen::Vector3d>& p) {
  const std::vector<Eigen::Vector3d> raw = p;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::size_t lo = i < 2 ? 0 : i - 2, hi = std::min(raw.size() - 1, i + 2);
    for (int a = 0; a < 3; ++a) {
      double w[5];
      std::size_t n = 0;
      for (std::size_t j = lo; j <= hi; ++j) w[n++] = raw[j][a];
      std::nth_element(w, w + n / 2, w + n);
      p[i][a] = w[n / 2];
    }
  }
  // Longer jumps survive the median (Task5/Human2/trial2: 0.47 m for 3-4 frames, 7 m/s): what
  // no hand can do is gated and interpolated over.
  return gateImplausibleSpeeds(t, p);
}

}  // namespace hri::hands
