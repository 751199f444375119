# The parked truck with its arm (as plant_demo), published on DDS: ROS 2 topics (rt/joint_states,
# rt/odom, rt/tf, rt/clock) and vmsim's own (hydraulics, operator inputs, references, signals,
# status, the transient-local description). docs/dds.md lists the topics and these keys.
# Run: vmsim run scenarios/plant_dds.yaml --mode realtime, and in another terminal
#      vmsim echo joint_states --loopback --domain 42
scenario: plant_dds
description: parked truck, scripted joystick, everything published on DDS (loopback, domain 42)
duration_s: 12
seed: 0

rates:
  plant: {hz: 2000, budget_us: 300}
  controller: {hz: 1000, budget_us: 100}
  publish: {hz: 100, budget_us: 100}

model:
  - name: plant
    solver: baked
  - name: arm_controller
    inputs:
      cmd_reach_mps: {signal: operator.axis0, gain: 0.3}         # [A] full stick = 0.3 m/s
      cmd_height_mps: {signal: operator.axis1, gain: 0.3}        # [A]
      cmd_slew_radps: {signal: operator.axis2, gain: 0.15}       # [A]
      cmd_tool_pitch_radps: {signal: operator.axis3, gain: 0.2}  # [A]

operator:
  channels:
    brake: 1
    axis0: {script: [[0, 0], [1, 0], [1.5, 0.8], [3.5, 0.8], [4, 0]]}
    axis1: {script: [[0, 0], [4, 0], [4.5, 0.6], [6, 0.6], [6.5, 0]]}
    axis2: {script: [[0, 0], [7, 0], [7.5, 0.7], [9, 0.7], [9.5, -0.7], [11, -0.7], [11.5, 0]]}

controller:
  drive: {mode: pedals, max_brake_torque_Nm: 6000}

tasks:
  - kind: dds
    domain: 42
    loopback: true                 # unicast on 127.0.0.1, shared memory off
    rate: 100                      # Hz, up to 500
    signals: [joint_*_rad, tool_tip_*_W_m, valve_cmd_*, ik_scale]
    references: [ref.*]

outputs:
  folder: out/plant_dds
  logs:
    - file: log.csv
      signals: [joint_*_rad, tool_tip_*_W_m]
      decimation: 20
