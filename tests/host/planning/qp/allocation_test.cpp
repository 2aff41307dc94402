// solve() allocates nothing: not on a cold start, not on warm starts, not for infeasible input.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "planning/qp/active_set_solver.hpp"
#include "support/allocation_counter.hpp"
#include "support/qp_generators.hpp"

namespace hri::qp {
namespace {

TEST(ActiveSetSolverAllocations, NoneInsideSolve) {
  if (!test::mallocIsHooked()) {
    GTEST_LOG_(INFO)
        << "malloc is not hooked in this build (sanitizer): counting operator new only";
  }
  test::MpcShapedSequence seq({.horizon = 10, .vertices = 12, .seed = 5});
  const int n = seq.problem().n();
  const int m = seq.problem().m();
  ActiveSetSolver solver(n, m);
  // Problems are generated outside the counted region; the solver is constructed before it.
  std::vector<QpProblem> problems;
  for (int i = 0; i < 10; ++i) {
    problems.push_back(seq.problem());
    ActiveSetSolver tmp(n, m);
    tmp.solve(seq.problem().view());
    seq.advance(Eigen::VectorXd(tmp.x()));
  }
  std::mt19937 rng(1);
  const auto known = test::makeKnownSolutionQp({.n = 20, .m = 60, .active_rows = 5}, rng);
  QpProblem infeasible = QpProblem::unconstrained(2, 1);
  infeasible.lb << -1, -1;
  infeasible.ub << 1, 1;
  infeasible.A << 1, 1;
  infeasible.lbA << 3;
  ActiveSetSolver small(20, 60);
  // The tiny path (≤ 8 variables: the plane QPs), cold and warm.
  std::vector<QpProblem> planes;
  for (int i = 0; i < 8; ++i) planes.push_back(test::makePlaneShapedQp(10, rng));
  ActiveSetSolver plane(5, planes[0].m());
  ASSERT_EQ(plane.factorizeHessian(planes[0].H.data(), 5), QpStatus::kOptimal);

  ASSERT_EQ(solver.factorizeHessian(problems[0].H.data(), n), QpStatus::kOptimal);
  test::ScopedAllocationCounter counter;
  int optimal = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    QpView v = problems[i].view();
    v.H = nullptr;  // same Hessian every cycle, as in the MPC
    optimal += solver.solve(v, i == 0 ? WarmStart::kCold : WarmStart::kPrevious).status ==
               QpStatus::kOptimal;
    const auto active = solver.activeSet();
    optimal += solver.solve(v, active).status == QpStatus::kOptimal;
  }
  optimal += small.solve(known.problem.view()).status == QpStatus::kOptimal;  // with H
  int plane_optimal = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    QpView v = planes[i].view();
    v.H = nullptr;
    plane_optimal += plane.solve(v, i % 2 ? WarmStart::kPrevious : WarmStart::kCold).status ==
                     QpStatus::kOptimal;
  }
  EXPECT_EQ(small.solve(infeasible.view()).status, QpStatus::kInfeasible);
  const auto c = counter.count();
  EXPECT_EQ(c.allocations, 0u) << c.bytes << " bytes";
  EXPECT_EQ(c.deallocations, 0u);
  EXPECT_GT(optimal, 15);
  EXPECT_EQ(plane_optimal, 8);
}

}  // namespace
}  // namespace hri::qp
