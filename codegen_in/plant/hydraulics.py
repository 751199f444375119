"""Hydraulics: a pressure-compensated pump driven by an electric motor (speed state), a supply
node with a relief valve, and per actuator a 4/3 closed-centre proportional valve (first-order
spool) with regularised orifice flow, two chamber pressures with a pressure-dependent effective
bulk modulus and dead volumes, internal and external leakage. physics.md 2.1-2.6.

The paper: "the hydraulic states are oil pressure, oil flow and the state of the electric motors".
"""

import sympy as sp

from vmsimgen import smooth

R = sp.Rational
EPS_SPOOL = R(1, 10000)  # smoothing of the edges opening past the overlap, 1 = full stroke
EPS_P_PA = R(1000)  # smoothing of pressure kinks, Pa


def orifice(K, opening, dp, p_tr):
    """Regularised turbulent orifice Q = K x dp / (dp^2 + p_tr^2)^(1/4): sqrt-law for |dp| >> p_tr,
    laminar with slope K x / sqrt(p_tr) near 0 (physics.md 2.3)."""
    return K * opening * dp / (dp**2 + p_tr**2) ** R(1, 4)


class Hydraulics:
    ACTUATORS = ("slew", "boom", "arm", "tool")

    def __init__(self, m, arm, initial_pressures):
        """initial_pressures[j] = (p_A0, p_B0) expressions of the parameters (the holding pressures)."""
        self.m, self.arm = m, arm
        p = m.p
        S = m.state
        beta0, p_air = p("oil_bulk_modulus_Pa"), p("oil_air_pressure_Pa")
        pT = p("tank_pressure_Pa")
        p_tr = p("valve_laminar_pressure_Pa")
        dpN = p("valve_nominal_pressure_Pa")
        leak = p("valve_leak_opening")
        overlap = p("valve_overlap")
        V0 = p("chamber_dead_volume_m3")
        C_li, C_le = p("cylinder_internal_leakage_m3psPa"), p("cylinder_external_leakage_m3psPa")

        def beta(pr):
            # effective bulk modulus falls at low pressure (entrained air); stays > 0 so p stays >= ~0
            P = smooth.pos(pr, EPS_P_PA)
            return beta0 * P / (P + p_air)

        self.n = S("pump_motor_speed_radps", "rad/s", "speed of the electric motor driving the pump",
                   initial=p("motor_nominal_speed_radps"))
        self.pS = S("p_supply_Pa", "Pa", "supply pressure (pump outlet)", initial=p("pump_pressure_setpoint_Pa"))
        self.motor_cmd = m.input("pump_motor_speed_cmd_radps", "rad/s", "speed command of the pump's electric motor",
                                 default=157.0)
        m.der(self.n, (self.motor_cmd - self.n) / p("motor_time_constant_s"))

        self.u, self.pA, self.pB, self.QA, self.QB = {}, {}, {}, {}, {}
        self.valve_cmd = {}
        vol = {}  # chamber volumes and displacement flows per actuator
        for j in self.ACTUATORS:
            self.valve_cmd[j] = m.input(f"valve_cmd_{j}", "1",
                                        f"{j} valve command, -1..1 (+ extends the cylinder / slews left)")
            u = S(f"valve_{j}", "1", f"{j} valve spool position, -1..1")
            pA = S(f"p_A_{j}_Pa", "Pa", f"{j} chamber A pressure (piston side / slew left port)",
                   initial=initial_pressures[j][0])
            pB = S(f"p_B_{j}_Pa", "Pa", f"{j} chamber B pressure (rod side / slew right port)",
                   initial=initial_pressures[j][1])
            cmd = sp.Max(-1, sp.Min(1, self.valve_cmd[j]))
            m.der(u, (cmd - u) / p("valve_time_constant_s"))
            if j == "slew":
                Dg = arm.slew_motor_volume()
                qd = arm.qd["slew"]
                vol[j] = (V0, V0, Dg * qd, -Dg * qd)  # motor swallows from A when slewing left
            else:
                c = arm.cyl[j]
                vol[j] = (V0 + c["A_A"] * c["x"], V0 + c["A_B"] * (c["stroke"] - c["x"]), c["A_A"] * c["xd"],
                          -c["A_B"] * c["xd"])
            self.u[j], self.pA[j], self.pB[j] = u, pA, pB

        # the four valves and their chambers alike: one vector computation (vmsimgen.model.LaneGroup)
        g = m.lanes("valve", self.ACTUATORS)
        lane_in = lambda name, f: g.input(name, [f(j) for j in self.ACTUATORS])
        u, pA, pB = lane_in("spool", self.u.get), lane_in("p_A_Pa", self.pA.get), lane_in("p_B_Pa", self.pB.get)
        K = lane_in("K", lambda j: p(f"valve_flow_{j}_m3ps") / sp.sqrt(dpN))
        VA, VB = lane_in("V_A_m3", lambda j: vol[j][0]), lane_in("V_B_m3", lambda j: vol[j][1])
        dispA, dispB = lane_in("disp_A_m3ps", lambda j: vol[j][2]), lane_in("disp_B_m3ps", lambda j: vol[j][3])
        # the edges open beyond the overlap; closed, only the centre leakage remains
        o_plus = smooth.pos(u - overlap, EPS_SPOOL) + leak
        o_minus = smooth.pos(-u - overlap, EPS_SPOOL) + leak
        Q_PA = orifice(K, o_plus, self.pS - pA, p_tr)
        Q_AT = orifice(K, o_minus, pA - pT, p_tr)
        Q_PB = orifice(K, o_minus, self.pS - pB, p_tr)
        Q_BT = orifice(K, o_plus, pB - pT, p_tr)
        QA = g.let("Q_A_{lane}_m3ps", Q_PA - Q_AT, "m^3/s", "{lane}: flow into chamber A")
        QB = g.let("Q_B_{lane}_m3ps", Q_PB - Q_BT, "m^3/s", "{lane}: flow into chamber B")
        QP = g.let("supply_flow_{lane}_m3ps", Q_PA + Q_PB, "m^3/s", "{lane}: flow from the supply")
        Q_li = C_li * (pA - pB)
        dpA = g.let("p_A_rate_{lane}_Paps", beta(pA) / VA * (QA - dispA - Q_li - C_le * pA), "Pa/s")
        dpB = g.let("p_B_rate_{lane}_Paps", beta(pB) / VB * (QB - dispB + Q_li - C_le * pB), "Pa/s")
        supply_draw = 0
        for i, j in enumerate(self.ACTUATORS):
            m.der(self.pA[j], g.lane(dpA, i))
            m.der(self.pB[j], g.lane(dpB, i))
            self.QA[j], self.QB[j] = g.lane(QA, i), g.lane(QB, i)
            supply_draw += g.lane(QP, i)

        # pressure-compensated pump: full displacement below the set point, none above set point + band
        x = (p("pump_pressure_setpoint_Pa") + p("pump_regulator_band_Pa") - self.pS) / p("pump_regulator_band_Pa")
        frac = smooth.pos(x, R(1, 100)) - smooth.pos(x - 1, R(1, 100))
        self.Q_pump = m.let("pump_flow_m3ps", p("pump_displacement_m3prad") * p("pump_volumetric_efficiency") *
                            self.n * frac, "m^3/s", "pump delivery")
        self.Q_relief = m.let("relief_flow_m3ps", p("relief_conductance_m3psPa") *
                              smooth.pos(self.pS - p("relief_pressure_Pa"), EPS_P_PA), "m^3/s", "relief valve flow")
        self.Q_draw = m.let("supply_draw_m3ps", supply_draw, "m^3/s", "flow into the valves from the supply")
        m.der(self.pS, beta(self.pS) / p("supply_volume_m3") *
              (self.Q_pump - self.Q_draw - self.Q_relief - p("supply_leakage_m3psPa") * self.pS))

    def pressures(self):
        return {j: (self.pA[j], self.pB[j]) for j in self.ACTUATORS}
