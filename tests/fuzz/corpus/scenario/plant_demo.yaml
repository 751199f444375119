# The coupled plant (the truck with its 4-joint hydraulic arm) with the arm controller
# (discrete IK + valve control, 1 kHz), the truck parked on its brakes and the operator's joystick
# scripted: reach out, raise, slew left and back. Joystick axes follow hal/operator.h (0 reach,
# 1 height, 2 slew, 3 tool); the gains that turn them into tool-tip speeds are [A] assumptions.
# The arm controller's joint and pressure inputs and the plant's valve inputs connect by name.
scenario: plant_demo
description: parked truck, the arm driven through the arm controller by a scripted joystick
duration_s: 12
seed: 0

rates:
  plant: {hz: 2000, budget_us: 300}
  controller: {hz: 1000, budget_us: 100}   # the arm controller's sample time is 1 ms

model:
  - name: plant
    solver: baked                           # its generated ode4 at 0.5 ms
  - name: arm_controller
    inputs:
      cmd_reach_mps: {signal: operator.axis0, gain: 0.3}         # [A] full stick = 0.3 m/s
      cmd_height_mps: {signal: operator.axis1, gain: 0.3}        # [A]
      cmd_slew_radps: {signal: operator.axis2, gain: 0.15}       # [A]
      cmd_tool_pitch_radps: {signal: operator.axis3, gain: 0.2}  # [A]

operator:
  channels:
    brake: 1                                 # parked
    axis0: {script: [[0, 0], [1, 0], [1.5, 0.8], [3.5, 0.8], [4, 0]]}
    axis1: {script: [[0, 0], [4, 0], [4.5, 0.6], [6, 0.6], [6.5, 0]]}
    axis2: {script: [[0, 0], [7, 0], [7.5, 0.7], [9, 0.7], [9.5, -0.7], [11, -0.7], [11.5, 0]]}

controller:
  drive: {mode: pedals, max_brake_torque_Nm: 6000}

outputs:
  folder: out/plant_demo
  logs:
    - file: log.csv
      signals: [operator.axis*, joint_*_rad, valve_cmd_*, ik_scale, p_supply_Pa, chassis_roll_rad,
                chassis_pitch_rad, wheel_load_*]
      decimation: 20
