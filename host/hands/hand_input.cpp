#include "hands/hand_input.hpp"

#include <filesystem>
#include <vector>

#include "hands/camera_source.hpp"
#include "hands/scenario_camera.hpp"
#include "hands/synthetic_camera.hpp"
#include "perception/hand_detector_factory.hpp"
#include "perception/openni2_frame_source.hpp"
#include "perception/tum_sequence_reader.hpp"
#include "perception/tum_sequence_writer.hpp"

namespace hri::hands {
namespace {

bool openSimulated(const HandInputConfig& c, const Workspace& ws, HandInput& out,
                   std::string& error) {
  out.truth = makeScenario(c.scenario, ws, ScenarioOptions{c.seed}, error);
  if (!out.truth) return false;
  const CameraTiming timing{c.rate_hz, c.first_frame_t};
  if (c.perception == "synthetic") {
    auto camera = std::make_unique<SyntheticCamera>(*out.truth, timing);
    if (!camera->init(error)) return false;
    out.source = std::move(camera);
    return true;
  }
  if (c.perception != "ideal") {
    error = "unknown perception '" + c.perception + "' (known: ideal, synthetic)";
    return false;
  }
  out.source = std::make_unique<ScenarioCamera>(*out.truth, timing, c.noise_m, c.seed);
  return true;
}

// The recording's ground truth on the run's clock (the first frame at first_frame_t).
bool tumTruth(const std::string& dir, double t_first_frame, double first_frame_t, HandInput& out,
              std::string& error) {
  const std::string file = dir + "/" + perception::kHandGroundTruthFile;
  if (!std::filesystem::exists(file)) return true;  // a recording without truth
  std::vector<perception::HandGroundTruth> rows;
  if (perception::Status s = perception::readHandGroundTruth(file, rows); !s.ok()) {
    error = s.message();
    return false;
  }
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (const perception::HandGroundTruth& g : rows) {
    t.push_back(g.t - t_first_frame + first_frame_t);
    p.push_back(g.position);
  }
  out.truth = std::make_unique<ReplayHand>("tum:" + dir, std::move(t), std::move(p));
  return true;
}

}  // namespace

bool openHandInput(const HandInputConfig& c, const Workspace& ws, HandInput& out,
                   std::string& error) {
  out = HandInput{};
  if (c.camera.empty()) return openSimulated(c, ws, out, error);
  const bool tum = c.camera.rfind("tum:", 0) == 0;
  const bool openni2 = c.camera == "openni2" || c.camera.rfind("openni2:", 0) == 0;
  if (!tum && !openni2) {
    error = "--camera '" + c.camera + "': expected tum:DIR or openni2[:URI]";
    return false;
  }
  if (c.calib.empty()) {
    error = "--camera " + c.camera + " needs --calib FILE (the camera's calibration)";
    return false;
  }
  perception::CameraCalibration calibration;
  if (perception::Status s = perception::loadCalibration(c.calib, calibration); !s.ok()) {
    error = s.message();
    return false;
  }
  std::unique_ptr<perception::HandDetector> detector;
  if (perception::Status s = perception::makeHandDetector(c.detector, "", detector); !s.ok()) {
    error = s.message();
    return false;
  }
  auto localizer = std::make_unique<perception::HandLocalizer>();
  if (perception::Status s = localizer->init(calibration, std::move(detector)); !s.ok()) {
    error = s.message();
    return false;
  }
  std::unique_ptr<perception::FrameSource> frames;
  if (tum) {
    const std::string dir = c.camera.substr(4);
    auto reader = std::make_unique<perception::TumSequenceReader>();
    if (perception::Status s = reader->open(dir, calibration.depth_scale); !s.ok()) {
      error = s.message();
      return false;
    }
    if (reader->pairs().empty()) {
      error = "--camera " + c.camera + ": the recording has no frames";
      return false;
    }
    if (!tumTruth(dir, reader->pairs().front().colour.t, c.first_frame_t, out, error)) return false;
    frames = std::move(reader);
  } else {
    auto live = std::make_unique<perception::OpenNi2FrameSource>();
    const std::string uri = c.camera.size() > 8 ? c.camera.substr(8) : "";
    if (perception::Status s = live->open(uri); !s.ok()) {
      error = s.message();
      return false;
    }
    frames = std::move(live);
  }
  out.source =
      std::make_unique<CameraSource>(std::move(frames), std::move(localizer), c.first_frame_t);
  return true;
}

}  // namespace hri::hands
