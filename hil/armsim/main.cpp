#include "cli/guarded_main.hpp"
#include "hil/armsim/armsim_app.hpp"

int main(int argc, char** argv) {
  return hri::cli::guardedMain("hri-armsim",
                               [&] { return hri::armsim::runArmsimMain(argc, argv); });
}
