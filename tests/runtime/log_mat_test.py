#!/usr/bin/env python3
"""A MAT log holds what the CSV log of the same signals holds, to the bit, with the units.

  log_mat_test.py VMSIM SOURCE_DIR WORK_DIR

Runs scenarios/vehicle_demo.yaml with two logs of every signal, `a.csv` and `a.mat` (its kind
from the extension), for 1 s in SIL (direct writing) and for 0.3 s in real time (the writer
thread), and compares scipy.io.loadmat's struct with the CSV: the same times and values bit for
bit, every signal's field in the table `a_signals` with its unit, `a_units` the same units.
About 1 s.
"""

import csv
import os
import shutil
import subprocess
import sys

import numpy as np
import scipy.io

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, fail  # noqa: E402


def text(x):
    """A MATLAB char array as loadmat(squeeze_me=True) gives it: a str, or an empty array."""
    return x if isinstance(x, str) else "".join(np.asarray(x).ravel().tolist())


def read_csv(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r)
        rows = [[float(v) for v in row] for row in r]
    names = [h.rpartition(" [")[0] for h in header]
    units = [h.rpartition(" [")[2][:-1] for h in header]
    return names, units, np.array(rows, dtype=np.float64).reshape(len(rows), len(header))


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return False
    both_nan = np.isnan(a) & np.isnan(b)
    return bool(np.all((a.view(np.uint64) == b.view(np.uint64)) | both_nan))


def compare(vmsim, root, work, mode, duration):
    out = os.path.join(work, mode)
    shutil.rmtree(out, ignore_errors=True)
    logs = '[{file: a.csv, signals: "*"}, {file: a.mat, signals: "*"}]'
    p = subprocess.run([vmsim, "run", os.path.join(root, "scenarios", "vehicle_demo.yaml"), "--mode", mode,
                        "--duration", str(duration), "--out", out, "--quiet", "--set", "outputs.logs=" + logs],
                       cwd=root, capture_output=True, text=True)
    check(p.returncode == 0, f"{mode}: vmsim run exits 0" + ("" if p.returncode == 0 else ": " + p.stderr))
    check(os.path.exists(os.path.join(out, "a.mat")) and not os.path.exists(os.path.join(out, "a.mat.part")),
          f"{mode}: a.mat renamed from .part at the end")
    names, units, rows = read_csv(os.path.join(out, "a.csv"))
    m = scipy.io.loadmat(os.path.join(out, "a.mat"), squeeze_me=True, struct_as_record=False)
    check({"a", "a_units", "a_signals"} <= set(m), f"{mode}: a.mat holds a, a_units and a_signals")
    data, unit_struct, table = m["a"], m["a_units"], m["a_signals"]
    check(table.shape == (len(names), 3), f"{mode}: a_signals has a row for each of the {len(names)} columns")
    fields = [text(table[i, 0]) for i in range(len(names))]
    check([text(table[i, 1]) for i in range(len(names))] == ["t"] + names[1:],
          f"{mode}: a_signals names the bus signals in the CSV's order")
    check([text(table[i, 2]) for i in range(len(names))] == units, f"{mode}: a_signals has the CSV's units")
    check(fields[0] == "time" and "operator_steering_wheel_angle_rad" in fields,
          f"{mode}: fields time, operator_steering_wheel_angle_rad ... (of operator.steering_wheel_angle_rad)")
    check(len(set(fields)) == len(fields), f"{mode}: {len(fields)} distinct fields")
    check(rows.shape[0] > 10, f"{mode}: {rows.shape[0]} rows")
    for i, f in enumerate(fields):
        col = np.atleast_1d(getattr(data, f))
        if not same_bits(col, rows[:, i]):
            fail(f"{mode}: field {f} differs from the CSV's column {names[i]}")
        if text(getattr(unit_struct, f)) != units[i]:
            fail(f"{mode}: a_units.{f} is '{text(getattr(unit_struct, f))}', the CSV says '{units[i]}'")
    check(True, f"{mode}: every field equals its CSV column bit for bit, and a_units has its unit")


def main():
    vmsim, root, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    compare(vmsim, root, work, "sil", 1)
    compare(vmsim, root, work, "realtime", 0.3)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
