#!/usr/bin/env python3
"""Every Embedded Coder fixture as a user takes it, against the plain C loop of its example main.

For each fixture folder (tests/ert/fixtures/NAME):
  1. `vmsim ert init` on a copy of the folder (as the generated folder a user has), then
     `vmsim validate` and `vmsim run` of the starter scenario it wrote, with the inputs set;
  2. the library built by the CMake helper (vmsim_add_ert_model, tests/ert/CMakeLists.txt) with the
     fixture's own model YAML;
  3. the library built by the gcc line of docs/ert.md (the shell block under "Without CMake", run
     as written with the fixture's folder, model, sources and exports), with the fixture's own YAML;
and the log of each run compared with the output of ert_main.c (the fixture's example main,
compiled with the same sources and flags), value for value: a port read at the tick's time in the
row of its step, a port marked `timing: step_end` one row later (the values after step k belong
to the time of step k + 1). The C++ class fixture must be refused with a pointer to the bridge.

  init_test.py --vmsim BIN --source DIR --fixtures BUILT_FIXTURES_DIR --work DIR [NAME ...]
"""

import argparse
import csv
import os
import re
import shutil
import subprocess
import sys

import yaml

# name: (init's extra arguments, example main's arguments after STEPS, steps, {input: value},
#        sources and exports of the gcc line (the fixture's CMake helper call), the CMake fixture YAML)
SHARED = "@shared"
FIXTURES = {
    "swing": ([], ["0.5"], 600, {"slew_cmd_rad": 0.5},
              ["swing.c", "swing_data.c", "rt_nonfinite.c", "rtGetInf.c", "rtGetNaN.c"],
              "swing_initialize swing_step swing_terminate swing_U swing_Y", "swing.yaml"),
    "tank": ([], ["1e-4", "1"], 80, {"pump_flow_m3ps": 1e-4, "drain_open": 1},
             ["tank.c", "tank_data.c"], "tank_initialize tank_step tank_terminate rtU rtY", "tank.yaml"),
    "valve": ([], ["2e5", "0.6"], 300, {"pressure_drop_Pa": 2e5, "opening_cmd": 0.6},
              ["valve.c", "sfun_orifice.c"], "valve_initialize valve_flow valve_terminate", "valve.yaml"),
    "msd": (["-I", SHARED, "-D", "MSD_STEP_SIZE=0.001"], ["10"], 2000, {"Force": 10.0},
            ["msd.c", "msd_data.c", SHARED + "/rt_nonfinite.c"],
            "msd_initialize msd_output msd_update msd_step msd_terminate rtU rtY", "msd.yaml"),
    "mr": (["-I", SHARED], ["2"], 400, {"Rate": 2.0}, ["mr.c", SHARED + "/rt_nonfinite.c"],
           "mr_initialize mr_step0 mr_step1 mr_step mr_terminate rtU rtY", "mr.yaml"),
    "lag": (["--step", "0.001"], ["2"], 500, {"u": 2.0}, ["lag.c"],
            "lag lag_initialize lag_step lag_terminate", "lag.yaml"),
    "gain": (["--step", "0.0005", "-I", SHARED], ["1.5", "1"], 100, {"u": 1.5, "mode": 1},
             ["gain.c", SHARED + "/rt_nonfinite.c"], "gain_initialize gain_custom", "gain.yaml"),
}
REFUSED = {"integ": ("C++ class interface", "vmsim_ert_bridge.h")}
# Shapes init does not handle, made from a fixture by one edit of its header: (fixture, header, the
# line, its replacement, words of the message)
EDITED = {
    "swing_int64": ("swing", "swing.h", "real_T slew_cmd_rad;", "int64_T slew_cmd_rad;",
                    ["input field 'slew_cmd_rad'", "int64_T", "convert it in the model"]),
    "swing_complex": ("swing", "swing.h", "real_T slew_angle_rad;", "creal_T slew_angle_rad;",
                      ["output field 'slew_angle_rad'", "complex (creal_T)"]),
    "tank_bus": ("tank", "tank.h", "real_T pump_flow_m3ps;", "struct { real_T q; real_T p; } pump_flow_m3ps;",
                 ["input field 'pump_flow_m3ps'", "structure (a bus port)"]),
}

failures = []


def fail(name, msg):
    failures.append("%s: %s" % (name, msg))
    print("FAIL %s: %s" % (name, msg), flush=True)


def run(argv, cwd=None, env=None):
    return subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def column(header, name):
    for i, h in enumerate(header):
        if h == name or h.split(" [")[0] == name:
            return i
    raise KeyError("no column %s in %s" % (name, header))


def doc_gcc_block(source):
    """The shell block of docs/ert.md that builds a model without CMake."""
    text = open(os.path.join(source, "docs", "ert.md"), encoding="utf-8").read()
    m = re.search(r"\*\*Without CMake\*\*.*?```sh\n(.*?)```", text, re.S)
    if not m:
        raise SystemExit("docs/ert.md: no ```sh block after 'Without CMake'")
    return m.group(1)


def main_loop(name, fx, cflags, sources, steps, args, work):
    """The example main compiled with the model's sources: its rows of outputs."""
    exe = os.path.join(work, "ert_main")
    cc = os.environ.get("CC", "cc").split()  # the compiler init builds with
    r = run(cc + ["-O2"] + cflags + sources + [os.path.join(fx, "ert_main.c"), "-o", exe, "-lm"])
    if r.returncode != 0:
        fail(name, "building ert_main.c failed:\n" + r.stderr)
        return None
    r = run([exe, str(steps)] + args)
    if r.returncode != 0:
        fail(name, "ert_main failed: " + r.stderr)
        return None
    rows = list(csv.reader(r.stdout.splitlines()))
    return rows[0], rows[1:]


def scenario(path, model_yaml, rate_hz, duration_s, inputs, signals):
    lines = ["scenario: %s" % os.path.splitext(os.path.basename(path))[0], "duration_s: %r" % duration_s,
             "model: []", "tasks:", "  - kind: ert", "    config: %s" % model_yaml, "    rate: %r" % rate_hz,
             "    inputs:"]
    lines += ["      %s: %r" % (k, v) for k, v in inputs.items()]
    lines += ["outputs:", "  logs:", "    - file: log.csv", "      signals: [%s]" % ", ".join(signals),
              "      rate: %r" % rate_hz]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def compare(name, what, model_yaml, log, expected):
    """The log against the example main's rows, per output as its timing says."""
    cfg = yaml.safe_load(open(model_yaml))
    header, rows = read_csv(log)
    eh, erows = expected
    checked = 0
    for f in cfg["outputs"]["fields"]:
        sig = f.get("signal", f["name"])
        c, e = column(header, sig), eh.index(f["name"])
        shift = 1 if f.get("timing", "tick") == "step_end" else 0
        n = min(len(rows) - shift, len(erows))
        if n < len(erows) - 1:
            fail(name, "%s: %d log rows for %d steps" % (what, len(rows), len(erows)))
            return
        for k in range(n):
            got, want = float(rows[k + shift][c]), float(erows[k][e])
            if got != want:
                fail(name, "%s: %s at step %d (t %s): log %r, the plain C loop %r (timing %s)"
                     % (what, sig, k, rows[k + shift][0], got, want, f.get("timing", "tick")))
                return
            checked += 1
    print("%s %s: %d values equal to the plain C loop's" % (name, what, checked), flush=True)


def run_scenario(name, what, vmsim, scen, work):
    r = run([vmsim, "validate", "-v", scen])
    if r.returncode != 0:
        fail(name, "%s: vmsim validate %s failed:\n%s%s" % (what, scen, r.stdout, r.stderr))
        return None
    if "Embedded Coder" not in r.stdout:
        fail(name, "%s: validate -v prints no model wiring:\n%s" % (what, r.stdout))
    out = os.path.join(work, "out")
    r = run([vmsim, "run", scen, "--mode", "sil", "--quiet", "--out", out])
    if r.returncode != 0 or "status: completed" not in r.stdout + r.stderr:
        fail(name, "%s: vmsim run %s failed:\n%s%s" % (what, scen, r.stdout, r.stderr))
        return None
    return out


def check_fixture(name, vmsim, source, built, work_root):
    init_args, main_args, steps, inputs, sources, exports, fixture_yaml = FIXTURES[name]
    shared = os.path.join(source, "tests", "ert", "fixtures", "shared")
    work = os.path.join(work_root, name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # a copy of the generated folder, without the fixture's own YAML: what a user has
    fx = os.path.join(work, name + "_ert_rtw")
    shutil.copytree(os.path.join(source, "tests", "ert", "fixtures", name), fx,
                    ignore=shutil.ignore_patterns("model.yaml*", "model_*.yaml"))
    args = [a.replace(SHARED, shared) for a in init_args]

    # 1. vmsim ert init, in the folder itself, then the starter scenario
    r = run([vmsim, "ert", "init", fx] + args)
    if r.returncode != 0:
        fail(name, "vmsim ert init failed (exit %d):\n%s%s" % (r.returncode, r.stdout, r.stderr))
        return
    for want in ("wrote: %s" % os.path.join(fx, name + ".yaml"), "check in", "then: vmsim validate"):
        if want not in r.stdout:
            fail(name, "init's report lacks %r:\n%s" % (want, r.stdout))
    m = re.search(r"^built: .*\n  (.*)$", r.stdout, re.M)
    cmd = m.group(1).split() if m else []
    cflags = [w for w in cmd if w.startswith("-I") or w.startswith("-D")]
    init_sources = [w for w in cmd if w.endswith(".c")]
    model_yaml = os.path.join(fx, name + ".yaml")
    cfg = yaml.safe_load(open(model_yaml))
    h = float(cfg["base_step_s"])
    rate = round(1.0 / h)
    # the starter scenario as written, its held inputs set to the test's values
    scen = os.path.join(fx, name + "_scenario.yaml")
    text = open(scen).read()
    for k, v in inputs.items():
        text, n = re.subn(r"^(      %s): 0$" % re.escape(k), r"\g<1>: %r" % v, text, flags=re.M)
        if n != 1:
            fail(name, "the starter scenario has no held input %s:\n%s" % (k, text))
            return
    text = re.sub(r"^duration_s: .*$", "duration_s: %r" % (steps * h), text, flags=re.M)
    open(scen, "w").write(text)
    expected = main_loop(name, fx, cflags, init_sources, steps, main_args, work)
    if expected is None:
        return
    out = run_scenario(name, "init", vmsim, scen, os.path.join(work, "init"))
    if out:
        compare(name, "vmsim ert init", model_yaml, os.path.join(out, name + ".csv"), expected)

    def fixture_signals(path):
        c = yaml.safe_load(open(path))
        return [f.get("signal", f["name"]) for f in c["outputs"]["fields"]]

    # 2. the CMake helper's library and the fixture's own YAML
    y = os.path.join(built, fixture_yaml)
    s = os.path.join(work, "cmake.yaml")
    scenario(s, y, rate, steps * h, inputs, fixture_signals(y))
    out = run_scenario(name, "cmake", vmsim, s, os.path.join(work, "cmake"))
    if out:
        compare(name, "CMake helper", y, os.path.join(out, "log.csv"), expected)

    # 3. the gcc line of docs/ert.md, as written
    gdir = os.path.join(work, "gcc")
    os.makedirs(gdir)
    srcs = " ".join(x.replace(SHARED, shared) if x.startswith(SHARED) else os.path.join(fx, x) for x in sources)
    flags = []
    for opt, val in zip(args[0::2], args[1::2]):
        if opt in ("-I", "-D"):
            flags += [opt, val]
    env = dict(os.environ, D=fx, M=name, SOURCES=srcs, EXPORTS=exports, VMSIM_SRC=source, FLAGS=" ".join(flags))
    # the block's first lines set these variables for its example; here they come from the environment
    body = "\n".join(l for l in doc_gcc_block(source).splitlines() if not re.match(r"^(%s)=" % "|".join(
        ("D", "M", "SOURCES", "EXPORTS", "VMSIM_SRC", "FLAGS")), l))
    r = run(["bash", "-euc", body], cwd=gdir, env=env)
    lib = os.path.join(gdir, "lib%s.so" % name)
    if r.returncode != 0 or not os.path.exists(lib):
        fail(name, "the gcc line of docs/ert.md failed:\n%s\n%s%s" % (body, r.stdout, r.stderr))
        return
    text = re.sub(r"^library: .*$", "library: ./lib%s.so" % name, open(y).read(), flags=re.M)
    gy = os.path.join(gdir, name + ".yaml")
    open(gy, "w").write(text)
    s = os.path.join(gdir, "scenario.yaml")
    scenario(s, name + ".yaml", rate, steps * h, inputs, fixture_signals(gy))
    out = run_scenario(name, "gcc", vmsim, s, gdir)
    if out:
        compare(name, "gcc line of docs/ert.md", gy, os.path.join(out, "log.csv"), expected)


def check_refused(name, vmsim, source, work_root):
    words, hint = REFUSED[name]
    work = os.path.join(work_root, name)
    shutil.rmtree(work, ignore_errors=True)
    fx = os.path.join(work, name)
    shutil.copytree(os.path.join(source, "tests", "ert", "fixtures", name), fx)
    r = run([vmsim, "ert", "init", fx])
    if r.returncode != 2 or words not in r.stderr or hint not in r.stderr:
        fail(name, "vmsim ert init should refuse it (exit 2, naming the %s and %s); exit %d:\n%s%s"
             % (words, hint, r.returncode, r.stdout, r.stderr))
    elif os.path.exists(os.path.join(fx, name + ".yaml")):
        fail(name, "refused, but wrote %s.yaml" % name)
    else:
        print("%s: refused: %s" % (name, r.stderr.strip().splitlines()[0][:160]), flush=True)


def check_edited(name, vmsim, source, work_root):
    fixture, header, line, new, words = EDITED[name]
    work = os.path.join(work_root, name)
    shutil.rmtree(work, ignore_errors=True)
    fx = os.path.join(work, fixture + "_ert_rtw")
    shutil.copytree(os.path.join(source, "tests", "ert", "fixtures", fixture), fx)
    path = os.path.join(fx, header)
    text = open(path).read()
    if line not in text:
        fail(name, "%s has no line %r" % (header, line))
        return
    open(path, "w").write(text.replace(line, new))
    r = run([vmsim, "ert", "init", fx])
    missing = [w for w in words if w not in r.stderr]
    if r.returncode != 2 or missing:
        fail(name, "vmsim ert init should refuse it (exit 2, naming %s); exit %d:\n%s%s"
             % (missing, r.returncode, r.stdout, r.stderr))
    elif os.path.exists(os.path.join(fx, fixture + ".yaml")):
        fail(name, "refused, but wrote %s.yaml" % fixture)
    else:
        print("%s: refused: %s" % (name, r.stderr.strip().splitlines()[0][:200]), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vmsim", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--fixtures", required=True, help="the build's fixture folder (CMake helper libraries)")
    ap.add_argument("--work", required=True)
    ap.add_argument("names", nargs="*")
    a = ap.parse_args()
    names = a.names or list(FIXTURES) + list(REFUSED) + list(EDITED)
    for n in names:
        if n in REFUSED:
            check_refused(n, a.vmsim, a.source, a.work)
        elif n in EDITED:
            check_edited(n, a.vmsim, a.source, a.work)
        elif n in FIXTURES:
            check_fixture(n, a.vmsim, a.source, a.fixtures, a.work)
        else:
            raise SystemExit("unknown fixture " + n)
    if failures:
        print("%d failure(s):\n  %s" % (len(failures), "\n  ".join(failures)))
        return 1
    print("all %d fixtures: OK" % len(names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
