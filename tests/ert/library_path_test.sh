#!/usr/bin/env bash
# A model YAML's `library` is relative to the YAML's folder, whatever the working directory:
# `vmsim validate` run from the scenario's own folder loads ./libert_lag.so and libert_lag.so from
# there, and a library of the same name on LD_LIBRARY_PATH (here a copy of another model, which
# lacks lag's functions) is never loaded instead.
#   library_path_test.sh VMSIM FIXTURES_DIR WORK_DIR
set -euo pipefail
vmsim=$1 fixtures=$2 work=$3
rm -rf "$work" && mkdir -p "$work/decoy" "$work/models"
cp "$fixtures/libert_lag.so" "$work/models/libert_lag.so"
cp "$fixtures/libert_mr.so" "$work/decoy/libert_lag.so"
fail() { echo "FAIL: $*" >&2; exit 1; }
for lib in ./libert_lag.so libert_lag.so; do
  sed "s|^library: .*|library: $lib|" "$fixtures/lag.yaml" > "$work/models/lag.yaml"
  printf 'scenario: p\nduration_s: 0.01\nmodel: []\ntasks:\n  - {kind: ert, config: lag.yaml, rate: 1000}\n' \
    > "$work/models/p.yaml"
  (cd "$work/models" && LD_LIBRARY_PATH="$work/decoy" "$vmsim" validate -v p.yaml) > "$work/out.txt" 2>&1 ||
    { cat "$work/out.txt"; fail "validate p.yaml in the scenario's folder with library: $lib"; }
  grep -q "model lag (Embedded Coder, $work/models/libert_lag.so)" "$work/out.txt" ||
    { cat "$work/out.txt"; fail "library: $lib is not the one in the YAML's folder"; }
  # and from elsewhere, with the scenario's path relative to the working directory
  (cd "$work" && LD_LIBRARY_PATH="$work/decoy" "$vmsim" validate models/p.yaml) > "$work/out.txt" 2>&1 ||
    { cat "$work/out.txt"; fail "validate models/p.yaml with library: $lib"; }
done
# A missing library names the YAML's line and the path it looked for.
sed "s|^library: .*|library: ./nowhere.so|" "$fixtures/lag.yaml" > "$work/models/lag.yaml"
if (cd "$work/models" && "$vmsim" validate p.yaml) > "$work/out.txt" 2>&1; then fail "a missing library passed"; fi
grep -q "lag.yaml:[0-9]*:[0-9]*: library: no file $work/models/nowhere.so" "$work/out.txt" ||
  { cat "$work/out.txt"; fail "the message for a missing library"; }
echo "library paths: OK"
