// Robot model costs per MPC cycle: vertices + Jacobians of the Panda (7 DoF, 20 vertices), the
// end-effector Jacobian, and the true clearance against a hand sphere / an 8-point hull.
#include <benchmark/benchmark.h>

#include "robot/capsule_clearance.hpp"
#include "robot/panda.hpp"
#include "robot/robot_kinematics.hpp"

namespace {

using hri::robot::JointVector;

const hri::robot::RobotKinematics& panda() {
  static const hri::robot::RobotKinematics k = [] {
    hri::robot::RobotDescription d;
    hri::robot::panda::loadDescription(d);
    hri::robot::RobotKinematics out;
    out.init(d);
    return out;
  }();
  return k;
}

// Poses that change every iteration so nothing is hoisted out of the loop.
JointVector pose(int i) {
  JointVector q = hri::robot::panda::readyPose();
  q[0] += 1e-3 * (i % 100);
  q[3] += 1e-3 * (i % 37);
  return q;
}

void BM_VerticesAndJacobians(benchmark::State& state) {
  const auto& k = panda();
  hri::robot::VertexSet v;
  hri::robot::VertexJacobians j;
  int i = 0;
  for (auto _ : state) {
    k.computeVerticesAndJacobians(pose(i++), v, j);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(j);
  }
  state.counters["vertices"] = v.count;
}
BENCHMARK(BM_VerticesAndJacobians);

void BM_Vertices(benchmark::State& state) {
  const auto& k = panda();
  hri::robot::VertexSet v;
  int i = 0;
  for (auto _ : state) {
    k.computeVertices(pose(i++), v);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_Vertices);

void BM_EndEffectorJacobian(benchmark::State& state) {
  const auto& k = panda();
  hri::robot::PositionJacobian jac;
  int i = 0;
  for (auto _ : state) {
    k.endEffectorJacobian(pose(i++), jac);
    benchmark::DoNotOptimize(jac);
  }
}
BENCHMARK(BM_EndEffectorJacobian);

// Capsules at q + clearance to a hand 0.15-0.3 m away from the gripper.
void clearance(benchmark::State& state, const hri::robot::HandShape& hand) {
  const auto& k = panda();
  hri::robot::CapsuleSet caps;
  int i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    k.computeCapsules(pose(i++), caps);
    sum += hri::robot::robotClearance(caps, hand).distance;
  }
  benchmark::DoNotOptimize(sum);
  state.counters["capsules"] = caps.count;
}

void BM_ClearanceSphere(benchmark::State& state) {
  clearance(state, hri::robot::HandShape::sphere(Eigen::Vector3d(0.5, 0.1, 0.35), 0.05));
}
BENCHMARK(BM_ClearanceSphere);

void BM_ClearanceHull8(benchmark::State& state) {
  hri::robot::HandShape hand;
  hand.radius = 0.01;
  for (int c = 0; c < 8; ++c) {
    hand.addPoint(Eigen::Vector3d(0.5 + ((c & 1) ? 0.04 : -0.04), 0.1 + ((c & 2) ? 0.05 : -0.05),
                                  0.35 + ((c & 4) ? 0.02 : -0.02)));
  }
  clearance(state, hand);
}
BENCHMARK(BM_ClearanceHull8);

// The hand's centre on the finger capsule's axis (hand frame z = 0.09, the TCP is at 0.1034): that
// capsule pair goes through libccd's EPA.
void BM_ClearancePenetrating(benchmark::State& state) {
  const hri::robot::Frame tcp = panda().endEffectorFrame(hri::robot::panda::readyPose());
  const Eigen::Vector3d on_axis = tcp.apply(Eigen::Vector3d(0.0, 0.0, 0.09 - 0.1034));
  clearance(state, hri::robot::HandShape::sphere(on_axis, 0.05));
}
BENCHMARK(BM_ClearancePenetrating);

}  // namespace

BENCHMARK_MAIN();
