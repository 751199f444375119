# The coupled plant alone with held inputs (arm moving on its valves, truck braked), RK4 at 2 kHz:
# the native run that the FMI tests compare the exported FMUs with, logged every tick.
scenario: fmi_native_plant
description: the plant with held valve commands, every output logged at 2 kHz
duration_s: 0.5
model:
  - name: plant
    solver: rk4
    initial: as_given  # as the FMU starts: from the parameters' start values
    inputs:
      valve_cmd_slew: 0.3
      valve_cmd_boom: 0.5
      valve_cmd_arm: -0.4
      valve_cmd_tool: 0.2
      brake_torque_fl_Nm: 6000
      brake_torque_fr_Nm: 6000
      brake_torque_rl_Nm: 6000
      brake_torque_rr_Nm: 6000
      steering_wheel_angle_rad: 0.5
outputs:
  logs:
    - {file: log.csv, signals: "*", rate: 2000}
