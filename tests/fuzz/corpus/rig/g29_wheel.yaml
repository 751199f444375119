# The rig of scenarios/rig_truck.yaml: a Logitech G29 steering wheel with its pedals, over evdev,
# with force feedback (docs/hal.md explains every key; `vmsim devices check` checks this file).
# Another wheel: put the name, vendor and product `vmsim devices` prints into `device`, or its
# udev link (`path: /dev/input/vmsim-wheel`, docs/hal.md, Rig set-up), and calibrate its axes with
# `vmsim devices monitor --device /dev/input/eventN`.
steering_feel:                    # the centring spring and damper the wheel's driver lacks [A]
  stiffness_Nm_per_rad: 0.35
  damping_Nm_s_per_rad: 0.04
  device_max_torque_Nm: 2.2       # the G29's full force, about 2.2 N m [A]
sources:
  - name: wheel
    type: evdev
    device: {name: "Logitech G29 Driving Force Racing Wheel", vendor: 0x046d, product: 0xc24f}
    grab: true                    # exclusive: the desktop stops seeing the wheel
    force_feedback: {gain: 0.8, update_hz: 500}
    axes:
      # 900 degrees lock to lock; evdev wheels read their minimum at the left lock, and the angle is
      # positive to the left [A] (check: `vmsim devices monitor --rig` reads + when turned left)
      - {code: ABS_X, to: steering_wheel_angle, full_scale_rad: 7.854, invert: true}
      - {code: ABS_Z, to: throttle, invert: true, dead_zone: 0.02}      # the pedals read their maximum at rest [A]
      - {code: ABS_RZ, to: brake, invert: true, dead_zone: 0.02}
