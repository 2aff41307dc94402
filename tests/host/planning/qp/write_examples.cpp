// Writes the example QPs shipped in tests/data/qp: a closed-loop MPC-shaped sequence (n = 70) and a
// few separating-plane problems. Usage: qp_write_examples OUT_DIR
#include <cstdio>
#include <filesystem>
#include <random>

#include "planning/qp/active_set_solver.hpp"
#include "planning/qp/qp_file.hpp"
#include "support/qp_generators.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: qp_write_examples OUT_DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out = argv[1];
  fs::create_directories(out / "mpc-n70");
  fs::create_directories(out / "plane");
  hri::test::MpcShapedSequence seq({.horizon = 10, .vertices = 6, .seed = 21});
  hri::qp::ActiveSetSolver solver(seq.problem().n(), seq.problem().m());
  for (int i = 1; i <= 8; ++i) {
    const std::string err =
        hri::qp::writeQpFile((out / "mpc-n70" / hri::qp::qpFileName(i)).string(), seq.problem());
    if (!err.empty()) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    for (int skip = 0; skip < 5; ++skip) {  // five cycles apart: the hand has moved
      solver.solve(seq.problem().view(), hri::qp::WarmStart::kPrevious);
      seq.advance(Eigen::VectorXd(solver.x()));
    }
  }
  std::mt19937 rng(5);
  for (int i = 1; i <= 4; ++i) {
    hri::qp::writeQpFile((out / "plane" / hri::qp::qpFileName(i)).string(),
                         hri::test::makePlaneShapedQp(10, rng));
  }
  return 0;
}
