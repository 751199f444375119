#!/usr/bin/python3
"""Validation-scenario runs per core-minute, four at a time in lockstep (`vmsim run --batch-set`,
the plant advanced by its batched forms) against one at a time (`vmsim run`), with the same four
variants (seeds 1 to 4). The two are interleaved over R rounds, in random order within a round,
one process at a time; a core-minute is a minute of CPU time (user + system) of the vmsim
processes, which a neighbour on a shared machine disturbs less than the wall clock.

Prints, per side, the median over the rounds of the runs per core-minute, and the ratio
batched / alone with its quartiles over the rounds.

Usage: tests/bench/lockstep_bench.py [--vmsim build/release/runtime/vmsim] [--rounds 5] [--duration S]
"""

import argparse
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile


def cpu_of(cmds):
    """CPU seconds (user + system) of running `cmds` one after the other; every one must exit 0."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    for cmd in cmds:
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.exit(f"lockstep_bench: {' '.join(cmd)} exited {r.returncode}: {r.stderr[-400:]}")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--vmsim", default="build/release/runtime/vmsim")
    p.add_argument("--rounds", type=int, default=5, help="interleaved rounds, medians reported (default 5)")
    p.add_argument("--duration", type=float, help="simulated seconds per run (default: the scenario's, 120 s)")
    a = p.parse_args()
    vmsim = os.path.abspath(a.vmsim)
    scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenarios", "validation.yaml")
    common = ["--duration", str(a.duration)] if a.duration else []
    rng = random.Random(1)
    per_min = {"alone": [], "batched": []}
    ratio = []
    with tempfile.TemporaryDirectory(prefix="vmsim-lockstep-bench-") as tmp:
        alone = [[vmsim, "run", scenario, "-q", "--out", os.path.join(tmp, f"a{k}"), "--seed", str(k + 1), *common]
                 for k in range(4)]
        batched = [[vmsim, "run", scenario, "-q", "--out", os.path.join(tmp, "b"), *common]
                   + [x for k in range(4) for x in ("--batch-set", f"{k}:seed={k + 1}")]]
        for r in range(a.rounds):
            order = ["alone", "batched"]
            rng.shuffle(order)
            got = {}
            for side in order:
                got[side] = 4 / (cpu_of(alone if side == "alone" else batched) / 60.0)
                per_min[side].append(got[side])
            ratio.append(got["batched"] / got["alone"])
            print(f"round {r + 1} of {a.rounds}: alone {got['alone']:.1f}, batched {got['batched']:.1f} "
                  f"runs per core-minute ({ratio[-1]:.2f}x)", file=sys.stderr)
    q = statistics.quantiles(ratio, n=4) if len(ratio) >= 2 else [ratio[0]] * 3
    print(f"validation scenario ({a.duration or 120:g} s simulated), runs per core-minute, median of {a.rounds} rounds:")
    print(f"  alone (vmsim run):              {statistics.median(per_min['alone']):.1f}")
    print(f"  4 in lockstep (--batch-set):    {statistics.median(per_min['batched']):.1f}")
    print(f"  batched / alone: {statistics.median(ratio):.2f}x (quartiles {q[0]:.2f} to {q[2]:.2f})")


if __name__ == "__main__":
    main()
