#include "perception/glove_hand_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace hri::perception {

GloveHandDetector::GloveHandDetector(const GloveHandDetectorConfig& config) : config_(config) {
  const int k = std::max(1, config_.opening_px);
  kernel_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
}

HandDetection2D GloveHandDetector::detect(const cv::Mat& bgr, double t) {
  HandDetection2D out;
  if (bgr.empty() || bgr.type() != CV_8UC3) return out;
  cv::cvtColor(bgr, hsv_, cv::COLOR_BGR2HSV);
  cv::inRange(hsv_, config_.hsv_low, config_.hsv_high, mask_);
  if (config_.opening_px > 1) cv::morphologyEx(mask_, mask_, cv::MORPH_OPEN, kernel_);
  const int n = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);

  const bool gated = has_last_ && (t - last_t_) <= config_.gate_timeout_s && t >= last_t_;
  int best = -1;
  int best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
    if (area < config_.min_area_px || area <= best_area) continue;
    if (gated) {
      const cv::Point2d c(centroids_.at<double>(i, 0), centroids_.at<double>(i, 1));
      const double gate = config_.gate_radius_px + config_.gate_growth_px_per_s * (t - last_t_);
      if (cv::norm(c - last_pixel_) > gate) continue;
    }
    best = i;
    best_area = area;
  }
  if (best < 0) {
    if (!gated) has_last_ = false;
    return out;
  }
  const cv::Point2d centroid(centroids_.at<double>(best, 0), centroids_.at<double>(best, 1));
  const double blob_radius = std::sqrt(best_area / std::numbers::pi);
  const double inner = std::max(1.0, config_.inner_disk_fraction * blob_radius);
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  const cv::Rect box = cv::Rect(cvFloor(centroid.x - inner), cvFloor(centroid.y - inner),
                                2 * cvCeil(inner) + 2, 2 * cvCeil(inner) + 2) &
                       image;
  if (box.area() <= 0) return out;
  // Inner disk, restricted to this blob's pixels.
  out.mask = cv::Mat::zeros(box.size(), CV_8UC1);
  cv::circle(out.mask, cv::Point(cvRound(centroid.x - box.x), cvRound(centroid.y - box.y)),
             cvRound(inner), cv::Scalar(255), cv::FILLED);
  out.mask &= (labels_(box) == best);
  out.detected = true;
  out.pixel = centroid;
  out.region = box;
  out.confidence = std::min(1.0, best_area / config_.full_confidence_area_px);
  const double f = std::clamp(config_.inner_disk_fraction, 0.0, 1.0);
  out.surface_to_centre_m = config_.glove_radius_m * std::sqrt(1.0 - 0.5 * f * f);
  has_last_ = true;
  last_pixel_ = centroid;
  last_t_ = t;
  return out;
}

}  // namespace hri::perception
