#!/usr/bin/env bash
# The fuzz ctests' driver (tests/fuzz/CMakeLists.txt, docs/fuzzing.md):
#   run_fuzzer.sh FUZZER SEED_CORPUS SECONDS FINDINGS_DIR [DICT]
# Fuzzes on a copy of the seed corpus in a temporary folder (the repository is never written to),
# after running every seed once (so a committed input of a past finding is replayed), for SECONDS,
# with a 5 s limit per input (a hang is a finding). libFuzzer's progress lines (cov:, ft:, exec/s)
# and final statistics go to the test log; a finding fails the test and its input is kept as
# FINDINGS_DIR/<fuzzer>-crash-... (and printed in base64 below).
set -euo pipefail
fuzzer=$1 seeds=$2 seconds=$3 findings=$4 dict=${5:-}
name=$(basename "$fuzzer")
[ -d "$seeds" ] && [ -n "$(ls -A "$seeds")" ] || { echo "FAIL: no seed corpus in $seeds"; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/vmsim-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$findings"
cp -R "$seeds"/. "$work/corpus/"
touch "$work/start"
args=(-max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 -print_pcs=0
      -artifact_prefix="$findings/$name-")
[ -z "$dict" ] || args+=(-dict="$dict")
echo "$name: $(ls "$seeds" | wc -l) seed inputs, fuzzing for $seconds s"
set +e
"$fuzzer" "${args[@]}" "$work/corpus" 2>&1
rc=$?
set -e
if [ $rc -ne 0 ]; then
  echo "FAIL: $name exited with $rc (a finding): inputs kept in $findings:"
  for f in $(find "$findings" -maxdepth 1 -name "$name-*" -newer "$work/start"); do
    echo "--- $f (base64)"
    base64 -w 100 "$f" | head -c 20000
    echo
  done
  exit 1
fi
echo "$name: $(ls "$work/corpus" | wc -l) corpus inputs at the end (not kept)"
