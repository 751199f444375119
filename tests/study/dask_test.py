#!/usr/bin/python3
"""`vmsim study --scheduler` on a real Dask cluster: a `dask scheduler` and two `dask worker`
processes on 127.0.0.1, each worker in its own empty working directory with vmsim on its PATH and
no access to the scenario's folder (the scenario travels as bytes).

Usage: dask_test.py identical|kill|resume --vmsim BIN --source SRC --work DIR
  identical  a 6-run study (grid of a model parameter x 2 seeds) gives the logs, summaries and
             metrics of the same runs done one by one with `vmsim run`, bit for bit, and so does
             the same study with two runs per `vmsim run` in lockstep (--batch 2); a third
             worker, whose vmsim is of another version, is refused
  kill       one worker is killed (SIGKILL) once its first run has started: the study still
             completes with all 6 results
  resume     a study interrupted (SIGINT) after its first results and started again runs only the
             runs not done (the finished ones' results stay as they were)
Exit 0 when every check holds, 1 otherwise (listing the failed checks).
"""

import argparse
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import checks  # noqa: E402
import summaries  # noqa: E402

check = checks.Checks()


class Cluster:
    """A dask scheduler and two workers, each process in its own session (killed as a group)."""

    def __init__(self, work, vmsim_dir, old_worker=False):
        self.work = work
        self.procs = []
        self.sched_file = os.path.join(work, "scheduler.json")
        env = dict(os.environ)
        # the workers' "installed" vmsim: on their PATH, nothing else of the build or source tree
        env["PATH"] = vmsim_dir + ":/usr/bin:/bin"
        env.pop("PYTHONPATH", None)
        env["DASK_DISTRIBUTED__WORKER__DAEMON"] = "False"
        self.env = env
        sdir = os.path.join(work, "scheduler")
        os.makedirs(sdir)
        self._start(["dask", "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                     "--scheduler-file", self.sched_file], sdir, "scheduler")
        deadline = time.time() + 60
        while not os.path.exists(self.sched_file):
            if time.time() > deadline or self.procs[0].poll() is not None:
                raise SystemExit("FAIL: the dask scheduler did not start (see scheduler.log)")
            time.sleep(0.05)
        time.sleep(0.1)
        with open(self.sched_file) as f:
            self.address = json.load(f)["address"]
        self.worker_dirs = []
        for i in range(2):
            d = os.path.join(work, f"worker{i}")
            os.makedirs(d)
            self.worker_dirs.append(d)
            self._start(["dask", "worker", self.address, "--host", "127.0.0.1", "--nthreads", "1",
                         "--no-nanny", "--no-dashboard", "--memory-limit", "0", "--name", f"w{i}",
                         "--local-directory", d], d, f"worker{i}")
        n = 2
        if old_worker:  # a third worker whose vmsim is of another version: to be refused
            fake = os.path.join(work, "old_vmsim")
            os.makedirs(fake)
            with open(os.path.join(fake, "vmsim"), "w") as f:
                f.write("#!/bin/sh\n[ \"$1\" = --version ] && echo 'vmsim 0.0.1' && exit 0\nexit 1\n")
            os.chmod(os.path.join(fake, "vmsim"), 0o755)
            d = os.path.join(work, "worker_old")
            os.makedirs(d)
            self.env_old = dict(self.env, PATH=fake + ":/usr/bin:/bin")
            log = open(os.path.join(work, "worker_old.log"), "w")
            self.procs.append(subprocess.Popen(
                ["dask", "worker", self.address, "--host", "127.0.0.1", "--nthreads", "1", "--no-nanny",
                 "--no-dashboard", "--memory-limit", "0", "--name", "w-old", "--local-directory", d],
                cwd=d, env=self.env_old, stdout=log, stderr=subprocess.STDOUT, start_new_session=True))
            n = 3
        self.wait_workers(n)

    def _start(self, cmd, cwd, name):
        log = open(os.path.join(self.work, f"{name}.log"), "w")
        self.procs.append(subprocess.Popen(cmd, cwd=cwd, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                           start_new_session=True))

    def wait_workers(self, n):
        from distributed import Client

        with Client(self.address, timeout=30) as c:
            c.wait_for_workers(n, timeout=60)
            return list(c.scheduler_info()["workers"])

    def kill_worker(self, i):
        os.killpg(self.procs[1 + i].pid, signal.SIGKILL)
        self.procs[1 + i].wait()

    def close(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGTERM)
                    p.wait(timeout=10)
                except (subprocess.TimeoutExpired, ProcessLookupError):
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()


def study_cmd(a, out, extra, cluster):
    return [a.vmsim, "study", os.path.join(a.source, "scenarios", "plant_demo.yaml"), "--scheduler", cluster.address,
            "--grid", "model[0].params.boom_mass_kg=1800,2000,2400", "--seeds", "2",
            "--metric", "roll_max=max(abs(chassis_roll_rad))", "--metric", "pitch_final=final(chassis_pitch_rad)",
            "--out", out, "-q", "--no-plots"] + extra


def results(out):
    rs = []
    for p in sorted(glob.glob(os.path.join(out, "runs", "*.json"))):
        with open(p) as f:
            rs.append(json.load(f))
    return rs


def test_identical(a, cl):
    out = os.path.join(a.work, "study")
    # one run per `vmsim run`: six tasks, which the scheduler spreads over both workers
    r = subprocess.run(study_cmd(a, out, ["--set", "duration_s=2", "--keep-logs", "--batch", "1"], cl),
                       capture_output=True, text=True)
    check("the study exits 0", r.returncode == 0, r.stderr[-800:])
    rs = results(out)
    check("6 results", len(rs) == 6, len(rs))
    check("every run ok", all(x["status"] == "ok" for x in rs), [x.get("diagnosis") for x in rs])
    check("the runs went to both workers", len({x["worker"] for x in rs}) == 2, {x["worker"] for x in rs})
    check("the worker with another vmsim version was refused, saying so",
          "refused" in r.stderr and "vmsim 0.0.1" in r.stderr and "2 worker(s)" in r.stderr, r.stderr[-600:])
    for i, x in enumerate(rs):
        ref = os.path.join(a.work, f"ref{i}")
        cmd = [a.vmsim, "run", os.path.join(a.source, "scenarios", "plant_demo.yaml"), "-q", "--out", ref]
        for s in x["sets"]:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, capture_output=True)
        mine = os.path.join(out, "runs", x["hash"])
        with open(os.path.join(ref, "log.csv"), "rb") as f1, open(os.path.join(mine, "log.csv"), "rb") as f2:
            same = f1.read() == f2.read()
        check(f"run {i} ({' '.join(x['sets'])}): log.csv identical to vmsim run's", same)
        with open(os.path.join(ref, "summary.json")) as f:
            s_ref = json.load(f)
        diff = summaries.differences(s_ref, x["summary"])
        check(f"run {i}: summary identical but for wall-clock figures and file paths", not diff, diff)
        with open(os.path.join(ref, "log.csv")) as f:
            header = [h.split(" [")[0] for h in f.readline().strip().split(",")]
        data = np.loadtxt(os.path.join(ref, "log.csv"), delimiter=",", skiprows=1)
        roll = float(np.max(np.abs(data[:, header.index("chassis_roll_rad")])))
        pitch = float(data[-1, header.index("chassis_pitch_rad")])
        check(f"run {i}: metrics equal to the ones from vmsim run's log, bit for bit",
              x["metrics"]["roll_max"] == roll and x["metrics"]["pitch_final"] == pitch,
              f"{x['metrics']} vs {roll}, {pitch}")
    # the same study two runs per `vmsim run` (lockstep lanes): the same logs and summaries
    out2 = os.path.join(a.work, "study_batched")
    r = subprocess.run(study_cmd(a, out2, ["--set", "duration_s=2", "--keep-logs", "--batch", "2"], cl),
                       capture_output=True, text=True)
    rb = {x["hash"]: x for x in results(out2)}
    check("--batch 2: exit 0, the 6 runs ok, two per vmsim run",
          r.returncode == 0 and len(rb) == 6 and all(x["status"] == "ok" for x in rb.values())
          and sorted(x.get("batch", {}).get("lane", -1) for x in rb.values()) == [0, 0, 0, 1, 1, 1],
          (r.stderr[-500:], [x.get("batch") for x in rb.values()]))
    for x in rs:
        y = rb.get(x["hash"], {})
        logs = [os.path.join(d, "runs", x["hash"], "log.csv") for d in (out, out2)]
        same = all(os.path.exists(p) for p in logs) and open(logs[0], "rb").read() == open(logs[1], "rb").read()
        check(f"--batch 2, {' '.join(x['sets'][-2:])}: log.csv, metrics and summary those of the run alone",
              same and {k: v for k, v in y.get("metrics", {}).items() if k != "wall_time_s"}
              == {k: v for k, v in x["metrics"].items() if k != "wall_time_s"}
              and not summaries.differences(x["summary"], y.get("summary", {})),
              logs)
    masses = sorted({x["point"][0][1] for x in rs})
    check("the model parameter was varied (the roll differs between masses)",
          len({round(x["metrics"]["roll_max"], 12) for x in rs}) == 3, masses)
    with open(os.path.join(out, "study.csv")) as f:
        lines = f.read().splitlines()
    check("study.csv: 3 points x 4 metrics", len(lines) == 1 + 3 * 4, len(lines))
    for d in cl.worker_dirs:
        left = glob.glob(os.path.join(d, "**", "vmsim-run-*"), recursive=True)
        check(f"{os.path.basename(d)}: no run folder left behind", not left, left)


def test_kill(a, cl):
    out = os.path.join(a.work, "study")
    p = subprocess.Popen(study_cmd(a, out, ["--set", "duration_s=6"], cl), stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    victim, deadline = None, time.time() + 120
    while victim is None and time.time() < deadline and p.poll() is None:
        for i, d in enumerate(cl.worker_dirs):
            if glob.glob(os.path.join(d, "**", "vmsim-run-*"), recursive=True):
                victim = i
                break
        time.sleep(0.01)
    check("a worker started a run", victim is not None)
    if victim is None:
        p.kill()
        return
    cl.kill_worker(victim)
    done_before = len(results(out))
    _, err = p.communicate(timeout=300)
    check("the study exits 0", p.returncode == 0, err[-800:])
    rs = results(out)
    check("all 6 results", len(rs) == 6 and all(x["status"] == "ok" for x in rs), len(rs))
    survivor = {x["worker"] for x in rs[done_before:]}
    check("the killed worker's runs were run again on the other", len(rs) - done_before >= 3, survivor)
    check("no traceback", "Traceback" not in err)


def test_resume(a, cl):
    out = os.path.join(a.work, "study")
    cmd = study_cmd(a, out, ["--set", "duration_s=4"], cl)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while len(results(out)) < 2 and time.time() < deadline and p.poll() is None:
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    first = {x["hash"]: x for x in results(out)}
    check("the interrupted study exits 1", p.returncode == 1, err[-500:])
    check("and says the same command resumes", "the same command resumes" in err, err[-300:])
    check("no traceback", "Traceback" not in err, err[-800:])
    check("some but not all runs finished before the interrupt", 2 <= len(first) < 6, len(first))
    r = subprocess.run(cmd, capture_output=True, text=True)
    check("the restarted study exits 0", r.returncode == 0, r.stderr[-800:])
    check("it skips the finished runs", f"{len(first)} already done" in r.stderr and
          f"{6 - len(first)} to run" in r.stderr, r.stderr[:300])
    second = {x["hash"]: x for x in results(out)}
    check("6 results in the end", len(second) == 6 and all(x["status"] == "ok" for x in second.values()))
    check("the finished runs' results were not run again (unchanged)",
          all(second[h] == x for h, x in first.items()))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("test", choices=["identical", "kill", "resume"])
    p.add_argument("--vmsim", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    a.vmsim = os.path.abspath(a.vmsim)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    cl = Cluster(a.work, os.path.dirname(a.vmsim), old_worker=a.test == "identical")
    try:
        {"identical": test_identical, "kill": test_kill, "resume": test_resume}[a.test](a, cl)
    finally:
        cl.close()
    return check.verdict()


if __name__ == "__main__":
    sys.exit(main())
