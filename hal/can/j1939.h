#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

/// J1939 joystick messages (J1939-71 Basic and Extended Joystick Message) and a generic bit-field
/// decoder for CAN joysticks with a layout of their own. Pure functions over frame bytes; no I/O.
/// Byte and bit positions in comments are J1939's 1-based numbering ("3.7" = byte 3, bit 7).
namespace vmsim::hal::can {

/// PGNs. BJM1/EJM1 are from J1939-71 excerpts; BJM2/3 and EJM2/3 follow the +2 pattern that
/// joystick manuals list [A: runtime-hal-dds.md §3.3].
inline constexpr std::uint32_t kPgnBjm1 = 0xFDD6;  // 64982
inline constexpr std::uint32_t kPgnEjm1 = 0xFDD7;  // 64983
/// PGN of BJM n (1..3) or EJM n (1..3).
constexpr std::uint32_t bjm_pgn(int n) noexcept { return kPgnBjm1 + 2u * static_cast<std::uint32_t>(n - 1); }
constexpr std::uint32_t ejm_pgn(int n) noexcept { return kPgnEjm1 + 2u * static_cast<std::uint32_t>(n - 1); }

/// The parts of a 29-bit J1939 identifier (without CAN_EFF_FLAG).
constexpr std::uint32_t j1939_pgn(std::uint32_t id29) noexcept {
  const std::uint32_t pgn = (id29 >> 8) & 0x3FFFFu;
  return ((pgn >> 8) & 0xFFu) < 240u ? (pgn & 0x3FF00u) : pgn;  // PDU1: PS is a destination address
}
constexpr std::uint8_t j1939_source_address(std::uint32_t id29) noexcept {
  return static_cast<std::uint8_t>(id29 & 0xFFu);
}
constexpr std::uint32_t j1939_id(std::uint32_t pgn, std::uint8_t sa, std::uint32_t priority = 3) noexcept {
  return (priority & 7u) << 26 | (pgn & 0x3FFFFu) << 8 | sa;
}

/// What a decoded field says.
enum class FieldState : std::uint8_t {
  ok,
  error,          ///< 1022, or a 2-bit status 10: the joystick reports a fault
  not_available,  ///< 1023, or a 2-bit status 11: the joystick has no such axis / button
  inconsistent,   ///< position and direction bits disagree, or the position is above 1000
};
const char* to_string(FieldState s) noexcept;

struct AxisField {
  double position = 0.0;  ///< [1] -1..1: 0..1000 (0..100.0 %) from neutral, signed by the direction bits
  FieldState state = FieldState::not_available;
};

/// A decoded BJM (2 axes X, Y and 12 buttons) or EJM (3 axes grip X, grip Y, theta; no buttons).
struct JoystickMessage {
  std::array<AxisField, 3> axes{};  ///< 0: X (+ right), 1: Y (+ forward), 2: theta (EJM only)
  int num_axes = 0;
  std::array<bool, 12> pressed{};             ///< button n (1..12) at [n - 1]
  std::array<FieldState, 12> button_state{};  ///< state of each button's 2-bit field
  int num_buttons = 0;
};

/// Decodes BJM: X in bytes 1-2, Y in bytes 3-4, buttons 1-12 in bytes 6-8. Needs len >= 8.
bool decode_bjm(const std::uint8_t* data, std::size_t len, JoystickMessage& out) noexcept;
/// Decodes EJM: grip X bytes 1-2, grip Y bytes 3-4, theta bytes 5-6 [A: theta position]. len >= 8.
bool decode_ejm(const std::uint8_t* data, std::size_t len, JoystickMessage& out) noexcept;

/// Encodes one axis into its two bytes (for tests and test tools). position in -1..1; or a raw
/// magnitude code 1022/1023 with `raw_code`.
void encode_axis(std::uint8_t* two_bytes, double position, int raw_code = -1) noexcept;
/// Encodes a BJM with X, Y and the 12 buttons (bit n-1 of `buttons`: button n pressed); the
/// reserved and detent bits are 1s (not available), as J1939 asks for unused fields.
std::array<std::uint8_t, 8> encode_bjm(double x, double y, std::uint16_t buttons) noexcept;
std::array<std::uint8_t, 8> encode_ejm(double x, double y, double theta) noexcept;

/// A signal in a joystick's own frame layout (DBC-style).
struct BitField {
  int start_bit = 0;        ///< little endian: LSB position; big endian: MSB position (DBC numbering)
  int length = 16;          ///< 1..64 bits
  bool big_endian = false;  ///< Motorola byte order
  bool is_signed = false;   ///< two's complement
  double scale = 1.0;       ///< physical = raw * scale + offset
  double offset = 0.0;
};
/// The highest byte index the field touches + 1 (the frame must be at least this long).
int bytes_needed(const BitField& f) noexcept;
/// Extracts and scales the field; false when the frame is too short.
bool decode_bitfield(const BitField& f, const std::uint8_t* data, std::size_t len, double& value) noexcept;

}  // namespace vmsim::hal::can
