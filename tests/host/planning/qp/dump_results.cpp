// Prints every bit of the results of a fixed set of solves (status, iterations, working set,
// x, multipliers, certificates as hex doubles, plus KKT residuals), so that two builds of the
// solver can be compared: compare_result_dumps.py says whether they differ only by rounding.
// Problems: the plane benchmark's (cold, warm, shifted bounds: some infeasible), random
// known-solution QPs with n = 1..8 (tiny path) and n = 9..38, MPC sequences n = 70 and 140.
// Usage: qp_dump_results > dump.txt   (docs/benchmarks.md, issue 16)
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "planning/qp/active_set_solver.hpp"
#include "planning/qp/kkt_residuals.hpp"
#include "support/qp_generators.hpp"

namespace {

using hri::qp::ActiveSetSolver;
using hri::qp::QpProblem;
using hri::qp::QpResult;
using hri::qp::QpStatus;
using hri::qp::QpView;

unsigned long long bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

// `check` is the problem with its H (the solve may have reused the factorisation: H = null).
void dump(const char* tag, int k, const ActiveSetSolver& s, const QpResult& r,
          const QpView& check) {
  const int n = check.n;
  const int m = check.m;
  std::printf("%s %d st=%d it=%d obj=%llx mv=%llx vc=%d q=%d reg=%d x=", tag, k,
              static_cast<int>(r.status), r.iterations, bits(r.objective), bits(r.max_violation),
              r.violated_constraint, r.active_count, static_cast<int>(r.regularised));
  for (int i = 0; i < n; ++i) std::printf("%llx,", bits(s.x()[i]));
  std::printf(" W=");
  const auto set = s.activeSet();
  for (int i = 0; i < set.size; ++i) {
    std::printf("%d:%d:%llx,", set.items[i].index, static_cast<int>(set.items[i].side),
                bits(s.multiplier(i)));
  }
  if (r.status == QpStatus::kInfeasible) {
    Eigen::VectorXd zb(n), zr(m);
    s.infeasibilityCertificate(zb, zr);
    std::printf(" Z=");
    for (int i = 0; i < n; ++i) std::printf("%llx,", bits(zb[i]));
    for (int i = 0; i < m; ++i) {
      if (zr[i] != 0.0) std::printf("%d:%llx,", i, bits(zr[i]));
    }
  }
  if (r.status == QpStatus::kOptimal) {
    Eigen::VectorXd yb(n), yr(m);
    s.multipliers(yb, yr);
    const auto kkt = hri::qp::computeKktResiduals(check, Eigen::VectorXd(s.x()), yb, yr);
    std::printf(" kkt=%.3e,%.3e,%.3e", kkt.stationarity, kkt.primal, kkt.complementarity);
  }
  std::printf("\n");
}

void planes() {
  std::mt19937 rng(3);  // as BM_PlaneSolveCold
  for (int points : {10, 4, 8, 16}) {
    std::vector<QpProblem> ps;
    for (int i = 0; i < 300; ++i) ps.push_back(hri::test::makePlaneShapedQp(points, rng));
    ActiveSetSolver s(5, ps[0].m());
    s.factorizeHessian(ps[0].H.data(), 5);
    for (int i = 0; i < 300; ++i) {
      QpView v = ps[i].view();
      v.H = nullptr;
      dump("plane", i, s, s.solve(v), ps[i].view());
    }
    for (int i = 0; i < 300; ++i) {
      QpView v = ps[i].view();
      v.H = nullptr;
      dump("plane-warm", i, s, s.solve(v, hri::qp::WarmStart::kPrevious), ps[i].view());
    }
    for (int i = 0; i < 300; ++i) {  // every 7th row moved by 0.5: some become infeasible
      QpProblem p = ps[i];
      for (int j = i % 7; j < p.m(); j += 7) {
        p.lbA[j] += 0.5;
        p.ubA[j] += 0.5;
      }
      QpView v = p.view();
      v.H = nullptr;
      dump("plane-shifted", i, s, s.solve(v), p.view());
    }
  }
}

void knownSolution(const char* tag, int count, int n0, int n_range, int m_range, unsigned seed) {
  std::mt19937 rng(seed);
  for (int k = 0; k < count; ++k) {
    hri::test::KnownSolutionSpec spec;
    spec.n = n0 + k % n_range;
    spec.m = k % m_range + (n0 > 1 ? 5 : 0);
    spec.active_rows = std::min(spec.m, std::min(spec.n, k % 4));
    spec.active_bounds = std::min(spec.n - spec.active_rows, k % 3);
    spec.equality_rows = k % 5 == 0 && spec.active_rows > 0 ? 1 : 0;
    spec.condition = k % 3 == 0 ? 1e6 : 1e2;
    spec.box = k % 2 == 0;
    const auto q = hri::test::makeKnownSolutionQp(spec, rng);
    ActiveSetSolver s(spec.n, spec.m);
    const QpView v = q.problem.view();
    dump(tag, k, s, s.solve(v), v);
    char warm[32];
    std::snprintf(warm, sizeof warm, "%s-warm", tag);
    dump(warm, k, s, s.solve(v, hri::qp::WarmStart::kPrevious), v);
  }
}

void mpc(int horizon) {
  hri::test::MpcShapedSequence seq(
      {.horizon = horizon, .vertices = horizon == 10 ? 12 : 8, .seed = 11});
  const int n = seq.problem().n();
  const int m = seq.problem().m();
  ActiveSetSolver warm(n, m), cold(n, m);
  for (int i = 0; i < 120; ++i) {
    const QpView v = seq.problem().view();
    const QpResult r = warm.solve(v, hri::qp::WarmStart::kPrevious);
    dump(horizon == 10 ? "mpc70-warm" : "mpc140-warm", i, warm, r, v);
    dump(horizon == 10 ? "mpc70-cold" : "mpc140-cold", i, cold, cold.solve(v), v);
    seq.advance(r.status == QpStatus::kOptimal ? Eigen::VectorXd(warm.x())
                                               : Eigen::VectorXd::Zero(n));
  }
}

}  // namespace

int main() {
  planes();
  knownSolution("tiny", 2000, 1, 8, 50, 5);
  knownSolution("general", 200, 9, 30, 80, 7);
  mpc(10);
  mpc(20);
  return 0;
}
