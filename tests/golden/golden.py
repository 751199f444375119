#!/usr/bin/env python3
"""Golden baselines of the shipped scenarios' logs.

Each scenario in scenarios/ is run in SIL (`vmsim run S --mode sil`); every log it writes must be
byte-identical to the committed baseline. A baseline is tests/golden/<scenario>.json (the SHA-256,
row and column counts of each log, and the command that made it) plus tests/golden/<scenario>.<log>
with every Nth row of that log, verbatim, so that a change can be shown as numbers.

  golden.py check  --vmsim build/release/runtime/vmsim scenarios/plant_demo.yaml
  golden.py update --vmsim build/release/runtime/vmsim            (every shipped scenario)
  golden.py resume --vmsim build/release/runtime/vmsim scenarios/plant_demo.yaml

`resume` checks checkpoints: a run that writes a checkpoint halfway writes the same logs as one
that does not, and a run resumed from it writes, from the checkpoint's time on, rows byte-identical
to the uninterrupted run's. A scenario whose operator sources cannot be rewound (a DDS peer, a
device) must be refused with a message naming the source.

A variant of a shipped scenario (VARIANTS: the same scenario with a task that only watches, such
as a `dds` task for the viewer) has no baseline of its own: it must equal its original apart from
that task, and write the same logs.

A change of behaviour on purpose is committed together with its updated baselines; the commit
message says why they changed.
"""

import argparse
import csv
import hashlib
import io
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml  # python3-yaml (ci/packages/core.txt)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENARIOS = os.path.join(ROOT, "scenarios")
ROWS_KEPT = 100  # rows of each log kept verbatim in the baseline
FORMAT = 1


def shipped_scenarios():
    return sorted(os.path.join(SCENARIOS, f) for f in os.listdir(SCENARIOS) if f.endswith(".yaml"))


def scenario_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def run_scenario(vmsim, scenario, out_dir, extra, expect_rc=0):
    cmd = [vmsim, "run", scenario, "--mode", "sil", "--out", out_dir, "-q"] + extra
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if expect_rc != 0:
        return p
    if p.returncode != 0:
        sys.stderr.write(p.stdout + p.stderr)
        raise SystemExit("golden: %s exited with %d" % (" ".join(cmd), p.returncode))
    logs = sorted(f for f in os.listdir(out_dir) if f != "summary.json" and not f.endswith(".part"))
    if not logs:
        raise SystemExit("golden: %s wrote no log into %s" % (scenario, out_dir))
    return logs


def describe(path):
    with open(path, "rb") as f:
        data = f.read()
    text = data.decode("utf-8")
    lines = text.splitlines(keepends=True)
    return {
        "sha256": hashlib.sha256(data).hexdigest(),
        "bytes": len(data),
        "rows": max(len(lines) - 1, 0),
        "columns": len(lines[0].split(",")) if lines else 0,
    }, lines


def kept_rows(lines):
    """The header and every Nth data row (and the last), verbatim."""
    rows = lines[1:]
    step = max(1, math.ceil(len(rows) / ROWS_KEPT))
    keep = [lines[0]] + rows[::step]
    if rows and (len(rows) - 1) % step != 0:
        keep.append(rows[-1])
    return "".join(keep)


def parse_csv(text):
    r = list(csv.reader(io.StringIO(text)))
    return r[0], r[1:]


def explain(baseline_csv, new_lines):
    """Where the new log differs from the kept rows: per column the largest difference."""
    if not os.path.exists(baseline_csv):
        return "  (no kept rows to compare with)"
    with open(baseline_csv, encoding="utf-8") as f:
        old_header, old_rows = parse_csv(f.read())
    new_header, new_rows = parse_csv("".join(new_lines))
    out = []
    if old_header != new_header:
        gone = [c for c in old_header if c not in new_header]
        added = [c for c in new_header if c not in old_header]
        out.append("  header changed: removed %s, added %s" % (gone or "nothing", added or "nothing"))
    by_t = {row[0]: row for row in new_rows if row}
    worst = {}
    first = None
    missing = 0
    for row in old_rows:
        new = by_t.get(row[0])
        if new is None:
            missing += 1
            continue
        for name, a, b in zip(old_header, row, [new[new_header.index(c)] if c in new_header else None
                                                 for c in old_header]):
            if b is None or a == b:
                continue
            if first is None:
                first = (row[0], name, a, b)
            try:
                d = abs(float(a) - float(b))
                scale = max(abs(float(a)), 1e-300)
            except ValueError:
                d, scale = float("inf"), 1.0
            if d > worst.get(name, (0, 0))[0]:
                worst[name] = (d, d / scale)
    if missing:
        out.append("  %d kept rows have no row of the same time in the new log" % missing)
    if first:
        out.append("  first difference in the kept rows: t = %s s, %s: %s -> %s" % first)
        ranked = sorted(worst.items(), key=lambda kv: -kv[1][1])[:8]
        out.append("  largest differences (absolute, relative):")
        for name, (d, rel) in ranked:
            out.append("    %-40s %.3g  %.3g" % (name, d, rel))
    elif not missing and old_header == new_header:
        out.append("  the kept rows are equal: the difference lies in rows between them (or their count)")
    return "\n".join(out)


# Scenarios that are another shipped scenario with tasks that only watch (a `dds` task for the
# viewer) added: the file must equal its original apart from those tasks, the name, the description
# and the output folder, and its logs must equal the original's byte for byte. Both run for a few
# simulated seconds only (the original's own baseline covers the whole run).
VARIANTS = {"validation_live": ("validation", 10.0)}
VARIANT_KEYS = ("scenario", "description")
VARIANT_TASKS = ("dds",)


def load_yaml(path):
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def variant_differences(scenario, original):
    """What differs between a variant and its original besides what may; a list of failures."""
    a, b = load_yaml(scenario), load_yaml(original)
    for doc in (a, b):
        for key in VARIANT_KEYS:
            doc.pop(key, None)
        doc.get("outputs", {}).pop("folder", None)
        doc["tasks"] = [t for t in doc.get("tasks", []) if t.get("kind") not in VARIANT_TASKS]
    bad = []
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key):
            bad.append("  %s: `%s` differs from %s's" % (os.path.basename(scenario), key, os.path.basename(original)))
    return bad


def check_variant(vmsim, scenario):
    """A variant against its original: the files, then the first seconds' logs; a list of failures."""
    original_name, duration = VARIANTS[scenario_name(scenario)]
    original = os.path.join(SCENARIOS, original_name + ".yaml")
    bad = variant_differences(scenario, original)
    with tempfile.TemporaryDirectory(prefix="vmsim-variant-") as tmp:
        mine, theirs = os.path.join(tmp, "variant"), os.path.join(tmp, "original")
        extra = ["--duration", repr(duration)]
        logs = run_scenario(vmsim, scenario, mine, extra)
        their_logs = run_scenario(vmsim, original, theirs, extra)
        if logs != their_logs:
            bad.append("  logs written: %s; %s writes %s" % (", ".join(logs), original_name, ", ".join(their_logs)))
        for log in set(logs) & set(their_logs):
            if read_lines(os.path.join(mine, log)) != read_lines(os.path.join(theirs, log)):
                bad.append("  %s: the first %g s differ from %s's" % (log, duration, original_name))
    return bad, "the same as %s apart from its watching tasks; the first %g s of %s identical" % (
        original_name, duration, ", ".join(logs))


# Scenarios whose operator sources cannot be rewound, and what the refusal must name: a DDS peer,
# a rig's devices. (Their logs have baselines all the same: without a peer or a device the inputs
# are neutral, and the runs deterministic; the qemu test bed runs the rig scenarios with devices.)
NOT_RESTORABLE = {
    "vehicle_dds": "operator source 'station' (dds) cannot be rewound",
    "rig_truck": "operator source 'rig' (rig) cannot be rewound",
    "rig_arm": "operator source 'rig' (rig) cannot be rewound",
}


def read_lines(path):
    with open(path, encoding="utf-8") as f:
        return f.read().splitlines(keepends=True)


def resume(vmsim, scenario):
    """Checkpoint halfway, resume, compare; returns a list of failures."""
    name = scenario_name(scenario)
    # a variant is resumed over its short run (its original's resume covers the whole)
    short = ["--duration", repr(VARIANTS[name][1])] if name in VARIANTS else []
    bad = []
    with tempfile.TemporaryDirectory(prefix="vmsim-resume-") as tmp:
        whole, ck_run, resumed = (os.path.join(tmp, d) for d in ("whole", "checkpointed", "resumed"))
        ck = os.path.join(tmp, "state.vmsimckp")
        if name in NOT_RESTORABLE:
            p = run_scenario(vmsim, scenario, ck_run, ["--checkpoint-at", "1", "--checkpoint-out", ck], expect_rc=2)
            if p.returncode != 2 or NOT_RESTORABLE[name] not in p.stderr:
                bad.append("  expected a refusal (exit 2) naming \"%s\"; got exit %d: %s"
                           % (NOT_RESTORABLE[name], p.returncode, p.stderr.strip()))
            return bad, "refused as expected: " + p.stderr.strip()
        logs = run_scenario(vmsim, scenario, whole, short)
        with open(os.path.join(whole, "summary.json"), encoding="utf-8") as f:
            summary = json.load(f)
        base = summary["base_rate_hz"]
        at = round(summary["sim_time_s"] * 0.5 * base) / base  # halfway, on a base tick
        run_scenario(vmsim, scenario, ck_run, short + ["--checkpoint-at", repr(at), "--checkpoint-out", ck])
        run_scenario(vmsim, scenario, resumed, short + ["--resume", ck])
        for log in logs:
            a = read_lines(os.path.join(whole, log))
            if read_lines(os.path.join(ck_run, log)) != a:
                bad.append("  %s: the run that wrote the checkpoint wrote another log than the run without" % log)
            c = read_lines(os.path.join(resumed, log))
            tail = [row for row in a[1:] if float(row.split(",", 1)[0]) >= at - 1e-9]
            if not c or c[0] != a[0]:
                bad.append("  %s: the resumed log's header differs" % log)
            elif c[1:] != tail:
                first = next((i for i, (x, y) in enumerate(zip(c[1:], tail)) if x != y), min(len(c), len(tail)) - 1)
                bad.append("  %s: the resumed rows differ from the uninterrupted run's from t = %g s on "
                           "(%d rows against %d; first difference in row %d)" % (log, at, len(c) - 1, len(tail), first))
        size = os.path.getsize(ck)
    return bad, "checkpoint at t = %g s (%d bytes); %s from then on identical" % (at, size, ", ".join(logs))


def update_command(vmsim, scenario):
    return "tests/golden/golden.py update --vmsim %s %s" % (vmsim, os.path.relpath(scenario, ROOT))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("action", choices=["check", "update", "resume"])
    ap.add_argument("scenarios", nargs="*", help="scenario files (default: every file in scenarios/)")
    ap.add_argument("--vmsim", required=True, help="the vmsim binary to run")
    ap.add_argument("--golden", default=HERE, help="folder of the baselines (default: tests/golden)")
    ap.add_argument("--flavor", default="",
                    help="the build's flavour (compiler, build type, flags of the generated code, sanitizers); "
                         "a check against baselines of another flavour is skipped (exit 77), saying so")
    args = ap.parse_intermixed_args()
    scenarios = [os.path.abspath(s) for s in args.scenarios] or shipped_scenarios()
    failed = skipped = 0
    for scenario in scenarios:
        name = scenario_name(scenario)
        if args.action == "resume":
            bad, what = resume(args.vmsim, scenario)
            if bad:
                failed += 1
                print("golden: %s: FAIL: resuming from a checkpoint\n%s" % (name, "\n".join(bad)))
            else:
                print("golden: %s: %s" % (name, what))
            continue
        if name in VARIANTS:
            if args.action == "update":
                print("golden: %s: no baseline of its own (checked against %s)" % (name, VARIANTS[name][0]))
                continue
            bad, what = check_variant(args.vmsim, scenario)
            if bad:
                failed += 1
                print("golden: %s: FAIL: it is no longer %s with watching tasks\n%s"
                      % (name, VARIANTS[name][0], "\n".join(bad)))
            else:
                print("golden: %s: %s" % (name, what))
            continue
        manifest_path = os.path.join(args.golden, name + ".json")
        with tempfile.TemporaryDirectory(prefix="vmsim-golden-") as tmp:
            logs = run_scenario(args.vmsim, scenario, tmp, [])
            described = {log: describe(os.path.join(tmp, log)) for log in logs}
            if args.action == "update":
                manifest = {
                    "format": FORMAT,
                    "flavor": args.flavor,
                    "scenario": os.path.relpath(scenario, ROOT),
                    "command": "vmsim run %s --mode sil" % os.path.relpath(scenario, ROOT),
                    "logs": {log: d for log, (d, _) in described.items()},
                }
                with open(manifest_path, "w", encoding="utf-8") as f:
                    json.dump(manifest, f, indent=2, sort_keys=True)
                    f.write("\n")
                for log, (_, lines) in described.items():
                    with open(os.path.join(args.golden, "%s.%s" % (name, log)), "w", encoding="utf-8") as f:
                        f.write(kept_rows(lines))
                print("golden: %s: %s updated" % (name, ", ".join(logs)))
                continue
            if not os.path.exists(manifest_path):
                print("golden: %s: FAIL: no baseline %s; make it with:\n  %s"
                      % (name, os.path.relpath(manifest_path, ROOT), update_command(args.vmsim, scenario)))
                failed += 1
                continue
            with open(manifest_path, encoding="utf-8") as f:
                manifest = json.load(f)
            if args.flavor and manifest.get("flavor", "") != args.flavor:
                print("golden: %s: SKIPPED: the baselines hold what a build of flavour \"%s\" computes; this "
                      "build is \"%s\", whose floating point differs at rounding level. Run the check in "
                      "that build (the release preset)." % (name, manifest.get("flavor", "?"), args.flavor))
                skipped += 1
                continue
            want = manifest["logs"]
            bad = []
            if sorted(want) != logs:
                bad.append("  logs written: %s; baseline: %s" % (", ".join(logs), ", ".join(sorted(want))))
            for log in logs:
                if log not in want:
                    continue
                got, lines = described[log]
                if got["sha256"] != want[log]["sha256"]:
                    bad.append("  %s differs: %d rows x %d columns (baseline %d x %d)\n%s" % (
                        log, got["rows"], got["columns"], want[log]["rows"], want[log]["columns"],
                        explain(os.path.join(args.golden, "%s.%s" % (name, log)), lines)))
            if bad:
                failed += 1
                print("golden: %s: FAIL: the log differs from its baseline (%s)" %
                      (name, os.path.relpath(manifest_path, ROOT)))
                print("\n".join(bad))
                print("  If the change is on purpose, update the baseline in the same commit and say why:\n  %s"
                      % update_command(args.vmsim, scenario))
            else:
                print("golden: %s: %s identical to the baseline" % (name, ", ".join(logs)))
    if failed:
        return 1
    return 77 if skipped else 0


if __name__ == "__main__":
    sys.exit(main())
