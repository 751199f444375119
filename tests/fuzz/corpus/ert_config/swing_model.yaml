# vmsim ERT model config for the test fixture 'swing': ode5 at 5 ms, the combined step, the folder's
# own old-style rtwtypes.h.
name: swing
description: boom slew as a damped second-order system (omega 3 rad/s, zeta 0.2) [A test values]
library: libert_swing.so
solver: ode5
base_step_s: 0.005
entry_points:
  initialize: swing_initialize
  step: swing_step            # "Single output/update function" on
  terminate: swing_terminate
inputs:
  symbol: swing_U
  fields:
    - {name: slew_cmd_rad, unit: rad, description: the commanded slew angle}
outputs:
  symbol: swing_Y
  fields:
    - {name: slew_angle_rad, unit: rad, timing: step_end}
    - {name: slew_rate_radps, unit: rad/s, timing: step_end}
    - {name: envelope_rad, unit: rad, timing: step_end, description: "cmd e^(-zeta omega t)"}
    - {name: steps, type: int32, unit: "1", description: major steps taken before this one}
