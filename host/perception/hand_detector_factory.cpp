#include "perception/hand_detector_factory.hpp"

#include <filesystem>

#include "perception/aruco_hand_detector.hpp"
#include "perception/dnn_heatmap_detector.hpp"
#include "perception/glove_hand_detector.hpp"

namespace hri::perception {

Status makeHandDetector(const std::string& name, const std::string& model,
                        std::unique_ptr<HandDetector>& detector) {
  if (name == "aruco") {
    detector = std::make_unique<ArucoHandDetector>();
    return Status::success();
  }
  if (name == "glove") {
    detector = std::make_unique<GloveHandDetector>();
    return Status::success();
  }
  if (name == "dnn") {
    DnnHeatmapDetectorConfig config;
    config.model_path = model;
    if (std::filesystem::path(model).extension() == ".caffemodel") {
      config.config_path = std::filesystem::path(model).replace_extension(".prototxt").string();
    }
    auto dnn = std::make_unique<DnnHeatmapDetector>();
    if (Status s = dnn->init(config); !s.ok()) return s;
    detector = std::move(dnn);
    return Status::success();
  }
  return Status::failure("unknown detector '" + name + "' (expected aruco, glove or dnn)");
}

}  // namespace hri::perception
