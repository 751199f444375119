# The vehicle alone with held inputs (driving torque and steering), RK4 at 2 kHz: the native run
# that the FMI tests compare the exported FMUs with, logged every tick.
scenario: fmi_native_vehicle
description: the vehicle with held drive torque and steering, every output logged at 2 kHz
duration_s: 0.5
model:
  - name: vehicle
    solver: rk4
    initial: as_given  # as the FMU starts: from the parameters' start values
    inputs:
      drive_torque_rl_Nm: 2000
      drive_torque_rr_Nm: 2000
      steering_wheel_angle_rad: 1.0
outputs:
  logs:
    - {file: log.csv, signals: "*", rate: 2000}
