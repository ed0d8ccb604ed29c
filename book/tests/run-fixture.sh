#!/usr/bin/env bash
# Builds a one-page book from a fixture page and checks the outcome, for ctest (book/CMakeLists.txt).
#
#   run-fixture.sh BUILD_DIR FIXTURE.md pass TEXT...   the build succeeds and its page holds every TEXT
#                                                      (a TEXT written !TEXT: the page must not hold it)
#   run-fixture.sh BUILD_DIR FIXTURE.md fail TEXT      the build fails, says TEXT, and writes no book
#
# Checking the message, not just the exit code, makes sure the build failed for the reason the
# fixture is about, and not for some other problem in it.
set -uo pipefail

[ $# -ge 4 ] || { echo "usage: run-fixture.sh BUILD_DIR FIXTURE.md pass|fail TEXT..." >&2; exit 2; }
build="$1" fixture="$2" expect="$3"
shift 3
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/pages"
cp "$fixture" "$work/pages/99-fixture.md"

output="$("$here/../build.sh" "$build" --pages "$work/pages" --out "$work/book" 2>&1)"
status=$?
echo "$output"
echo "--- build.sh exit code: $status"

fail() { echo "FAIL: $*"; exit 1; }
case "$expect" in
  pass)
    [ "$status" -eq 0 ] || fail "the book should have built"
    page="$work/book/99-fixture.html"
    [ -f "$page" ] || fail "no $page"
    for text in "$@"; do
      if [[ "$text" == !* ]]; then
        if grep -qF -- "${text#!}" "$page"; then fail "the page should not contain: ${text#!}"; fi
      else
        grep -qF -- "$text" "$page" || fail "the page does not contain: $text"
      fi
    done
    if grep -qF '[listing' "$page"; then fail "a listing marker leaked into the page"; fi
    ;;
  fail)
    [ "$status" -ne 0 ] || fail "the book should NOT have built"
    grep -qF -- "$1" <<<"$output" || fail "the message should say: $1"
    [ ! -e "$work/book/index.html" ] || fail "a failed build left a book behind"
    ;;
  *) echo "expect must be pass or fail" >&2; exit 2 ;;
esac
echo "ok"
