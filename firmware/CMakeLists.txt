# firmware/: the joint-velocity executor (portable core) and its ports.
