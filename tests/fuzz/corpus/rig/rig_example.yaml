# An example rig (docs/hal.md explains every key): a Logitech G29 wheel with pedals over evdev,
# the arm's J1939 joystick and a tool joystick with its own frame layout on can0.
# Check it with: vmsim devices check hal/rig_example.yaml
steering_feel:                    # for hal::steering_torque_command(); [A] defaults
  stiffness_Nm_per_rad: 0.35
  damping_Nm_s_per_rad: 0.04
  device_max_torque_Nm: 2.2       # the wheel's full force (G29 about 2.2 N m [A])
sources:
  - name: wheel
    type: evdev
    device: {name: "Logitech G29 Driving Force Racing Wheel", vendor: 0x046d, product: 0xc24f}
    grab: true                    # exclusive: the desktop stops seeing the wheel
    force_feedback: {gain: 0.8, invert: false, update_hz: 500}
    axes:
      - {code: ABS_X, to: steering_wheel_angle, full_scale_rad: 7.854, invert: true}   # 900 deg lock to lock; min at the left [A]
      - {code: ABS_Z, to: throttle, invert: true}                        # pedals read max at rest [A]
      - {code: ABS_RZ, to: brake, invert: true, dead_zone: 0.02}
    buttons:
      - {code: BTN_TRIGGER, bit: 0}
  - name: arm
    type: can
    interface: can0
    protocol: j1939_bjm           # j1939_bjm, j1939_ejm or generic
    message: 1                    # BJM1 (PGN 0xFDD6)
    source_address: 0x33          # omit to accept any
    timeout_s: 0.1
    axes:
      - {field: x, to: axis2, dead_zone: 0.05}
      - {field: y, to: axis0, filter_tau_s: 0.02}
    buttons:
      - {button: 1, bit: 4}
  - name: tool
    type: can
    interface: can0
    protocol: generic             # a joystick with its own layout
    axes:
      - {id: 0x18FF0133, extended: true, start_bit: 0, length: 16, signed: true,
         byte_order: little, scale: 1, offset: 0, valid_min: -1000, valid_max: 1000,
         min: -1000, center: 0, max: 1000, to: axis3}
    buttons:
      - {id: 0x18FF0133, extended: true, start_bit: 16, length: 1, bit: 5}
