#include "perception/aruco_hand_detector.hpp"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace hri::perception {

ArucoHandDetector::ArucoHandDetector(const ArucoHandDetectorConfig& config)
    : config_(config),
      dictionary_(cv::aruco::getPredefinedDictionary(config.dictionary)),
      parameters_(cv::aruco::DetectorParameters::create()) {
  if (config_.subpixel_corners) {
    parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    parameters_->cornerRefinementWinSize = 3;
  }
}

bool ArucoHandDetector::detectIn(const cv::Mat& gray, const cv::Point2f& offset,
                                 HandDetection2D& out) {
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dictionary_, corners, ids, parameters_);
  int best = -1;
  double best_area = 0.0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (config_.marker_id >= 0 && ids[i] != config_.marker_id) continue;
    const double area = std::abs(cv::contourArea(corners[i]));
    if (area > best_area) {
      best_area = area;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return false;
  std::vector<cv::Point2f> c = corners[static_cast<std::size_t>(best)];
  for (cv::Point2f& p : c) p += offset;
  // Centre = intersection of the diagonals c0-c2 and c1-c3.
  const cv::Point2d p0(c[0]), p1(c[1]), p2(c[2]), p3(c[3]);
  const cv::Point2d d1 = p2 - p0;
  const cv::Point2d d2 = p3 - p1;
  const double den = d1.x * d2.y - d1.y * d2.x;
  cv::Point2d centre = 0.25 * (p0 + p1 + p2 + p3);
  if (std::abs(den) > 1e-9) {
    const cv::Point2d w = p1 - p0;
    const double s = (w.x * d2.y - w.y * d2.x) / den;
    centre = p0 + s * d1;
  }
  // Depth region: the marker quadrilateral shrunk towards its centre.
  std::vector<cv::Point> shrunk;
  for (const cv::Point2d& p : {p0, p1, p2, p3}) {
    const cv::Point2d q = centre + config_.region_shrink * (p - centre);
    shrunk.emplace_back(cvRound(q.x), cvRound(q.y));
  }
  const cv::Rect image(0, 0, gray_.cols, gray_.rows);
  const cv::Rect box = cv::boundingRect(shrunk) & image;
  if (box.area() <= 0) return false;
  out.mask = cv::Mat::zeros(box.size(), CV_8UC1);
  for (cv::Point& p : shrunk) p -= box.tl();
  cv::fillConvexPoly(out.mask, shrunk, cv::Scalar(255));
  out.detected = true;
  out.pixel = centre;
  out.region = box;
  out.confidence = 1.0;
  out.surface_to_centre_m = 0.0;
  last_box_ = cv::boundingRect(c);
  return true;
}

HandDetection2D ArucoHandDetector::detect(const cv::Mat& bgr, double /*t*/) {
  HandDetection2D out;
  if (bgr.empty() || bgr.type() != CV_8UC3) return out;
  cv::cvtColor(bgr, gray_, cv::COLOR_BGR2GRAY);
  if (config_.track_roi && has_last_) {
    const float side = std::max(
        64.0f, static_cast<float>(config_.roi_scale) * std::max(last_box_.width, last_box_.height));
    const cv::Point2f centre(last_box_.x + last_box_.width / 2, last_box_.y + last_box_.height / 2);
    const cv::Rect roi = cv::Rect(cvRound(centre.x - side / 2), cvRound(centre.y - side / 2),
                                  cvRound(side), cvRound(side)) &
                         cv::Rect(0, 0, gray_.cols, gray_.rows);
    if (roi.area() > 0 && detectIn(gray_(roi), cv::Point2f(roi.tl()), out)) return out;
  }
  has_last_ = detectIn(gray_, cv::Point2f(0, 0), out);
  return out;
}

}  // namespace hri::perception
