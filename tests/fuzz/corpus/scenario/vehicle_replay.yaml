# Replays a recorded operator-input log: the steering wheel and pedals of a vehicle_pedals run,
# recorded at 20 Hz into scenarios/recordings/ (regenerate with
# `vmsim run scenarios/vehicle_pedals.yaml && cp out/vehicle_pedals/operator.csv scenarios/recordings/vehicle_pedals_operator.csv`).
scenario: vehicle_replay
description: the vehicle driven by a recorded operator log
duration_s: 20
seed: 0

model: {name: vehicle, solver: {method: rk3, substeps: 1}}

operator:
  sources:
    recording: {kind: replay, file: recordings/vehicle_pedals_operator.csv}   # relative to this file
  channels:
    steering_wheel_angle_rad: {source: recording}
    throttle: {source: recording}
    brake: {source: recording}

controller:
  drive: {mode: pedals, max_drive_torque_Nm: 6000, max_brake_torque_Nm: 4000}

outputs:
  folder: out/vehicle_replay
  logs:
    - {file: log.csv, signals: [operator.*, cmd.*, chassis_*], decimation: 20}
