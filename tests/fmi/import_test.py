#!/usr/bin/python3
"""The `fmu` task kind (runtime/fmi/import) on the hand-written test FMUs (tests/fmi/test_fmus),
each run with `vmsim run` and judged from its CSV log against what is known without the importer:
- bouncing_ball (FMI 2.0 and 3.0, Model Exchange, a state event): the impacts at the times of the
  closed-form solution, the energy between them e^(2k) h0 and constant, the ball at rest after;
- van_der_pol (FMI 2.0 and 3.0, Model Exchange): a reference solution computed here (RK4 at a step
  a hundred times smaller), and the same RK4 at the task's step;
- stair (FMI 2.0 and 3.0, Model Exchange, time events): counter = floor(t) + 1 at every logged time,
  with the events on the task's ticks and between them;
- feedthrough and feedthrough3 (Co-Simulation, every type): held numbers and bus signals converted
  to the FMU's types (rounding half away from zero, saturation, Booleans), String and Binary
  parameters from `params:`;
- resource and resource3: the number the FMU reads from its resources;
- refusals, exit 2 with the file and the reason: not a zip, no binary for this platform, a missing
  file, an unknown parameter or input, `interface: cs` on a Model Exchange FMU, and an FMU that
  refuses to instantiate (a wrong guid, a missing resource), its logger's message relayed;
- `vmsim validate -v` lists the FMUs' variables and wiring.

Usage: import_test.py --vmsim BIN --fmus DIR --source SRC --work DIR
Exit 0 when every check holds, 1 otherwise (listing the failed checks).
"""

import argparse
import csv
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import zipfile

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import checks  # noqa: E402

check = checks.Checks()

BASE_HZ = 1000  # every scenario's base rate: 1 ms ticks, every row of a log with decimation 1
# [s] how closely the importer locates a state event (its event_tolerance_s is 1e-10 by default;
# the bounds below allow ten times that)
EVENT_LOCATION_S = 1e-9
REST_SPEED = 0.01  # [m/s] bouncing_ball.c: below this speed after an impact the ball rests


class Runner:
    """Writes scenarios into the work folder and runs vmsim there, with TMPDIR a folder of its own:
    whatever a run leaves in it (an FMU unpacked and not removed) is noted and cleared."""

    def __init__(self, a):
        self.a = a
        self.tmp = os.path.join(a.work, "tmp")
        os.makedirs(self.tmp)
        self.env = dict(os.environ, TMPDIR=self.tmp)
        self.left = []

    def _vmsim(self, *args):
        p = subprocess.run([self.a.vmsim, *args], capture_output=True, text=True, cwd=self.a.work, env=self.env)
        left = os.listdir(self.tmp)
        if left:
            self.left.append((os.path.basename(args[1]), left))
            shutil.rmtree(self.tmp)
            os.makedirs(self.tmp)
        return p

    def scenario(self, name, tasks, logs=None, duration=1.0):
        doc = {"scenario": name, "duration_s": duration, "base_rate_hz": BASE_HZ, "tasks": tasks}
        if logs:
            doc["outputs"] = {"logs": logs}
        path = os.path.join(self.a.work, name + ".yaml")
        with open(path, "w", encoding="utf-8") as f:
            yaml.safe_dump(doc, f, sort_keys=False)
        return path

    def run(self, scenario, *args):
        out = os.path.join(self.a.work, "out", os.path.splitext(os.path.basename(scenario))[0])
        return self._vmsim("run", scenario, "-q", "--out", out, *args), out

    def validate(self, scenario):
        return self._vmsim("validate", "-v", scenario)


def read_log(path):
    """{column name without its unit: [values]} of a CSV log; {} when it cannot be read."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError:
        return {}
    names = [c.split(" [")[0] for c in rows[0]]
    cols = {n: [] for n in names}
    for r in rows[1:]:
        for n, x in zip(names, r):
            cols[n].append(float(x))
    return cols


def ran(what, p, log):
    ok = p.returncode == 0 and bool(log)
    check(f"{what}: vmsim run exits 0 and writes its log", ok, (p.returncode, p.stderr[-600:]))
    return ok


# ---- bouncing ball ------------------------------------------------------------------------------

def expected_impacts(g, e, h0, until):
    """[(t_k, speed after impact k, rests)] of the closed-form solution: the first impact at
    t1 = sqrt(2 h0 / g) with speed v1 = g t1, each next one 2 e^k v1 / g later."""
    v = math.sqrt(2 * g * h0)
    t = math.sqrt(2 * h0 / g)
    out = []
    while t < until:
        after = e * v
        rests = after < REST_SPEED
        out.append((t, 0.0 if rests else after, rests))
        if rests:
            break
        t += 2 * after / g
        v = after
    return out


def check_ball(what, log, g, e, h0):
    t, h, v = log.get("t", []), log.get("ball.h", []), log.get("ball.v", [])
    if not (t and len(h) == len(t) and len(v) == len(t)):
        check(f"{what}: the log has ball.h and ball.v", False, sorted(log))
        return
    check(f"{what}: h = h0 = {h0} m, v = 0 at t = 0 (params set before initialisation)", h[0] == h0 and v[0] == 0.0,
          (h[0], v[0]))
    v1 = math.sqrt(2 * g * h0)
    want = expected_impacts(g, e, h0, t[-1])
    # An impact is where v grows from one row to the next: in flight it only falls, by g per second.
    hits = [i for i in range(1, len(t)) if v[i] > v[i - 1]]
    check(f"{what}: {len(want)} impacts in {t[-1]:g} s", len(hits) == len(want),
          (len(hits), [round(t[i], 4) for i in hits][:40]))
    # The impact's time from the last row before it: the flight is the parabola h + v tau - g tau^2 / 2
    # (RK4 integrates it exactly). An impact located dt = EVENT_LOCATION_S late is itself dt late and
    # delays the later ones: the flight after it starts v dt below the ground (dt / e more) with a
    # speed e g dt too high (2 e dt more, and e times that in each flight after): at most
    # c = 1 + 1/e + 2e / (1 - e) times dt per impact, k c dt for the k-th (c = 7.1 for e = 0.7).
    c = 1 + 1 / e + 2 * e / (1 - e)
    worst, worst_k = 0.0, 0
    for k, (i, (tk, _, _)) in enumerate(zip(hits, want), start=1):
        tau = (v[i - 1] + math.sqrt(v[i - 1] ** 2 + 2 * g * h[i - 1])) / g
        err = abs(t[i - 1] + tau - tk) / (k * c * EVENT_LOCATION_S)
        if err > worst:
            worst, worst_k = err, k
    check(f"{what}: the impacts at t1 + sum 2 e^i v1 / g, the k-th within k x {c:.3g} x {EVENT_LOCATION_S:g} s",
          worst <= 1.0, f"impact {worst_k}: {worst:.3g} x its tolerance")
    # Energy per mass over g between impacts k and k + 1: the apex height e^(2k) h0. An impact located
    # dt late loses (1 - e^2) v dt of it; summed over the impacts, at most 2 v1 dt. Within a flight
    # RK4 is exact: the energy changes by rounding alone (well below 1e-11 m over 1000 steps).
    tol = 2 * v1 * EVENT_LOCATION_S
    bounds = [0] + hits + [len(t)]
    worst_apex, worst_spread = (0.0, 0), (0.0, 0)
    for k in range(len(bounds) - 1):
        lo, hi = bounds[k], bounds[k + 1]
        if k == len(want) and want and want[-1][2]:
            break  # at rest: checked below
        energy = [h[i] + v[i] ** 2 / (2 * g) for i in range(lo, hi)]
        apex = e ** (2 * k) * h0
        worst_apex = max(worst_apex, (max(abs(x - apex) for x in energy), k))
        worst_spread = max(worst_spread, (max(energy) - min(energy), k))
    check(f"{what}: the energy between impacts k and k + 1 is the apex height e^(2k) h0, within {tol:.2g} m",
          worst_apex[0] <= tol, f"after impact {worst_apex[1]}: off by {worst_apex[0]:.3g} m")
    check(f"{what}: the energy is constant within each flight (1e-11 m: RK4 is exact on a parabola)",
          worst_spread[0] <= 1e-11, f"after impact {worst_spread[1]}: spread {worst_spread[0]:.3g} m")
    check(f"{what}: the ball never sinks below the ground by more than v1 x {EVENT_LOCATION_S:g} s",
          min(h) >= -v1 * EVENT_LOCATION_S, min(h))
    if want and want[-1][2] and len(hits) == len(want):
        rest = hits[-1]
        # at rest from the last impact on: v exactly 0, h where the impact left it, below 0 by the
        # speed (< REST_SPEED / e) times the location's lateness: 1.5e-11 m at most
        still = all(x == 0.0 for x in v[rest:]) and all(abs(x) <= 1e-9 for x in h[rest:]) \
            and len(set(h[rest:])) == 1
        check(f"{what}: at rest after t = {want[-1][0]:.4f} s: v = 0, h constant within 1e-9 m of the ground",
              still, (h[rest:rest + 3], v[rest:rest + 3]))


# ---- van der Pol --------------------------------------------------------------------------------

def rk4_van_der_pol(mu, h, steps, every=1):
    """Classical RK4 of the van der Pol oscillator from (2, 0): every `every`-th point."""
    def f(a, b):
        return b, mu * (1 - a * a) * b - a

    x0, x1 = 2.0, 0.0
    out = [(x0, x1)]
    for n in range(1, steps + 1):
        k1 = f(x0, x1)
        k2 = f(x0 + h / 2 * k1[0], x1 + h / 2 * k1[1])
        k3 = f(x0 + h / 2 * k2[0], x1 + h / 2 * k2[1])
        k4 = f(x0 + h * k3[0], x1 + h * k3[1])
        x0 += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        x1 += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        if n % every == 0:
            out.append((x0, x1))
    return out


def check_van_der_pol(what, log, mu, period, duration):
    t = log.get("t", [])
    x = list(zip(log.get("vdp.x0", []), log.get("vdp.x1", [])))
    steps = round(duration / period)
    if len(x) != len(t) or len(t) < steps + 1:
        check(f"{what}: the log has vdp.x0 and vdp.x1 at every tick", False, (len(t), len(x), sorted(log)))
        return
    x = x[:steps + 1]
    same = rk4_van_der_pol(mu, period, steps)
    half = rk4_van_der_pol(mu, period / 2, 2 * steps, every=2)
    ref = rk4_van_der_pol(mu, period / 100, 100 * steps, every=100)  # error 1e-8 of RK4's at the period
    # RK4's global error at the task's step, by Richardson: (x_h - x_h/2) 16/15; the tolerance is
    # twice it (the estimate is good to O(h^5)), with 1e-12 for rounding.
    rk4_error = max(abs(a[j] - b[j]) * 16 / 15 for a, b in zip(same, half) for j in (0, 1))
    tol = 2 * rk4_error + 1e-12
    err = max(abs(a[j] - r[j]) for a, r in zip(x, ref) for j in (0, 1))
    end = abs(x[-1][0] - ref[-1][0])
    check(f"{what}: x0(10 s) and the whole trajectory within twice RK4's error at {period:g} s "
          f"({tol:.2g}) of the reference", err <= tol and end <= tol,
          f"x0(10 s) = {x[-1][0]!r}, reference {ref[-1][0]!r}; largest error {err:.3g}")
    # The same method at the same step: the two differ by rounding only (1e-16 a step, 1000 steps
    # on a stable limit cycle).
    err = max(abs(a[j] - s[j]) for a, s in zip(x, same) for j in (0, 1))
    check(f"{what}: the importer's rk4 is classical RK4 at {period:g} s (within 1e-11 of it)", err <= 1e-11,
          f"largest difference {err:.3g}")


# ---- stair --------------------------------------------------------------------------------------

def check_stair(what, log, period_ms):
    """The convention at a time event: the importer integrates up to t_k, handles the event there
    (Event Mode, the discrete update) and only then reads the outputs; the standard's value at t_k
    is the one after the event iteration (superdense time: the last instant of t_k), which the
    task publishes at its tick t_k. So at t = 1 s the counter already is 2."""
    t, c = log.get("t", []), log.get("stair.counter", [])
    if not t or len(c) != len(t):
        check(f"{what}: the log has stair.counter", False, sorted(log))
        return
    bad = []
    for ti, ci in zip(t, c):
        ms = round(ti * 1000)  # the tick's time in whole milliseconds: no rounding of t decides
        if abs(ti * 1000 - ms) > 1e-6 or ms % period_ms:
            bad.append(("not a tick of the task", ti))
        elif ci != ms // 1000 + 1:
            bad.append((ti, ci))
    check(f"{what}: counter = floor(t) + 1 at every logged time, t = 1, 2 ... s included "
          f"({len(t)} rows)", not bad, bad[:8])


# ---- feedthrough --------------------------------------------------------------------------------

def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def check_values(what, log, want, first_row):
    """Every row from first_row on holds the wanted value in each column (exactly)."""
    bad = {}
    for col, value in want.items():
        got = log.get(col)
        if got is None:
            bad[col] = "no column"
        elif any(x != value for x in got[first_row:]):
            bad[col] = (sorted(set(got[first_row:]))[:4], value)
    check(f"{what}: {len(want)} outputs as expected in every row", not bad, bad)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--vmsim", required=True)
    p.add_argument("--fmus", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(os.path.join(a.work, "fmus"))
    r = Runner(a)
    for f in os.listdir(a.fmus):
        if f.endswith(".fmu"):
            shutil.copy(os.path.join(a.fmus, f), os.path.join(a.work, "fmus", f))

    def fmu(name):
        return f"fmus/{name}.fmu"

    every_tick = [{"file": "log.csv", "signals": "*", "decimation": 1}]

    # Bouncing ball: FMI 2.0 with its defaults (rests at 2.55 s), FMI 3.0 with other parameters
    # (e tunable, h0 fixed, both from params:; rests at 4.96 s).
    for what, name, duration, params in (("bouncing_ball (FMI 2.0)", "bouncing_ball", 3.0, {}),
                                          ("bouncing_ball3 (FMI 3.0)", "bouncing_ball3", 5.5, {"e": 0.8, "h0": 1.5})):
        task = {"kind": "fmu", "file": fmu(name), "name": "ball", "interface": "me", "solver": "rk4", "rate": 1000}
        if params:
            task["params"] = params
        sc = r.scenario("fmu_" + name, [task], every_tick, duration)
        run, out = r.run(sc)
        log = read_log(os.path.join(out, "log.csv"))
        if ran(what, run, log):
            check_ball(what, log, 9.81, params.get("e", 0.7), params.get("h0", 1.0))

    # Van der Pol at 100 Hz: a step large enough that RK4's error (1e-9 to 1e-7) tells it from
    # rk3 (1e-6) and heun (1e-4).
    for what, name, mu in (("van_der_pol (FMI 2.0)", "van_der_pol", 1.0),
                           ("van_der_pol3 (FMI 3.0)", "van_der_pol3", 1.5)):
        task = {"kind": "fmu", "file": fmu(name), "name": "vdp", "solver": "rk4", "rate": 100}
        if mu != 1.0:
            task["params"] = {"mu": mu}
        # 10.01 s: the last row, the output at 10 s, is logged at the tick of 10 s
        sc = r.scenario("fmu_" + name, [task], [{"file": "log.csv", "signals": "vdp.*", "rate": 100}], 10.01)
        run, out = r.run(sc)
        log = read_log(os.path.join(out, "log.csv"))
        if ran(what, run, log):
            check_van_der_pol(what, log, mu, 0.01, 10.0)

    # Stair: at 1 kHz the time events fall on ticks; every 3 ms they fall inside a step (but 3 s).
    for what, name, period_ms in (("stair (FMI 2.0), events on ticks", "stair", 1),
                                  ("stair3 (FMI 3.0), events inside steps", "stair3", 3)):
        rate = {"period_s": period_ms / 1000}
        task = {"kind": "fmu", "file": fmu(name), "name": "stair", "rate": rate}
        sc = r.scenario("fmu_" + name, [task], [{"file": "log.csv", "signals": "stair.*", "rate": rate}], 3.5)
        run, out = r.run(sc)
        log = read_log(os.path.join(out, "log.csv"))
        if ran(what, run, log):
            check_stair(what, log, period_ms)

    # Every type: held numbers, bus signals (with gain and offset), params; the resource FMUs.
    tasks = [
        {"kind": "fmu", "file": fmu("feedthrough"), "name": "ft", "params": {"gain": 3, "label": "hello world"},
         "inputs": {"real_in": 2.5, "int_in": 2.6, "bool_in": 0.3, "enum_in": 2}},
        {"kind": "fmu", "file": fmu("feedthrough"), "name": "ft_b",
         "inputs": {"real_in": {"signal": "ft.real_gain_out", "gain": 2, "offset": 1}, "int_in": -2.5,
                    "bool_in": "ft.bool_out", "enum_in": 3}},
        {"kind": "fmu", "file": fmu("feedthrough3"), "name": "ft3",
         "params": {"label": "vmsim-fmu", "blob": "deadbeef"},
         "inputs": {"Float32_in": 0.1, "Float64_in": "ft.real_gain_out", "Int8_in": -2.5, "UInt8_in": 2.6,
                    "Int16_in": 2.5, "UInt16_in": 65535.4, "Int32_in": -40000.4, "UInt32_in": 4000000000,
                    "Int64_in": {"signal": "ft.int_out", "gain": 2, "offset": 1}, "UInt64_in": 12345.5,
                    "Boolean_in": 0.3, "Enumeration_in": 3}},
        {"kind": "fmu", "file": fmu("feedthrough3"), "name": "ft3_sat",
         "inputs": {"Float32_in": 3, "Float64_in": -1e300, "Int8_in": 300, "UInt8_in": -1, "Int16_in": -40000,
                    "UInt16_in": 70000, "Int32_in": 3e9, "UInt32_in": -5, "Int64_in": -1e19, "UInt64_in": 1e20,
                    "Boolean_in": -0.3, "Enumeration_in": 1}},
        {"kind": "fmu", "file": fmu("feedthrough3"), "name": "ft3_start"},
        {"kind": "fmu", "file": fmu("resource")},  # name and prefix by default: resource.
        {"kind": "fmu", "file": fmu("resource3"), "name": "res3"},
    ]
    sc_types = r.scenario("fmu_types", tasks, every_tick, 0.01)
    run, out = r.run(sc_types)
    log = read_log(os.path.join(out, "log.csv"))
    if ran("feedthrough, feedthrough3, resource, resource3", run, log):
        # held numbers and params from the first row on; bus signals from the third (a task reads
        # the bus as the tick before left it)
        check_values("feedthrough (FMI 2.0), held inputs: 2.6 -> 3, 0.3 -> true, gain 3, label 'hello world'", log,
                     {"ft.real_out": 2.5, "ft.int_out": 3, "ft.bool_out": 1, "ft.enum_out": 2, "ft.real_gain_out": 7.5,
                      "ft.label_length": 11}, 0)
        check_values("feedthrough (FMI 2.0) from the bus: 2 x 7.5 + 1, -2.5 -> -3, a Boolean", log,
                     {"ft_b.real_out": 16.0, "ft_b.int_out": -3, "ft_b.bool_out": 1, "ft_b.enum_out": 3,
                      "ft_b.real_gain_out": 16.0, "ft_b.label_length": 5}, 2)
        check_values("feedthrough3 (FMI 3.0): Float32 0.1, rounding half away from zero, a bus signal, params", log,
                     {"ft3.Float32_out": f32(0.1), "ft3.Float64_out": 7.5, "ft3.Int8_out": -3, "ft3.UInt8_out": 3,
                      "ft3.Int16_out": 3, "ft3.UInt16_out": 65535, "ft3.Int32_out": -40000,
                      "ft3.UInt32_out": 4000000000, "ft3.Int64_out": 7, "ft3.UInt64_out": 12346,
                      "ft3.Boolean_out": 1, "ft3.Enumeration_out": 3, "ft3.label_length": 9, "ft3.blob_size": 4,
                      "ft3.blob_sum": 0xde + 0xad + 0xbe + 0xef}, 2)
        check_values("feedthrough3 (FMI 3.0): saturation to each integer type's range, Boolean -0.3 -> true", log,
                     {"ft3_sat.Float32_out": 3.0, "ft3_sat.Float64_out": -1e300, "ft3_sat.Int8_out": 127,
                      "ft3_sat.UInt8_out": 0, "ft3_sat.Int16_out": -32768, "ft3_sat.UInt16_out": 65535,
                      "ft3_sat.Int32_out": 2147483647, "ft3_sat.UInt32_out": 0,
                      "ft3_sat.Int64_out": float(-2 ** 63), "ft3_sat.UInt64_out": float(2 ** 64 - 1),
                      "ft3_sat.Boolean_out": 1, "ft3_sat.Enumeration_out": 1}, 0)
        check_values("feedthrough3 (FMI 3.0) unwired: the start values, label 'vmsim', blob 0102ff", log,
                     {**{f"ft3_start.{t}_out": 0 for t in ("Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16",
                                                           "Int32", "UInt32", "Int64", "UInt64", "Boolean")},
                      "ft3_start.Enumeration_out": 1, "ft3_start.label_length": 5, "ft3_start.blob_size": 3,
                      "ft3_start.blob_sum": 258}, 0)
        check_values("resource (FMI 2.0, default name) and resource3 (FMI 3.0): value.txt read", log,
                     {"resource.value": 42.5, "res3.value": 42.5}, 0)

    # An enumeration input from the bus: before its source's first output the bus holds 0, outside
    # the enumeration's items 1..3, which the FMU refuses; the importer saturates it into the range.
    tasks = [{"kind": "fmu", "file": fmu("feedthrough"), "name": "ft", "inputs": {"enum_in": 2}},
             {"kind": "fmu", "file": fmu("feedthrough"), "name": "ft_e", "inputs": {"enum_in": "ft.enum_out"}},
             {"kind": "fmu", "file": fmu("feedthrough3"), "name": "ft3_e",
              "inputs": {"Enumeration_in": {"signal": "ft.enum_out", "offset": 1}}}]
    run, out = r.run(r.scenario("fmu_enum_bus", tasks, every_tick, 0.01))
    log = read_log(os.path.join(out, "log.csv"))
    if ran("enumeration inputs from the bus", run, log):
        check_values("enumeration inputs from the bus: 2, and 2 + 1", log,
                     {"ft_e.enum_out": 2, "ft3_e.Enumeration_out": 3}, 2)

    # vmsim validate -v: the variables, their wiring, the parameters' values.
    v = r.validate(sc_types)
    text = re.sub(r"[ \t]+", " ", v.stdout + v.stderr)
    for line in ("fmu ft: ", "feedthrough.fmu (FMI 2.0, Co-Simulation", "input int_in [Int32] = 2.6 (held)",
                 "input Float64_in [Float64] <- ft.real_gain_out", "input Int64_in [Int64] <- 2 * ft.int_out + 1",
                 "output ft3.UInt64_out [UInt64]", "param label [String] = vmsim-fmu (params)",
                 "param blob [Binary] = deadbeef (params)", "output res3.value [Float64]"):
        check(f"vmsim validate -v lists: {line}", v.returncode == 0 and line in text,
              (v.returncode, [x for x in text.splitlines() if line.split()[1] in x][:4]))
    v = r.validate(os.path.join(a.work, "fmu_bouncing_ball3.yaml"))
    text = re.sub(r"[ \t]+", " ", v.stdout + v.stderr)
    for line in ("(FMI 3.0, Model Exchange", "2 continuous state(s), 1 event indicator(s)",
                 "output ball.h [Float64, m]",
                 "param e [Float64] = 0.8 (params)", "param h0 [Float64, m] = 1.5 (params)"):
        check(f"vmsim validate -v lists: {line}", v.returncode == 0 and line in text, (v.returncode, text[-900:]))

    # Refusals: exit 2, nothing run, the scenario's file and the reason named.
    def copy_fmu(src, dst, drop=(), replace=None):
        with zipfile.ZipFile(os.path.join(a.work, fmu(src))) as zin, \
                zipfile.ZipFile(os.path.join(a.work, fmu(dst)), "w") as zout:
            for info in zin.infolist():
                if info.filename in drop:
                    continue
                data = zin.read(info)
                if replace and info.filename == "modelDescription.xml":
                    data = data.replace(*replace)
                zout.writestr(info, data)

    with open(os.path.join(a.work, fmu("not_a_zip")), "w") as f:
        f.write("an FMU is a zip archive; this is text\n")
    copy_fmu("bouncing_ball", "no_binary", drop={"binaries/linux64/bouncing_ball.so"})
    copy_fmu("bouncing_ball", "wrong_guid",
             replace=(b'guid="{vmsim-test-fmu-bouncing_ball-fmi2}"', b'guid="{another}"'))
    copy_fmu("resource", "no_resource", drop={"resources/value.txt"})
    bad = [
        ("a file that is not a zip", {"file": fmu("not_a_zip")}, ["not_a_zip.fmu", "zip"]),
        ("an FMU without a binary for this platform", {"file": fmu("no_binary")},
         ["no_binary.fmu", "binaries/linux64/bouncing_ball.so"]),
        ("a file that does not exist", {"file": fmu("nowhere")}, ["nowhere.fmu"]),
        ("an unknown parameter", {"file": fmu("bouncing_ball"), "params": {"restitution": 0.5}}, ["restitution"]),
        ("a Binary parameter that is not hex digits", {"file": fmu("feedthrough3"), "params": {"blob": "xyz"}},
         ["blob", "hex"]),
        ("an output set as a parameter", {"file": fmu("feedthrough"), "params": {"real_out": 1}}, ["real_out"]),
        ("interface: cs on a Model Exchange FMU", {"file": fmu("bouncing_ball"), "interface": "cs"},
         ["bouncing_ball.fmu", "Co-Simulation"]),
        ("interface: me on a Co-Simulation FMU", {"file": fmu("feedthrough3"), "interface": "me"},
         ["feedthrough3.fmu", "Model Exchange"]),
        ("an unknown input", {"file": fmu("feedthrough"), "inputs": {"realin": 1}}, ["realin"]),
        ("an input from a signal nobody writes", {"file": fmu("feedthrough"), "inputs": {"real_in": "no.such"}},
         ["no.such"]),
        ("an FMU refusing a wrong guid (its logger's message)", {"file": fmu("wrong_guid")},
         ["wrong_guid.fmu", "is not this FMU's"]),
        ("an FMU refusing to instantiate without its resource", {"file": fmu("no_resource")},
         ["no_resource.fmu", "value.txt"]),
    ]
    for k, (what, task, says) in enumerate(bad):
        sc = r.scenario(f"bad{k}", [{"kind": "fmu", **task}], None, 0.01)
        x, _ = r.run(sc)
        named = all(s in x.stderr for s in says) and f"bad{k}.yaml" in x.stderr
        check(f"refused, exit 2: {what}", x.returncode == 2 and named and "status:" not in x.stdout,
              (x.returncode, x.stderr[-500:]))

    check("every vmsim run, refused ones too, leaves nothing in its temporary folder", not r.left, r.left)
    return check.verdict()


if __name__ == "__main__":
    sys.exit(main())
