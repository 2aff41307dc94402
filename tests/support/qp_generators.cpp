#include "support/qp_generators.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace hri::test {

using qp::ActiveConstraint;
using qp::ConstraintSide;
using qp::kInfinity;
using qp::QpProblem;

namespace {
Eigen::MatrixXd randomOrthogonal(int n, std::mt19937& rng) {
  std::normal_distribution<double> N01;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < M.size(); ++i) M.data()[i] = N01(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  return qr.householderQ();
}
}  // namespace

KnownSolutionQp makeKnownSolutionQp(const KnownSolutionSpec& s, std::mt19937& rng) {
  std::normal_distribution<double> N01;
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * U01(rng); };
  const int n = s.n;
  const int m = s.m;
  KnownSolutionQp k;
  QpProblem& p = k.problem;
  p = QpProblem::unconstrained(n, m);
  const Eigen::MatrixXd V = randomOrthogonal(n, rng);
  Eigen::VectorXd ev(n);
  for (int i = 0; i < n; ++i) ev[i] = std::pow(s.condition, n > 1 ? double(i) / (n - 1) : 0.0);
  p.H = V * ev.asDiagonal() * V.transpose();
  p.H = 0.5 * (p.H + p.H.transpose());
  for (int i = 0; i < p.A.size(); ++i) p.A.data()[i] = N01(rng);
  k.x = Eigen::VectorXd::NullaryExpr(n, [&]() { return uni(-1.0, 1.0); });
  k.y_bounds = Eigen::VectorXd::Zero(n);
  k.y_rows = Eigen::VectorXd::Zero(m);

  std::vector<int> rows(m), vars(n);
  std::iota(rows.begin(), rows.end(), 0);
  std::iota(vars.begin(), vars.end(), 0);
  std::shuffle(rows.begin(), rows.end(), rng);
  std::shuffle(vars.begin(), vars.end(), rng);
  const int n_eq = std::min(s.equality_rows, m);
  const int n_ar = std::min(s.active_rows, m - n_eq);
  const int n_ab = std::min(s.active_bounds, n - n_eq - n_ar);
  const Eigen::VectorXd ax = p.A * k.x;
  auto otherSide = [&](double v, double sign) {  // the inactive side of a constraint
    return U01(rng) < s.infinite_fraction ? sign * kInfinity : v + sign * uni(0.3, 2.0);
  };
  for (int t = 0; t < m; ++t) {
    const int i = rows[t];
    if (t < n_eq) {
      p.lbA[i] = p.ubA[i] = ax[i];
      k.y_rows[i] = uni(0.5, 2.0) * (U01(rng) < 0.5 ? -1 : 1);
    } else if (t < n_eq + n_ar) {
      const bool lower = U01(rng) < 0.5;
      if (lower) {
        p.lbA[i] = ax[i];
        p.ubA[i] = otherSide(ax[i], +1);
        k.y_rows[i] = -uni(0.5, 2.0);
      } else {
        p.ubA[i] = ax[i];
        p.lbA[i] = otherSide(ax[i], -1);
        k.y_rows[i] = uni(0.5, 2.0);
      }
    } else {
      p.lbA[i] = otherSide(ax[i], -1);
      p.ubA[i] = otherSide(ax[i], +1);
    }
  }
  for (int t = 0; t < n; ++t) {
    const int i = vars[t];
    if (t < n_ab) {
      const bool lower = U01(rng) < 0.5;
      if (lower) {
        p.lb[i] = k.x[i];
        p.ub[i] = k.x[i] + uni(0.3, 2.0);
        k.y_bounds[i] = -uni(0.5, 2.0);
      } else {
        p.ub[i] = k.x[i];
        p.lb[i] = k.x[i] - uni(0.3, 2.0);
        k.y_bounds[i] = uni(0.5, 2.0);
      }
    } else if (s.box) {
      p.lb[i] = k.x[i] - uni(0.3, 2.0);
      p.ub[i] = k.x[i] + uni(0.3, 2.0);
    }
  }
  k.active = n_eq + n_ar + n_ab;
  p.g = -(p.H * k.x) - k.y_bounds - p.A.transpose() * k.y_rows;
  return k;
}

BruteForceResult bruteForceSolve(const QpProblem& p) {
  const int n = p.n();
  const int m = p.m();
  const int total = n + m;
  BruteForceResult best;
  std::vector<int> state(total, 0);  // 0 inactive, 1 lower, 2 upper
  auto lo = [&](int i) { return i < n ? p.lb[i] : p.lbA[i - n]; };
  auto hi = [&](int i) { return i < n ? p.ub[i] : p.ubA[i - n]; };
  auto row = [&](int i) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
    if (i < n) {
      a[i] = 1.0;
    } else {
      a = p.A.row(i - n).transpose();
    }
    return a;
  };
  while (true) {
    std::vector<int> W;
    bool valid = true;
    for (int i = 0; i < total && valid; ++i) {
      const bool eq = lo(i) == hi(i);
      if (eq && state[i] != 1) valid = false;  // equalities: only "active" (state 1)
      if (state[i] == 1 && !(lo(i) > -kInfinity)) valid = false;
      if (state[i] == 2 && !(hi(i) < kInfinity)) valid = false;
      if (state[i] != 0) W.push_back(i);
    }
    if (valid && static_cast<int>(W.size()) <= n) {
      const int q = static_cast<int>(W.size());
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + q, n + q);
      Eigen::VectorXd rhs(n + q);
      K.topLeftCorner(n, n) = p.H;
      rhs.head(n) = -p.g;
      for (int k = 0; k < q; ++k) {
        const Eigen::VectorXd a = row(W[k]);
        K.block(0, n + k, n, 1) = a;
        K.block(n + k, 0, 1, n) = a.transpose();
        rhs[n + k] = state[W[k]] == 1 ? lo(W[k]) : hi(W[k]);
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
      if (lu.rank() == n + q) {
        const Eigen::VectorXd sol = lu.solve(rhs);
        const Eigen::VectorXd x = sol.head(n);
        bool ok = true;
        for (int i = 0; i < total && ok; ++i) {
          const double v = row(i).dot(x);
          if (v < lo(i) - 1e-9 || v > hi(i) + 1e-9) ok = false;
        }
        for (int k = 0; k < q && ok; ++k) {
          const double y = sol[n + k];  // solver convention: Hx + g + Σ y a = 0
          const int i = W[k];
          if (lo(i) == hi(i)) continue;
          if (state[i] == 1 && y > 1e-9) ok = false;
          if (state[i] == 2 && y < -1e-9) ok = false;
        }
        if (ok) {
          const double f = 0.5 * x.dot(p.H * x) + p.g.dot(x);
          if (!best.feasible || f < best.objective) {
            best.feasible = true;
            best.x = x;
            best.objective = f;
          }
        }
      }
    }
    int i = 0;
    while (i < total && state[i] == 2) state[i++] = 0;
    if (i == total) break;
    ++state[i];
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
MpcShapedSequence::MpcShapedSequence(const MpcShapedSpec& spec) : s_(spec) {
  const int J = s_.joints;
  const int N = s_.horizon;
  n_ = J * N;
  std::mt19937 rng(s_.seed);
  std::normal_distribution<double> N01;
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  // Panda-like limits (see docs/robot.md for the real ones).
  qmin_ = (Eigen::VectorXd(7) << -2.9, -1.76, -2.9, -3.07, -2.9, -0.02, -2.9).finished().head(J);
  qmax_ = (Eigen::VectorXd(7) << 2.9, 1.76, 2.9, -0.07, 2.9, 3.75, 2.9).finished().head(J);
  vmax_ = (Eigen::VectorXd(7) << 2.17, 2.17, 2.17, 2.17, 2.61, 2.61, 2.61).finished().head(J) * 0.5;
  amax_ = (Eigen::VectorXd(7) << 15, 7.5, 10, 12.5, 15, 20, 20).finished().head(J) * 0.3;
  q0_ = (Eigen::VectorXd(7) << 0.0, -0.6, 0.0, -2.2, 0.0, 1.6, 0.8).finished().head(J);
  qd0_ = Eigen::VectorXd::Zero(J);
  qref_ = (Eigen::VectorXd(7) << 1.2, 0.2, 0.3, -1.6, 0.2, 1.9, 0.4).finished().head(J);
  for (int i = 0; i < s_.vertices; ++i) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> Ji(3, J);
    for (int c = 0; c < Ji.size(); ++c) Ji.data()[c] = 0.12 * N01(rng);
    J_.push_back(Ji);
    r0_.push_back(Eigen::Vector3d(0.45 + 0.2 * U(rng), 0.2 * U(rng), 0.45 + 0.2 * U(rng)));
  }
  const double dt = s_.dt;
  Phi_q_ = Eigen::MatrixXd::Zero(J * N, n_);
  Phi_v_ = Eigen::MatrixXd::Zero(J * N, n_);
  for (int k = 1; k <= N; ++k) {
    for (int l = 0; l < k; ++l) {
      Phi_q_.block((k - 1) * J, l * J, J, J).diagonal().setConstant((k - l - 0.5) * dt * dt);
      Phi_v_.block((k - 1) * J, l * J, J, J).diagonal().setConstant(dt);
    }
  }
  build();
}

void MpcShapedSequence::build() {
  const int J = s_.joints;
  const int N = s_.horizon;
  const int V = s_.vertices;
  const double dt = s_.dt;
  const int m = J * N + J * (N - 1) + J + V * (2 * N - 1);
  p_ = QpProblem::unconstrained(n_, m);
  Eigen::VectorXd cq(J * N), cv(J * N), qref(J * N);
  for (int k = 1; k <= N; ++k) {
    cq.segment((k - 1) * J, J) = q0_ + k * dt * qd0_;
    cv.segment((k - 1) * J, J) = qd0_;
    qref.segment((k - 1) * J, J) = qref_;
  }
  const double wq = 10.0, wv = 1.0, wr = 0.01;
  p_.H = 2.0 * (wq * Phi_q_.transpose() * Phi_q_ + wv * Phi_v_.transpose() * Phi_v_ +
                wr * Eigen::MatrixXd::Identity(n_, n_));
  p_.g = 2.0 * (wq * Phi_q_.transpose() * (cq - qref) + wv * Phi_v_.transpose() * cv);
  for (int k = 0; k < N; ++k) {
    p_.lb.segment(k * J, J) = -amax_;
    p_.ub.segment(k * J, J) = amax_;
  }
  int r = 0;
  for (int k = 1; k <= N; ++k, r += J) {  // positions
    p_.A.middleRows(r, J) = Phi_q_.middleRows((k - 1) * J, J);
    p_.lbA.segment(r, J) = qmin_ - cq.segment((k - 1) * J, J);
    p_.ubA.segment(r, J) = qmax_ - cq.segment((k - 1) * J, J);
  }
  for (int k = 1; k < N; ++k, r += J) {  // velocities
    p_.A.middleRows(r, J) = Phi_v_.middleRows((k - 1) * J, J);
    p_.lbA.segment(r, J) = -vmax_ - qd0_;
    p_.ubA.segment(r, J) = vmax_ - qd0_;
  }
  p_.A.middleRows(r, J) = Phi_v_.middleRows((N - 1) * J, J);  // terminal rest
  p_.lbA.segment(r, J) = -qd0_;
  p_.ubA.segment(r, J) = -qd0_;
  r += J;
  collision_begin_ = r;
  // The hand sweeps across the arm's workspace; planes from the zero-input prediction.
  const double radius = 0.08, dsafe = 0.05;
  auto hand = [&](double t) {
    return Eigen::Vector3d(0.45 + 0.45, 0.9 * std::cos(0.4 * t), 0.45 + 0.1 * std::sin(t));
  };
  for (int set = 0; set < 2; ++set) {
    for (int k = 1; k <= N - set; ++k) {
      const int kq = k + set;  // avoidance_2 uses plane k on q_{k+1}
      const Eigen::VectorXd qk = cq.segment((kq - 1) * J, J);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int i = 0; i < V; ++i) centroid += r0_[i] + J_[i] * qk;
      centroid /= V;
      const Eigen::Vector3d h = hand(t_ + k * dt);
      const Eigen::Vector3d a = (centroid - h).normalized();
      const double b = a.dot(h) + radius;
      for (int i = 0; i < V; ++i, ++r) {
        const Eigen::RowVectorXd aj = a.transpose() * J_[i];
        p_.A.row(r) = aj * Phi_q_.middleRows((kq - 1) * J, J);
        p_.lbA[r] = b + dsafe - a.dot(r0_[i]) - aj.dot(qk);
        p_.ubA[r] = kInfinity;
      }
    }
  }
}

void MpcShapedSequence::advance(const Eigen::VectorXd& u) {
  const int J = s_.joints;
  const double dt = s_.dt;
  const Eigen::VectorXd u0 = u.head(J);
  q0_ += dt * qd0_ + 0.5 * dt * dt * u0;
  qd0_ += dt * u0;
  t_ += dt;
  if ((q0_ - qref_).norm() < 0.05 && qd0_.norm() < 0.05) {  // pick <-> place
    static const Eigen::VectorXd kPick =
        (Eigen::VectorXd(7) << 0.0, -0.6, 0.0, -2.2, 0.0, 1.6, 0.8).finished();
    static const Eigen::VectorXd kPlace =
        (Eigen::VectorXd(7) << 1.2, 0.2, 0.3, -1.6, 0.2, 1.9, 0.4).finished();
    qref_ = (qref_ - kPlace.head(J)).norm() < 1e-9 ? kPick.head(J) : kPlace.head(J);
  }
  build();
}

std::vector<ActiveConstraint> MpcShapedSequence::shift(qp::ActiveSetView active) const {
  const int J = s_.joints;
  const int N = s_.horizon;
  const int V = s_.vertices;
  std::vector<ActiveConstraint> out;
  for (const ActiveConstraint& c : active) {
    int idx = c.index;
    if (idx < n_) {  // u_{l,j} -> u_{l-1,j}
      if (idx >= J) out.push_back({idx - J, c.side});
      continue;
    }
    int row = idx - n_;
    // Blocks of rows indexed by horizon step: positions (N), velocities (N-1), terminal (1),
    // plane rows (N and N-1 steps of V rows).
    auto shiftBlock = [&](int begin, int steps, int width) {
      if (row < begin || row >= begin + steps * width) return false;
      if (row - begin >= width) out.push_back({n_ + row - width, c.side});
      return true;
    };
    const int pos = 0, vel = J * N, term = vel + J * (N - 1), c1 = term + J, c2 = c1 + V * N;
    if (shiftBlock(pos, N, J) || shiftBlock(vel, N - 1, J)) continue;
    if (row >= term && row < c1) continue;  // equalities are always in the working set
    if (shiftBlock(c1, N, V) || shiftBlock(c2, N - 1, V)) continue;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
QpProblem makePlaneShapedQp(int points, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int m = 4 * points + 1;
  QpProblem p = QpProblem::unconstrained(5, m);
  const double alpha = 0.05, beta = 0.05, eps = 0.1;
  const Eigen::Vector3d hand(0.6 + 0.05 * U(rng), 0.1 * U(rng), 0.3);
  const Eigen::Vector3d robot(0.3, 0.05 * U(rng), 0.5 + 0.05 * U(rng));
  Eigen::Vector3d ap = (robot - hand).normalized();
  ap += 0.2 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  ap.normalize();
  const double bp = ap.dot(hand) + 0.1;
  p.H = Eigen::VectorXd(
            (Eigen::VectorXd(5) << 2 * beta, 2 * beta, 2 * beta, 2 * beta, 2 * alpha).finished())
            .asDiagonal();
  p.g << -2 * beta * ap, -2 * beta * bp, -1.0;
  int r = 0;
  for (int i = 0; i < 2 * points; ++i, ++r) {  // hand vertices at k and k+1: aᵀp - b ≤ 0
    const Eigen::Vector3d v = hand + 0.08 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    p.A.row(r) << v.transpose(), -1.0, 0.0;
    p.ubA[r] = 0.0;
  }
  for (int i = 0; i < 2 * points; ++i, ++r) {  // robot vertices: aᵀr - b - d ≥ 0
    const Eigen::Vector3d v = robot + 0.1 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    p.A.row(r) << v.transpose(), -1.0, -1.0;
    p.lbA[r] = 0.0;
  }
  p.A.row(r) << ap.transpose(), 0.0, 0.0;  // 1-ε ≤ aᵀaᵖ ≤ 1
  p.lbA[r] = 1.0 - eps;
  p.ubA[r] = 1.0;
  p.lb.head(3).setConstant(-1.0);
  p.ub.head(3).setConstant(1.0);
  return p;
}

}  // namespace hri::test
