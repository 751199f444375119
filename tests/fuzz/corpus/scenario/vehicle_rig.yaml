# The demo manoeuvre as a rig would run it: real time at 2 kHz with SCHED_FIFO, the loop pinned to
# CPU 1 and memory locked (each gives a warning, and the run goes on, where it is not permitted).
# `vmsim run scenarios/vehicle_rig.yaml --speed 0.5` watches it at half speed.
scenario: vehicle_rig
description: the vehicle_demo manoeuvre in real time with the rig's real-time settings
duration_s: 45
mode: realtime

realtime:
  speed: 1.0
  overrun: skip          # skip | catch_up | stop
  max_catchup: 4         # [ticks] catch_up only
  fifo_priority: 80
  cpu: 1
  lock_memory: true

rates:
  plant: {hz: 2000, budget_us: 250, priority: 10}
  controller: {hz: 1000, budget_us: 50}
  operator: {hz: 100, budget_us: 50}
  reference: 100
  log: {hz: 100, budget_us: 20}

model: {name: vehicle, solver: rk4}

operator:
  channels:
    steering_wheel_angle_rad: {script: [[0, 0], [14, 0], [17, 3.14159265], [23, 3.14159265], [26, 0]]}
    brake: {script: [[0, 0], [30, 0], [30.3, 1]]}

references:
  speed_mps: {script: [[0, 0], [2, 0], [12, 5], [30, 5], [30.01, 0]], unit: m/s}

controller:
  drive: {mode: speed, reference: speed_mps}

outputs:
  folder: out/vehicle_rig
  logs:
    - {file: log.csv, signals: "*", decimation: 20}
