#!/usr/bin/env bash
# vmsim-viewer under Xvfb with Mesa's software renderer, fed by a running simulation over DDS
# (loopback, a test domain). Checks, from screenshots (check_screenshot.py):
#   1. no simulator: the NO DATA banner, empty plots, exit code 3 (--headless-fail-if-no-data);
#   2. a simulator, stopped and started again (a restart): after 4 s of the new run's data the
#      machine and the road task's obstacle are drawn, the plots have lines and the status says
#      RECEIVING;
#   3. a recording of the simulation (vmsim run --record) played back by `vmsim play`: the same
#      screenshot checks, the viewer unchanged.
# Usage: screenshot_test.sh VIEWER VMSIM SOURCE_DIR WORK_DIR PYTHON DOMAIN_FIRST DOMAIN_COUNT
set -euo pipefail
viewer=$1 vmsim=$2 src=$3 work=$4 py=$5 domain_first=$6 domain_count=$7
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v xvfb-run >/dev/null || fail "xvfb-run not found (package xvfb; run ci/setup)"
"$py" -c "import numpy, PIL" 2>/dev/null || fail "$py lacks numpy or PIL (python3-numpy, python3-pil; run ci/setup)"
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# One of the test's domains (tests/support/dds_domains.cmake) from the process id, so that this
# test run from another build on the same machine rarely meets it.
domain=$((domain_first + $$ % domain_count))
sed "s/@DOMAIN@/$domain/" "$src/tests/viewer/viewer_scenario.yaml" > scenario.yaml
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
# In the sanitizer build the viewer's leak check is off: SDL's D-Bus connection and Mesa's software
# driver (dlclosed at exit, so its frames cannot be named in a suppression) leave a few hundred bytes
# behind that are not ours. The viewer's own code runs under LeakSanitizer in viewer_tests; the
# address and undefined-behaviour checks stay on here (a later ASAN_OPTIONS entry wins).
run_viewer() {
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    xvfb-run -a -s "-screen 0 1280x800x24" "$viewer" --loopback --domain "$domain" "$@"
}
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

echo "== 1. nothing published on domain $domain"
set +e
run_viewer --screenshot nodata.png --headless-fail-if-no-data 2 > nodata.log 2>&1
rc=$?
set -e
cat nodata.log
[ "$rc" -eq 3 ] || fail "viewer without data exited $rc, want 3"
"$py" "$src/tests/viewer/check_screenshot.py" nodata.png nodata

echo "== 2. a simulation, a restart, then the screenshot"
run_viewer --screenshot viewer.png --after 4 --after-restarts 1 --headless-fail-if-no-data 120 > viewer.log 2>&1 &
viewer_pid=$!
"$vmsim" run scenario.yaml --mode realtime --quiet --out run1 > run1.log 2>&1 &
sim_pid=$!
pids=("$sim_pid")
# Let the viewer receive the first run (the loop ends with a failure if it never does).
for _ in $(seq 1 600); do
  grep -q "receiving" viewer.log && break
  kill -0 "$viewer_pid" 2>/dev/null || break
  sleep 0.2
done
grep -q "receiving" viewer.log || { cat viewer.log; fail "the viewer never received the first run"; }
sleep 1
kill -INT "$sim_pid"
wait "$sim_pid" || fail "first run failed: $(cat run1.log)"
"$vmsim" run scenario.yaml --mode realtime --quiet --out run2 > run2.log 2>&1 &
sim_pid=$!
pids=("$sim_pid")
set +e
wait "$viewer_pid"
rc=$?
set -e
cat viewer.log
kill -INT "$sim_pid"
wait "$sim_pid" || fail "second run failed: $(cat run2.log)"
pids=()
[ "$rc" -eq 0 ] || fail "viewer exited $rc"
grep -q "simulator restart seen" viewer.log || fail "the viewer did not see the restart"
grep -q "wrote viewer.png" viewer.log || fail "no screenshot written"
"$py" "$src/tests/viewer/check_screenshot.py" viewer.png live --obstacle
echo "screenshot: $work/viewer.png"

echo "== 3. a recording of the simulation, played back"
"$vmsim" run scenario.yaml --duration 10 --quiet --out rec --record run.mcap > rec.log 2>&1 ||
  fail "recording run failed: $(cat rec.log)"
run_viewer --screenshot play.png --after 4 --headless-fail-if-no-data 60 > play.log 2>&1 &
viewer_pid=$!
"$vmsim" play rec/run.mcap --loopback --domain "$domain" --loop > play_run.log 2>&1 &
play_pid=$!
pids=("$play_pid")
set +e
wait "$viewer_pid"
rc=$?
set -e
cat play.log
kill -INT "$play_pid"
wait "$play_pid" || fail "vmsim play failed: $(cat play_run.log)"
pids=()
[ "$rc" -eq 0 ] || fail "viewer on the playback exited $rc"
"$py" "$src/tests/viewer/check_screenshot.py" play.png live --obstacle
echo "screenshot of the playback: $work/play.png"
