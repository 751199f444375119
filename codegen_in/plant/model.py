"""The coupled plant: vehicle + hydraulic manipulator + hydraulics as ONE model with one state vector
and one consistent mass matrix of chassis, axles and arm (no coupling lagged by a step).

The arm's bodies hang on the vehicle's chassis in the same rigid-body tree, so its weight and
motion roll and pitch the chassis and the chassis' motion acts on the arm through the same mass
matrix; the hydraulic joint torques are generalised forces on the arm's joints, whose reaction
the tree puts on the chassis at the slew bearing.
"""

import os

import sympy as sp

from plant.arm import CYLINDERS, JOINTS, Manipulator, linkage, piston_areas
from plant.hydraulics import Hydraulics
from vehicle.model import Vehicle
from vmsimgen.model import Model


def holding_pressures(m, arm):
    """Chamber pressures that hold the initial pose against gravity with the chassis level."""
    p = m.p
    g = p("gravity_mps2")
    th = {}
    acc = 0
    for j in CYLINDERS:
        acc = acc + p(f"initial_{j}_rad")
        th[j] = acc
    L = {j: p(f"{j}_length_m") for j in CYLINDERS}
    com = {j: p(f"{j}_com_m") for j in CYLINDERS}
    mass = {j: p(f"{j}_mass_kg") for j in CYLINDERS}
    # horizontal positions in the arm plane, from the boom pivot
    x_joint = {"boom": 0, "arm": L["boom"] * sp.cos(th["boom"])}
    x_joint["tool"] = x_joint["arm"] + L["arm"] * sp.cos(th["arm"])
    x_com = {j: x_joint[j] + com[j] * sp.cos(th[j]) for j in CYLINDERS}
    pB0 = p("initial_rod_pressure_Pa")
    out = {"slew": (pB0, pB0)}
    order = list(CYLINDERS)
    for k, j in enumerate(order):
        torque = g * sum(mass[i] * (x_com[i] - x_joint[j]) for i in order[k:])
        _, r = linkage(p, j, sp.cos(p(f"initial_{j}_rad")), sp.sin(p(f"initial_{j}_rad")))
        A_A, A_B = piston_areas(p, j)
        out[j] = ((torque / r + pB0 * A_B) / A_A, pB0)
    return out


def build(repo):
    here = os.path.join(repo, "codegen_in")
    m = Model("plant",
              "Coupled plant: nonlinear truck, 4-joint hydraulic manipulator and its hydraulics in one state vector "
              "(paper: Das Modell des Fahrzeugs, Das Modell des hydraulischen Manipulators)",
              params_files=[os.path.join(here, "vehicle", "truck_12t.yaml"),
                            os.path.join(here, "plant", "arm_road_maintenance.yaml"),
                            os.path.join(here, "plant", "hydraulics.yaml")],
              source_files=["codegen_in/plant/model.py", "codegen_in/plant/arm.py", "codegen_in/plant/hydraulics.py",
                            "codegen_in/vehicle/model.py", "codegen_in/vehicle/truck_12t.yaml",
                            "codegen_in/plant/arm_road_maintenance.yaml", "codegen_in/plant/hydraulics.yaml"],
              solver="ode4", step_s=0.0005)
    m.index_set("joint", JOINTS)
    p = m.p
    arm_mass = sum(p(f"{j}_mass_kg") for j in ("slew",) + CYLINDERS)
    veh = Vehicle(m, sprung_extra=(arm_mass, p("slew_bearing_x_m")))
    arm = Manipulator(m, veh)
    hyd = Hydraulics(m, arm, holding_pressures(m, arm))
    arm.forces(hyd.pressures())
    # an external force on the tool tip (contact, a load), world frame
    F_tip = sp.Matrix([m.input(f"tool_force_{a}_W_N", "N", f"external force on the tool tip, world {a}") for a in "xyz"])
    veh.tree.apply_force_W("tool", arm.tip_B, F_tip)
    veh.finish()
    # exported for the cross-check with an independent rigid-body engine
    m.rigid_bias = veh.tree.bias(external=False)
    ud = [sp.Symbol(f"ud{i}", real=True) for i in range(len(veh.tree.u_symbols()))]
    m.rigid_wrench = ("slew", veh.tree.transmitted_wrench("slew", ud), ud)
    outputs(m, veh, arm, hyd)
    return m


def outputs(m, veh, arm, hyd):
    O, tree = m.output, veh.tree
    for j in JOINTS:
        O(f"joint_{j}_rad", "rad", f"{j} joint angle", arm.q[j])
    for j in JOINTS:
        O(f"joint_{j}_rate_radps", "rad/s", f"{j} joint rate", arm.qd[j])
    for j in JOINTS:
        O(f"joint_{j}_accel_radps2", "rad/s^2", f"{j} joint acceleration", m.dot(arm.qd[j]))
    for j in CYLINDERS:
        O(f"{j}_cyl_position_m", "m", f"{j} piston position from retracted", arm.cyl[j]["x"])
        O(f"{j}_cyl_velocity_mps", "m/s", f"{j} piston velocity", arm.cyl[j]["xd"])
        O(f"{j}_lever_m", "m", f"{j} cylinder lever arm dL/dphi", arm.cyl[j]["r"])
    for j in JOINTS:
        O(f"p_A_{j}_Pa", "Pa", f"{j} chamber A pressure", hyd.pA[j])
        O(f"p_B_{j}_Pa", "Pa", f"{j} chamber B pressure", hyd.pB[j])
        O(f"Q_A_{j}_m3ps", "m^3/s", f"{j} flow into chamber A", hyd.QA[j])
        O(f"Q_B_{j}_m3ps", "m^3/s", f"{j} flow into chamber B", hyd.QB[j])
        O(f"valve_{j}", "1", f"{j} valve spool position", hyd.u[j])
        O(f"hydraulic_power_{j}_W", "W", f"hydraulic power into the {j} actuator's ports, p_A Q_A + p_B Q_B",
          hyd.pA[j] * hyd.QA[j] + hyd.pB[j] * hyd.QB[j])
        O(f"{j}_actuator_force", "N or N m", f"{j}: p_A A_A - p_B A_B (N), slew: motor torque (N m)", arm.piston_force[j])
        O(f"{j}_joint_torque_Nm", "N m", f"{j}: total joint torque of hydraulics, friction and end stops",
          arm.torque[j])
    O("p_supply_Pa", "Pa", "supply pressure", hyd.pS)
    O("pump_flow_m3ps", "m^3/s", "pump delivery", hyd.Q_pump)
    O("relief_flow_m3ps", "m^3/s", "relief valve flow", hyd.Q_relief)
    O("pump_motor_speed_radps", "rad/s", "speed of the pump's electric motor", hyd.n)
    O("hydraulic_power_pump_W", "W", "hydraulic power delivered by the pump, p_S Q_pump", hyd.pS * hyd.Q_pump)
    # end effector: the tool tip, in the chassis (from its centre of gravity) and world frames
    tip_C = tree.position_rel("tool", arm.tip_B, "chassis")
    tip_W = tree.position_W("tool", arm.tip_B)
    v_W = tree.velocity_W("tool", arm.tip_B)
    for i, a in enumerate("xyz"):
        O(f"tool_tip_{a}_C_m", "m", f"tool tip, chassis {a} (from the chassis centre of gravity)", tip_C[i])
    for i, a in enumerate("xyz"):
        O(f"tool_tip_{a}_W_m", "m", f"tool tip, world {a}", tip_W[i])
    for i, a in enumerate("xyz"):
        O(f"tool_tip_v{a}_W_mps", "m/s", f"tool tip velocity, world {a}", v_W[i])
    tip_S = tree.position_rel("tool", arm.tip_B, "slew")
    O("tool_reach_m", "m", "tool tip distance from the slew axis in the arm plane", tip_S[0])
    O("tool_height_m", "m", "tool tip height above the slew bearing (slew frame z)", tip_S[2])
    O("tool_pitch_rad", "rad", "tool pitch in the arm plane, boom + arm + tool angles",
      arm.q["boom"] + arm.q["arm"] + arm.q["tool"])
    # the wrench of the arm on the chassis at the slew bearing, chassis coordinates
    f = tree.transmitted_wrench("slew", [m.dot(u) for u in tree.u_symbols()])
    c, s = arm.cs["slew"]
    Rz = sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    M_C = -(Rz * f[0:3, 0])
    F_C = -(Rz * f[3:6, 0])
    for i, a in enumerate("xyz"):
        O(f"base_force_{a}_C_N", "N", f"force of the arm on the chassis at the slew bearing, chassis {a}", F_C[i])
    for i, a in enumerate("xyz"):
        O(f"base_moment_{a}_C_Nm", "N m", f"moment of the arm on the chassis about the slew bearing, chassis {a}",
          M_C[i])
    # centre of gravity of the whole machine (tipping: compare with the wheel contact polygon)
    com = tree.centre_of_mass_W()
    for i, a in enumerate("xyz"):
        O(f"machine_com_{a}_W_m", "m", f"centre of gravity of the whole machine, world {a}", com[i])
    veh.energy_outputs()
