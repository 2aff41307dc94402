// hri perceive --tum DIR --calib FILE [--detector aruco|glove|dnn] [--model FILE] [--out CSV]
//              [--show] [--show-dir DIR] | --openni2 [URI] --calib FILE ...
// Runs the perception pipeline on a recorded sequence (or a live OpenNI2 camera) and writes
// t,x,y,z,confidence in the robot base frame (nan,nan,nan,0 where the hand was not detected).
// With groundtruth_hand.csv in the sequence folder it also prints the 3D error statistics.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/cli_parse.hpp"
#include "perception/error_statistics.hpp"
#include "perception/hand_detector_factory.hpp"
#include "perception/hand_localizer.hpp"
#include "perception/openni2_frame_source.hpp"
#include "perception/tum_sequence_reader.hpp"
#include "perception/tum_sequence_writer.hpp"

namespace hri::app {

namespace {
int badInput(const std::string& message) {
  std::fprintf(stderr, "hri perceive: error: %s\n", message.c_str());
  return kExitBadInput;
}
}  // namespace

int runPerceive(int argc, char** argv) {
  using namespace hri::perception;
  CLI::App cli{"Locate the hand in an RGB-D sequence: 3D position in the robot base frame",
               "hri perceive"};
  std::string tum;
  std::string openni2_uri;
  std::string calib_file;
  std::string detector_name = "aruco";
  std::string model;
  std::string out_file;
  std::string show_dir;
  bool show = false;
  int max_frames = 0;
  double max_median_mm = 0.0;
  double max_p95_mm = 0.0;
  auto* tum_opt = cli.add_option("--tum", tum, "TUM RGB-D sequence folder");
  auto* live_opt = cli.add_option("--openni2", openni2_uri,
                                  "live OpenNI2 camera ('' or 'any' for the first one)");
  tum_opt->excludes(live_opt);
  cli.add_option("--calib", calib_file,
                 "OpenCV calibration file (camera_matrix, "
                 "distortion_coefficients, image_width, image_height, "
                 "camera_to_base)")
      ->required();
  cli.add_option("--detector", detector_name, "hand detector")
      ->check(CLI::IsMember({"aruco", "glove", "dnn"}));
  cli.add_option("--model", model, "heatmap network for --detector dnn (.onnx or .caffemodel)");
  cli.add_option("--out", out_file, "CSV output t,x,y,z,confidence (default: stdout)");
  cli.add_flag("--show", show, "draw the detections (window; PNG frames with --show-dir)");
  cli.add_option("--show-dir", show_dir, "folder for the drawn frames (implies --show)");
  cli.add_option("--frames", max_frames, "stop after this many frames (0: all)")
      ->check(hri::cli::nonNegative());
  cli.add_option("--max-median-mm", max_median_mm,
                 "with ground truth: exit 1 if the median 3D error exceeds this")
      ->check(hri::cli::nonNegative());
  cli.add_option("--max-p95-mm", max_p95_mm,
                 "with ground truth: exit 1 if the 95th-percentile 3D error exceeds this")
      ->check(hri::cli::nonNegative());
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  if (tum_opt->count() == 0 && live_opt->count() == 0) {
    return badInput("give a sequence (--tum DIR) or a live camera (--openni2 [URI])");
  }
  if (!show_dir.empty()) show = true;

  CameraCalibration calibration;
  if (Status s = loadCalibration(calib_file, calibration); !s.ok()) return badInput(s.message());
  std::unique_ptr<HandDetector> detector;
  if (Status s = makeHandDetector(detector_name, model, detector); !s.ok()) {
    return badInput(s.message());
  }
  std::unique_ptr<FrameSource> source;
  std::vector<HandGroundTruth> truth;
  if (!tum.empty()) {
    auto reader = std::make_unique<TumSequenceReader>();
    if (Status s = reader->open(tum, calibration.depth_scale); !s.ok()) {
      return badInput(s.message());
    }
    const std::string truth_file = tum + "/" + kHandGroundTruthFile;
    if (std::filesystem::exists(truth_file)) {
      if (Status s = readHandGroundTruth(truth_file, truth); !s.ok()) return badInput(s.message());
    }
    source = std::move(reader);
  } else {
    auto live = std::make_unique<OpenNi2FrameSource>();
    if (Status s = live->open(openni2_uri == "any" ? "" : openni2_uri); !s.ok()) {
      return badInput(s.message());
    }
    source = std::move(live);
  }
  HandLocalizer localizer;
  if (Status s = localizer.init(calibration, std::move(detector)); !s.ok()) {
    return badInput(s.message());
  }
  if (!show_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(show_dir, ec);
    if (ec) return badInput("cannot create --show-dir '" + show_dir + "': " + ec.message());
  }
  const bool window = show && show_dir.empty();
  if (window && std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
    return badInput("--show needs a display; use --show-dir DIR to write PNG frames instead");
  }

  std::FILE* out = stdout;
  if (!out_file.empty()) {
    out = std::fopen(out_file.c_str(), "w");
    if (out == nullptr) return badInput("cannot write '" + out_file + "'");
  }
  std::fprintf(out, "t,x,y,z,confidence\n");
  std::vector<double> errors;
  int frames = 0, detected = 0, missed = 0, false_reports = 0;
  RgbdFrame frame;
  int code = kExitOk;
  for (;;) {
    if (max_frames > 0 && frames >= max_frames) break;
    const FrameRead r = source->next(frame);
    if (r == FrameRead::kEnd) break;
    if (r == FrameRead::kError) {
      code = badInput(source->error());
      break;
    }
    HandMeasurement m;
    if (Status s = localizer.process(frame, m); !s.ok()) {
      code = badInput("frame at t=" + std::to_string(frame.t) + ": " + s.message());
      break;
    }
    ++frames;
    if (m.detected) {
      ++detected;
      std::fprintf(out, "%.6f,%.6f,%.6f,%.6f,%.3f\n", m.t, m.position.x(), m.position.y(),
                   m.position.z(), m.confidence);
    } else {
      std::fprintf(out, "%.6f,nan,nan,nan,0\n", m.t);
    }
    if (!truth.empty()) {
      // Ground truth row with the same time stamp (written by render-scene).
      const auto it = std::lower_bound(truth.begin(), truth.end(), m.t - 1e-4,
                                       [](const HandGroundTruth& g, double t) { return g.t < t; });
      if (it != truth.end() && std::abs(it->t - m.t) < 1e-3) {
        if (it->visible && m.detected) errors.push_back((m.position - it->position).norm());
        if (it->visible && !m.detected) ++missed;
        if (!it->visible && m.detected) ++false_reports;
      }
    }
    if (show) {
      const cv::Mat drawn = drawHandMeasurement(frame.colour, localizer.lastDetection(), m);
      if (window) {
        cv::imshow("hri perceive", drawn);
        if (cv::waitKey(1) == 27) break;
      } else {
        char name[64];
        std::snprintf(name, sizeof(name), "/%06d.png", frames - 1);
        cv::imwrite(show_dir + name, drawn);
      }
    }
  }
  if (out != stdout) std::fclose(out);
  std::fprintf(stderr, "hri perceive: %d frames, hand detected in %d\n", frames, detected);
  if (!truth.empty() && code == kExitOk) {
    const ErrorStatistics e = errorStatistics(errors);
    std::fprintf(stderr,
                 "hri perceive: vs ground truth: 3D error median %.2f mm, p95 %.2f mm, max %.2f mm "
                 "over %d frames; %d missed, %d reported while absent\n",
                 e.median * 1e3, e.p95 * 1e3, e.max * 1e3, e.count, missed, false_reports);
    if ((max_median_mm > 0.0 && e.median * 1e3 > max_median_mm) ||
        (max_p95_mm > 0.0 && e.p95 * 1e3 > max_p95_mm) || false_reports > 0) {
      code = kExitFailed;
    }
  }
  return code;
}

}  // namespace hri::app
