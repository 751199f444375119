# The truck driven from the rig: a steering wheel with force feedback and its pedals (the rig file
# scenarios/rig/g29_wheel.yaml) drive it through the drive controller, in real time at 2 kHz with
# the rig PC's settings (SCHED_FIFO, the loop on CPU 1, memory locked: each gives a warning, and
# the run goes on, where it is not permitted). The wheel feels the centring spring and damper of
# the rig file's steering_feel. Without the wheel the inputs are neutral (the truck stands) and the
# run reports the fault; the wheel is taken up when it is plugged in.
#   vmsim devices check scenarios/rig/g29_wheel.yaml
#   vmsim run scenarios/rig_truck.yaml                  # one minute; --duration 600 for ten
scenario: rig_truck
description: the truck driven from the rig's steering wheel and pedals, in real time
duration_s: 60
mode: realtime

realtime:
  speed: 1.0
  overrun: skip
  fifo_priority: 80
  cpu: 1
  lock_memory: true

rates:
  plant: {hz: 2000, budget_us: 250, priority: 10}
  controller: {hz: 1000, budget_us: 50}
  operator: {hz: 500, budget_us: 50}     # the wheel's feel at 500 Hz, as fast as it takes a force
  log: {hz: 100, budget_us: 20}

model: {name: vehicle, solver: rk4}

operator:
  sources:
    rig: {kind: rig, config: rig/g29_wheel.yaml}   # relative to this file
  channels:
    steering_wheel_angle_rad: {source: rig}
    throttle: {source: rig}
    brake: {source: rig}

controller:
  drive: {mode: pedals, max_drive_torque_Nm: 6000, max_brake_torque_Nm: 4000}

outputs:
  folder: out/rig_truck
  logs:
    - file: log.csv
      signals: [operator.*, cmd.*, chassis_x_W_m, chassis_y_W_m, chassis_yaw_rad, chassis_vx_B_mps,
                chassis_roll_rad, road_wheel_angle_*_rad]
      decimation: 20                     # 100 Hz
