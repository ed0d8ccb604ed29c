#!/usr/bin/env bash
# Runs a check that must fail, and makes sure it failed for each of the reasons given.
#
#   expect-faults.sh TEXT... -- COMMAND ARGS...
#
# Exit 0 when COMMAND exits non-zero and its output holds every TEXT; 1 otherwise. A check that
# failed for some other reason (it could not start, it found a different fault) does not pass.
set -uo pipefail
texts=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do texts+=("$1"); shift; done
[ $# -ge 2 ] || { echo "usage: expect-faults.sh TEXT... -- COMMAND ARGS..." >&2; exit 2; }
shift
output="$("$@" 2>&1)"
status=$?
echo "$output"
echo "--- exit code: $status"
[ "$status" -ne 0 ] || { echo "FAIL: the check should have failed"; exit 1; }
for text in "${texts[@]}"; do
  grep -qF -- "$text" <<<"$output" || { echo "FAIL: the output should say: $text"; exit 1; }
done
echo "ok"
