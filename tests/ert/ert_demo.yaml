# Five Embedded Coder models (six instances) next to vmsim's own generated plant, in one process:
# msd_250us and mr both use Embedded Coder's default global names (rtU, rtY, rtM ...) and carry
# their own rt_nonfinite; each is isolated in its own shared library.
scenario: ert_demo
description: Embedded Coder fixtures in the runtime (tests/ert)
duration_s: 2
model:
  - name: plant
    solver: baked
tasks:
  - kind: ert
    config: msd_250us.yaml       # 0.25 ms model: two steps per 0.5 ms plant tick
    inputs: {msd_force_N: 10}
  - kind: ert
    config: mr.yaml
    inputs: {mr_rate_1ps: 2}
  - kind: ert
    config: lag.yaml
    name: lag_a
    prefix: a.
    rate: controller             # 1 kHz, the lag's step
    inputs: {lag_u: {signal: msd_x_m, gain: 10}}
  - kind: ert
    config: lag.yaml
    name: lag_b
    prefix: b.
    rate: controller
    inputs: {lag_u: a.lag_y}
  - kind: ert
    config: gain.yaml
    inputs: {gain_u: 0.5, gain_mode: 1}
  - kind: ert
    config: integ.yaml           # C++ class interface
    inputs: {integ_u: gain_y}
outputs:
  logs:
    - file: ert.csv
      signals: [msd_*, mr_*, a.lag_*, b.lag_*, gain_*, integ_*]
      decimation: 1
