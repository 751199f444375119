sources:
  - name: fd
    type: can
    interface: can0
    protocol: generic
    fd: true
    axes:
      - {id: 0x7FF, start_bit: 400, length: 64, signed: true, scale: 1e-15, min: -5, center: 0, max: 5, to: axis0}
    buttons:
      - {id: 0x1ABCDEF0, extended: true, start_bit: 511, length: 1, bit: 0}
