#include "hands/camera_source.hpp"

namespace hri::hands {

CameraSource::CameraSource(std::unique_ptr<perception::FrameSource> frames,
                           std::unique_ptr<perception::HandLocalizer> localizer,
                           double first_frame_t, double max_frame_age_s)
    : frames_(std::move(frames)),
      localizer_(std::move(localizer)),
      first_frame_t_(first_frame_t),
      max_frame_age_s_(max_frame_age_s) {}

void CameraSource::dropStale(double until_t) {
  if (ended_ || !have_offset_) return;  // the first frame sets the clock offset: never dropped
  double t0 = 0, t1 = 0;
  while (frames_->peekTime(0, t0) && t0 + offset_ < until_t - max_frame_age_s_ &&
         frames_->peekTime(1, t1) && t1 + offset_ <= until_t + 1e-9) {
    frames_->skip();
    ++dropped_;
  }
}

bool CameraSource::fetch() {
  if (ended_) return false;
  const perception::FrameRead r = frames_->next(pending_);
  if (r != perception::FrameRead::kFrame) {
    if (r == perception::FrameRead::kError) error_ = frames_->error();
    ended_ = true;
    return false;
  }
  if (!have_offset_) {
    offset_ = first_frame_t_ - pending_.t;
    have_offset_ = true;
  }
  pending_valid_ = true;
  return true;
}

bool CameraSource::poll(double until_t, perception::HandMeasurement& m) {
  if (!pending_valid_) {
    dropStale(until_t);
    double next_t = 0;  // a frame not due yet stays unread (it may be passed over later)
    if (have_offset_ && frames_->peekTime(0, next_t) && next_t + offset_ > until_t + 1e-9) {
      return false;
    }
    if (!fetch()) return false;
  }
  const double t = pending_.t + offset_;
  if (t > until_t + 1e-9) return false;  // not yet: keep it for a later poll
  pending_valid_ = false;
  ++frames_read_;
  const perception::Status st = localizer_->process(pending_, m);
  if (!st.ok()) {
    error_ = "frame at t=" + std::to_string(pending_.t) + ": " + st.message();
    ended_ = true;
    m = perception::missingHandMeasurement(t);
    return true;
  }
  if (m.detected) {
    ++detected_;
  } else {
    m = perception::missingHandMeasurement(t);
  }
  m.t = t;
  return true;
}

}  // namespace hri::hands
