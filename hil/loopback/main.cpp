#include "hil/loopback/loopback_app.hpp"
#include "cli/guarded_main.hpp"

int main(int argc, char** argv) {
  return hri::cli::guardedMain("hri-executor-loopback",
                               [&] { return hri::hil::runLoopbackMain(argc, argv); });
}
