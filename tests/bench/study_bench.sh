#!/usr/bin/env bash
# The study engine's throughput and overhead (docs/studies.md, README): N runs of the validation
# scenario (seeds 1..N) with plain `vmsim run` one after the other, then as `vmsim study` on a
# local cluster of one and of two workers (each with the shared-control metrics of every run).
# Prints runs per minute, the overhead per run against plain `vmsim run` and the scaling.
#   tests/bench/study_bench.sh [VMSIM] [N]      (default build/release/runtime/vmsim, N = 8)
set -euo pipefail
vmsim=$(realpath "${1:-build/release/runtime/vmsim}")
n=${2:-8}
scenario=$(realpath "$(dirname "$0")/../../scenarios/validation.yaml")
tmp=$(mktemp -d /tmp/vmsim-study-bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
t0=$(now)
for i in $(seq 1 "$n"); do
  "$vmsim" run "$scenario" --set seed="$i" -q --out "$tmp/plain/$i" >/dev/null
done
t1=$(now)
"$vmsim" study "$scenario" --seeds "$n" -j 1 -q --no-plots --out "$tmp/j1" 2>/dev/null || true
t2=$(now)
"$vmsim" study "$scenario" --seeds "$n" -j 2 -q --no-plots --out "$tmp/j2" 2>/dev/null || true
t3=$(now)
python3 - "$n" "$t0" "$t1" "$t2" "$t3" "$tmp" <<'PY'
import glob, json, sys
n = int(sys.argv[1]); t0, t1, t2, t3 = map(float, sys.argv[2:6]); tmp = sys.argv[6]
plain, j1, j2 = t1 - t0, t2 - t1, t3 - t2
for name in ("j1", "j2"):
    ok = sum(json.load(open(p))["status"] == "ok" for p in glob.glob(f"{tmp}/{name}/runs/*.json"))
    if ok != n:
        sys.exit(f"study_bench: {name}: {ok} of {n} runs ok")
print(f"{n} runs of scenarios/validation.yaml (125 s simulated each), wall clock:")
print(f"| | wall [s] | runs/min | per run [s] |")
print(f"|---|---|---|---|")
for name, t in (("plain vmsim run, one after the other", plain), ("vmsim study -j 1", j1), ("vmsim study -j 2", j2)):
    print(f"| {name} | {t:.1f} | {60 * n / t:.1f} | {t / n:.2f} |")
print(f"overhead of the study engine per run, 1 worker, against plain vmsim run: {100 * (j1 - plain) / plain:+.1f} % "
      f"(cluster start, metrics of each run, results table included)")
print(f"scaling 1 -> 2 workers: {j1 / j2:.2f}x")
PY
