#include "planning/safety_mpc.hpp"

#include "planning/qp/kkt_residuals.hpp"

#include <algorithm>
#include <cmath>

namespace hri::planning {

namespace {
constexpr int J = kJoints;
constexpr double kMinimumRelaxedMargin = 0.03;  // m
// End-effector speed rows per step (see eeSpeedDirections). The polytope they bound reaches at
// most 1.12807 times its inscribed radius (largest ratio over 2·10⁷ sampled directions;
// SafetyMpcTest.EeSpeedPolytopeIsInsideTheBall checks it), so dividing v_max by 1.1285 keeps
// |J_ee q̇| ≤ v_max in every direction, up to the linearisation of J_ee.
constexpr int kEeRowsPerStep = kEeSpeedDirections;
// A row's Jacobian coefficients (m/rad, arm links of 0.1-1 m) at or below this are rounding
// noise, e.g. a vertex on the base link (J = 1e-18..5e-17): the row is the constant 0, never a
// constraint. It is dropped when its bound admits 0 (within kZeroRowBoundTolerance) and written
// as an exact zero row otherwise, which the solver reports as infeasible with that row named.
constexpr double kNegligibleCoefficient = 1e-12;
constexpr double kZeroRowBoundTolerance = 1e-9;  // the solver's primal tolerance
bool negligible(const Eigen::Matrix<double, 1, kJoints>& c) {
  return c.lpNorm<Eigen::Infinity>() <= kNegligibleCoefficient;
}
}  // namespace

const std::array<Eigen::Vector3d, kEeSpeedDirections>& eeSpeedDirections() {
  static const std::array<Eigen::Vector3d, kEeSpeedDirections> d = {
      Eigen::Vector3d::UnitX(),
      Eigen::Vector3d::UnitY(),
      Eigen::Vector3d::UnitZ(),
      Eigen::Vector3d(1, 1, 1).normalized(),
      Eigen::Vector3d(1, 1, -1).normalized(),
      Eigen::Vector3d(1, -1, 1).normalized(),
      Eigen::Vector3d(-1, 1, 1).normalized(),
      Eigen::Vector3d(1, 1, 0).normalized(),
      Eigen::Vector3d(1, -1, 0).normalized(),
      Eigen::Vector3d(1, 0, 1).normalized(),
      Eigen::Vector3d(1, 0, -1).normalized(),
      Eigen::Vector3d(0, 1, 1).normalized(),
      Eigen::Vector3d(0, 1, -1).normalized()};
  return d;
}

SafetyMpc::SafetyMpc(const MpcSettings& settings, int vertex_count)
    : s_(settings),
      N_(std::clamp(settings.horizon, 2, kMaxHorizon)),
      V_(std::clamp(vertex_count, 0, robot::kMaxVertices)),
      n_(J * N_),
      m_(0),
      solver_(J * N_, J * N_ + J * (N_ - 1) + J + kEeRowsPerStep * (N_ - 1) + V_ * (2 * N_ - 1)) {
  pos_ = 0;
  vel_ = pos_ + J * N_;
  term_ = vel_ + J * (N_ - 1);
  ee_ = term_ + J;
  avoid1_ = ee_ + kEeRowsPerStep * (N_ - 1);
  avoid2_ = avoid1_ + V_ * (N_ - 1);
  m_ = avoid2_ + V_ * N_;
  s_.horizon = N_;
  Phi_q_ = Eigen::MatrixXd::Zero(n_, n_);
  Phi_v_ = Eigen::MatrixXd::Zero(n_, n_);
  const double dt = s_.dt;
  for (int k = 1; k <= N_; ++k) {
    for (int l = 0; l < k; ++l) {
      Phi_q_.block((k - 1) * J, l * J, J, J).diagonal().setConstant((k - l - 0.5) * dt * dt);
      Phi_v_.block((k - 1) * J, l * J, J, J).diagonal().setConstant(dt);
    }
  }
  // Σ_k ‖q_k − q_ref‖²_wq + ‖q̇_k − q̇_ref‖²_wv + ‖u − u_ref‖²_wu, k = 1..N: a constant Hessian.
  H_ = 2.0 * (s_.weight_position * Phi_q_.transpose() * Phi_q_ +
              s_.weight_velocity * Phi_v_.transpose() * Phi_v_ +
              s_.weight_acceleration * Eigen::MatrixXd::Identity(n_, n_));
  solver_.factorizeHessian(H_.data(), n_);
  g_.resize(n_);
  lb_.resize(n_);
  ub_.resize(n_);
  lbA_.resize(m_);
  ubA_.resize(m_);
  cq_.resize(n_);
  cv_.resize(n_);
  ref_q_.resize(n_);
  ref_v_.resize(n_);
  ref_u_.resize(n_);
  work_.resize(n_);
  A_ = qp::RowMatrixXd::Zero(m_, n_);
  shifted_.resize(n_);
  z_bounds_.resize(n_);
  z_rows_.resize(m_);
  z_work_.resize(n_);
  buildConstantRows();
}

void SafetyMpc::buildConstantRows() {
  for (int k = 1; k <= N_; ++k)
    A_.middleRows(pos_ + (k - 1) * J, J) = Phi_q_.middleRows((k - 1) * J, J);
  for (int k = 1; k < N_; ++k)
    A_.middleRows(vel_ + (k - 1) * J, J) = Phi_v_.middleRows((k - 1) * J, J);
  A_.middleRows(term_, J) = Phi_v_.middleRows((N_ - 1) * J, J);
}

void SafetyMpc::buildCycle(const MpcInput& in) {
  const double dt = s_.dt;
  const JointVector& q0 = in.start.q;
  const JointVector& qd0 = in.start.qd;
  for (int k = 1; k <= N_; ++k) {
    cq_.segment<J>((k - 1) * J) = q0 + k * dt * qd0;
    cv_.segment<J>((k - 1) * J) = qd0;
    ref_q_.segment<J>((k - 1) * J) = in.q_ref[k];
    ref_v_.segment<J>((k - 1) * J) = in.qd_ref[k];
    ref_u_.segment<J>((k - 1) * J) = in.u_ref[k - 1];
  }
  // g = 2(Φqᵀ wq (c_q − q_ref) + Φvᵀ wv (c_v − q̇_ref) − wu u_ref)
  work_ = cq_ - ref_q_;
  g_.noalias() = (2.0 * s_.weight_position) * (Phi_q_.transpose() * work_);
  work_ = cv_ - ref_v_;
  g_.noalias() += (2.0 * s_.weight_velocity) * (Phi_v_.transpose() * work_);
  g_.noalias() -= (2.0 * s_.weight_acceleration) * ref_u_;

  for (int k = 0; k < N_; ++k) {
    lb_.segment<J>(k * J) = -bounds_.qdd_max;
    ub_.segment<J>(k * J) = bounds_.qdd_max;
  }
  for (int k = 1; k <= N_; ++k) {
    lbA_.segment<J>(pos_ + (k - 1) * J) = bounds_.q_min - cq_.segment<J>((k - 1) * J);
    ubA_.segment<J>(pos_ + (k - 1) * J) = bounds_.q_max - cq_.segment<J>((k - 1) * J);
  }
  for (int k = 1; k < N_; ++k) {
    lbA_.segment<J>(vel_ + (k - 1) * J) = -bounds_.qd_max - qd0;
    ubA_.segment<J>(vel_ + (k - 1) * J) = bounds_.qd_max - qd0;
  }
  lbA_.segment<J>(term_) = -qd0;  // q̇_N = 0
  ubA_.segment<J>(term_) = -qd0;

  const LinearisationPoint* lin = in.linearisation;
  // End-effector speed, k = 1..N-1: |dᵢᵀ J_ee q̇_k| ≤ v_max / 1.1285 for the 3 axes, 4 cube
  // diagonals and 6 face diagonals: an inner polytope of the ball |v| ≤ v_max (see kEeRowsPerStep).
  const double ee_bound = bounds_.ee_speed_max / kEePolytopeCircumradius;
  const auto& directions = eeSpeedDirections();
  for (int k = 1; k < N_; ++k) {
    const robot::PositionJacobian& Je = lin[k].ee_jacobian;
    for (int e = 0; e < kEeRowsPerStep; ++e) {
      const int r = ee_ + (k - 1) * kEeRowsPerStep + e;
      const Eigen::Matrix<double, 1, J> c = directions[e].transpose() * Je;
      A_.row(r).setZero();
      if (!(bounds_.ee_speed_max < qp::kInfinity) || negligible(c)) {  // |0| ≤ bound holds
        lbA_[r] = -qp::kInfinity;
        ubA_[r] = qp::kInfinity;
        continue;
      }
      for (int l = 0; l < k; ++l) A_.row(r).segment<J>(l * J) = dt * c;
      const double offset = c.dot(qd0);
      lbA_[r] = -ee_bound - offset;
      ubA_[r] = ee_bound - offset;
    }
  }

  // Avoidance: plane k against the robot vertices at q_k (k ≥ 1) and at q_{k+1}.
  auto avoidanceRow = [&](int r, int k_plane, int k_state, int i) {
    const SeparatingPlane& pl = in.planes[k_plane];
    A_.row(r).setZero();
    if (!pl.valid || k_state < 1) {
      lbA_[r] = -qp::kInfinity;
      ubA_[r] = qp::kInfinity;
      return;
    }
    const LinearisationPoint& lp = lin[k_state];
    const Eigen::Matrix<double, 1, J> c = pl.a.transpose() * lp.jacobians.jacobian[i];
    for (int l = 0; l < k_state; ++l) {
      A_.row(r).segment<J>(l * J) = ((k_state - l - 0.5) * dt * dt) * c;
    }
    // aᵀr(qᵖ) + c (c_q + Φ U − qᵖ) ≥ b + margin + ρ. The margin is d_safe, except when the
    // vertex is already closer than that to this plane now (the hand came to the robot): then it
    // may not get any closer than it is, which keeps the QP feasible without letting it approach.
    // Below the floor there is no relaxation: the QP fails and the robot stops on its last plan.
    const double now = pl.a.dot(lin[0].vertices.position[i]) - pl.b - lp.vertices.radius[i];
    const double floor = std::min(bounds_.d_safe, kMinimumRelaxedMargin);
    const double margin = std::min(bounds_.d_safe, std::max(now, floor));
    lbA_[r] = pl.b + margin + lp.vertices.radius[i] - pl.a.dot(lp.vertices.position[i]) +
              c.dot(lp.q - cq_.segment<J>((k_state - 1) * J));
    ubA_[r] = qp::kInfinity;
    if (negligible(c)) {  // U does not move this vertex: 0 ≥ lbA holds or cannot hold
      A_.row(r).setZero();
      if (lbA_[r] <= kZeroRowBoundTolerance) {
        lbA_[r] = -qp::kInfinity;
      } else if (fixed_part_row_ < 0) {
        fixed_part_row_ = r;
      }
    }
  };
  fixed_part_row_ = -1;
  for (int k = 1; k < N_; ++k) {
    for (int i = 0; i < V_; ++i) avoidanceRow(avoid1Row(k, i), k, k, i);
  }
  for (int k = 0; k < N_; ++k) {
    for (int i = 0; i < V_; ++i) avoidanceRow(avoid2Row(k, i), k, k + 1, i);
  }
}

void SafetyMpc::shiftActiveSet() {
  // Last cycle's active set, one step earlier: what was true of step k is a guess for step k-1.
  int count = 0;
  for (const qp::ActiveConstraint& c : solver_.activeSet()) {
    const int idx = c.index;
    int to = -1;
    if (idx < n_) {
      if (idx >= J) to = idx - J;
    } else {
      const int row = idx - n_;
      auto block = [&](int begin, int width, int steps) {
        if (row >= begin && row < begin + width * steps && row - begin >= width) {
          to = n_ + row - width;
          return true;
        }
        return row >= begin && row < begin + width * steps;
      };
      if (!block(pos_, J, N_) && !block(vel_, J, N_ - 1) && !(row >= term_ && row < ee_) &&
          !block(ee_, kEeRowsPerStep, N_ - 1) && !block(avoid1_, V_, N_ - 1)) {
        block(avoid2_, V_, N_);
      }
    }
    if (to >= 0 && count < n_) shifted_[count++] = {to, c.side};
  }
  shifted_count_ = count;
}

MpcResult SafetyMpc::solve(const MpcInput& in, Warm warm, PlanTrajectory& out) {
  MpcResult res;
  if (in.linearisation == nullptr || in.planes == nullptr) return res;
  if (warm == Warm::kShifted) shiftActiveSet();
  buildCycle(in);
  const qp::QpView v = lastProblem();
  if (fixed_part_row_ >= 0) {  // infeasible as built: nothing for the solver to find
    res.status = qp::QpStatus::kInfeasible;
    res.fixed_part_row = fixed_part_row_;
    return res;
  }
  qp::QpResult r;
  switch (warm) {
    case Warm::kCold:
      r = solver_.solve(v);
      break;
    case Warm::kPrevious:
      r = solver_.solve(v, qp::WarmStart::kPrevious);
      break;
    case Warm::kShifted:
      r = solver_.solve(v, qp::ActiveSetView{shifted_.data(), shifted_count_});
      break;
  }
  res.status = r.status;
  res.iterations = r.iterations;
  res.active_constraints = r.active_count;
  if (r.status == qp::QpStatus::kInfeasible &&
      solver_.infeasibilityCertificate(z_bounds_.head(n_), z_rows_.head(m_))) {
    const qp::CertificateCheck c =
        qp::checkInfeasibilityCertificate(v, z_bounds_, z_rows_, 1e-9, z_work_);
    res.certificate_checked = c.valid;
    res.certificate_residual = c.residual;
    res.certificate_violation = c.violation_bound;
  }
  if (r.status != qp::QpStatus::kOptimal) return res;
  for (const qp::ActiveConstraint& c : solver_.activeSet()) {
    res.avoidance_rows_active += c.index >= n_ + avoid1_;
  }
  out.plan.steps = static_cast<std::uint8_t>(N_);
  out.plan.dt_us = planStepUs(s_.dt);
  out.plan.q0 = in.start.q;
  out.plan.qd0 = in.start.qd;
  const auto x = solver_.x();
  for (int k = 0; k < N_; ++k) out.plan.u[k] = x.segment<J>(k * J);
  out.rebuild();
  return res;
}

qp::QpView SafetyMpc::lastProblem() const {
  return {n_, m_, nullptr, g_.data(), A_.data(), lbA_.data(), ubA_.data(), lb_.data(), ub_.data()};
}

}  // namespace hri::planning
