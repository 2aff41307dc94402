#include "hil/armsim/armsim_app.hpp"

int main(int argc, char** argv) {
  return hri::armsim::runArmsimMain(argc, argv);
}
