#!/usr/bin/env bash
# ./dev.sh deps as a sudo user without a terminal, against fake id/sudo/dpkg-query/apt-get that
# record what apt-get received: DEBIAN_FRONTEND must survive sudo's env_reset, dpkg must be told
# to keep config files, and stdin must not be a terminal or a pipe someone could write into.
#   apt_never_prompts_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work/bin"
fake() { printf '#!/bin/bash\n%s\n' "$2" >"$work/bin/$1" && chmod +x "$work/bin/$1"; }
fake id 'echo 1000'
fake dpkg-query 'exit 1'  # nothing installed
# sudo with env_reset: only VAR=value arguments and PATH reach the command.
fake sudo 'vars=(PATH="$PATH"); [ "$1" = -n ] && shift; while [[ "$1" == *=* ]]; do vars+=("$1"); shift; done; exec env -i "${vars[@]}" "$@"'
fake apt-get "{ echo \"args: \$*\"; echo \"frontend: \${DEBIAN_FRONTEND:-unset}\"; \
  [ -t 0 ] && echo 'stdin: terminal' || { [ -p /dev/stdin ] && echo 'stdin: pipe' || echo \"stdin: \$(readlink /proc/self/fd/0)\"; }; } >> '$work/apt-calls.txt'; echo 'Setting up fake (1.0) ...'"
export DEBIAN_FRONTEND=readline  # what a user's shell may have; must not be what apt-get sees
PATH="$work/bin:$PATH" HRI_LOG_DIR="$work/logs" bash "$src/dev.sh" deps host </dev/null >"$work/out.txt" 2>&1
cat "$work/apt-calls.txt"
fail=0
check() { grep -q -- "$1" "$work/apt-calls.txt" || { echo "FAIL: apt-get never saw: $1"; fail=1; }; }
check 'frontend: noninteractive'
check 'Dpkg::Options::=--force-confold'
check 'stdin: /dev/null'
check 'install --no-install-recommends build-essential'
if grep -q 'frontend: readline\|frontend: unset\|stdin: terminal\|stdin: pipe' "$work/apt-calls.txt"; then
  echo "FAIL: an apt-get call could prompt"; fail=1
fi
# The console gets the progress lines only; apt's output is in the log.
lines=$(wc -l <"$work/out.txt")
[ "$lines" -le 3 ] || { echo "FAIL: $lines console lines:"; cat "$work/out.txt"; fail=1; }
grep -q 'Setting up fake' "$work/logs/apt-host.log" || { echo "FAIL: apt output not in the log"; fail=1; }
exit $fail
