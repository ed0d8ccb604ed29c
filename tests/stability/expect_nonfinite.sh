#!/usr/bin/env bash
# A run that blows up must say so: expect_nonfinite.sh MODE PROGRAM ARGS...
#   MODE stop     the run stops at the step it went non-finite, prints "step N: the run went
#                 non-finite (...)", writes the PNG asked for (the last argument after --png) and
#                 exits 3
#   MODE run-on   with --allow-nonfinite: the same message, every step taken, exit 0
set -uo pipefail
mode="$1"; shift
out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT
output="$("$@" --png "$out/last.png" 2>&1)"; status=$?
echo "$output"
fail() { echo "FAIL: $*"; exit 1; }
grep -Eq '^[0-9a-z_]+: step [0-9]+: the run went non-finite \([0-9]+ values of ' <<<"$output" || fail "no 'step N: the run went non-finite (K values of FIELD ...)' line"
[ -s "$out/last.png" ] || fail "the PNG asked for was not written"
case "$mode" in
  stop)
    [ "$status" -eq 3 ] || fail "exit code $status, expected 3 (the run went non-finite)"
    grep -q 'stopped at step' <<<"$output" || fail "it did not say where it stopped" ;;
  run-on)
    [ "$status" -eq 0 ] || fail "exit code $status, expected 0 with --allow-nonfinite"
    ! grep -q 'stopped at step' <<<"$output" || fail "--allow-nonfinite should run on" ;;
  *) fail "mode must be stop or run-on" ;;
esac
echo "ok"
