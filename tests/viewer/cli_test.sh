#!/usr/bin/env bash
# vmsim-viewer's command line: --help, exit code 2 for a bad option, 1 with file:line:key for a
# bad config file (checked before any window or DDS is opened, so no display is needed).
# Usage: cli_test.sh VIEWER WORK_DIR
set -uo pipefail
viewer=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

out=$("$viewer" --help 2>&1); rc=$?
[ $rc -eq 0 ] || fail "--help exited $rc"
for opt in --domain --interface --screenshot --frames --after --headless-fail-if-no-data --config; do
  grep -q -- "$opt" <<<"$out" || fail "--help does not list $opt"
done

out=$("$viewer" --fps 0 2>&1); rc=$?
[ $rc -eq 2 ] || fail "--fps 0 exited $rc, want 2: $out"
grep -q -- "--fps" <<<"$out" || fail "the message does not name --fps: $out"

printf 'plots:\n  - title: A\n    series:\n      - {signal: a, colr: red}\n' > bad.yaml
out=$("$viewer" --config bad.yaml 2>&1); rc=$?
[ $rc -eq 1 ] || fail "a bad config exited $rc, want 1: $out"
grep -q "bad.yaml:4:" <<<"$out" || fail "the message does not name file and line: $out"
grep -q "colr" <<<"$out" || fail "the message does not name the key: $out"
echo "OK: $out"
