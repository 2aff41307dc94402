#pragma once
// Hand keypoints from a heatmap network run through OpenCV dnn (an ONNX file, or a Caffe
// .prototxt + .caffemodel such as OpenPose-hand). The network takes a 1x3xHxW blob and returns
// 1xKxH'xW' heatmaps; each channel's peak above peak_threshold is a keypoint (sub-pixel by a
// parabola through the peak and its neighbours, mapped back to image pixels). The hand is the
// confidence-weighted mean of the keypoints; depth is read in a window around it.
#include <string>
#include <vector>

#include <opencv2/dnn.hpp>

#include "perception/hand_detector.hpp"
#include "perception/status.hpp"

namespace hri::perception {

struct HeatmapKeypoint {
  bool found = false;
  cv::Point2d pixel;  // image pixel coordinates
  double score = 0.0;
};

// Decodes a 4-D heatmap blob (1xKxHxW, CV_32F) produced for an image of image_size. Channels
// listed in `skip_channels` (e.g. OpenPose's background channel) are left out (found = false).
std::vector<HeatmapKeypoint> decodeHeatmaps(const cv::Mat& heatmaps, cv::Size image_size,
                                            double peak_threshold,
                                            const std::vector<int>& skip_channels = {});

struct DnnHeatmapDetectorConfig {
  std::string model_path;  // .onnx, or .caffemodel (then config_path is the .prototxt)
  std::string config_path;
  cv::Size input_size = cv::Size(0, 0);  // network input; (0, 0): the image size
  double input_scale = 1.0 / 255.0;
  cv::Scalar mean = cv::Scalar(0, 0, 0);
  bool swap_rb = false;  // the network wants RGB
  double peak_threshold = 0.1;
  int min_keypoints = 1;
  std::vector<int> skip_channels;
  int depth_window_px = 9;  // depth region half-size around the hand pixel
  double surface_to_centre_m = 0.0;
};

class DnnHeatmapDetector : public HandDetector {
 public:
  Status init(const DnnHeatmapDetectorConfig& config);
  HandDetection2D detect(const cv::Mat& bgr, double t) override;
  std::string name() const override { return "dnn"; }
  const std::vector<HeatmapKeypoint>& keypoints() const { return keypoints_; }

 private:
  DnnHeatmapDetectorConfig config_;
  cv::dnn::Net net_;
  cv::Mat blob_;
  std::vector<HeatmapKeypoint> keypoints_;
  bool ready_ = false;
};

}  // namespace hri::perception
