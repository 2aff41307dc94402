#include "perception/depth_association.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "perception/synthetic_scene_renderer.hpp"
#include "test_scenes.hpp"

namespace hri::perception {
namespace {

constexpr double kScale = 1.0 / 5000.0;

std::uint16_t units(double z) {
  return static_cast<std::uint16_t>(std::lround(z / kScale));
}

TEST(RobustDepth, MedianIgnoresHolesAndBackground) {
  cv::Mat depth(40, 40, CV_16UC1, cv::Scalar(units(2.0)));  // background at 2 m
  cv::rectangle(depth, cv::Rect(10, 10, 20, 20), cv::Scalar(units(0.8)), cv::FILLED);
  // Holes in the hand region and a few spikes.
  for (int i = 0; i < 60; ++i) depth.at<std::uint16_t>(10 + i % 20, 10 + (i * 7) % 20) = 0;
  depth.at<std::uint16_t>(15, 15) = units(0.5);
  DepthAssociationConfig config;
  std::vector<float> scratch;
  // Region larger than the hand: 400 hand pixels, 225 background in a 25x25 box.
  const auto z = robustDepth(depth, kScale, cv::Rect(8, 8, 25, 25), cv::Mat(), config, scratch);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(z->z_m, 0.8, 1e-3);
  EXPECT_LT(z->valid, 400);  // background, holes and the spike left out
  EXPECT_EQ(z->examined, 625);
}

TEST(RobustDepth, MaskSelectsPixels) {
  cv::Mat depth(20, 20, CV_16UC1, cv::Scalar(units(1.0)));
  depth(cv::Rect(0, 0, 20, 10)).setTo(units(1.5));
  cv::Mat mask = cv::Mat::zeros(20, 20, CV_8UC1);
  mask(cv::Rect(0, 0, 20, 8)).setTo(255);
  DepthAssociationConfig config;
  std::vector<float> scratch;
  const auto z = robustDepth(depth, kScale, cv::Rect(0, 0, 20, 20), mask, config, scratch);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(z->z_m, 1.5, 1e-3);
}

TEST(RobustDepth, TooFewValidDepthsMeansNoDepth) {
  cv::Mat depth = cv::Mat::zeros(20, 20, CV_16UC1);
  for (int i = 0; i < 10; ++i) depth.at<std::uint16_t>(i, i) = units(1.0);  // 10 of 400 valid
  DepthAssociationConfig config;                                            // needs 20 % valid
  std::vector<float> scratch;
  EXPECT_FALSE(robustDepth(depth, kScale, cv::Rect(0, 0, 20, 20), cv::Mat(), config, scratch));
  // Out-of-range depths are not valid either.
  depth.setTo(units(9.0));
  EXPECT_FALSE(robustDepth(depth, kScale, cv::Rect(0, 0, 20, 20), cv::Mat(), config, scratch));
  // Region outside the image, wrong depth type.
  depth.setTo(units(1.0));
  EXPECT_FALSE(robustDepth(depth, kScale, cv::Rect(30, 30, 5, 5), cv::Mat(), config, scratch));
  cv::Mat float_depth(20, 20, CV_32FC1, cv::Scalar(1.0));
  EXPECT_FALSE(robustDepth(float_depth, kScale, cv::Rect(0, 0, 5, 5), cv::Mat(), config, scratch));
}

// A depth camera with other intrinsics and a 3 cm baseline: registering its image into the colour
// camera must reproduce the depth that the colour camera itself would see.
TEST(DepthRegistration, MatchesDepthRenderedInTheColourCamera) {
  SyntheticSceneConfig direct = test::sceneConfig(HandAppearance::kGlove, 160, 120, false);
  SyntheticSceneConfig offset = direct;
  offset.calibration.depth = pinholeIntrinsics(128, 96, 120.0, 121.0, 63.0, 48.5);
  offset.calibration.depth->distortion = (cv::Mat_<double>(1, 5) << -0.05, 0.01, 0.0, 0.0, 0.0);
  offset.calibration.depth_to_colour(0, 3) = -0.03;
  HandTrajectorySample hand;
  hand.position =
      (direct.calibration.camera_to_base * Eigen::Vector4d(0.05, 0.0, 0.8, 1.0)).head<3>();
  SyntheticSceneRenderer a;
  SyntheticSceneRenderer b;
  ASSERT_TRUE(a.init(direct).ok());
  ASSERT_TRUE(b.init(offset).ok());
  RgbdFrame fa;
  RgbdFrame fb;
  ASSERT_TRUE(a.render(hand, 0, fa).ok());
  ASSERT_TRUE(b.render(hand, 0, fb).ok());
  ASSERT_EQ(fb.depth.size(), cv::Size(128, 96));
  cv::Mat registered;
  registerDepthToColour(fb.depth, *offset.calibration.depth, offset.calibration.depth_to_colour,
                        offset.calibration.colour, kScale, registered);
  ASSERT_EQ(registered.size(), fa.depth.size());
  int compared = 0;
  int close = 0;
  for (int v = 0; v < registered.rows; ++v) {
    for (int u = 0; u < registered.cols; ++u) {
      const int r = registered.at<std::uint16_t>(v, u);
      const int d = fa.depth.at<std::uint16_t>(v, u);
      if (r == 0 || d == 0) continue;
      ++compared;
      // Nearest-neighbour resampling of the coarser depth image on the grazing table changes
      // depth by up to ~2 % between neighbouring depth pixels.
      if (std::abs(r - d) * kScale < std::max(0.01, 0.02 * d * kScale)) ++close;
    }
  }
  EXPECT_GT(compared, 0.8 * registered.total());
  EXPECT_GT(close, 0.97 * compared);  // silhouette edges differ, surfaces agree
  // Depth on the hand itself (the glove sphere's centre pixel).
  const cv::Point c(89, 60);  // projection of (0.05, 0, 0.8) with f = 150
  EXPECT_NEAR(registered.at<std::uint16_t>(c) * kScale, fa.depth.at<std::uint16_t>(c) * kScale,
              0.004);
}

}  // namespace
}  // namespace hri::perception
