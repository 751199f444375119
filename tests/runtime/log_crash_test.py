#!/usr/bin/env python3
"""A real-time run killed by SIGKILL keeps its CSV log's rows up to the last flush, whole.

  log_crash_test.py VMSIM SOURCE_DIR WORK_DIR

Runs scenarios/vehicle_demo.yaml in real time (flush interval 0.5 s, the default), waits until the
log's .part file holds rows of two flushes (each less than half the 64 KiB buffer: flushed by
time), kills the process with SIGKILL and reads the .part: a header, at least one row, every row
with every column, every cell a number, the time increasing.
About 1.5 s.
"""

import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, fail  # noqa: E402


def main():
    vmsim, root, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    part = os.path.join(work, "log.csv.part")
    proc = subprocess.Popen([vmsim, "run", os.path.join(root, "scenarios", "vehicle_demo.yaml"), "--mode",
                             "realtime", "--duration", "20", "--out", work, "--quiet"],
                            cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    sizes = []
    try:
        # Poll until the file has grown twice past its header (two flushes); the bound (15 s)
        # only ends a broken build's wait.
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and proc.poll() is None:
            size = os.path.getsize(part) if os.path.exists(part) else -1
            if size > 0 and (not sizes or size > sizes[-1]):
                sizes.append(size)
            if len(sizes) >= 3:
                break
            time.sleep(0.01)
    finally:
        still_running = proc.poll() is None
        if still_running:
            proc.send_signal(signal.SIGKILL)
        proc.wait()
    err = proc.stderr.read().decode(errors="replace")
    check(still_running, "vmsim was still running when it was killed" + ("" if still_running else ": " + err))
    check(len(sizes) >= 3, f"the .part grew with the run (sizes seen: {sizes})")
    steps = [b - a for a, b in zip(sizes, sizes[1:])]
    check(all(0 < s < 32768 for s in steps),
          f"it grew in steps of {steps} bytes: flushed by time, not when the 64 KiB buffer fills")
    check(not os.path.exists(os.path.join(work, "log.csv")), "no log.csv: the killed run's log is only .part")
    with open(part, "rb") as f:
        data = f.read()
    check(data.endswith(b"\n"), "the .part ends with a whole line")
    lines = data.decode().split("\n")[:-1]
    header = lines[0].split(",")
    check(header[0] == "t [s]" and all(h.endswith("]") for h in header), f"a header of {len(header)} columns")
    rows = lines[1:]
    check(len(rows) >= 1, f"{len(rows)} rows in the .part")
    last_t = -1.0
    for n, line in enumerate(rows, start=2):
        cells = line.split(",")
        if len(cells) != len(header):
            fail(f"line {n}: {len(cells)} cells, the header has {len(header)}: {line!r}")
        try:
            values = [float(c) for c in cells]
        except ValueError:
            fail(f"line {n}: a cell is not a number: {line!r}")
        if values[0] <= last_t:
            fail(f"line {n}: time {values[0]} after {last_t}")
        last_t = values[0]
    check(True, f"every row has {len(header)} numbers and the time increases (up to t = {last_t} s)")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
