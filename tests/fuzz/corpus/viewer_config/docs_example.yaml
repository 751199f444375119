window_s: 20          # [s] plot time span
history_s: 60         # [s] kept per signal
plots:                # replaces all the default panels
  - title: Speed
    unit: km/h
    series:
      - {signal: chassis.vx_B_mps, label: speed, scale: 3.6}
      - {signal: ref.speed_mps, label: reference, scale: 3.6, dashed: true}
scene:                # signal names of the 3D view (defaults shown)
  road_s: road.s_m
  road_vehicle_lateral: road.vehicle_lateral_m
  road_kappa: road.kappa_1pm
  road_heading_error: err.heading_rad
  ref_point_behind_cog_m: 2.5
  vehicle_ref_lateral: ref.vehicle_lateral_m
  tool_lateral: road.ee_lateral_m
  tool_ref_lateral: ref.ee_lateral_m
  vehicle_ref_x: ref.vehicle_x_W_m
  vehicle_ref_y: ref.vehicle_y_W_m
  tool_ref_x: ref.tool_x_W_m
  tool_ref_y: ref.tool_y_W_m
  tool_ref_z: ref.tool_z_W_m
  obstacle_x: obstacle.x_W_m
  obstacle_y: obstacle.y_W_m
  obstacle_radius: obstacle.radius_m
  automation_mode: automation.design
  automation_mode_labels: [none, non-cooperative, cooperative]
