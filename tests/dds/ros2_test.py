#!/usr/bin/env python3
"""What a ROS 2 user meets, with real vmsim-dds processes and Cyclone DDS:

1. `echo` without --domain says on stderr what it waits for (topic, ROS type, domain and where the
   domain came from, transport, how to change it); ROS_DOMAIN_ID sets the domain, --domain wins
   over it, a bad ROS_DOMAIN_ID is an error naming it.
2. The shipped docs/ros2/vmsim/config/cyclonedds-loopback.xml, given to a participant that is
   otherwise configured with Cyclone's defaults (echo --config FILE, the domain from ROS_DOMAIN_ID:
   as a ROS 2 node with CYCLONEDDS_URI), meets a sender started with --loopback (what a scenario's
   `loopback: true` configures) and receives its samples; without the file it does not.
"""

import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, fail  # noqa: E402


def run(cmd, env_extra, timeout=30):
    env = dict(os.environ)
    env.pop("ROS_DOMAIN_ID", None)
    env.update(env_extra)
    try:
        return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        fail(" ".join(cmd) + " did not end")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--domain", type=int, required=True, help="this test uses DOMAIN and DOMAIN+1")
    a = ap.parse_args()
    d, d2 = a.domain, a.domain + 1

    # 1. the waiting line and the domain's precedence (nothing publishes: each gives up at once)
    r = run([a.tool, "echo", "joint_states", "--timeout", "0.2"], {})
    check(r.returncode == 1, "echo with nothing to receive ends with 1 after --timeout (rc %d)" % r.returncode)
    want = "waiting for rt/joint_states (sensor_msgs/msg/JointState) on DDS domain 0 (the default, ROS_DOMAIN_ID unset)"
    check(want in r.stderr and "--domain N or ROS_DOMAIN_ID" in r.stderr and "--loopback" in r.stderr,
          "without --domain and ROS_DOMAIN_ID it says what it waits for: " + r.stderr.splitlines()[0])
    r = run([a.tool, "echo", "odom", "--timeout", "0.2", "--loopback"], {"ROS_DOMAIN_ID": str(d2)})
    check("on DDS domain %d (ROS_DOMAIN_ID=%d), unicast on 127.0.0.1 only" % (d2, d2) in r.stderr,
          "ROS_DOMAIN_ID sets the domain: " + r.stderr.splitlines()[0])
    r = run([a.tool, "echo", "odom", "--timeout", "0.2", "--domain", str(d), "--loopback"], {"ROS_DOMAIN_ID": str(d2)})
    check("on DDS domain %d (--domain)" % d in r.stderr, "--domain wins over ROS_DOMAIN_ID")
    r = run([a.tool, "echo", "odom", "--timeout", "0.2"], {"ROS_DOMAIN_ID": "seven"})
    check(r.returncode == 2 and "ROS_DOMAIN_ID='seven'" in r.stderr,
          "a bad ROS_DOMAIN_ID is an error naming it (rc %d): %s" % (r.returncode, r.stderr.strip()))
    r = run([a.tool, "send", "automation", "--duration", "0.1"], {"ROS_DOMAIN_ID": "999"})
    check(r.returncode == 2 and "ROS_DOMAIN_ID='999'" in r.stderr, "send too: " + r.stderr.strip())

    # 2. the shipped loopback configuration in a default-configured participant meets --loopback
    config = os.path.join(a.source, "docs", "ros2", "vmsim", "config", "cyclonedds-loopback.xml")
    env = dict(os.environ)
    env.pop("ROS_DOMAIN_ID", None)
    sender = subprocess.Popen([a.tool, "send", "automation", "--loopback", "--domain", str(d), "--duration", "6",
                               "--rate", "20", "--speed", "1.5"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        # the control: with Cyclone's defaults alone the same participant does not meet it (else the
        # check below would prove nothing about the file)
        c = run([a.tool, "echo", "automation_cmd", "--count", "1", "--timeout", "1"], {"ROS_DOMAIN_ID": str(d)})
        r = run([a.tool, "echo", "automation_cmd", "--config", config, "--count", "3", "--timeout", "10"],
                {"ROS_DOMAIN_ID": str(d)}, timeout=30)
    finally:
        sender.kill()
        sender.communicate()
    check(c.returncode == 1, "control: Cyclone's defaults alone do not meet a --loopback sender (rc %d)" % c.returncode)
    print(r.stderr, end="", flush=True)
    lines = [l for l in r.stdout.splitlines() if l.strip()]
    check(r.returncode == 0 and len(lines) == 3 and all('"speed_mps":1.5' in l for l in lines),
          "a participant with only %s (domain from ROS_DOMAIN_ID) received %d samples from a --loopback sender"
          % (os.path.relpath(config, a.source), len(lines)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
