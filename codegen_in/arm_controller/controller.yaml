# The machine's own arm controller: velocity-based inverse kinematics and the valve controllers
# (physics.md 3.4 and 3.5). All values are [A] tuning choices unless noted.
model: arm_controller
description: resolved-rate IK (damped least squares) and flow feed-forward + position feedback valve control
parameters:
  ik_damping_max:
    value: 0.15
    unit: m
    range: "> 0"  # at the singularity the damped least squares divides by lambda^2
    description: damping lambda of the damped least squares at the singularity (grows as sigma_min falls)
    source: "[A] Buss' adaptive damping (physics.md 3.5)"
  ik_singular_threshold:
    value: 0.3
    unit: m
    range: "> 0"
    description: smallest singular value of the 2x3 reach/height Jacobian below which damping sets in
    source: "[A]"
  ik_tool_pitch_gain_ps:
    value: 1.0
    unit: 1/s
    range: ">= 0"
    description: null-space gain holding the tool pitch at its reference
    source: "[A]"
  ik_limit_margin_rad:
    value: 0.15
    unit: rad
    range: ">= 0"
    description: distance from a joint limit where the null-space avoidance starts
    source: "[A]"
  ik_limit_gain_ps:
    value: 2.0
    unit: 1/s
    range: ">= 0"
    description: null-space gain pushing joints away from their limits
    source: "[A]"
  rate_limit_slew_radps:
    value: 0.3
    unit: rad/s
    range: "> 0"
    description: joint rate limit, slew
    source: "[A] physics.md 3.4"
  rate_limit_boom_radps:
    value: 0.3
    unit: rad/s
    range: "> 0"
    description: joint rate limit, boom
    source: "[A] physics.md 3.4"
  rate_limit_arm_radps:
    value: 0.4
    unit: rad/s
    range: "> 0"
    description: joint rate limit, arm
    source: "[A] physics.md 3.4"
  rate_limit_tool_radps:
    value: 0.5
    unit: rad/s
    range: "> 0"
    description: joint rate limit, tool
    source: "[A] physics.md 3.4"
  flow_margin:
    value: 0.9
    unit: "1"
    range: "(0, 1]"  # a share of the pump flow
    description: share of the pump's flow the controller plans to use
    source: "[A]"
  position_gain_slew:
    value: 1.0
    unit: 1/rad
    range: ">= 0"
    description: valve command per radian of slew position error
    source: "[A]"
  position_gain_boom:
    value: 2.0
    unit: 1/rad
    range: ">= 0"
    description: valve command per radian of boom position error
    source: "[A]"
  position_gain_arm:
    value: 2.0
    unit: 1/rad
    range: ">= 0"
    description: valve command per radian of arm position error
    source: "[A]"
  position_gain_tool:
    value: 2.0
    unit: 1/rad
    range: ">= 0"
    description: valve command per radian of tool position error
    source: "[A]"
  tracking_error_max_rad:
    value: 0.01
    unit: rad
    range: "> 0"  # 0 would pin the position reference to the measured angle
    description: the integrated position reference stays within this of the measured angle (anti-windup)
    source: "[A] small: a lagging heavy joint must not build up an error that makes it overshoot"
  valve_min_pressure_drop_Pa:
    value: 1.0e6
    unit: Pa
    range: "> 0"  # the flow feed-forward divides by its square root
    description: floor of the valve pressure drop in the flow feed-forward
    source: "[A] physics.md 3.5 (p_min)"
  accel_limit_slew_radps2:
    value: 0.08
    unit: rad/s^2
    range: "> 0"
    description: ramp of the desired slew rate (acceleration limit); the slew's oil-spring mode (about 1 Hz) must not be excited
    source: "[A] industrial crane controllers ramp joystick commands"
  accel_limit_boom_radps2:
    value: 0.5
    unit: rad/s^2
    range: "> 0"
    description: ramp of the desired boom rate
    source: "[A]"
  accel_limit_arm_radps2:
    value: 0.5
    unit: rad/s^2
    range: "> 0"
    description: ramp of the desired arm rate
    source: "[A]"
  accel_limit_tool_radps2:
    value: 1.0
    unit: rad/s^2
    range: "> 0"
    description: ramp of the desired tool rate
    source: "[A]"
  rate_gain_slew:
    value: 5.0
    unit: s/rad
    range: ">= 0"
    description: valve command per rad/s of slew rate error (damps the slew on its oil springs, about 1 Hz)
    source: "[A] tuned: 2 % overshoot for a 0.1 rad/s slew command"
  rate_gain_boom:
    value: 0.0
    unit: s/rad
    range: ">= 0"
    description: valve command per rad/s of boom rate error
    source: "[A] off: the valve's 30 ms lag turns rate feedback at the boom's 10 Hz oil-spring mode into a phase problem"
  rate_gain_arm:
    value: 0.0
    unit: s/rad
    range: ">= 0"
    description: valve command per rad/s of arm rate error
    source: "[A] off, as for the boom"
  rate_gain_tool:
    value: 0.0
    unit: s/rad
    range: ">= 0"
    description: valve command per rad/s of tool rate error
    source: "[A] off, as for the boom (the tool's oil-spring mode is near 20 Hz)"
