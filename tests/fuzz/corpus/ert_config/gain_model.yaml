# vmsim ERT model config for the test fixture 'gain': a custom step prototype (function prototype
# control) real_T gain_custom(real_T arg_u, int32_T arg_mode, real_T *arg_y_delayed).
name: gain
description: signed gain 3 saturated at +-10, with a unit delay, Ts 0.5 ms
library: libert_gain.so
solver: discrete
base_step_s: 0.0005
entry_points:
  initialize: gain_initialize
  step: {symbol: gain_custom, args: [in.u, in.mode, out.y_delayed], returns: out.y}
inputs:
  fields:
    - {name: u, signal: gain_u, unit: "1"}
    - {name: mode, type: int32, signal: gain_mode, unit: "1", description: "0 positive, else negative"}
outputs:
  fields:
    - {name: y, signal: gain_y, unit: "1"}
    - {name: y_delayed, signal: gain_y_delayed, unit: "1"}
