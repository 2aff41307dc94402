#!/usr/bin/env bash
# hri-motion developer entry point: one script sets up a fresh Debian 12 machine and runs things.
#   ./dev.sh deps    install the Debian packages the project needs (needs root or sudo)
#   ./dev.sh demo    deps + release build + the main job: hri experiment1 (closed-loop simulation)
#   ./dev.sh test    deps + every test stage: release (unit+bench smoke), ASan/UBSan, cross, HIL
#   ./dev.sh cross   deps + the cross stage alone (aarch64, armhf, cortex-m4f presets)
#   ./dev.sh hil     deps + the vcan hardware-in-the-loop scenarios in a qemu VM (docs/hil.md)
#   ./dev.sh fuzz    deps + the libFuzzer targets (clang), HRI_FUZZ_SECONDS (10) each (docs/benchmarks.md)
set -euo pipefail
cd "$(dirname "$0")"

# One list for everything: host, firmware, cross builds and HIL. Keep it in sync with docs/dependencies.md.
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libtomlplusplus-dev
  libccd-dev liburdfdom-dev libtinyxml2-dev
  libopencv-dev libopencv-contrib-dev libopenni2-dev
  clang libclang-rt-14-dev clang-format
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib
  qemu-user qemu-system-arm
  qemu-system-x86 linux-image-amd64 busybox-static can-utils cpio
)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then echo "[deps] all ${#PACKAGES[@]} packages present"; return; fi
  echo "[deps] installing: ${missing[*]}"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

demo() {
  deps
  cmake --preset release >/dev/null
  cmake --build --preset release
  # The main job: the paper's Experiment 1 in the built-in closed loop (simulated Panda and human).
  ./build/release/bin/hri experiment1 --out out/experiment1
}

# Cross builds (toolchains/, docs/deployment.md): common/, firmware/ and their tests for aarch64
# and armhf Linux (ctest through qemu-user) and the Cortex-M4F test image (qemu-system-arm).
cross() {
  local p t
  for p in aarch64 armhf cortex-m4f; do
    t=$SECONDS
    cmake --preset "$p" >/dev/null
    cmake --build --preset "$p" -j2
    ctest --preset "$p"
    echo "[cross] $p: configure + build + test in $((SECONDS - t)) s"
  done
}

# vcan HIL: the real programs on a real SocketCAN bus inside a qemu VM (ctest label hil).
hil() {
  deps
  local t0=$SECONDS
  cmake --preset release -DHRI_BUILD_HIL=ON >/dev/null
  cmake --build build/release --target hri hri-executor hri-armsim
  ctest --test-dir build/release -L hil --output-on-failure
  echo "[hil] passed in $((SECONDS - t0)) s; artefacts in build/release/hil-artifacts"
}

# libFuzzer targets for every decoder and file parser (tests/fuzz, clang + ASan + UBSan), a fixed
# budget each from the seed corpora; two at a time. Longer runs: docs/benchmarks.md "Fuzzing".
fuzz() {
  local t0=$SECONDS
  CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DHRI_BUILD_FUZZERS=ON -DHRI_BUILD_BENCHMARKS=OFF \
    -DHRI_FUZZ_SECONDS="${HRI_FUZZ_SECONDS:-10}" >/dev/null
  cmake --build build/fuzz --target hri_fuzzers
  ctest --test-dir build/fuzz -L fuzz -j2 --output-on-failure
  echo "[fuzz] passed in $((SECONDS - t0)) s"
}

test_all() {
  deps
  local t0=$SECONDS
  echo "=== stage 1/4: release build, unit tests and benchmark smoke runs ==="
  cmake --workflow --preset release
  echo "=== stage 2/4: AddressSanitizer + UndefinedBehaviorSanitizer ==="
  cmake --workflow --preset asan
  echo "=== stage 2b/4: fuzzing: libFuzzer targets of every decoder and parser, ${HRI_FUZZ_SECONDS:-10} s each ==="
  fuzz
  echo "=== stage 3/4: cross builds (aarch64, armhf via qemu-user; Cortex-M4F on qemu-system-arm) ==="
  cross
  echo "=== stage 4/4: vcan hardware-in-the-loop (qemu VM) ==="
  hil
  echo "=== all test stages passed in $((SECONDS - t0)) s ==="
}

case "${1:-}" in
  deps) deps ;;
  demo) demo ;;
  test) test_all ;;
  cross) deps && cross ;;
  hil) hil ;;
  fuzz) deps && fuzz ;;
  *) echo "usage: $0 deps|demo|test|cross|hil|fuzz" >&2; exit 2 ;;
esac
