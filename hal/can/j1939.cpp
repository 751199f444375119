#include "hal/can/j1939.h"

#include <algorithm>
#include <cmath>

namespace vmsim::hal::can {

namespace {

constexpr int kMagnitudeError = 1022;
constexpr int kMagnitudeNotAvailable = 1023;

FieldState status_state(unsigned two_bits) noexcept {
  switch (two_bits & 3u) {
    case 2u:
      return FieldState::error;
    case 3u:
      return FieldState::not_available;
    default:
      return FieldState::ok;
  }
}

// Bytes b0, b1 of an axis: b0 bits 1-2 neutral, 3-4 negative, 5-6 positive, 7-8 the position's
// two LSBs; b1 its eight MSBs.
AxisField decode_axis(std::uint8_t b0, std::uint8_t b1) noexcept {
  AxisField a;
  const int mag = (b0 >> 6) | (b1 << 2);
  const unsigned neutral = b0 & 3u, neg = (b0 >> 2) & 3u, pos = (b0 >> 4) & 3u;
  if (mag == kMagnitudeNotAvailable) {
    a.state = FieldState::not_available;
    return a;
  }
  if (mag == kMagnitudeError || status_state(neutral) == FieldState::error ||
      status_state(neg) == FieldState::error || status_state(pos) == FieldState::error) {
    a.state = FieldState::error;
    return a;
  }
  if (mag > 1000 || (neg == 1u && pos == 1u)) {
    a.state = FieldState::inconsistent;
    return a;
  }
  if (neg == 1u) {
    a.position = -mag / 1000.0;
  } else if (pos == 1u) {
    a.position = mag / 1000.0;
  } else if (mag == 0 || neutral == 1u) {
    a.position = 0.0;  // in the neutral zone the sign is undefined and the magnitude is noise
  } else {
    a.state = FieldState::inconsistent;  // off neutral but no direction
    return a;
  }
  a.state = FieldState::ok;
  return a;
}

}  // namespace

const char* to_string(FieldState s) noexcept {
  switch (s) {
    case FieldState::ok:
      return "ok";
    case FieldState::error:
      return "error (1022 or status 10)";
    case FieldState::not_available:
      return "not available (1023 or status 11)";
    case FieldState::inconsistent:
      return "inconsistent position and direction bits";
  }
  return "?";
}

bool decode_bjm(const std::uint8_t* d, std::size_t len, JoystickMessage& out) noexcept {
  if (len < 8) return false;
  out = JoystickMessage{};
  out.num_axes = 2;
  out.axes[0] = decode_axis(d[0], d[1]);
  out.axes[1] = decode_axis(d[2], d[3]);
  out.num_buttons = 12;
  for (int n = 1; n <= 12; ++n) {
    const int byte = 5 + (n - 1) / 4;
    const int shift = (3 - (n - 1) % 4) * 2;  // button 1 in bits 7-8 of byte 6, button 4 in bits 1-2
    const unsigned s = (d[byte] >> shift) & 3u;
    out.pressed[static_cast<std::size_t>(n - 1)] = s == 1u;
    out.button_state[static_cast<std::size_t>(n - 1)] = status_state(s);
  }
  return true;
}

bool decode_ejm(const std::uint8_t* d, std::size_t len, JoystickMessage& out) noexcept {
  if (len < 8) return false;
  out = JoystickMessage{};
  out.num_axes = 3;
  out.axes[0] = decode_axis(d[0], d[1]);
  out.axes[1] = decode_axis(d[2], d[3]);
  out.axes[2] = decode_axis(d[4], d[5]);
  return true;
}

void encode_axis(std::uint8_t* b, double position, int raw_code) noexcept {
  int mag = 0;
  unsigned neutral = 0, neg = 0, pos = 0;
  if (raw_code >= 0) {
    mag = raw_code;
    neutral = neg = pos = raw_code == kMagnitudeNotAvailable ? 3u : 2u;
  } else {
    mag = static_cast<int>(std::lround(std::min(std::fabs(position), 1.0) * 1000.0));
    neutral = mag == 0 ? 1u : 0u;
    neg = position < 0.0 && mag > 0 ? 1u : 0u;
    pos = position > 0.0 && mag > 0 ? 1u : 0u;
  }
  b[0] = static_cast<std::uint8_t>(neutral | neg << 2 | pos << 4 | (static_cast<unsigned>(mag) & 3u) << 6);
  b[1] = static_cast<std::uint8_t>(static_cast<unsigned>(mag) >> 2);
}

std::array<std::uint8_t, 8> encode_bjm(double x, double y, std::uint16_t buttons) noexcept {
  std::array<std::uint8_t, 8> d{};
  encode_axis(&d[0], x);
  encode_axis(&d[2], y);
  d[4] = 0xFF;  // reserved and detent status: not available
  for (int n = 1; n <= 12; ++n) {
    const int byte = 5 + (n - 1) / 4;
    const int shift = (3 - (n - 1) % 4) * 2;
    const unsigned pressed = (buttons >> (n - 1)) & 1u;
    d[static_cast<std::size_t>(byte)] =
        static_cast<std::uint8_t>(d[static_cast<std::size_t>(byte)] | pressed << shift);
  }
  return d;
}

std::array<std::uint8_t, 8> encode_ejm(double x, double y, double theta) noexcept {
  std::array<std::uint8_t, 8> d{};
  encode_axis(&d[0], x);
  encode_axis(&d[2], y);
  encode_axis(&d[4], theta);
  d[6] = 0xFF;
  d[7] = 0xFF;
  return d;
}

int bytes_needed(const BitField& f) noexcept {
  if (!f.big_endian) return (f.start_bit + f.length - 1) / 8 + 1;
  // Motorola: the MSB is in byte start_bit/8; the field runs towards higher bytes.
  const int msb_in_byte = f.start_bit % 8;
  const int rest = f.length - (msb_in_byte + 1);
  return f.start_bit / 8 + 1 + (rest > 0 ? (rest + 7) / 8 : 0);
}

bool decode_bitfield(const BitField& f, const std::uint8_t* d, std::size_t len, double& value) noexcept {
  if (f.length < 1 || f.length > 64 || f.start_bit < 0) return false;
  if (static_cast<std::size_t>(bytes_needed(f)) > len) return false;
  std::uint64_t raw = 0;
  if (!f.big_endian) {
    for (int i = 0; i < f.length; ++i) {
      const int p = f.start_bit + i;
      raw |= static_cast<std::uint64_t>((d[p / 8] >> (p % 8)) & 1u) << i;
    }
  } else {
    int p = f.start_bit;
    for (int i = f.length - 1; i >= 0; --i) {
      raw |= static_cast<std::uint64_t>((d[p / 8] >> (p % 8)) & 1u) << i;
      p = (p % 8 == 0) ? p + 15 : p - 1;  // DBC sawtooth: LSB of a byte continues at the MSB of the next
    }
  }
  double v = 0.0;
  if (f.is_signed && f.length < 64 && ((raw >> (f.length - 1)) & 1u)) {
    v = static_cast<double>(static_cast<std::int64_t>(raw | (~std::uint64_t{0} << f.length)));
  } else if (f.is_signed) {
    v = static_cast<double>(static_cast<std::int64_t>(raw));
  } else {
    v = static_cast<double>(raw);
  }
  value = v * f.scale + f.offset;
  return true;
}

}  // namespace vmsim::hal::can
