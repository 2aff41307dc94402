# hil/: CAN bus interface (loopback + SocketCAN), simulated CiA 402 drives, vcan VM runner.
