#pragma once
// hri-executor as a library entry point (tests call it in-process):
//   hri-executor --host-bus IF --arm-bus IF [--rate HZ] [--config FILE] [--fd] [--duration S]
//   hri-executor --bus loopback [--rate HZ] [--duration S] [--log FILE]
// SocketCAN mode runs the ExecutorNode against real interfaces (the same one may serve both);
// loopback mode runs it in real time against in-process simulated drives and the scripted
// planner, and prints the loop's jitter. Returns 0 ok, 1 failure, 2 bad input.
namespace hri::firmware::linux_port {

int runExecutorMain(int argc, char** argv);

}  // namespace hri::firmware::linux_port
