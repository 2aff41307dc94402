#include "perception/deprojection.hpp"

#include <gtest/gtest.h>

#include "perception/hand_measurement.hpp"
#include "perception/synthetic_scene_renderer.hpp"

namespace hri::perception {
namespace {

TEST(Deprojection, InvertsProjectionWithDistortion) {
  CameraIntrinsics in = pinholeIntrinsics(640, 480, 610.0, 605.0, 322.0, 238.0);
  in.distortion = (cv::Mat_<double>(1, 5) << 0.12, -0.25, 0.001, -0.0015, 0.08);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(0.3, -0.2, 0.9),
                                   Eigen::Vector3d(-0.5, 0.35, 1.4)}) {
    const cv::Point2d pixel = projectPoint(in, p);
    const Eigen::Vector3d back = deprojectPixel(in, pixel, p.z());
    EXPECT_LT((back - p).norm(), 1e-6) << back.transpose();
  }
  // Distortion matters: ignoring it would be off by millimetres at the image edge.
  const Eigen::Vector3d p(-0.5, 0.35, 1.4);
  const cv::Point2d pixel = projectPoint(in, p);
  const CameraIntrinsics pinhole = pinholeIntrinsics(640, 480, 610.0, 605.0, 322.0, 238.0);
  EXPECT_GT((deprojectPixel(pinhole, pixel, p.z()) - p).norm(), 0.01);
}

TEST(Deprojection, PinholeAndTransform) {
  const CameraIntrinsics in = pinholeIntrinsics(640, 480, 500.0, 500.0, 320.0, 240.0);
  const Eigen::Vector3d p = deprojectPixel(in, cv::Point2d(420.0, 140.0), 2.0);
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.4, -0.4, 2.0), 1e-12));
  const Eigen::Matrix4d t = lookAtCameraToBase(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 0));
  // Looking straight down: the optical axis is -z in the base frame.
  EXPECT_TRUE(transformPoint(t, Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(1, 2, 2), 1e-9));
}

TEST(HandMeasurement, MissingIsNaNNotStale) {
  const HandMeasurement m = missingHandMeasurement(1.25);
  EXPECT_FALSE(m.detected);
  EXPECT_DOUBLE_EQ(m.t, 1.25);
  EXPECT_TRUE(m.position.array().isNaN().all());
  EXPECT_EQ(m.confidence, 0.0);
}

TEST(HandMeasurement, ShapeVerticesEncloseTheSphere) {
  const Eigen::Vector3d c(0.4, -0.1, 0.3);
  const double r = 0.1;
  const HandShapeVertices v = handShapeVertices(c, r);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : v) {
    mean += p / kHandShapeVertexCount;
    EXPECT_NEAR((p - c).cwiseAbs().maxCoeff(), r, 1e-12);
    EXPECT_NEAR((p - c).cwiseAbs().minCoeff(), r, 1e-12);
  }
  EXPECT_TRUE(mean.isApprox(c, 1e-12));
  // Every direction: the farthest vertex along it is at least r beyond the centre, so any plane
  // with all vertices on one side keeps the whole sphere on that side.
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 1).normalized(),
                                   Eigen::Vector3d(-0.3, 0.9, 0.1).normalized()}) {
    double best = -1e9;
    for (const Eigen::Vector3d& p : v) best = std::max(best, d.dot(p - c));
    EXPECT_GE(best, r - 1e-12);
  }
}

}  // namespace
}  // namespace hri::perception
