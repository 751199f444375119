#!/usr/bin/python3
"""One exported FMU checked from outside vmsim (tests/fmi/CMakeLists.txt):
1. `vmsim fmu export MODEL --fmi V` writes the FMU, with the zip layout of the standard;
2. its modelDescription.xml validates against the standard's XSD (xmllint, tests/fmi/schema/);
3. its binary exports exactly the functions of the standard's C interface (44 for FMI 2.0 with
   both interfaces, 75 for FMI 3.0) and nothing else;
4. the test importer fmu_master steps the FMU against the native vmsim run of
   tests/fmi/native_MODEL.yaml (Co-Simulation bit for bit, state get/set and serialisation, no
   allocation in DoStep, Model Exchange within 1e-8 or, for a discrete model, bit for bit with
   time events; directional and adjoint derivatives against its own differences, and zero outside
   the dependencies the description declares).
"""

import argparse
import os
import shutil
import subprocess
import sys
import zipfile

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, fail  # noqa: E402
import fmi_functions  # noqa: E402

# The standard's lists (tests/support/fmi_functions.py): an exported model offers both interfaces,
# 44 functions for FMI 2.0 and 75 for FMI 3.0.
REQUIRED = {2: fmi_functions.required(2), 3: fmi_functions.required(3)}
REQUIRED_COUNT = {2: 44, 3: 75}


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        fail(f"{' '.join(cmd)} exited {p.returncode}:\n{p.stdout}{p.stderr}")
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vmsim", required=True)
    ap.add_argument("--master", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--fmi", type=int, choices=(2, 3), required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    v, m = a.fmi, a.model
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    fmu = os.path.join(a.work, f"{m}.fmu")

    run([a.vmsim, "fmu", "export", m, "--fmi", str(v), "-o", fmu])
    check(os.path.isfile(fmu) and not os.path.exists(fmu + ".part"), f"vmsim fmu export wrote {fmu}")
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        z.extractall(os.path.join(a.work, "fmu"))
    d = os.path.join(a.work, "fmu")
    platform = "linux64" if v == 2 else "x86_64-linux"
    binary = f"binaries/{platform}/{m}.so"
    for want in ("modelDescription.xml", binary, "documentation/index.html", "sources/CMakeLists.txt",
                 f"sources/generated/{m}/{m}.cpp"):
        check(want in names, f"the FMU holds {want}")
    if v == 3:
        check("sources/buildDescription.xml" in names, "the FMU holds sources/buildDescription.xml")

    xsd = os.path.join(a.source, "tests", "fmi", "schema", f"{v}.0", f"fmi{v}ModelDescription.xsd")
    p = subprocess.run(["xmllint", "--noout", "--schema", xsd, os.path.join(d, "modelDescription.xml")],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"modelDescription.xml validates against the FMI {v}.0 XSD: {p.stderr.strip()}")
    if v == 3:
        p = subprocess.run(["xmllint", "--noout", "--schema",
                            os.path.join(a.source, "tests", "fmi", "schema", "3.0", "fmi3BuildDescription.xsd"),
                            os.path.join(d, "sources", "buildDescription.xml")], capture_output=True, text=True)
        check(p.returncode == 0, f"buildDescription.xml validates against the FMI 3.0 XSD: {p.stderr.strip()}")

    try:
        symbols = fmi_functions.exported_symbols(os.path.join(d, binary))
    except RuntimeError as e:
        fail(str(e))
    exported = {s for s, kind in symbols.items() if kind in "TtWiV"}
    required = REQUIRED[v]
    check(len(required) == REQUIRED_COUNT[v], f"the standard's list: {len(required)} functions")
    check(exported == required, f"the binary exports exactly the {len(required)} functions of FMI {v}.0"
          + (f": missing {sorted(required - exported)}, extra {sorted(exported - required)}"
             if exported != required else ""))

    native = os.path.join(a.source, "tests", "fmi", f"native_{m}.yaml")
    if not os.path.isfile(native):
        fail(f"no native reference run for {m}: write tests/fmi/native_{m}.yaml (held inputs, every output "
             "logged at the model's rate) so the test importer can compare the FMU with it")
    out = os.path.join(a.work, "native")
    run([a.vmsim, "run", native, "-q", "--out", out])
    with open(native, encoding="utf-8") as f:
        inputs = yaml.safe_load(f)["model"][0].get("inputs", {})
    p = subprocess.run([a.master, d, str(v), os.path.join(out, "log.csv")]
                       + [f"{k}={val}" for k, val in inputs.items()], capture_output=True, text=True)
    print(p.stdout + p.stderr, flush=True)
    check(p.returncode == 0, f"the test importer fmu_master passes on {m}, FMI {v}.0 (exit {p.returncode})")


if __name__ == "__main__":
    main()
