#pragma once
// hri-executor-loopback as a library entry point (tests call it in-process):
//   hri-executor-loopback [--rate HZ] [--config FILE] [--duration S] [--log FILE]
//                         [--rt-priority P] [--no-mlock]
// Runs the ExecutorNode in real time on the in-process loopback buses against the simulated
// drives and the scripted planner (harness::ClosedLoop), and prints the loop's jitter and the
// tracking error. A test and demonstration program: the harness allocates at start-up, which is
// why it lives in hil/ and is not part of hri-executor (firmware/, heap-free). It reuses the
// executor's Linux port (flags, config file, real-time loop). Returns 0 ok, 1 failure, 2 bad input.
namespace hri::hil {

int runLoopbackMain(int argc, char** argv);

}  // namespace hri::hil
