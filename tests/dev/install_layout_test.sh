#!/usr/bin/env bash
# `cmake --install` of a build tree into a fresh prefix, then the installed programs run from
# another working directory with the data found next to them (<prefix>/share/hri-motion), and no
# source or build path is compiled into them.
#   install_layout_test.sh SOURCE_DIR BUILD_DIR WORK_DIR [strings]
# ("strings": also check the programs' strings; not for builds with debug info, which name the
# source files by design.)
set -euo pipefail
src=$1 build=$2 work=$3 check_strings=${4:-}
rm -rf "$work" && mkdir -p "$work/run"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
fail=0
for f in bin/hri bin/hri-executor bin/hri-train-predictor bin/hri-predictability-bound \
         share/hri-motion/weights/lstm_hand_predictor.txt share/hri-motion/urdf/panda.urdf \
         share/hri-motion/behaviours.toml share/hri-motion/human-assembly/LICENSE \
         share/hri-motion/executor.conf lib/systemd/system/hri-executor.service; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; fail=1; }
done
# No path of this checkout inside the programs (the build tree's data is found the same way).
for p in $([ "$check_strings" = strings ] && echo "$prefix"/bin/*); do
  for d in "$src" "$build"; do
    if strings "$p" | grep -qF "$d"; then
      echo "FAIL: $(basename "$p") contains $d:"; strings "$p" | grep -F "$d" | head -3; fail=1
    fi
  done
done
# Run from the installed files, elsewhere, with the build and source trees out of reach: the
# replay scenario reads the installed recording and the weights.
cd "$work/run"
unset HRI_DATA_DIR
"$prefix/bin/hri" behaviours >behaviours.txt || { echo "FAIL: hri behaviours"; fail=1; }
grep -q '^B4 ' behaviours.txt || { echo "FAIL: no B4 in:"; cat behaviours.txt; fail=1; }
if ! "$prefix/bin/hri" sim --behaviour B2 --scenario replay --duration 1 --report r.json >sim.txt 2>&1; then
  echo "FAIL: installed hri sim:"; cat sim.txt; fail=1
fi
grep -q '"scenario": "replay"' r.json 2>/dev/null || { echo "FAIL: no report"; fail=1; }
# Moving the data away must fail with the path it looked for (not find a source-tree copy).
mv "$prefix/share/hri-motion" "$prefix/share/moved"
if "$prefix/bin/hri" sim --behaviour B2 --scenario replay --duration 1 >nodata.txt 2>&1; then
  echo "FAIL: ran without its data"; fail=1
fi
grep -qF "$prefix/bin/../share/hri-motion" nodata.txt || grep -qF "$prefix/share/hri-motion" nodata.txt ||
  { echo "FAIL: the error does not name the data path:"; cat nodata.txt; fail=1; }
# HRI_DATA_DIR points elsewhere.
HRI_DATA_DIR="$prefix/share/moved" "$prefix/bin/hri" sim --behaviour B2 --scenario replay --duration 1 >env.txt 2>&1 ||
  { echo "FAIL: HRI_DATA_DIR not used:"; cat env.txt; fail=1; }
[ $fail -eq 0 ] && echo "installed layout OK: $(find "$prefix" -type f | wc -l) files"
exit $fail
