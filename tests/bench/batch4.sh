#!/usr/bin/env bash
# The batched plant against the scalar one, in one process: four instances advanced by one call of
# the batched forms (BM_PlantRk4StepBatch4, BM_PlantDerivativesBatch4) against four scalar calls
# (the *Scalar4 cases), the repetitions of all four cases interleaved at random so that a noisy
# shared machine slows both sides alike. Prints each pair's median and fastest time and their ratio.
#   tests/bench/batch4.sh [BUILD_DIR] [REPETITIONS]     default build/release, 30
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
reps=${2:-30}
bench="$build/tests/model_bench"
[ -x "$bench" ] || { echo "batch4: no $bench (build the benchmarks: cmake --build --preset release)" >&2; exit 2; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$bench" --benchmark_filter='BM_Plant(Rk4Step|Derivatives)(Scalar4|Batch4)$' --benchmark_repetitions="$reps" \
  --benchmark_enable_random_interleaving=true --benchmark_min_time=0.05 --benchmark_format=json \
  --benchmark_out="$out" --benchmark_out_format=json >/dev/null
python3 - "$out" <<'PY'
import json, statistics, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("run_type") == "iteration"]
times = {}
for b in runs:
    times.setdefault(b["run_name"], []).append(b["cpu_time"] * {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]])
for what in ("Rk4Step", "Derivatives"):
    s, b = times[f"BM_Plant{what}Scalar4"], times[f"BM_Plant{what}Batch4"]
    print(f"{what:12s} four scalar: median {statistics.median(s):7.2f} us, fastest {min(s):7.2f} us | "
          f"batch4: median {statistics.median(b):7.2f} us, fastest {min(b):7.2f} us | "
          f"ratio {statistics.median(b) / statistics.median(s):.3f} (median), {min(b) / min(s):.3f} (fastest), "
          f"{len(s)} repetitions each")
PY
