#!/usr/bin/env python3
"""Soak test: the validation scenario (scenarios/validation.yaml) for an hour of simulated time in
SIL, with its logs and DDS publishing on (the real Cyclone DDS, loopback, a domain of its own) and
a real subscriber (`vmsim echo status`) reading the run's status all along.

While the run goes, the process's resident memory (/proc/PID/status VmRSS) and open file
descriptors (/proc/PID/fd) are sampled every --sample-s wall seconds. After a warm-up (the first
10 % of the samples: loading, DDS discovery, the logs' buffers and the allocator settling), the
samples are cut in thirds; the largest RSS of the last third may exceed the largest of the first
third by at most --rss-slack-kib (default 1024 KiB), and the file descriptors may not grow at all.
The slack: RSS moves by a few pages as the allocator and Cyclone's buffers come and go (measured
here: +8 KiB between the thirds of an hour, 12.5 MiB in all); a leak of 1 KiB per simulated second
(or of 10 bytes per 100 Hz DDS sample) adds at least 1.2 MiB between the thirds of an hour and
fails. Every file the run opens is opened at its
start, so one more descriptor later is a leak.

The road: past the end of the scenario's described shape (the arc ends at s = 110 m) the road goes
on straight, and the automation and the simulated human keep following it at 1 m/s, so the
scenario runs as it is for any duration (no repeating needed): duration_s is only overridden.

Then every log must be complete: summary.json says completed, every log `complete` (renamed from
.part), and its `rows` equal the rows in the file; the subscriber's samples must span at least 90 %
of the simulated time (it may miss samples: the run is 60 times faster than real time).

--hours H (or the environment variable VMSIM_SOAK_HOURS) runs H simulated hours instead of one,
e.g. 24 for a day (about 25 minutes on this machine, 1.4 GB of logs in --work).
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

checks = []


def check(cond, msg, detail=""):
    checks.append((msg, bool(cond)))
    print(("ok: " if cond else "FAIL: ") + msg + ("" if cond or not detail else " -- " + str(detail)), flush=True)


def rss_kib(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return None


def open_fds(pid):
    return len(os.listdir("/proc/%d/fd" % pid))


def scenario_text(source, domain):
    """validation.yaml with a DDS task added and a second, faster log; nothing else changed."""
    with open(os.path.join(source, "scenarios", "validation.yaml")) as f:
        text = f.read()
    if text.count("\noutputs:") != 1 or text.count("      decimation: 20\n") != 1:
        sys.exit("FAIL: scenarios/validation.yaml no longer has the outputs block this test extends")
    dds = ("  - kind: dds\n    domain: %d\n    loopback: true\n"
           "    signals: [rate_ref_*, automation.*, road.*, err.*, obstacle.*]\n" % domain)
    text = text.replace("\noutputs:", dds + "\noutputs:")
    # the scenario's log at 10 Hz (its 100 Hz would write 310 MB an hour), and a 100 Hz one
    text = text.replace("      decimation: 20\n",
                        "      decimation: 200\n"
                        "    - {file: fast.csv, signals: [chassis_x_W_m, chassis_y_W_m, tool_tip_y_W_m],"
                        " decimation: 20}\n")
    return text


def thirds(values):
    n = len(values)
    return values[: n // 3], values[n - n // 3:]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vmsim", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--hours", type=float, default=float(os.environ.get("VMSIM_SOAK_HOURS", "1")))
    ap.add_argument("--sample-s", type=float, default=0.5)
    ap.add_argument("--rss-slack-kib", type=int, default=1024)
    a = ap.parse_args()

    duration_s = 3600.0 * a.hours
    os.makedirs(a.work, exist_ok=True)
    scenario = os.path.join(a.work, "soak.yaml")
    with open(scenario, "w") as f:
        f.write(scenario_text(a.source, a.domain))
    out = os.path.join(a.work, "out")
    print("soak: %g h simulated (duration_s=%g) on DDS domain %d, sampling every %g s"
          % (a.hours, duration_s, a.domain, a.sample_s), flush=True)

    echo = subprocess.Popen([a.vmsim, "echo", "status", "--domain", str(a.domain), "--loopback", "--quiet",
                             "--summary", "--timeout", "120"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    start = time.monotonic()
    run = subprocess.Popen([a.vmsim, "run", scenario, "--mode", "sil", "--quiet", "--out", out,
                            "--set", "duration_s=%g" % duration_s],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    samples = []  # (wall s, RSS KiB, fds)
    try:
        while run.poll() is None:
            try:
                rss, fds = rss_kib(run.pid), open_fds(run.pid)
                if rss is not None:  # None: the process has ended (a zombie has no VmRSS)
                    samples.append((time.monotonic() - start, rss, fds))
            except (FileNotFoundError, ProcessLookupError):
                pass  # the process ended between poll() and the reads
            time.sleep(a.sample_s)
        output = run.communicate()[0]
    finally:
        if run.poll() is None:
            run.kill()
            run.wait()
    wall = time.monotonic() - start
    if echo.poll() is None:
        echo.send_signal(signal.SIGINT)
    try:
        echo_err = echo.communicate(timeout=30)[1]
    except subprocess.TimeoutExpired:
        echo.kill()
        echo_err = echo.communicate()[1]

    print(output[-2000:], flush=True)
    check(run.returncode == 0, "the run exits 0", "exit code %s" % run.returncode)
    print("soak: %.1f s wall for %g s simulated (%.0fx real time), %d samples"
          % (wall, duration_s, duration_s / wall, len(samples)), flush=True)

    # flat after the warm-up
    warm = max(3, len(samples) // 10)
    steady = samples[warm:]
    check(len(steady) >= 9, "enough samples after the warm-up", len(steady))
    if len(steady) >= 9:
        first, last = thirds(steady)
        rss_first, rss_last = max(s[1] for s in first), max(s[1] for s in last)
        fd_first, fd_last = max(s[2] for s in first), max(s[2] for s in last)
        print("soak: RSS %d KiB at the first sample, %d KiB after the warm-up; largest of the first third "
              "%d KiB, of the last third %d KiB (at the end %d KiB); fds %d first, %d..%d, largest of the "
              "first third %d, of the last %d"
              % (samples[0][1], steady[0][1], rss_first, rss_last, samples[-1][1], samples[0][2],
                 min(s[2] for s in steady), max(s[2] for s in steady), fd_first, fd_last), flush=True)
        check(rss_last <= rss_first + a.rss_slack_kib,
              "resident memory is flat: the last third's largest RSS is at most %d KiB above the first's"
              % a.rss_slack_kib, "%d KiB -> %d KiB" % (rss_first, rss_last))
        check(fd_last <= fd_first, "open file descriptors do not grow", "%d -> %d" % (fd_first, fd_last))

    # every log complete
    try:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        check(False, "summary.json is written", e)
        summary = {}
    check(summary.get("status") == "completed", "the summary says completed", summary.get("status"))
    check(abs(summary.get("sim_time_s", 0) - duration_s) < 1e-6, "it ran the whole duration",
          summary.get("sim_time_s"))
    logs = summary.get("logs", [])
    check(len(logs) == 2, "both logs are in the summary", len(logs))
    for log in logs:
        path = log.get("file", "")
        check(log.get("complete") is True and not path.endswith(".part") and os.path.isfile(path)
              and not os.path.exists(path + ".part"), "log %s is complete" % os.path.basename(path), log)
        if os.path.isfile(path):
            with open(path, "rb") as f:
                lines = sum(1 for _ in f)
            check(log.get("rows") == lines - 1, "log %s: the summary's %s rows are the file's %d"
                  % (os.path.basename(path), log.get("rows"), lines - 1))
            check(log.get("dropped_rows", 0) == 0, "log %s dropped no rows" % os.path.basename(path), log)

    # the DDS subscriber saw the status across the run
    stats = None
    for line in (echo_err or "").splitlines():
        if line.startswith("{"):
            try:
                stats = json.loads(line)
            except ValueError:
                pass
    print("soak: subscriber: %s" % stats, flush=True)
    check(stats is not None and stats.get("samples", 0) > 0, "the subscriber received status samples",
          (echo_err or "")[-500:])
    if stats:
        span = stats.get("expected", 0) * stats.get("period_s", 0)
        check(span >= 0.9 * duration_s, "its samples span at least 90 %% of the run (%.0f of %g s)"
              % (span, duration_s))

    failed = [m for m, ok in checks if not ok]
    print("%d of %d checks pass" % (len(checks) - len(failed), len(checks)), flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
