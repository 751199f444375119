// Fuzzes the evdev event state machine and the calibration a device's absinfo gives, without a
// device: the bytes are the absinfo of each mapped axis (what a device reports at open) and then a
// sequence of struct input_event (and of the full-state writes and resets the fd glue makes).
// A reference model of the documented frame contract (event_state.h) runs beside it: any
// difference, and any channel the mapping then writes that is not finite or outside its range,
// is a finding, and so is a dead zone taken from the device outside [0, 0.5]. The mappings are those of the
// shipped rig files and one that takes every calibration value from the device.
//
// Input: byte 0 picks the mapping; 12 bytes per mapped axis (int32 minimum, maximum, flat, little
// endian); then 8-byte records: op (low 3 bits: 0 SYN_REPORT, 1 SYN_DROPPED, 2 ABS event of a
// tracked axis, 3 KEY event of a tracked button, 4 raw event (type, code from the next bytes),
// 5 full-state write, 6 finish_resync, 7 reset; bits 3..7 advance time by that many ms), an index
// or type byte, 2 code bytes, a 4-byte value.

#include <linux/input.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "hal/evdev/event_state.h"
#include "hal/mapping.h"
#include "hal/rig/rig.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace vmsim::hal;
using evdev::EventState;

constexpr const char* kFromDevice = R"(sources:
  - name: bare
    type: evdev
    device: {name: any}
    axes:
      - {code: ABS_X, to: steering_wheel_angle, full_scale_rad: 7.854}
      - {code: ABS_Z, to: throttle}
      - {code: ABS_RZ, to: brake, invert: true}
      - {code: ABS_HAT0X, to: axis1, filter_tau_s: 0.05}
    buttons:
      - {code: BTN_TRIGGER, bit: 0}
      - {code: KEY_MAX, bit: 31, invert: true}
)";

std::vector<SourceMapping> mappings() {
  std::vector<SourceMapping> v;
  std::vector<RigConfig> rigs;
  for (const char* f : {"g29_wheel.yaml", "gamepad.yaml"})
    rigs.push_back(load_rig_config(std::string(VMSIM_SOURCE_DIR "/scenarios/rig/") + f));
  rigs.push_back(parse_rig_config(kFromDevice, "evdev_fuzz.yaml"));
  for (const auto& r : rigs)
    for (const auto& s : r.sources)
      if (const auto* e = std::get_if<evdev::EvdevSourceConfig>(&s)) v.push_back(e->mapping);
  return v;
}

/// The documented contract, written out plainly.
struct Model {
  std::vector<int> abs_codes, key_codes;
  std::vector<int> abs, abs_pending;
  std::vector<bool> abs_dirty;
  std::vector<bool> key, key_pending, key_dirty;
  bool discarding = false, resync = false, has_state = false;

  int abs_slot(int code) const {
    for (std::size_t i = 0; i < abs_codes.size(); ++i)
      if (abs_codes[i] == code) return static_cast<int>(i);
    return -1;
  }
  int key_slot(int code) const {
    for (std::size_t i = 0; i < key_codes.size(); ++i)
      if (key_codes[i] == code) return static_cast<int>(i);
    return -1;
  }
  void clear_pending() {
    abs_dirty.assign(abs_codes.size(), false);
    key_dirty.assign(key_codes.size(), false);
  }
  EventState::Result on_event(int type, int code, int value) {
    if (type == EV_SYN && code == SYN_DROPPED) {
      clear_pending();
      discarding = resync = true;
      return EventState::Result::dropped;
    }
    if (type == EV_SYN && code == SYN_REPORT) {
      if (discarding) {
        discarding = false;
        return EventState::Result::none;
      }
      for (std::size_t i = 0; i < abs.size(); ++i)
        if (abs_dirty[i]) abs[i] = abs_pending[i];
      for (std::size_t i = 0; i < key.size(); ++i)
        if (key_dirty[i]) key[i] = key_pending[i];
      clear_pending();
      return resync ? EventState::Result::none : EventState::Result::frame;
    }
    if (discarding || type == EV_SYN) return EventState::Result::none;
    if (type == EV_ABS) {
      const int s = abs_slot(code);
      if (s >= 0)
        abs_pending[static_cast<std::size_t>(s)] = value, abs_dirty[static_cast<std::size_t>(s)] = true;
    } else if (type == EV_KEY) {
      const int s = key_slot(code);
      if (s >= 0)
        key_pending[static_cast<std::size_t>(s)] = value != 0, key_dirty[static_cast<std::size_t>(s)] = true;
    }
    return EventState::Result::none;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<SourceMapping> kMappings = mappings();
  vmsim::fuzz::Bytes in{data, size};
  const SourceMapping& mapping = kMappings[in.byte() % kMappings.size()];
  Model ref;
  for (const auto& a : mapping.axes) ref.abs_codes.push_back(a.source);
  for (const auto& b : mapping.buttons) ref.key_codes.push_back(b.source);
  ref.abs.assign(ref.abs_codes.size(), 0);
  ref.abs_pending = ref.abs;
  ref.key.assign(ref.key_codes.size(), false);
  ref.key_pending = ref.key;
  ref.clear_pending();
  EventState state(ref.abs_codes, ref.key_codes);
  Mapper mapper(mapping);
  for (std::size_t i = 0; i < mapping.axes.size(); ++i) {
    input_absinfo ai{};
    ai.minimum = in.i32();
    ai.maximum = in.i32();
    ai.flat = in.i32();
    const auto c = evdev::axis_calibration(mapping.axes[i].map, ai);
    // A dead zone from the device's `flat` is at most 0.5 and never negative (a negative one
    // would move the reading at rest off zero: a pedal pressed that nobody touches).
    if (std::isnan(mapping.axes[i].map.dead_zone) && !(c[3] >= 0.0 && c[3] <= 0.5))
      vmsim::fuzz::finding("evdev", "a dead zone from the device outside [0, 0.5]: " + std::to_string(c[3]));
    mapper.set_calibration(i, c[0], c[1], c[2], c[3]);
  }

  OperatorInputs out;
  double now_s = 0.0;
  int records = 0;
  while (!in.empty() && ++records <= 8192) {
    const std::uint8_t op = in.byte();
    const std::uint8_t which = in.byte();
    const int code_lo = in.byte();
    const int code16 = code_lo | in.byte() << 8;
    const std::int32_t value = in.i32();
    now_s += 1e-3 * (op >> 3);
    input_event ev{};
    EventState::Result got = EventState::Result::none, want = EventState::Result::none;
    bool event = true;
    switch (op & 7) {
      case 0:
        ev.type = EV_SYN, ev.code = SYN_REPORT;
        break;
      case 1:
        ev.type = EV_SYN, ev.code = SYN_DROPPED;
        break;
      case 2:
        ev.type = EV_ABS;
        ev.code = ref.abs_codes.empty()
                      ? static_cast<std::uint16_t>(code16)
                      : static_cast<std::uint16_t>(ref.abs_codes[which % ref.abs_codes.size()]);
        break;
      case 3:
        ev.type = EV_KEY;
        ev.code = ref.key_codes.empty()
                      ? static_cast<std::uint16_t>(code16)
                      : static_cast<std::uint16_t>(ref.key_codes[which % ref.key_codes.size()]);
        break;
      case 4:
        ev.type = which, ev.code = static_cast<std::uint16_t>(code16);
        break;
      default:
        event = false;
    }
    if (event) {
      ev.value = value;
      got = state.on_event(ev);
      want = ref.on_event(ev.type, ev.code, ev.value);
    } else if ((op & 7) == 5) {
      // The full state after open or SYN_DROPPED: every tracked code, from the value on.
      std::uint32_t v = static_cast<std::uint32_t>(value);
      for (std::size_t i = 0; i < ref.abs_codes.size(); ++i, v = v * 2654435761u + 1u) {
        state.set_abs(ref.abs_codes[i], static_cast<int>(v));
        ref.abs[i] = ref.abs_pending[i] = static_cast<int>(v);
        ref.abs_dirty[i] = false;
      }
      for (std::size_t i = 0; i < ref.key_codes.size(); ++i) {
        const bool p = (value >> (i % 32)) & 1;
        state.set_key(ref.key_codes[i], p);
        ref.key[i] = ref.key_pending[i] = p;
        ref.key_dirty[i] = false;
      }
      state.set_abs(code16, value);  // any code: untracked ones are ignored
      state.set_key(code16, value != 0);
      if (ref.abs_slot(code16) >= 0) {
        const auto s = static_cast<std::size_t>(ref.abs_slot(code16));
        ref.abs[s] = ref.abs_pending[s] = value;
        ref.abs_dirty[s] = false;
      }
      if (ref.key_slot(code16) >= 0) {
        const auto s = static_cast<std::size_t>(ref.key_slot(code16));
        ref.key[s] = ref.key_pending[s] = value != 0;
        ref.key_dirty[s] = false;
      }
    } else if ((op & 7) == 6) {
      state.finish_resync();
      ref.discarding = ref.resync = false;
      ref.has_state = true;
    } else {
      state.reset();
      ref.abs.assign(ref.abs.size(), 0);
      ref.abs_pending = ref.abs;
      ref.key.assign(ref.key.size(), false);
      ref.key_pending = ref.key;
      ref.clear_pending();
      ref.discarding = ref.resync = ref.has_state = false;
    }
    if (got != want) vmsim::fuzz::finding("evdev", "on_event's result differs from the frame contract");
    if (state.has_state() != ref.has_state || state.resyncing() != ref.resync)
      vmsim::fuzz::finding("evdev", "has_state or resyncing differs from the frame contract");
    for (std::size_t i = 0; i < ref.abs.size(); ++i)
      if (state.abs_value(i) != ref.abs[i]) vmsim::fuzz::finding("evdev", "a committed axis value differs");
    for (std::size_t i = 0; i < ref.key.size(); ++i)
      if (state.key_pressed(i) != ref.key[i]) vmsim::fuzz::finding("evdev", "a committed key differs");
    // What the source writes on a frame: the mapping over the committed state.
    mapper.write(
        out, now_s, [&](std::size_t i) { return static_cast<double>(state.abs_value(i)); },
        [&](std::size_t i) { return state.key_pressed(i); });
    vmsim::fuzz::expect_in_range("evdev", out, mapper.channels());
  }
  return 0;
}
