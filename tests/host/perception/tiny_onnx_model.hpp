#pragma once
// Writes a tiny heatmap network as an ONNX file, with no ONNX library: the protobuf wire format
// is written by hand. The net is Conv 1x1 (3 -> 2 channels) -> Relu -> MaxPool 2x2 stride 2, so a
// 1x3xHxW image gives 1x2x(H/2)x(W/2) heatmaps: channel 0 lights up on green (the glove colour),
// channel 1 on red. It proves the cv::dnn loading and heatmap decoding path without third-party
// weights.
#include <string>

namespace hri::perception::test {

// Returns false if the file cannot be written.
bool writeTinyHeatmapOnnx(const std::string& path, int height, int width);

}  // namespace hri::perception::test
