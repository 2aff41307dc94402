#!/usr/bin/env bash
# hri-motion developer entry point: one script sets up a fresh Debian 12 machine and runs things.
#   ./dev.sh demo    host packages + the hri program + the main job: hri experiment1 (closed loop)
#   ./dev.sh test    all packages + every test stage: release (unit+bench smoke), ASan/UBSan, cross, HIL
#   ./dev.sh deps [GROUP...]   install package groups (default: all; needs root or sudo)
#   ./dev.sh fuzz    check group + the libFuzzer targets (clang), HRI_FUZZ_SECONDS (10) each (docs/benchmarks.md)
#   ./dev.sh packages [GROUP...]   print the packages of the groups, one per line
#   ./dev.sh cross   cross group + the cross stage alone (aarch64, armhf, cortex-m4f presets)
#   ./dev.sh hil     host+hil groups + the vcan hardware-in-the-loop scenarios in a qemu VM
#   ./dev.sh fuzz    check group + the libFuzzer targets (clang), HRI_FUZZ_SECONDS (10) each (docs/benchmarks.md)
#   ./dev.sh package host+cross groups + the .deb packages for amd64, arm64, armhf (docs/deployment.md)
# Output: one line per step; the full apt/dpkg, configure and build logs go to build/logs/.
set -euo pipefail
cd "$(dirname "$0")"

# The Debian packages, one per line: "group package". Adding a package is one line here and one
# row in docs/dependencies.md (ctest dev_sh_packages_documented checks that they agree).
#   host:  build and run the hri programs (./dev.sh demo); also what configuring the tree needs
#   check: test-only tools (fuzzer, formatting)
#   cross: cross compilers and emulators for the board presets
#   hil:   the qemu VM with a CAN-capable kernel
PACKAGE_TABLE='
host  build-essential
host  cmake
host  ninja-build
host  pkg-config
host  git
host  libeigen3-dev
host  libgtest-dev
host  libgmock-dev
host  libbenchmark-dev
host  libcli11-dev
host  nlohmann-json3-dev
host  libyaml-cpp-dev
host  libtomlplusplus-dev
host  zlib1g-dev
host  libccd-dev
host  liburdfdom-dev
host  libtinyxml2-dev
host  libopencv-dev
host  libopencv-contrib-dev
host  libopenni2-dev
host  libmujoco-dev
host  libegl-dev
host  libegl-mesa0
host  libgl1-mesa-dri
check clang
check libclang-rt-14-dev
check clang-format
cross g++-aarch64-linux-gnu
cross g++-arm-linux-gnueabihf
cross gcc-arm-none-eabi
cross libstdc++-arm-none-eabi-newlib
cross qemu-user
cross qemu-system-arm
hil   qemu-system-x86
hil   linux-image-amd64
hil   busybox-static
hil   can-utils
hil   cpio
host  libsqlite3-dev
host  libcpp-httplib-dev
host  python3-statsmodels
host  python3-matplotlib
check chromium
check slurm-wlm
check munge
check chromium-driver
'
ALL_GROUPS=(host check cross hil)
LOG_DIR=${HRI_LOG_DIR:-build/logs}

packages() {  # packages GROUP... -> one package per line
  local g
  for g in "$@"; do
    awk -v g="$g" '$1 == g { print $2 }' <<<"$PACKAGE_TABLE"
  done
}

# Root runs apt-get directly; a sudo user through sudo. The variable is passed as sudo's own
# VAR=value argument (sudo's env_reset would drop an exported one). Without a terminal, sudo -n
# fails instead of waiting for a password nobody can type.
as_root() {  # as_root VAR=value... command...
  if [ "$(id -u)" -eq 0 ]; then
    env "$@"
  elif [ -t 0 ]; then
    sudo "$@"
  else
    sudo -n "$@" || { echo "[deps] sudo needs a password and there is no terminal: run as root or with a terminal" >&2; return 2; }
  fi
}

# apt-get that can never prompt: no debconf questions, keep changed config files, stdin closed.
# --force-unsafe-io: dpkg skips its fsync before every rename while unpacking (as Debian's own
# container images do); on a busy disk that was most of the install time. The price is a re-run
# of the install after a power cut in the middle of it.
apt_quiet() {  # apt_quiet LOG apt-get-args...
  local log=$1
  shift
  as_root DEBIAN_FRONTEND=noninteractive apt-get -y -q -o Dpkg::Options::=--force-confold \
    -o Dpkg::Options::=--force-confdef -o Dpkg::Options::=--force-unsafe-io "$@" </dev/null \
    >>"$log" 2>&1
}

deps() {  # deps GROUP...
  local groups=("$@") missing=() p t log
  [ ${#groups[@]} -gt 0 ] || groups=("${ALL_GROUPS[@]}")
  mapfile -t wanted < <(packages "${groups[@]}")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "[deps] ${groups[*]}: all ${#wanted[@]} packages present"
    return
  fi
  mkdir -p "$LOG_DIR"
  log=$LOG_DIR/apt-$(IFS=-; echo "${groups[*]}").log
  : >"$log"
  t=$SECONDS
  echo "[deps] ${groups[*]}: installing ${#missing[@]} of ${#wanted[@]} packages (log: $log)"
  if ! apt_quiet "$log" update || ! apt_quiet "$log" install --no-install-recommends "${missing[@]}"; then
    echo "[deps] FAILED after $((SECONDS - t)) s; last lines of $log:" >&2
    tail -n 20 "$log" >&2
    return 1
  fi
  local n
  n=$(grep -c '^Setting up ' "$log" || true)
  echo "[deps] ${groups[*]}: ${#missing[@]} packages ($n with dependencies) in $((SECONDS - t)) s"
}

# A logged step: one line before, one after (with the time), the log's tail on failure. While a
# long step runs, ninja's latest "[done/total]" progress is printed every 60 s.
step() {  # step NAME LOGFILE command...
  local name=$1 log=$2 t=$SECONDS pid rc=0 last=""
  shift 2
  mkdir -p "$(dirname "$log")"
  echo "[$name] ... (log: $log)"
  "$@" >"$log" 2>&1 </dev/null &
  pid=$!
  while ! wait_for "$pid" 60; do
    last=$(grep -o '^\[[0-9]*/[0-9]*\]' "$log" | tail -n 1 || true)
    [ -z "$last" ] || echo "[$name] $last after $((SECONDS - t)) s"
  done
  wait "$pid" || rc=$?
  if [ $rc -ne 0 ]; then
    echo "[$name] FAILED (exit $rc) after $((SECONDS - t)) s; last lines of $log:" >&2
    tail -n 40 "$log" >&2
    return $rc
  fi
  echo "[$name] done in $((SECONDS - t)) s"
}
wait_for() {  # wait_for PID SECONDS: 0 when the process ended within SECONDS
  local i
  for ((i = 0; i < $2; i++)); do
    kill -0 "$1" 2>/dev/null || return 0
    sleep 1
  done
  ! kill -0 "$1" 2>/dev/null
}

configure() {  # configure PRESET [cmake args...]
  local p=$1
  shift
  step "configure $p" "$LOG_DIR/configure-$p.log" cmake --preset "$p" "$@"
}
build() {  # build BUILD_DIR [targets...]
  local dir=$1 name
  shift
  name=$(basename "$dir")
  local args=()
  [ $# -eq 0 ] || args=(--target "$@")
  step "build $name${1:+ ($*)}" "$LOG_DIR/build-$name.log" cmake --build "$dir" -j2 "${args[@]}"
}

demo() {
  deps host
  configure release
  build build/release hri
  # The main job: the paper's Experiment 1 in the built-in closed loop (simulated Panda and human).
  # hri creates the last folder of --out only (a mistyped deeper path is refused), so out/ first:
  # a fresh clone has none.
  mkdir -p out
  ./build/release/bin/hri experiment1 --out out/experiment1
}

# Cross builds (toolchains/, docs/deployment.md): common/, firmware/ and their tests for aarch64
# and armhf Linux (ctest through qemu-user) and the Cortex-M4F test image (qemu-system-arm).
cross() {
  local p t
  for p in aarch64 armhf cortex-m4f; do
    t=$SECONDS
    configure "$p"
    build "build/$p"
    ctest --preset "$p" --progress
    echo "[cross] $p: configure + build + test in $((SECONDS - t)) s"
  done
}

# vcan HIL: the real programs on a real SocketCAN bus inside a qemu VM (ctest label hil).
hil() {
  local t0=$SECONDS
  configure release -DHRI_BUILD_HIL=ON
  build build/release hri hri-executor hri-armsim
  local rc=0 results=build/release/hil-artifacts/results.txt
  ctest --test-dir build/release -L hil --output-on-failure || rc=$?
  # One line per scenario (moves, clearance, wake-up latency, rejected frames), pass or fail.
  if [ -f "$results" ]; then sed 's/^/[hil] /' "$results"; fi
  [ $rc -eq 0 ] || { echo "[hil] FAILED; artefacts in build/release/hil-artifacts" >&2; return $rc; }
  echo "[hil] passed in $((SECONDS - t0)) s; artefacts in build/release/hil-artifacts"
}

# The .deb packages: amd64 from the release tree (everything), arm64 and armhf from the cross
# trees (hri-executor and its unit). docs/deployment.md says what each one holds.
package() {
  local p
  configure release
  build build/release
  for p in aarch64 armhf; do
    configure "$p"
    build "build/$p"
  done
  mkdir -p build/packages
  for p in release aarch64 armhf; do
    step "cpack $p" "$LOG_DIR/cpack-$p.log" cpack --config "build/$p/CPackConfig.cmake" -B build/packages
  done
  ls -1 build/packages/*.deb
}

# libFuzzer targets for every decoder and file parser (tests/fuzz, clang + ASan + UBSan), a fixed
# budget each from the seed corpora; two at a time. Longer runs: docs/benchmarks.md "Fuzzing".
fuzz() {
  local t0=$SECONDS
  step "configure fuzz" "$LOG_DIR/configure-fuzz.log" env CC=clang CXX=clang++ \
    cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DHRI_BUILD_FUZZERS=ON -DHRI_BUILD_BENCHMARKS=OFF -DHRI_FUZZ_SECONDS="${HRI_FUZZ_SECONDS:-10}"
  build build/fuzz hri_fuzzers
  ctest --test-dir build/fuzz -L fuzz -j2 --output-on-failure --progress
  echo "[fuzz] passed in $((SECONDS - t0)) s"
}

test_all() {
  deps
  local t0=$SECONDS
  echo "=== stage 1/4: release build, unit tests and benchmark smoke runs ==="
  configure release
  build build/release
  ctest --preset release --progress
  echo "=== stage 2/4: AddressSanitizer + UndefinedBehaviorSanitizer ==="
  configure asan
  build build/asan
  ctest --preset asan --progress
  echo "=== stage 2b/4: fuzzing: libFuzzer targets of every decoder and parser, ${HRI_FUZZ_SECONDS:-10} s each ==="
  fuzz
  echo "=== stage 3/4: cross builds (aarch64, armhf via qemu-user; Cortex-M4F on qemu-system-arm) ==="
  cross
  echo "=== stage 4/4: vcan hardware-in-the-loop (qemu VM) ==="
  hil
  echo "=== all test stages passed in $((SECONDS - t0)) s ==="
}

case "${1:-}" in
  deps) shift && deps "$@" ;;
  packages) shift && if [ $# -eq 0 ]; then packages "${ALL_GROUPS[@]}"; else packages "$@"; fi ;;
  demo) demo ;;
  test) test_all ;;
  cross) deps cross && cross ;;
  hil) deps host hil && hil ;;
  package) deps host cross && package ;;
  fuzz) deps host check && fuzz ;;
  *) echo "usage: $0 demo|test|deps [GROUP...]|packages [GROUP...]|cross|hil|fuzz|package" >&2; exit 2 ;;
esac
