#!/usr/bin/env python3
"""Benchmark of the Python module (not a test: figures for the README).

- sim.step(2000) against the same ticks stepped in C++ (tests/bench/step_bench.cpp), same scenario,
  same overrides, rounds of both interleaved, the best of each; times are CPU time of the stepping
  thread (the machine is shared: CPU time is less noisy than wall time);
- the per-call overhead of sim.step(1) (over a C++ tick's own cost);
- the per-call cost of a Python task (add_task) that reads and writes, over the same run without it.

    cmake --build build/release --target vmsim_python step_bench
    PYTHONPATH=build/release/python /usr/bin/python3 tests/bench/python_bench.py [--build build/release]
"""
import argparse
import json
import pathlib
import subprocess
import time

import vmsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
SET = {"duration_s": 1e6, "outputs.folder": "/tmp/vmsim_step_bench", "outputs.logs": [], "outputs.summary": False}


def best(fn, repeats):
    return min(fn() for _ in range(repeats))


def py_step2000(path, calls):
    sim = vmsim.Simulation(path, set=SET)
    sim.step(2000)
    t0 = time.thread_time()
    for _ in range(calls):
        sim.step(2000)
    return (time.thread_time() - t0) / calls


def py_step1(path, calls):
    sim = vmsim.Simulation(path, set=SET)
    sim.step(2000)
    t0 = time.thread_time()
    for _ in range(calls):
        sim.step(1)
    return (time.thread_time() - t0) / calls


def py_task(path, ticks, with_task):
    tasks = []
    calls = [0]
    if with_task:
        def fn(t_s, s):
            calls[0] += 1
            return [s["operator.throttle"] * 0.5]

        tasks = [{"fn": fn, "rate": "controller", "reads": ["operator.throttle"], "writes": ["python.x"]}]
    sim = vmsim.Simulation(path, set=SET, tasks=tasks)
    sim.step(2000)
    calls[0] = 0
    t0 = time.thread_time()
    sim.step(ticks)
    return time.thread_time() - t0, calls[0]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", default=str(ROOT / "build" / "release"))
    p.add_argument("--scenario", default=str(ROOT / "scenarios" / "validation.yaml"))
    p.add_argument("--calls", type=int, default=20)
    p.add_argument("--repeats", type=int, default=5)
    a = p.parse_args()
    def cpp_step2000():
        out = subprocess.run([str(pathlib.Path(a.build) / "tests" / "step_bench"), a.scenario, str(a.calls), "1"],
                             check=True, capture_output=True, text=True).stdout
        return json.loads(out)["step2000_s"]

    cpp = py = step1 = base = t_task = float("inf")
    n_calls = 0
    for _ in range(a.repeats):  # interleaved, so that both see the same neighbours
        cpp = min(cpp, cpp_step2000())
        py = min(py, py_step2000(a.scenario, a.calls))
        step1 = min(step1, py_step1(a.scenario, 20000))
        base = min(base, py_task(a.scenario, 20000, False)[0])
        t, n_calls = py_task(a.scenario, 20000, True)
        t_task = min(t_task, t)
    r = {
        "scenario": pathlib.Path(a.scenario).name,
        "cpp_step2000_ms": cpp * 1e3,
        "python_step2000_ms": py * 1e3,
        "ratio": py / cpp,
        "python_step1_us": step1 * 1e6,
        "step1_overhead_us": (step1 - cpp / 2000) * 1e6,
        "task_calls": n_calls,
        "task_per_call_us": (t_task - base) / n_calls * 1e6,
    }
    print(json.dumps(r, indent=2))


if __name__ == "__main__":
    main()
