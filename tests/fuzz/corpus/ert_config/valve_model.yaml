# vmsim ERT model config for the test fixture 'valve': a non-inlined S-function and a customized
# step function, discrete at 10 ms (100 Hz).
name: valve
description: proportional valve, spool lag and orifice flow (S-function sfun_orifice) [A test values]
library: libert_valve.so
solver: discrete
base_step_s: 0.01
entry_points:
  initialize: valve_initialize
  step:
    symbol: valve_flow
    args: [in.pressure_drop_Pa, in.opening_cmd, out.opening, out.sfun_time_s]
    returns: out.flow_m3ps
  terminate: valve_terminate
inputs:
  fields:
    - {name: pressure_drop_Pa, unit: Pa}
    - {name: opening_cmd, unit: "1"}
outputs:
  fields:
    - {name: flow_m3ps, unit: m^3/s}
    - {name: opening, unit: "1"}
    - {name: sfun_time_s, unit: s, description: the time the S-function saw (ssGetT)}
