#!/usr/bin/python3
"""The study engine's throughput and overhead (docs/studies.md, README): N runs of the validation
scenario (seeds 1..N) with plain `vmsim run` one after the other, then as `vmsim study` on a local
cluster of one and of two workers one run per `vmsim run` (`--batch 1`), and of two workers four
runs per `vmsim run` in lockstep (`--batch 4`), each with the shared-control metrics of every run
and the results table. The four are interleaved over R rounds and each figure is the median over the rounds, so
that a slow spell of a shared machine does not land on one of them only.

Prints wall clock, runs per minute, CPU time (user + system of every process), the scaling from one
to two workers, and where a study's time goes beyond `vmsim run`:
- per run, from each run's own record in OUT/runs/*.json (so a slow spell of the machine slows
  both sides alike): the engine's work on the worker (the scenario's files written, the run's
  folder made and removed, the results returned: `wall_s` less `vmsim_s` and `metrics_s`) and the
  metrics computed from the run's logs (`metrics_s`), each against the run's `vmsim run` time;
- once per study: start-up (Python, Dask's local cluster, the scenario checked), scheduling and
  the results table: the study's wall clock less the sum of its runs' `wall_s`;
- the whole study's wall clock and CPU time against N plain runs.

Usage: tests/bench/study_bench.py [--vmsim build/release/runtime/vmsim] [-n 16] [--rounds 3]
"""

import argparse
import glob
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import yaml


def measure(cmd_list):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    for cmd in cmd_list:
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--vmsim", default="build/release/runtime/vmsim")
    p.add_argument("-n", type=int, default=16, help="runs per measurement (default 16)")
    p.add_argument("--rounds", type=int, default=3, help="interleaved rounds, medians reported (default 3)")
    a = p.parse_args()
    vmsim = os.path.abspath(a.vmsim)
    scenario = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "validation.yaml"))
    n = a.n
    sides = [(1, 1), (2, 1), (2, 4)]  # (workers, --batch)
    names = ["plain `vmsim run`, one after the other"] + [f"`vmsim study --seeds {n} -j {j} --batch {b}`"
                                                          for j, b in sides]
    samples = {name: [] for name in names}
    engine_s, metrics_s, vmsim_s, fixed_s = [], [], [], []
    with tempfile.TemporaryDirectory(prefix="vmsim-study-bench-") as tmp:
        for k in range(a.rounds):
            print(f"round {k + 1} of {a.rounds}", file=sys.stderr)
            samples[names[0]].append(measure([[vmsim, "run", scenario, "--set", f"seed={i}", "-q", "--out",
                                               f"{tmp}/plain/{k}/{i}"] for i in range(1, n + 1)]))
            for side, (j, b) in enumerate(sides, start=1):
                out = f"{tmp}/j{j}b{b}/{k}"
                wall_cpu = measure([[vmsim, "study", scenario, "--seeds", str(n), "-j", str(j), "--batch", str(b),
                                     "-q", "--no-plots", "--out", out]])
                samples[names[side]].append(wall_cpu)
                runs = [json.load(open(f)) for f in glob.glob(f"{out}/runs/*.json")]
                ok = [r for r in runs if r["status"] == "ok"]
                if len(ok) != n:
                    sys.exit(f"study_bench: -j {j} --batch {b}: {len(ok)} of {n} runs ok")
                if side == 1:
                    engine_s += [r["wall_s"] - r["vmsim_s"] - r["metrics_s"] for r in ok]
                    metrics_s += [r["metrics_s"] for r in ok]
                    vmsim_s += [r["vmsim_s"] for r in ok]
                    fixed_s.append(wall_cpu[0] - sum(r["wall_s"] for r in ok))
    with open(scenario, encoding="utf-8") as f:
        duration_s = yaml.safe_load(f)["duration_s"]
    med = {name: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v))
           for name, v in samples.items()}
    print(f"{n} runs of scenarios/validation.yaml ({duration_s:g} s simulated each, metrics of each), "
          f"medians of {a.rounds} interleaved rounds:\n")
    print("| | wall [s] | runs/min | CPU [s] | CPU per run [s] |")
    print("|---|---|---|---|---|")
    for name, (wall, cpu) in med.items():
        print(f"| {name} | {wall:.1f} | {60 * n / wall:.1f} | {cpu:.1f} | {cpu / n:.2f} |")
    (pw, pc), (w1, c1), (w2, c2), (w4, c4) = med.values()
    e, m, v = (statistics.median(x) for x in (engine_s, metrics_s, vmsim_s))
    print(f"\nper run, on {v:.2f} s of `vmsim run` (medians): the engine's work {1000 * e:.0f} ms ({100 * e / v:+.1f} %), "
          f"the metrics from the logs {1000 * m:.0f} ms ({100 * m / v:+.1f} %)")
    fixed = statistics.median(fixed_s)
    print(f"once per study with 1 worker (start-up, scheduling, results): {fixed:.1f} s "
          f"({1000 * fixed / n:.0f} ms per run at {n} runs)")
    print(f"whole study of {n} runs with 1 worker against {n} plain runs: wall {100 * (w1 - pw) / pw:+.1f} %, "
          f"CPU {100 * (c1 - pc) / pc:+.1f} %")
    print(f"scaling from 1 to 2 workers: {w1 / w2:.2f}x; load average at the end {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} cores")
    print(f"2 workers, --batch 4 against --batch 1: {w2 / w4:.2f}x the runs per minute, {c2 / c4:.2f}x per CPU second")


if __name__ == "__main__":
    main()
