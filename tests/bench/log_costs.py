#!/usr/bin/env python3
"""What each log costs the loop per row: the validation scenario run with its CSV log, an MCAP
recording (`--record`: every DDS topic and all bus signals) and a MATLAB log of the CSV log's signals
when the `mat` kind exists, all in the same runs, so a noisy machine slows them alike. Prints the
median over the runs of each log task's mean and p99 execution time per row (summary.json `tasks`).

    tests/bench/log_costs.py [--vmsim build/release/runtime/vmsim] [--runs 5] [--duration 60]
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--vmsim", default=os.path.join(ROOT, "build", "release", "runtime", "vmsim"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--duration", type=float, default=60.0, help="simulated seconds per run")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "validation.yaml"))
    a = ap.parse_args()
    has_mat = subprocess.run([a.vmsim, "schema", "mat"], capture_output=True).returncode == 0
    per_task = {}
    with tempfile.TemporaryDirectory() as work:
        for i in range(a.runs):
            cmd = [a.vmsim, "run", a.scenario, "--duration", str(a.duration), "--out", work, "-q",
                   "--record", "run.mcap"]
            if has_mat:
                cmd += ["--set", "outputs.logs[+]={file: log.mat, signals: '*', decimation: 20}"]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f"log_costs: {' '.join(cmd)} failed:\n{r.stderr}")
            summary = json.load(open(os.path.join(work, "summary.json")))
            files = {f"log{'' if k == 0 else k + 1}": os.path.basename(lg["file"])
                     for k, lg in enumerate(summary["logs"])}
            for t in summary["tasks"]:
                if t["name"] in files:
                    per_task.setdefault(files[t["name"]], []).append(
                        (t["exec"]["mean_us"], t["exec"]["p99_us"], t["exec"]["count"]))
            print(f"run {i + 1}/{a.runs}: real-time factor {summary['real_time_factor']:.1f}", file=sys.stderr)
    print(f"| log | rows per run | mean per row [us] | p99 per row [us] |")
    print("|---|---|---|---|")
    for f, v in per_task.items():
        print(f"| {f} | {v[0][2]} | {statistics.median(x[0] for x in v):.2f} | "
              f"{statistics.median(x[1] for x in v):.0f} |")


if __name__ == "__main__":
    main()
