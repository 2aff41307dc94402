#!/bin/sh
# The five vcan HIL scenarios: hri-executor, hri-armsim and `hri run` as separate processes on one
# real SocketCAN bus. POSIX sh (runs under busybox inside the VM, or directly on a Linux machine
# with vcan). Prints one "HIL <scenario> PASS|FAIL ..." line per scenario and "HIL-RESULT n/5".
#   BIN=dir-with-programs OUT=artefact-dir [IFACE=vcan0] [WEIGHTS=file] [RATE=250]
#   [CAMERA=recording-dir] sh hil_scenarios.sh
# Needs an existing, up interface (creating one needs root: modprobe vcan;
# ip link add dev vcan0 type vcan; ip link set vcan0 up).
set -u
BIN=${BIN:?set BIN to the folder holding hri, hri-executor, hri-armsim}
OUT=${OUT:-./hil-out}
IFACE=${IFACE:-vcan0}
RATE=${RATE:-250}          # executor / bus cycle (Hz)
ARMSIM_RATE=${ARMSIM_RATE:-1000}
# The drives start at the task's pick pose (host/sim defaultSimConfig), where hri sim starts too.
HB_MS=${HB_MS:-300}         # executor's heartbeat consumer time (drives produce every 100 ms)
WAIT_S=${WAIT_S:-20}        # how long hri run waits for the executor and the drives
LEAD_MS=${LEAD_MS:-40}      # plans start this long after their planning deadline
NOMINAL_S=${NOMINAL_S:-10}  # host run length of scenarios 1 and 4
WEIGHTS=${WEIGHTS:-}
ONLY=${ONLY:-}              # run only this scenario (1..5)
# Scenario 5: a recording made by `hri render-scene` (TUM layout, calibration.yml, ground truth)
CAMERA=${CAMERA:-}
CAMERA_S=${CAMERA_S:-12}    # host run length of scenario 5
CAMERA_LEAD_MS=${CAMERA_LEAD_MS:-$LEAD_MS}  # scenario 5 perceives every frame on the host's CPU
mkdir -p "$OUT"
printf 'rate_hz = %s\nheartbeat_consumer_ms = %s\n' "$RATE" "$HB_MS" > "$OUT/executor.conf"
passes=0
total=0
W=""
[ -n "$WEIGHTS" ] && W="--weights $WEIGHTS"

uptime_s() { cut -d' ' -f1 /proc/uptime; }

# start_bus NAME: candump log, drives, executor (executor after the drives: it expects their boot-up)
start_bus() {
  name=$1; shift
  candump -L "$IFACE" > "$OUT/$name.candump.log" 2>/dev/null &
  CANDUMP=$!
  "$BIN/hri-armsim" --bus "$IFACE" --rate "$ARMSIM_RATE" --rt-priority 70 \
    --q0 -0.7 0.25 0 -2.1 0 2.35 0.785 "$@" > "$OUT/$name.armsim.txt" 2>&1 &
  ARMSIM=$!
  sleep 0.3
  "$BIN/hri-executor" --host-bus "$IFACE" --arm-bus "$IFACE" --config "$OUT/executor.conf" \
    > "$OUT/$name.executor.txt" 2>&1 &
  EXECUTOR=$!
  sleep 1
}
stop_bus() {
  kill -TERM "$EXECUTOR" 2>/dev/null; wait "$EXECUTOR" 2>/dev/null
  kill -TERM "$ARMSIM" 2>/dev/null; wait "$ARMSIM" 2>/dev/null
  sleep 0.1
  kill -TERM "$CANDUMP" 2>/dev/null; wait "$CANDUMP" 2>/dev/null
}
# counter NAME FILE: value of "NAME v" on the executor's counters line
counter() { sed -n "s/.*hri-executor counters:.* $1 \([0-9-]*\).*/\1/p" "$2" | tail -1; }
json() { sed -n "s/.*\"$1\": \([^,]*\),*$/\1/p" "$2" | head -1; }
verdict() {  # verdict NAME OK MESSAGE
  total=$((total + 1))
  if [ "$2" = 1 ]; then passes=$((passes + 1)); echo "HIL $1 PASS $3"; else echo "HIL $1 FAIL $3"; fi
}
jitter() { sed -n 's/^hri-executor: \(cycles .*\)$/\1/p' "$1" | tail -1; }

scenario_nominal() {
  start_bus nominal
  "$BIN/hri" run --bus "$IFACE" --scenario intrusion --duration "$NOMINAL_S" --lead-ms "$LEAD_MS" --wait-executor "$WAIT_S" \
    $W --report "$OUT/nominal.report.json" --trace "$OUT/nominal.trace.csv" > "$OUT/nominal.host.txt" 2>&1
  code=$?
  stop_bus
  moves=$(json moves_completed "$OUT/nominal.report.json")
  coll=$(json collisions_while_moving "$OUT/nominal.report.json")
  acks=$(json plans_acknowledged "$OUT/nominal.report.json")
  clear=$(json min_clearance_m "$OUT/nominal.report.json")
  rej=$(counter rejected "$OUT/nominal.executor.txt")
  ok=0
  # Task progress is required (>= 2 moves): the slow-host stall of docs/hil.md is fixed.
  [ "$code" = 0 ] && [ "${coll:-1}" = 0 ] && [ "${acks:-0}" -ge 50 ] && [ "${moves:-0}" -ge 2 ] && ok=1
  verdict nominal $ok "host exit $code, moves ${moves:-?}, plans acknowledged ${acks:-?}, executor rejected ${rej:-?}, collisions while moving ${coll:-?}, min clearance ${clear:-?} m; executor $(jitter "$OUT/nominal.executor.txt")"
}

scenario_host_killed() {
  start_bus host-killed
  "$BIN/hri" run --bus "$IFACE" --scenario none --duration 60 --lead-ms "$LEAD_MS" --wait-executor "$WAIT_S" $W \
    > "$OUT/host-killed.host.txt" 2>&1 &
  HOST=$!
  i=0
  while ! grep -q "drives enabled, planning" "$OUT/host-killed.host.txt" && [ $i -lt 300 ]; do
    sleep 0.1; i=$((i + 1))
  done
  sleep 3.2
  t_kill=$(uptime_s)
  kill -KILL "$HOST"
  wait "$HOST" 2>/dev/null
  sleep 3
  stop_bus
  t_end=$(uptime_s)
  f="$OUT/host-killed.armsim.txt"
  last=$(sed -n 's/.*last moving .* at monotonic \([0-9.]*\) s, now \([0-9.]*\) s/\1 \2/p' "$f")
  maxqd=$(sed -n 's/.*max |qd| \([0-9.e+-]*\) rad\/s.*/\1/p' "$f")
  # Seconds from the kill to the arm's last motion (clock offsets cancel: armsim's "now" ~ t_end).
  # Seconds from the kill to the arm's last motion. armsim prints monotonic times; its final "now"
  # is read at t_end (uptime clock), which cancels the offset between the two clocks.
  after=$(echo "$last $t_kill $t_end" | awk 'NF == 4 { printf "%.2f", $1 - ($3 + $2 - $4) }')
  loss=$(counter plan_loss "$OUT/host-killed.executor.txt")
  ok=0
  # The last plan may have been sent just before the kill: it starts `lead` later and lasts 1.0 s;
  # then the drives' velocity servo settles. 0.45 s covers that plus the emulated VM's scheduling
  # (wake-up latency max 25-190 ms under load): observed 1.22-1.31 s with lead 80 ms.
  limit=$(awk -v l="$LEAD_MS" 'BEGIN { printf "%.2f", 1.45 + l / 1000 }')
  awk -v a="$after" -v q="${maxqd:-1}" -v l="$limit" 'BEGIN { exit !(a != "" && a <= l && q < 1e-3) }' && ok=1
  verdict host-killed $ok "arm last moved ${after:-?} s after SIGKILL (limit ${limit} s: 1.0 s plan + lead + servo and VM scheduling), final max |qd| ${maxqd:-?} rad/s, executor plan-loss events ${loss:-?}"
}

scenario_drive_silent() {
  start_bus drive-silent --silent-joint 3 --silent-at 6
  "$BIN/hri" run --bus "$IFACE" --scenario none --duration 8 --lead-ms "$LEAD_MS" --wait-executor "$WAIT_S" $W \
    > "$OUT/drive-silent.host.txt" 2>&1
  stop_bus
  e="$OUT/drive-silent.executor.txt"
  hb=$(counter heartbeat_losses "$e")
  qs=$(counter quick_stop "$e")
  states=$(sed -n 's/.*states \(.*\)$/\1/p' "$OUT/drive-silent.armsim.txt")
  maxqd=$(sed -n 's/.*max |qd| \([0-9.e+-]*\) rad\/s.*/\1/p' "$OUT/drive-silent.armsim.txt")
  ok=0
  if [ "${hb:-0}" -ge 1 ] && [ "${qs:-0}" = 1 ] && ! echo "$states" | grep -q "Operation" &&
     awk -v q="${maxqd:-1}" 'BEGIN { exit !(q < 1e-3) }'; then ok=1; fi
  verdict drive-silent $ok "heartbeat losses ${hb:-?}, executor quick stop ${qs:-?}, drive states: ${states:-?}, final max |qd| ${maxqd:-?} rad/s"
}

scenario_injection() {
  start_bus injection
  "$BIN/hri" run --bus "$IFACE" --scenario intrusion --duration "$NOMINAL_S" --lead-ms "$LEAD_MS" --wait-executor "$WAIT_S" \
    $W --report "$OUT/injection.report.json" --trace "$OUT/injection.trace.csv" > "$OUT/injection.host.txt" 2>&1 &
  HOST=$!
  sleep 3
  # Corrupted plan frames (random data on the plan ids: CRC / counter / format errors), short
  # frames, a forged fault-reset command with a bad CRC, and foreign ids nobody uses.
  cangen "$IFACE" -I 4C0 -L 8 -D r -g 20 -n 100 &
  G1=$!
  cangen "$IFACE" -I 4C3 -L 8 -D r -g 25 -n 80 &
  G2=$!
  cangen "$IFACE" -I 5F0 -L r -D r -g 5 -n 400 &
  G3=$!
  i=0
  while [ $i -lt 20 ]; do
    cansend "$IFACE" 4C1#0102 ; cansend "$IFACE" 210#0000010000000000 ; cansend "$IFACE" 123#DEADBEEF
    sleep 0.1; i=$((i + 1))
  done
  wait "$G1" "$G2" "$G3"
  wait "$HOST"
  code=$?
  stop_bus
  e="$OUT/injection.executor.txt"
  crc=$(counter plan_crc_errors "$e")
  fmt=$(counter plan_format_errors "$e")
  rej=$(counter rejected "$e")
  rcv=$(counter plans_received "$e")
  acc=$(counter accepted "$e")
  moves=$(json moves_completed "$OUT/injection.report.json")
  coll=$(json collisions_while_moving "$OUT/injection.report.json")
  bad=$(( ${crc:-0} + ${fmt:-0} ))
  ok=0
  # Motion unaffected: the host's plans still get through (>= 90 % accepted; the rest is the
  # emulated VM's scheduling, as in the nominal run) and the task progresses without collision.
  [ "$code" = 0 ] && [ "$bad" -ge 100 ] && [ $((${acc:-0} * 10)) -ge $((${rcv:-1} * 9)) ] &&
    [ "${coll:-1}" = 0 ] && [ "${moves:-0}" -ge 2 ] && ok=1
  verdict injection $ok "host exit $code, injected frames rejected and counted: plan CRC ${crc:-?}, format ${fmt:-?}, payload $(counter plan_payload_errors "$e"); plans accepted ${acc:-?} of ${rcv:-?} (rejected ${rej:-?}), moves ${moves:-?}, collisions while moving ${coll:-?}"
}

scenario_camera() {
  [ -z "$CAMERA" ] && return  # run_vm.sh with HIL_CAMERA=0: no recording in the VM
  if [ ! -f "$CAMERA/calibration.yml" ]; then
    verdict camera 0 "no recording at $CAMERA (a folder made by hri render-scene)"
    return
  fi
  start_bus camera
  "$BIN/hri" run --bus "$IFACE" --camera "tum:$CAMERA" --calib "$CAMERA/calibration.yml" \
    --duration "$CAMERA_S" --lead-ms "$CAMERA_LEAD_MS" --wait-executor "$WAIT_S" $W \
    --report "$OUT/camera.report.json" --trace "$OUT/camera.trace.csv" > "$OUT/camera.host.txt" 2>&1
  code=$?
  stop_bus
  r="$OUT/camera.report.json"
  moves=$(json moves_completed "$r")
  coll=$(json collisions_while_moving "$r")
  rest=$(json at_rest_after_stop "$r")
  clear=$(json min_clearance_m "$r")
  samples=$(json clearance_samples "$r")
  ok=0
  # Against the recording's ground truth (clearance samples > 0: the truth was there).
  [ "${coll:-1}" = 0 ] && [ "${moves:-0}" -ge 2 ] && [ "${rest:-false}" = true ] &&
    [ "${samples:-0}" -gt 0 ] && ok=1
  verdict camera $ok "host exit $code, recording through perception: moves ${moves:-?}, collisions while moving ${coll:-?}, min clearance ${clear:-?} m over ${samples:-?} samples, at rest after the last plan ${rest:-?}, plans acknowledged $(json plans_acknowledged "$r"), executor rejected $(counter rejected "$OUT/camera.executor.txt")"
}

for s in 1 2 3 4 5; do
  [ -n "$ONLY" ] && [ "$ONLY" != "$s" ] && continue
  case $s in
    1) scenario_nominal ;;
    2) scenario_host_killed ;;
    3) scenario_drive_silent ;;
    4) scenario_injection ;;
    5) scenario_camera ;;
  esac
done
echo "HIL-RESULT $passes/$total"
[ "$passes" = "$total" ]
