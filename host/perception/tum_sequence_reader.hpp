#pragma once
// Reads a TUM RGB-D sequence folder: rgb.txt and depth.txt ("timestamp path" lines, '#' comments)
// naming PNG files under rgb/ and depth/ (16-bit depth, depth_scale metres per unit, TUM: 1/5000).
// Each colour image is paired with the depth image nearest in time (within max_time_difference_s);
// colour images with no such partner are skipped, like TUM's associate.py.
#include <string>
#include <vector>

#include "perception/frame_source.hpp"
#include "perception/status.hpp"

namespace hri::perception {

struct TumEntry {
  double t = 0.0;
  std::string path;  // relative to the sequence folder
};

// Parses one list file (rgb.txt / depth.txt). Errors name the file and line.
Status parseTumList(const std::string& file, std::vector<TumEntry>& entries);

class TumSequenceReader : public FrameSource {
 public:
  struct Pair {
    TumEntry colour;
    TumEntry depth;
  };

  Status open(const std::string& folder, double depth_scale = kTumDepthScale,
              double max_time_difference_s = 0.02);
  FrameRead next(RgbdFrame& frame) override;
  const std::string& error() const override { return error_; }
  bool peekTime(int ahead, double& t) const override;
  void skip() override;

  const std::vector<Pair>& pairs() const { return pairs_; }
  std::size_t skippedColourImages() const { return skipped_; }

 private:
  std::string folder_;
  double depth_scale_ = kTumDepthScale;
  std::vector<Pair> pairs_;
  std::size_t index_ = 0;
  std::size_t skipped_ = 0;
  std::string error_;
};

}  // namespace hri::perception
