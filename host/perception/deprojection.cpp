#include "perception/deprojection.hpp"

#include <vector>

#include <opencv2/calib3d.hpp>

namespace hri::perception {

Eigen::Vector3d pixelRay(const CameraIntrinsics& in, const cv::Point2d& pixel) {
  if (!in.hasDistortion()) {
    return Eigen::Vector3d((pixel.x - in.cx()) / in.fx(), (pixel.y - in.cy()) / in.fy(), 1.0);
  }
  const cv::Mat src(1, 1, CV_64FC2, cv::Scalar(pixel.x, pixel.y));
  cv::Mat dst;
  // Iterative undistortion run to convergence (the default 5 iterations leave ~0.1 px).
  cv::undistortPoints(src, dst, cv::Mat(in.camera_matrix), in.distortion, cv::noArray(),
                      cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-10));
  const cv::Vec2d n = dst.at<cv::Vec2d>(0, 0);
  return Eigen::Vector3d(n[0], n[1], 1.0);
}

Eigen::Vector3d deprojectPixel(const CameraIntrinsics& in, const cv::Point2d& pixel, double z_m) {
  return z_m * pixelRay(in, pixel);
}

cv::Point2d projectPoint(const CameraIntrinsics& in, const Eigen::Vector3d& p) {
  const std::vector<cv::Point3d> object{cv::Point3d(p.x(), p.y(), p.z())};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(in.camera_matrix),
                    in.distortion, image);
  return image[0];
}

Eigen::Vector3d transformPoint(const Eigen::Matrix4d& t, const Eigen::Vector3d& p) {
  return t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>();
}

}  // namespace hri::perception
