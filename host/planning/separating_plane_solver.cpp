#include "planning/separating_plane_solver.hpp"

#include <cmath>

namespace hri::planning {

SeparatingPlaneSolver::SeparatingPlaneSolver(int max_hand, int max_robot, PlaneSettings s)
    : s_(s),
      max_hand_(max_hand),
      max_robot_(max_robot),
      solver_(5, max_hand + max_robot + 1),
      A_(max_hand + max_robot + 1, 5),
      lbA_(max_hand + max_robot + 1),
      ubA_(max_hand + max_robot + 1) {
  H_.setZero();
  H_.diagonal() << 2 * s_.beta, 2 * s_.beta, 2 * s_.beta, 2 * s_.beta, 2 * s_.alpha;
  lb_ << -1, -1, -1, -qp::kInfinity, -qp::kInfinity;
  ub_ << 1, 1, 1, qp::kInfinity, qp::kInfinity;
  solver_.factorizeHessian(H_.data(), 5);
}

qp::QpStatus SeparatingPlaneSolver::solve(const Eigen::Vector3d* hand, int nh,
                                          const Eigen::Vector3d* robot, int nr,
                                          const SeparatingPlane& previous, SeparatingPlane& out) {
  if (nh <= 0 || nr <= 0 || nh > max_hand_ || nr > max_robot_) {
    out.valid = false;
    return qp::QpStatus::kInvalidInput;
  }
  // Previous plane, or the direction between the centroids when there is none (first cycle, or
  // the hand just appeared): the linearised norm band needs some aᵖ.
  Eigen::Vector3d ch = Eigen::Vector3d::Zero(), cr = Eigen::Vector3d::Zero();
  for (int i = 0; i < nh; ++i) ch += hand[i];
  for (int i = 0; i < nr; ++i) cr += robot[i];
  ch /= nh;
  cr /= nr;
  Eigen::Vector3d ap;
  double bp;
  if (previous.valid) {
    ap = previous.a;
    bp = previous.b;
  } else {
    ap = cr - ch;
    const double len = ap.norm();
    ap = len > 1e-9 ? Eigen::Vector3d(ap / len) : Eigen::Vector3d::UnitX();
    bp = ap.dot(0.5 * (ch + cr));
  }
  g_ << -2 * s_.beta * ap, -2 * s_.beta * bp, -1.0;
  const int m = nh + nr + 1;
  for (int i = 0; i < nh; ++i) {  // aᵀp − b ≤ 0
    A_.row(i) << hand[i].transpose(), -1.0, 0.0;
    lbA_[i] = -qp::kInfinity;
    ubA_[i] = 0.0;
  }
  for (int i = 0; i < nr; ++i) {  // aᵀr − b − d ≥ 0
    A_.row(nh + i) << robot[i].transpose(), -1.0, -1.0;
    lbA_[nh + i] = 0.0;
    ubA_[nh + i] = qp::kInfinity;
  }
  A_.row(m - 1) << ap.transpose(), 0.0, 0.0;  // 1 − ε ≤ aᵀaᵖ ≤ 1
  lbA_[m - 1] = 1.0 - s_.epsilon;
  ubA_[m - 1] = 1.0;

  qp::QpView v{5,           m,           nullptr,    g_.data(), A_.data(),
               lbA_.data(), ubA_.data(), lb_.data(), ub_.data()};
  // The row layout is the same as last time when the counts are: reuse the active set.
  const bool same_layout = nh == last_hand_ && nr == last_robot_;
  const qp::QpResult r =
      solver_.solve(v, same_layout ? qp::WarmStart::kPrevious : qp::WarmStart::kCold);
  last_hand_ = nh;
  last_robot_ = nr;
  last_iterations_ = r.iterations;
  if (r.status != qp::QpStatus::kOptimal) {
    out.a = ap;
    out.b = bp;
    out.margin = 0.0;
    out.valid = false;
    return r.status;
  }
  const auto x = solver_.x();
  const Eigen::Vector3d a = x.head<3>();
  const double len = a.norm();
  if (!(len > 1e-9)) {
    out.valid = false;
    return qp::QpStatus::kNumericalFailure;
  }
  // Unit normal so that b, d and d_safe are distances in metres.
  out.a = a / len;
  out.b = x[3] / len;
  out.margin = x[4] / len;
  out.valid = true;
  return r.status;
}

}  // namespace hri::planning
