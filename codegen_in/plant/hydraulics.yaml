# Hydraulic supply and valves of the default machine (physics.md 2.1-2.6, 2.10).
model: plant
description: pump with electric motor, supply node with relief valve, four 4/3 proportional valves
parameters:
  # --- oil ----------------------------------------------------------------------------------------
  oil_bulk_modulus_Pa:
    value: 1.2e9
    unit: Pa
    range: "> 0"
    description: effective bulk modulus of oil, hoses and cylinder at high pressure
    source: "[S] forwarder loader model 1.2 GPa (physics.md 2.10); mobile machines 0.7-1.2 GPa [A]"
  oil_air_pressure_Pa:
    value: 5.0e5
    unit: Pa
    range: ">= 0"  # 0 = no entrained air
    description: pressure at which entrained air halves the effective bulk modulus (beta p / (p + this))
    source: "[A] a simple stand-in for the entrained-air law (physics.md 2.4); keeps pressures above zero"
  tank_pressure_Pa:
    value: 1.0e5
    unit: Pa
    range: ">= 0"
    description: tank (return) pressure
    source: "[S] Chrono 0.1 MPa (physics.md 2.6)"

  # --- pump, electric motor, relief ----------------------------------------------------------------
  pump_displacement_m3prad:
    value: 1.59e-5
    unit: m^3/rad
    range: "> 0"
    description: pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm
    source: "[A] physics.md 2.6 (60-120 L/min per function)"
  pump_volumetric_efficiency:
    value: 0.95
    unit: "1"
    range: "(0, 1]"
    description: volumetric efficiency of the pump
    source: "[A]"
  pump_pressure_setpoint_Pa:
    value: 2.0e7
    unit: Pa
    range: ">= 0"
    description: setpoint of the pressure-compensated pump (200 bar)
    source: "[A] physics.md 2.10: 200-250 bar"
  pump_regulator_band_Pa:
    value: 1.0e6
    unit: Pa
    range: "> 0"
    description: pressure band over which the pump's compensator goes from full to zero displacement
    source: "[A]"
  supply_volume_m3:
    value: 0.002
    unit: m^3
    range: "> 0"
    description: oil volume of the supply node (pump outlet, lines, valve block)
    source: "[A] physics.md 2.6: 1-5 L"
  supply_leakage_m3psPa:
    value: 1.0e-13
    unit: m^3/(s Pa)
    range: ">= 0"
    description: external leakage of the supply node
    source: "[A]"
  relief_pressure_Pa:
    value: 2.2e7
    unit: Pa
    range: ">= 0"
    description: cracking pressure of the relief valve (220 bar)
    source: "[A] physics.md 2.6 (forwarder 215 bar [S])"
  relief_conductance_m3psPa:
    value: 1.67e-9
    unit: m^3/(s Pa)
    range: ">= 0"  # 0 = no relief valve
    description: relief valve flow per pressure above cracking (full pump flow at +15 bar)
    source: "[D] 2.5e-3 m^3/s / 1.5e6 Pa"
  motor_nominal_speed_radps:
    value: 157.0
    unit: rad/s
    range: "> 0"
    description: nominal speed of the electric motor driving the pump (1500 rpm)
    source: "[A]"
  motor_time_constant_s:
    value: 0.15
    unit: s
    range: "> 0"
    description: first-order lag of the electric motor speed
    source: "[A] physics.md 2.6: 50-200 ms"

  # --- valves (4/3 closed centre, proportional) -----------------------------------------------------
  valve_time_constant_s:
    value: 0.03
    unit: s
    range: "> 0"
    description: first-order spool lag of the proportional valves
    source: "[A] physics.md 2.2: mobile proportional valves, 5-20 Hz"
  valve_flow_boom_m3ps:
    value: 1.667e-3
    unit: m^3/s
    range: "> 0"
    description: nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min)
    source: "[A] physics.md 2.3: 60-200 L/min per function"
  valve_flow_arm_m3ps:
    value: 1.667e-3
    unit: m^3/s
    range: "> 0"
    description: nominal flow of the arm valve (100 L/min at 35 bar)
    source: "[A]"
  valve_flow_tool_m3ps:
    value: 6.67e-4
    unit: m^3/s
    range: "> 0"
    description: nominal flow of the tool valve (40 L/min at 35 bar)
    source: "[A]"
  valve_flow_slew_m3ps:
    value: 6.67e-4
    unit: m^3/s
    range: "> 0"
    description: nominal flow of the slew valve (40 L/min at 35 bar)
    source: "[A]"
  valve_nominal_pressure_Pa:
    value: 3.5e6
    unit: Pa
    range: "> 0"
    description: pressure drop per edge at which the nominal flows are given (35 bar)
    source: "[S] Chrono and PATU data sheets (physics.md 2.3)"
  valve_laminar_pressure_Pa:
    value: 2.0e5
    unit: Pa
    range: "> 0"  # the regularised orifice is 0/0 at dp = 0 without it
    description: transition pressure of the regularised orifice Q = K x dp / (dp^2 + p_tr^2)^(1/4)
    source: "[S] Chrono 2 bar (physics.md 2.3); sets the stiffest pressure pole (physics.md 4.2)"
  valve_leak_opening:
    value: 1.0e-6
    unit: "1"
    range: "[0, 1]"  # a share of full opening
    description: centre leakage of a closed valve as a fraction of full opening, on every edge
    source: "[A] physics.md 2.5; a closed-centre spool with load-holding valves leaks little"
  valve_overlap:
    value: 0.05
    unit: "1"
    range: "[0, 1)"  # a share of the stroke; at 1 the valve never opens
    description: spool overlap (dead band) as a fraction of the stroke; the edges open beyond it
    source: "[A] closed-centre proportional valves have a few per cent overlap"

  # --- chambers and leakage ------------------------------------------------------------------------
  chamber_dead_volume_m3:
    value: 1.0e-3
    unit: m^3
    range: "> 0"
    description: dead volume of every chamber incl. its hose (V_A0, V_B0; never 0)
    source: "[A] physics.md 2.10: 0.2-0.3 L dead + hoses; physics.md 4.2 keep V_min >= 1 L"
  cylinder_internal_leakage_m3psPa:
    value: 1.0e-14
    unit: m^3/(s Pa)
    range: ">= 0"
    description: internal (across piston) leakage coefficient
    source: "[A] below physics.md 2.5's 1e-13-1e-12 (new seals); 1e-13 lets the stretched boom sink about 10 mrad per minute"
  cylinder_external_leakage_m3psPa:
    value: 1.0e-15
    unit: m^3/(s Pa)
    range: ">= 0"
    description: external (rod seal) leakage coefficient per chamber
    source: "[A]"
