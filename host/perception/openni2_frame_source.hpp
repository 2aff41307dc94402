#pragma once
// Live RGB-D camera through OpenNI2 (Debian's libopenni2-dev; Debian's OpenCV has no RGB-D
// capture backend), behind the same FrameSource interface as the recordings. Depth is
// registered to colour by the device when it supports it (then the calibration needs no
// depth_* keys) and delivered in 1 mm units (depth_scale 0.001).
#include <memory>
#include <string>

#include "perception/frame_source.hpp"
#include "perception/status.hpp"

namespace hri::perception {

class OpenNi2FrameSource : public FrameSource {
 public:
  OpenNi2FrameSource();
  ~OpenNi2FrameSource() override;
  OpenNi2FrameSource(const OpenNi2FrameSource&) = delete;
  OpenNi2FrameSource& operator=(const OpenNi2FrameSource&) = delete;

  // uri "" opens the first device. With no device: a failure that says so.
  Status open(const std::string& uri = "");
  FrameRead next(RgbdFrame& frame) override;
  const std::string& error() const override { return error_; }
  bool depthRegisteredToColour() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string error_;
};

}  // namespace hri::perception
