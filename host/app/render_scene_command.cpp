// hri render-scene --out DIR [--trajectory FILE] [--noise l515|none] [--hand marker|glove] ...:
// writes a synthetic RGB-D sequence (TUM layout) with hand ground truth and its calibration.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli_parse.hpp"
#include "perception/hand_trajectory.hpp"
#include "perception/synthetic_scene_renderer.hpp"
#include "perception/tum_sequence_writer.hpp"

namespace hri::app {

int runRenderScene(int argc, char** argv) {
  using namespace hri::perception;
  CLI::App cli{
      "Render a synthetic RGB-D sequence (table, hand with marker or glove) with ground "
      "truth, in the TUM RGB-D layout",
      "hri render-scene"};
  std::string out;
  std::string trajectory_file;
  std::string noise = "l515";
  std::string hand = "marker";
  int frames = 300;
  int width = 640;
  int height = 480;
  std::uint64_t seed = 1;
  double correlated = -1.0;
  cli.add_option("--out", out,
                 "output folder (rgb/, depth/, rgb.txt, depth.txt, calibration.yml, "
                 "groundtruth_hand.csv)")
      ->required();
  cli.add_option("--trajectory", trajectory_file,
                 "hand path CSV 't,x,y,z[,visible[,depth_dropout]]' in the robot base frame "
                 "(default: a 0.5-1.5 m sweep with dropouts)");
  cli.add_option("--noise", noise, "depth noise model")->check(CLI::IsMember({"l515", "none"}));
  cli.add_option("--hand", hand, "what the hand wears")->check(CLI::IsMember({"marker", "glove"}));
  cli.add_option("--frames", frames, "frames of the default path (30 Hz)")
      ->check(hri::cli::inRange(1, 100000));
  cli.add_option("--width", width, "image width")->check(hri::cli::inRange(64, 4096));
  cli.add_option("--height", height, "image height")->check(hri::cli::inRange(48, 4096));
  cli.add_option("--seed", seed, "noise seed");
  cli.add_option("--correlated", correlated,
                 "share of the depth noise variance that is spatially correlated (l515 default "
                 "0.1)")
      ->check(hri::cli::inRange(0.0, 1.0));
  if (auto code = parseOrExit(cli, argc, argv)) return *code;

  SyntheticSceneConfig scene;
  scene.calibration = defaultSyntheticCalibration(width, height);
  scene.appearance = hand == "glove" ? HandAppearance::kGlove : HandAppearance::kMarker;
  scene.noise = noise == "none" ? noiselessDepth() : l515DepthNoise();
  if (noise == "none") scene.colour_noise_sigma = 0.0;
  if (correlated >= 0.0) scene.noise.correlated_variance_fraction = correlated;
  scene.seed = seed;
  std::vector<HandTrajectorySample> trajectory;
  if (!trajectory_file.empty()) {
    if (Status s = loadHandTrajectory(trajectory_file, trajectory); !s.ok()) {
      std::fprintf(stderr, "hri render-scene: error: %s\n", s.message().c_str());
      return kExitBadInput;
    }
  } else {
    DefaultTrajectoryOptions o;
    o.frames = frames;
    trajectory = defaultHandTrajectory(scene.calibration.camera_to_base, o);
  }
  SyntheticSceneRenderer renderer;
  TumSequenceWriter writer;
  Status s = renderer.init(scene);
  if (s.ok()) s = writer.open(out);
  if (s.ok()) s = saveCalibration(out + "/calibration.yml", scene.calibration);
  if (!s.ok()) {
    std::fprintf(stderr, "hri render-scene: error: %s\n", s.message().c_str());
    return kExitBadInput;
  }
  RgbdFrame frame;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const HandTrajectorySample& sample = trajectory[i];
    s = renderer.render(sample, i, frame);
    if (s.ok()) s = writer.write(frame);
    // Ground truth "visible" means: the pipeline should report the hand in this frame.
    if (s.ok())
      s = writer.writeGroundTruth(sample.t, sample.position,
                                  sample.visible && !sample.depth_dropout);
    if (!s.ok()) {
      std::fprintf(stderr, "hri render-scene: error: frame %zu: %s\n", i, s.message().c_str());
      return kExitBadInput;
    }
  }
  writer.close();
  std::printf("hri render-scene: wrote %zu frames (%dx%d, %s, noise %s) to %s\n", trajectory.size(),
              width, height, hand.c_str(), noise.c_str(), out.c_str());
  return kExitOk;
}

}  // namespace hri::app
