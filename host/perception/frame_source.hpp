#pragma once
// The one interface behind recorded sequences, the synthetic renderer and a live camera.
#include <string>

#include "perception/rgbd_frame.hpp"

namespace hri::perception {

enum class FrameRead { kFrame, kEnd, kError };

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Fills `frame` and returns kFrame; kEnd when the source is exhausted; kError with error()
  // naming what was wrong.
  virtual FrameRead next(RgbdFrame& frame) = 0;
  virtual const std::string& error() const = 0;
};

}  // namespace hri::perception
