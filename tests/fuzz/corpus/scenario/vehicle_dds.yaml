# The truck driven from another PC over DDS: steering wheel and pedals come from rt/vmsim/operator_cmd
# (an operator station running `vmsim-dds send operator ...`, or any DDS program with the IDL of
# runtime/dds/idl), an external automation's steering and speed from rt/vmsim/automation_cmd land on
# automation.* for a controller that uses them, and the truck is published: rt/odom, rt/tf, rt/clock,
# the operator inputs, references, signals and the run status (docs/dds.md). Without a sender the
# inputs are neutral (stale) and the automation falls back to stop.
# Run: vmsim run scenarios/vehicle_dds.yaml --mode realtime
#      vmsim-dds send operator --loopback --domain 43 --throttle 0.3 --steering 1.0 --duration 20
#      vmsim echo odom --loopback --domain 43
scenario: vehicle_dds
description: the truck with steering and pedals from DDS, published on DDS (loopback, domain 43)
duration_s: 60
seed: 0
mode: realtime

rates:
  plant: {hz: 2000, budget_us: 250}
  controller: {hz: 1000, budget_us: 50}
  operator: 100
  publish: {hz: 100, budget_us: 100}

model:
  name: vehicle
  solver: {method: rk4, substeps: 1}

operator:
  sources:
    station: {kind: dds, domain: 43, loopback: true, deadline_s: 0.25}
  channels:
    steering_wheel_angle_rad: {source: station}
    throttle: {source: station}
    brake: {source: station}

controller:
  drive: {mode: pedals}

automation:
  mode: external
  domain: 43
  loopback: true
  deadline_s: 0.25
  fallback: stop

tasks:
  - kind: dds
    domain: 43
    loopback: true
    model: vehicle
    topics: [odom, tf, clock, operator_inputs, signals, status]
    signals: [automation.*, chassis_v*_B_mps, yaw_rate_radps, road_wheel_angle_*_rad]

outputs:
  folder: out/vehicle_dds
  logs:
    - {file: log.csv, signals: [operator.*, automation.*, chassis_*_W_m, chassis_yaw_rad], decimation: 20}
