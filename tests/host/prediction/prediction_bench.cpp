// One predict() of each predictor after a realistic history (15 Hz wrist samples; the *240Hz
// variants feed 240 Hz tracking, i.e. full 60 Hz-averaged rings), and one observe()+predict()
// cycle of the Kalman filters, whose work is in observe().
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "prediction/baseline_predictors.hpp"
#include "prediction/lstm_predictor.hpp"
#include "prediction/predictor_factory.hpp"

namespace {
using namespace hri::prediction;

void feed(HandPredictor& p) {
  for (int i = 0; i <= 45; ++i) {
    const double t = i / 15.0;
    p.observe(t, Eigen::Vector3d(0.2 + 0.1 * std::sin(2 * t), 0.05 * std::cos(t), 0.8), true);
  }
}

void feed240(HandPredictor& p) {
  for (int i = 0; i <= 480; ++i) {
    const double t = i / 240.0;
    p.observe(t, Eigen::Vector3d(0.2 + 0.1 * std::sin(2 * t), 0.05 * std::cos(t), 0.8), true);
  }
}

void run(benchmark::State& state, HandPredictor& p, bool fast = false) {
  if (fast) {
    feed240(p);
  } else {
    feed(p);
  }
  Eigen::Vector3d out[10];
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.predict(0.1, 10, out));
    benchmark::DoNotOptimize(out[9]);
  }
}

void BM_LstmPredict(benchmark::State& state) {
  lstm::ModelFile m;
  const auto r =
      lstm::loadModelFile(std::string(HRI_SOURCE_DIR) + "/" + kShippedWeightsRelativePath, &m);
  if (!r.ok) {
    state.SkipWithError(r.error.c_str());
    return;
  }
  LstmPredictor p(m);
  run(state, p);
}
// The closed loop's default: the LSTM covered by constant velocity (both predict every cycle).
void BM_LstmCoveredByCvPredict(benchmark::State& state) {
  lstm::ModelFile m;
  const auto r =
      lstm::loadModelFile(std::string(HRI_SOURCE_DIR) + "/" + kShippedWeightsRelativePath, &m);
  std::string error;
  auto p = r.ok ? makePredictor("lstm+cv", &m, &error) : nullptr;
  if (!p) {
    state.SkipWithError(r.ok ? error.c_str() : r.error.c_str());
    return;
  }
  run(state, *p);
}
void BM_ConstantVelocityPredict(benchmark::State& state) {
  ConstantVelocityPredictor p;
  run(state, p);
}
void BM_KalmanPredict(benchmark::State& state) {
  ConstantAccelerationKalmanPredictor p;
  run(state, p);
}
std::unique_ptr<HandPredictor> named(benchmark::State& state, const char* name) {
  static lstm::ModelFile m;
  static const auto r =
      lstm::loadModelFile(std::string(HRI_SOURCE_DIR) + "/" + kShippedWeightsRelativePath, &m);
  std::string error;
  auto p = r.ok ? makePredictor(name, &m, &error) : nullptr;
  if (!p) state.SkipWithError(r.ok ? error.c_str() : r.error.c_str());
  return p;
}
void BM_ImmPredict(benchmark::State& state) {
  if (auto p = named(state, "imm")) run(state, *p);
}
void BM_LstmCoveredByImmPredict(benchmark::State& state) {
  if (auto p = named(state, "lstm+imm")) run(state, *p);
}
void BM_LstmPredict240Hz(benchmark::State& state) {
  if (auto p = named(state, "lstm")) run(state, *p, true);
}
void BM_LstmCoveredByCvPredict240Hz(benchmark::State& state) {
  if (auto p = named(state, "lstm+cv")) run(state, *p, true);
}
// One camera frame of the IMM: the update (three filters, mixing) and the forecast.
void BM_ImmObserveAndPredict(benchmark::State& state) {
  auto p = named(state, "imm");
  if (!p) return;
  feed(*p);
  Eigen::Vector3d out[10];
  double t = 3.0;
  for (auto _ : state) {
    t += 1.0 / 90.0;
    p->observe(t, Eigen::Vector3d(0.2 + 0.1 * std::sin(2 * t), 0.05 * std::cos(t), 0.8), true);
    benchmark::DoNotOptimize(p->predict(0.1, 10, out));
    benchmark::DoNotOptimize(out[9]);
  }
}
// The expert selection covered by constant velocity: predict() runs the chosen expert and cv.
void BM_SelectCoveredByCvPredict(benchmark::State& state) {
  if (auto p = named(state, "select^cv")) run(state, *p);
}
// One 0.1 s planner cycle of a predictor at a 30 Hz camera: three observe() (for select, one of
// them stores every expert's forecast for scoring, one scores matured ones) and one predict().
void cycle(benchmark::State& state, const char* name) {
  auto p = named(state, name);
  if (!p) return;
  feed(*p);
  Eigen::Vector3d out[10];
  double t = 3.0;
  for (auto _ : state) {
    for (int i = 0; i < 3; ++i) {
      t += 1.0 / 30.0;
      p->observe(t, Eigen::Vector3d(0.2 + 0.1 * std::sin(2 * t), 0.05 * std::cos(t), 0.8), true);
    }
    benchmark::DoNotOptimize(p->predict(0.1, 10, out));
    benchmark::DoNotOptimize(out[9]);
  }
}
void BM_SelectCoveredByCvCycle30Hz(benchmark::State& state) {
  cycle(state, "select^cv");
}
// The classical selection with a prior margin (issue 15's candidate), covered by cv.
constexpr const char* kPriorSelect = "select:zero/kcv/imm:tau=4:beta=5:prior_margin=0.1^cv";
void BM_PriorSelectCoveredByCvPredict(benchmark::State& state) {
  if (auto p = named(state, kPriorSelect)) run(state, *p);
}
void BM_PriorSelectCoveredByCvCycle30Hz(benchmark::State& state) {
  cycle(state, kPriorSelect);
}
// The stationary/moving gate around the same selection (docs/prediction.md, "gate").
constexpr const char* kGate =
    "gate:zero/[select:zero/kcv/imm:tau=4:beta=5:prior_margin=0.1]:v=0:k=3:hold=1^cv";
void BM_GateCoveredByCvPredict(benchmark::State& state) {
  if (auto p = named(state, kGate)) run(state, *p);
}
void BM_GateCoveredByCvCycle30Hz(benchmark::State& state) {
  cycle(state, kGate);
}
void BM_LstmCoveredByCvCycle30Hz(benchmark::State& state) {
  cycle(state, "lstm+cv");
}
BENCHMARK(BM_LstmPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LstmCoveredByCvPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ConstantVelocityPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KalmanPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImmPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImmObserveAndPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LstmCoveredByImmPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LstmPredict240Hz)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LstmCoveredByCvPredict240Hz)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectCoveredByCvPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectCoveredByCvCycle30Hz)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LstmCoveredByCvCycle30Hz)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PriorSelectCoveredByCvPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PriorSelectCoveredByCvCycle30Hz)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GateCoveredByCvPredict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GateCoveredByCvCycle30Hz)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
