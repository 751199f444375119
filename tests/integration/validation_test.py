#!/usr/bin/python3
"""SIL test of the paper's claims on the reconstructed validation scenario (scenarios/validation.yaml),
run for both automations with the simulated human (docs/shared-control.md, "The paper's claims").

Usage: validation_test.py --vmsim BIN --scenario scenarios/validation.yaml --work DIR
Exit 0 when every claim holds; otherwise 1, listing the failed checks with the measured values.
"""

import argparse
import filecmp
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "runtime", "tools"))
import shared_control as sc  # noqa: E402


def window_mean(lg, mask, name):
    if not mask.any():
        raise SystemExit(f"FAIL: empty window for {name}")
    return float(np.mean(lg[name][mask]))


def lag_s(t, desired, actual, max_lag_s=1.0):
    """Delay of `actual` behind `desired` that maximises their correlation."""
    dt = t[1] - t[0]
    n = int(max_lag_s / dt)
    d = desired - desired.mean()
    a = actual - actual.mean()
    best, best_k = -np.inf, 0
    for k in range(-n, n + 1):
        if k >= 0:
            c = np.dot(d[: len(d) - k], a[k:])
        else:
            c = np.dot(d[-k:], a[: len(a) + k])
        if c > best:
            best, best_k = c, k
    return best_k * dt


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--vmsim", required=True)
    p.add_argument("--scenario", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    scn = sc.load_scenario(a.scenario)
    logs, runs = {}, {}
    for mode in sc.MODES:
        v, path = sc.run_variant(a.vmsim, scn, os.path.join(a.work, mode), {"automation.mode": mode})
        logs[mode], runs[mode] = sc.read_log(path), (v, path)
    _, again = sc.run_variant(a.vmsim, scn, os.path.join(a.work, "cooperative_again"),
                              {"automation.mode": "cooperative"})

    checks = []  # (claim, ok, measured)

    def check(claim, ok, measured):
        checks.append((claim, bool(ok), measured))

    for mode, lg in logs.items():
        act = lg["road.active"] > 0.5
        s, s_ee, roll = lg["road.s_m"], lg["road.ee_s_m"], lg["chassis_roll_rad"]
        out = act & (s >= 0) & (s < 115)
        check(f"{mode}: roll above 0.087 rad while the arm is out", roll[out].min() > 0.087,
              f"min {roll[out].min():.4f} rad")
        check(f"{mode}: roll within 0.2-0.4 rad while the arm is out",
              roll[out].min() >= 0.2 and roll[out].max() <= 0.4,
              f"{roll[out].min():.4f}..{roll[out].max():.4f} rad")
        before = act & (s >= 25) & (s < 40)
        stretched = act & (s_ee >= 52) & (s_ee < 90)
        after = act & (s >= 105) & (s < 115)
        r0, r1, r2 = (window_mean(lg, m, "chassis_roll_rad") for m in (before, stretched, after))
        check(f"{mode}: roll changes when the arm stretches (45 m)", abs(r1 - r0) > 0.005,
              f"{r0:.4f} -> {r1:.4f} rad")
        check(f"{mode}: roll returns when the arm comes back (95 m)", abs(r2 - r0) < 0.5 * abs(r1 - r0),
              f"{r1:.4f} -> {r2:.4f} rad (before {r0:.4f})")
        # Pitch (+ nose down) goes forward when the arm stretches at 45 m. The arm works ahead-sideways
        # (slew -1.15 rad), so the stretch moves the arm's mass forward too: the measured moment of the
        # arm on the chassis about y at the slew bearing (+ nose down, like the pitch) rises by dM_y
        # (1.5-1.7 kNm: 500 kg tool and 350 kg arm moving 0.2-0.4 m forward). Moment balance about the
        # chassis' y axis: d_theta = dM_y / K_theta. At this roll (0.23 rad) the springs sit on their
        # bump and rebound stops, so the tires set the pitch stiffness: K_theta ~ 2 c_t (l_f^2 + l_r^2)
        # = 2 * 0.8 MN/m * (2.0^2 + 2.5^2) m^2 = 16.4 MNm/rad, i.e. d_theta ~ 0.1 mrad. The roll rising at the same time (0.01 rad) tips the
        # nose back up a little through the stops' asymmetry, so assert a quarter of that estimate.
        # Short windows just before and after the stretch keep the slow drift of the pitch (nose up,
        # ~1 µrad/m) out; it only works against the claim.
        pre_w, post_w = act & (s_ee >= 38) & (s_ee < 44), act & (s_ee >= 50) & (s_ee < 56)
        p0, p1 = (window_mean(lg, m, "chassis_pitch_rad") for m in (pre_w, post_w))
        m0, m1 = (window_mean(lg, m, "base_moment_y_C_Nm") for m in (pre_w, post_w))
        k_theta = 2 * 0.8e6 * (2.0**2 + 2.5**2)  # tire vertical stiffness, axles 2.0 / 2.5 m from the CoG
        check(f"{mode}: the stretch moves the arm's mass forward (slew bearing moment)", m1 - m0 > 1e3,
              f"M_y {m0 * 1e-3:.2f} -> {m1 * 1e-3:.2f} kNm")
        check(f"{mode}: pitch goes forward (nose down) while the arm is stretched",
              p1 - p0 > 0.25 * max(m1 - m0, 0.0) / k_theta and p1 - p0 > 0,
              f"{p0 * 1e3:.4f} -> {p1 * 1e3:.4f} mrad (+{(p1 - p0) * 1e3:.3f}; estimate "
              f"{(m1 - m0) / k_theta * 1e3:.3f} mrad, asserted > a quarter)")
        man = act & (s_ee >= 44) & (s_ee < 52)
        pre = act & (s_ee >= 35) & (s_ee < 44)
        curve = act & (s >= 65) & (s < 85)
        q, pa = lg["Q_A_arm_m3ps"], lg["p_A_arm_Pa"]
        q_peak = np.abs(q[man]).max()
        check(f"{mode}: actuator 3 flow rises during the 45 m manoeuvre", q_peak > 5 * np.abs(q[pre]).mean(),
              f"peak {q_peak * 6e4:.2f} L/min, before {np.abs(q[pre]).mean() * 6e4:.2f} L/min")
        # The fed chamber's pressure from just before the flow sets in (at standstill it depends on
        # how the cylinder last moved: friction holds part of the load) to its peak in the manoeuvre.
        idx = np.flatnonzero(man)
        onset = idx[np.argmax(np.abs(q[idx]) > 0.1 * q_peak)]
        p_onset, p_peak = pa[onset - 1], pa[onset:idx[-1] + 1].max()
        check(f"{mode}: actuator 3 pressure rises during the 45 m manoeuvre", p_peak > p_onset + 1e5,
              f"{p_onset * 1e-5:.1f} -> max {p_peak * 1e-5:.1f} bar")
        check(f"{mode}: actuator 3 pressure nearly constant in the steady curve",
              pa[curve].std() < 0.02 * pa[curve].mean(),
              f"std {pa[curve].std() * 1e-5:.2f} bar of {pa[curve].mean() * 1e-5:.1f} bar")
        check(f"{mode}: actuator 3 flow about zero in the steady curve", np.abs(q[curve]).mean() < 0.05 * q_peak,
              f"mean |Q| {np.abs(q[curve]).mean() * 6e4:.3f} L/min, peak {q_peak * 6e4:.2f} L/min")
        for j in ("boom", "arm"):
            lag = lag_s(lg["t"][act], lg[f"rate_ref_{j}_radps"][act], lg[f"joint_{j}_rate_radps"][act])
            check(f"{mode}: actual {j} velocity lags the desired one", lag > 0, f"lag {lag * 1e3:.0f} ms")

    mc = sc.metrics(logs["cooperative"], runs["cooperative"][0])["total"]
    mn = sc.metrics(logs["non-cooperative"], runs["non-cooperative"][0])["total"]
    check("cooperative end-effector RMS error below non-cooperative", mc["ee_rms_m"] < mn["ee_rms_m"],
          f"{mc['ee_rms_m']:.4f} m vs {mn['ee_rms_m']:.4f} m")
    check("cooperative vehicle leaves its reference more", mc["vehicle_dev_rms_m"] > 2 * mn["vehicle_dev_rms_m"],
          f"RMS deviation {mc['vehicle_dev_rms_m']:.4f} m vs {mn['vehicle_dev_rms_m']:.4f} m")
    check("two runs with the same seed give identical logs",
          filecmp.cmp(runs["cooperative"][1], again, shallow=False), "log.csv byte for byte")

    failed = [c for c in checks if not c[1]]
    for claim, ok, measured in checks:
        print(f"{'ok  ' if ok else 'FAIL'} {claim}: {measured}")
    print(f"{len(checks) - len(failed)} of {len(checks)} claims hold")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
