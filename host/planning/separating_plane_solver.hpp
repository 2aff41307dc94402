#pragma once
// SeparatingPlaneSolver: Eq. (lp) of the paper for one horizon step k. Finds a plane aᵀx = b with
// the hand's vertices at k and k+1 on one side (aᵀp ≤ b) and the robot's on the other with the
// largest margin d (aᵀr ≥ b + d), smoothed toward the previous plane (aᵖ, bᵖ):
//   min −d + αd² + β‖a − aᵖ‖² + β(b − bᵖ)²   s.t. −1 ≤ a ≤ 1,  1 − ε ≤ aᵀaᵖ ≤ 1.
// One instance per horizon step keeps its own QP workspace and warm start across cycles.
#include <Eigen/Core>
#include <vector>

#include "planning/qp/active_set_solver.hpp"

namespace hri::planning {

struct PlaneSettings {
  double alpha = 0.05;   // weight of d² (keeps d bounded when the sets are far apart)
  double beta = 0.05;    // smoothing toward the previous plane
  double epsilon = 0.2;  // linearised unit-norm band on a
};

struct SeparatingPlane {
  Eigen::Vector3d a = Eigen::Vector3d::UnitX();  // unit normal, from the hand toward the robot
  double b = 0.0;                                // aᵀx = b, in metres (a is unit)
  double margin = 0.0;  // d after normalisation: min aᵀr − b over the robot vertices
  bool valid = false;
};

class SeparatingPlaneSolver {
 public:
  SeparatingPlaneSolver(int max_hand_points, int max_robot_points, PlaneSettings settings = {});

  // hand: points of the hand shape at k and k+1; robot: robot vertices at k and k+1. previous: the
  // plane found for this step last cycle (or !valid: start from the centroid direction). The result
  // is normalised (‖a‖ = 1, b and margin in metres). Returns the QP status; on failure `out` is the
  // centroid plane (valid = false).
  qp::QpStatus solve(const Eigen::Vector3d* hand, int hand_count, const Eigen::Vector3d* robot,
                     int robot_count, const SeparatingPlane& previous, SeparatingPlane& out);
  int lastIterations() const { return last_iterations_; }

 private:
  PlaneSettings s_;
  int max_hand_, max_robot_;
  qp::ActiveSetSolver solver_;
  Eigen::Matrix<double, 5, 5> H_;
  Eigen::Matrix<double, 5, 1> g_, lb_, ub_;
  qp::RowMatrixXd A_;
  Eigen::VectorXd lbA_, ubA_;
  int last_hand_ = -1, last_robot_ = -1;
  int last_iterations_ = 0;
};

}  // namespace hri::planning
