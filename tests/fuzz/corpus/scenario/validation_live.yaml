# The validation scenario (scenarios/validation.yaml) published on DDS, to watch it live in the
# viewer: the same machine, road, simulated human and automation, with a `dds` task added (loopback,
# domain 44). Everything else must stay as in validation.yaml (tests/golden/golden.py checks that
# the two files differ only in the `dds` task, the name, the description and the output folder,
# and that this one's log equals validation.yaml's).
# Run: vmsim run scenarios/validation_live.yaml --mode realtime, and in another terminal
#      vmsim-viewer --loopback --domain 44
scenario: validation_live
description: the validation scenario [R] published on DDS for the viewer (loopback, domain 44)
duration_s: 120
seed: 1

rates:
  plant: {hz: 2000, budget_us: 300}
  controller: {hz: 1000, budget_us: 100}

model:
  - name: plant
    solver: baked
    params:
      initial_slew_rad: -1.15         # [A] arm ahead-sideways (24 deg forward of lateral), over the verge:
                                      #     stretching it moves mass forward too (the paper's pitch)
      initial_arm_rad: -1.3           # [A] reach 6.5 m, so the truck rolls as far as with the arm sideways
  - name: arm_controller
    inputs:
      cmd_reach_mps: {signal: operator.axis0, gain: 0.3}         # [A] full stick = 0.3 m/s
      cmd_height_mps: {signal: operator.axis1, gain: 0.3}        # [A]
      cmd_slew_radps: {signal: operator.axis2, gain: 0.15}       # [A]
      cmd_tool_pitch_radps: {signal: operator.axis3, gain: 0.2}  # [A]

operator:
  sources:
    human:
      kind: human
      # The linear game (shared-control.md §1.3-1.4, all [R]); the automation reads the same one.
      game: &game
        speed_mps: 1.0
        wheelbase_m: 4.5               # the plant's wheelbase
        ee_ahead_m: 5.7                # tool tip ahead of the rear axle in the initial pose
        human: {q_ee: 10, r_hh: 4, r_ha: 0}
        non_cooperative: {q_v: 25, q_psi: 5, q_delta: 1, r_aa: 10}
        cooperative: {q_v: 5, q_psi: 5, q_delta: 1, q_ee: 200, r_aa: 10}
      delay_s: 0.2                     # [A] reaction delay (shared-control.md §5: 0.15-0.3 s)
      lag_s: 0.1                       # [A] neuromuscular lag
      motor_noise_mps: 0.005           # [A]
      observation_noise_m: 0.005       # [A]
      max_speed_mps: 0.25              # [R] |u_h| limit
      reach_speed_mps: 0.3             # the axis0 gain above
      dead_band: 0.02                  # [A]
      reach_min_m: 4.0                 # [A] working range the operator keeps the arm in:
      reach_max_m: 7.4                 #     0.3 + 0.5 m more lateral reach than the start (6.52 + 0.8 / sin 1.15),
                                       #     the jump is 1 m
  channels:
    axis0: {source: human}
    axis1: {source: human}
    axis2: {source: human}
    axis3: {source: human}

controller:
  drive: {mode: automation}

automation:
  mode: cooperative
  game: *game
  speed_mps: 1.0

tasks:
  - kind: road
    preview_m: 1                       # [A] the operator acts on the verge 1 m ahead of the head
    shape: {curve_start_m: 60, clothoid_m: 10, arc_m: 30, radius_m: 100}
    vehicle_reference:
      steps: [{at_m: 20, width_m: 10, amplitude_m: 0.3}]
    ee_reference:
      base_m: -5.95                    # the tool tip's lateral offset in the initial pose
      steps: [{at_m: 45, width_m: 0.5, amplitude_m: -1.0}, {at_m: 95, width_m: 5, amplitude_m: 1.0}]
    # What the verge's jump goes around, for the viewer only (it changes nothing in the run): 0.6 m
    # wide (e.g. a hedge [A]), on the old verge line, from just after the jump out to where the
    # way back starts [A].
    obstacles:
      - {at_m: 45.5, length_m: 47, lateral_m: -5.95, radius_m: 0.3}
  - kind: dds                          # what the viewer shows (docs/viewer.md)
    domain: 44
    loopback: true                     # unicast on 127.0.0.1, shared memory off
    signals: [rate_ref_*, automation.*, road.*, err.*, obstacle.*]

outputs:
  folder: out/validation_live
  logs:
    - file: log.csv
      signals: [road.*, ref.*, err.*, automation.*, operator.axis0, operator.valid, chassis_x_W_m,
                chassis_y_W_m, chassis_yaw_rad, chassis_roll_rad, chassis_pitch_rad, chassis_vx_B_mps,
                tool_tip_x_W_m, tool_tip_y_W_m, tool_reach_m, joint_*_rate_radps, rate_ref_*_radps,
                joint_slew_rad, p_A_arm_Pa, p_B_arm_Pa, Q_A_arm_m3ps, Q_B_arm_m3ps, arm_cyl_velocity_mps,
                road_wheel_angle_fl_rad, base_moment_y_C_Nm]
      decimation: 20
