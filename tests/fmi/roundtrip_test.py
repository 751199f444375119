#!/usr/bin/python3
"""vmsim's plant exported as an FMU and run back inside vmsim as a `kind: fmu` task gives the native
plant's trajectory bit for bit (tests/fmi/CMakeLists.txt, ctest fmi.roundtrip):

- FMI 2.0 and 3.0, Co-Simulation (the FMU integrates with its own copy of vmsim's integrators) and
  Model Exchange (vmsim's integrator drives the FMU's derivatives), RK4 and Heun;
- against tests/fmi/native_plant.yaml run natively: every logged value has the same text (the CSV
  holds 17 significant digits, so equal text is equal doubles).
"""

import argparse
import csv
import os
import subprocess
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import Checks  # noqa: E402


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def columns(path):
    """Values by signal name (the header's units stripped: an FMU carries only FMI units)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [h.split(" [")[0] for h in rows[0]]
    return {n: [r[i] for r in rows[1:]] for i, n in enumerate(names)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vmsim", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    ok = Checks()
    native_yaml = os.path.join(a.source, "tests", "fmi", "native_plant.yaml")
    spec = yaml.safe_load(open(native_yaml))
    inputs = spec["model"][0]["inputs"]

    fmus = {}
    for v in (2, 3):
        fmus[v] = os.path.join(a.work, f"plant_fmi{v}.fmu")
        r = run([a.vmsim, "fmu", "export", "plant", "--fmi", str(v), "-o", fmus[v]])
        ok(f"export plant FMI {v}.0", r.returncode == 0, r.stderr)

    natives = {}
    for solver in ("rk4", "heun"):
        out = os.path.join(a.work, f"native_{solver}")
        r = run([a.vmsim, "run", native_yaml, "--out", out, "-q", "--set", f"model[0].solver={solver}"])
        ok(f"native plant, {solver}", r.returncode == 0, r.stderr)
        natives[solver] = columns(os.path.join(out, "log.csv"))

    # The FMU's structural parameter `solver` (an enumeration: euler 1, heun 2, rk3 3, rk4 4 ...).
    solver_index = {"heun": 2, "rk4": 4}
    cases = [(v, iface, solver) for v in (2, 3) for iface in ("cs", "me") for solver in ("rk4", "heun")]
    for v, iface, solver in cases:
        name = f"fmi{v}_{iface}_{solver}"
        task = {"kind": "fmu", "file": fmus[v], "name": "plant", "prefix": "", "interface": iface,
                "inputs": inputs}
        if iface == "me":
            task["solver"] = solver
        else:
            task["params"] = {"solver": solver_index[solver]}
        scenario = {"scenario": f"roundtrip_{name}", "duration_s": spec["duration_s"], "tasks": [task],
                    "outputs": spec["outputs"]}
        path = os.path.join(a.work, f"{name}.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(scenario, f, sort_keys=False)
        out = os.path.join(a.work, name)
        r = run([a.vmsim, "run", path, "--out", out, "-q"])
        ok(f"{name}: runs", r.returncode == 0, r.stderr)
        if r.returncode != 0:
            continue
        got = columns(os.path.join(out, "log.csv"))
        ref = natives[solver]
        missing = sorted(set(ref) - set(got))
        ok(f"{name}: every native signal is on the bus", not missing, missing[:5])
        differ = [n for n in ref if n in got and got[n] != ref[n]]
        first = ""
        if differ:
            n = differ[0]
            k = next(i for i, (x, y) in enumerate(zip(ref[n], got[n])) if x != y)
            first = f"{len(differ)} signals differ, first {n} at row {k}: native {ref[n][k]}, FMU {got[n][k]}"
        ok(f"{name}: {len(ref)} signals x {len(ref['t'])} rows equal to the native run bit for bit",
           not differ and len(got["t"]) == len(ref["t"]), first)

    r = run([a.vmsim, "validate", "-v", os.path.join(a.work, "fmi3_me_rk4.yaml")])
    ok("validate -v shows the FMU, its solver and its wiring",
       r.returncode == 0 and "fmu plant:" in r.stdout and "Model Exchange" in r.stdout
       and "63 continuous state(s)" in r.stdout and "valve_cmd_boom [Float64, 1] = 0.5 (held)" in r.stdout,
       r.stdout[-2000:] + r.stderr)
    return ok.verdict()


if __name__ == "__main__":
    sys.exit(main())
