# The vehicle manoeuvre of `vmsim maneuver` as a scenario: stand 2 s, accelerate to 5 m/s, a gentle
# left curve (steering wheel 180 deg), brake to a stop. The speed profile is a reference that the
# drive controller (PI, 1 kHz) tracks; steering and brake pedal are scripted operator channels.
scenario: vehicle_demo
description: stand, accelerate to 5 m/s, left curve, brake (the `vmsim maneuver` manoeuvre)
duration_s: 45
seed: 1
mode: sil

# The one rate table: Hz (a divisor of base_rate_hz) or {hz, budget_us, priority}.
base_rate_hz: 2000
rates:
  plant: {hz: 2000, budget_us: 250}
  controller: {hz: 1000, budget_us: 50}
  operator: 100
  reference: 100
  log: 100

model:
  name: vehicle
  solver: {method: rk4, substeps: 1}   # or `solver: baked` for the model's own ode4 at 0.5 ms

operator:
  channels:
    steering_wheel_angle_rad:
      script: [[0, 0], [14, 0], [17, 3.14159265], [23, 3.14159265], [26, 0]]
      interpolate: linear
    throttle: 0
    # the brake builds up over 0.3 s, as in an air brake [A]
    brake: {script: [[0, 0], [30, 0], [30.3, 1]], interpolate: linear}

references:
  speed_mps: {script: [[0, 0], [2, 0], [12, 5], [30, 5], [30.01, 0]], unit: m/s}

controller:
  drive:
    mode: speed
    reference: speed_mps
    kp_Nm_per_mps: 4000
    ki_Nm_per_m: 800
    max_drive_torque_Nm: 6000
    min_drive_torque_Nm: -3000
    max_brake_torque_Nm: 4000     # per wheel at full pedal
    driven_axles: rear

automation: {mode: none}

outputs:
  folder: out/vehicle_demo
  logs:
    - file: log.csv
      signals: [operator.*, ref.*, cmd.*, chassis_x_W_m, chassis_y_W_m, chassis_vx_B_mps, chassis_ay_B_mps2,
                chassis_roll_rad, chassis_pitch_rad, chassis_yaw_rad, wheel_load_*, slip_x_*]
      decimation: 20            # base ticks per row: 100 Hz
