# The viewer test's simulation (tests/viewer/screenshot_test.sh): scenarios/plant_demo.yaml's arm
# motion, repeated, with DDS publishing on a test domain over loopback. @DOMAIN@ is replaced.
scenario: viewer_test
description: the arm driven by a scripted joystick, published on DDS for the viewer test
duration_s: 600
seed: 0

rates:
  plant: {hz: 2000, budget_us: 300}
  controller: {hz: 1000, budget_us: 100}

model:
  - name: plant
    solver: baked
  - name: arm_controller
    inputs:
      cmd_reach_mps: {signal: operator.axis0, gain: 0.3}         # [A] as plant_demo
      cmd_height_mps: {signal: operator.axis1, gain: 0.3}        # [A]
      cmd_slew_radps: {signal: operator.axis2, gain: 0.15}       # [A]
      cmd_tool_pitch_radps: {signal: operator.axis3, gain: 0.2}  # [A]

operator:
  channels:
    brake: 1
    axis0: {script: [[0, 0], [0.5, 0.8], [2.5, 0.8], [3, -0.6], [5, -0.6], [5.5, 0]]}
    axis1: {script: [[0, 0], [1, 0.6], [2.5, 0.6], [3, -0.5], [4.5, -0.5], [5, 0]]}
    axis2: {script: [[0, 0], [0.5, 0.7], [2, 0.7], [2.5, -0.7], [4, -0.7], [4.5, 0]]}

controller:
  drive: {mode: pedals, max_brake_torque_Nm: 6000}

tasks:
  # The shared-control road task, for the road's signals and an obstacle in view (the truck stands
  # with its rear axle near s = 0; the check counts the obstacle's red pixels).
  - kind: road
    obstacles:
      - {at_m: 9, lateral_m: -3, radius_m: 0.6}
  - kind: dds
    domain: @DOMAIN@
    loopback: true
    signals: [rate_ref_*, road.*, err.*, obstacle.*]

outputs:
  folder: out/viewer_test
