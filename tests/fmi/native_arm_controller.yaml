# The discrete arm controller alone with held commands and measurements, at its sample time of
# 1 ms: the native run that the FMI tests compare the exported FMUs with, logged every sample.
scenario: fmi_native_arm_controller
description: the arm controller with held tool-tip commands and joint measurements, logged at 1 kHz
duration_s: 0.5
base_rate_hz: 1000
model:
  - name: arm_controller
    inputs:
      cmd_reach_mps: 0.3
      cmd_height_mps: -0.2
      cmd_slew_radps: 0.1
      cmd_tool_pitch_radps: 0.05
      joint_boom_rad: 0.6
      joint_arm_rad: -1.1
      joint_tool_rad: 0.4
      joint_boom_rate_radps: 0.02
      p_A_boom_Pa: 9.0e6
      p_B_boom_Pa: 3.0e6
      p_supply_Pa: 2.0e7
outputs:
  logs:
    - {file: log.csv, signals: "*", rate: 1000}
