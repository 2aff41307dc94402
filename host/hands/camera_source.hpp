#pragma once
// CameraSource: a real RGB-D camera or a recording of one (perception::FrameSource: a TUM RGB-D
// folder or OpenNI2 live) through the perception pipeline (detector, depth, deprojection, base
// frame). Frame time stamps are the camera's own, moved so that the first frame is at
// first_frame_t of the caller's clock (a recording plays from the start of the run).
// Latest-frame policy: a due frame older than max_frame_age_s whose successor is also due is
// passed over unread. A host slower than the camera would otherwise fall further behind with
// every frame, and a plan made from a stale frame is no use; a host that keeps up drops none.
#include <memory>
#include <string>

#include "hands/hand_source.hpp"
#include "perception/frame_source.hpp"
#include "perception/hand_localizer.hpp"

namespace hri::hands {

class CameraSource final : public HandSource {
 public:
  CameraSource(std::unique_ptr<perception::FrameSource> frames,
               std::unique_ptr<perception::HandLocalizer> localizer, double first_frame_t,
               double max_frame_age_s = kDefaultMaxFrameAgeS);
  // One planning tick and a half: at the 0.1 s tick every frame of the last tick is younger.
  static constexpr double kDefaultMaxFrameAgeS = 0.15;
  bool poll(double until_t, perception::HandMeasurement& m) override;
  int framesWithHand() const override { return frames_read_; }  // the truth is not known
  int framesDetected() const override { return detected_; }
  int framesDropped() const override { return dropped_; }
  // Non-empty when the frame source or the pipeline failed (the source then stops).
  const std::string& error() const { return error_; }

 private:
  bool fetch();  // reads the next frame into pending_
  void dropStale(double until_t);

  std::unique_ptr<perception::FrameSource> frames_;
  std::unique_ptr<perception::HandLocalizer> localizer_;
  double first_frame_t_;
  double max_frame_age_s_;
  double offset_ = 0;  // caller time = camera time + offset_
  bool have_offset_ = false;
  bool pending_valid_ = false;
  bool ended_ = false;
  perception::RgbdFrame pending_;
  int frames_read_ = 0, detected_ = 0, dropped_ = 0;
  std::string error_;
};

}  // namespace hri::hands
