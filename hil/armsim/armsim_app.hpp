#pragma once
// hri-armsim --bus IF [--plant ideal|mujoco] [--joints 7] [--rate HZ] [--duration S]
// [--fault-joint J --fault-at S]:
// simulated CiA 402 drives on a SocketCAN interface. Returns 0 ok, 1 failure, 2 bad input.
namespace hri::armsim {

int runArmsimMain(int argc, char** argv);

}  // namespace hri::armsim
