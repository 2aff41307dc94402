#include "perception/tum_sequence_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

namespace hri::perception {

Status parseTumList(const std::string& file, std::vector<TumEntry>& entries) {
  std::ifstream in(file);
  if (!in) return Status::failure("cannot open '" + file + "'");
  entries.clear();
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    TumEntry e;
    if (!(fields >> e.t >> e.path) || !std::isfinite(e.t) || e.t < 0.0) {
      return Status::failure(file + ":" + std::to_string(line_number) +
                             ": expected 'timestamp path' with a finite, non-negative timestamp");
    }
    if (!entries.empty() && e.t <= entries.back().t) {
      return Status::failure(file + ":" + std::to_string(line_number) +
                             ": timestamps must increase");
    }
    entries.push_back(e);
  }
  return Status::success();
}

Status TumSequenceReader::open(const std::string& folder, double depth_scale,
                               double max_time_difference_s) {
  folder_ = folder;
  pairs_.clear();
  index_ = 0;
  skipped_ = 0;
  if (!std::filesystem::is_directory(folder)) {
    return Status::failure("TUM sequence folder '" + folder + "' does not exist");
  }
  if (!(depth_scale > 0.0)) return Status::failure("depth scale must be positive");
  depth_scale_ = depth_scale;
  std::vector<TumEntry> colour;
  std::vector<TumEntry> depth;
  if (Status s = parseTumList(folder + "/rgb.txt", colour); !s.ok()) return s;
  if (Status s = parseTumList(folder + "/depth.txt", depth); !s.ok()) return s;
  if (colour.empty()) return Status::failure(folder + "/rgb.txt lists no images");
  if (depth.empty()) return Status::failure(folder + "/depth.txt lists no images");
  for (const TumEntry& c : colour) {
    auto it = std::lower_bound(depth.begin(), depth.end(), c.t,
                               [](const TumEntry& e, double t) { return e.t < t; });
    const TumEntry* best = nullptr;
    if (it != depth.end()) best = &*it;
    if (it != depth.begin()) {
      const TumEntry* prev = &*(it - 1);
      if (best == nullptr || std::abs(prev->t - c.t) < std::abs(best->t - c.t)) best = prev;
    }
    if (best != nullptr && std::abs(best->t - c.t) <= max_time_difference_s) {
      pairs_.push_back({c, *best});
    } else {
      ++skipped_;
    }
  }
  if (pairs_.empty()) {
    return Status::failure(folder + ": no colour image has a depth image within " +
                           std::to_string(max_time_difference_s) + " s");
  }
  return Status::success();
}

bool TumSequenceReader::peekTime(int ahead, double& t) const {
  if (ahead < 0 || index_ + static_cast<std::size_t>(ahead) >= pairs_.size()) return false;
  t = pairs_[index_ + static_cast<std::size_t>(ahead)].colour.t;
  return true;
}

void TumSequenceReader::skip() {
  if (index_ < pairs_.size()) ++index_;
}

FrameRead TumSequenceReader::next(RgbdFrame& frame) {
  if (index_ >= pairs_.size()) return FrameRead::kEnd;
  const Pair& p = pairs_[index_++];
  const std::string colour_path = folder_ + "/" + p.colour.path;
  const std::string depth_path = folder_ + "/" + p.depth.path;
  frame.colour = cv::imread(colour_path, cv::IMREAD_COLOR);
  if (frame.colour.empty()) {
    error_ = "cannot read colour image '" + colour_path + "'";
    return FrameRead::kError;
  }
  frame.depth = cv::imread(depth_path, cv::IMREAD_ANYDEPTH);
  if (frame.depth.empty()) {
    error_ = "cannot read depth image '" + depth_path + "'";
    return FrameRead::kError;
  }
  if (frame.depth.type() != CV_16UC1) {
    error_ = "depth image '" + depth_path + "' is not a 16-bit single-channel PNG";
    return FrameRead::kError;
  }
  frame.t = p.colour.t;
  frame.depth_scale = depth_scale_;
  return FrameRead::kFrame;
}

}  // namespace hri::perception
