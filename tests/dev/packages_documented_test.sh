#!/usr/bin/env bash
# Every package dev.sh installs is named in docs/dependencies.md (as `package`), and each group
# is non-empty: the list lives in dev.sh, the reasons in the doc.
#   packages_documented_test.sh SOURCE_DIR
set -euo pipefail
src=$1
fail=0
for g in host check cross hil; do
  [ -n "$(bash "$src/dev.sh" packages "$g")" ] || { echo "FAIL: group $g is empty"; fail=1; }
done
while read -r p; do
  grep -qF "\`$p\`" "$src/docs/dependencies.md" || { echo "FAIL: $p is not in docs/dependencies.md"; fail=1; }
done < <(bash "$src/dev.sh" packages)
exit $fail
