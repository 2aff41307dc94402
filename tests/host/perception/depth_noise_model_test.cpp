#include "perception/depth_noise_model.hpp"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "perception/hand_trajectory.hpp"
#include "perception/synthetic_scene_renderer.hpp"
#include "test_scenes.hpp"

namespace hri::perception {
namespace {

constexpr double kScale = 1.0 / 5000.0;

struct Measured {
  double sigma;
  double hole_fraction;
};

Measured measureFlat(const DepthNoiseModel& model, double z) {
  const cv::Mat truth(240, 320, CV_32FC1, cv::Scalar(z));
  cv::Mat depth;
  applyDepthNoise(model, truth, cv::Mat(), kScale, 42, depth);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const int d = depth.at<std::uint16_t>(r, c);
      if (d == 0) continue;
      const double e = d * kScale - z;
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  return {std::sqrt(sum2 / n - mean * mean), 1.0 - static_cast<double>(n) / depth.total()};
}

TEST(DepthNoiseModel, MatchesTheL515FiguresOnAFlatWall) {
  const DepthNoiseModel m = l515DepthNoise();
  EXPECT_DOUBLE_EQ(m.sigmaAt(0.5), 0.005);
  EXPECT_DOUBLE_EQ(m.sigmaAt(1.5), 0.014);
  for (const double z : {0.5, 1.0, 1.5}) {
    const Measured got = measureFlat(m, z);
    EXPECT_NEAR(got.sigma, m.sigmaAt(z), 0.1 * m.sigmaAt(z)) << "at " << z << " m";
    EXPECT_NEAR(got.hole_fraction, m.hole_probability, 0.005) << "at " << z << " m";
  }
  // Outside the working range: no return at all.
  EXPECT_NEAR(measureFlat(m, 0.2).hole_fraction, 1.0, 1e-12);
}

TEST(DepthNoiseModel, EdgesAndDarkSurfacesLoseDepth) {
  cv::Mat truth(100, 100, CV_32FC1, cv::Scalar(2.0));
  truth(cv::Rect(0, 0, 50, 100)).setTo(1.0);  // a 1 m jump at column 50
  cv::Mat dark = cv::Mat::zeros(100, 100, CV_8UC1);
  dark(cv::Rect(0, 0, 20, 100)).setTo(255);
  cv::Mat depth;
  applyDepthNoise(l515DepthNoise(), truth, dark, kScale, 7, depth);
  const double edge_holes = 1.0 - cv::countNonZero(depth(cv::Rect(49, 0, 2, 100))) / 200.0;
  const double dark_holes = 1.0 - cv::countNonZero(depth(cv::Rect(0, 0, 20, 100))) / 2000.0;
  EXPECT_NEAR(edge_holes, 0.6, 0.1);
  EXPECT_NEAR(dark_holes, 0.1, 0.03);
  // Noiseless: exact quantised geometry, deterministic for a seed.
  applyDepthNoise(noiselessDepth(), truth, dark, kScale, 7, depth);
  EXPECT_EQ(depth.at<std::uint16_t>(10, 10), 5000);
  EXPECT_EQ(depth.at<std::uint16_t>(10, 90), 10000);
  cv::Mat a, b;
  applyDepthNoise(l515DepthNoise(), truth, dark, kScale, 9, a);
  applyDepthNoise(l515DepthNoise(), truth, dark, kScale, 9, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(SyntheticSceneRenderer, NoiselessDepthIsTheTrueGeometry) {
  const SyntheticSceneConfig scene = test::sceneConfig(HandAppearance::kMarker, 320, 240, false);
  SyntheticSceneRenderer renderer;
  ASSERT_TRUE(renderer.init(scene).ok());
  HandTrajectorySample s;
  // Hand 0.8 m straight ahead of the camera: the centre pixel sees the marker plate at 0.8 m.
  s.position = (scene.calibration.camera_to_base * Eigen::Vector4d(0, 0, 0.8, 1)).head<3>();
  RgbdFrame f;
  ASSERT_TRUE(renderer.render(s, 0, f).ok());
  EXPECT_NEAR(f.depth.at<std::uint16_t>(120, 160) * kScale, 0.8, 0.002);
  // Without the hand the same pixel sees the table far behind.
  s.visible = false;
  ASSERT_TRUE(renderer.render(s, 1, f).ok());
  EXPECT_GT(f.depth.at<std::uint16_t>(120, 160) * kScale, 1.2);
  // Bad input.
  s.position.x() = std::nan("");
  EXPECT_FALSE(renderer.render(s, 2, f).ok());
  SyntheticSceneConfig bad = scene;
  bad.marker_id = 99;
  EXPECT_FALSE(SyntheticSceneRenderer().init(bad).ok());
}

TEST(HandTrajectory, DefaultPathSpansTheRangeWithDropouts) {
  const Eigen::Matrix4d camera_to_base = defaultSyntheticCalibration().camera_to_base;
  DefaultTrajectoryOptions o;  // 90 frames, dropouts every 30 (2 frames), no depth every 45
  const auto path = defaultHandTrajectory(camera_to_base, o);
  ASSERT_EQ(path.size(), 90u);
  const Eigen::Matrix4d base_to_camera = camera_to_base.inverse();
  double near = 1e9, far = 0.0;
  int invisible = 0, no_depth = 0;
  for (const auto& s : path) {
    const double z = (base_to_camera * s.position.homogeneous()).z();
    near = std::min(near, z);
    far = std::max(far, z);
    invisible += s.visible ? 0 : 1;
    no_depth += s.depth_dropout ? 1 : 0;
  }
  EXPECT_NEAR(near, 0.5, 1e-9);
  EXPECT_NEAR(far, 1.5, 1e-3);
  EXPECT_EQ(invisible, 6);
  EXPECT_EQ(no_depth, 1);  // frame 44; frame 89 is already out of view
  EXPECT_TRUE(path[0].visible);
  EXPECT_DOUBLE_EQ(path[30].t, 1.0);
}

TEST(HandTrajectory, LoadsCsvAndRejectsBrokenFiles) {
  const std::string dir = test::freshFolder("trajectory");
  std::ofstream(dir + "/ok.csv") << "t,x,y,z,visible,depth_dropout\n0,1,0,0.3\n0.5,1,0.1,0.3,0\n"
                                    "1.0,1,0.2,0.3,1,1\n";
  std::vector<HandTrajectorySample> s;
  ASSERT_TRUE(loadHandTrajectory(dir + "/ok.csv", s).ok());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_TRUE(s[0].visible);
  EXPECT_FALSE(s[1].visible);
  EXPECT_TRUE(s[2].depth_dropout);
  EXPECT_DOUBLE_EQ(s[2].position.y(), 0.2);
  std::ofstream(dir + "/nan.csv") << "t,x,y,z\n0,nan,0,0\n";
  Status st = loadHandTrajectory(dir + "/nan.csv", s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("nan.csv:2"), std::string::npos) << st.message();
  std::ofstream(dir + "/back.csv") << "1,0,0,0\n0.5,0,0,0\n";
  EXPECT_FALSE(loadHandTrajectory(dir + "/back.csv", s).ok());
  std::ofstream(dir + "/short.csv") << "1,0,0\n";
  EXPECT_FALSE(loadHandTrajectory(dir + "/short.csv", s).ok());
  EXPECT_FALSE(loadHandTrajectory(dir + "/none.csv", s).ok());
}

}  // namespace
}  // namespace hri::perception
