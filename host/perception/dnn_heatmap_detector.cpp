#include "perception/dnn_heatmap_detector.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace hri::perception {

namespace {

// Vertex offset of the parabola through (-1, a), (0, b), (1, c), in [-0.5, 0.5].
double parabolaPeak(double a, double b, double c) {
  const double den = a - 2.0 * b + c;
  if (den >= -1e-12) return 0.0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<HeatmapKeypoint> decodeHeatmaps(const cv::Mat& heatmaps, cv::Size image_size,
                                            double peak_threshold,
                                            const std::vector<int>& skip_channels) {
  std::vector<HeatmapKeypoint> out;
  if (heatmaps.dims != 4 || heatmaps.type() != CV_32F || heatmaps.size[0] < 1) return out;
  const int k = heatmaps.size[1];
  const int h = heatmaps.size[2];
  const int w = heatmaps.size[3];
  out.resize(static_cast<std::size_t>(k));
  const double sx = static_cast<double>(image_size.width) / w;
  const double sy = static_cast<double>(image_size.height) / h;
  for (int ch = 0; ch < k; ++ch) {
    if (std::find(skip_channels.begin(), skip_channels.end(), ch) != skip_channels.end()) continue;
    // A view of channel ch of batch 0 (heatmaps is contiguous NCHW).
    const cv::Mat map(h, w, CV_32F, const_cast<float*>(heatmaps.ptr<float>(0, ch)));
    double max_value = 0.0;
    cv::Point peak;
    cv::minMaxLoc(map, nullptr, &max_value, nullptr, &peak);
    if (!std::isfinite(max_value) || max_value < peak_threshold) continue;
    double dx = 0.0;
    double dy = 0.0;
    if (peak.x > 0 && peak.x < w - 1) {
      dx = parabolaPeak(map.at<float>(peak.y, peak.x - 1), max_value,
                        map.at<float>(peak.y, peak.x + 1));
    }
    if (peak.y > 0 && peak.y < h - 1) {
      dy = parabolaPeak(map.at<float>(peak.y - 1, peak.x), max_value,
                        map.at<float>(peak.y + 1, peak.x));
    }
    HeatmapKeypoint& kp = out[static_cast<std::size_t>(ch)];
    kp.found = true;
    kp.score = std::min(1.0, max_value);
    // Heatmap cell centres map to image pixel centres.
    kp.pixel = cv::Point2d((peak.x + dx + 0.5) * sx - 0.5, (peak.y + dy + 0.5) * sy - 0.5);
  }
  return out;
}

Status DnnHeatmapDetector::init(const DnnHeatmapDetectorConfig& config) {
  ready_ = false;
  if (config.model_path.empty())
    return Status::failure("dnn detector needs a model file (--model)");
  if (!std::filesystem::is_regular_file(config.model_path)) {
    return Status::failure("model file '" + config.model_path + "' does not exist");
  }
  if (endsWith(config.model_path, ".caffemodel") &&
      (config.config_path.empty() || !std::filesystem::is_regular_file(config.config_path))) {
    return Status::failure("a Caffe model needs its .prototxt next to it ('" + config.config_path +
                           "' not found)");
  }
  try {
    net_ = cv::dnn::readNet(config.model_path, config.config_path);
  } catch (const cv::Exception& e) {
    return Status::failure("cannot load model '" + config.model_path + "': " + e.err);
  }
  if (net_.empty()) return Status::failure("model '" + config.model_path + "' has no layers");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  config_ = config;
  ready_ = true;
  return Status::success();
}

HandDetection2D DnnHeatmapDetector::detect(const cv::Mat& bgr, double /*t*/) {
  HandDetection2D out;
  keypoints_.clear();
  if (!ready_ || bgr.empty() || bgr.type() != CV_8UC3) return out;
  const cv::Size input = config_.input_size.area() > 0 ? config_.input_size : bgr.size();
  cv::dnn::blobFromImage(bgr, blob_, config_.input_scale, input, config_.mean, config_.swap_rb,
                         false, CV_32F);
  cv::Mat heatmaps;
  try {
    net_.setInput(blob_);
    heatmaps = net_.forward();
  } catch (const cv::Exception&) {
    return out;  // e.g. the image does not fit the network's fixed input
  }
  keypoints_ = decodeHeatmaps(heatmaps, bgr.size(), config_.peak_threshold, config_.skip_channels);
  double weight = 0.0;
  cv::Point2d sum(0, 0);
  int found = 0;
  for (const HeatmapKeypoint& kp : keypoints_) {
    if (!kp.found) continue;
    sum += kp.score * kp.pixel;
    weight += kp.score;
    ++found;
  }
  if (found < config_.min_keypoints || weight <= 0.0) return out;
  out.pixel = sum / weight;
  const int r = std::max(1, config_.depth_window_px);
  out.region = cv::Rect(cvRound(out.pixel.x) - r, cvRound(out.pixel.y) - r, 2 * r + 1, 2 * r + 1) &
               cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (out.region.area() <= 0) return out;
  out.detected = true;
  out.confidence = weight / found;
  out.surface_to_centre_m = config_.surface_to_centre_m;
  return out;
}

}  // namespace hri::perception
