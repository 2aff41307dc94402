#include "perception/dnn_heatmap_detector.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "perception/deprojection.hpp"
#include "perception/synthetic_perception.hpp"
#include "test_scenes.hpp"
#include "tiny_onnx_model.hpp"

namespace hri::perception {
namespace {

// Heatmaps with Gaussian peaks at known sub-cell positions.
cv::Mat heatmapBlob(int channels, int h, int w, const std::vector<cv::Point2d>& peaks,
                    const std::vector<double>& heights) {
  const int sizes[] = {1, channels, h, w};
  cv::Mat blob(4, sizes, CV_32F, cv::Scalar(0));
  for (int c = 0; c < channels; ++c) {
    cv::Mat map(h, w, CV_32F, blob.ptr<float>(0, c));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double dx = x - peaks[static_cast<std::size_t>(c)].x;
        const double dy = y - peaks[static_cast<std::size_t>(c)].y;
        map.at<float>(y, x) = static_cast<float>(heights[static_cast<std::size_t>(c)] *
                                                 std::exp(-(dx * dx + dy * dy) / (2 * 1.5 * 1.5)));
      }
    }
  }
  return blob;
}

TEST(HeatmapDecoding, SubCellPeaksMapToImagePixels) {
  // 46x46 heatmaps for a 368x368 image (OpenPose-hand's 8x stride).
  const cv::Mat blob =
      heatmapBlob(3, 46, 46, {{10.3, 20.6}, {30.0, 5.0}, {40.0, 40.0}}, {0.9, 0.6, 0.05});
  const std::vector<HeatmapKeypoint> k = decodeHeatmaps(blob, cv::Size(368, 368), 0.1);
  ASSERT_EQ(k.size(), 3u);
  ASSERT_TRUE(k[0].found);
  ASSERT_TRUE(k[1].found);
  EXPECT_FALSE(k[2].found);  // below the threshold
  // Cell centre (x + 0.5) * 8 - 0.5; the parabola fit on a Gaussian is within 0.1 cell.
  EXPECT_NEAR(k[0].pixel.x, (10.3 + 0.5) * 8 - 0.5, 0.8);
  EXPECT_NEAR(k[0].pixel.y, (20.6 + 0.5) * 8 - 0.5, 0.8);
  EXPECT_NEAR(k[1].pixel.x, 30.5 * 8 - 0.5, 1e-9);
  EXPECT_NEAR(k[0].score, 0.9, 0.05);
  // Skipped channel (e.g. background).
  const std::vector<HeatmapKeypoint> skipped = decodeHeatmaps(blob, cv::Size(368, 368), 0.1, {0});
  EXPECT_FALSE(skipped[0].found);
  EXPECT_TRUE(skipped[1].found);
  // Not a 4-D float blob: nothing.
  EXPECT_TRUE(decodeHeatmaps(cv::Mat(4, 4, CV_32F), cv::Size(8, 8), 0.1).empty());
}

class TinyOnnxModel : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = test::freshFolder("dnn") + "/tiny_heatmaps.onnx";
    ASSERT_TRUE(test::writeTinyHeatmapOnnx(path_, 240, 320));
  }
  std::string path_;
};

TEST_F(TinyOnnxModel, LoadsAndLocatesGreenAndRedBlobs) {
  DnnHeatmapDetector detector;
  DnnHeatmapDetectorConfig config;
  config.model_path = path_;
  config.peak_threshold = 0.2;
  const Status s = detector.init(config);
  ASSERT_TRUE(s.ok()) << s.message();
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(140, 95, 60));
  const cv::Point2d green(101.0, 57.0);
  const cv::Point2d red(230.0, 180.0);
  // Blobs brightest at their centres, so each heatmap has a single peak.
  for (int r = 8; r >= 1; --r) {
    const double level = 120.0 + 16.0 * (8 - r);
    cv::circle(img, green, r, cv::Scalar(20, level, 20), cv::FILLED);
    cv::circle(img, red, r, cv::Scalar(20, 20, level), cv::FILLED);
  }
  const HandDetection2D d = detector.detect(img, 0.0);
  ASSERT_TRUE(d.detected);
  ASSERT_EQ(detector.keypoints().size(), 2u);
  ASSERT_TRUE(detector.keypoints()[0].found);
  ASSERT_TRUE(detector.keypoints()[1].found);
  EXPECT_LT(cv::norm(detector.keypoints()[0].pixel - green), 1.5);
  EXPECT_LT(cv::norm(detector.keypoints()[1].pixel - red), 1.5);
  // The hand is the score-weighted mean of the keypoints (equal scores here).
  EXPECT_LT(cv::norm(d.pixel - 0.5 * (green + red)), 2.0);

  // Nothing green or red: no keypoints, no detection.
  const cv::Mat plain(240, 320, CV_8UC3, cv::Scalar(140, 95, 60));
  EXPECT_FALSE(detector.detect(plain, 0.0).detected);
}

TEST_F(TinyOnnxModel, BrokenModelFileIsAClearError) {
  const std::string broken = test::freshFolder("dnn_broken") + "/broken.onnx";
  std::ofstream(broken) << "definitely not protobuf";
  DnnHeatmapDetector detector;
  DnnHeatmapDetectorConfig config;
  config.model_path = broken;
  const Status s = detector.init(config);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("broken.onnx"), std::string::npos) << s.message();
  EXPECT_FALSE(detector.detect(cv::Mat(240, 320, CV_8UC3), 0.0).detected);
}

// The whole dnn path on rendered glove frames: the green channel's peak lies on the glove.
TEST_F(TinyOnnxModel, LocalisesTheRenderedGlove) {
  const SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kGlove, 320, 240);
  auto dnn = std::make_unique<DnnHeatmapDetector>();
  DnnHeatmapDetectorConfig config;
  config.model_path = path_;
  config.peak_threshold = 0.3;
  config.depth_window_px = 3;
  config.surface_to_centre_m = scene.glove_radius_m;
  ASSERT_TRUE(dnn->init(config).ok());
  SyntheticPerception perception;
  ASSERT_TRUE(perception.init(scene, std::move(dnn)).ok());
  for (const double z : {0.6, 1.2}) {
    HandTrajectorySample s;
    s.t = z;
    s.position = transformPoint(scene.calibration.camera_to_base, Eigen::Vector3d(0.05, 0.02, z));
    HandMeasurement m;
    ASSERT_TRUE(perception.measure(s, m).ok());
    ASSERT_TRUE(m.detected) << perception.localizer().lastMiss();
    // The peak is the glove's brightest point, not its centre: within the glove radius.
    EXPECT_LT((m.position - s.position).norm(), scene.glove_radius_m) << "at " << z << " m";
    s.visible = false;
    ASSERT_TRUE(perception.measure(s, m).ok());
    EXPECT_FALSE(m.detected);
  }
}

}  // namespace
}  // namespace hri::perception

namespace hri::perception {
namespace {

// The Caffe path (as for OpenPose-hand): a weight-free prototxt whose max-pooling output serves as
// three heatmaps (one per colour channel).
TEST(DnnHeatmapDetector, LoadsACaffePrototxt) {
  const std::string path = test::freshFolder("dnn_caffe") + "/tiny_pool.prototxt";
  std::ofstream(path) << R"(name: "tiny_pool"
input: "data"
input_shape { dim: 1 dim: 3 dim: 240 dim: 320 }
layer {
  name: "pool" type: "Pooling" bottom: "data" top: "heatmaps"
  pooling_param { pool: MAX kernel_size: 4 stride: 4 }
}
)";
  DnnHeatmapDetector detector;
  DnnHeatmapDetectorConfig config;
  config.model_path = path;
  config.peak_threshold = 0.5;
  config.min_keypoints = 3;
  const Status s = detector.init(config);
  ASSERT_TRUE(s.ok()) << s.message();
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(40, 40, 40));
  const cv::Point2d spot(201.0, 77.0);
  for (int r = 10; r >= 1; --r) {
    cv::circle(img, spot, r, cv::Scalar::all(100 + 15 * (10 - r)), cv::FILLED);
  }
  const HandDetection2D d = detector.detect(img, 0.0);
  ASSERT_TRUE(d.detected);
  ASSERT_EQ(detector.keypoints().size(), 3u);
  EXPECT_LT(cv::norm(d.pixel - spot), 2.5);
  // A .caffemodel without its .prototxt is refused with a message.
  const std::string weights = test::freshFolder("dnn_caffe_weights") + "/net.caffemodel";
  std::ofstream(weights) << "x";
  config.model_path = weights;
  config.config_path = weights + ".prototxt";
  const Status missing = detector.init(config);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("prototxt"), std::string::npos) << missing.message();
}

}  // namespace
}  // namespace hri::perception
