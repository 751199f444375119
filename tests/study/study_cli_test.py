#!/usr/bin/python3
"""`vmsim study` and `vmsim sweep` on the local cluster as a user runs them: bad input exits 2
before anything runs and without a Python traceback; the designs (grid, random, Latin hypercube,
seeds, a study file); a scenario without shared control with a metric of its own; a failed run
recorded with its diagnosis; the results table, the long table and the plots; `vmsim sweep`'s
handover.

Usage: study_cli_test.py --vmsim BIN --source SRC --work DIR
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import checks  # noqa: E402

check = checks.Checks()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--vmsim", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    demo = os.path.join(a.source, "scenarios", "plant_demo.yaml")
    validation = os.path.join(a.source, "scenarios", "validation.yaml")

    def study(*args, cwd=a.work):
        return subprocess.run([a.vmsim, "study", *args], capture_output=True, text=True, cwd=cwd)

    r = study("--help")
    check("vmsim study --help exits 0 and documents the exit codes",
          r.returncode == 0 and "Exit codes: 0 success" in r.stdout, r.stderr[-300:])
    r = subprocess.run([a.vmsim, "sweep", "--help"], capture_output=True, text=True)
    check("vmsim sweep --help exits 0", r.returncode == 0)

    # bad input: exit 2, a clear message, nothing run, no traceback
    with open(os.path.join(a.work, "bad_key.yaml"), "w") as f:
        f.write("scenario: ../../scenarios/plant_demo.yaml\ngrid:\n  duration_s: [1, 2]\nsamplez: 3\n")
    with open(os.path.join(a.work, "ert.yaml"), "w") as f:
        f.write("scenario: e\nduration_s: 1\ntasks:\n  - kind: ert\n    config: m.yaml\n")
    bad = [
        ("an unknown grid key", [demo, "--grid", "operator.sources.nobody.delay_s=0,1"], "nobody"),
        ("a value out of range", [demo, "--grid", "model[0].params.boom_mass_kg=2000,0"], "boom_mass_kg = 0 kg"),
        ("model.params without an index", [demo, "--grid", "model.params.boom_mass_kg=1,2"], "model is a list"),
        ("a grid without values", [demo, "--grid", "duration_s"], "expected KEY=..."),
        ("a random range upside down", [demo, "--random", "duration_s=3:1", "--samples", "2"], "LO must be below HI"),
        ("samples without ranges", [demo, "--samples", "4"], "--samples"),
        ("random without samples", [demo, "--lhs", "duration_s=1:2"], "--samples N"),
        ("bad seeds", [demo, "--seeds", "0"], "seeds"),
        ("a metric that is no expression", [demo, "--metric", "x=max(("], "not an expression"),
        ("a metric of an unknown function", [demo, "--metric", "x=open(chassis_roll_rad)"], "unknown function"),
        ("a metric of a signal not logged", [demo, "--metric", "x=max(road.s_m)"], "road.s_m not logged"),
        ("a missing scenario", [os.path.join(a.work, "none.yaml")], "cannot read the scenario"),
        ("an unknown study-file key", ["--study", os.path.join(a.work, "bad_key.yaml")], "bad_key.yaml:4:1: samplez"),
        ("an Embedded Coder model", [os.path.join(a.work, "ert.yaml")], "kind ert"),
        ("a bad scheduler address", [demo, "--scheduler", "localhost"], "tcp://HOST:PORT"),
    ]
    for name, args, msg in bad:
        out = os.path.join(a.work, "bad_out")
        r = study(*args, "--out", out)
        check(f"{name}: exit 2", r.returncode == 2, f"{r.returncode}: {r.stderr.strip()[-300:]}")
        check(f"{name}: the message says '{msg}'", msg in r.stderr, r.stderr.strip()[-300:])
        check(f"{name}: no traceback", "Traceback" not in r.stderr)
        check(f"{name}: nothing ran (no output folder)", not os.path.exists(out))
    r = subprocess.run([a.vmsim, "sweep", demo, "--grid", "nosuchkey=1,2", "--out", os.path.join(a.work, "bad_out")],
                       capture_output=True, text=True)
    check("vmsim sweep with an unknown key: exit 2, nothing ran",
          r.returncode == 2 and not os.path.exists(os.path.join(a.work, "bad_out")), r.stderr[-300:])

    # designs, listed without running
    r = study(demo, "--lhs", "model[0].params.boom_mass_kg=400:1200", "--lhs", "duration_s=1:2", "--samples", "8",
              "--seeds", "3,5", "--dry-run", "--out", os.path.join(a.work, "lhs"))
    lines = r.stdout.splitlines()
    check("LHS x 2 seeds: 16 runs listed", r.returncode == 0 and len(lines) == 16, r.stderr[-300:])
    masses = sorted({float(ln.split("boom_mass_kg=")[1].split()[0]) for ln in lines if "boom_mass_kg=" in ln})
    strata = sorted(int((m - 400) / 100) for m in masses)
    check("LHS: one sample in each of the 8 strata of the range", strata == list(range(8)), masses)
    check("the seeds are set per run", sum("--set seed=5" in ln for ln in lines) == 8)
    r2 = study(demo, "--lhs", "model[0].params.boom_mass_kg=400:1200", "--lhs", "duration_s=1:2", "--samples", "8",
               "--seeds", "3,5", "--dry-run", "--out", os.path.join(a.work, "lhs"))
    check("the same design seed gives the same samples and hashes", r2.stdout == r.stdout)
    r = study(demo, "--random", "duration_s=1:2", "--grid", "seed=1,2,3", "--samples", "5", "--dry-run",
              "--out", os.path.join(a.work, "rnd"))
    check("grid x random: 15 runs", r.returncode == 0 and len(r.stdout.splitlines()) == 15, r.stderr[-300:])

    # files the scenario reads travel with it: one outside its folder gets a place of its own
    rec = os.path.join(a.source, "scenarios", "recordings", "vehicle_pedals_operator.csv")
    with open(os.path.join(a.source, "scenarios", "vehicle_replay.yaml")) as f:
        text = f.read().replace("file: recordings/vehicle_pedals_operator.csv", f"file: {rec}")
    os.makedirs(os.path.join(a.work, "elsewhere"))
    with open(os.path.join(a.work, "elsewhere", "replay.yaml"), "w") as f:
        f.write(text)
    r = study(os.path.join(a.work, "elsewhere", "replay.yaml"), "--dry-run", "--out", os.path.join(a.work, "rep"))
    check("a recording outside the scenario's folder is shipped under files/ and pointed at",
          r.returncode == 0 and "--set operator.sources.recording.file=files/0/vehicle_pedals_operator.csv" in r.stdout,
          r.stdout + r.stderr[-300:])

    # a scenario without shared control, on the local cluster, with a study file
    sf = os.path.join(a.work, "demo_study.yaml")
    with open(sf, "w") as f:
        f.write(f"scenario: {demo}\nset: {{duration_s: 1.5}}\ngrid:\n  model[0].params.boom_mass_kg: [1500, 2500]\n"
                "seeds: 2\nmetrics:\n  roll_max: max(abs(chassis_roll_rad))\n  roll_int: integral(chassis_roll_rad)\n"
                "out: demo_out\n")
    r = study("--study", sf, "-j", "2")
    out = os.path.join(a.work, "demo_out")
    check("a study of plant_demo (no shared control) exits 0", r.returncode == 0, r.stderr[-800:])
    check("no traceback", "Traceback" not in r.stderr)
    check("a progress bar with its ETA", "run/s" in r.stderr or "s/run" in r.stderr, r.stderr[-300:])
    with open(os.path.join(out, "study.csv")) as f:
        rows = list(csv.DictReader(f))
    roll = [x for x in rows if x["metric"] == "roll_max"]
    check("study.csv: roll_max for both points, n = 2", len(roll) == 2 and all(x["n"] == "2" for x in roll), rows[:2])
    # the statistics, recomputed from the long table
    with open(os.path.join(out, "runs.csv")) as f:
        long = [x for x in csv.DictReader(f) if x["metric"] == "roll_max"]
    for pt in roll:
        v = [float(x["value"]) for x in long if x["point"] == pt["point"]]
        mean = sum(v) / len(v)
        sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1))
        half = 12.706204736174707 * sd / math.sqrt(2)  # Student's t, 1 degree of freedom, 97.5 %
        check(f"point {pt['point']}: mean, sd and 95 % CI from the runs",
              math.isclose(float(pt["mean"]), mean, rel_tol=1e-12) and
              math.isclose(float(pt["sd"]), sd, rel_tol=1e-9, abs_tol=1e-15) and
              math.isclose(float(pt["ci95_hi"]), mean + half, rel_tol=1e-9, abs_tol=1e-15), (pt, v))
    check("study.md", os.path.isfile(os.path.join(out, "study.md")))
    check("a plot per metric", all(os.path.isfile(os.path.join(out, f"plot_{m}.png")) for m in ("roll_max", "roll_int",
                                                                                          "sim_time_s")))

    # a run that fails is recorded with its diagnosis; the others go on
    r = study(validation, "--grid", "duration_s=2,3", "--out", os.path.join(a.work, "short"), "-q", "--no-plots")
    check("runs whose metrics cannot be computed: exit 1", r.returncode == 1, r.stderr[-500:])
    check("the diagnosis is printed", "no active samples" in r.stderr, r.stderr[-500:])
    runs = [json.load(open(os.path.join(a.work, "short", "runs", f)))
            for f in os.listdir(os.path.join(a.work, "short", "runs")) if f.endswith(".json")]
    check("both runs recorded as failed with the diagnosis",
          len(runs) == 2 and all(x["status"] == "failed" and "no active samples" in x["diagnosis"] for x in runs))
    with open(os.path.join(a.work, "short", "study.md")) as f:
        check("study.md lists the failed runs", "## Failed runs" in f.read())

    # a run that exits 1 (a state turns non-finite) is recorded with vmsim's diagnosis; the other is done
    vdemo = os.path.join(a.source, "scenarios", "vehicle_demo.yaml")
    # (as_given: a start at rest would refuse the absurd stiffness at load, before the run)
    r = study(vdemo, "--grid", "model.params.tire_vertical_stiffness_npm=800000,1e15", "--set", "duration_s=0.5",
              "--set", "model.initial=as_given",
              "--out", os.path.join(a.work, "blowup"), "-q", "--no-plots")
    runs = [json.load(open(os.path.join(a.work, "blowup", "runs", f)))
            for f in os.listdir(os.path.join(a.work, "blowup", "runs")) if f.endswith(".json")]
    check("a run that fails: the study exits 1", r.returncode == 1, r.stderr[-500:])
    check("the failed run is recorded with exit code 1 and vmsim's diagnosis, the other run is done",
          sorted((x["status"], x.get("exit_code")) for x in runs) == [("failed", 1), ("ok", 0)]
          and any("FAILED" in x.get("diagnosis", "") and "nan" in x.get("diagnosis", "") for x in runs),
          [(x["status"], x.get("diagnosis", "")[-200:]) for x in runs])

    # --batch: runs in lockstep give the values of the same runs one by one
    def runs_csv(out):
        with open(os.path.join(out, "runs.csv")) as f:
            rows = list(csv.DictReader(f))
        wall = {"wall_time_s", "real_time_factor"}  # wall-clock figures
        return sorted((r["hash"], r["status"], r["metric"], r["value"]) for r in rows if r["metric"] not in wall)

    grid = ["--grid", "model[0].params.tool_mass_kg=450,500,550", "--seeds", "2", "--set", "duration_s=2", "-q",
            "--metric", "roll_max=max(abs(chassis_roll_rad))", "--metric", "pitch_final=final(chassis_pitch_rad)",
            "--no-plots"]
    r1 = study(demo, *grid, "--batch", "1", "--out", os.path.join(a.work, "batch1"))
    r4 = study(demo, *grid, "--batch", "4", "--out", os.path.join(a.work, "batch4"))
    check("--batch 4 and --batch 1: both exit 0", r1.returncode == 0 and r4.returncode == 0,
          r1.stderr[-300:] + r4.stderr[-300:])
    check("--batch 4 says it batches", "up to 4 per vmsim run" in r4.stderr, r4.stderr[:300])
    b1, b4 = runs_csv(os.path.join(a.work, "batch1")), runs_csv(os.path.join(a.work, "batch4"))
    check("--batch 4: runs.csv holds the values of --batch 1, bit for bit (wall-clock figures aside)",
          len(b1) == 18 and b1 == b4, (len(b1), len(b4)))
    recs = [json.load(open(os.path.join(a.work, "batch4", "runs", f)))
            for f in os.listdir(os.path.join(a.work, "batch4", "runs")) if f.endswith(".json")]
    check("--batch 4: the 6 runs went in batches of 4 and 2, each run recording its lane",
          sorted((x["batch"]["lanes"], x["batch"]["lane"]) for x in recs)
          == [(2, 0), (2, 1), (4, 0), (4, 1), (4, 2), (4, 3)], [x.get("batch") for x in recs])
    r = study(vdemo, "--grid", "model.params.tire_vertical_stiffness_npm=800000,1e15", "--set", "duration_s=0.5",
              "--set", "model.initial=as_given", "--batch", "2",
              "--out", os.path.join(a.work, "blowup2"), "-q", "--no-plots")
    runs = [json.load(open(os.path.join(a.work, "blowup2", "runs", f)))
            for f in os.listdir(os.path.join(a.work, "blowup2", "runs")) if f.endswith(".json")]
    check("--batch 2, one lane blows up: that run failed with its own diagnosis, the other in its batch is done",
          r.returncode == 1 and sorted((x["status"], x.get("exit_code")) for x in runs) == [("failed", 1), ("ok", 0)]
          and any("FAILED" in x.get("diagnosis", "") and "nan" in x.get("diagnosis", "") for x in runs)
          and all(x.get("batch", {}).get("lanes") == 2 for x in runs),
          [(x["status"], x.get("diagnosis", "")[-200:]) for x in runs])
    r = study(os.path.join(a.source, "scenarios", "plant_dds.yaml"), "--grid", "seed=1,2", "--set", "duration_s=0.2",
              "--set", "mode=sil", "--batch", "2", "--out", os.path.join(a.work, "dds"), "-q", "--no-plots")
    check("--batch 2 with a scenario that cannot run in lockstep (a DDS task): its runs run one by one",
          r.returncode == 0 and "2 of 2 runs done, 0 failed" in r.stderr, r.stderr[-500:])

    return check.verdict()


if __name__ == "__main__":
    sys.exit(main())
