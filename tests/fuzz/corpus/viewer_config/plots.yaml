plots:
  - title: Pressures
    unit: bar
    series:
      - {signal: hyd.p_supply_pa, scale: 1e-5}
      - {signal: hyd.boom.p_b_pa, label: boom B, scale: 1e-5, dashed: true}
  - title: Empty
    series: []
