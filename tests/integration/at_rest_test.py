#!/usr/bin/python3
"""Every shipped scenario with the plant starts at rest: with nobody acting (operator channels and
sources neutral, no automation, the drive controller on neutral pedals, no extra tasks), the
chassis' roll and pitch stay within 1 mrad of their start for the first 5 s of SIL. The same run
from the state as given (`initial: as_given`) must fail that check: it is a check that can fail.

Usage: at_rest_test.py --vmsim BIN --scenarios DIR --work DIR
Exit 0 when every plant scenario holds still; otherwise 1, with the measured deviations.
"""

import argparse
import csv
import glob
import os
import subprocess
import sys

import yaml

DURATION_S = 5.0
LIMIT_RAD = 1e-3
LOG = "rest.csv"


def plant_index(scn):
    """Index of the plant in the scenario's model list (None when it has none; -1 for a single map)."""
    models = scn.get("model")
    if isinstance(models, dict):
        return -1 if models.get("name") == "plant" else None
    for i, m in enumerate(models or []):
        if isinstance(m, dict) and m.get("name") == "plant":
            return i
    return None


def neutral(scn):
    """--set overrides: 5 s, nobody acting, only the roll/pitch log."""
    sets = [f"duration_s={DURATION_S}", "operator={}",
            f"outputs.logs=[{{file: {LOG}, signals: [chassis_roll_rad, chassis_pitch_rad], decimation: 4}}]"]
    if "automation" in scn:
        sets.append("automation={mode: none}")
    if "tasks" in scn:
        sets.append("tasks=[]")
    if scn.get("controller", {}).get("drive", {}).get("mode") == "automation":
        sets.append("controller.drive.mode=pedals")
    return sets


def deviation(vmsim, path, out, extra):
    cmd = [vmsim, "run", path, "--mode", "sil", "-q", "--out", out]
    for s in extra:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"FAIL: {' '.join(cmd)} exited with {r.returncode}:\n{r.stdout}{r.stderr}")
    with open(os.path.join(out, LOG), newline="") as f:
        rows = list(csv.reader(f))
    head = [h.split(" [")[0] for h in rows[0]]
    data = [[float(v) for v in row] for row in rows[1:]]
    if not data or data[-1][0] < DURATION_S - 0.1:
        raise SystemExit(f"FAIL: {path}: the log ends at {data[-1][0] if data else 0} s, not {DURATION_S} s")
    out_dev = {}
    for name in ("chassis_roll_rad", "chassis_pitch_rad"):
        k = head.index(name)
        start = data[0][k]
        out_dev[name] = (start, max(abs(row[k] - start) for row in data))
    return out_dev


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--vmsim", required=True)
    p.add_argument("--scenarios", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    failed, checked = [], 0
    for path in sorted(glob.glob(os.path.join(a.scenarios, "*.yaml"))):
        with open(path) as f:
            scn = yaml.safe_load(f)
        idx = plant_index(scn)
        if idx is None:
            continue
        name = os.path.splitext(os.path.basename(path))[0]
        checked += 1
        dev = deviation(a.vmsim, path, os.path.join(a.work, name), neutral(scn))
        for sig, (start, d) in dev.items():
            ok = d < LIMIT_RAD
            print(f"{'ok  ' if ok else 'FAIL'} {name}: {sig} starts at {start:+.5f} rad, "
                  f"max deviation over {DURATION_S:g} s {d * 1e6:.2f} urad (limit {LIMIT_RAD * 1e6:g} urad)")
            if not ok:
                failed.append((name, sig))
        if checked == 1:
            # the check can fail: the same run from the state as given rings
            key = "model.initial" if idx == -1 else f"model[{idx}].initial"
            given = deviation(a.vmsim, path, os.path.join(a.work, name + "_as_given"),
                              neutral(scn) + [f"{key}=as_given"])
            worst = max(d for _, d in given.values())
            ok = worst > LIMIT_RAD
            print(f"{'ok  ' if ok else 'FAIL'} {name} as given: max deviation {worst * 1e3:.2f} mrad "
                  f"(the check must see this)")
            if not ok:
                failed.append((name, "as_given"))
    if checked == 0:
        print("FAIL: no scenario with the plant in " + a.scenarios)
        return 1
    print(f"{checked} plant scenario(s), {len(failed)} failure(s)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
