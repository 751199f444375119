# vmsim ERT model config for the test fixture 'lag': reusable code (an RT_MODEL per instance).
name: lag
description: discrete first-order lag, tau 20 ms [A test value], Ts 1 ms
library: libert_lag.so
solver: discrete
base_step_s: 0.001
instance:
  create: lag                               # RT_MODEL_lag_T *lag(void), dynamic memory allocation
entry_points:
  initialize: {symbol: lag_initialize, args: [instance, inputs, outputs]}
  step: {symbol: lag_step, args: [instance, inputs, outputs]}
  terminate: {symbol: lag_terminate, args: [instance]}   # frees the instance
inputs:
  fields:
    - {name: u, signal: lag_u, unit: "1"}
outputs:
  fields:
    - {name: y, signal: lag_y, unit: "1"}
