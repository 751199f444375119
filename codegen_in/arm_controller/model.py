"""The machine's own arm controller, a discrete model at 1 kHz (physics.md 3.4, 3.5):

1. velocity-based inverse kinematics: the operator commands end-effector velocities (reach and
   height of the tool tip in the arm plane, slew rate, tool pitch rate); damped least squares on
   the 2 x 3 reach/height Jacobian of boom, arm and tool gives joint rates, with the redundancy
   resolved in the null space (hold the tool pitch at its reference, push away from joint limits)
   and the damping growing near the stretched-arm singularity;
2. one common scale factor when a joint rate limit or the pump's flow would be exceeded, so the
   commanded direction is kept; then a ramp (acceleration limit) per joint, so the heavy arm's
   oil-spring modes are not kicked;
3. the integrated joint-position reference phi_d (with anti-windup) and per actuator a valve
   command: flow feed-forward Q_d / (C_v sqrt(dp)) (plus the spool overlap), position feedback
   K_p (phi_d - phi) and rate feedback K_v (dphi_d - dphi), which damps the joints' oil springs.
   With a zero command phi_d stays put and the position loop holds the load.

Input and output names match the plant's outputs and inputs, so the runtime wires them by name.
"""

import os

import sympy as sp

from plant.arm import CYLINDERS, JOINTS, linkage, piston_areas
from vmsimgen.model import Model

R = sp.Rational


def _ik(m, q, cmd, psi_ref):
    """Desired joint rates (before scaling) for the commanded reach/height rates."""
    p = m.p
    Lb, La, Lt = p("boom_length_m"), p("arm_length_m"), p("tool_length_m")
    th2 = q["boom"]
    th3 = th2 + q["arm"]
    th4 = th3 + q["tool"]
    s2, c2 = m.let("s_th2", sp.sin(th2)), m.let("c_th2", sp.cos(th2))
    s3, c3 = m.let("s_th3", sp.sin(th3)), m.let("c_th3", sp.cos(th3))
    s4, c4 = m.let("s_th4", sp.sin(th4)), m.let("c_th4", sp.cos(th4))
    J = sp.Matrix([[-(Lb * s2 + La * s3 + Lt * s4), -(La * s3 + Lt * s4), -Lt * s4],
                   [Lb * c2 + La * c3 + Lt * c4, La * c3 + Lt * c4, Lt * c4]])
    J = sp.Matrix(2, 3, [m.let(f"jac_{i}{j}", J[i, j]) for i in range(2) for j in range(3)])
    JJt = J * J.T
    tr = JJt[0, 0] + JJt[1, 1]
    det = JJt[0, 0] * JJt[1, 1] - JJt[0, 1] ** 2
    sig2 = m.let("ik_sigma_min_sq", (tr - sp.sqrt(sp.Max(0, tr**2 - 4 * det))) / 2, "m^2",
                 "smallest squared singular value of the reach/height Jacobian")
    eps = p("ik_singular_threshold")
    lam2 = m.let("ik_damping_sq", p("ik_damping_max") ** 2 * sp.Max(0, 1 - sig2 / eps**2), "m^2",
                 "damped least squares lambda^2")
    A = JJt + lam2 * sp.eye(2)
    dA = m.let("ik_det", A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0])
    Ainv = sp.Matrix([[A[1, 1], -A[0, 1]], [-A[1, 0], A[0, 0]]]) / dA
    Jp = J.T * Ainv  # 3 x 2 damped pseudo-inverse
    Jp = sp.Matrix(3, 2, [m.let(f"jpinv_{i}{j}", Jp[i, j]) for i in range(3) for j in range(2)])
    N = sp.eye(3) - Jp * J
    # null space: tool pitch to its reference, joints away from their limits
    psi = th4
    z = sp.Matrix([p("ik_tool_pitch_gain_ps") * (psi_ref - psi)] * 3) / 3
    for i, j in enumerate(CYLINDERS):
        lo, hi, mg = p(f"{j}_min_rad"), p(f"{j}_max_rad"), p("ik_limit_margin_rad")
        z[i] += p("ik_limit_gain_ps") * (sp.Max(0, lo + mg - q[j]) - sp.Max(0, q[j] - (hi - mg)))
    rates = Jp * sp.Matrix([cmd["reach"], cmd["height"]]) + N * z
    out = {"slew": cmd["slew"]}
    for i, j in enumerate(CYLINDERS):
        out[j] = m.let(f"ik_rate_{j}_radps", rates[i], "rad/s", f"{j} rate from the IK, before scaling")
    return out, psi, sig2


def build(repo):
    here = os.path.join(repo, "codegen_in")
    m = Model("arm_controller",
              "The machine's arm controller: velocity IK (damped least squares, null-space tool pitch and joint "
              "limits, common scaling) and per-actuator valve control (flow feed-forward + position feedback)",
              params_files=[os.path.join(here, "arm_controller", "controller.yaml"),
                            os.path.join(here, "plant", "arm_road_maintenance.yaml"),
                            os.path.join(here, "plant", "hydraulics.yaml")],
              source_files=["codegen_in/arm_controller/model.py", "codegen_in/arm_controller/controller.yaml",
                            "codegen_in/plant/arm_road_maintenance.yaml", "codegen_in/plant/hydraulics.yaml"],
              kind="discrete", sample_time_s=0.001, drop_unused_params=True)
    m.index_set("joint", JOINTS)
    p = m.p
    I = m.input
    cmd = {"reach": I("cmd_reach_mps", "m/s", "commanded tool-tip speed away from the slew axis (arm plane)"),
           "height": I("cmd_height_mps", "m/s", "commanded tool-tip speed upwards"),
           "slew": I("cmd_slew_radps", "rad/s", "commanded slew rate, + to the left"),
           "tool": I("cmd_tool_pitch_radps", "rad/s", "commanded rate of the tool pitch, + up")}
    q = {j: I(f"joint_{j}_rad", "rad", f"measured {j} joint angle") for j in JOINTS}
    qd = {j: I(f"joint_{j}_rate_radps", "rad/s", f"measured {j} joint rate") for j in JOINTS}
    pA = {j: I(f"p_A_{j}_Pa", "Pa", f"measured {j} chamber A pressure", default=2e6) for j in JOINTS}
    pB = {j: I(f"p_B_{j}_Pa", "Pa", f"measured {j} chamber B pressure", default=2e6) for j in JOINTS}
    pS = I("p_supply_Pa", "Pa", "measured supply pressure", default=2e7)

    S = m.state
    started = S("started", "1", "0 until the first sample has taken over the measured pose")
    qd_ref = {j: S(f"joint_{j}_ref_rad", "rad", f"{j} position reference (integrated desired rate)") for j in JOINTS}
    psi_ref = S("tool_pitch_ref_rad", "rad", "reference of the tool pitch (boom + arm + tool angles)")
    first = sp.Eq(started, 0)

    # ---- inverse kinematics and scaling
    raw, psi, sig2 = _ik(m, q, cmd, psi_ref)
    limits = {j: p(f"rate_limit_{j}_radps") for j in JOINTS}
    lever, area_in, flow = {}, {}, {}
    for j in CYLINDERS:
        lever[j] = m.let(f"{j}_lever_m", linkage(p, j, sp.cos(q[j]), sp.sin(q[j]))[1], "m", "cylinder lever arm")
        A_A, A_B = piston_areas(p, j)
        area_in[j] = sp.Piecewise((A_A, raw[j] >= 0), (A_B, True))
        flow[j] = area_in[j] * lever[j] * sp.Abs(raw[j])
    Dg = p("slew_motor_displacement_m3prad") * p("slew_gear_ratio")
    flow["slew"] = Dg * sp.Abs(raw["slew"])
    q_pump = p("flow_margin") * p("pump_displacement_m3prad") * p("pump_volumetric_efficiency") * \
        p("motor_nominal_speed_radps")
    ratios = [limits[j] / sp.Max(sp.Abs(raw[j]), R(1, 10**9)) for j in JOINTS]
    ratios.append(q_pump / sp.Max(sum(flow.values()), R(1, 10**12)))
    scale = m.let("ik_scale", sp.Min(1, *ratios), "1", "common scale factor of the joint rates (<= 1)")
    # ramped desired rates: each follows the scaled IK rate with a bounded acceleration
    ramp = {j: S(f"rate_ramp_{j}_radps", "rad/s", f"{j} desired rate after the acceleration ramp") for j in JOINTS}
    T = sp.nsimplify(m.sample_time_s)
    rate = {}
    for j in JOINTS:
        target = scale * raw[j]
        step = p(f"accel_limit_{j}_radps2") * T
        m.next(ramp[j], sp.Piecewise((0, first), (ramp[j] + sp.Max(-step, sp.Min(step, target - ramp[j])), True)))
        rate[j] = m.let(f"rate_ref_{j}_radps", ramp[j], "rad/s", f"{j} desired rate")

    # ---- discrete states: take over the pose on the first sample, then integrate with anti-windup
    m.next(started, 1)
    emax = p("tracking_error_max_rad")
    for j in JOINTS:
        nxt = sp.Max(q[j] - emax, sp.Min(q[j] + emax, qd_ref[j] + T * rate[j]))
        m.next(qd_ref[j], sp.Piecewise((q[j], first), (nxt, True)))
    m.next(psi_ref, sp.Piecewise((psi, first), (psi_ref + T * cmd["tool"], True)))

    # ---- valve commands: flow feed-forward + position feedback
    K = {j: p(f"valve_flow_{j}_m3ps") / sp.sqrt(p("valve_nominal_pressure_Pa")) for j in JOINTS}
    dp_min = p("valve_min_pressure_drop_Pa")
    ref = {j: sp.Piecewise((q[j], first), (qd_ref[j], True)) for j in JOINTS}
    for j in JOINTS:
        p_in = sp.Piecewise((pA[j], rate[j] >= 0), (pB[j], True))
        if j == "slew":
            Q_d = Dg * rate[j]
        else:
            A_A, A_B = piston_areas(p, j)
            Q_d = sp.Piecewise((A_A, rate[j] >= 0), (A_B, True)) * lever[j] * rate[j]
        # flow feed-forward, past the spool's overlap (dead-band compensation, ramped in near zero flow)
        q_small = R(1, 1000) * p(f"valve_flow_{j}_m3ps")
        u_ff = Q_d / (K[j] * sp.sqrt(sp.Max(dp_min, pS - p_in))) + p("valve_overlap") * Q_d / (sp.Abs(Q_d) + q_small)
        fb = p(f"position_gain_{j}") * (ref[j] - q[j]) + p(f"rate_gain_{j}") * (rate[j] - qd[j])
        u = sp.Max(-1, sp.Min(1, u_ff + fb))
        m.output(f"valve_cmd_{j}", "1", f"{j} valve command", u)
    for j in JOINTS:
        m.output(f"rate_ref_{j}_radps", "rad/s", f"{j} desired joint rate (after scaling and the ramp)", rate[j])
    for j in JOINTS:
        m.output(f"ik_rate_{j}_radps", "rad/s", f"{j} joint rate from the IK after scaling, before the ramp",
                 scale * raw[j])
    for j in JOINTS:
        m.output(f"joint_{j}_ref_rad", "rad", f"{j} position reference", ref[j])
    m.output("ik_scale", "1", "common scale factor of the joint rates", scale)
    m.output("ik_sigma_min", "m", "smallest singular value of the reach/height Jacobian", sp.sqrt(sp.Max(0, sig2)))
    m.output("tool_pitch_ref_rad", "rad", "tool pitch reference", sp.Piecewise((psi, first), (psi_ref, True)))
    return m
