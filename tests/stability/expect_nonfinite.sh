#!/usr/bin/env bash
# A run that blows up must say so: expect_nonfinite.sh MODE PROGRAM ARGS...
#   MODE stop     the run stops at the step it went non-finite, prints "step N: the run went
#                 non-finite (...)", writes the PNG asked for (the last argument after --png) and
#                 exits 3
#   MODE run-on   with --allow-nonfinite: the same message, once, every step taken, exit 0
# {out} in an argument stands for a scratch folder (for the other outputs a case asks for).
set -uo pipefail
mode="$1"; shift
out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT
args=(); for a in "$@"; do args+=("${a//\{out\}/$out}"); done  # {out}: the scratch folder
output="$("${args[@]}" --png "$out/last.png" 2>&1)"; status=$?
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
    ! grep -q 'stopped at step' <<<"$output" || fail "--allow-nonfinite should run on"
    [ "$(grep -c 'the run went non-finite' <<<"$output")" -eq 1 ] || fail "the blow-up should be said once, not every step" ;;
  *) fail "mode must be stop or run-on" ;;
esac
echo "ok"
