#!/usr/bin/python3
"""The study engine's throughput and overhead (docs/studies.md, README): N runs of the validation
scenario (seeds 1..N) with plain `vmsim run` one after the other, then as `vmsim study` on a local
cluster of one and of two workers (with the shared-control metrics of every run and the results
table). Prints wall clock, runs per minute, CPU time (user + system of every process, less
sensitive than the wall clock to other load on a shared machine), the study's overhead per run
against plain `vmsim run` and the scaling from one to two workers.

Usage: tests/bench/study_bench.py [--vmsim build/release/runtime/vmsim] [-n 8]
"""

import argparse
import glob
import json
import os
import resource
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
    p = argparse.ArgumentParser()
    p.add_argument("--vmsim", default="build/release/runtime/vmsim")
    p.add_argument("-n", type=int, default=8)
    a = p.parse_args()
    vmsim = os.path.abspath(a.vmsim)
    scenario = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "validation.yaml"))
    n = a.n
    with tempfile.TemporaryDirectory(prefix="vmsim-study-bench-") as tmp:
        rows = [("plain `vmsim run`, one after the other",
                 measure([[vmsim, "run", scenario, "--set", f"seed={i}", "-q", "--out", f"{tmp}/plain/{i}"]
                          for i in range(1, n + 1)]))]
        for j in (1, 2):
            out = f"{tmp}/j{j}"
            rows.append((f"`vmsim study --seeds {n} -j {j}`",
                         measure([[vmsim, "study", scenario, "--seeds", str(n), "-j", str(j), "-q", "--no-plots",
                                   "--out", out]])))
            ok = sum(json.load(open(f))["status"] == "ok" for f in glob.glob(f"{out}/runs/*.json"))
            if ok != n:
                sys.exit(f"study_bench: -j {j}: {ok} of {n} runs ok")
    with open(scenario, encoding="utf-8") as f:
        duration_s = yaml.safe_load(f)["duration_s"]
    print(f"{n} runs of scenarios/validation.yaml ({duration_s:g} s simulated each, metrics of each):\n")
    print("| | wall [s] | runs/min | CPU [s] | CPU per run [s] |")
    print("|---|---|---|---|---|")
    for name, (wall, cpu) in rows:
        print(f"| {name} | {wall:.1f} | {60 * n / wall:.1f} | {cpu:.1f} | {cpu / n:.2f} |")
    (pw, pc), (w1, c1), (w2, _) = (r[1] for r in rows)
    print(f"\noverhead per run of a study with 1 worker against plain vmsim run: wall {100 * (w1 - pw) / pw:+.1f} %, "
          f"CPU {100 * (c1 - pc) / pc:+.1f} % (start-up, cluster, metrics and results included)")
    print(f"scaling from 1 to 2 workers: {w1 / w2:.2f}x; load average at the end {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
