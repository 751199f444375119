#!/usr/bin/python3
"""`vmsim run --batch-set`: up to four variants of a scenario run in lockstep in one process, the
models they share advanced by the batched forms, give each variant's logs byte for byte and its
summary (but for wall-clock figures and paths) as the same variant run alone with `vmsim run`; a
lane whose state turns non-finite fails alone, with its own diagnosis and its own incomplete log;
bad options and scenarios that cannot run in lockstep exit 2 with a message.

Usage: lockstep_test.py --vmsim BIN --source SRC --work DIR
Exit 0 when every check holds, 1 otherwise (listing the failed checks).
"""

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import checks  # noqa: E402
import summaries  # noqa: E402

check = checks.Checks()


def read(path):
    with open(path, "rb") as f:
        return f.read()


class Runner:
    def __init__(self, a):
        self.a = a

    def run(self, *args):
        return subprocess.run([self.a.vmsim, "run", *args], capture_output=True, text=True, cwd=self.a.work)

    def compare(self, scenario, common, lanes, out_name):
        """Runs `lanes` (a list of --set lists) batched and alone; checks each lane's outputs."""
        out = os.path.join(self.a.work, out_name)
        args = [scenario, "-q", "--out", out]
        for s in common:
            args += ["--set", s]
        for k, sets in enumerate(lanes):
            args += [x for s in sets for x in ("--batch-set", f"{k}:{s}")]
        batched = self.run(*args)
        alone = []
        for k, sets in enumerate(lanes):
            ref = os.path.join(self.a.work, f"{out_name}_alone{k}")
            cmd = [scenario, "-q", "--out", ref]
            for s in common + sets:
                cmd += ["--set", s]
            alone.append((ref, self.run(*cmd)))
        return out, batched, alone

    def same_outputs(self, what, out, lanes, alone, logs=("log.csv",)):
        for k, (ref, r) in enumerate(alone):
            lane = os.path.join(out, f"lane{k}")
            for log in logs:
                a_path, b_path = os.path.join(ref, log), os.path.join(lane, log)
                ok = os.path.exists(a_path) and os.path.exists(b_path) and read(a_path) == read(b_path)
                check(f"{what}, lane {k} ({' '.join(lanes[k]) or 'the scenario as it is'}): {log} byte-identical "
                      "to the run alone", ok, f"{a_path} vs {b_path}")
            try:
                with open(os.path.join(ref, "summary.json")) as f:
                    s_ref = json.load(f)
                with open(os.path.join(lane, "summary.json")) as f:
                    s_lane = json.load(f)
                diff = summaries.differences(s_ref, s_lane)
            except OSError as e:
                diff = str(e)
            check(f"{what}, lane {k}: summary identical but for wall-clock figures and paths", not diff, diff)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--vmsim", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    r = Runner(a)
    sc = lambda n: os.path.join(a.source, "scenarios", n + ".yaml")  # noqa: E731

    # The validation scenario, whole: simulated human, automation, arm controller, road, references.
    lanes = [["seed=11"], ["automation.mode=non-cooperative"], ["operator.sources.human.delay_s=0.3"],
             ["model[0].params.tool_mass_kg=550", "seed=3"]]
    out, batched, alone = r.compare(sc("validation"), [], lanes, "validation")
    check("validation, 4 lanes: exit 0, every lane completed",
          batched.returncode == 0 and batched.stdout.count("status: completed") == 4,
          batched.stdout + batched.stderr[-800:])
    check("the single runs completed", all(x.returncode == 0 for _, x in alone), [x.stderr[-300:] for _, x in alone])
    r.same_outputs("validation", out, lanes, alone)
    logs = [read(p) for k in range(4) if os.path.exists(p := os.path.join(out, f"lane{k}", "log.csv"))]
    check("validation: the four lanes' logs differ from each other (the variants took effect)",
          len(set(logs)) == 4)

    v = r.run(sc("validation"), "--duration", "0.1", "--out", os.path.join(a.work, "described"),
              "--batch-set", "0:seed=1", "--batch-set", "1:seed=2")
    check("without -q: the plant is batched in both lanes, the discrete arm controller steps alone",
          "plant: lanes 0, 1 batched (baked ode4)" in v.stderr and "arm_controller: alone in lanes 0, 1" in v.stderr,
          v.stderr[:600])

    # Runtime solvers and mixed lanes: rk4 with two substeps batched; a lane on another solver alone.
    lanes = [["model[0].solver={method: rk4, substeps: 2}"], ["model[0].solver={method: rk4, substeps: 2}", "seed=5"],
             ["model[0].solver=heun"], ["model[0].solver={method: rk4, substeps: 2}",
                                        "model[0].params.tool_mass_kg=520"]]
    out, batched, alone = r.compare(sc("plant_demo"), ["duration_s=3"], lanes, "mixed")
    check("plant_demo, mixed solvers: exit 0", batched.returncode == 0, batched.stderr[-800:])
    r.same_outputs("plant_demo, mixed solvers", out, lanes, alone)

    # A failing lane: an absurd tyre stiffness from a state as given blows up lane 2 alone.
    lanes = [[], ["model.params.tire_vertical_stiffness_npm=1e15"], ["seed=9"]]
    common = ["duration_s=0.5", "model.initial=as_given"]
    out, batched, alone = r.compare(sc("vehicle_demo"), common, lanes, "blowup")
    st = [line for line in batched.stdout.splitlines() if "status:" in line]
    check("a failing lane: exit 1; lane 1 failed, lanes 0 and 2 completed",
          batched.returncode == 1 and st == ["lane 0: status: completed", "lane 1: status: failed",
                                             "lane 2: status: completed"], batched.stdout + batched.stderr[-500:])
    check("the failing lane's diagnosis is on stderr, named by its lane",
          "lane 1: FAILED:" in batched.stderr and "nan" in batched.stderr.lower(), batched.stderr[-600:])
    with open(os.path.join(out, "lane1", "summary.json")) as f:
        failed = json.load(f)
    with open(os.path.join(alone[1][0], "summary.json")) as f:
        failed_alone = json.load(f)
    check("the failed lane's summary: status failed, with the diagnosis of the same run alone",
          failed["status"] == "failed" and failed.get("failure") == failed_alone.get("failure"),
          (failed.get("failure", "")[:300], failed_alone.get("failure", "")[:300]))
    r.same_outputs("vehicle_demo, failing lane", out, lanes[:1], alone[:1])
    r.same_outputs("vehicle_demo, failing lane", out, lanes, alone, logs=())
    part = [os.path.join(d, "log.csv.part") for d in (os.path.join(out, "lane1"), alone[1][0])]
    check("the failed lane's incomplete log equals the run alone's, byte for byte",
          all(os.path.exists(x) for x in part) and read(part[0]) == read(part[1]), part)
    check("the lanes after it still completed: lane 2's log equals its run alone",
          read(os.path.join(out, "lane2", "log.csv")) == read(os.path.join(alone[2][0], "log.csv")))

    # SIGINT stops every lane after the tick: exit 0, each lane stopped by the signal, its log complete.
    sig_out = os.path.join(a.work, "signal")
    proc = subprocess.Popen([a.vmsim, "run", sc("validation"), "-q", "--out", sig_out, "--batch-set", "0:seed=1",
                             "--batch-set", "1:seed=2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and not all(os.path.exists(os.path.join(sig_out, f"lane{k}", "log.csv.part"))
                                             for k in range(2)):
        time.sleep(0.02)
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    so, se = proc.communicate(timeout=120)
    got = []
    for k in range(2):
        try:
            with open(os.path.join(sig_out, f"lane{k}", "summary.json")) as f:
                sm = json.load(f)
            got.append((sm["status"], sm["stop_reason"], sm["ticks"] if sm["sim_time_s"] < 120 else None,
                        os.path.exists(os.path.join(sig_out, f"lane{k}", "log.csv"))))
        except OSError as e:
            got.append(str(e))
    check("SIGINT: exit 0, both lanes stopped by the signal at the same tick, their logs complete",
          proc.returncode == 0 and len(got) == 2 and got[0] == got[1] and got[0][:2] == ("stopped", "signal")
          and got[0][2] is not None and got[0][3]
          and "lane 0: status: stopped" in so and "lane 1: status: stopped" in so, (proc.returncode, got, se[-300:]))

    # Refused, exit 2, nothing run.
    bad = [
        ("a lane beyond 3", ["--batch-set", "4:seed=1"], "LANE 0 to 3"),
        ("no KEY=VALUE", ["--batch-set", "1:seed"], "expected LANE:KEY=VALUE"),
        ("with --resume", ["--batch-set", "1:seed=2", "--resume", sc("plant_demo")], "--resume cannot be combined"),
        ("with a real-time option", ["--batch-set", "1:seed=2", "--speed", "2"], "--speed cannot be combined"),
        ("a DDS publisher", ["--batch-set", "1:seed=2"], "task 'dds'", "plant_dds"),
        ("real time", ["--batch-set", "1:seed=2", "--mode", "realtime"], "cannot run in lockstep"),
        ("two lanes in one folder", ["--batch-set", "0:outputs.folder=x", "--batch-set", "1:outputs.folder=x"],
         "the same folder"),
    ]
    for name, args, says, *scenario in bad:
        x = r.run(sc(scenario[0] if scenario else "plant_demo"), "--duration", "0.1", "--out", os.path.join(a.work, "bad"), *args)
        check(f"refused, exit 2: {name}", x.returncode == 2 and says in x.stderr and "status:" not in x.stdout,
              (x.returncode, x.stderr[-400:]))
    x = r.run(sc("plant_demo"), "--duration", "0.1", "-q", "--out", os.path.join(a.work, "badlane"),
              "--batch-set", "0:seed=1", "--batch-set", "1:model[0].params.boom_mass_kg=-1", "--batch-set", "2:seed=2")
    check("a lane that does not load: exit 2, its error named by lane, the other lanes run",
          x.returncode == 2 and "lane 1:" in x.stderr and "boom_mass_kg" in x.stderr
          and "lane 0: status: completed" in x.stdout and "lane 2: status: completed" in x.stdout
          and "lane 1: status" not in x.stdout, (x.stdout, x.stderr[-400:]))

    return check.verdict()


if __name__ == "__main__":
    sys.exit(main())
