#include "prediction/training/synthetic_reaches.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace hri::prediction::training {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t next(std::uint64_t* s) {  // splitmix64: the same stream on every platform
  std::uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t* s, double lo, double hi) {
  return lo + (hi - lo) * ((next(s) >> 11) * (1.0 / 9007199254740992.0));
}
double gaussian(std::uint64_t* s) {  // Box-Muller, one value per call
  const double u1 = std::max(uniform(s, 0.0, 1.0), 1e-300);
  const double u2 = uniform(s, 0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}
Eigen::Vector3d randomDirection(std::uint64_t* s) {
  Eigen::Vector3d d(gaussian(s), gaussian(s), gaussian(s));
  const double n = d.norm();
  return n > 1e-9 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitX();
}

// One segment of the noise-free path: a minimum-jerk move or a pause with linear drift.
struct Segment {
  double t0, t1;
  Eigen::Vector3d p0, p1;
  bool min_jerk;
  Eigen::Vector3d at(double t) const {
    const double s = std::clamp((t - t0) / std::max(t1 - t0, 1e-9), 0.0, 1.0);
    const double w = min_jerk ? s * s * s * (10.0 - 15.0 * s + 6.0 * s * s) : s;
    return p0 + w * (p1 - p0);
  }
};

}  // namespace

std::vector<HandTrajectory> makeSyntheticReaches(const SyntheticReachConfig& c) {
  std::vector<HandTrajectory> out;
  std::uint64_t rng = c.seed;  // the paths
  // The noise has its own stream, so that the same seed gives the same paths at any noise level.
  std::uint64_t noise_rng = c.seed ^ 0x5DEECE66D2545F49ull;
  const double half = 0.5 * c.box_m;
  auto inBox = [&](const Eigen::Vector3d& p) { return (p.array().abs() <= half).all(); };
  for (int i = 0; i < c.trajectories; ++i) {
    std::vector<Segment> path;
    Eigen::Vector3d p(uniform(&rng, -half, half), uniform(&rng, -half, half),
                      uniform(&rng, -half, half));
    double t = 0.0;
    // Start with a pause of random length so that windows see reaches begin at any phase.
    while (t < c.duration_s + 1.0) {
      const double pause = uniform(&rng, 0.0, c.max_pause_s);
      const Eigen::Vector3d drift = 0.01 * pause * randomDirection(&rng);  // <= 1 cm/s
      Eigen::Vector3d q = p + drift;
      if (!inBox(q)) q = p;
      path.push_back({t, t + pause, p, q, false});
      t += pause;
      p = q;
      // A reach to a random point of the box at the drawn distance (a few tries, else shorter).
      const double dist = uniform(&rng, c.min_distance_m, c.max_distance_m);
      Eigen::Vector3d target = p;
      for (int tries = 0; tries < 8; ++tries) {
        const Eigen::Vector3d cand = p + dist * randomDirection(&rng);
        if (inBox(cand)) {
          target = cand;
          break;
        }
      }
      if (target == p) target = p + 0.5 * (Eigen::Vector3d::Zero() - p);  // towards the centre
      const double peak = uniform(&rng, c.min_peak_speed, c.max_peak_speed);
      // Minimum jerk: peak speed 1.875 D / T.
      const double T = std::max(1.875 * (target - p).norm() / peak, 0.05);
      path.push_back({t, t + T, p, target, true});
      t += T;
      p = target;
    }
    HandTrajectory traj;
    traj.name = "synthetic/" + std::to_string(i);
    traj.person = "synthetic";
    traj.task = "reaches";
    const double rate = (next(&rng) & 1u) ? 30.0 : 15.0;
    const int n = static_cast<int>(c.duration_s * rate);
    std::size_t seg = 0;
    for (int k = 0; k < n; ++k) {
      const double tk = k / rate;
      while (seg + 1 < path.size() && tk > path[seg].t1) ++seg;
      Eigen::Vector3d q = path[seg].at(tk);
      q += c.noise_sigma_m *
           Eigen::Vector3d(gaussian(&noise_rng), gaussian(&noise_rng), gaussian(&noise_rng));
      if (uniform(&noise_rng, 0.0, 1.0) < c.jump_probability) {
        q += uniform(&noise_rng, 0.02, c.max_jump_m) * randomDirection(&noise_rng);
      }
      traj.t.push_back(tk);
      traj.p.push_back(q);
      traj.valid.push_back(1);
    }
    out.push_back(std::move(traj));
  }
  return out;
}

}  // namespace hri::prediction::training
