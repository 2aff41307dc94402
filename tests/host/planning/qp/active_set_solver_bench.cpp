// QP solver benchmarks on MPC-shaped and separating-plane-shaped problems. Each benchmark times
// every solve individually and reports the median, p99 and max in µs and the mean iteration count
// as counters (Google Benchmark's own time column is the mean). Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "planning/qp/active_set_solver.hpp"
#include "support/qp_generators.hpp"

namespace {

using hri::qp::ActiveSetSolver;
using hri::qp::QpProblem;
using hri::qp::QpStatus;
using hri::qp::WarmStart;
using Clock = std::chrono::steady_clock;

struct MpcSet {
  std::vector<QpProblem> problems;
  std::vector<std::vector<hri::qp::ActiveConstraint>> shifted;  // shifted set for problem i
};

// A closed-loop sequence: each problem is the next cycle of the previous one.
const MpcSet& mpcSet(int horizon) {
  static MpcSet sets[2];
  MpcSet& s = sets[horizon == 10 ? 0 : 1];
  if (!s.problems.empty()) return s;
  hri::test::MpcShapedSequence seq(
      {.horizon = horizon, .vertices = horizon == 10 ? 12 : 8, .seed = 11});
  const int count = horizon == 10 ? 300 : 150;
  ActiveSetSolver solver(seq.problem().n(), seq.problem().m());
  std::vector<hri::qp::ActiveConstraint> shifted;
  for (int i = 0; i < count; ++i) {
    s.problems.push_back(seq.problem());
    s.shifted.push_back(shifted);
    const auto r = solver.solve(seq.problem().view(), WarmStart::kPrevious);
    shifted = seq.shift(solver.activeSet());
    seq.advance(r.status == QpStatus::kOptimal ? Eigen::VectorXd(solver.x())
                                               : Eigen::VectorXd::Zero(seq.problem().n()));
  }
  return s;
}

void report(benchmark::State& state, std::vector<double>& us, long iterations, long solves,
            long failures) {
  std::sort(us.begin(), us.end());
  if (us.empty()) return;
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["max_us"] = us.back();
  state.counters["iters_mean"] = double(iterations) / double(solves);
  state.counters["not_optimal"] = double(failures);
}

enum class Mode { kCold, kColdWithFactorisation, kWarmPrevious, kWarmShifted };

void BM_MpcSolve(benchmark::State& state, int horizon, Mode mode) {
  const MpcSet& set = mpcSet(horizon);
  const int n = set.problems[0].n();
  const int m = set.problems[0].m();
  ActiveSetSolver solver(n, m);
  solver.factorizeHessian(set.problems[0].H.data(), n);  // H is the same in every cycle
  std::vector<double> us;
  us.reserve(1 << 20);
  long iterations = 0, solves = 0, failures = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const QpProblem& p = set.problems[i];
    hri::qp::QpView v = p.view();
    if (mode != Mode::kColdWithFactorisation) v.H = nullptr;
    const auto t0 = Clock::now();
    hri::qp::QpResult r;
    switch (mode) {
      case Mode::kCold:
      case Mode::kColdWithFactorisation:
        r = solver.solve(v);
        break;
      case Mode::kWarmPrevious:
        r = solver.solve(v, i == 0 ? WarmStart::kCold : WarmStart::kPrevious);
        break;
      case Mode::kWarmShifted:
        r = solver.solve(v, hri::qp::ActiveSetView{set.shifted[i].data(),
                                                   static_cast<int>(set.shifted[i].size())});
        break;
    }
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(r);
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iterations += r.iterations;
    failures += r.status != QpStatus::kOptimal;
    ++solves;
    i = (i + 1) % set.problems.size();
  }
  state.counters["n"] = n;
  state.counters["m"] = m;
  report(state, us, iterations, solves, failures);
}

void BM_PlaneSolveCold(benchmark::State& state) {
  std::mt19937 rng(3);
  std::vector<QpProblem> problems;
  for (int i = 0; i < 256; ++i) problems.push_back(hri::test::makePlaneShapedQp(10, rng));
  ActiveSetSolver solver(5, problems[0].m());
  solver.factorizeHessian(problems[0].H.data(), 5);  // α, β fixed: the same H for every plane
  std::vector<double> us;
  us.reserve(1 << 20);
  long iterations = 0, solves = 0, failures = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    hri::qp::QpView v = problems[i].view();
    v.H = nullptr;
    const auto t0 = Clock::now();
    const auto r = solver.solve(v);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(r);
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iterations += r.iterations;
    failures += r.status != QpStatus::kOptimal;
    ++solves;
    i = (i + 1) % problems.size();
  }
  state.counters["m"] = problems[0].m();
  report(state, us, iterations, solves, failures);
}

BENCHMARK_CAPTURE(BM_MpcSolve, n70_warm_previous, 10, Mode::kWarmPrevious);
BENCHMARK_CAPTURE(BM_MpcSolve, n70_warm_shifted, 10, Mode::kWarmShifted);
BENCHMARK_CAPTURE(BM_MpcSolve, n70_cold, 10, Mode::kCold);
BENCHMARK_CAPTURE(BM_MpcSolve, n70_cold_with_factorisation, 10, Mode::kColdWithFactorisation);
BENCHMARK_CAPTURE(BM_MpcSolve, n140_warm_previous, 20, Mode::kWarmPrevious);
BENCHMARK_CAPTURE(BM_MpcSolve, n140_warm_shifted, 20, Mode::kWarmShifted);
BENCHMARK_CAPTURE(BM_MpcSolve, n140_cold, 20, Mode::kCold);
BENCHMARK(BM_PlaneSolveCold);
// Fixed iteration counts (no time-driven estimate): the same solves in every run, so callgrind's
// instruction counts compare exactly between builds (docs/benchmarks.md, issue 16).
BENCHMARK_CAPTURE(BM_MpcSolve, n70_warm_previous, 10, Mode::kWarmPrevious)->Iterations(300);
BENCHMARK_CAPTURE(BM_MpcSolve, n140_warm_previous, 20, Mode::kWarmPrevious)->Iterations(150);
BENCHMARK(BM_PlaneSolveCold)->Iterations(2560);

}  // namespace

BENCHMARK_MAIN();
