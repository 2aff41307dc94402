// CameraSource's latest-frame policy: a host that keeps up with its camera perceives every
// frame; one that falls behind passes over superseded frames unread instead of drifting further
// behind with every frame.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "hands/camera_source.hpp"
#include "perception/camera_calibration.hpp"
#include "perception/frame_source.hpp"
#include "perception/hand_detector.hpp"
#include "perception/hand_localizer.hpp"
#include "perception/synthetic_scene_renderer.hpp"

namespace hri::hands {
namespace {

// A 30 Hz recording in memory that counts the frames it was asked to read.
class CountingFrames final : public perception::FrameSource {
 public:
  CountingFrames(int frames, int* reads) : frames_(frames), reads_(reads) {}
  perception::FrameRead next(perception::RgbdFrame& f) override {
    if (i_ >= frames_) return perception::FrameRead::kEnd;
    ++*reads_;
    f.t = 100.0 + i_++ / 30.0;  // the camera's own clock
    f.colour = cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 0));
    f.depth = cv::Mat(48, 64, CV_16UC1, cv::Scalar(0));
    return perception::FrameRead::kFrame;
  }
  const std::string& error() const override { return error_; }
  bool peekTime(int ahead, double& t) const override {
    if (i_ + ahead >= frames_) return false;
    t = 100.0 + (i_ + ahead) / 30.0;
    return true;
  }
  void skip() override { ++i_; }

 private:
  int frames_, i_ = 0;
  int* reads_;
  std::string error_;
};

class NoHand final : public perception::HandDetector {
 public:
  perception::HandDetection2D detect(const cv::Mat&, double) override { return {}; }
  std::string name() const override { return "no-hand"; }
};

CameraSource makeSource(int frames, int* reads) {
  auto localizer = std::make_unique<perception::HandLocalizer>();
  EXPECT_TRUE(
      localizer->init(perception::defaultSyntheticCalibration(64, 48), std::make_unique<NoHand>())
          .ok());
  return CameraSource(std::make_unique<CountingFrames>(frames, reads), std::move(localizer), 0.0);
}

int drain(CameraSource& s, double until_t, std::vector<double>& times) {
  perception::HandMeasurement m;
  int n = 0;
  while (s.poll(until_t, m)) {
    times.push_back(m.t);
    ++n;
  }
  return n;
}

TEST(CameraSource, HostThatKeepsUpAtTheTickPerceivesEveryFrame) {
  int reads = 0;
  CameraSource s = makeSource(90, &reads);
  std::vector<double> times;
  for (int tick = 0; tick <= 30; ++tick) drain(s, tick * 0.1, times);
  EXPECT_EQ(times.size(), 90u);
  EXPECT_EQ(s.framesDropped(), 0);
  EXPECT_EQ(reads, 90);
}

TEST(CameraSource, HostFarBehindPassesOverStaleFramesUnread) {
  int reads = 0;
  CameraSource s = makeSource(90, &reads);
  std::vector<double> times;
  ASSERT_EQ(drain(s, 0.0, times), 1);  // the first frame sets the clock
  // The host comes back 1 s later: 30 frames are due, only those within 0.15 s are perceived.
  const int n = drain(s, 1.0, times);
  EXPECT_LE(n, 6);
  EXPECT_GE(n, 4);
  EXPECT_EQ(s.framesDropped(), 30 - n);
  EXPECT_EQ(reads, 1 + n);  // dropped frames were never read
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i], 1.0 - 0.15 - 1e-9);
  EXPECT_NEAR(times.back(), 1.0, 1e-9);  // the newest due frame is always perceived
}

}  // namespace
}  // namespace hri::hands
