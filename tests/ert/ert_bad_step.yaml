# Refused at load: the 1 ms Embedded Coder model cannot run in the 2 kHz plant tick.
scenario: ert_bad_step
duration_s: 1
model: []
tasks:
  - kind: ert
    config: msd.yaml
    rate: plant
