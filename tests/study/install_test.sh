#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the installed vmsim runs `vmsim validation`, a
# study and an FMU export with the source and build trees out of reach: a private mount namespace lays an empty
# tmpfs over the source tree (the build tree inside it included), so any path into it fails.
#   install_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$1
src=$2
tmp=$(mktemp -d /tmp/vmsim-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
if ! cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"
  echo "FAIL: cmake --install $build --prefix $prefix"
  exit 1
fi
for f in bin/vmsim share/vmsim/tools/study.py share/vmsim/tools/shared_control.py share/vmsim/scenarios/validation.yaml \
  share/vmsim/scenarios/recordings/vehicle_pedals_operator.csv; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $prefix/$f not installed"; exit 1; }
done
if ! command -v unshare >/dev/null || ! unshare -m true 2>/dev/null; then
  echo "FAIL: unshare -m (util-linux, as root) is needed to hide the source tree; run ci/setup"
  exit 1
fi
cat >"$tmp/inside.sh" <<'INSIDE'
set -uo pipefail
src=$1; prefix=$2; tmp=$3
mount -t tmpfs none "$src" || { echo "FAIL: cannot hide $src"; exit 1; }
[ -z "$(ls -A "$src")" ] || { echo "FAIL: $src still visible"; exit 1; }
cd "$tmp"
export PATH=$prefix/bin:/usr/bin:/bin
fail=0
vmsim validation "$prefix/share/vmsim/scenarios/validation.yaml" --out "$tmp/validation" >"$tmp/validation.log" 2>&1 \
  || { cat "$tmp/validation.log"; echo "FAIL: vmsim validation from the installed tree"; fail=1; }
[ -f "$tmp/validation/metrics.md" ] && [ -f "$tmp/validation/fig_trajectories.png" ] \
  || { echo "FAIL: no metrics.md or figures from vmsim validation"; fail=1; }
vmsim study "$prefix/share/vmsim/scenarios/vehicle_replay.yaml" --grid duration_s=1,2 -j 2 -q --out "$tmp/study" \
  --metric "vx_final=final(chassis_vx_B_mps)" >"$tmp/study.log" 2>&1 \
  || { cat "$tmp/study.log"; echo "FAIL: vmsim study from the installed tree"; fail=1; }
grep -q vx_final "$tmp/study/study.csv" 2>/dev/null || { echo "FAIL: no study.csv"; fail=1; }
if [ -x "$prefix/share/vmsim/fmu/binaries/fmi3-all/plant.so" ]; then  # builds without sanitizers
  vmsim fmu export plant --fmi 3 -o "$tmp/plant.fmu" >"$tmp/fmu.log" 2>&1 \
    || { cat "$tmp/fmu.log"; echo "FAIL: vmsim fmu export from the installed tree"; fail=1; }
  python3 -c "import sys, zipfile; n = zipfile.ZipFile(sys.argv[1]).namelist(); \
sys.exit(0 if {'binaries/x86_64-linux/plant.so', 'sources/generated/plant/plant.cpp', \
'sources/runtime/fmi/fmu/fmu_core.cpp'} <= set(n) else 1)" "$tmp/plant.fmu" \
    || { echo "FAIL: the installed vmsim's FMU lacks its binary or sources"; fail=1; }
fi
pydir=$(ls -d "$prefix"/lib/python3*/dist-packages 2>/dev/null | head -1)
if [ -n "$pydir" ] && [ -d "$pydir/vmsim" ]; then
  PYTHONPATH=$pydir python3 -c "import vmsim" || { echo "FAIL: the installed Python module does not import"; fail=1; }
fi
exit $fail
INSIDE
unshare -m bash "$tmp/inside.sh" "$src" "$prefix" "$tmp"
rc=$?
[ $rc -eq 0 ] && echo "the installed vmsim runs validation, a study and an FMU export without the source tree"
exit $rc
