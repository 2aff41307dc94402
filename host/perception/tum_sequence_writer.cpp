#include "perception/tum_sequence_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

namespace hri::perception {

namespace {
std::string stamp(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6f", t);
  return buffer;
}
}  // namespace

Status TumSequenceWriter::open(const std::string& folder) {
  folder_ = folder;
  std::error_code ec;
  std::filesystem::create_directories(folder + "/rgb", ec);
  std::filesystem::create_directories(folder + "/depth", ec);
  if (ec) return Status::failure("cannot create sequence folder '" + folder + "': " + ec.message());
  rgb_list_.open(folder + "/rgb.txt");
  depth_list_.open(folder + "/depth.txt");
  ground_truth_.open(folder + "/" + kHandGroundTruthFile);
  if (!rgb_list_ || !depth_list_ || !ground_truth_) {
    return Status::failure("cannot write the list files in '" + folder + "'");
  }
  rgb_list_ << "# colour images\n# timestamp filename\n";
  depth_list_ << "# depth images (16-bit PNG, 5000 units per metre)\n# timestamp filename\n";
  ground_truth_ << "t,x,y,z,visible\n";
  return Status::success();
}

Status TumSequenceWriter::write(const RgbdFrame& frame) {
  if (frame.colour.type() != CV_8UC3 || frame.depth.type() != CV_16UC1) {
    return Status::failure("frame must have CV_8UC3 colour and CV_16UC1 depth");
  }
  const std::string s = stamp(frame.t);
  const std::string rgb = "rgb/" + s + ".png";
  const std::string depth = "depth/" + s + ".png";
  try {
    if (!cv::imwrite(folder_ + "/" + rgb, frame.colour) ||
        !cv::imwrite(folder_ + "/" + depth, frame.depth)) {
      return Status::failure("cannot write images for t=" + s + " in '" + folder_ + "'");
    }
  } catch (const cv::Exception& e) {
    return Status::failure("cannot write images for t=" + s + ": " + e.err);
  }
  rgb_list_ << s << ' ' << rgb << '\n';
  depth_list_ << s << ' ' << depth << '\n';
  return rgb_list_ && depth_list_ ? Status::success()
                                  : Status::failure("cannot append to list files");
}

Status TumSequenceWriter::writeGroundTruth(double t, const Eigen::Vector3d& p, bool visible) {
  if (!std::isfinite(t) || !p.allFinite()) {
    return Status::failure("ground truth at t=" + stamp(t) + " is not finite");
  }
  // A stream, not a fixed buffer: %.6f of a large coordinate is longer than any small buffer (a
  // 160-byte one truncated the line and ran it into the next).
  std::ostringstream line;
  line << std::fixed << std::setprecision(6) << t << ',' << p.x() << ',' << p.y() << ',' << p.z()
       << ',' << (visible ? 1 : 0) << '\n';
  ground_truth_ << line.str();
  return ground_truth_ ? Status::success() : Status::failure("cannot append to ground truth");
}

Status TumSequenceWriter::close() {
  rgb_list_.close();
  depth_list_.close();
  ground_truth_.close();
  return Status::success();
}

Status readHandGroundTruth(const std::string& file, std::vector<HandGroundTruth>& rows) {
  std::ifstream in(file);
  if (!in) return Status::failure("cannot open ground truth '" + file + "'");
  rows.clear();
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    HandGroundTruth g;
    int visible = 0;
    int used = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%d%n", &g.t, &g.position.x(), &g.position.y(),
                    &g.position.z(), &visible, &used) != 5 ||
        line.find_first_not_of(" \t\r", static_cast<std::size_t>(used)) != std::string::npos ||
        (visible != 0 && visible != 1) || !std::isfinite(g.t) || !g.position.allFinite()) {
      return Status::failure(file + ":" + std::to_string(n) + ": expected 't,x,y,z,visible'");
    }
    g.visible = visible != 0;
    rows.push_back(g);
  }
  return Status::success();
}

}  // namespace hri::perception
