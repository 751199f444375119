#!/usr/bin/env python3
"""DDS tests with real processes on loopback (unicast to 127.0.0.1, shared memory off).

  stream    the simulator in real time for 10 s at 100 Hz; a separate subscriber (vmsim-dds echo,
            built from the same IDL) receives >= 99 % of rt/joint_states with the contents of the
            simulator's own log; a late joiner gets the transient-local description
  commands  automation and operator commands from another process reach the bus and come back on
            rt/vmsim/signals (round trip); invalid samples are rejected and counted; when the sender
            stops, the fallback takes over within the deadline (staleness)
  crash     the simulator survives a subscriber's crash (SIGKILL) and restart; a subscriber survives
            the simulator's crash and receives the next run
  bench     vmsim-dds bench ping and pong in two processes: every round trip answered, the JSON
            report's figures consistent (each whole second's percentiles, the whole run's, one way =
            half)

No timing is asserted in wall-clock terms: counts and simulated-time stamps only. With
--time-scale K (the ThreadSanitizer build, whose processes are several times slower) the same
simulated timeline runs K times slower on the wall clock: the simulator at --speed 1/K, the senders
at 1/K of their rate for K times as long, every wait K times longer. Every process
that is not killed on purpose must exit 0 (in the ThreadSanitizer build a report makes it exit 66,
and its output is shown).
"""
import argparse
import atexit
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, fail  # noqa: E402


TIME_SCALE = 1.0  # --time-scale
CHILDREN = []  # every process started, ended at exit (a failed check leaves none behind)


def start(*args, **kwargs):
    p = subprocess.Popen(*args, **kwargs)
    CHILDREN.append(p)
    return p


@atexit.register
def end_children():
    for p in CHILDREN:
        if p.poll() is None:
            p.kill()
            p.wait()


def run_domain(first, step, count):
    """The DDS domain of this run: one of first, first + step, ... (count of them) chosen from the
    process id, so that a run of these tests in another build or checkout on the same machine is
    unlikely to share it (the ranges: tests/support/dds_domains.cmake)."""
    return first + step * (os.getpid() % count)


class Env:
    def __init__(self, a):
        self.a = a
        self.work = a.work
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)
        self.dom = ["--domain", str(a.domain), "--loopback"]
        self.k = a.time_scale

    def wall(self, seconds):
        """A wall-clock duration of the normal build in this build's time scale."""
        return seconds * self.k

    def arg(self, seconds):
        return "%g" % self.wall(seconds)

    def scenario(self, name, signals=None, extra="", log_signals=None):
        text = open(os.path.join(self.a.source, "scenarios", "plant_dds.yaml")).read()
        text = text.replace("domain: 42", "domain: %d" % self.a.domain)
        if signals:
            text = re.sub(r"signals: \[joint_\*_rad, tool_tip[^\]]*\]", "signals: [%s]" % signals, text)
        if log_signals:
            text = text.replace("signals: [joint_*_rad, tool_tip_*_W_m]", "signals: [%s]" % log_signals)
        text += extra
        path = os.path.join(self.work, name + ".yaml")
        open(path, "w").write(text)
        return path

    def sim(self, scenario, duration, out):
        return start([self.a.vmsim, "run", scenario, "--mode", "realtime", "--duration", str(duration),
                      "--speed", "%g" % (1.0 / self.k), "--out", os.path.join(self.work, out)],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    def echo(self, topic, name, *extra):
        out = open(os.path.join(self.work, name + ".jsonl"), "w")
        err = open(os.path.join(self.work, name + ".err"), "w")
        p = start([self.a.tool, "echo", topic] + self.dom + list(extra), stdout=out, stderr=err)
        p.err_path = err.name
        return p

    def done(self, p, what):
        """Waits for a subscriber and checks that it ended normally (its stderr shown otherwise)."""
        rc, _ = finish(p, what)
        if rc != 0:
            print(open(p.err_path).read(), flush=True)
        check(rc == 0, "%s exited normally (rc %d)" % (what, rc))

    def lines(self, name):
        with open(os.path.join(self.work, name + ".jsonl")) as f:
            return [json.loads(l) for l in f if l.strip()]

    def summary(self, name):
        for l in open(os.path.join(self.work, name + ".err")):
            if l.startswith("{"):
                return json.loads(l)
        fail("no summary from " + name + ": " + open(os.path.join(self.work, name + ".err")).read())


def read_log(path):
    with open(path) as f:
        r = csv.reader(f)
        head = [h.split(" [")[0] for h in next(r)]
        return [dict(zip(head, map(float, row))) for row in r]


def finish(p, what, timeout=120):
    try:
        out, _ = p.communicate(timeout=timeout * TIME_SCALE)
    except subprocess.TimeoutExpired:
        p.kill()
        fail(what + " did not end")
    return p.returncode, out


def check_run(rc, out, msg, want_completed=True):
    """A simulator's exit: rc 0 (and 'status: completed'), else its output is shown."""
    ok = rc == 0 and (not want_completed or "status: completed" in out)
    if not ok:
        print(out, flush=True)
    check(ok, "%s (rc %d)" % (msg, rc))


def test_stream(env):
    scen = env.scenario("stream")
    sub = env.echo("joint_states", "joints", "--idle-exit", env.arg(3), "--timeout", env.arg(60), "--summary")
    time.sleep(env.wall(1.0))  # the subscriber is up before the simulator writes its first sample
    sim = env.sim(scen, 10, "out")
    time.sleep(env.wall(3.0))
    late = env.echo("description", "description", "--count", "1", "--timeout", env.arg(20))
    rc, out = finish(sim, "the simulator")
    check_run(rc, out, "simulator completed")
    env.done(sub, "the subscriber")
    env.done(late, "the late joiner")
    samples = env.lines("joints")
    stamps = {round(s["stamp"] * 100) for s in samples}
    expected = set(range(0, 1000))  # 10 s at 100 Hz, stamps 0.00 .. 9.99
    got = len(stamps & expected)
    print("received %d of %d samples (%.2f %%); summary %s" % (got, len(expected), 100.0 * got / len(expected),
                                                               env.summary("joints")))
    check(got >= 0.99 * len(expected), ">= 99 % of the samples at 100 Hz over 10 s")
    log = {round(r["t"] * 100): r for r in read_log(os.path.join(env.work, "out", "log.csv"))}
    compared = 0
    for s in samples:
        k = round(s["stamp"] * 100)
        if k not in log:
            continue
        if s["name"] != ["slew", "boom", "arm", "tool"] or s["header" if False else "frame_id"] != "base_link":
            fail("joint names / frame: %s" % s)
        for j, name in enumerate(s["name"]):
            want = log[k]["joint_%s_rad" % name]
            if abs(s["position"][j] - want) > 1e-12 * max(1.0, abs(want)):
                fail("t %.2f joint %s: DDS %r, log %r" % (k / 100, name, s["position"][j], want))
        compared += 1
    check(compared >= 0.99 * len(expected), "contents equal the simulator's log (%d samples compared)" % compared)
    moved = max(abs(s["position"][0] - samples[0]["position"][0]) for s in samples)
    check(moved > 0.1, "the samples follow the moving arm (slew moved %.3f rad)" % moved)
    d = env.lines("description")
    check(len(d) == 1 and [j["name"] for j in d[0]["joints"]] == ["slew", "boom", "arm", "tool"],
          "a late joiner got the transient-local description")
    pub = json.load(open(os.path.join(env.work, "out", "summary.json")))["dds"]
    print("publisher: %s" % pub)
    check(pub["rows"] == 1000 and pub["dropped_rows"] == 0 and pub["write_errors"] == 0,
          "the publisher took all 1000 rows, dropped none, and every write succeeded")
    check(pub["samples_written"] >= 4 * pub["rows"], "several topics written per row")
    h = pub["handover_us"]
    check(0 < h["p50"] <= h["p99"] <= h["max"] + 10, "the hand-over latency is measured (%s)" % h)


def test_commands(env):
    extra = ("automation: {mode: external, domain: %d, loopback: true, deadline_s: 0.2, fallback: stop}\n"
             % env.a.domain)
    scen = env.scenario("commands", signals="automation.*, operator.axis3", extra=extra,
                        log_signals="automation.*, operator.axis3")
    # the operator source from another PC: axis 3 from DDS
    text = open(scen).read().replace(
        "operator:\n  channels:\n",
        "operator:\n  sources:\n    remote: {kind: dds, domain: %d, loopback: true, deadline_s: 0.2}\n"
        "  channels:\n    axis3: {source: remote}\n" % env.a.domain)
    open(scen, "w").write(text)
    desc = env.echo("description", "description", "--count", "1", "--timeout", env.arg(30))
    sig = env.echo("signals", "signals", "--idle-exit", env.arg(3), "--timeout", env.arg(60))
    status = env.echo("status", "status", "--idle-exit", env.arg(3), "--timeout", env.arg(60))
    time.sleep(env.wall(1.0))
    sim = env.sim(scen, 8, "out")
    rate = ["--rate", "%g" % (50 / env.k), "--duration", env.arg(2)]  # 100 samples, 50 Hz simulated
    send_a = start([env.a.tool, "send", "automation"] + env.dom +
                   ["--steering", "0.5", "--speed", "2", "--invalid", "5"] + rate)
    send_o = start([env.a.tool, "send", "operator"] + env.dom + ["--axes", "0", "0", "0", "0.6"] + rate)
    check(finish(send_a, "automation sender")[0] == 0, "automation commands sent")
    check(finish(send_o, "operator sender")[0] == 0, "operator commands sent")
    rc, out = finish(sim, "the simulator")
    check_run(rc, out, "simulator completed")
    for p, what in ((desc, "the description subscriber"), (sig, "the signals subscriber"),
                    (status, "the status subscriber")):
        env.done(p, what)
    names = env.lines("description")[0]["signal_names"]
    idx = {n: i for i, n in enumerate(names)}
    for n in ("automation.speed_mps", "automation.steering_wheel_angle_rad", "automation.command_fresh",
              "operator.axis3"):
        check(n in idx, "signal %s is published" % n)
    rows = [s["values"] for s in env.lines("signals")]
    fresh = [r for r in rows if r[idx["automation.command_fresh"]] == 1.0]
    check(any(r[idx["automation.speed_mps"]] == 2.0 and r[idx["automation.steering_wheel_angle_rad"]] == 0.5
              for r in fresh), "round trip: the command came back on rt/vmsim/signals")
    check(any(r[idx["operator.axis3"]] == 0.6 for r in rows), "round trip: the operator axis came back")
    last_fresh = max(i for i, r in enumerate(rows) if r[idx["automation.command_fresh"]] == 1.0)
    after = rows[last_fresh + 1:]
    check(len(after) > 0 and all(r[idx["automation.command_fresh"]] == 0.0 and r[idx["automation.speed_mps"]] == 0.0
                                 and r[idx["automation.steering_wheel_angle_rad"]] == 0.5 for r in after),
          "stale: fallback 'stop' (speed 0, steering held) until the end")
    check(after and after[-1][idx["operator.axis3"]] == 0.0, "stale: the operator source went neutral")
    log = read_log(os.path.join(env.work, "out", "log.csv"))
    i_last = max(i for i, r in enumerate(log) if r["automation.command_fresh"] == 1.0)
    age_fresh, age_stale = log[i_last]["automation.command_age_s"], log[i_last + 1]["automation.command_age_s"]
    # fresh while at most 0.2 s old, the fallback from the first period in which it is older
    check(age_fresh <= 0.2 < age_stale <= 0.2 + 0.0101,
          "the fallback took over at the deadline (command age %.3f s fresh, %.3f s stale; simulated)"
          % (age_fresh, age_stale))
    st = env.lines("status")[-1]
    check(st["commands_rejected"] >= 5, "invalid samples rejected and counted (%d)" % st["commands_rejected"])
    check(st["commands_received"] >= 50, "commands received (%d)" % st["commands_received"])
    check(st["commands_stale"] >= 2 and st["faults"] >= 1, "staleness counted (%d) and shown as a fault (%d)"
          % (st["commands_stale"], st["faults"]))


def test_crash(env):
    scen = env.scenario("crash")
    # (a) the simulator survives a subscriber's crash and restart
    sim = env.sim(scen, 8, "out_a")
    s1 = env.echo("joint_states", "first", "--timeout", env.arg(60))
    time.sleep(env.wall(3.0))
    check(s1.poll() is None, "first subscriber running")
    s1.send_signal(signal.SIGKILL)
    s1.wait()
    s2 = env.echo("joint_states", "second", "--idle-exit", env.arg(3), "--timeout", env.arg(60), "--summary")
    rc, out = finish(sim, "the simulator")
    check_run(rc, out, "simulator completed after its subscriber crashed")
    env.done(s2, "the restarted subscriber")
    check(len(env.lines("first")) > 0, "the first subscriber had received samples before its crash")
    summ = env.summary("second")
    # joint_states keeps the last 10 samples (ROS's default QoS): a reader slowed down by
    # instrumentation (time scale > 1) on a loaded machine falls behind by more at times, and loses
    # the oldest
    allowed = 0.01 if TIME_SCALE <= 1 else 0.05
    check(summ["samples"] > 100 and summ["missing"] <= allowed * summ["expected"],
          "the restarted subscriber receives at most %.0f %% missing (%s)" % (100 * allowed, summ))
    # (b) a subscriber survives the simulator's crash and receives the next run
    sub = env.echo("joint_states", "survivor", "--timeout", env.arg(60))
    time.sleep(env.wall(1.0))
    sim1 = env.sim(scen, 30, "out_b1")
    time.sleep(env.wall(3.0))
    check(sim1.poll() is None, "the first simulator runs until it is killed")
    sim1.send_signal(signal.SIGKILL)
    sim1.wait()
    sim2 = env.sim(scen, 3, "out_b2")
    rc, out = finish(sim2, "the second simulator")
    check_run(rc, out, "second simulator run completed", want_completed=False)
    time.sleep(env.wall(1.0))
    check(sub.poll() is None, "the subscriber is still running after the simulator's crash")
    sub.send_signal(signal.SIGINT)
    sub.wait(timeout=env.wall(30))
    if sub.returncode != 0:
        print(open(sub.err_path).read(), flush=True)
    check(sub.returncode == 0, "the subscriber ends normally on SIGINT")
    stamps = [s["stamp"] for s in env.lines("survivor")]
    restart = [i for i in range(1, len(stamps)) if stamps[i] < stamps[i - 1]]
    check(len(restart) == 1, "one restart seen in the stamps")
    # the same history of 10 as above: an instrumented reader may lose the oldest at times
    got = len(stamps) - restart[0]
    check(got >= (1.0 - allowed) * 300, "the second run received %d of 300 samples (at most %.0f %% missing)"
          % (got, 100 * allowed))


def test_bench(env):
    rate = max(1, round(100 / env.k))  # [Hz] in this build's time scale
    n = 3 * rate + rate // 2  # three whole seconds of round trips, and half of one that is left out
    pong_err = open(os.path.join(env.work, "bench_pong.err"), "w")
    pong = start([env.a.tool, "bench", "pong"] + env.dom, stdout=subprocess.DEVNULL, stderr=pong_err)
    err_path = os.path.join(env.work, "bench_ping.err")
    with open(err_path, "w") as err:
        ping = start([env.a.tool, "bench", "ping"] + env.dom + ["--samples", str(n), "--rate", str(rate)],
                     stdout=subprocess.PIPE, stderr=err, text=True)
        rc, out = finish(ping, "vmsim-dds bench ping")
    if rc != 0:
        print(open(err_path).read(), flush=True)
    check(rc == 0, "bench ping exited normally (rc %d)" % rc)
    rc_pong, _ = finish(pong, "vmsim-dds bench pong")  # it ends 3 s after the last ping
    pong_err.close()
    if rc_pong != 0:
        print(open(pong_err.name).read(), flush=True)
    check(rc_pong == 0, "bench pong exited normally (rc %d)" % rc_pong)
    r = json.loads(out)
    print("bench: %s" % out.strip())
    check(r["samples"] == n and r["lost"] == 0, "every one of %d pings answered (%d, %d lost)" % (n, r["samples"], r["lost"]))
    check(r["seconds"] == 3 and len(r["rtt_p50_per_s_us"]) == 3 and len(r["rtt_p99_per_s_us"]) == 3,
          "a p50 and a p99 for each of the 3 whole seconds (%d, %d, seconds %d)"
          % (len(r["rtt_p50_per_s_us"]), len(r["rtt_p99_per_s_us"]), r["seconds"]))
    check(all(0 < a <= b for a, b in zip(r["rtt_p50_per_s_us"], r["rtt_p99_per_s_us"])),
          "each second's p50 is positive and at most its p99")
    check(0 < r["rtt_p50_us"] <= r["rtt_p99_us"] <= r["rtt_max_us"], "the whole run's p50 <= p99 <= max")
    check(sorted(r["rtt_p50_per_s_us"])[1] == r["rtt_p50_1s_us"], "the median second's p50 is reported")
    check(abs(2 * r["one_way_p50_us"] - r["rtt_p50_us"]) <= 0.16, "one way is half the round trip")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("test", choices=["stream", "commands", "crash", "bench"])
    ap.add_argument("--vmsim", required=True)
    ap.add_argument("--tool", required=True)
    ap.add_argument("--domain", type=int, required=True, help="the first of this test's domains")
    ap.add_argument("--domain-step", type=int, default=1)
    ap.add_argument("--domain-count", type=int, default=1)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--time-scale", type=float, default=1.0, help="wall-clock stretch of the whole test (>= 1)")
    a = ap.parse_args()
    if a.time_scale < 1:
        ap.error("--time-scale must be at least 1")
    global TIME_SCALE
    TIME_SCALE = a.time_scale
    a.domain = run_domain(a.domain, a.domain_step, a.domain_count)
    print("DDS domain %d" % a.domain, flush=True)
    env = Env(a)
    {"stream": test_stream, "commands": test_commands, "crash": test_crash, "bench": test_bench}[a.test](env)
    print("PASS " + a.test)


if __name__ == "__main__":
    main()
