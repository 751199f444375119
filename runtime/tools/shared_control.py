#!/usr/bin/python3
"""Shared control: runs the validation scenario for both automations, computes the metrics table
and draws the paper's figures (`vmsim validation`); the metrics of `vmsim study` runs.

Usage:
  shared_control.py run SCENARIO --vmsim BIN --out DIR [--seed N] [--publication]
      both automations (non-cooperative, cooperative) into DIR/<mode>/, then DIR/metrics.md,
      DIR/metrics.json and the figures DIR/fig_*.png and .svg; with --publication the figures
      for a paper instead: no title (each figure's caption, with the note that the scenario is
      reconstructed [R], in DIR/fig_*.caption.txt), PNG at 300 dpi and PDF
  shared_control.py figures DIR [--publication]
      the figures again from the logs of an earlier run into DIR
  shared_control.py metrics LOG.csv SCENARIO
      the metrics of one run

Metrics (shared-control.md §3, per segment of the vehicle's arc length [0,35], [35,60], [60,115] m
and in total, only once road.active = 1): end-effector RMS and maximum error (road frame), the
vehicle's RMS and maximum deviation from its own reference, human effort int u_h^2 dt (u_h the
lateral end-effector speed it commands through the joystick), automation effort int u_a^2 dt
(steering rate), realised costs J_h and J_a of the linear game's weights [R].
Uses Debian's python3-matplotlib, python3-numpy and python3-yaml (ci/setup installs them).
"""

import argparse
import copy
import csv
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import yaml

NOTE = "reconstructed scenario, assumed weights [R]"
SEGMENTS = [("0-35 m", 0.0, 35.0), ("35-60 m", 35.0, 60.0), ("60-115 m", 60.0, 115.0), ("total", 0.0, 115.0)]
MODES = ["non-cooperative", "cooperative"]


def read_log(path):
    """A vmsim CSV log as {signal name: numpy array} (units dropped from the header)."""
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = [h.split(" [")[0] for h in next(r)]
        data = np.array([[float(v) for v in row] for row in r])
    return {h: data[:, i] for i, h in enumerate(header)}


def human_section(scn):
    for src in scn.get("operator", {}).get("sources", {}).values():
        if src.get("kind") == "human":
            return src
    return None


def weights(scn):
    """(human weights, automation weights of the scenario's mode) from the game section."""
    human = human_section(scn)
    game = (human or scn["automation"])["game"]
    hw = dict(game["human"])
    hw.update(human.get("weights", {}) if human else {})
    mode = scn.get("automation", {}).get("mode", "none")
    aw = {"q_v": 25, "q_psi": 5, "q_delta": 1, "q_ee": 0, "r_aa": 10, "r_ah": 0}
    if mode == "cooperative":
        aw.update({"q_v": 5, "q_ee": 200})
        aw.update(game.get("cooperative", {}))
    else:
        aw.update(game.get("non_cooperative", {}))
        aw["q_ee"] = 0.0
    hw.setdefault("r_ha", 0.0)
    return hw, aw, human


# The signals metrics() reads (a study reads only these columns of a run's log).
METRIC_SIGNALS = ("t", "road.active", "road.s_m", "err.ee_lateral_m", "err.vehicle_lateral_m", "operator.axis0",
                  "joint_slew_rad", "automation.steer_rate_radps", "err.heading_rad", "err.steer_rad")


def metrics(log, scn):
    """The metrics table of one run: {segment: {metric: value}}."""
    hw, aw, human = weights(scn)
    reach_speed = (human or {}).get("reach_speed_mps", 0.3)
    t = log["t"]
    dt = np.diff(t, append=t[-1] + (t[1] - t[0]))
    active = log["road.active"] > 0.5
    s = log["road.s_m"]
    e_ee, e_v = log["err.ee_lateral_m"], log["err.vehicle_lateral_m"]
    u_h = log["operator.axis0"] * reach_speed * np.sin(log["joint_slew_rad"])  # lateral EE speed
    u_a = log["automation.steer_rate_radps"] if "automation.steer_rate_radps" in log else 0 * t
    e_psi, d_t = log["err.heading_rad"], log["err.steer_rad"]
    j_h = 0.5 * (hw["q_ee"] * e_ee**2 + hw["r_hh"] * u_h**2 + hw["r_ha"] * u_a**2)
    j_a = 0.5 * (aw["q_v"] * e_v**2 + aw["q_psi"] * e_psi**2 + aw["q_delta"] * d_t**2 + aw["q_ee"] * e_ee**2
                 + aw["r_aa"] * u_a**2 + aw["r_ah"] * u_h**2)
    out = {}
    for name, lo, hi in SEGMENTS:
        m = active & (s >= lo) & (s < hi)
        if not m.any():
            raise SystemExit(f"metrics: no active samples with s in [{lo}, {hi}) m: did the run end early?")
        w = dt[m]
        out[name] = {
            "ee_rms_m": float(np.sqrt(np.sum(e_ee[m] ** 2 * w) / np.sum(w))),
            "ee_max_m": float(np.max(np.abs(e_ee[m]))),
            "vehicle_dev_rms_m": float(np.sqrt(np.sum(e_v[m] ** 2 * w) / np.sum(w))),
            "vehicle_dev_max_m": float(np.max(np.abs(e_v[m]))),
            "human_effort_m2ps": float(np.sum(u_h[m] ** 2 * w)),
            "automation_effort_rad2ps": float(np.sum(u_a[m] ** 2 * w)),
            "J_h": float(np.sum(j_h[m] * w)),
            "J_a": float(np.sum(j_a[m] * w)),
        }
    return out


COLUMNS = [("ee_rms_m", "EE RMS [m]"), ("ee_max_m", "EE max [m]"), ("vehicle_dev_rms_m", "veh. dev. RMS [m]"),
           ("vehicle_dev_max_m", "veh. dev. max [m]"), ("human_effort_m2ps", "int u_h^2 dt [m^2/s]"),
           ("automation_effort_rad2ps", "int u_a^2 dt [rad^2/s]"), ("J_h", "J_h"), ("J_a", "J_a")]


def table(rows):
    """Markdown table of [(label, segment, metrics)]."""
    lines = ["| run | segment | " + " | ".join(c[1] for c in COLUMNS) + " |",
             "|---|---|" + "---|" * len(COLUMNS)]
    for label, seg, m in rows:
        lines.append(f"| {label} | {seg} | " + " | ".join(f"{m[c[0]]:.4g}" for c in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def set_key(scn, dotted, value):
    node = scn
    parts = dotted.split(".")
    for p in parts[:-1]:
        if p not in node or not isinstance(node[p], dict):
            raise SystemExit(f"--grid {dotted}: no section '{p}' in the scenario")
        node = node[p]
    node[parts[-1]] = value


def run_variant(vmsim, scn, out_dir, overrides):
    """Writes the scenario with `overrides` into out_dir/scenario.yaml and runs it there."""
    v = copy.deepcopy(scn)
    for k, val in overrides.items():
        set_key(v, k, val)
    os.makedirs(out_dir, exist_ok=True)
    v.setdefault("outputs", {})["folder"] = out_dir
    path = os.path.join(out_dir, "scenario.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(v, f, sort_keys=False)
    r = subprocess.run([vmsim, "run", path, "-q", "--out", out_dir], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"vmsim run {path} failed ({r.returncode}):\n{r.stderr}")
    return v, os.path.join(out_dir, "log.csv")


def load_scenario(path):
    with open(path) as f:  # libyaml's loader where there is one: a study reads a scenario per run
        return yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def figures(logs, out, publication=False, keep=False):
    """The paper's figures from {mode: log} into out/fig_*.png and .svg (publication: no title, the
    caption in fig_*.caption.txt, PNG at 300 dpi and PDF). Legends sit right of their panel, so
    they cover neither data nor labels. keep: returns [(name, figure)] instead of closing them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    co, nc = logs["cooperative"], logs["non-cooperative"]

    kept = []

    def save(fig, ax, name, title, time_axis=True):
        same = all(a.get_legend_handles_labels()[1] == ax[0].get_legend_handles_labels()[1] for a in ax)
        for i, a in enumerate(ax):
            a.grid(True, alpha=0.3)
            if i == 0 or not same:  # panels with the same traces share the first one's legend
                a.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
        if time_axis:
            ax[-1].set_xlabel("time t [s]")
        if publication:
            with open(os.path.join(out, f"{name}.caption.txt"), "w") as f:
                f.write(f"{title} ({NOTE}).\n")
        else:
            fig.suptitle(f"{title}\n({NOTE})", fontsize=10)
        fig.tight_layout()
        for ext, dpi in ((("png", 300), ("pdf", 300)) if publication else (("png", 120), ("svg", 120))):
            fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=dpi, bbox_inches="tight")
        if keep:
            kept.append((name, fig))
        else:
            plt.close(fig)

    # a reference (desired) trace: a wide light band under the actual one, visible where they agree
    band = {"lw": 4.0, "alpha": 0.45, "zorder": 2, "solid_capstyle": "butt"}
    over = {"lw": 1.1, "zorder": 3}

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for lg, label, ls in ((co, "cooperative", "-"), (nc, "non-cooperative", "--")):
        ax[0].plot(lg["t"], lg["chassis_roll_rad"], ls, label=label)
        ax[1].plot(lg["t"], lg["chassis_pitch_rad"] * 1e3, ls, label=label)
    ax[0].axhline(0.087, color="grey", lw=0.8, ls=":")
    ax[0].annotate("0.087 rad (5°): beyond it a linear vehicle model no longer holds", xy=(1.0, 0.087),
                   xycoords=("axes fraction", "data"), xytext=(-3, 2), textcoords="offset points",
                   ha="right", va="bottom", fontsize=7, color="dimgrey")
    ax[0].set_ylabel("roll [rad]\n(+ right side down)")
    # Zoom on the pitch's small changes (the stretch's step of about 0.1 mrad at 45-50 s): 1-99 % of
    # the active samples, so short transients are clipped.
    act = np.concatenate([lg["chassis_pitch_rad"][lg["road.active"] > 0.5] for lg in (co, nc)]) * 1e3
    lo, hi = np.percentile(act, [1, 99])
    ax[1].set_ylim(lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo))
    ax[1].set_ylabel("pitch [mrad]\n(+ nose down; zoomed, clipped)")
    save(fig, ax, "fig_roll_pitch", "Vehicle roll and pitch")

    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for i, j in enumerate(["slew", "boom", "arm", "tool"]):
        ax[i].plot(co["t"], co[f"rate_ref_{j}_radps"], color="C0", label="desired (IK, after ramp)", **band)
        ax[i].plot(co["t"], co[f"joint_{j}_rate_radps"], color="C1", label="actual", **over)
        ax[i].set_ylabel(f"joint {i + 1} ({j})\n[rad/s]")
    save(fig, ax, "fig_joint_velocities", "Desired and actual joint velocities (cooperative run)")

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(co["t"], co["Q_A_arm_m3ps"] * 6e4, label="into chamber A")
    ax[0].plot(co["t"], co["Q_B_arm_m3ps"] * 6e4, label="into chamber B", alpha=0.8)
    ax[0].set_ylabel("flow [L/min]")
    ax[1].plot(co["t"], co["p_A_arm_Pa"] * 1e-5, label="chamber A (piston)")
    ax[1].plot(co["t"], co["p_B_arm_Pa"] * 1e-5, label="chamber B (rod)", alpha=0.8)
    ax[1].set_ylabel("pressure [bar]")
    save(fig, ax, "fig_actuator3", "Flow and pressure of actuator 3 (arm cylinder), cooperative run")

    # over x only once road.active (a pause settle_s, if any, stands still at s = 0)
    co = {k: v[co["road.active"] > 0.5] for k, v in co.items()}
    nc = {k: v[nc["road.active"] > 0.5] for k, v in nc.items()}
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    ax[0].plot(co["road.s_m"], co["ref.vehicle_lateral_m"], color="grey", label="vehicle reference", **band)
    ax[0].plot(co["road.s_m"], co["road.vehicle_lateral_m"], label="cooperative", **over)
    ax[0].plot(nc["road.s_m"], nc["road.vehicle_lateral_m"], "--", label="non-cooperative", **over)
    ax[0].set_ylabel("vehicle (rear axle) lateral\nposition in the road frame [m]")
    ax[1].plot(co["road.ee_s_m"], co["ref.ee_lateral_m"], color="grey", label="end-effector reference", **band)
    ax[1].plot(co["road.ee_s_m"], co["road.ee_lateral_m"], label="cooperative", **over)
    ax[1].plot(nc["road.ee_s_m"], nc["road.ee_lateral_m"], "--", label="non-cooperative", **over)
    ax[1].set_ylabel("end-effector lateral\nposition in the road frame [m]")
    ax[1].set_xlabel("arc length along the road x [m]")
    for a in ax:
        a.set_xlim(0, 120)
    save(fig, ax, "fig_trajectories", "Cooperative and non-cooperative trajectories with their references",
         time_axis=False)
    return kept


def cmd_run(a):
    scn = load_scenario(a.scenario)
    os.makedirs(a.out, exist_ok=True)
    over = {"seed": a.seed} if a.seed is not None else {}

    def one(mode):
        return run_variant(a.vmsim, scn, os.path.join(a.out, mode), dict(over, **{"automation.mode": mode}))

    with ThreadPoolExecutor(max_workers=2) as ex:
        done = dict(zip(MODES, ex.map(one, MODES)))
    logs, rows, js = {}, [], {}
    for mode in MODES:
        v, log_path = done[mode]
        logs[mode] = read_log(log_path)
        m = metrics(logs[mode], v)
        js[mode] = m
        rows += [(mode, seg, m[seg]) for seg, _, _ in SEGMENTS]
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(js, f, indent=2)
    text = f"# Validation scenario metrics ({NOTE})\n\nscenario: {a.scenario}\n\n" + table(rows)
    with open(os.path.join(a.out, "metrics.md"), "w") as f:
        f.write(text)
    figures(logs, a.out, publication=a.publication)
    print(text)
    print(f"figures and logs in {a.out}/")


def cmd_figures(a):
    logs = {}
    for mode in MODES:
        path = os.path.join(a.dir, mode, "log.csv")
        if not os.path.exists(path):
            raise SystemExit(f"figures: no {path}: give the folder of a `run` (its --out)")
        logs[mode] = read_log(path)
    figures(logs, a.dir, publication=a.publication)
    print(f"figures in {a.dir}/")


def cmd_metrics(a):
    m = metrics(read_log(a.log), load_scenario(a.scenario))
    print(table([(os.path.basename(a.log), seg, m[seg]) for seg, _, _ in SEGMENTS]))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("scenario")
    r.add_argument("--vmsim", required=True)
    r.add_argument("--out", required=True)
    r.add_argument("--seed", type=int)
    r.add_argument("--publication", action="store_true",
                   help="figures for a paper: no title (the caption in fig_*.caption.txt), PNG at 300 dpi and PDF")
    fg = sub.add_parser("figures")
    fg.add_argument("dir")
    fg.add_argument("--publication", action="store_true")
    m = sub.add_parser("metrics")
    m.add_argument("log")
    m.add_argument("scenario")
    a = p.parse_args()
    {"run": cmd_run, "figures": cmd_figures, "metrics": cmd_metrics}[a.cmd](a)


if __name__ == "__main__":
    try:
        main()
    except RuntimeError as e:
        sys.exit(f"shared_control.py: {e}")
