// Per-frame cost of the perception pipeline on 640x480 L515-like rendered frames (frames are
// rendered once, outside the timed loop). Run by hand for figures:
//   build/release/bin/hri_perception_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "perception/aruco_hand_detector.hpp"
#include "perception/glove_hand_detector.hpp"
#include "perception/hand_localizer.hpp"
#include "perception/synthetic_scene_renderer.hpp"

namespace hri::perception {
namespace {

std::vector<RgbdFrame> renderFrames(HandAppearance appearance, int count) {
  SyntheticSceneConfig scene;
  scene.calibration = defaultSyntheticCalibration(640, 480);
  scene.appearance = appearance;
  SyntheticSceneRenderer renderer;
  renderer.init(scene);
  DefaultTrajectoryOptions o;
  o.frames = count;
  o.dropout_every = 0;
  o.depth_dropout_every = 0;
  std::vector<RgbdFrame> frames(static_cast<std::size_t>(count));
  const auto trajectory = defaultHandTrajectory(scene.calibration.camera_to_base, o);
  for (int i = 0; i < count; ++i) {
    renderer.render(trajectory[static_cast<std::size_t>(i)], static_cast<std::uint64_t>(i),
                    frames[static_cast<std::size_t>(i)]);
  }
  return frames;
}

void runLocalizer(benchmark::State& state, HandAppearance appearance,
                  std::unique_ptr<HandDetector> detector) {
  const std::vector<RgbdFrame> frames = renderFrames(appearance, 30);
  HandLocalizer localizer;
  localizer.init(defaultSyntheticCalibration(640, 480), std::move(detector));
  std::size_t i = 0;
  int detected = 0;
  for (auto _ : state) {
    HandMeasurement m;
    localizer.process(frames[i], m);
    detected += m.detected ? 1 : 0;
    benchmark::DoNotOptimize(m);
    i = (i + 1) % frames.size();
  }
  state.counters["detected"] = benchmark::Counter(detected, benchmark::Counter::kAvgIterations);
}

// Marker path with the default ROI tracking (the way it runs on a sequence).
void BM_MarkerPath640x480(benchmark::State& state) {
  runLocalizer(state, HandAppearance::kMarker, std::make_unique<ArucoHandDetector>());
}
BENCHMARK(BM_MarkerPath640x480)->Unit(benchmark::kMillisecond);

// Marker path searching the whole frame every time (worst case: first frame, re-acquisition).
void BM_MarkerPathFullFrame640x480(benchmark::State& state) {
  ArucoHandDetectorConfig c;
  c.track_roi = false;
  runLocalizer(state, HandAppearance::kMarker, std::make_unique<ArucoHandDetector>(c));
}
BENCHMARK(BM_MarkerPathFullFrame640x480)->Unit(benchmark::kMillisecond);

void BM_GlovePath640x480(benchmark::State& state) {
  runLocalizer(state, HandAppearance::kGlove, std::make_unique<GloveHandDetector>());
}
BENCHMARK(BM_GlovePath640x480)->Unit(benchmark::kMillisecond);

void BM_RenderFrame640x480(benchmark::State& state) {
  SyntheticSceneConfig scene;
  scene.calibration = defaultSyntheticCalibration(640, 480);
  SyntheticSceneRenderer renderer;
  renderer.init(scene);
  HandTrajectorySample s;
  s.position = Eigen::Vector3d(1.0, 0.0, 0.4);
  RgbdFrame frame;
  std::uint64_t i = 0;
  for (auto _ : state) {
    renderer.render(s, i++, frame);
    benchmark::DoNotOptimize(frame.depth.data);
  }
}
BENCHMARK(BM_RenderFrame640x480)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hri::perception
// One core: OpenCV's own worker threads off, so CPU time is all the work.
int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
