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


def lugre(let, name, v, z, fc, fs, vs, sigma0, sigma1, sigma2, eps):
    """LuGre friction (Canudas de Wit 1995; physics.md 2.8) on velocity v with bristle state z:
    dz/dt = v - sigma0 |v| z / g(v), g = F_c + (F_s - F_c) exp(-(v/v_s)^2),
    F = sigma0 z + sigma1(v) dz/dt + sigma2 v (opposes v). let(name, expr) names the results
    (Model.let or LaneGroup.let). Returns (force, dz/dt)."""
    g = fc + (fs - fc) * sp.exp(-(v / vs) ** 2)
    av = smooth.abs_(v, eps)
    zd = let(f"{name}_bristle_rate", v - sigma0 * av * z / g)
    # LuGre is passive only while sigma1 <= 4 g(v) / |v| (Barabanov and Ortega 2000); the bristle
    # damping therefore fades with speed, sigma1 4 g / (4 g + sigma1 |v|), keeping it at its value
    # in the stick regime and the model from creating energy when sliding fast
    s1 = sigma1 * 4 * g / (4 * g + sigma1 * av)
    F = let(f"{name}_friction", sigma0 * z + s1 * zd + sigma2 * v)
    return F, zd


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
        """Joint torques from the hydraulics (hyd[j] = (p_A, p_B)), friction and end stops: the
        cylinders on their piston (force times lever arm), the slew through its motor and gear."""
        m, p, tree = self.m, self.m.p, self.tree
        self.torque, self.piston_force, self.friction = {}, {}, {}
        Dg = self.slew_motor_volume()
        eff = p("slew_motor_efficiency")
        # per joint: (position, velocity, end stops, chamber areas or motor volume, lever arm,
        # friction parameters, stop stiffness and damping); the slew in rad, the cylinders in m
        act = {"slew": dict(s=self.q["slew"], v=self.qd["slew"], lo=p("slew_min_rad"), hi=p("slew_max_rad"),
                            aA=eff * Dg, aB=eff * Dg, r=1,
                            fr=[p(f"slew_{k}") for k in ("coulomb_Nm", "stiction_Nm", "stribeck_speed_radps",
                                                         "bristle_stiffness_Nmprad", "bristle_damping_Nmsprad",
                                                         "viscous_Nmsprad")],
                            ks=p("slew_stop_stiffness_Nmprad"), cs=p("slew_stop_damping_Nmsprad"))}
        for j in CYLINDERS:
            c = self.cyl[j]
            act[j] = dict(s=c["x"], v=c["xd"], lo=0, hi=c["stroke"], aA=c["A_A"], aB=c["A_B"], r=c["r"],
                          fr=[p(f"cyl_{k}") for k in ("coulomb_N", "stiction_N", "stribeck_speed_mps",
                                                      "bristle_stiffness_npm", "bristle_damping_nspm", "viscous_nspm")],
                          ks=p("cylinder_stop_stiffness_npm"), cs=p("cylinder_stop_damping_nspm"))
        z = {j: m.state(f"{j}_bristle_m", "m", f"LuGre bristle deflection in the {j} cylinder") for j in CYLINDERS}
        z["slew"] = m.state("slew_bristle_rad", "rad", "LuGre bristle deflection in the slew drive")
        assert EPS_V_MPS == EPS_W_RADPS and EPS_STOP_M == EPS_STOP_RAD  # one smoothing for all lanes
        # the four joints alike: one vector computation (vmsimgen.model.LaneGroup)
        g = m.lanes("joint", JOINTS)
        lane_in = lambda name, f: g.input(name, [f(j) for j in JOINTS])
        pos, vel = lane_in("position", lambda j: act[j]["s"]), lane_in("velocity", lambda j: act[j]["v"])
        lo, hi = lane_in("stop_low", lambda j: act[j]["lo"]), lane_in("stop_high", lambda j: act[j]["hi"])
        pA, pB = lane_in("p_A_Pa", lambda j: hyd[j][0]), lane_in("p_B_Pa", lambda j: hyd[j][1])
        aA, aB = lane_in("area_A", lambda j: act[j]["aA"]), lane_in("area_B", lambda j: act[j]["aB"])
        lever = lane_in("lever", lambda j: act[j]["r"])
        bristle = lane_in("bristle", z.get)
        fr = [lane_in(f"friction_{k}", lambda j, k=k: act[j]["fr"][k]) for k in range(6)]
        ks, cs = lane_in("stop_stiffness", lambda j: act[j]["ks"]), lane_in("stop_damping", lambda j: act[j]["cs"])
        F_hyd = g.let("{lane}_actuator_force", pA * aA - pB * aB, "N or N m",
                      "{lane}: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)")
        Ff, zd = lugre(g.let, "{lane}", vel, bristle, *fr, EPS_V_MPS)
        gate = smooth.step(lo - pos, EPS_STOP_M) + smooth.step(pos - hi, EPS_STOP_M)
        F_end = ks * (smooth.pos(lo - pos, EPS_STOP_M) - smooth.pos(pos - hi, EPS_STOP_M)) - cs * gate * vel
        tau = g.let("{lane}_joint_torque_Nm", lever * (F_hyd - Ff + F_end), "N m",
                    "hydraulic, friction and end-stop torque on the joint")
        for i, j in enumerate(JOINTS):
            a = act[j]
            m.der(z[j], g.lane(zd, i))
            self.veh.potentials.append(a["fr"][3] * z[j]**2 / 2)
            self.veh.potentials.append(a["ks"] * (smooth.pos_integral(a["lo"] - a["s"], EPS_STOP_M) +
                                                  smooth.pos_integral(a["s"] - a["hi"], EPS_STOP_M)))
            tree.apply_joint_force(self.qd[j], g.lane(tau, i))
            self.torque[j], self.piston_force[j], self.friction[j] = g.lane(tau, i), g.lane(F_hyd, i), g.lane(Ff, i)
        for j in JOINTS:
            m.der(self.q[j], self.qd[j])
