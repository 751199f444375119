sources:
  - name: pedals
    type: replay
    file: ../recordings/vehicle_pedals_operator.csv
    column_prefix: operator.
    loop: true
