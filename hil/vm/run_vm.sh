#!/usr/bin/env bash
# vcan hardware-in-the-loop runner: packs hri, hri-executor, hri-armsim (with their shared
# libraries and the dynamic loader), busybox, can-utils, the four CAN kernel modules and a small
# camera recording (rendered here by `hri render-scene`) into an initramfs, boots Debian's kernel in qemu-system-x86_64 (software emulation is enough; KVM is used
# when /dev/kvm is usable), runs hil_scenarios.sh on a real vcan0 inside, and copies the results
# and the candump logs out (a gzipped tar printed as base64 on the serial console).
#   hil/vm/run_vm.sh BIN_DIR OUT_DIR [scenario-number]
# Output: OUT_DIR/console.txt, OUT_DIR/results.txt (the HIL lines), OUT_DIR/artifacts/*.
# Exit 0 when every scenario passed. Needs no root (the VM is the root).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
bin=${1:?usage: run_vm.sh BIN_DIR OUT_DIR [scenario]}
out=${2:?usage: run_vm.sh BIN_DIR OUT_DIR [scenario]}
only=${3:-}
bin=$(cd "$bin" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
timeout_s=${HIL_TIMEOUT:-480}

# The installed Debian kernel that has its CAN modules (not necessarily the running kernel).
kver=""
for d in /lib/modules/*; do
  v=$(basename "$d")
  if [ -f "/boot/vmlinuz-$v" ] && [ -f "$d/kernel/drivers/net/can/vcan.ko" ]; then kver=$v; fi
done
if [ -z "$kver" ]; then
  echo "run_vm.sh: no /boot/vmlinuz-<v> with /lib/modules/<v>/kernel/drivers/net/can/vcan.ko;" \
       "install linux-image-amd64 (not the -cloud- flavour)" >&2
  exit 2
fi
for tool in qemu-system-x86_64 cpio gzip candump cansend cangen; do
  command -v "$tool" >/dev/null || { echo "run_vm.sh: $tool not found (see docs/hil.md)" >&2; exit 2; }
done
[ -x /bin/busybox ] || { echo "run_vm.sh: /bin/busybox missing (busybox-static)" >&2; exit 2; }
for p in hri hri-executor hri-armsim; do
  [ -x "$bin/$p" ] || { echo "run_vm.sh: $bin/$p not built" >&2; exit 2; }
done

root="$out/initramfs"
rm -rf "$root"
mkdir -p "$root"/{bin,proc,sys,dev,tmp,data,opt/hri/bin,lib/modules}
cp /bin/busybox "$root/bin/"
m=/lib/modules/$kver/kernel
cp "$m/net/can/can.ko" "$m/net/can/can-raw.ko" "$m/drivers/net/can/dev/can-dev.ko" \
   "$m/drivers/net/can/vcan.ko" "$root/lib/modules/"
copy_with_libs() {  # program -> dest dir, and every library ldd names at its own path
  cp -L "$1" "$2/"
  ldd "$1" | awk '/=> \// { print $3 } /^[ \t]*\// { print $1 }' | while read -r lib; do
    mkdir -p "$root$(dirname "$lib")"
    [ -e "$root$lib" ] || cp -L "$lib" "$root$lib"
  done
}
for p in hri hri-executor hri-armsim; do copy_with_libs "$bin/$p" "$root/opt/hri/bin"; done
for p in candump cansend cangen; do copy_with_libs "$(command -v $p)" "$root/bin"; done
cp "$src/host/prediction/weights/lstm_hand_predictor.txt" "$root/data/"
# The programs find their data at <bin>/../share/hri-motion (host/config/data_dir.hpp): the build
# tree's copy, without the recordings the scenarios do not replay.
mkdir -p "$root/opt/hri/share"
cp -r "$bin/../share/hri-motion" "$root/opt/hri/share/"
rm -rf "$root/opt/hri/share/hri-motion/human-assembly"
cp "$here/hil_scenarios.sh" "$root/opt/hri/"
# Scenario 5 (camera): a hand crossing in front of the arm's path, rendered small (the emulated
# CPU perceives every frame ~100x slower than this machine; a 640x480 recording would also make
# the initramfs 40-160 MB). Its ground truth is what the safety figures are measured against.
camera_env=""
if [ "${HIL_CAMERA:-1}" = 1 ]; then  # HIL_CAMERA=0 leaves scenario 5 out
  cam_w=${HIL_CAMERA_WIDTH:-160}
  cam_h=${HIL_CAMERA_HEIGHT:-120}
  cam_every=${HIL_CAMERA_EVERY:-3}  # every 3rd row of the 30 Hz path: a 10 Hz camera
  t0=$SECONDS
  awk -v k="$cam_every" 'NR == 1 || (NR - 2) % k == 0' \
    "$src/tests/data/camera-crossing/hand_path.csv" > "$out/camera_path.csv"
  "$bin/hri" render-scene --out "$root/data/camera" --width "$cam_w" --height "$cam_h" \
    --trajectory "$out/camera_path.csv" > "$out/render-scene.txt" 2>&1 ||
    { echo "run_vm.sh: hri render-scene failed (see $out/render-scene.txt)" >&2; exit 1; }
  echo "run_vm.sh: camera recording ${cam_w}x${cam_h}, $(du -sh "$root/data/camera" | cut -f1) in $((SECONDS - t0)) s"
  camera_env="CAMERA=/data/camera"
fi
cat > "$root/init" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin:/opt/hri/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mount -t tmpfs tmp /tmp
for mod in can can-raw can-dev vcan; do insmod /lib/modules/$mod.ko || echo "HIL insmod $mod FAIL"; done
ip link add dev vcan0 type vcan && ip link set vcan0 up
echo "HIL-VM up: $(uname -r), $(nproc) CPUs"
cd /tmp
BIN=/opt/hri/bin OUT=/tmp/hil-out WEIGHTS=/data/lstm_hand_predictor.txt sh /opt/hri/hil_scenarios.sh
echo "HIL-EXIT $?"
echo "=== HIL-ARTIFACTS-BEGIN ==="
tar -c -C /tmp/hil-out . | gzip | base64
echo "=== HIL-ARTIFACTS-END ==="
poweroff -f
INIT
chmod +x "$root/init"
t0=$SECONDS
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) > "$out/initrd.gz"
echo "run_vm.sh: kernel $kver, initramfs $(du -h "$out/initrd.gz" | cut -f1) in $((SECONDS - t0)) s"
rm -rf "$root"

# Software emulation by default: the rates and timeouts below are set for it, and on some hosts
# /dev/kvm exists but a nested KVM guest hangs before its first console line (seen 2026-12-17:
# 480 s of silence with -accel kvm, a normal boot with tcg). HIL_ACCEL=kvm opts in.
accel=(-accel "${HIL_ACCEL:-tcg}")
append="console=ttyS0 quiet panic=-1 no_timer_check"
[ -n "$only" ] && append="$append ONLY=$only"
# Rates for software emulation (docs/hil.md): the executor at 100 Hz, drives polled at 250 Hz, a
# 1 s heartbeat consumer time, 20 s host runs (the emulated CPU plans ~100x slower than this
# machine). Override with HIL_RATE / HIL_ARMSIM_RATE / HIL_HB_MS / HIL_NOMINAL_S.
append="$append RATE=${HIL_RATE:-100} ARMSIM_RATE=${HIL_ARMSIM_RATE:-250} HB_MS=${HIL_HB_MS:-1000}"
append="$append NOMINAL_S=${HIL_NOMINAL_S:-20} LEAD_MS=${HIL_LEAD_MS:-80} CAMERA_S=${HIL_CAMERA_S:-12} CAMERA_LEAD_MS=${HIL_CAMERA_LEAD_MS:-90} $camera_env"
t0=$SECONDS
set +e
timeout "$timeout_s" qemu-system-x86_64 "${accel[@]}" -cpu max -m 2048 -smp 2 -nographic \
  -no-reboot -kernel "/boot/vmlinuz-$kver" -initrd "$out/initrd.gz" -append "$append" \
  </dev/null > "$out/console.txt" 2>&1
qemu_code=$?
set -e
echo "run_vm.sh: VM ran $((SECONDS - t0)) s (qemu exit $qemu_code)"
tr -d '\r' < "$out/console.txt" > "$out/console.clean"
mv "$out/console.clean" "$out/console.txt"
grep -E '^HIL' "$out/console.txt" > "$out/results.txt" || true
cat "$out/results.txt"
rm -rf "$out/artifacts"
mkdir -p "$out/artifacts"
sed -n '/^=== HIL-ARTIFACTS-BEGIN ===$/,/^=== HIL-ARTIFACTS-END ===$/p' "$out/console.txt" |
  sed '1d;$d' | base64 -d 2>/dev/null | tar -xz -C "$out/artifacts" 2>/dev/null ||
  echo "run_vm.sh: could not unpack the artefacts from the console"
sed -i '/^=== HIL-ARTIFACTS-BEGIN ===$/,/^=== HIL-ARTIFACTS-END ===$/d' "$out/console.txt"
rm -f "$out/initrd.gz"
if [ "$qemu_code" = 124 ]; then echo "run_vm.sh: the VM timed out after $timeout_s s" >&2; exit 1; fi
grep -q '^HIL-EXIT 0$' "$out/results.txt"
