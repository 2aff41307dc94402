#include "ports/linux/loopback_app.hpp"

int main(int argc, char** argv) {
  return hri::firmware::linux_port::runLoopbackMain(argc, argv);
}
