# Shared control on the rig: the operator works the arm with a joystick (the rig file
# scenarios/rig/gamepad.yaml) through the arm controller's IK, while the cooperative automation
# steers and drives the truck along the validation scenario's road (scenarios/validation.yaml,
# whose simulated human is replaced here by the person at the joystick). The road, its references
# and the weights are that scenario's reconstruction [R]; the joystick's gains are [A]. Real time
# with the rig PC's settings; without the joystick its inputs are neutral (the arm holds still, the
# automation still drives) and the run reports the fault.
#   vmsim devices check scenarios/rig/gamepad.yaml
#   vmsim run scenarios/rig_arm.yaml                    # --duration 125 for the whole road
#   vmsim run scenarios/rig_arm.yaml --set automation.mode=non-cooperative
scenario: rig_arm
description: the arm worked from the rig's joystick while the cooperative automation drives
duration_s: 40
seed: 1
mode: realtime

realtime:
  speed: 1.0
  overrun: skip
  fifo_priority: 80
  cpu: 1
  lock_memory: true

rates:
  plant: {hz: 2000, budget_us: 300}
  controller: {hz: 1000, budget_us: 100}
  operator: {hz: 500, budget_us: 50}

model:
  - name: plant
    solver: baked
    params:
      initial_slew_rad: -1.15         # [A] the validation scenario's pose: arm ahead-sideways
      initial_arm_rad: -1.3           # [A] reach 6.5 m
  - name: arm_controller
    inputs:
      cmd_reach_mps: {signal: operator.axis0, gain: 0.3}         # [A] full stick = 0.3 m/s
      cmd_height_mps: {signal: operator.axis1, gain: 0.3}        # [A]
      cmd_slew_radps: {signal: operator.axis2, gain: 0.15}       # [A]
      cmd_tool_pitch_radps: {signal: operator.axis3, gain: 0.2}  # [A]

operator:
  sources:
    rig: {kind: rig, config: rig/gamepad.yaml}   # relative to this file
  channels:
    axis0: {source: rig}
    axis1: {source: rig}
    axis2: {source: rig}
    axis3: {source: rig}

controller:
  drive: {mode: automation}

automation:
  mode: cooperative
  speed_mps: 1.0
  game:                               # the validation scenario's linear game [R]
    speed_mps: 1.0
    wheelbase_m: 4.5
    ee_ahead_m: 5.7
    human: {q_ee: 10, r_hh: 4, r_ha: 0}
    non_cooperative: {q_v: 25, q_psi: 5, q_delta: 1, r_aa: 10}
    cooperative: {q_v: 5, q_psi: 5, q_delta: 1, q_ee: 200, r_aa: 10}

tasks:
  - kind: road
    preview_m: 1
    shape: {curve_start_m: 60, clothoid_m: 10, arc_m: 30, radius_m: 100}
    vehicle_reference:
      steps: [{at_m: 20, width_m: 10, amplitude_m: 0.3}]
    ee_reference:
      base_m: -5.95                   # the tool tip's lateral offset in the initial pose
      steps: [{at_m: 45, width_m: 0.5, amplitude_m: -1.0}, {at_m: 95, width_m: 5, amplitude_m: 1.0}]

outputs:
  folder: out/rig_arm
  logs:
    - file: log.csv
      signals: [operator.*, road.*, ref.*, err.*, automation.*, chassis_x_W_m, chassis_y_W_m, chassis_yaw_rad,
                chassis_roll_rad, tool_tip_x_W_m, tool_tip_y_W_m, tool_reach_m, joint_*_rad, joint_*_rate_radps]
      decimation: 20                  # 100 Hz
