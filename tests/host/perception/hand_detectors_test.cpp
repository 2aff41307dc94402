#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "perception/aruco_hand_detector.hpp"
#include "perception/deprojection.hpp"
#include "perception/glove_hand_detector.hpp"
#include "perception/hand_detector_factory.hpp"
#include "perception/synthetic_scene_renderer.hpp"
#include "test_scenes.hpp"

namespace hri::perception {
namespace {

HandTrajectorySample handAt(const CameraCalibration& c, const Eigen::Vector3d& in_camera,
                            double t = 0.0) {
  HandTrajectorySample s;
  s.t = t;
  s.position = transformPoint(c.camera_to_base, in_camera);
  return s;
}

TEST(ArucoHandDetector, FindsTheMarkerCentreOnRenderedFrames) {
  const SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kMarker, 640, 480);
  SyntheticSceneRenderer renderer;
  ASSERT_TRUE(renderer.init(scene).ok());
  ArucoHandDetector detector;
  int i = 0;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, 0.05, 0.5), Eigen::Vector3d(-0.2, 0.1, 1.0),
                                   Eigen::Vector3d(0.25, -0.1, 1.5)}) {
    RgbdFrame frame;
    ASSERT_TRUE(renderer.render(handAt(scene.calibration, p, 0.3 * i), i, frame).ok());
    const HandDetection2D d = detector.detect(frame.colour, 0.3 * i);
    ASSERT_TRUE(d.detected) << "marker at " << p.transpose();
    const cv::Point2d truth = projectPoint(scene.calibration.colour, p);
    EXPECT_LT(cv::norm(d.pixel - truth), 0.5) << "at depth " << p.z();
    EXPECT_TRUE(d.region.contains(truth));
    EXPECT_EQ(d.mask.size(), d.region.size());
    ++i;
  }
}

TEST(ArucoHandDetector, OnlyTheConfiguredIdCounts) {
  SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kMarker, 320, 240);
  scene.marker_id = 3;
  SyntheticSceneRenderer renderer;
  ASSERT_TRUE(renderer.init(scene).ok());
  RgbdFrame frame;
  ASSERT_TRUE(renderer.render(handAt(scene.calibration, {0.0, 0.0, 0.6}), 0, frame).ok());
  ArucoHandDetectorConfig wrong;
  wrong.marker_id = 7;
  EXPECT_FALSE(ArucoHandDetector(wrong).detect(frame.colour, 0).detected);
  ArucoHandDetectorConfig right;
  right.marker_id = 3;
  EXPECT_TRUE(ArucoHandDetector(right).detect(frame.colour, 0).detected);
}

TEST(ArucoHandDetector, NoMarkerNoDetectionEvenAfterTracking) {
  const SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kMarker, 320, 240);
  SyntheticSceneRenderer renderer;
  ASSERT_TRUE(renderer.init(scene).ok());
  ArucoHandDetector detector;
  HandTrajectorySample s = handAt(scene.calibration, {0.0, 0.0, 0.6});
  RgbdFrame frame;
  ASSERT_TRUE(renderer.render(s, 0, frame).ok());
  ASSERT_TRUE(detector.detect(frame.colour, 0.0).detected);
  s.visible = false;
  ASSERT_TRUE(renderer.render(s, 1, frame).ok());
  EXPECT_FALSE(detector.detect(frame.colour, 0.033).detected);
  // Wrong image types are a miss, not a crash.
  EXPECT_FALSE(detector.detect(cv::Mat(), 0.0).detected);
  EXPECT_FALSE(detector.detect(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), 0.0).detected);
}

cv::Mat gloveImage(std::initializer_list<std::pair<cv::Point, int>> blobs) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(140, 95, 60));
  for (const auto& [centre, radius] : blobs) {
    cv::circle(img, centre, radius, cv::Scalar(40, 175, 45), cv::FILLED);
  }
  return img;
}

TEST(GloveHandDetector, TakesTheLargestBlob) {
  GloveHandDetector detector;
  const HandDetection2D d =
      detector.detect(gloveImage({{{60, 60}, 8}, {{200, 150}, 15}, {{280, 40}, 5}}), 0.0);
  ASSERT_TRUE(d.detected);
  EXPECT_NEAR(d.pixel.x, 200.0, 0.5);
  EXPECT_NEAR(d.pixel.y, 150.0, 0.5);
  EXPECT_GT(d.surface_to_centre_m, 0.0);
  EXPECT_LT(d.surface_to_centre_m, GloveHandDetectorConfig{}.glove_radius_m);
  // The depth mask is the inner disk of the blob: all inside the glove.
  EXPECT_LE(d.region.width, 2 * 15);
}

TEST(GloveHandDetector, TemporalGateRejectsAJumpToAnotherBlob) {
  GloveHandDetector detector;  // gate 60 px + 600 px/s, 0.5 s
  ASSERT_TRUE(detector.detect(gloveImage({{{60, 60}, 12}}), 0.0).detected);
  // A bigger blob far away and the glove moved a little: the gate keeps the glove.
  HandDetection2D d = detector.detect(gloveImage({{{70, 65}, 12}, {{250, 180}, 25}}), 0.033);
  ASSERT_TRUE(d.detected);
  EXPECT_NEAR(d.pixel.x, 70.0, 0.5);
  // Only the far blob: no detection while the gate holds ...
  d = detector.detect(gloveImage({{{250, 180}, 25}}), 0.066);
  EXPECT_FALSE(d.detected);
  // ... and after the gate timeout the detector re-acquires anywhere.
  d = detector.detect(gloveImage({{{250, 180}, 25}}), 0.7);
  ASSERT_TRUE(d.detected);
  EXPECT_NEAR(d.pixel.x, 250.0, 0.5);
  // Tiny specks are not a hand.
  detector.reset();
  EXPECT_FALSE(detector.detect(gloveImage({{{100, 100}, 2}}), 1.0).detected);
}

TEST(HandDetectorFactory, KnowsItsDetectorsAndRejectsOthers) {
  std::unique_ptr<HandDetector> d;
  ASSERT_TRUE(makeHandDetector("aruco", "", d).ok());
  EXPECT_EQ(d->name(), "aruco");
  ASSERT_TRUE(makeHandDetector("glove", "", d).ok());
  EXPECT_EQ(d->name(), "glove");
  Status s = makeHandDetector("yolo", "", d);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("yolo"), std::string::npos);
  s = makeHandDetector("dnn", "", d);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("model"), std::string::npos);
  s = makeHandDetector("dnn", "/nonexistent/model.onnx", d);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/model.onnx"), std::string::npos);
}

}  // namespace
}  // namespace hri::perception
