# Cross build for 64-bit Arm embedded Linux boards (Debian g++-aarch64-linux-gnu), tests run by
# qemu-user. Use through the `aarch64` preset: it builds common/, firmware/ and their tests only.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(HRI_TRIPLE aarch64-linux-gnu)

set(CMAKE_C_COMPILER ${HRI_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${HRI_TRIPLE}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${HRI_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR "qemu-aarch64;-L;/usr/${HRI_TRIPLE}")

# Eigen and CLI11 are header-only and architecture-independent: the build machine's Debian
# headers serve every target (there is no libeigen3-dev:arm64 in the sysroot).
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3Config.cmake of the build machine")
set(CLI11_DIR /usr/share/cmake/CLI11 CACHE PATH "CLI11Config.cmake of the build machine")
