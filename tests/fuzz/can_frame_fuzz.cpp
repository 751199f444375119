// Fuzzes J1939 / SocketCAN joystick frame decoding: the bytes are a sequence of frames (classic or
// FD, any identifier and length field) and of garbage reads, written into a socketpair that stands
// for the CAN socket, each followed by a poll at an advancing virtual time. The source is one of
// four rig configs (J1939 BJM and EJM, two generic layouts), read by the rig file's parser. Also
// decodes each frame's bytes directly (BJM, EJM, a bit field from the input). Besides crashes, a
// channel outside its range or not finite is a finding.
//
// Input: byte 0 picks the config; then records of a kind byte (low 2 bits: 0 classic frame,
// 1 FD frame, 2 garbage of (kind >> 2) bytes, 3 poll only; the upper bits also advance time by
// that many ms), for frames a 4-byte little-endian can_id (flags included), a length byte and
// the data bytes (8 or 64, zero-padded at the end of the input).

#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <variant>
#include <vector>

#include "hal/can/can_source.h"
#include "hal/can/j1939.h"
#include "hal/rig/rig.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace vmsim::hal;

// Rig files as users write them (docs/hal.md), one CAN source each.
constexpr const char* kRigs[] = {
    R"(sources:
  - {name: arm, type: can, interface: can0, protocol: j1939_bjm, message: 1, source_address: 0x33,
     axes: [{field: x, to: axis2, dead_zone: 0.05}, {field: y, to: axis0, filter_tau_s: 0.02, invert: true}],
     buttons: [{button: 1, bit: 4}, {button: 12, bit: 31}]}
)",
    R"(sources:
  - {name: grip, type: can, interface: can0, protocol: j1939_ejm, message: 2, timeout_s: 0.05,
     axes: [{field: x, to: steering_wheel_angle, full_scale_rad: 7.854}, {field: y, to: throttle},
            {field: theta, to: axis3}]}
)",
    R"(sources:
  - name: tool
    type: can
    interface: can0
    protocol: generic
    axes:
      - {id: 0x18FF0133, extended: true, start_bit: 0, length: 16, signed: true, byte_order: little,
         scale: 1, offset: 0, valid_min: -1000, valid_max: 1000, min: -1000, center: 0, max: 1000, to: axis3}
      - {id: 0x123, start_bit: 7, length: 12, byte_order: big, min: 0, max: 4095, to: brake}
    buttons:
      - {id: 0x18FF0133, extended: true, start_bit: 16, length: 1, bit: 5}
)",
    R"(sources:
  - name: fd
    type: can
    interface: can0
    protocol: generic
    fd: true
    axes:
      - {id: 0x7FF, start_bit: 400, length: 64, signed: true, scale: 1e-15, min: -5, center: 0, max: 5, to: axis0}
      - {id: 0x7FF, start_bit: 0, length: 33, byte_order: big, scale: -0.001, offset: 10, min: -1e6, center: 0, max: 1e6, to: steering_wheel_angle, full_scale_rad: 12}
    buttons:
      - {id: 0x1ABCDEF0, extended: true, start_bit: 511, length: 1, bit: 0}
)",
};

std::vector<can::CanSourceConfig> configs() {
  std::vector<can::CanSourceConfig> v;
  for (const char* text : kRigs)
    v.push_back(std::get<can::CanSourceConfig>(parse_rig_config(text, "can_frame_fuzz.yaml").sources.at(0)));
  return v;
}

/// Hands out socketpair ends as "CAN sockets"; the harness writes into the other end.
struct Bus {
  int peer = -1;
  ~Bus() {
    if (peer >= 0) ::close(peer);
  }
  can::SocketOpener opener() {
    return [this](const char** error) {
      int sv[2];
      if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv) != 0) {
        *error = "socketpair failed";
        return -1;
      }
      if (peer >= 0) ::close(peer);
      peer = sv[1];
      return sv[0];
    };
  }
};

void decode_directly(const std::uint8_t* d, std::size_t len, std::uint8_t shape) {
  can::JoystickMessage m;
  for (const bool ejm : {false, true}) {
    if (!(ejm ? can::decode_ejm(d, len, m) : can::decode_bjm(d, len, m))) continue;
    for (int i = 0; i < m.num_axes; ++i) {
      const auto& a = m.axes[static_cast<std::size_t>(i)];
      if (a.state == can::FieldState::ok && !(a.position >= -1.0 && a.position <= 1.0))
        vmsim::fuzz::finding("can_frame", "a J1939 axis decoded ok outside -1..1");
    }
  }
  can::BitField f;
  f.start_bit = (shape * 37) % 520;
  f.length = shape % 66;  // 0 and 65 must be refused
  f.big_endian = (shape & 0x40) != 0;
  f.is_signed = (shape & 0x80) != 0;
  double v = 0.0;
  if (can::decode_bitfield(f, d, len, v) && !std::isfinite(v))
    vmsim::fuzz::finding("can_frame", "a bit field decoded to a non-finite value");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<can::CanSourceConfig> kConfigs = configs();
  vmsim::fuzz::Bytes in{data, size};
  const auto& config = kConfigs[in.byte() % kConfigs.size()];
  Bus bus;
  can::CanSource src(config, bus.opener());
  src.open();
  OperatorInputs out;
  double now_s = 0.0;
  int records = 0;
  while (!in.empty() && ++records <= 4096) {
    const std::uint8_t kind = in.byte();
    now_s += 1e-3 * (kind >> 2);
    if ((kind & 3) <= 1 && bus.peer >= 0) {
      canfd_frame f{};
      std::uint32_t id = 0;
      for (int i = 0; i < 4; ++i) id |= std::uint32_t{in.byte()} << (8 * i);
      f.can_id = id;
      f.len = in.byte();
      const std::size_t room = (kind & 3) == 0 ? CAN_MAX_DLEN : CANFD_MAX_DLEN;
      for (std::size_t i = 0; i < room; ++i) f.data[i] = in.byte();
      decode_directly(f.data, std::min<std::size_t>(f.len, room), kind);
      (void)!::write(bus.peer, &f, (kind & 3) == 0 ? CAN_MTU : CANFD_MTU);
    } else if ((kind & 3) == 2 && bus.peer >= 0) {
      std::array<std::uint8_t, 64> junk{};
      const std::size_t n = kind >> 2;
      for (std::size_t i = 0; i < n; ++i) junk[i] = in.byte();
      (void)!::write(bus.peer, junk.data(), n);  // 0 bytes: end of file, as an unplugged interface
    }
    const auto& st = src.poll(now_s, out);
    vmsim::fuzz::expect_in_range("can_frame", out, src.channels());
    if (st.connected && st.fault && *st.last_fault == '\0')
      vmsim::fuzz::finding("can_frame", "a fault without a reason");
  }
  src.close();
  return 0;
}
