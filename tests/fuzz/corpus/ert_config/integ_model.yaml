# vmsim ERT model config for the test fixture 'integ': Embedded Coder's C++ class interface,
# through the extern "C" bridge in vmsim_bridge.cpp.
name: integ
description: discrete integrator (gain 4) with reset, Ts 0.5 ms, C++ class
library: libert_integ.so
solver: discrete
base_step_s: 0.0005
instance:
  create: integ_new
  destroy: integ_delete
entry_points:
  initialize: {symbol: integ_initialize, args: [instance]}
  step: {symbol: integ_step, args: [instance, inputs, outputs]}
  terminate: {symbol: integ_terminate, args: [instance]}
inputs:
  size_symbol: integ_sizeof_ExtU
  fields:
    - {name: u, signal: integ_u, unit: "1"}
    - {name: reset, type: boolean, signal: integ_reset, unit: "1"}
outputs:
  size_symbol: integ_sizeof_ExtY
  fields:
    - {name: y, signal: integ_y, unit: "1"}
    - {name: steps, type: uint32, signal: integ_steps, unit: "1"}
