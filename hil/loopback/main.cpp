#include "cli/guarded_main.hpp"
#include "hil/loopback/loopback_app.hpp"

int main(int argc, char** argv) {
  return hri::cli::guardedMain("hri-executor-loopback",
                               [&] { return hri::hil::runLoopbackMain(argc, argv); });
}
