"""The nonlinear vehicle: 3D chassis, two 2D axle suspensions, four wheels with a linear tire.

The paper's "Das Modell des Fahrzeugs"; equations after ../shared/design/physics.md section 1.

Structure (a rigid-body tree, dynamics by CRBA + RNEA in vmsimgen.multibody):
- chassis: a free body; states are the world position of its centre of gravity, ZYX Euler angles
  (yaw, pitch, roll) and its body-frame twist (quasi-velocities);
- front and rear axle: rigid beams that move with the chassis in x, y and yaw and have their own
  heave (prismatic along chassis z) and roll (revolute about chassis x, at the roll centre);
- per axle two springs (linear + progressive, with bump and rebound stops) and two degressive
  dampers with separate compression and expansion coefficients, acting along chassis z;
- per wheel: spin dynamics theta dw/dt = M_drive - r_D F_x - M_brake - M_roll; a linear tire
  (vertical spring-damper with lift-off; longitudinal and lateral force linear in the slip
  s = -(v - w r_D)/max(|v|, r_D |w|, v_N), the paper's slip with its threshold v_N, saturating smoothly
  at mu F_z; the denominator is the paper's max(|v|, |w r|, v_N), smoothed as
  sqrt(max(v^2, (w r)^2) + v_N^2)); and Rill's first-order contact-patch deflection states x_e, y_e (physics.md 1.6) so
  that the truck stands still at v = 0 and on slopes without drift;
- brakes: a bristle state per wheel (LuGre without Stribeck) whose stiffness scales with the
  commanded brake torque, so a held brake is a stiff torsion spring and a sliding one gives the
  commanded torque;
- Ackermann steering from the steering-wheel angle through a ratio and a first-order lag.

Sign conventions: world W = road frame, x forward, y left, z up, road surface z = 0 (slopes tilt
gravity instead, see road_grade_rad / road_bank_rad). Tire forces F_x, F_y act on the vehicle along
the wheel's heading and its left; positive wheel spin rolls the vehicle forward.

The manipulator's wrench on the chassis at the slew bearing is an input here; the coupled plant
(next model) replaces it by the arm's bodies in the same tree.
"""

import os

import sympy as sp

from vmsimgen import smooth
from vmsimgen.model import Model
from vmsimgen.multibody import Tree, rot_x, rot_y, rot_z, spatial_inertia

R = sp.Rational
WHEELS = (("fl", "front", 1), ("fr", "front", -1), ("rl", "rear", 1), ("rr", "rear", -1))
WHEEL_NAMES = {"fl": "front left", "fr": "front right", "rl": "rear left", "rr": "rear right"}

# Smoothing widths of kinks inside the Runge-Kutta stages (physics.md 4.2 rule 3) [A]
EPS_FZ_N = R(100)  # wheel-load lift-off, N
EPS_FORCE_N = R(1)  # force magnitudes, N
EPS_BRISTLE_RADPS = R(1, 100000)  # |omega| in the brake bristle (tiny: sets the brake's creep)
EPS_ROLL_RADPS = R(1, 10)  # rolling-resistance sign
EPS_DAMPER_MPS = R(1, 1000)  # damper compression/expansion switch
EPS_SPEED_MPS = R(1, 1000)  # |v| and max() in the slip denominator


class Vehicle:
    """Declares the vehicle's states, inputs, bodies and forces on a Model.

    Composing models (the coupled plant) add their own bodies to `self.tree` on the "chassis"
    body before calling finish().
    """

    def __init__(self, m: Model, sprung_extra=None):
        """sprung_extra: (mass, x) of further sprung mass carried by the chassis at chassis x
        (the arm), included in the design position's static spring and tire loads."""
        self.m = m
        m.index_set("wheel", [w for w, _, _ in WHEELS])
        self.potentials = []  # potential energies of the conservative elements, for the energy output
        p = m.p
        self.g = p("gravity_mps2")
        mc = p("chassis_mass_kg")
        L = p("wheelbase_m")
        lf = p("cog_to_front_axle_m")
        lr = L - lf
        hcog = p("cog_height_m")
        self.L, self.lf, self.lr = L, lf, lr

        # ---- states ----------------------------------------------------------------------
        S = m.state
        self.pos = [S("x_W_m", "m", "chassis centre of gravity, world x"),
                    S("y_W_m", "m", "chassis centre of gravity, world y"),
                    S("z_W_m", "m", "chassis centre of gravity, world z (height above the road)", initial=hcog)]
        self.yaw = S("yaw_rad", "rad", "chassis yaw (ZYX Euler angle about world z)")
        self.pitch = S("pitch_rad", "rad", "chassis pitch (ZYX Euler angle, positive nose down)")
        self.roll = S("roll_rad", "rad", "chassis roll (ZYX Euler angle, positive right side down)")
        self.w_B = [S("wx_B_radps", "rad/s", "chassis roll rate, body x"),
                    S("wy_B_radps", "rad/s", "chassis pitch rate, body y"),
                    S("wz_B_radps", "rad/s", "chassis yaw rate, body z")]
        self.v_B = [S("vx_B_mps", "m/s", "chassis velocity, body x (forward)"),
                    S("vy_B_mps", "m/s", "chassis velocity, body y (left)"),
                    S("vz_B_mps", "m/s", "chassis velocity, body z (up)")]
        self.axle = {}
        for a in ("front", "rear"):
            self.axle[a] = dict(
                z=S(f"{a}_axle_heave_m", "m", f"{a} axle travel up relative to the chassis from the design position"),
                phi=S(f"{a}_axle_roll_rad", "rad", f"{a} axle roll relative to the chassis (about chassis x)"),
                zd=S(f"{a}_axle_heave_rate_mps", "m/s", f"{a} axle heave rate relative to the chassis"),
                phid=S(f"{a}_axle_roll_rate_radps", "rad/s", f"{a} axle roll rate relative to the chassis"))
        self.omega = {w: S(f"wheel_speed_{w}_radps", "rad/s", f"spin rate of the {WHEEL_NAMES[w]} wheel")
                      for w, _, _ in WHEELS}
        self.xe = {w: S(f"tire_defl_x_{w}_m", "m", f"longitudinal contact-patch deflection, {WHEEL_NAMES[w]} tire")
                   for w, _, _ in WHEELS}
        self.ye = {w: S(f"tire_defl_y_{w}_m", "m", f"lateral contact-patch deflection, {WHEEL_NAMES[w]} tire")
                   for w, _, _ in WHEELS}
        self.zb = {w: S(f"brake_bristle_{w}_rad", "rad", f"brake bristle deflection, {WHEEL_NAMES[w]} wheel")
                   for w, _, _ in WHEELS}
        self.delta = S("road_wheel_angle_rad", "rad", "mean road-wheel angle after the power-steering lag")

        # ---- inputs ----------------------------------------------------------------------
        I = m.input
        self.steer_in = I("steering_wheel_angle_rad", "rad", "steering-wheel angle, positive to the left")
        self.drive_in = {w: I(f"drive_torque_{w}_Nm", "N m", f"drive torque on the {WHEEL_NAMES[w]} wheel")
                         for w, _, _ in WHEELS}
        self.brake_in = {w: I(f"brake_torque_{w}_Nm", "N m", f"brake torque capacity at the {WHEEL_NAMES[w]} wheel (>= 0)")
                         for w, _, _ in WHEELS}

        # ---- chassis kinematics ------------------------------------------------------------
        let = m.let
        cr, sr = let("c_roll", sp.cos(self.roll)), let("s_roll", sp.sin(self.roll))
        cp, spi = let("c_pitch", sp.cos(self.pitch)), let("s_pitch", sp.sin(self.pitch))
        cy, sy = let("c_yaw", sp.cos(self.yaw)), let("s_yaw", sp.sin(self.yaw))
        self.R_WC = rot_z(cy, sy) * rot_y(cp, spi) * rot_x(cr, sr)
        self.trig = dict(cr=cr, sr=sr, cp=cp, sp=spi, cy=cy, sy=sy)
        gr, gb = p("road_grade_rad"), p("road_bank_rad")
        self.g_W = sp.Matrix([-self.g * sp.sin(gr), self.g * sp.cos(gr) * sp.sin(gb),
                              -self.g * sp.cos(gr) * sp.cos(gb)])

        tree = Tree(self.g_W, let=m.let)
        self.tree = tree
        I_c = sp.diag(p("chassis_ixx_kgm2"), p("chassis_iyy_kgm2"), p("chassis_izz_kgm2"))
        tree.add_floating_base("chassis", self.pos, self.R_WC, self.w_B + self.v_B, spatial_inertia(mc, [0, 0, 0], I_c))

        # ---- axles -------------------------------------------------------------------------
        I_a = sp.diag(p("axle_ixx_kgm2"), p("axle_iyy_kgm2"), p("axle_izz_kgm2"))
        self.geom = {}
        for a in ("front", "rear"):
            ax = self.axle[a]
            m_a = p(f"{a}_axle_mass_kg")
            h_rc = p(f"roll_centre_height_{a}_m")
            x_a = lf if a == "front" else -lr
            # static loads at the design position on flat ground: springs carry the sprung share,
            # tires the sprung share plus the axle
            if a == "front":
                sprung = mc * lr / L + (sprung_extra[0] * (lr + sprung_extra[1]) / L if sprung_extra else 0)
            else:
                sprung = mc * lf / L + (sprung_extra[0] * (lf - sprung_extra[1]) / L if sprung_extra else 0)
            f_spring = let(f"{a}_spring_static_N", sprung * self.g / 2, "N", "static load of one spring")
            f_tire = let(f"{a}_tire_static_N", (sprung + m_a) * self.g / 2, "N", "static load of one tire")
            r_design = p("tire_radius_m") - f_tire / p("tire_vertical_stiffness_npm")
            z_wc = r_design - h_rc  # wheel centre below the roll centre, axle coordinates
            c_phi = let(f"c_{a}_axle_roll", sp.cos(ax["phi"]))
            s_phi = let(f"s_{a}_axle_roll", sp.sin(ax["phi"]))
            tree.add_body(f"{a}_axle_slider", 0, "prismatic", "z", ax["z"], ax["zd"],
                          sp.zeros(6, 6), r_tree=[x_a, 0, h_rc - hcog])
            tree.add_body(f"{a}_axle", tree.index(f"{a}_axle_slider"), "revolute", "x", ax["phi"], ax["phid"],
                          spatial_inertia(m_a, [0, 0, z_wc], I_a), cs=(c_phi, s_phi))
            self.geom[a] = dict(x_a=x_a, h_rc=h_rc, z_wc=z_wc, f_spring=f_spring, f_tire=f_tire,
                                track=p(f"track_{a}_m"), c_phi=c_phi, s_phi=s_phi)
        self._suspension()
        self._steering()
        self._tires()

    # ------------------------------------------------------------------------------------------
    def _suspension(self):
        m, p, tree = self.m, self.m.p, self.tree
        k2 = p("spring_rate_quadratic_npm2")
        kb = p("bump_stop_rate_npm2")
        s2 = p("spring_track_m") / 2
        cc, kc = p("damper_compression_nspm"), p("damper_compression_degression_spm")
        ce, ke = p("damper_expansion_nspm"), p("damper_expansion_degression_spm")
        tc, tr = p("travel_compression_m"), p("travel_rebound_m")
        self.spring_force = {}
        struts = [(a, side, sgn) for a in ("front", "rear") for side, sgn in (("left", 1), ("right", -1))]
        d0 = {}
        for a in ("front", "rear"):
            k1, F0 = p(f"spring_rate_{a}_npm"), self.geom[a]["f_spring"]
            # static compression d0 from k1 d + k2 d^2 = F0 (stable root form)
            d0[a] = m.let(f"{a}_spring_preload_m", 2 * F0 / (k1 + sp.sqrt(k1**2 + 4 * k2 * F0)), "m",
                          "static spring compression at the design position")
        # the four struts alike: one vector computation (vmsimgen.model.LaneGroup)
        g = m.lanes("strut", [f"{a}_{side}" for a, side, _ in struts], [f"{a} {side}" for a, side, _ in struts])
        k1 = g.input("rate_npm", [p(f"spring_rate_{a}_npm") for a, _, _ in struts])
        preload = g.input("preload_m", [d0[a] for a, _, _ in struts])
        # compression from the design position, and its rate
        travel = g.input("travel_m", [self.axle[a]["z"] + sgn * s2 * self.geom[a]["s_phi"] for a, _, sgn in struts])
        travel_rate = g.input("travel_rate_mps", [self.axle[a]["zd"] + sgn * s2 * self.geom[a]["c_phi"] * self.axle[a]["phid"]
                                                  for a, _, sgn in struts])
        d = preload + travel
        spring = k1 * d + k2 * d * smooth.abs_(d, R(1, 10000))
        stops = kb * smooth.pos(travel - tc, R(1, 1000))**2 - kb * smooth.pos(-travel - tr, R(1, 1000))**2
        on = smooth.step(travel_rate, EPS_DAMPER_MPS)
        av = smooth.abs_(travel_rate, EPS_DAMPER_MPS)
        damper = travel_rate * (on * cc / (1 + kc * av) + (1 - on) * ce / (1 + ke * av))
        force = g.let("spring_{lane}_N", spring + stops + damper, "N",
                      "{lane_name} suspension force (spring, stops, damper), pushing chassis and axle apart")
        for i, (a, side, sgn) in enumerate(struts):
            ax, geo = self.axle[a], self.geom[a]
            tv, dd = g.lane(travel, i), d0[a] + g.lane(travel, i)
            self.potentials.append(p(f"spring_rate_{a}_npm") * dd**2 / 2 + k2 * smooth.abs_spring_integral(dd, R(1, 10000)) +
                                   kb * smooth.pos_sq_integral(tv - tc, R(1, 1000)) +
                                   kb * smooth.pos_sq_integral(-tv - tr, R(1, 1000)))
            F = g.lane(force, i)
            self.spring_force[(a, side)] = F
            # virtual work: -F d(travel)
            tree.apply_joint_force(ax["zd"], -F)
            tree.apply_joint_force(ax["phid"], -F * sgn * s2 * geo["c_phi"])

    def _steering(self):
        m, p = self.m, self.m.p
        dmax = p("max_road_wheel_angle_rad")
        cmd = sp.Max(-dmax, sp.Min(dmax, self.steer_in / p("steering_ratio")))
        m.der(self.delta, (cmd - self.delta) / p("steering_time_constant_s"))
        # as sin/cos: the generated code computes those with the states' other angles, four at a time
        t = m.let("tan_road_wheel", m.let("s_road_wheel", sp.sin(self.delta)) / m.let("c_road_wheel", sp.cos(self.delta)))
        L, half = self.L, p("kingpin_track_m") / 2
        # Ackermann: tan(d_in) = L / (R - t_k/2), tan(d_out) = L / (R + t_k/2), R = L / tan(d)
        self.tan_delta = {"fl": m.let("tan_steer_fl", L * t / (L - half * t)),
                          "fr": m.let("tan_steer_fr", L * t / (L + half * t)), "rl": 0, "rr": 0}

    def _tires(self):
        m, p, tree = self.m, self.m.p, self.tree
        r0 = p("tire_radius_m")
        rD = p("tire_rolling_radius_m")
        cz, dz = p("tire_vertical_stiffness_npm"), p("tire_vertical_damping_nspm")
        cx, cyy = p("tire_long_stiffness_npm"), p("tire_lat_stiffness_npm")
        dx0, dy0 = p("tire_long_damping_nspm"), p("tire_lat_damping_nspm")
        dlow, vlow = p("tire_standstill_damping_nspm"), p("tire_standstill_speed_mps")
        ks, ka = p("tire_slip_stiffness_per_load"), p("tire_cornering_stiffness_per_load")
        mu, frr = p("tire_friction_coefficient"), p("tire_rolling_resistance")
        vN = p("slip_speed_threshold_mps")
        theta = p("wheel_spin_inertia_kgm2")
        phis, taub = p("brake_presliding_angle_rad"), p("brake_damping_time_s")
        self.Fz, self.Fx, self.Fy, self.sx, self.sy = {}, {}, {}, {}, {}
        self.wheel_centre = {}
        kin = {}
        for w, a, sgn in WHEELS:
            g = self.geom[a]
            body = f"{a}_axle"
            pw = sp.Matrix([0, sgn * g["track"] / 2, g["z_wc"]])  # wheel centre, axle coordinates
            self.wheel_centre[w] = pw
            Mb = m.let(f"brake_capacity_{w}_Nm", sp.Min(p("brake_torque_max_Nm"), sp.Max(0, self.brake_in[w])), "N m",
                       "commanded brake torque within [0, brake_torque_max_Nm]")
            kin[w] = dict(body=body, pw=pw, R=tree.rotation_W(body), z=tree.position_W(body, [0, 0, 0])[2],
                          om=tree.angular_velocity_B(body), v=tree.velocity_B(body, [0, 0, 0]), Mb=Mb)
        # the four wheels alike: contact kinematics, tire, brake, spin and the force on the axle as
        # one vector computation (vmsimgen.model.LaneGroup); the axle's pose and twist are inputs
        g = m.lanes("tire", [w for w, _, _ in WHEELS], [WHEEL_NAMES[w] for w, _, _ in WHEELS])
        lane_in = lambda name, f: g.input(name, [f(w) for w, _, _ in WHEELS])
        R_WA = sp.Matrix(3, 3, lambda i, j: lane_in(f"R_W_axle_{i}{j}", lambda w: kin[w]["R"][i, j]))
        z_A = lane_in("axle_z_W_m", lambda w: kin[w]["z"])
        w_A = sp.Matrix([lane_in(f"axle_w{i}_radps", lambda w: kin[w]["om"][i]) for i in range(3)])
        v_A = sp.Matrix([lane_in(f"axle_v{i}_mps", lambda w: kin[w]["v"][i]) for i in range(3)])
        pw = sp.Matrix([0, lane_in("centre_y_m", lambda w: kin[w]["pw"][1]), lane_in("centre_z_m", lambda w: kin[w]["pw"][2])])
        tdw = lane_in("tan_steer", lambda w: self.tan_delta[w])
        h = g.let("wheel_height_{lane}_m", z_A + (R_WA[2, :] * pw)[0], "m", "{lane_name} wheel centre above the road")
        hdot = g.let("wheel_height_rate_{lane}_mps", (R_WA[2, :] * (v_A + w_A.cross(pw)))[0], "m/s")
        # contact point below the wheel centre, in axle coordinates, and its velocity
        pc = pw + R_WA.T * sp.Matrix([0, 0, -h])
        vc = R_WA * (v_A + w_A.cross(pc))
        # wheel heading projected on the road
        cdw = 1 / sp.sqrt(1 + tdw**2)
        sdw = tdw * cdw
        e = self.R_WC * sp.Matrix([cdw, sdw, 0])
        nrm = sp.sqrt(e[0]**2 + e[1]**2)
        ex, ey = e[0] / nrm, e[1] / nrm
        vx = g.let("contact_vx_{lane}_mps", vc[0] * ex + vc[1] * ey, "m/s", "contact point speed along the wheel")
        vy = g.let("contact_vy_{lane}_mps", -vc[0] * ey + vc[1] * ex, "m/s", "contact point speed to the wheel's left")
        om = lane_in("omega_radps", lambda w: self.omega[w])
        xe, ye = lane_in("defl_x_m", lambda w: self.xe[w]), lane_in("defl_y_m", lambda w: self.ye[w])
        zb, Mb = lane_in("bristle_rad", lambda w: self.zb[w]), lane_in("brake_Nm", lambda w: kin[w]["Mb"])
        drive = lane_in("drive_Nm", lambda w: self.drive_in[w])
        Fz = g.let("Fz_{lane}_N", smooth.pos(cz * (r0 - h) - dz * hdot, EPS_FZ_N), "N",
                   "{lane_name} wheel load (lift-off at 0)")
        # the paper's slip denominator max(|v|, |w r|, v_N), |slip| <= 1 when braking (also locked),
        # as sqrt(max(v^2, (w r)^2) + v_N^2): the same for |v| >> v_N, smooth, two square roots
        vr2 = (rD * om) ** 2
        vstar = g.let("slip_speed_{lane}_mps", sp.sqrt(smooth.max_(vx**2, vr2, EPS_SPEED_MPS**2) + vN**2),
                      "m/s", "slip denominator ~ max(|v|, r_D |w|, v_N)")
        vsx = vx - rD * om  # longitudinal slip velocity
        sx = g.let("slip_x_{lane}", -vsx / vstar, "1", "longitudinal slip (> 0 driving)")
        sy = g.let("slip_y_{lane}", -vy / vstar, "1", "lateral slip (~ -tan alpha)")
        F0x, F0y = ks * Fz * sx, ka * Fz * sy
        F0 = sp.sqrt(F0x**2 + F0y**2 + EPS_FORCE_N**2)
        rho = F0 / (mu * Fz + EPS_FORCE_N)
        # smooth saturation: the force F0 kappa = mu F_z rho / sqrt(1 + rho^2) tends to mu F_z
        kappa = g.let("friction_factor_{lane}", 1 / sp.sqrt(1 + rho**2), "1", "saturation of the linear force at mu F_z")
        Cx, Cy = kappa * ks * Fz, kappa * ka * Fz
        vv = (vx**2 + vy**2) / vlow**2
        dxx = dx0 + dlow / (1 + vv)
        dyy = dy0 + dlow / (1 + vv)
        xed = g.let("tire_defl_rate_x_{lane}_mps", (-vstar * cx * xe - Cx * vsx) / (vstar * dxx + Cx), "m/s")
        yed = g.let("tire_defl_rate_y_{lane}_mps", (-vstar * cyy * ye - Cy * vy) / (vstar * dyy + Cy), "m/s")
        Fx = g.let("Fx_{lane}_N", cx * xe + dxx * xed, "N", "{lane_name} tire force along the wheel heading")
        Fy = g.let("Fy_{lane}_N", cyy * ye + dyy * yed, "N", "{lane_name} tire force to the wheel's left")
        # wheel spin with drive, brake and rolling resistance
        zbd = g.let("brake_bristle_rate_{lane}_radps", om - smooth.abs_(om, EPS_BRISTLE_RADPS) * zb / phis, "rad/s")
        Tb = g.let("brake_acting_torque_{lane}_Nm", Mb / phis * (zb + taub * zbd), "N m",
                   "{lane_name} brake torque (against positive spin)")
        Trr = frr * Fz * rD * smooth.sign(om, EPS_ROLL_RADPS)
        spin = g.let("wheel_accel_{lane}_radps2", (drive - rD * Fx - Tb - Trr) / theta, "rad/s^2")
        # the tire force on the axle, in axle coordinates, as a force at its origin and a moment
        f_A = R_WA.T * sp.Matrix([Fx * ex - Fy * ey, Fx * ey + Fy * ex, Fz])
        n_A = pc.cross(f_A)
        f_lets = [g.let(f"tire_force_{a}_A_{{lane}}_N", f_A[i], "N") for i, a in enumerate("xyz")]
        n_lets = [g.let(f"tire_moment_{a}_A_{{lane}}_Nm", n_A[i], "N m") for i, a in enumerate("xyz")]
        for i, (w, a, sgn) in enumerate(WHEELS):
            L = lambda sym: g.lane(sym, i)
            m.der(self.xe[w], L(xed))
            m.der(self.ye[w], L(yed))
            self.potentials.append(smooth.pos_integral(cz * (r0 - L(h)), EPS_FZ_N) / cz)
            self.potentials.append(cx * self.xe[w]**2 / 2 + cyy * self.ye[w]**2 / 2)
            self.Fz[w], self.Fx[w], self.Fy[w], self.sx[w], self.sy[w] = L(Fz), L(Fx), L(Fy), L(sx), L(sy)
            tree.apply_force_B(kin[w]["body"], [0, 0, 0], [L(f) for f in f_lets], [L(n) for n in n_lets])
            m.der(self.zb[w], L(zbd))
            self.potentials.append(kin[w]["Mb"] / phis * self.zb[w]**2 / 2)
            m.der(self.omega[w], L(spin))

    # ------------------------------------------------------------------------------------------
    def finish(self):
        """Kinematic equations, the mechanics M u_dot = rhs of the whole tree, and the outputs."""
        m, t = self.m, self.trig
        R_WC = self.R_WC
        v_W = R_WC * sp.Matrix(self.v_B)
        for i in range(3):
            m.der(self.pos[i], v_W[i])
        p_, q_, r_ = self.w_B
        # ZYX Euler kinematics
        m.der(self.roll, p_ + (q_ * t["sr"] + r_ * t["cr"]) * t["sp"] / t["cp"])
        m.der(self.pitch, q_ * t["cr"] - r_ * t["sr"])
        yaw_rate = (q_ * t["sr"] + r_ * t["cr"]) / t["cp"]
        m.der(self.yaw, yaw_rate)
        for a in ("front", "rear"):
            ax = self.axle[a]
            m.der(ax["z"], ax["zd"])
            m.der(ax["phi"], ax["phid"])
        M, rhs = self.tree.equations()
        m.mechanics(M, rhs, self.tree.u_symbols())
        self._outputs(v_W, yaw_rate)

    def _outputs(self, v_W, yaw_rate):
        m, tree, O = self.m, self.tree, self.m.output
        for i, ax in enumerate("xyz"):
            O(f"chassis_{ax}_W_m", "m", f"chassis centre of gravity, world {ax}", self.pos[i])
        O("chassis_roll_rad", "rad", "chassis roll angle (positive right side down)", self.roll)
        O("chassis_pitch_rad", "rad", "chassis pitch angle (positive nose down)", self.pitch)
        O("chassis_yaw_rad", "rad", "chassis yaw angle", self.yaw)
        for i, ax in enumerate("xyz"):
            O(f"chassis_v{ax}_W_mps", "m/s", f"chassis velocity, world {ax}", v_W[i])
        for i, ax in enumerate("xyz"):
            O(f"chassis_v{ax}_B_mps", "m/s", f"chassis velocity, body {ax}", self.v_B[i])
        for i, ax in enumerate("xyz"):
            O(f"chassis_w{ax}_B_radps", "rad/s", f"chassis angular velocity, body {ax}", self.w_B[i])
        O("yaw_rate_radps", "rad/s", "yaw rate d(yaw)/dt", yaw_rate)
        w, v = sp.Matrix(self.w_B), sp.Matrix(self.v_B)
        acc = sp.Matrix([m.dot(s) for s in self.v_B]) + w.cross(v)
        for i, ax in enumerate("xyz"):
            O(f"chassis_a{ax}_B_mps2", "m/s^2", f"chassis acceleration of the centre of gravity, body {ax} (without gravity)",
              acc[i])
        for a in ("front", "rear"):
            O(f"{a}_axle_heave_m", "m", f"{a} axle travel up relative to the chassis", self.axle[a]["z"])
            O(f"{a}_axle_roll_rad", "rad", f"{a} axle roll relative to the chassis", self.axle[a]["phi"])
        for (a, side), F in self.spring_force.items():
            O(f"spring_force_{a}_{side}_N", "N", f"{a} {side} suspension force", F)
        for wh, a, _ in WHEELS:
            n = WHEEL_NAMES[wh]
            O(f"wheel_load_{wh}_N", "N", f"{n} wheel load F_z", self.Fz[wh])
            O(f"tire_force_x_{wh}_N", "N", f"{n} tire force along the wheel heading", self.Fx[wh])
            O(f"tire_force_y_{wh}_N", "N", f"{n} tire force to the wheel's left", self.Fy[wh])
            O(f"slip_x_{wh}", "1", f"{n} longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)", self.sx[wh])
            O(f"slip_y_{wh}", "1", f"{n} lateral slip -v_y/max(|v|, r_D |w|, v_N)", self.sy[wh])
            O(f"wheel_speed_{wh}_radps", "rad/s", f"{n} wheel spin rate", self.omega[wh])
            tdw = self.tan_delta[wh]
            O(f"road_wheel_angle_{wh}_rad", "rad", f"{n} road-wheel angle", sp.atan(tdw) if tdw != 0 else 0)
            P = tree.position_W(f"{a}_axle", self.wheel_centre[wh])
            Pc = tree.position_rel(f"{a}_axle", self.wheel_centre[wh], "chassis")
            for i, ax in enumerate("xyz"):
                O(f"wheel_centre_{wh}_{ax}_W_m", "m", f"{n} wheel centre, world {ax}", P[i])
            for i, ax in enumerate("xyz"):
                O(f"wheel_centre_{wh}_{ax}_C_m", "m", f"{n} wheel centre, chassis {ax} (from the centre of gravity)", Pc[i])
        total = sum(self.Fz.values())
        O("wheel_load_total_N", "N", "sum of the four wheel loads", total)
        left = self.Fz["fl"] + self.Fz["rl"]
        right = self.Fz["fr"] + self.Fz["rr"]
        O("load_transfer_ratio", "1", "lateral load transfer (F_left - F_right) / F_total; +-1 = a side lifts off (tipping)",
          (left - right) / total)
        sb = self.slew_bearing_C()
        Ps = tree.position_W("chassis", sb)
        for i, ax in enumerate("xyz"):
            O(f"slew_bearing_{ax}_W_m", "m", f"slew bearing centre, world {ax}", Ps[i])

    def wheel_spin_energy(self):
        return sum(self.m.p("wheel_spin_inertia_kgm2") * w**2 / 2 for w in self.omega.values())

    def energy_outputs(self):
        """Kinetic, potential and total mechanical energy (for conservation tests and power budgets)."""
        tree, O = self.tree, self.m.output
        kinetic = tree.kinetic_energy() + self.wheel_spin_energy()
        potential = tree.gravity_potential() + sum(self.potentials)
        O("energy_kinetic_J", "J", "kinetic energy of all bodies and the wheels' spin", kinetic)
        O("energy_potential_J", "J", "gravity potential (zero at the road) plus the elastic energy of springs, stops, "
          "tires and bristles", potential)
        O("energy_mechanical_J", "J", "kinetic + potential energy", kinetic + potential)

    def slew_bearing_C(self):
        p = self.m.p
        return sp.Matrix([p("slew_bearing_x_m"), p("slew_bearing_y_m"), p("slew_bearing_z_m")])


def build(repo):
    here = os.path.join(repo, "codegen_in", "vehicle")
    m = Model("vehicle",
              "Nonlinear 3D truck: chassis, two 2D axle suspensions, four wheels with a linear tire "
              "(paper: Das Modell des Fahrzeugs)",
              params_files=[os.path.join(here, "truck_12t.yaml")],
              source_files=["codegen_in/vehicle/model.py", "codegen_in/vehicle/truck_12t.yaml"],
              solver="ode4", step_s=0.0005)
    veh = Vehicle(m)
    # the manipulator's wrench on the chassis at the slew bearing, chassis coordinates
    F = [m.input(f"base_force_{a}_C_N", "N", f"force of the manipulator on the chassis at the slew bearing, chassis {a}")
         for a in "xyz"]
    Mo = [m.input(f"base_moment_{a}_C_Nm", "N m", f"moment of the manipulator on the chassis, chassis {a}")
          for a in "xyz"]
    veh.tree.apply_force_B("chassis", veh.slew_bearing_C(), F, Mo)
    veh.finish()
    veh.energy_outputs()
    return m
