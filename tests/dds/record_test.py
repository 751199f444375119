#!/usr/bin/env python3
"""MCAP recordings (log kind `mcap`, `vmsim run --record`) read by an independent reader, and
played back (`vmsim play`) to a separate DDS subscriber process.

    record_test.py read  --vmsim V --checker mcap_check.mjs --source DIR --work DIR
    record_test.py crash --vmsim V --checker mcap_check.mjs --source DIR --work DIR
    record_test.py play  --vmsim V --checker mcap_check.mjs --source DIR --work DIR --domain N

read:  a SIL run of the validation scenario recorded; Foxglove's reader (@mcap/core under Node)
       checks magic, CRCs, indexes and statistics; schemas, channels and per-topic counts match the
       run's summary; /joint_states messages decoded here from their CDR bytes equal the joint
       positions, rates and torques of a CSV log of the same run, to the bit.
crash: a real-time run SIGKILLed while it records: its `.part` reads up to its last complete
       chunk, and so does a copy cut at a random byte inside a later chunk.
play:  the recording re-published; `vmsim echo` in another process receives /joint_states with
       the recorded stamps and values.
"""

import argparse
import base64
import csv
import json
import os
import random
import shutil
import signal
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, fail  # noqa: E402

JOINTS = ["slew", "boom", "arm", "tool"]
CSV_LOG = ("outputs.logs[+]={file: joints.csv, decimation: 20, signals: [joint_slew_rad, joint_boom_rad, "
           "joint_arm_rad, joint_tool_rad, joint_*_rate_radps, '*_joint_torque_Nm']}")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=kw.pop("timeout", 300), **kw)
    if r.returncode != 0:
        fail(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}")
    return r


def checker(a, path, *more):
    r = subprocess.run(["node", a.checker, path, *more], capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        fail(f"the independent reader rejects {path} (exit {r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return json.loads(r.stdout)


def chunks(path):
    """(start, end, messages) of each complete chunk of an MCAP file, from the record framing (opcode,
    length) and the message index records after each chunk: where a cut may fall, and what survives."""
    data = open(path, "rb").read()
    out, at = [], 8
    while at + 9 <= len(data):
        op, n = data[at], struct.unpack_from("<Q", data, at + 1)[0]
        end = at + 9 + n
        if end > len(data):
            break
        if op == 0x06:
            out.append([at, end, 0])
        elif op == 0x07 and out:  # message index: channel u16, then u32 bytes of 16-byte entries
            out[-1][2] += struct.unpack_from("<I", data, at + 9 + 2)[0] // 16
        at = end
    return out


class Cdr:
    """Plain CDR, little endian, alignment from the body start (after the 4-byte header)."""

    def __init__(self, raw):
        if raw[:2] != b"\x00\x01":
            fail(f"not CDR_LE: header {raw[:4].hex()}")
        self.b, self.at = raw[4:], 0

    def _align(self, n):
        self.at += (-self.at) % n

    def u32(self):
        self._align(4)
        v = struct.unpack_from("<I", self.b, self.at)[0]
        self.at += 4
        return v

    def i32(self):
        self._align(4)
        v = struct.unpack_from("<i", self.b, self.at)[0]
        self.at += 4
        return v

    def f64(self):
        self._align(8)
        v = struct.unpack_from("<d", self.b, self.at)[0]
        self.at += 8
        return v

    def string(self):
        n = self.u32()
        s = self.b[self.at:self.at + n - 1].decode()
        self.at += n
        return s


def joint_state(raw):
    c = Cdr(raw)
    sec, nsec = c.i32(), c.u32()
    frame = c.string()
    names = [c.string() for _ in range(c.u32())]
    pos = [c.f64() for _ in range(c.u32())]
    vel = [c.f64() for _ in range(c.u32())]
    eff = [c.f64() for _ in range(c.u32())]
    return {"t": sec + 1e-9 * nsec, "frame": frame, "name": names, "position": pos, "velocity": vel, "effort": eff}


def csv_rows(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = [h.split(" [")[0] for h in next(r)]
        return [dict(zip(head, map(float, row))) for row in r]


def record(a, work, *more, mode="sil"):
    shutil.rmtree(work, ignore_errors=True)
    scenario = os.path.join(a.source, "scenarios", "validation.yaml")
    cmd = [a.vmsim, "run", scenario, "--out", work, "--record", "run.mcap", "--set", CSV_LOG, "-q", *more]
    return cmd


def test_read(a):
    work = os.path.join(a.work, "read")
    run(record(a, work, "--duration", "3"))
    summary = json.load(open(os.path.join(work, "summary.json")))
    entry = [lg for lg in summary["logs"] if lg.get("format") == "mcap"]
    check(len(entry) == 1 and entry[0]["complete"] and entry[0]["file"].endswith("run.mcap"),
          "the summary lists the recording, complete, under its final name")
    entry = entry[0]
    path = os.path.join(work, "run.mcap")
    check(not os.path.exists(path + ".part"), "no .part left beside the finished recording")
    got = checker(a, path, "--dump", "/joint_states", "400")
    check(got["header"]["profile"] == "ros2" and got["header"]["library"].startswith("vmsim"),
          f"header: profile ros2, library {got['header']['library']}")
    schemas = {s["id"]: s for s in got["schemas"]}
    channels = {c["topic"]: c for c in got["channels"]}
    check(set(channels) == set(entry["messages"]),
          f"the channels are the summary's topics: {sorted(channels)}")
    want_types = {"/joint_states": "sensor_msgs/msg/JointState", "/odom": "nav_msgs/msg/Odometry",
                  "/tf": "tf2_msgs/msg/TFMessage", "/clock": "rosgraph_msgs/msg/Clock",
                  "/vmsim/signals": "vmsim/msg/Signals", "/vmsim/description": "vmsim/msg/MachineDescription"}
    for topic, typ in want_types.items():
        c = channels.get(topic)
        check(c is not None and c["message_encoding"] == "cdr" and schemas[c["schema_id"]]["name"] == typ
              and schemas[c["schema_id"]]["encoding"] == "ros2msg",
              f"{topic}: cdr messages of schema {typ} (ros2msg)")
    counts = {p["topic"]: p["count"] for p in got["per_channel"]}
    check(counts == entry["messages"], f"messages per topic as the summary counts them ({counts['/joint_states']} "
          "joint states, 1 description)")
    check(counts["/joint_states"] == entry["rows"] == 300, "300 rows: 3 s at the log rate of 100 Hz")
    names = channels["/vmsim/signals"]["metadata"]["signal_names"].split(",")
    units = channels["/vmsim/signals"]["metadata"]["signal_units"].split(",")
    check(len(names) == len(units) > 100 and "joint_boom_rad" in names,
          f"/vmsim/signals names its {len(names)} values and their units in the channel's metadata")

    rows = csv_rows(os.path.join(work, "joints.csv"))
    states = [joint_state(base64.b64decode(m["data_base64"])) for m in got["dump"]["messages"]]
    check(len(states) == len(rows) == 300, "a decoded joint state for every row of the CSV log")
    for s, r in zip(states, rows):
        if abs(s["t"] - r["t"]) > 1e-9 or s["name"] != JOINTS or s["frame"] != "base_link":
            fail(f"joint state at t = {s['t']} (names {s['name']}) against the CSV row at t = {r['t']}")
        for i, j in enumerate(JOINTS):
            want = (r[f"joint_{j}_rad"], r[f"joint_{j}_rate_radps"], r[f"{j}_joint_torque_Nm"])
            have = (s["position"][i], s["velocity"][i], s["effort"][i])
            if have != want:
                fail(f"t = {r['t']}: {j}: recorded {have}, logged {want}")
    check(True, "every /joint_states message decodes to the logged positions, rates and torques, bit for bit")

    # the Python reader of plot_log.py and vmsim.read_log: /vmsim/signals as columns
    sys.path.insert(0, os.path.join(a.source, "runtime", "tools"))
    import log_formats

    cols, units_of, _ = log_formats.read_mcap(path)
    check(len(cols["t"]) == len(rows) and all(abs(t - r["t"]) < 1e-9 for t, r in zip(cols["t"], rows))
          and units_of["joint_boom_rad"] == "rad",
          "log_formats.read_mcap: the recording's times (to the ns of its log time), units from the metadata")
    for name in ("joint_boom_rad", "joint_tool_rate_radps", "arm_joint_torque_Nm"):
        if cols[name] != [r[name] for r in rows]:
            fail(f"log_formats.read_mcap: {name} differs from the CSV log")
    check(True, "and its signals equal the CSV log's, bit for bit")
    r = run([sys.executable, os.path.join(a.source, "runtime", "tools", "plot_log.py"), path, "--list", "joint_*_rad"])
    check("joint_boom_rad [rad]" in r.stdout.splitlines(),
          "plot_log.py --list reads the recording")


def test_crash(a):
    work = os.path.join(a.work, "crash")
    cmd = record(a, work, "--mode", "realtime", "--speed", "2", "--duration", "120")
    part = os.path.join(work, "run.mcap.part")
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and p.poll() is None:
        if os.path.exists(part) and len(chunks(part)) >= 3:
            break
        time.sleep(0.1)
    if p.poll() is not None:
        fail(f"the run ended before it was killed: {p.stderr.read()[-2000:]}")
    p.send_signal(signal.SIGKILL)
    p.wait()
    check(os.path.exists(part) and not os.path.exists(os.path.join(work, "run.mcap")),
          "SIGKILL leaves the recording as .part, never under its final name")
    have = chunks(part)
    got = checker(a, part, "--truncated")
    n = sum(c[2] for c in have)
    check(got["messages"] == n and n > 0, f"the killed run's .part reads to its last complete chunk: "
          f"{got['messages']} messages in {len(have)} chunks")
    rng = random.Random(a.seed)
    cut_path = os.path.join(work, "cut.mcap")
    for k in range(3):
        # a cut at a random byte inside a random chunk after the first: what precedes that chunk reads
        i = rng.randrange(1, len(have))
        start, end, _ = have[i]
        at = rng.randrange(start + 1, end)
        with open(part, "rb") as src, open(cut_path, "wb") as dst:
            dst.write(src.read(at))
        want = sum(c[2] for c in have[:i])
        got = checker(a, cut_path, "--truncated")
        check(got["messages"] == want, f"cut at byte {at} (inside chunk {i + 1} of {len(have)}): "
              f"{got['messages']} messages of the {i} chunks before it read")


def test_play(a):
    work = os.path.join(a.work, "play")
    run(record(a, work, "--duration", "2"))
    rows = csv_rows(os.path.join(work, "joints.csv"))
    # the subscriber writes to a file: a pipe read only at the end would fill and hold it up
    echo_out = open(os.path.join(work, "echo.jsonl"), "w")
    echo = subprocess.Popen([a.vmsim, "echo", "joint_states", "--domain", str(a.domain), "--loopback",
                             "--count", str(len(rows)), "--timeout", "60"],
                            stdout=echo_out, stderr=subprocess.PIPE, text=True)
    r = run([a.vmsim, "play", os.path.join(work, "run.mcap"), "--domain", str(a.domain), "--loopback",
             "--speed", "4", "--wait-for-reader", "30"], timeout=120)
    played = json.loads(r.stdout)
    check(played["complete"] and played["topics"]["/joint_states"]["played"] == len(rows) == 200
          and played["topics"]["/clock"]["played"] == 200,
          "play re-publishes the 200 joint states and clocks of the 2 s recording")
    try:
        echo.wait(timeout=60)
    except subprocess.TimeoutExpired:
        echo.kill()
    echo_out.close()
    lines = [json.loads(x) for x in open(echo_out.name) if x.strip()]
    check(len(lines) == len(rows), f"the subscriber process received all {len(rows)} joint states")
    for m, row in zip(lines, rows):
        if abs(m["stamp"] - row["t"]) > 1e-9 or m["position"] != [row[f"joint_{j}_rad"] for j in JOINTS]:
            fail(f"played joint state at {m['stamp']}: {m['position']}, logged at {row['t']}: "
                 f"{[row[f'joint_{j}_rad'] for j in JOINTS]}")
    check(True, "with the recorded stamps (simulated time) and the logged joint positions")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", choices=["read", "crash", "play"])
    ap.add_argument("--vmsim", required=True)
    ap.add_argument("--checker", required=True, help="tests/log/mcap_check.mjs")
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--domain", type=int, default=0)
    ap.add_argument("--seed", type=int, default=int(time.time()))
    a = ap.parse_args()
    print(f"seed {a.seed}", flush=True)
    os.makedirs(a.work, exist_ok=True)
    {"read": test_read, "crash": test_crash, "play": test_play}[a.case](a)


if __name__ == "__main__":
    main()
