#pragma once
// Builds a detector by name ("aruco", "glove", "dnn") for the CLI and the simulation.
#include <memory>
#include <string>

#include "perception/hand_detector.hpp"
#include "perception/status.hpp"

namespace hri::perception {

// `model` is the network file for "dnn" (.onnx, or .caffemodel with a .prototxt of the same stem
// beside it); ignored otherwise.
Status makeHandDetector(const std::string& name, const std::string& model,
                        std::unique_ptr<HandDetector>& detector);

}  // namespace hri::perception
