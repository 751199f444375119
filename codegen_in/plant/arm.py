"""The hydraulic manipulator: 4 joints (slew, boom, arm, tool), 3 segments and a tool, added to the
vehicle's rigid-body tree on its chassis, with cylinder linkages, friction and end stops.

The paper's "Das Modell des hydraulischen Manipulators"; physics.md 2.7-2.9 and 3.1-3.3.

Joint angles: slew about chassis z at the slew bearing (0 = arm forward, + to the left); boom,
arm and tool are pitch joints about the horizontal axis of the arm plane (0 = in line with the
previous segment, the boom's 0 is horizontal; + = up). Segment frames have x along the segment.
"""

import sympy as sp

from vmsimgen import smooth
from vmsimgen.multibody import spatial_inertia

R = sp.Rational
JOINTS = ("slew", "boom", "arm", "tool")
CYLINDERS = ("boom", "arm", "tool")
EPS_STOP_M = R(1, 1000)  # smoothing of the cylinder end stops, m
EPS_STOP_RAD = R(1, 1000)  # smoothing of the slew end stops, rad
EPS_V_MPS = R(1, 10000)  # |v| in LuGre, m/s
EPS_W_RADPS = R(1, 10000)  # |omega| in LuGre, rad/s


def piston_areas(p, j):
    """(piston-side, rod-side) area of cylinder j, m^2."""
    bore, rod = p(f"{j}_bore_m"), p(f"{j}_rod_m")
    return sp.pi * bore**2 / 4, sp.pi * (bore**2 - rod**2) / 4


def linkage(p, j, cos_phi, sin_phi):
    """Pin-to-pin length L and lever arm r = dL/dphi of cylinder j at joint angle phi (given by its
    cosine and sine): L = sqrt(a^2 + c^2 - 2 a c cos(phi + gamma0)), physics.md 2.9."""
    a, c, g0 = p(f"{j}_cyl_a_m"), p(f"{j}_cyl_c_m"), p(f"{j}_cyl_gamma0_rad")
    cos_gamma = cos_phi * sp.cos(g0) - sin_phi * sp.sin(g0)
    sin_gamma = sin_phi * sp.cos(g0) + cos_phi * sp.sin(g0)
    L = sp.sqrt(a**2 + c**2 - 2 * a * c * cos_gamma)
    return L, a * c * sin_gamma / L


def lugre(m, name, v, z, fc, fs, vs, sigma0, sigma1, sigma2, eps):
    """LuGre friction (Canudas de Wit 1995; physics.md 2.8) on velocity v with bristle state z:
    dz/dt = v - sigma0 |v| z / g(v), g = F_c + (F_s - F_c) exp(-(v/v_s)^2),
    F = sigma0 z + sigma1(v) dz/dt + sigma2 v (opposes v). Returns (force, dz/dt, bristle energy)."""
    g = fc + (fs - fc) * sp.exp(-(v / vs) ** 2)
    av = smooth.abs_(v, eps)
    zd = m.let(f"{name}_bristle_rate", v - sigma0 * av * z / g)
    # LuGre is passive only while sigma1 <= 4 g(v) / |v| (Barabanov and Ortega 2000); the bristle
    # damping therefore fades with speed, sigma1 4 g / (4 g + sigma1 |v|), keeping it at its value
    # in the stick regime and the model from creating energy when sliding fast
    s1 = sigma1 * 4 * g / (4 * g + sigma1 * av)
    F = m.let(f"{name}_friction", sigma0 * z + s1 * zd + sigma2 * v)
    return F, zd, sigma0 * z**2 / 2


class Manipulator:
    def __init__(self, m, veh):
        self.m, self.veh = m, veh
        p = m.p
        tree = veh.tree
        self.tree = tree
        S = m.state
        self.q = {j: S(f"joint_{j}_rad", "rad", f"{j} joint angle", initial=p(f"initial_{j}_rad")) for j in JOINTS}
        self.qd = {j: S(f"joint_{j}_rate_radps", "rad/s", f"{j} joint rate") for j in JOINTS}
        self.cs = {j: (m.let(f"c_{j}", sp.cos(self.q[j])), m.let(f"s_{j}", sp.sin(self.q[j]))) for j in JOINTS}

        # ---- bodies
        I3 = sp.diag
        ax = p("segment_axial_inertia_kgm2")
        sb = veh.slew_bearing_C()
        tree.add_body("slew", "chassis", "revolute", "z", self.q["slew"], self.qd["slew"],
                      spatial_inertia(p("slew_mass_kg"), [0, 0, p("slew_com_height_m")],
                                      I3(p("slew_ixx_kgm2"), p("slew_ixx_kgm2"), p("slew_izz_kgm2"))),
                      r_tree=sb, cs=self.cs["slew"])
        self.lengths = {"boom": p("boom_length_m"), "arm": p("arm_length_m"), "tool": p("tool_length_m")}
        place = {"boom": ("slew", [p("boom_pivot_radius_m"), 0, p("boom_pivot_height_m")]),
                 "arm": ("boom", [self.lengths["boom"], 0, 0]),
                 "tool": ("arm", [self.lengths["arm"], 0, 0])}
        for j in CYLINDERS:
            parent, r = place[j]
            Ij = p(f"{j}_inertia_kgm2")
            Ia = Ij if j == "tool" else ax  # the tool (mower head) is compact: one inertia about all axes
            tree.add_body(j, parent, "revolute", "-y", self.q[j], self.qd[j],
                          spatial_inertia(p(f"{j}_mass_kg"), [p(f"{j}_com_m"), 0, 0], I3(Ia, Ij, Ij)),
                          r_tree=r, cs=self.cs[j])
        self.tip_B = sp.Matrix([self.lengths["tool"], 0, 0])

        # ---- cylinder linkages (physics.md 2.9)
        self.cyl = {}
        for j in CYLINDERS:
            lo, hi = p(f"{j}_min_rad"), p(f"{j}_max_rad")
            L_min = m.let(f"{j}_cyl_length_min_m", linkage(p, j, sp.cos(lo), sp.sin(lo))[0], "m",
                          "pin-to-pin length, retracted")
            stroke = m.let(f"{j}_cyl_stroke_m", linkage(p, j, sp.cos(hi), sp.sin(hi))[0] - L_min, "m", "stroke")
            L_expr, r_expr = linkage(p, j, *self.cs[j])
            L = m.let(f"{j}_cyl_length_m", L_expr, "m", "pin-to-pin length")
            r = m.let(f"{j}_lever_m", r_expr.subs(L_expr, L), "m", "effective lever arm dL/dphi")
            x = m.let(f"{j}_cyl_position_m", L - L_min, "m", "piston position from fully retracted")
            xd = m.let(f"{j}_cyl_velocity_mps", r * self.qd[j], "m/s", "piston velocity")
            areas = piston_areas(p, j)
            A_A = m.let(f"{j}_area_A_m2", areas[0], "m^2", "piston-side area")
            A_B = m.let(f"{j}_area_B_m2", areas[1], "m^2", "rod-side area")
            self.cyl[j] = dict(L_min=L_min, stroke=stroke, L=L, r=r, x=x, xd=xd, A_A=A_A, A_B=A_B)

    def slew_motor_volume(self):
        return self.m.p("slew_motor_displacement_m3prad") * self.m.p("slew_gear_ratio")

    def forces(self, hyd):
        """Joint torques from the hydraulics (hyd[j] = (p_A, p_B)), friction and end stops."""
        m, p, tree = self.m, self.m.p, self.tree
        self.torque, self.piston_force, self.friction = {}, {}, {}
        ks, cs = p("cylinder_stop_stiffness_npm"), p("cylinder_stop_damping_nspm")
        for j in CYLINDERS:
            c = self.cyl[j]
            pA, pB = hyd[j]
            F_hyd = m.let(f"{j}_piston_force_N", pA * c["A_A"] - pB * c["A_B"], "N", "p_A A_A - p_B A_B")
            z = m.state(f"{j}_bristle_m", "m", f"LuGre bristle deflection in the {j} cylinder")
            Ff, zd, E = lugre(m, j, c["xd"], z, p("cyl_coulomb_N"), p("cyl_stiction_N"), p("cyl_stribeck_speed_mps"),
                              p("cyl_bristle_stiffness_npm"), p("cyl_bristle_damping_nspm"), p("cyl_viscous_nspm"),
                              EPS_V_MPS)
            m.der(z, zd)
            self.veh.potentials.append(E)
            pen_lo, pen_hi = smooth.pos(-c["x"], EPS_STOP_M), smooth.pos(c["x"] - c["stroke"], EPS_STOP_M)
            gate = smooth.step(-c["x"], EPS_STOP_M) + smooth.step(c["x"] - c["stroke"], EPS_STOP_M)
            F_end = ks * (pen_lo - pen_hi) - cs * gate * c["xd"]
            self.veh.potentials.append(ks * (smooth.pos_integral(-c["x"], EPS_STOP_M) +
                                             smooth.pos_integral(c["x"] - c["stroke"], EPS_STOP_M)))
            tau = m.let(f"{j}_joint_torque_Nm", c["r"] * (F_hyd - Ff + F_end), "N m",
                        "hydraulic, friction and end-stop torque on the joint")
            tree.apply_joint_force(self.qd[j], tau)
            self.torque[j], self.piston_force[j], self.friction[j] = tau, F_hyd, Ff
        # slew: hydraulic motor through a gear
        pA, pB = hyd["slew"]
        Dg = self.slew_motor_volume()
        q, qd = self.q["slew"], self.qd["slew"]
        z = m.state("slew_bristle_rad", "rad", "LuGre bristle deflection in the slew drive")
        Tf, zd, E = lugre(m, "slew", qd, z, p("slew_coulomb_Nm"), p("slew_stiction_Nm"), p("slew_stribeck_speed_radps"),
                          p("slew_bristle_stiffness_Nmprad"), p("slew_bristle_damping_Nmsprad"),
                          p("slew_viscous_Nmsprad"), EPS_W_RADPS)
        m.der(z, zd)
        self.veh.potentials.append(E)
        lo, hi = p("slew_min_rad"), p("slew_max_rad")
        kss, css = p("slew_stop_stiffness_Nmprad"), p("slew_stop_damping_Nmsprad")
        gate = smooth.step(lo - q, EPS_STOP_RAD) + smooth.step(q - hi, EPS_STOP_RAD)
        T_end = kss * (smooth.pos(lo - q, EPS_STOP_RAD) - smooth.pos(q - hi, EPS_STOP_RAD)) - css * gate * qd
        self.veh.potentials.append(kss * (smooth.pos_integral(lo - q, EPS_STOP_RAD) + smooth.pos_integral(q - hi, EPS_STOP_RAD)))
        T_hyd = m.let("slew_motor_torque_Nm", p("slew_motor_efficiency") * Dg * (pA - pB), "N m",
                      "slew torque of the hydraulic motor through the gear")
        tau = m.let("slew_joint_torque_Nm", T_hyd - Tf + T_end, "N m", "hydraulic, friction and end-stop torque")
        tree.apply_joint_force(qd, tau)
        self.torque["slew"], self.piston_force["slew"], self.friction["slew"] = tau, T_hyd, Tf
        for j in JOINTS:
            m.der(self.q[j], self.qd[j])
