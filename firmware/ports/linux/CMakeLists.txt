# Linux port: SocketCAN, RT loop, hri-executor.
