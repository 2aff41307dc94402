#pragma once
// Writes a TUM RGB-D sequence folder (rgb/, depth/, rgb.txt, depth.txt) and, for synthetic
// sequences, the hand ground truth groundtruth_hand.csv ("t,x,y,z,visible", robot base frame).
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perception/rgbd_frame.hpp"
#include "perception/status.hpp"

namespace hri::perception {

inline constexpr const char* kHandGroundTruthFile = "groundtruth_hand.csv";

class TumSequenceWriter {
 public:
  Status open(const std::string& folder);
  // Depth must be CV_16UC1 in TUM scale (the frame's depth_scale is not stored in TUM lists;
  // it goes in the calibration file).
  Status write(const RgbdFrame& frame);
  Status writeGroundTruth(double t, const Eigen::Vector3d& position_base, bool visible);
  Status close();

 private:
  std::string folder_;
  std::ofstream rgb_list_;
  std::ofstream depth_list_;
  std::ofstream ground_truth_;
};

struct HandGroundTruth {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool visible = true;
};

Status readHandGroundTruth(const std::string& file, std::vector<HandGroundTruth>& rows);

}  // namespace hri::perception
