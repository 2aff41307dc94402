// Executor step: interpolate + law + limits + encode the drive frames (RPDO1 x 7 + SYNC), and the
// cost of taking in one plan (36 frames: reassembly, CRCs, decode, validation).
#include <benchmark/benchmark.h>

#include "firmware/core/executor_node.hpp"
#include "firmware/core/test_plans.hpp"

namespace hri::firmware {
namespace {

JointVector home() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  return q;
}

void BM_ExecutorStep(benchmark::State& state) {
  JointVelocityExecutor exec;
  exec.init(ExecutorConfig{});
  DriveManager drives;
  drives.init(DriveManagerConfig{}, 0);
  const JointPlan p = test::restEndingPlan(1, 0, home(), 1.0, 20, 1000000);  // 20 s long
  exec.submitPlan(p, 0, home(), JointVector::Zero());
  ArmTxQueue tx;
  ExecutorInput in{0, home(), JointVector::Zero()};
  ExecutorOutput out;
  for (auto _ : state) {
    in.now_us += 1000;
    exec.process(in, out);
    tx.clear();
    drives.process(in.now_us, out.qd_command, out.quick_stop, tx);
    benchmark::DoNotOptimize(tx);
    if (in.now_us > 19000000) in.now_us = 0;  // stay inside the plan
  }
}
BENCHMARK(BM_ExecutorStep);

void BM_ExecutorLawOnly(benchmark::State& state) {
  JointVelocityExecutor exec;
  exec.init(ExecutorConfig{});
  const JointPlan p = test::restEndingPlan(1, 0, home(), 1.0, 20, 1000000);
  exec.submitPlan(p, 0, home(), JointVector::Zero());
  ExecutorInput in{0, home(), JointVector::Zero()};
  ExecutorOutput out;
  for (auto _ : state) {
    in.now_us += 1000;
    exec.process(in, out);
    benchmark::DoNotOptimize(out);
    if (in.now_us > 19000000) in.now_us = 0;
  }
}
BENCHMARK(BM_ExecutorLawOnly);

void BM_PlanIntake(benchmark::State& state) {
  protocol::PlanFrames frames;
  JointPlan p = test::restEndingPlan(1, 1000000, home(), 1.0);
  std::uint32_t id = 1;
  for (auto _ : state) {
    state.PauseTiming();
    p.id = id++;
    protocol::encodePlan(p, protocol::FrameFormat::kClassic, static_cast<std::uint8_t>(id * 36),
                         frames);
    JointVelocityExecutor exec;
    exec.init(ExecutorConfig{});
    protocol::PlanReassembler r;
    state.ResumeTiming();
    for (std::size_t i = 0; i < frames.count; ++i) {
      if (r.accept(frames.frames[i]) == protocol::PlanReassembler::Result::kComplete) {
        benchmark::DoNotOptimize(exec.submitPlan(r.plan(), 1000000, home(), JointVector::Zero()));
      }
    }
  }
}
BENCHMARK(BM_PlanIntake);

}  // namespace
}  // namespace hri::firmware

BENCHMARK_MAIN();
