#include "perception/hand_localizer.hpp"

#include <gtest/gtest.h>

#include "perception/aruco_hand_detector.hpp"
#include "perception/deprojection.hpp"
#include "perception/error_statistics.hpp"
#include "perception/glove_hand_detector.hpp"
#include "perception/synthetic_perception.hpp"
#include "test_scenes.hpp"

namespace hri::perception {
namespace {

struct Outcome {
  ErrorStatistics errors;
  int missed = 0;         // hand visible with depth, but not detected
  int false_reports = 0;  // hand absent (or no depth), but detected
  std::string missed_frames;
};

Outcome runSequence(const SyntheticSceneConfig& scene, std::unique_ptr<HandDetector> detector,
                    const std::vector<HandTrajectorySample>& trajectory) {
  std::vector<HandMeasurement> m;
  const Status s = perceiveSyntheticSequence(scene, trajectory, std::move(detector), m);
  EXPECT_TRUE(s.ok()) << s.message();
  Outcome o;
  std::vector<double> errors;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const bool present = trajectory[i].visible && !trajectory[i].depth_dropout;
    EXPECT_DOUBLE_EQ(m[i].t, trajectory[i].t);
    if (present && !m[i].detected) {
      ++o.missed;
      o.missed_frames += std::to_string(i) + " ";
    }
    if (!present && m[i].detected) ++o.false_reports;
    if (!m[i].detected) {
      EXPECT_TRUE(m[i].position.array().isNaN().all()) << "frame " << i;
    }
    if (present && m[i].detected) errors.push_back((m[i].position - trajectory[i].position).norm());
  }
  o.errors = errorStatistics(errors);
  return o;
}

// Marker path on full-size L515-like frames across 0.5-1.5 m (8 frames to stay fast, also under
// ASan; the 300-frame figures are in docs/results.md).
TEST(HandLocalizer, MarkerPathMeetsTheAccuracyTarget) {
  const SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kMarker, 640, 480);
  DefaultTrajectoryOptions o;
  o.frames = 8;  // depths 0.5, 0.69, 1.11, 1.45, 1.45, 1.11, 0.69, 0.5 m
  o.dropout_every = 0;
  o.depth_dropout_every = 0;
  const Outcome r = runSequence(scene, std::make_unique<ArucoHandDetector>(),
                                defaultHandTrajectory(scene.calibration.camera_to_base, o));
  EXPECT_EQ(r.missed, 0);
  EXPECT_EQ(r.errors.count, 8);
  EXPECT_LE(r.errors.median, 0.005);
  EXPECT_LE(r.errors.p95, 0.015);
}

TEST(HandLocalizer, GlovePathIsAccurateToo) {
  const SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kGlove, 320, 240);
  DefaultTrajectoryOptions o;
  o.frames = 10;
  o.dropout_every = 0;
  o.depth_dropout_every = 0;
  const Outcome r = runSequence(scene, std::make_unique<GloveHandDetector>(),
                                defaultHandTrajectory(scene.calibration.camera_to_base, o));
  EXPECT_EQ(r.missed, 0);
  EXPECT_LE(r.errors.median, 0.008);
  EXPECT_LE(r.errors.p95, 0.020);
}

// Both kinds of dropout give "no detection" in the very frame they happen, and the hand is back
// in the first frame after.
TEST(HandLocalizer, DropoutsAreReportedInTheSameFrame) {
  for (const HandAppearance appearance : {HandAppearance::kMarker, HandAppearance::kGlove}) {
    const SyntheticSceneConfig scene = test::sceneConfig(appearance, 320, 240);
    DefaultTrajectoryOptions o;
    o.frames = 16;
    o.far_m = 1.0;  // 320x240 frames: keep the marker large enough
    o.dropout_every = 4;
    o.dropout_length = 1;
    o.depth_dropout_every = 6;
    o.depth_dropout_length = 1;
    const auto trajectory = defaultHandTrajectory(scene.calibration.camera_to_base, o);
    int absent = 0;
    for (const auto& s : trajectory) absent += (!s.visible || s.depth_dropout) ? 1 : 0;
    ASSERT_GE(absent, 4);
    std::unique_ptr<HandDetector> d;
    if (appearance == HandAppearance::kMarker) {
      d = std::make_unique<ArucoHandDetector>();
    } else {
      d = std::make_unique<GloveHandDetector>();
    }
    const Outcome r = runSequence(scene, std::move(d), trajectory);
    EXPECT_EQ(r.false_reports, 0);
    EXPECT_EQ(r.missed, 0) << "appearance " << static_cast<int>(appearance) << " frames "
                           << r.missed_frames;
  }
}

TEST(HandLocalizer, FramesThatDoNotFitTheCalibrationAreErrors) {
  HandLocalizer localizer;
  ASSERT_TRUE(
      localizer.init(defaultSyntheticCalibration(320, 240), std::make_unique<ArucoHandDetector>())
          .ok());
  RgbdFrame frame;
  frame.colour = cv::Mat(240, 320, CV_8UC3, cv::Scalar(0));
  frame.depth = cv::Mat(240, 320, CV_16UC1, cv::Scalar(0));
  HandMeasurement m;
  EXPECT_TRUE(localizer.process(frame, m).ok());
  EXPECT_FALSE(m.detected);
  frame.colour = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0));
  Status s = localizer.process(frame, m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("640x480"), std::string::npos) << s.message();
  frame.colour = cv::Mat(240, 320, CV_8UC3, cv::Scalar(0));
  frame.depth = cv::Mat(240, 320, CV_32FC1, cv::Scalar(0));
  s = localizer.process(frame, m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("depth"), std::string::npos) << s.message();
  EXPECT_FALSE(m.detected);
  frame.depth = cv::Mat(240, 320, CV_16UC1, cv::Scalar(0));
  frame.t = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(localizer.process(frame, m).ok());
  EXPECT_FALSE(HandLocalizer().init(defaultSyntheticCalibration(), nullptr).ok());
}

// A depth camera with its own intrinsics: the localiser registers depth to colour first.
TEST(HandLocalizer, UsesRegisteredDepthWhenIntrinsicsDiffer) {
  SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kMarker, 640, 480);
  scene.calibration.depth = pinholeIntrinsics(320, 240, 290.0, 290.0, 160.0, 120.0);
  scene.calibration.depth_to_colour(0, 3) = -0.025;
  DefaultTrajectoryOptions o;
  o.frames = 4;
  o.far_m = 1.2;
  o.dropout_every = 0;
  o.depth_dropout_every = 0;
  const Outcome r = runSequence(scene, std::make_unique<ArucoHandDetector>(),
                                defaultHandTrajectory(scene.calibration.camera_to_base, o));
  EXPECT_EQ(r.missed, 0);
  EXPECT_LE(r.errors.median, 0.006);
}

TEST(ErrorStatistics, NearestRankPercentiles) {
  std::vector<double> e;
  for (int i = 1; i <= 20; ++i) e.push_back(i);
  const ErrorStatistics s = errorStatistics(e);
  EXPECT_EQ(s.count, 20);
  EXPECT_DOUBLE_EQ(s.median, 10.0);
  EXPECT_DOUBLE_EQ(s.p95, 19.0);
  EXPECT_DOUBLE_EQ(s.max, 20.0);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
}

}  // namespace
}  // namespace hri::perception

namespace hri::perception {
namespace {

// The simulation's entry point with nothing but defaults: 640x480 L515-like camera, marker.
TEST(SyntheticPerception, WorksStepByStepWithTheDefaultScene) {
  SyntheticPerception perception;
  ASSERT_TRUE(perception.init(SyntheticSceneConfig{}, std::make_unique<ArucoHandDetector>()).ok());
  HandTrajectorySample s;
  s.position = Eigen::Vector3d(0.9, 0.1, 0.35);  // over the table, 0.9 m from the camera
  HandMeasurement m;
  ASSERT_TRUE(perception.measure(s, m).ok());
  ASSERT_TRUE(m.detected) << perception.localizer().lastMiss();
  EXPECT_LT((m.position - s.position).norm(), 0.015);
  EXPECT_EQ(perception.lastFrame().colour.size(), cv::Size(640, 480));
  s.t = 1.0 / 30.0;
  s.depth_dropout = true;
  ASSERT_TRUE(perception.measure(s, m).ok());
  EXPECT_FALSE(m.detected);
  EXPECT_EQ(perception.localizer().lastMiss(), "no valid depth on the hand");
}

}  // namespace
}  // namespace hri::perception
