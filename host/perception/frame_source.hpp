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
  // Time stamp of the frame `ahead` frames on (0: the one next() returns next) without reading
  // it; false when the source cannot tell (a live camera) or there is no such frame.
  virtual bool peekTime(int ahead, double& t) const {
    (void)ahead;
    (void)t;
    return false;
  }
  // Passes over the next frame without reading it. Only after peekTime(0, t) returned true.
  virtual void skip() {}
};

}  // namespace hri::perception
