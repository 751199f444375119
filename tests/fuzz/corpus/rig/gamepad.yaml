# The rig of scenarios/rig_arm.yaml: one joystick with two sticks (a USB gamepad or a two-stick
# crane console on evdev) that works the arm (docs/hal.md explains every key; `vmsim devices check`
# checks this file). The device is the udev link of docs/hal.md, Rig set-up
# (SYMLINK+="input/vmsim-joystick"); without one, put the name, vendor and product that
# `vmsim devices` prints into `device`. A J1939 joystick on CAN instead: hal/rig_example.yaml.
# Directions follow hal/operator.h; which stick does what is an assumption [A]:
#   left stick  forward: reach out (axis0)    left: slew left (axis2)
#   right stick forward: raise (axis1)       right: tool up (axis3)
sources:
  - name: joystick
    type: evdev
    device: {path: /dev/input/vmsim-joystick}
    axes:                         # evdev sticks read their minimum forward and left
      - {code: ABS_Y, to: axis0, invert: true, dead_zone: 0.05}
      - {code: ABS_X, to: axis2, invert: true, dead_zone: 0.05}
      - {code: ABS_RY, to: axis1, invert: true, dead_zone: 0.05}
      - {code: ABS_RX, to: axis3, dead_zone: 0.05}
