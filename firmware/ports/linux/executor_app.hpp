#pragma once
// hri-executor as a library entry point (tests call it in-process):
//   hri-executor --host-bus IF --arm-bus IF [--rate HZ] [--config FILE] [--fd] [--duration S]
//                [--rt-priority P] [--no-mlock]
// Runs the ExecutorNode against SocketCAN interfaces (the same one may serve both). Returns 0 ok,
// 1 failure (e.g. no such interface), 2 bad input (flags, config file). The program uses no heap
// in our code, at start-up included (own flag parser, fixed buffers; the link check
// hri_executor_no_heap_symbols reads the executable). The in-process loopback mode, which needs
// the heap-using harness, is the separate program hri-executor-loopback (hil/loopback/).
namespace hri::firmware::linux_port {

int runExecutorMain(int argc, char** argv);

}  // namespace hri::firmware::linux_port
