scene:
  automation_mode: my.mode
  automation_mode_labels: [off, on]
  ref_point_behind_cog_m: -3
