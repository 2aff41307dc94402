#include "hil/armsim/armsim_app.hpp"
#include "cli/guarded_main.hpp"

int main(int argc, char** argv) {
  return hri::cli::guardedMain("hri-armsim",
                               [&] { return hri::armsim::runArmsimMain(argc, argv); });
}
