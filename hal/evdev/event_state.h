#pragma once

#include <linux/input.h>

#include <array>
#include <cstdint>
#include <vector>

#include "hal/mapping.h"

/// The pure half of the evdev backend: a state machine over struct input_event, with no file
/// descriptors, so that it is unit-tested anywhere (the fd glue in evdev_source.cpp feeds it).
namespace vmsim::hal::evdev {

/// The calibration of one mapped axis when its device is taken up: min, center, max and dead zone,
/// each from the rig config where it gives one (not NaN), else from the device's absinfo (range;
/// centre halfway; dead zone from its `flat`, within [0, 0.5]: a device may report any flat).
std::array<double, 4> axis_calibration(const AxisMapping& configured, const input_absinfo& device) noexcept;

/// Tracks the absolute axes and keys a mapping uses, in whole SYN_REPORT frames:
/// - events between two SYN_REPORTs are pending and take effect together at the SYN_REPORT;
/// - SYN_DROPPED (the kernel's client buffer overflowed) discards the pending events and every
///   event up to and including the next SYN_REPORT (the kernel's documented contract); the caller
///   then re-reads the full device state with set_abs()/set_key() and calls finish_resync();
/// - reset() (unplugged) forgets everything: has_state() is false until the next full state.
/// Allocates only in the constructor.
class EventState {
 public:
  /// abs_codes: ABS_* codes to track (ABS_X ...); key_codes: KEY_*/BTN_* codes.
  EventState(const std::vector<int>& abs_codes, const std::vector<int>& key_codes);

  enum class Result : std::uint8_t {
    none,     ///< event absorbed (pending, untracked, or discarded after SYN_DROPPED)
    frame,    ///< a SYN_REPORT committed a frame
    dropped,  ///< SYN_DROPPED: the caller must re-read the state and call finish_resync()
  };
  Result on_event(const input_event& ev) noexcept;

  /// Full-state writes (after open or SYN_DROPPED), committed at once.
  void set_abs(int code, int value) noexcept;
  void set_key(int code, bool pressed) noexcept;
  /// After the full state has been written: state is valid again. With libevdev (which drops the
  /// broken frame itself) call it right after the resync; on raw reads after the closing SYN_REPORT.
  void finish_resync() noexcept;
  void reset() noexcept;

  bool has_state() const noexcept { return has_state_; }
  bool resyncing() const noexcept { return need_resync_; }
  /// Committed value of the i-th tracked ABS code / KEY code (order of the constructor's lists).
  int abs_value(std::size_t i) const noexcept { return abs_[i].committed; }
  bool key_pressed(std::size_t i) const noexcept { return keys_[i].committed; }

 private:
  struct Slot {
    int committed = 0;
    int pending = 0;
    bool dirty = false;
  };
  struct KeySlot {
    bool committed = false;
    bool pending = false;
    bool dirty = false;
  };
  std::vector<std::int16_t> abs_index_;  // ABS code -> slot, -1 untracked
  std::vector<std::int16_t> key_index_;  // KEY code -> slot
  std::vector<Slot> abs_;
  std::vector<KeySlot> keys_;
  bool discarding_ = false;   // after SYN_DROPPED, until the next SYN_REPORT
  bool need_resync_ = false;  // until finish_resync()
  bool has_state_ = false;
};

}  // namespace vmsim::hal::evdev
