# vmsim ERT model config for the test fixture 'mr': multitasking, model_step(int_T tid) for every rate.
name: mr_tid
description: integrator at 0.5 ms, sampled and counted at 5 ms
library: libert_mr.so
solver: discrete
base_step_s: 0.0005
entry_points:
  initialize: mr_initialize
  rates:
    - {period_s: 0.0005, step: {symbol: mr_step, args: [tid]}}
    - {period_s: 0.005, step: {symbol: mr_step, args: [tid]}}
  terminate: mr_terminate
inputs:
  symbol: rtU
  fields:
    - {name: Rate, signal: mr_rate_1ps, unit: 1/s}
outputs:
  symbol: rtY
  fields:
    - {name: Integral, signal: mr_integral, unit: "1", description: "integral of the rate, at 0.5 ms"}
    - {name: SlowIntegral, signal: mr_slow_integral, unit: "1", description: the integral sampled at 5 ms}
    - {name: SlowHits, type: int32, signal: mr_slow_hits, unit: "1", description: runs of the 5 ms rate}
    - {name: SlowTick, type: boolean, signal: mr_slow_tick, unit: "1"}
