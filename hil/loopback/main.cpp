#include "hil/loopback/loopback_app.hpp"

int main(int argc, char** argv) {
  return hri::hil::runLoopbackMain(argc, argv);
}
