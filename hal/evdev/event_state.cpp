#include "hal/evdev/event_state.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vmsim::hal::evdev {

std::array<double, 4> axis_calibration(const AxisMapping& a, const input_absinfo& ai) noexcept {
  const double lo = ai.minimum, hi = ai.maximum;
  const double half = (hi - lo) / 2.0;
  return {std::isnan(a.min) ? lo : a.min, std::isnan(a.center) ? lo + half : a.center,
          std::isnan(a.max) ? hi : a.max,
          std::isnan(a.dead_zone) ? (half > 0.0 ? std::clamp(ai.flat / half, 0.0, 0.5) : 0.0) : a.dead_zone};
}

EventState::EventState(const std::vector<int>& abs_codes, const std::vector<int>& key_codes)
    : abs_index_(ABS_CNT, -1), key_index_(KEY_CNT, -1), abs_(abs_codes.size()), keys_(key_codes.size()) {
  for (std::size_t i = 0; i < abs_codes.size(); ++i) {
    if (abs_codes[i] < 0 || abs_codes[i] > ABS_MAX)
      throw std::invalid_argument("evdev: ABS code " + std::to_string(abs_codes[i]) + " out of range");
    abs_index_[static_cast<std::size_t>(abs_codes[i])] = static_cast<std::int16_t>(i);
  }
  for (std::size_t i = 0; i < key_codes.size(); ++i) {
    if (key_codes[i] < 0 || key_codes[i] > KEY_MAX)
      throw std::invalid_argument("evdev: KEY code " + std::to_string(key_codes[i]) + " out of range");
    key_index_[static_cast<std::size_t>(key_codes[i])] = static_cast<std::int16_t>(i);
  }
}

EventState::Result EventState::on_event(const input_event& ev) noexcept {
  if (ev.type == EV_SYN) {
    if (ev.code == SYN_DROPPED) {
      for (auto& s : abs_) s.dirty = false;
      for (auto& k : keys_) k.dirty = false;
      discarding_ = true;
      need_resync_ = true;
      return Result::dropped;
    }
    if (ev.code != SYN_REPORT) return Result::none;
    if (discarding_) {
      discarding_ = false;  // the report that closes the broken frame
      return Result::none;
    }
    for (auto& s : abs_) {
      if (s.dirty) s.committed = s.pending;
      s.dirty = false;
    }
    for (auto& k : keys_) {
      if (k.dirty) k.committed = k.pending;
      k.dirty = false;
    }
    return need_resync_ ? Result::none : Result::frame;
  }
  if (discarding_) return Result::none;
  if (ev.type == EV_ABS && ev.code < ABS_CNT) {
    const int i = abs_index_[ev.code];
    if (i >= 0) {
      abs_[static_cast<std::size_t>(i)].pending = ev.value;
      abs_[static_cast<std::size_t>(i)].dirty = true;
    }
  } else if (ev.type == EV_KEY && ev.code < KEY_CNT) {
    const int i = key_index_[ev.code];
    if (i >= 0) {
      keys_[static_cast<std::size_t>(i)].pending = ev.value != 0;  // 1 press, 2 autorepeat, 0 release
      keys_[static_cast<std::size_t>(i)].dirty = true;
    }
  }
  return Result::none;
}

void EventState::set_abs(int code, int value) noexcept {
  if (code < 0 || code >= ABS_CNT) return;
  const int i = abs_index_[static_cast<std::size_t>(code)];
  if (i >= 0) abs_[static_cast<std::size_t>(i)] = Slot{value, value, false};
}

void EventState::set_key(int code, bool pressed) noexcept {
  if (code < 0 || code >= KEY_CNT) return;
  const int i = key_index_[static_cast<std::size_t>(code)];
  if (i >= 0) keys_[static_cast<std::size_t>(i)] = KeySlot{pressed, pressed, false};
}

void EventState::finish_resync() noexcept {
  discarding_ = false;  // libevdev has already dropped the broken frame when it reports SYNC
  need_resync_ = false;
  has_state_ = true;
}

void EventState::reset() noexcept {
  for (auto& s : abs_) s = Slot{};
  for (auto& k : keys_) k = KeySlot{};
  discarding_ = false;
  need_resync_ = false;
  has_state_ = false;
}

}  // namespace vmsim::hal::evdev
