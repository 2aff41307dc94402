// The full MPC cycle (Algorithm 1: planes + MPC QP, warm-started) at N = 10 on the Panda, in a
// closed loop with a hand that sweeps back and forth across the arm's path (constant-velocity
// forecast). Every plan() call is timed; median, p99 and max in µs are counters.
// docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "planning/motion_planner.hpp"
#include "robot/panda.hpp"

namespace {

using namespace hri;
using planning::JointVector;

void BM_PlannerCycle(benchmark::State& state) {
  robot::RobotDescription d;
  robot::RobotKinematics kin;
  if (!robot::panda::loadDescription(d) || !kin.init(d)) {
    state.SkipWithError("cannot load the Panda");
    return;
  }
  planning::PlannerSettings ps;
  ps.mpc.horizon = static_cast<int>(state.range(0));
  planning::MotionPlanner planner(kin, ps);
  const auto& lim = kin.limits();
  planning::MpcBounds b;
  b.q_min = lim.lower.array() + 0.01;
  b.q_max = lim.upper.array() - 0.01;
  b.qd_max = JointVector::Constant(1.5).cwiseMin(lim.velocity);
  b.qdd_max = 0.5 * lim.acceleration;
  b.ee_speed_max = 1.0;
  b.d_safe = 0.22;
  planner.setBounds(b);
  JointVector pick, place;
  pick << -0.7, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
  place << 0.7, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
  planning::TaskConfig tc;
  tc.poses = {pick, place};
  tc.nominal_joint_speed = 1.2;
  planning::TaskReference task;
  planning::JointState s;
  s.q = pick;
  task.init(tc, 0.0, s.q);
  const Eigen::Vector3d mid = kin.endEffector(0.5 * (pick + place));
  const int N = planner.settings().mpc.horizon;
  std::vector<double> us;
  us.reserve(1 << 20);
  long iterations = 0, cycles = 0, fallbacks = 0, avoiding = 0;
  int c = 0;
  PlanTrajectory plan;
  for (auto _ : state) {
    const double t = 0.1 * c;
    // Hand: sweeps y ∈ [-0.5, 0.5] m in front of the path at 0.4 m/s, 0.2-0.35 m from it.
    auto handAt = [&](double tt) {
      return Eigen::Vector3d(mid.x() + 0.28 + 0.07 * std::sin(0.7 * tt), 0.5 * std::sin(0.8 * tt),
                             mid.z() + 0.1);
    };
    planning::HandForecast f;
    f.present = true;
    const Eigen::Vector3d v = (handAt(t) - handAt(t - 0.1)) / 0.1;
    for (int k = 0; k <= N; ++k) {
      f.center[k] = handAt(t) + v * (0.1 * k);
      f.radius[k] = 0.06 + 0.01 * k;
    }
    task.update(t, s);
    const auto t0 = std::chrono::steady_clock::now();
    const planning::PlanCycleStats st = planner.plan(t, s, task, f, plan);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(plan);
    if (us.size() < us.capacity()) {
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    iterations += st.iterations;
    fallbacks += st.source != planning::PlanSource::kOptimal;
    avoiding += st.avoidance_active > 0;
    ++cycles;
    s = planning::stateAt(plan, 0.1);
    ++c;
  }
  std::sort(us.begin(), us.end());
  if (us.empty()) return;
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["max_us"] = us.back();
  state.counters["alg1_iters_mean"] = double(iterations) / double(cycles);
  state.counters["fallback_share"] = double(fallbacks) / double(cycles);
  state.counters["avoiding_share"] = double(avoiding) / double(cycles);
  state.counters["mpc_rows"] = planner.mpc().rows();
}

BENCHMARK(BM_PlannerCycle)->Arg(10)->Arg(20);

}  // namespace

BENCHMARK_MAIN();
