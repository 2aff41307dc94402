// Every program and subcommand on a corpus of bad inputs (tests/data/bad-input/, README there):
// each must exit 2 with a message that names the flag, file, line or key that was wrong, never
// abort (134), pass (0) or fail its run (1). Issue #13, "Why" items 1-4. Each case fails before
// any simulation starts, so the whole test takes seconds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "planning/behaviour.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kCorpus = std::string(HRI_SOURCE_DIR) + "/tests/data/bad-input/";

std::string corpus(const std::string& name) {
  return kCorpus + name;
}

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "hri_bad_input";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct BadCase {
  std::string program;   // path of the program
  std::string args;      // its arguments
  std::string expected;  // substring of the message: the flag, file, line or key
};

void expectBadInput(const BadCase& c) {
  const hri::test::CliRun r = hri::test::runProgram(c.program, c.args);
  EXPECT_EQ(r.code, 2) << c.program << " " << c.args << "\n" << r.out;
  EXPECT_NE(r.out.find(c.expected), std::string::npos)
      << c.program << " " << c.args << "\nexpected '" << c.expected << "' in:\n"
      << r.out;
}

const std::string kHri = HRI_CLI;

// Why 1: the safety defect. Negative radii shrank the forecast hand to -0.44 m and this run
// collided while moving; now the file is refused where it is loaded.
TEST(BadInput, WeightsWithNegativeRadiusAreRefused) {
  std::string text =
      readAll(std::string(HRI_SOURCE_DIR) + "/host/prediction/weights/lstm_hand_predictor.txt");
  const std::string header = "tensor uncertainty.cv 1 10\n";
  const std::size_t at = text.find(header);
  ASSERT_NE(at, std::string::npos);
  const std::size_t row = at + header.size();
  text.replace(row, text.find(' ', row) - row, "-0.44");
  const std::string weights = scratch("weights-negative-radius.txt");
  std::ofstream(weights) << text;
  expectBadInput({kHri,
                  "sim --behaviour B1 --scenario intrusion --seed 1008 --duration 8 --predictor "
                  "cv --weights " +
                      weights,
                  weights + ":"});
  expectBadInput({kHri, "sim --duration 1 --predictor cv --weights " + weights,
                  "'uncertainty.cv' step 0: radius -0.44 m is outside [0, 10] m"});
  std::string nan_text = text;
  nan_text.replace(row, 5, "nan");
  std::ofstream(weights) << nan_text;
  expectBadInput({kHri, "campaign --runs 1 --duration 1 --behaviours B1 --weights " + weights,
                  "tensor 'uncertainty.cv' row 0 has fewer than 10 numbers"});  // nan: not read
}

// Why 2: aborts (exit 134) and sizes allocated before they were checked.
TEST(BadInput, NoAbortOnNanDurationHugeSizesOrExistingFiles) {
  const std::string out = scratch("experiment1");
  for (const BadCase& c : std::vector<BadCase>{
           {kHri, "sim --duration nan", "--duration"},
           {kHri, "sim --duration 1 --trigger sometimes", "--trigger"},
           {kHri, "run --bus loopback --fast --duration 1 --trigger nan", "--trigger"},
           {kHri, "campaign --runs 1 --duration 1 --trigger 0.1", "--trigger"},
           {kHri, "run --bus loopback --fast --duration nan", "--duration"},
           {kHri, "campaign --runs 1 --duration nan", "--duration"},
           {kHri, "experiment1 --duration nan --out " + out, "--duration"},
           {kHri, "qp solve " + corpus("qp-1e400.json"), "qp-1e400.json: not valid JSON"},
           {kHri, "qp solve " + corpus("qp-huge-n.json"),
            "key 'n': expected an integer in 0..2000"},
           {kHri, "qp solve " + corpus("qp-large-n-short-arrays.json"),
            "key 'H': expected 4000000 numbers, got 1"},
           {kHri, "sim --duration 1 --weights " + corpus("weights-huge-uncertainty.txt"),
            "weights-huge-uncertainty.txt:2: tensor 'uncertainty.lstm' has shape 1x100000000, "
            "expected 1xN with N <= 20"},
           {kHri, "sim --duration 1 --weights " + corpus("weights-huge-tensor.txt"),
            "'enc0.wx' has shape 100000x100000, expected 96x3"},
           {kHri, "sim --duration 1 --dump-qp " + corpus("qp-1e400.json"),
            "--dump-qp " + corpus("qp-1e400.json") + ": a file of that name exists"},
           {HRI_BOUND, "--horizon-s nan", "--horizon-s"},
       }) {
    expectBadInput(c);
  }
}

// Why 3: NaN passed the range checks. Every numeric flag of every program, given "nan".
TEST(BadInput, NanIsRefusedByEveryNumericFlag) {
  const std::string qp = std::string(HRI_SOURCE_DIR) + "/tests/data/qp";
  const std::string out = scratch("scene");
  const std::vector<std::pair<std::string, std::vector<std::string>>> flags = {
      {"sim --duration 1", {"--duration", "--vmax", "--dmax"}},
      {"run --bus loopback --fast --duration 1",
       {"--lead-ms", "--wait-executor", "--plan-latency-ms", "--plan-latency-factor",
        "--duration"}},
      {"campaign --runs 1 --duration 1", {"--runs", "--duration", "--threads"}},
      {"experiment1 --out " + scratch("e1"), {"--duration"}},
      {"perceive --tum /nonexistent --calib /nonexistent",
       {"--max-median-mm", "--max-p95-mm", "--frames"}},
      {"qp solve " + qp, {"--tol"}},
      {"can-budget",
       {"--limit", "--plan-rate", "--rate", "--buses", "--drives", "--bitrate", "--data-bitrate",
        "--plan-steps", "--plan-copies"}},
      {"render-scene --out " + out, {"--correlated", "--frames", "--width", "--height"}},
      {"predict-eval", {"--rate", "--horizon-s"}},
      {"robot", {"--hand-radius", "--q"}},
  };
  for (const auto& [command, names] : flags) {
    for (const std::string& flag : names) {
      expectBadInput({kHri, command + " " + flag + " nan", flag});
    }
  }
  expectBadInput({kHri, "robot --hand nan,0,0", "--hand"});
  for (const std::string flag : {"--lr", "--lr-decay", "--rate", "--huber", "--baseline-gain",
                                 "--synthetic-max-speed", "--synthetic-noise", "--epochs"}) {
    expectBadInput({HRI_TRAIN, flag + " nan --out " + scratch("w.txt"), flag});
  }
  for (const std::string flag : {"--horizon-s", "--rate", "--knn", "--knn-stride"}) {
    expectBadInput({HRI_BOUND, flag + " nan", flag});
  }
#ifdef HRI_ARMSIM
  for (const std::string flag :
       {"--rate", "--duration", "--fault-at", "--silent-at", "--joints", "--rt-priority"}) {
    expectBadInput({HRI_ARMSIM, "--bus vcan-none " + flag + " nan", flag});
  }
  expectBadInput({HRI_ARMSIM, "--bus vcan-none --q0 nan 0 0 0 0 0 0", "--q0"});
  expectBadInput({HRI_ARMSIM, "--bus vcan-none --plant physics", "--plant"});
  expectBadInput(
      {HRI_ARMSIM, "--bus vcan-none --plant mujoco --drive-feedforward pd", "--drive-feedforward"});
#endif
#ifdef HRI_EXECUTOR
  for (const std::string flag : {"--rate", "--duration", "--rt-priority"}) {
    expectBadInput({HRI_EXECUTOR, "--host-bus a --arm-bus b " + flag + " nan", flag});
  }
#endif
#ifdef HRI_LOOPBACK
  for (const std::string flag : {"--rate", "--duration", "--rt-priority"}) {
    expectBadInput({HRI_LOOPBACK, flag + " nan", flag});
  }
#endif
}

// Why 4: nonsense that used to run silently.
TEST(BadInput, NonsenseFilesAreRefusedNamingFileLineOrKey) {
  for (const BadCase& c : std::vector<BadCase>{
           {kHri, "sim --duration 1 --scenario replay:" + corpus("replay-repeated-time.csv"),
            "replay-repeated-time.csv: line 4: time repeated"},
           {kHri, "sim --duration 1 --scenario replay:" + corpus("replay-decreasing-time.csv"),
            "replay-decreasing-time.csv: line 4"},
           {kHri, "perceive --tum /nonexistent --calib " + corpus("calibration-tiny-focal.yml"),
            "calibration-tiny-focal.yml: camera_matrix focal lengths fx, fy must be in [1, "
            "100000]"},
           {kHri, "perceive --tum /nonexistent --calib " + corpus("calibration-huge-focal.yml"),
            "calibration-huge-focal.yml: camera_matrix"},
           {kHri, "perceive --tum /nonexistent --calib " + corpus("calibration-nan-focal.yml"),
            "calibration-nan-focal.yml: camera_matrix has non-finite entries"},
           {kHri, "perceive --tum /nonexistent --calib " + corpus("calibration-skew.yml"),
            "calibration-skew.yml: camera_matrix skew (row 0, column 1) must be 0, got 2.5"},
           {kHri, "perceive --tum /nonexistent --calib " + corpus("calibration-garbage.yml"),
            "calibration-garbage.yml' is not a valid OpenCV FileStorage file (expected YAML"},
           {kHri, "perceive --tum /nonexistent --calib " + corpus("calibration-not-a-map.yml"),
            "calibration-not-a-map.yml' is not a valid OpenCV FileStorage file"},
           {kHri,
            "render-scene --out " + scratch("far") + " --trajectory " +
                corpus("trajectory-hand-1e150-m.csv"),
            "trajectory-hand-1e150-m.csv:2: the hand must be within 100 m"},
       }) {
    expectBadInput(c);
  }
#ifdef HRI_LOOPBACK
  expectBadInput({HRI_LOOPBACK, "--config " + corpus("executor-drives-on-executor-node.conf"),
                  "executor-drives-on-executor-node.conf: line 2: first_node = 10: drive nodes "
                  "10..16 would include the executor's node 0x10"});
#endif
#ifdef HRI_EXECUTOR
  expectBadInput(
      {HRI_EXECUTOR,
       "--host-bus a --arm-bus b --config " + corpus("executor-drives-on-executor-node.conf"),
       "would include the executor's node 0x10"});
#endif
}

// Output into a folder that does not exist: refused before the run (--log used to write nothing
// and pass).
TEST(BadInput, OutputIntoAMissingFolderIsRefusedBeforeTheRun) {
  const std::string missing = "/nonexistent-hri-folder/out";
  for (const BadCase& c : std::vector<BadCase>{
           {kHri, "sim --duration 1 --log " + missing + ".csv", "--log " + missing + ".csv"},
           {kHri, "sim --duration 1 --report " + missing + ".json", "--report"},
           {kHri, "sim --duration 1 --plot " + missing + ".png", "--plot"},
           {kHri, "sim --duration 1 --dump-qp " + missing + "/qp", "--dump-qp"},
           {kHri, "run --bus loopback --fast --duration 1 --log " + missing + ".log", "--log"},
           {kHri, "run --bus loopback --fast --duration 1 --report " + missing + ".json",
            "--report"},
           {kHri, "run --bus loopback --fast --duration 1 --trace " + missing + ".csv", "--trace"},
           {kHri, "campaign --runs 1 --duration 1 --report " + missing + ".json", "--report"},
           {kHri, "experiment1 --duration 1 --out " + missing + "/e1", "--out"},
       }) {
    expectBadInput(c);
  }
#ifdef HRI_LOOPBACK
  expectBadInput({HRI_LOOPBACK, "--duration 0.1 --log " + missing + ".log", "--log"});
#endif
}

// The behaviours file's [mapping] (no program loads a user's file yet: the loader directly).
TEST(BadInput, BehavioursMappingOutOfRangeNamesTheKey) {
  for (const char* name : {"negative", "zero", "nan", "inf"}) {
    const std::string path = corpus(std::string("behaviours-mapping-") + name + ".toml");
    std::string error;
    EXPECT_FALSE(hri::planning::parseBehaviours(readAll(path), path, error)) << name;
    EXPECT_NE(error.find(path + ": key 'mapping.d_safe_per_d_max' must be in (0, 10]"),
              std::string::npos)
        << error;
  }
}

}  // namespace
