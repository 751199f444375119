# vmsim ERT model config for the test fixture 'tank': ode3 at 100 ms (10 Hz), the combined step.
name: tank
description: accumulator pressure, C p' = q - p / R (R C = 1 s) [A test values]
library: libert_tank.so
solver: ode3
base_step_s: 0.1
entry_points:
  initialize: tank_initialize
  step: tank_step
  terminate: tank_terminate
inputs:
  symbol: rtU
  fields:
    - {name: pump_flow_m3ps, unit: m^3/s}
    - {name: drain_open, type: boolean, unit: "1", description: halves the drain's resistance}
outputs:
  symbol: rtY
  fields:
    - {name: tank_pressure_Pa, unit: Pa, description: computed in the solver's stages too}
    - {name: pressure_sampled_Pa, unit: Pa, description: sampled at the major step}
    - {name: clock_s, unit: s, description: "the model's clock, computed in the solver's stages too"}
    - {name: relief_open, type: boolean, unit: "1", description: pressure above 18 bar at the major step}
