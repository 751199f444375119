# Open-loop driving on the pedals: a scripted slalom on the steering wheel with a little seeded
# noise (a stand-in for a human hand), throttle and brake pedals mapped to wheel torques by the
# drive controller. Records the operator channels so the
# drive can be replayed (scenarios/vehicle_replay.yaml replays such a recording).
scenario: vehicle_pedals
description: pedal driving with a scripted, slightly noisy slalom; records the operator inputs
duration_s: 20
seed: 2024

model:
  name: vehicle
  solver: {method: rk3, substeps: 1}   # RK3 is stable for the vehicle at 2 kHz (README, Solvers)

operator:
  channels:
    steering_wheel_angle_rad:
      script: [[0, 0], [6, 0], [8, 1.5], [10, -1.5], [12, 1.5], [14, -1.5], [16, 0]]
      interpolate: linear
      noise_std: 0.01              # [rad]
    throttle: {script: [[0, 0], [1, 0.35], [15, 0.35], [15.5, 0]], interpolate: linear}
    brake: {script: [[0, 0], [16, 0], [16.5, 0.6]], interpolate: linear}

controller:
  drive: {mode: pedals, max_drive_torque_Nm: 6000, max_brake_torque_Nm: 4000}

outputs:
  folder: out/vehicle_pedals
  logs:
    - {file: log.csv, signals: [operator.*, cmd.*, chassis_*, wheel_load_*], decimation: 20}
    - file: operator.csv             # replayable: `kind: replay, file: .../operator.csv`
      signals: [operator.steering_wheel_angle_rad, operator.throttle, operator.brake, operator.valid]
      decimation: 100                # 20 Hz
