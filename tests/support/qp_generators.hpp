#pragma once
// Problem generators for QP tests and benchmarks (allocate freely; not real-time code).
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "planning/qp/active_set.hpp"
#include "planning/qp/qp_problem.hpp"

namespace hri::test {

// A random strictly convex QP whose solution is known: built from the KKT conditions with a chosen
// active set (strict complementarity, independent active normals).
struct KnownSolutionQp {
  qp::QpProblem problem;
  Eigen::VectorXd x;         // the solution
  Eigen::VectorXd y_bounds;  // its multipliers (solver convention)
  Eigen::VectorXd y_rows;
  int active = 0;
};
struct KnownSolutionSpec {
  int n = 5;
  int m = 40;
  int active_rows = 3;
  int active_bounds = 1;
  int equality_rows = 0;
  double condition = 1e2;          // of H
  double infinite_fraction = 0.3;  // share of inactive sides left infinite
  bool box = true;                 // finite box on every variable
};
KnownSolutionQp makeKnownSolutionQp(const KnownSolutionSpec& spec, std::mt19937& rng);

// Brute force: try every assignment of (inactive, lower, upper) to every constraint; the feasible
// KKT point with dual-feasible multipliers is the optimum. Tiny problems only (3^(n+m) systems).
struct BruteForceResult {
  bool feasible = false;
  Eigen::VectorXd x;
  double objective = 0.0;
};
BruteForceResult bruteForceSolve(const qp::QpProblem& p);

// MPC-shaped problems: the condensed 7-DoF double integrator over N steps (n = 7N), acceleration
// bounds, two-sided position rows (k = 1..N) and velocity rows (k = 1..N-1), 7 terminal equalities
// q̇_N = 0, and linearised plane rows for a hand sweeping across the arm, as the safety MPC builds
// them. advance() applies u_0 and moves the hand, so consecutive problems differ as in closed loop.
struct MpcShapedSpec {
  int joints = 7;
  int horizon = 10;
  double dt = 0.1;
  int vertices = 12;  // plane rows per step: 2 sets (avoidance at k and k+1) of `vertices`
  std::uint32_t seed = 1;
};
class MpcShapedSequence {
 public:
  explicit MpcShapedSequence(const MpcShapedSpec& spec);
  const qp::QpProblem& problem() const { return p_; }
  void advance(const Eigen::VectorXd& u);  // u: solution of the current problem (n entries)
  int collisionRowBegin() const { return collision_begin_; }
  // Maps an active set of the current problem to the next one: bounds and horizon-indexed rows
  // move one step earlier; what falls off the front is dropped.
  std::vector<qp::ActiveConstraint> shift(qp::ActiveSetView active) const;

 private:
  void build();
  MpcShapedSpec s_;
  int n_ = 0;
  qp::QpProblem p_;
  Eigen::VectorXd q0_, qd0_, qref_, qmin_, qmax_, vmax_, amax_;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> J_;  // per vertex 3×joints
  std::vector<Eigen::Vector3d> r0_;
  Eigen::MatrixXd Phi_q_, Phi_v_;  // stacked q_k and q̇_k as functions of U (k = 1..N)
  double t_ = 0.0;
  int collision_begin_ = 0;
};

// Separating-plane-shaped QP: variables (a, b, d), `points` hand vertices at k and k+1 and as many
// robot vertices, |a| ≤ 1, 1-ε ≤ aᵀaᵖ ≤ 1, cost -d + αd² + β‖a-aᵖ‖² + β(b-bᵖ)².
qp::QpProblem makePlaneShapedQp(int points, std::mt19937& rng);

}  // namespace hri::test
