// hri sim: the closed-loop simulation (simulated hand, predictor, Algorithm-1 planner, arm).
#include <cmath>
#include <cstdio>
#include <string>

#include "app/cli_parse.hpp"
#include "app/sim_options.hpp"
#include "cli/output_paths.hpp"
#include "plot/figure_writer.hpp"
#include "sim/sim_output.hpp"

namespace hri::app {

int runSim(int argc, char** argv) {
  CLI::App cli{"Run the closed loop with the built-in simulated arm and human", "hri sim"};
  SimOptions o;
  addSimOptions(cli, o);
  std::string report, log, plot, dump_qp, video, scene;
  cli.add_option("--report", report, "write the JSON report here");
  cli.add_option("--log", log, "write the time series (CSV) here");
  cli.add_option("--plot", plot,
                 "write a figure of EE speed and clearance over time here (P.png + P.svg)");
  cli.add_option("--dump-qp", dump_qp, "write every MPC QP (QP file format) into this folder");
  cli.add_option("--video", video,
                 "--plant mujoco: pictures of the run, 30 frames/s, 640x480, rendered offscreen "
                 "(EGL, no display needed): a folder of PNGs, or FILE.avi (Motion JPEG)");
  cli.add_option("--scene", scene,
                 "--plant mujoco: write the scene (robot, person) as MJCF here, for "
                 "mujoco-simulate");
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  if (badOutputPath("hri sim",
                    {checkOutputFile("--report", report), checkOutputFile("--log", log),
                     checkOutputFile("--plot", plot), checkOutputFolder("--dump-qp", dump_qp),
                     checkOutputFile("--scene", scene),
                     video.size() > 4 && video.compare(video.size() - 4, 4, ".avi") == 0
                         ? checkOutputFile("--video", video)
                         : checkOutputFolder("--video", video)})) {
    return kExitBadInput;
  }
  if ((!video.empty() || !scene.empty()) && o.plant != "mujoco") {
    std::fprintf(stderr, "hri sim: error: --video and --scene need --plant mujoco\n");
    return kExitBadInput;
  }
  sim::SimConfig cfg;
  std::string error;
  if (!makeSimConfig(o, cfg, error)) {
    std::fprintf(stderr, "hri sim: error: %s\n", error.c_str());
    return kExitBadInput;
  }
  cfg.collect_log = !log.empty() || !plot.empty();
  cfg.dump_qp_dir = dump_qp;
  cfg.video_path = video;
  cfg.scene_path = scene;
  std::printf(
      "hri sim: behaviour %s (v_max %.2f m/s, d_max %.2f m), scenario %s, seed %u, %.1f s, "
      "predictor %s\n",
      cfg.behaviour.id.c_str(), cfg.behaviour.v_max, cfg.behaviour.d_max, o.scenario.c_str(),
      cfg.seed, cfg.duration_s, cfg.predictor.c_str());
  std::fflush(stdout);
  const sim::SimReport r = sim::runWithNominal(cfg, o.scenario);
  if (!r.error.empty()) {
    std::fprintf(stderr, "hri sim: error: %s\n", r.error.c_str());
    return kExitBadInput;
  }
  printSummary(r);
  if (!video.empty()) {
    std::printf("wrote %d video frames to %s\n", r.video_frames, video.c_str());
    if (!r.video_error.empty()) {
      std::fprintf(stderr, "hri sim: error: the video stopped: %s\n", r.video_error.c_str());
      return kExitBadInput;
    }
  }
  if (!scene.empty()) std::printf("wrote %s (open it with mujoco-simulate)\n", scene.c_str());
  for (const auto& [path, writer] :
       {std::pair<std::string, std::string (*)(const std::string&, const sim::SimReport&)>{
            report, sim::writeReport},
        {log, sim::writeLogCsv},
        {plot, sim::writeTimePlot}}) {
    if (path.empty()) continue;
    const std::string err = writer(path, r);
    if (!err.empty()) {
      std::fprintf(stderr, "hri sim: error: %s\n", err.c_str());
      return kExitBadInput;
    }
    std::printf(writer == sim::writeTimePlot ? "wrote %s (.png + .svg)\n" : "wrote %s\n",
                writer == sim::writeTimePlot ? plot::figureBase(path).c_str() : path.c_str());
  }
  const bool safe =
      r.collisions_while_moving == 0 && r.joint_limit_violations == 0 && r.plans_not_at_rest == 0;
  return safe ? kExitOk : kExitFailed;
}

}  // namespace hri::app
