#include "firmware/ports/linux/executor_app.hpp"

int main(int argc, char** argv) {
  return hri::firmware::linux_port::runExecutorMain(argc, argv);
}
