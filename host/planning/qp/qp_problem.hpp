#pragma once
// Dense convex QP in the form every planner problem is written in:
//   minimise ½xᵀHx + gᵀx  s.t.  lb ≤ x ≤ ub,  lbA ≤ A x ≤ ubA
// A row with lbA = ubA is an equality; |bound| ≥ kInfinity means no bound on that side.
#include <Eigen/Core>

namespace hri::qp {

inline constexpr double kInfinity = 1e20;

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Non-owning view of a problem: what the solver reads. Arrays are row-major.
// lb/ub may be null (no simple bounds); H may be null to reuse the factorised Hessian.
struct QpView {
  int n = 0;
  int m = 0;
  const double* H = nullptr;    // n×n symmetric
  const double* g = nullptr;    // n
  const double* A = nullptr;    // m×n row-major
  const double* lbA = nullptr;  // m
  const double* ubA = nullptr;  // m
  const double* lb = nullptr;   // n
  const double* ub = nullptr;   // n
};

// Owning problem, for files, tests and tools (allocates; not for real-time paths).
struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  RowMatrixXd A;
  Eigen::VectorXd lbA, ubA, lb, ub;

  int n() const { return static_cast<int>(g.size()); }
  int m() const { return static_cast<int>(A.rows()); }
  QpView view() const {
    return {n(), m(), H.data(), g.data(), A.data(), lbA.data(), ubA.data(), lb.data(), ub.data()};
  }
  // An n-variable, m-row problem with H = I, zero g, no bounds (rows and bounds infinite).
  static QpProblem unconstrained(int n, int m);
};

inline QpProblem QpProblem::unconstrained(int n, int m) {
  QpProblem p;
  p.H = Eigen::MatrixXd::Identity(n, n);
  p.g = Eigen::VectorXd::Zero(n);
  p.A = RowMatrixXd::Zero(m, n);
  p.lbA = Eigen::VectorXd::Constant(m, -kInfinity);
  p.ubA = Eigen::VectorXd::Constant(m, kInfinity);
  p.lb = Eigen::VectorXd::Constant(n, -kInfinity);
  p.ub = Eigen::VectorXd::Constant(n, kInfinity);
  return p;
}

}  // namespace hri::qp
