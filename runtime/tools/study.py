#!/usr/bin/python3
"""vmsim study: many runs of one scenario (grids, random and Latin-hypercube samples, seeds) on Dask
distributed, on this machine's cores or on a cluster, with a results table and plots (docs/studies.md).

`vmsim study` and `vmsim sweep` (a study's grid form) start this tool with their own binary:
  study.py --vmsim BIN [SCENARIO] [options]

Uses Debian's python3-distributed, python3-tqdm, python3-numpy, python3-scipy, python3-yaml and
python3-matplotlib (ci/setup installs them).
"""

import argparse
import ast
import csv
import hashlib
import itertools
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import uuid

import yaml

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2

EPILOG = """\
A design point is one combination of the --grid values and one random/LHS sample; each point runs
once per seed (--seeds). KEY is any scenario key by its dotted path, as for `vmsim run --set`
(model parameters: model[0].params.boom_mass_kg). Results go to OUT/: study.md and study.csv
(mean, standard deviation and 95 % confidence interval of each metric per design point), runs.csv
(every run's every metric, one per row), plot_<metric>.png, and runs/<hash>.json (one per run,
named by the content hash of its scenario, files and assignments: a study started again skips the
runs already there).

Exit codes: 0 success (every run completed), 1 a run failed (recorded with its diagnosis; the
others go on), the study was interrupted (run the same command again to resume) or the cluster
failed, 2 bad command line or input (study file, keys, values, scenario errors: before anything
runs)."""


class UserError(Exception):
    """Bad input: printed without a traceback, exit 2."""


# --- the study's input ------------------------------------------------------------------------------

STUDY_KEYS = {
    "scenario": "the scenario file, relative to the study file",
    "set": "map KEY: VALUE for every run",
    "grid": "map KEY: [V1, V2, ...], every combination",
    "random": "map KEY: [LO, HI], uniform samples",
    "lhs": "map KEY: [LO, HI], Latin-hypercube samples",
    "samples": "number of random or LHS samples",
    "design_seed": "seed of the random and LHS samples",
    "seeds": "runs per design point: a number N (seeds 1..N) or a list of seeds",
    "metrics": "map NAME: EXPRESSION over logged signals",
    "out": "output folder, relative to the study file",
    "keep_logs": "true: each run's logs and summary.json come back into OUT/runs/<hash>/",
}


def _where(path, node):
    return f"{path}:{node.start_mark.line + 1}:{node.start_mark.column + 1}"


def _scalar(path, key, node):
    if not isinstance(node, yaml.ScalarNode):
        raise UserError(f"{_where(path, node)}: {key}: expected a single value")
    return yaml.safe_load(node.value) if node.style is None else node.value


def _map(path, key, node):
    if not isinstance(node, yaml.MappingNode):
        raise UserError(f"{_where(path, node)}: {key}: expected a map of KEY: ...")
    out = {}
    for k, v in node.value:
        name = k.value
        if name in out:
            raise UserError(f"{_where(path, k)}: {key}.{name}: given twice")
        out[name] = (k, v)
    return out


def _values(path, key, node):
    if not isinstance(node, yaml.SequenceNode) or not node.value:
        raise UserError(f"{_where(path, node)}: {key}: expected a non-empty list [V1, V2, ...]")
    return [yaml.safe_load(yaml.serialize(v)) for v in node.value]


def load_study_file(path):
    """The study file as a dict of checked values; errors name the file, line, column and key."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise UserError(f"{path}: cannot read the study file: {e.strerror}") from None
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as e:
        raise UserError(f"{path}: not YAML: {e}") from None
    if root is None:
        raise UserError(f"{path}: empty study file")
    top = _map(path, "(top level)", root)
    out = {}
    base = os.path.dirname(os.path.abspath(path))
    for key, (knode, vnode) in top.items():
        if key not in STUDY_KEYS:
            known = ", ".join(STUDY_KEYS)
            raise UserError(f"{_where(path, knode)}: {key}: not a study key (known: {known})")
        if key in ("scenario", "out"):
            v = _scalar(path, key, vnode)
            if not isinstance(v, str) or not v:
                raise UserError(f"{_where(path, vnode)}: {key}: expected a file name")
            out[key] = os.path.join(base, v)
        elif key in ("samples", "design_seed"):
            v = _scalar(path, key, vnode)
            if not isinstance(v, int) or isinstance(v, bool) or v < (1 if key == "samples" else 0):
                raise UserError(f"{_where(path, vnode)}: {key}: {v!r} is not an integer >= "
                                f"{1 if key == 'samples' else 0}")
            out[key] = v
        elif key == "keep_logs":
            v = _scalar(path, key, vnode)
            if not isinstance(v, bool):
                raise UserError(f"{_where(path, vnode)}: {key}: expected true or false")
            out[key] = v
        elif key == "seeds":
            if isinstance(vnode, yaml.SequenceNode):
                v = _values(path, key, vnode)
            else:
                v = _scalar(path, key, vnode)
            try:
                out[key] = parse_seeds(v)
            except UserError as e:
                raise UserError(f"{_where(path, vnode)}: seeds: {e}") from None
        elif key == "set":
            out[key] = [(k, yaml.safe_load(yaml.serialize(n)), _where(path, n))
                        for k, (_, n) in _map(path, key, vnode).items()]
        elif key == "grid":
            out[key] = [(k, _values(path, f"grid.{k}", n), _where(path, n))
                        for k, (_, n) in _map(path, key, vnode).items()]
        elif key in ("random", "lhs"):
            ranges = []
            for k, (_, n) in _map(path, key, vnode).items():
                v = _values(path, f"{key}.{k}", n)
                try:
                    ranges.append((k, parse_range(v), _where(path, n)))
                except UserError as e:
                    raise UserError(f"{_where(path, n)}: {key}.{k}: {e}") from None
            out[key] = ranges
        elif key == "metrics":
            ms = []
            for k, (_, n) in _map(path, key, vnode).items():
                v = _scalar(path, f"metrics.{k}", n)
                try:
                    ms.append((k, Metric(k, str(v))))
                except UserError as e:
                    raise UserError(f"{_where(path, n)}: metrics.{k}: {e}") from None
            out[key] = ms
    return out


def parse_seeds(v):
    if isinstance(v, str) and "," in v:
        v = [yaml.safe_load(x) for x in v.split(",")]
    if isinstance(v, str):
        v = yaml.safe_load(v)
    if isinstance(v, bool):
        raise UserError(f"{v!r} is not a number of seeds or a list of seeds")
    if isinstance(v, int):
        if v < 1:
            raise UserError(f"{v} seeds: expected at least 1")
        return list(range(1, v + 1))
    if isinstance(v, list) and v and all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in v):
        if len(set(v)) != len(v):
            raise UserError(f"{v}: a seed is given twice")
        return v
    raise UserError(f"{v!r} is not a number of seeds or a list of seeds (integers >= 0)")


def parse_range(v):
    if (len(v) != 2 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
            or not all(math.isfinite(x) for x in v)):
        raise UserError(f"{v!r}: expected [LO, HI], two numbers")
    lo, hi = float(v[0]), float(v[1])
    if not lo < hi:
        raise UserError(f"[{v[0]}, {v[1]}]: LO must be below HI")
    return lo, hi


def split_assignment(opt, text, sep="="):
    if sep not in text:
        raise UserError(f"{opt} {text}: expected KEY{sep}...")
    k, v = text.split(sep, 1)
    k = k.strip()
    if not k or any(c.isspace() for c in k):
        raise UserError(f"{opt} {text}: '{k}' is not a dotted key path")
    return k, v


def yaml_value(opt, text, value):
    try:
        return yaml.safe_load(value)
    except yaml.YAMLError:
        raise UserError(f"{opt} {text}: '{value}' is not a YAML value") from None


def yaml_text(v):
    """A value as the YAML `vmsim run --set` reads (floats to the last bit)."""
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return v
    return yaml.safe_dump(v, default_flow_style=True, width=1 << 30).strip().removesuffix("...").strip()


# --- metrics over logged signals ------------------------------------------------------------------

def _rms(x):
    import numpy as np
    return np.sqrt(np.mean(np.square(x)))


def _integral(x, t):
    import numpy as np
    return np.trapz(x, t)


FUNCTIONS = {
    "abs": "absolute value", "sqrt": "square root", "max": "maximum over the run",
    "min": "minimum over the run", "mean": "mean over the run's samples", "std": "standard deviation",
    "rms": "root mean square", "final": "last sample", "first": "first sample",
    "integral": "integral over time (trapezoids)",
}


class Metric:
    """A user metric: an expression over logged signals, e.g. max(abs(chassis_roll_rad))."""

    _NODES = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Call, ast.Name, ast.Attribute, ast.Constant,
              ast.Load, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.USub, ast.UAdd)

    def __init__(self, name, expr):
        self.name, self.expr = name, expr
        try:
            self.tree = ast.parse(expr, mode="eval")
        except SyntaxError:
            raise UserError(f"'{expr}' is not an expression") from None
        self.signals = set()
        for node in ast.walk(self.tree):
            if not isinstance(node, self._NODES):
                raise UserError(f"'{expr}': {type(node).__name__} is not allowed (signals, numbers, "
                                f"+ - * / **, {', '.join(FUNCTIONS)})")
            if isinstance(node, ast.Call):
                if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS or node.keywords:
                    raise UserError(f"'{expr}': unknown function (known: {', '.join(FUNCTIONS)})")
            if isinstance(node, ast.Constant) and not isinstance(node.value, (int, float)):
                raise UserError(f"'{expr}': {node.value!r} is not a number")
        self._collect(self.tree.body)

    def _name(self, node):
        if isinstance(node, ast.Name):
            return node.id
        if isinstance(node, ast.Attribute):
            inner = self._name(node.value)
            return inner and f"{inner}.{node.attr}"
        return None

    def _collect(self, node):
        if isinstance(node, ast.Call):
            for a in node.args:
                self._collect(a)
            return
        name = self._name(node)
        if name is not None:
            self.signals.add(name)
            return
        for child in ast.iter_child_nodes(node):
            self._collect(child)

    def evaluate(self, log):
        import numpy as np

        def ev(node):
            if isinstance(node, ast.Expression):
                return ev(node.body)
            if isinstance(node, ast.Constant):
                return float(node.value)
            name = self._name(node)
            if name is not None:
                if name not in log:
                    raise ValueError(f"metric {self.name}: signal '{name}' is not in the run's logs")
                return log[name]
            if isinstance(node, ast.UnaryOp):
                v = ev(node.operand)
                return -v if isinstance(node.op, ast.USub) else v
            if isinstance(node, ast.BinOp):
                a, b = ev(node.left), ev(node.right)
                op = type(node.op)
                return {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply, ast.Div: np.divide,
                        ast.Pow: np.power}[op](a, b)
            if isinstance(node, ast.Call):
                f = node.func.id
                args = [ev(a) for a in node.args]
                if len(args) != 1:
                    raise ValueError(f"metric {self.name}: {f}() takes one argument")
                x = np.asarray(args[0], dtype=float)
                if f == "abs":
                    return np.abs(x)
                if f == "sqrt":
                    return np.sqrt(x)
                if x.ndim == 0:
                    raise ValueError(f"metric {self.name}: {f}() of a number (it takes a signal)")
                if f == "integral":
                    return _integral(x, log["t"])
                return {"max": np.max, "min": np.min, "mean": np.mean, "std": np.std, "rms": _rms,
                        "final": lambda v: v[-1], "first": lambda v: v[0]}[f](x)
            raise ValueError(f"metric {self.name}: cannot evaluate {ast.dump(node)}")

        with np.errstate(all="ignore"):
            v = np.asarray(ev(self.tree), dtype=float)
        if v.ndim != 0:
            raise ValueError(f"metric {self.name}: '{self.expr}' is a time series, not a number "
                             f"(wrap it in max, min, mean, rms, final ...)")
        return float(v)


# --- one run, on a worker ----------------------------------------------------------------------------

def _vmsim_on_worker(hint):
    """The vmsim this worker runs: the client's own binary on a local cluster, else the one on PATH."""
    if hint and os.access(hint, os.X_OK):
        return hint
    found = os.environ.get("VMSIM") or shutil.which("vmsim")
    if not found:
        raise RuntimeError("no vmsim on this worker's PATH (install it: cmake --install BUILD --prefix P, "
                           "then P/bin on PATH, or set VMSIM=/path/to/vmsim)")
    return found


def probe_worker(hint, dask_worker=None):
    """Run on every worker before the study: which vmsim it runs, and its version."""
    try:
        vm = _vmsim_on_worker(hint)
        r = subprocess.run([vm, "--version"], capture_output=True, text=True, timeout=60)
        return {"vmsim": vm, "version": r.stdout.strip() or r.stderr.strip()}
    except (RuntimeError, OSError, subprocess.SubprocessError) as e:
        return {"error": str(e)}


def read_csv_log(path, wanted):
    """The columns `wanted` of a vmsim CSV log as {signal: numpy array} (units dropped from the
    header; parsing only the columns needed is most of a metric's cost)."""
    import numpy as np

    with open(path) as f:
        header = [h.split(" [")[0] for h in f.readline().rstrip("\n").split(",")]
    cols = [i for i, h in enumerate(header) if h in wanted]
    if not cols:
        return {}
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, usecols=cols)
    if data.shape[0] == 0:
        data = np.zeros((0, len(cols)))
    return {header[c]: data[:, i] for i, c in enumerate(cols)}


SUMMARY_METRICS = ["sim_time_s", "wall_time_s"]


def run_metrics(out_dir, scenario_path, user_metrics, shared):
    """{metric: value} of one finished run: the shared-control metrics where the scenario has
    them, the summary's, and the user's."""
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    m = {k: float(summary[k]) for k in SUMMARY_METRICS if isinstance(summary.get(k), (int, float))}
    wanted = {"t"}
    for _, metric in user_metrics:
        wanted |= metric.signals
    if shared:
        import shared_control as sc

        wanted |= set(sc.METRIC_SIGNALS)
    logs = {}
    for entry in summary.get("logs", []):
        name = os.path.basename(entry.get("file", ""))  # a log is a file of the output folder
        p = os.path.join(out_dir, name)
        if name.endswith(".csv") and os.path.isfile(p):
            logs[name] = read_csv_log(p, wanted)
    if shared:
        name = next((n for n, lg in logs.items() if "road.s_m" in lg), None)
        if name is None:
            raise ValueError("shared-control metrics: no log with road.s_m (log the road task's signals)")
        try:
            total = sc.metrics(logs[name], sc.load_scenario(scenario_path))["total"]
        except SystemExit as e:
            raise ValueError(f"shared-control {e}") from None
        except KeyError as e:
            raise ValueError(f"shared-control metrics: signal {e} is not in {name}") from None
        m.update(total)
    if user_metrics:
        merged = {}
        for lg in logs.values():
            for k, v in lg.items():
                merged.setdefault(k, v)
        for name, metric in user_metrics:
            m[name] = metric.evaluate(merged)
    return summary, m


def _lane_result(res, out_dir, scenario, bundle, exit_code, diagnosis):
    """Fills `res` for a run that exited `exit_code` and wrote into `out_dir`."""
    res["exit_code"] = exit_code
    if exit_code != 0:
        res["status"] = "failed"
        res["diagnosis"] = diagnosis.strip()[-2000:] or f"vmsim run exited {exit_code}"
    else:
        try:
            t_metrics = time.monotonic()
            res["summary"], res["metrics"] = run_metrics(out_dir, scenario, bundle["metrics"], bundle["shared"])
            res["metrics_s"] = time.monotonic() - t_metrics
            res["status"] = "ok"
        except (ValueError, OSError) as e:
            res["status"] = "failed"
            res["diagnosis"] = str(e)
    if bundle["keep_logs"] and os.path.isdir(out_dir):
        res["files"] = {}
        for name in sorted(os.listdir(out_dir)):
            fp = os.path.join(out_dir, name)
            if os.path.isfile(fp):
                with open(fp, "rb") as f:
                    res["files"][name] = f.read()


def _lanes_of(p, n):
    """Per lane of a `vmsim run --batch-set` process: (exit code, diagnosis). A lane without a
    status line did not load (exit 2): its diagnosis is what vmsim said of it, as a run alone says
    it; when vmsim said nothing of the lane (it crashed, it was killed), the process's exit code and
    the end of its stderr."""
    status = {}
    for line in p.stdout.splitlines():
        m = re.match(r"lane (\d): status: (\w+)$", line)
        if m:
            status[int(m.group(1))] = m.group(2)
    out = []
    for k in range(n):
        said = [line.replace(f"vmsim run: lane {k}: ", "vmsim run: ", 1) for line in p.stderr.splitlines()
                if line.startswith(f"vmsim run: lane {k}: ")]
        if status.get(k) is None and not said:
            out.append((p.returncode or 1, p.stderr.strip()[-2000:] or f"vmsim run exited {p.returncode}"))
            continue
        code = {None: 2, "failed": 1}.get(status.get(k), 0)
        out.append((code, "\n".join(said)))
    return out


def run_batch(bundle, jobs):
    """Up to four runs on a worker, in one `vmsim run --batch-set` (lockstep, the batched models;
    one job: a plain `vmsim run`): the scenario and its files written into a fresh folder of the
    worker's own, each run's metrics (and on request its logs) returned, a result per job. A
    scenario that cannot run in lockstep (a DDS task, real time) runs its jobs one by one."""
    t0 = time.monotonic()
    try:
        from distributed import get_worker

        w = get_worker()
        base, worker = w.local_directory, w.address
    except (ImportError, ValueError):
        w, base, worker = None, None, "local"
    vm = _vmsim_on_worker(bundle["vmsim"])
    cache = getattr(w, "vmsim_versions", {}) if w is not None else {}
    if vm not in cache:  # once per worker and binary
        cache[vm] = subprocess.run([vm, "--version"], capture_output=True, text=True).stdout.strip()
        if w is not None:
            w.vmsim_versions = cache
    version = cache[vm]
    if version != bundle["version"]:
        raise RuntimeError(f"worker {worker} runs {vm}, {version or 'no version'}, not the client's "
                           f"{bundle['version']}")
    d = tempfile.mkdtemp(prefix="vmsim-run-", dir=base)
    results = [{"hash": job["hash"], "point": job["point"], "seed": job["seed"], "sets": job["sets"],
                "worker": worker, "vmsim_version": version} for job in jobs]
    try:
        for rel, data in bundle["files"].items():
            p = os.path.join(d, rel)
            os.makedirs(os.path.dirname(p), exist_ok=True)
            with open(p, "wb") as f:
                f.write(data)
        scenario = os.path.join(d, bundle["scenario"])
        lanes = None
        if len(jobs) > 1:
            cmd = [vm, "run", bundle["scenario"], "-q", "--out", "out"]
            for k, job in enumerate(jobs):
                cmd += ["--batch-set", f"{k}:"]  # the lane, also when the job sets nothing
                for s in job["sets"]:
                    cmd += ["--batch-set", f"{k}:{s}"]
            t_run = time.monotonic()
            p = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
            vmsim_s = time.monotonic() - t_run
            lanes = _lanes_of(p, len(jobs))
            if p.returncode == 2 and "cannot run in lockstep" in p.stderr:
                lanes = None  # the scenario's tasks cannot share a process: one by one
            else:
                for k, (res, (code, diagnosis)) in enumerate(zip(results, lanes)):
                    res["vmsim_s"] = vmsim_s / len(jobs)  # a lane's share of the batch
                    res["batch"] = {"lanes": len(jobs), "lane": k}
                    _lane_result(res, os.path.join(d, "out", f"lane{k}"), scenario, bundle, code, diagnosis)
        if lanes is None:
            for i, (res, job) in enumerate(zip(results, jobs)):
                out = "out" if len(jobs) == 1 else f"out{i}"
                cmd = [vm, "run", bundle["scenario"], "-q", "--out", out]
                for s in job["sets"]:
                    cmd += ["--set", s]
                t_run = time.monotonic()
                p = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
                res["vmsim_s"] = time.monotonic() - t_run  # the run itself, for the engine's overhead
                _lane_result(res, os.path.join(d, out), scenario, bundle, p.returncode, p.stderr)
    finally:
        shutil.rmtree(d, ignore_errors=True)
    wall_s = (time.monotonic() - t0) / len(jobs)
    for res in results:
        res["wall_s"] = wall_s
    return results


# --- the design ------------------------------------------------------------------------------------

def build_design(grid, random_, lhs, samples, design_seed):
    """The design points: [(key, value) ...] per point (grid x samples)."""
    import numpy as np

    if random_ and lhs:
        raise UserError("--random and --lhs: give one kind of sampling")
    ranges = random_ or lhs
    if ranges and not samples:
        raise UserError(f"--{'random' if random_ else 'lhs'}: --samples N is needed")
    if samples and not ranges:
        raise UserError("--samples: give --random or --lhs ranges to sample")
    sampled = [[]]
    if ranges:
        rng = np.random.Generator(np.random.PCG64(design_seed))
        n, k = samples, len(ranges)
        if random_:
            u = rng.random((n, k))
        else:  # one sample in each of n strata per key, strata paired at random
            u = np.empty((n, k))
            for j in range(k):
                u[:, j] = (rng.permutation(n) + rng.random(n)) / n
        sampled = [[(key, float(lo + u[i, j] * (hi - lo))) for j, (key, (lo, hi)) in enumerate(ranges)]
                   for i in range(n)]
    keys = [k for k, _ in grid]
    points = []
    for combo in itertools.product(*[v for _, v in grid]):
        for s in sampled:
            points.append(list(zip(keys, combo)) + s)
    return points


def referenced_files(scn, scenario_path):
    """Files the scenario reads (replay recordings): [(dotted key, path as written, absolute path)].
    Embedded Coder models are refused: their libraries are built for one machine."""
    base = os.path.dirname(os.path.abspath(scenario_path))
    found = []

    def walk(node, path):
        if isinstance(node, dict):
            if node.get("kind") == "ert":
                raise UserError(f"{scenario_path}: {path or '(top level)'}: an Embedded Coder model (kind ert) "
                                "cannot travel to the workers (its library is built for one machine); "
                                "studies run the generated models")
            for k, v in node.items():
                p = f"{path}.{k}" if path else str(k)
                if p == "outputs":
                    continue
                if isinstance(v, str) and (k == "file" or str(k).endswith("_file")):
                    full = v if os.path.isabs(v) else os.path.join(base, v)
                    if not os.path.isfile(full):
                        raise UserError(f"{scenario_path}: {p}: no file {full}")
                    found.append((p, v, full))
                else:
                    walk(v, p)
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, f"{path}[{i}]")

    walk(scn, "")
    return found


def make_bundle(scenario_path, scn, vmsim_hint, version, user_metrics, keep_logs):
    """What travels to every worker once: the scenario's and its files' bytes, and the assignments
    that point the scenario at the files' new places where they lie outside its folder."""
    name = os.path.basename(scenario_path)
    with open(scenario_path, "rb") as f:
        files = {name: f.read()}
    extra_sets = []
    for i, (key, written, full) in enumerate(referenced_files(scn, scenario_path)):
        rel = os.path.normpath(written)
        if os.path.isabs(written) or rel.startswith(".."):
            rel = f"files/{i}/{os.path.basename(full)}"
            extra_sets.append(f"{key}={rel}")
        with open(full, "rb") as f:
            files[rel] = f.read()
    shared = (isinstance(scn.get("automation"), dict)
              and any(isinstance(t, dict) and t.get("kind") == "road" for t in scn.get("tasks") or []))
    return {"scenario": name, "files": files, "vmsim": vmsim_hint, "version": version,
            "metrics": user_metrics, "keep_logs": keep_logs, "shared": shared}, extra_sets


def run_hash(bundle, sets):
    h = hashlib.sha256()
    h.update(bundle["version"].encode() + b"\0")
    for rel in sorted(bundle["files"]):
        h.update(rel.encode() + b"\0" + hashlib.sha256(bundle["files"][rel]).digest())
    for s in sets:
        h.update(s.encode() + b"\0")
    return h.hexdigest()[:16]


def validate_inputs(vmsim, scenario_path, set_lists):
    """`vmsim validate` of the scenario with each list of assignments: every key and value is
    checked by vmsim's own schema before anything runs."""
    for sets in set_lists:
        cmd = [vmsim, "validate", scenario_path]
        for s in sets:
            cmd += ["--set", s]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            # the study's assignments are vmsim's --set: name them as the user wrote them
            msg = (r.stderr.strip() or r.stdout.strip()).replace("vmsim validate: ", "").replace("--set ", "")
            raise UserError(msg)


# --- results --------------------------------------------------------------------------------------

def t_quantile(n):
    """Two-sided 95 % quantile of Student's t with n - 1 degrees of freedom."""
    from scipy.special import stdtrit  # scipy.special alone: a fifth of scipy.stats' import time

    return float(stdtrit(n - 1, 0.975))


def aggregate(points, results):
    """Per design point and metric: n, mean, sd and the 95 % confidence interval of the mean."""
    import numpy as np

    rows = []
    for i, point in enumerate(points):
        rs = [r for r in results if r["point_index"] == i]
        ok = [r for r in rs if r["status"] == "ok"]
        names = []
        for r in ok:
            names += [n for n in r["metrics"] if n not in names]
        for name in names:
            v = np.array([r["metrics"][name] for r in ok if name in r["metrics"]], dtype=float)
            n = len(v)
            mean = float(np.mean(v))
            sd = float(np.std(v, ddof=1)) if n > 1 else math.nan
            half = t_quantile(n) * sd / math.sqrt(n) if n > 1 else math.nan
            rows.append({"point": i, "values": point, "metric": name, "n": n, "failed": len(rs) - len(ok),
                         "mean": mean, "sd": sd, "ci95_lo": mean - half, "ci95_hi": mean + half})
    return rows


def fmt(x):
    return "" if isinstance(x, float) and math.isnan(x) else f"{x:.6g}"


def write_results(out, scenario_path, keys, points, results, total, plots):
    rows = aggregate(points, results)
    with open(os.path.join(out, "study.csv.part"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point"] + keys + ["metric", "n", "failed", "mean", "sd", "ci95_lo", "ci95_hi"])
        for r in rows:
            vals = dict(r["values"])
            w.writerow([r["point"]] + [vals[k] for k in keys] + [r["metric"], r["n"], r["failed"]]
                       + [repr(r[c]) for c in ("mean", "sd", "ci95_lo", "ci95_hi")])
    os.replace(os.path.join(out, "study.csv.part"), os.path.join(out, "study.csv"))
    with open(os.path.join(out, "runs.csv.part"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["hash", "point"] + keys + ["seed", "status", "metric", "value"])
        for r in sorted(results, key=lambda r: (r["point_index"], str(r["seed"]))):
            vals = dict(points[r["point_index"]])
            head = [r["hash"], r["point_index"]] + [vals[k] for k in keys] + [r["seed"], r["status"]]
            if r["status"] != "ok":
                w.writerow(head + ["", ""])
            for name, v in r.get("metrics", {}).items():
                w.writerow(head + [name, repr(v)])
    os.replace(os.path.join(out, "runs.csv.part"), os.path.join(out, "runs.csv"))

    failed = [r for r in results if r["status"] != "ok"]
    lines = [f"# Study of {os.path.basename(scenario_path)}", "",
             f"{len(results)} of {total} runs done, {len(failed)} failed; {len(points)} design point(s). "
             "Mean, standard deviation and 95 % confidence interval of the mean (Student's t) per "
             "design point; a point with one run has no spread.", ""]
    lines.append("| point | " + " | ".join(keys) + (" | " if keys else "") +
                 "metric | n | mean | sd | 95 % CI |")
    lines.append("|---|" + "---|" * len(keys) + "---|---|---|---|---|")
    for r in rows:
        vals = dict(r["values"])
        ci = "" if math.isnan(r["sd"]) else f"[{fmt(r['ci95_lo'])}, {fmt(r['ci95_hi'])}]"
        lines.append(f"| {r['point']} | " + "".join(f"{fmt(vals[k]) if isinstance(vals[k], float) else vals[k]} | "
                                                   for k in keys)
                     + f"{r['metric']} | {r['n']} | {fmt(r['mean'])} | {fmt(r['sd'])} | {ci} |")
    if failed:
        lines += ["", "## Failed runs", ""]
        for r in failed:
            diag = r.get("diagnosis", "").strip().splitlines()
            seed = "the scenario's" if r["seed"] is None else r["seed"]
            lines.append(f"- {r['hash']} (point {r['point_index']}, seed {seed}): "
                         f"{diag[-1] if diag else 'failed'}")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "study.md.part"), "w") as f:
        f.write(text)
    os.replace(os.path.join(out, "study.md.part"), os.path.join(out, "study.md"))
    if plots and keys and rows:
        draw_plots(out, keys, points, results, rows)
    return rows


def draw_plots(out, keys, points, results, rows):
    """plot_<metric>.png: each metric against each varied key, every run and each point's mean with
    its 95 % confidence interval."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    metrics = []
    for r in rows:
        if r["metric"] not in metrics:
            metrics.append(r["metric"])
    for name in metrics:
        fig, axes = plt.subplots(1, len(keys), figsize=(4.5 * len(keys), 3.6), squeeze=False)
        for ax, key in zip(axes[0], keys):
            values = [dict(p)[key] for p in points]
            numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
            cats = [] if numeric else sorted({str(v) for v in values})

            def x_of(v):
                return v if numeric else cats.index(str(v))

            xs = [x_of(dict(points[r["point_index"]])[key]) for r in results
                  if r["status"] == "ok" and name in r["metrics"]]
            ys = [r["metrics"][name] for r in results if r["status"] == "ok" and name in r["metrics"]]
            ax.plot(xs, ys, ".", color="grey", alpha=0.5, label="runs")
            pr = [r for r in rows if r["metric"] == name]
            px = [x_of(dict(r["values"])[key]) for r in pr]
            py = [r["mean"] for r in pr]
            err = [0.0 if math.isnan(r["sd"]) else r["ci95_hi"] - r["mean"] for r in pr]
            ax.errorbar(px, py, yerr=err, fmt="o", ms=4, capsize=3, label="point mean, 95 % CI")
            if not numeric:
                ax.set_xticks(range(len(cats)), cats)
            ax.set_xlabel(key)
            ax.set_ylabel(name)
            ax.grid(True, alpha=0.3)
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"plot_{name}.png"), dpi=100)
        plt.close(fig)


# --- the study ------------------------------------------------------------------------------------

def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="vmsim study", description="Runs a scenario many times (a grid, random or Latin-hypercube "
        "samples, seeds) on Dask distributed: this machine's cores, or a cluster (--scheduler).",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", nargs="?", help="scenario file (or `scenario:` in the study file)")
    p.add_argument("--vmsim", required=True, help=argparse.SUPPRESS)
    p.add_argument("--study", metavar="FILE", help="study file (YAML, docs/studies.md)")
    p.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2,...",
                   help="every value of KEY, in every combination with the other grids")
    p.add_argument("--random", action="append", default=[], metavar="KEY=LO:HI",
                   help="KEY uniform in [LO, HI] (with --samples)")
    p.add_argument("--lhs", action="append", default=[], metavar="KEY=LO:HI",
                   help="KEY Latin-hypercube sampled in [LO, HI] (with --samples)")
    p.add_argument("--samples", type=int, metavar="N", help="number of random or LHS samples")
    p.add_argument("--design-seed", type=int, metavar="N", help="seed of the samples (default 0)")
    p.add_argument("--seeds", metavar="N|S1,S2,...", help="runs per design point: seeds 1..N, or these seeds "
                   "(default: the scenario's seed, one run)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="for every run")
    p.add_argument("--metric", action="append", default=[], metavar="NAME=EXPR",
                   help="a metric over logged signals, e.g. roll_max=max(abs(chassis_roll_rad)); functions: "
                   + ", ".join(FUNCTIONS))
    p.add_argument("--out", help="output folder (default out/study)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="a running Dask scheduler (default: a "
                   "local cluster on this machine's cores)")
    p.add_argument("-j", "--workers", type=int, metavar="N", help="local cluster: runs at a time "
                   "(default: all cores)")
    p.add_argument("--batch", type=int, choices=range(1, 5), metavar="N",
                   help="runs per `vmsim run`, 1 to 4: up to four runs in lockstep in one process, the "
                        "models they share advanced four at a time, with the results each run gives alone "
                        "(default 4 where the CPU has AVX2, else 1)")
    p.add_argument("--keep-logs", action="store_true", default=None,
                   help="bring each run's logs and summary.json back into OUT/runs/<hash>/")
    p.add_argument("--no-plots", action="store_true", help="no plot_<metric>.png")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.add_argument("--dry-run", action="store_true", help="check the input and list the runs, run nothing")
    p.add_argument("--rerun-failed", action="store_true", help="run the recorded failed runs again")
    return p.parse_args(argv)


class Study:
    def __init__(self, a):
        self.a = a
        f = load_study_file(a.study) if a.study else {}
        self.scenario = a.scenario or f.get("scenario")
        if a.scenario and f.get("scenario"):
            raise UserError(f"{a.study}: scenario: given in the study file and on the command line")
        if not self.scenario:
            raise UserError("no scenario: give SCENARIO or `scenario:` in a study file (--study)")
        try:
            with open(self.scenario) as fh:
                self.scn = yaml.safe_load(fh)
        except OSError as e:
            raise UserError(f"{self.scenario}: cannot read the scenario: {e.strerror}") from None
        except yaml.YAMLError as e:
            raise UserError(f"{self.scenario}: not YAML: {e}") from None
        if not isinstance(self.scn, dict):
            raise UserError(f"{self.scenario}: not a scenario (expected a map of keys)")

        self.fixed = [(k, yaml_text(v)) for k, v, _ in f.get("set", [])]
        for s in a.set:
            k, v = split_assignment("--set", s)
            self.fixed.append((k, v))
        grid = [(k, v) for k, v, _ in f.get("grid", [])]
        for g in a.grid:
            k, vs = split_assignment("--grid", g)
            grid.append((k, [yaml_value("--grid", g, x) for x in vs.split(",")]))
        random_ = [(k, r) for k, r, _ in f.get("random", [])]
        lhs = [(k, r) for k, r, _ in f.get("lhs", [])]
        for opt, lst, dst in (("--random", a.random, random_), ("--lhs", a.lhs, lhs)):
            for g in lst:
                k, r = split_assignment(opt, g)
                parts = r.split(":")
                try:
                    dst.append((k, parse_range([yaml_value(opt, g, x) for x in parts])))
                except UserError as e:
                    raise UserError(f"{opt} {g}: {e} (KEY=LO:HI)") from None
        self.keys = [k for k, _ in grid] + [k for k, _ in random_ + lhs]
        dup = {k for k in self.keys if self.keys.count(k) > 1}
        if dup:
            raise UserError(f"{', '.join(sorted(dup))}: varied twice")
        if a.samples is not None and a.samples < 1:
            raise UserError(f"--samples {a.samples}: expected at least 1")
        samples = a.samples if a.samples is not None else f.get("samples")
        design_seed = a.design_seed if a.design_seed is not None else f.get("design_seed", 0)
        self.points = build_design(grid, random_, lhs, samples, design_seed)
        try:
            self.seeds = parse_seeds(a.seeds) if a.seeds is not None else f.get("seeds")
        except UserError as e:
            raise UserError(f"--seeds {a.seeds}: {e}") from None
        if self.seeds and "seed" in self.keys + [k for k, _ in self.fixed]:
            raise UserError("seed: varied by --seeds and also set or varied as a key")
        self.metrics = list(f.get("metrics", []))
        for m in a.metric:
            name, expr = split_assignment("--metric", m)
            if not name.replace("_", "").isalnum():
                raise UserError(f"--metric {m}: '{name}' is not a name (letters, digits, _)")
            try:
                self.metrics.append((name, Metric(name, expr)))
            except UserError as e:
                raise UserError(f"--metric {m}: {e}") from None
        names = [n for n, _ in self.metrics]
        if len(set(names)) != len(names):
            raise UserError(f"metrics: a name is given twice ({', '.join(names)})")
        self.out = a.out or f.get("out") or os.path.join("out", "study")
        self.keep_logs = bool(a.keep_logs if a.keep_logs is not None else f.get("keep_logs", False))
        self.batch = a.batch if a.batch is not None else default_batch()

        r = subprocess.run([a.vmsim, "--version"], capture_output=True, text=True)
        self.version = r.stdout.strip()
        if a.scheduler and not a.scheduler.startswith(("tcp://", "tls://", "ucx://", "inproc://")):
            raise UserError(f"--scheduler {a.scheduler}: expected tcp://HOST:PORT")
        if a.workers is not None and (a.workers < 1 or a.scheduler):
            raise UserError("-j/--workers: a number >= 1, for the local cluster only (not with --scheduler)")
        self.bundle, extra = make_bundle(self.scenario, self.scn, None if a.scheduler else a.vmsim,
                                         self.version, self.metrics, self.keep_logs)
        base = [f"{k}={v}" for k, v in self.fixed] + extra
        self.jobs = []
        for i, point in enumerate(self.points):
            for seed in self.seeds or [None]:
                sets = base + [f"{k}={yaml_text(v)}" for k, v in point]
                if seed is not None:
                    sets.append(f"seed={seed}")
                self.jobs.append({"point_index": i, "point": point, "seed": seed, "sets": sets,
                                  "hash": run_hash(self.bundle, sets)})
        self.check(grid, random_ + lhs)

    def check(self, grid, ranges):
        """Every key and value through `vmsim validate` before anything runs: the fixed assignments
        with the first point's, then each grid value, each range's ends and the seeds' extremes in
        turn; and the metrics' signals against what the scenario logs."""
        first = self.jobs[0]["sets"]
        lists = [first]

        def vary(key, value):
            lists.append([x for x in first if x.split("=", 1)[0] != key] + [f"{key}={yaml_text(value)}"])

        for k, values in grid:
            for v in values[1:]:
                vary(k, v)
        for k, (lo, hi) in ranges:
            vary(k, lo)
            vary(k, hi)
        if self.seeds and len(self.seeds) > 1:
            vary("seed", max(self.seeds))
        # checked as the workers will run it: the bundle's files laid out in a folder of their own
        with tempfile.TemporaryDirectory(prefix="vmsim-study-check-") as d:
            for rel, data in self.bundle["files"].items():
                p = os.path.join(d, rel)
                os.makedirs(os.path.dirname(p), exist_ok=True)
                with open(p, "wb") as f:
                    f.write(data)
            here = os.path.join(d, self.bundle["scenario"])
            try:
                validate_inputs(self.a.vmsim, here, lists)
            except UserError as e:
                raise UserError(str(e).replace(here, self.scenario).replace(d + "/", "")) from None
            logged = logged_signals(self.a.vmsim, here, first) if self.metrics else None
        if logged is not None:
            for name, m in self.metrics:
                missing = sorted(s for s in m.signals if s not in logged and s != "t")
                if missing:
                    raise UserError(f"metric {name}: {', '.join(missing)} not logged by "
                                    f"{self.scenario} (log it in outputs.logs, e.g. with --set)")

    def results_dir(self):
        return os.path.join(self.out, "runs")

    def done(self):
        d, out = self.results_dir(), {}
        for job in self.jobs:
            p = os.path.join(d, job["hash"] + ".json")
            if os.path.isfile(p):
                try:
                    with open(p) as f:
                        r = json.load(f)
                except (OSError, ValueError):
                    continue  # unreadable: run it again
                if r.get("status") == "ok" or not self.a.rerun_failed:
                    out[job["hash"]] = r
        return out

    def save(self, res):
        d = self.results_dir()
        files = res.pop("files", None)
        if files:
            ld = os.path.join(d, res["hash"])
            os.makedirs(ld, exist_ok=True)
            for name, data in files.items():
                with open(os.path.join(ld, name), "wb") as f:
                    f.write(data)
        p = os.path.join(d, res["hash"] + ".json")
        with open(p + ".part", "w") as f:
            f.write(json.dumps(res, indent=1))
        os.replace(p + ".part", p)


def logged_signals(vmsim, scenario, sets):
    """The signals the scenario's CSV logs hold: the headers of a run of no duration (in a
    temporary folder: nothing of the study runs); None when that run fails (the study reports it)."""
    with tempfile.TemporaryDirectory(prefix="vmsim-study-check-") as d:
        cmd = [vmsim, "run", scenario, "-q", "--duration", "0", "--out", d]
        for s in sets:
            cmd += ["--set", s]
        if subprocess.run(cmd, capture_output=True, text=True).returncode != 0:
            return None
        names = set()
        for f in os.listdir(d):
            if f.endswith(".csv"):
                with open(os.path.join(d, f)) as fh:
                    names.update(h.split(" [")[0] for h in fh.readline().rstrip("\n").split(","))
        return names


def main(argv):
    a = parse_args(argv)
    st = Study(a)
    os.makedirs(st.results_dir(), exist_ok=True)
    done = st.done()
    todo = [j for j in st.jobs if j["hash"] not in done]
    total = len(st.jobs)
    print(f"vmsim study {os.path.basename(st.scenario)}: {len(st.points)} design point(s) x "
          f"{len(st.seeds or [None])} seed(s) = {total} runs; {len(done)} already done in {st.results_dir()}/, "
          f"{len(todo)} to run" + (f", up to {st.batch} per vmsim run (--batch)" if st.batch > 1 else ""),
          file=sys.stderr)
    if a.dry_run:
        group = {j["hash"]: g for g, b in enumerate(batches(todo, st.batch)) for j in b}
        for j in st.jobs:
            state = "done" if j["hash"] in done else "to run"
            where = f"  batch {group[j['hash']]}" if j["hash"] in group and st.batch > 1 else ""
            print(f"{j['hash']}  {state:6}{where}  " + " ".join(f"--set {s}" for s in j["sets"]))
        return EXIT_OK
    results = {j["hash"]: dict(done[j["hash"]], point_index=j["point_index"]) for j in st.jobs
               if j["hash"] in done}
    interrupted, cluster_error = False, None
    if todo:
        interrupted, cluster_error = run_jobs(st, todo, results)
    res = [results[j["hash"]] for j in st.jobs if j["hash"] in results]
    write_results(st.out, st.scenario, st.keys, st.points, res, total, not a.no_plots)
    failed = [r for r in res if r["status"] != "ok"]
    print(f"vmsim study: {len(res)} of {total} runs done, {len(failed)} failed; "
          f"results in {st.out}/study.md, study.csv, runs.csv", file=sys.stderr)
    for r in failed:
        diag = r.get("diagnosis", "").strip().splitlines()
        print(f"  failed: {r['hash']} (" + " ".join(r["sets"][-3:]) + f"): {diag[-1] if diag else ''}",
              file=sys.stderr)
    if cluster_error:
        print(f"vmsim study: {cluster_error}", file=sys.stderr)
    if interrupted:
        print(f"vmsim study: interrupted; {total - len(res)} runs left: the same command resumes",
              file=sys.stderr)
    return EXIT_FAILED if failed or interrupted or cluster_error or len(res) < total else EXIT_OK


def batches(jobs, n):
    """The jobs in groups of up to n, in order: one `vmsim run` each (lockstep lanes when n > 1)."""
    return [jobs[i:i + n] for i in range(0, len(jobs), n)]


def default_batch():
    """4 where the CPU has AVX2 (the batched models' four lanes in one vector), else 1."""
    try:
        with open("/proc/cpuinfo") as f:
            return 4 if re.search(r"^flags\s*:.*\bavx2\b", f.read(), re.M) else 1
    except OSError:
        return 1


def _identity(x):
    return x


def run_jobs(st, todo, results):
    """Runs `todo` on the cluster, saving each result as it comes; (interrupted, cluster error)."""
    import logging

    import cloudpickle
    from tqdm import tqdm

    for name in ("distributed", "tornado", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)
    import dask
    import distributed

    # The workers' statistical profiler samples every thread's stack every 10 ms: a tenth of a core
    # that the runs would otherwise get (remote workers: DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False).
    dask.config.set({"distributed.worker.profile.enabled": False})

    # The worker-side functions travel by value: the workers need none of vmsim's Python files.
    if __name__ != "__main__":
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    if st.bundle["shared"]:
        import shared_control

        cloudpickle.register_pickle_by_value(shared_control)
    a = st.a
    cluster = None
    try:
        if a.scheduler:
            try:
                client = distributed.Client(a.scheduler, timeout=10)
            except (OSError, TimeoutError) as e:
                return False, f"cannot reach the scheduler {a.scheduler}: {e}"
        else:
            n = a.workers or os.cpu_count() or 1
            cluster = distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=False,
                                               dashboard_address=None, silence_logs=logging.CRITICAL)
            client = distributed.Client(cluster)
    except Exception as e:  # noqa: BLE001 - Dask raises many kinds; the user gets the message
        return False, f"cannot start the local cluster: {e}"
    interrupted, error = False, None
    futures = []
    bar = None
    try:
        probes = client.run(probe_worker, st.bundle["vmsim"])
        good = [w for w, p in probes.items() if p.get("version") == st.version]
        for w, p in sorted(probes.items()):
            if w not in good:
                why = p.get("error") or f"{p['vmsim']} is {p['version'] or 'of no version'}"
                print(f"vmsim study: worker {w} refused: {why}, not the client's {st.version}", file=sys.stderr)
        if not good:
            return False, ("no worker to run on" if not probes else
                           f"no worker runs {st.version} (every worker was refused)")
        print(f"vmsim study: {len(good)} worker(s) on {a.scheduler or 'this machine'}", file=sys.stderr)
        # The bundle as a task's result, not scattered data: a task can be computed again when the
        # worker holding its result dies, scattered data would be lost with its dependents.
        bundle = client.submit(_identity, st.bundle, key=f"vmsim-bundle-{uuid.uuid4().hex}", pure=False)
        groups = batches(todo, st.batch)
        futures = [client.submit(run_batch, bundle, group,
                                 key=f"vmsim-run-{group[0]['hash']}-{uuid.uuid4().hex[:8]}", pure=False,
                                 workers=good if a.scheduler else None) for group in groups]
        by_key = {f.key: group for f, group in zip(futures, groups)}
        bar = tqdm(total=len(todo), unit="run", disable=a.quiet, file=sys.stderr, dynamic_ncols=True,
                   smoothing=0.1)
        for fut in distributed.as_completed(futures):
            group = by_key[fut.key]
            try:
                got = fut.result()
                for res in got:
                    st.save(res)
            except Exception as e:  # noqa: BLE001 - the worker, not the run, failed: not saved, run again
                error = f"a run could not run on the cluster ({type(e).__name__}: {e}); the same command retries it"
                got = [{"hash": job["hash"], "point": job["point"], "seed": job["seed"], "sets": job["sets"],
                        "status": "failed", "diagnosis": f"{type(e).__name__}: {e}"} for job in group]
            for job, res in zip(group, got):
                results[job["hash"]] = dict(res, point_index=job["point_index"])
            bar.update(len(group))
            if any(res["status"] != "ok" for res in got):
                bar.set_postfix(failed=sum(1 for r in results.values() if r["status"] != "ok"))
    except KeyboardInterrupt:
        interrupted = True
    finally:
        if bar is not None:
            bar.close()
        with _quiet_signals():
            try:
                if futures:
                    client.cancel(futures)
                client.close(timeout=5)
                if cluster is not None:
                    cluster.close(timeout=5)
            except Exception:  # noqa: BLE001 - shutting down after an interrupt; results are saved
                pass
    return interrupted, error


class _quiet_signals:
    """SIGINT ignored while the cluster shuts down (a second Ctrl-C would print Dask's traceback)."""

    def __enter__(self):
        self.old = signal.signal(signal.SIGINT, signal.SIG_IGN)

    def __exit__(self, *exc):
        signal.signal(signal.SIGINT, self.old)


def _interrupt(signum, frame):
    raise KeyboardInterrupt


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    signal.signal(signal.SIGTERM, _interrupt)  # SIGTERM stops a study as Ctrl-C does, results kept
    try:
        sys.exit(main(sys.argv[1:]))
    except UserError as e:
        print(f"vmsim study: {e}", file=sys.stderr)
        sys.exit(EXIT_USAGE)
    except KeyboardInterrupt:
        print("vmsim study: interrupted before any run started", file=sys.stderr)
        sys.exit(EXIT_FAILED)
    except OSError as e:
        print(f"vmsim study: {e}", file=sys.stderr)
        sys.exit(EXIT_FAILED)
