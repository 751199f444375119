#include "hal/can/j1939.h"

#include <gtest/gtest.h>

namespace vmsim::hal::can {
namespace {

TEST(J1939, IdentifierParts) {
  EXPECT_EQ(j1939_id(kPgnBjm1, 0x33), 0x0CFDD633u) << "priority 3, PGN 0xFDD6, SA 0x33";
  EXPECT_EQ(j1939_pgn(0x0CFDD633u), 0xFDD6u);
  EXPECT_EQ(j1939_source_address(0x0CFDD633u), 0x33u);
  EXPECT_EQ(j1939_pgn(0x18EA2233u), 0xEA00u) << "PDU1: the PS byte is a destination, not part of the PGN";
  EXPECT_EQ(bjm_pgn(2), 0xFDD8u);
  EXPECT_EQ(ejm_pgn(3), 0xFDDBu);
}

TEST(J1939, DecodesTheDesignDocumentsExampleFrame) {
  // The example frame of runtime-hal-dds.md §3.6, "cansend vcan0 0CFDD633#0105C8000F000000",
  // decoded by hand.
  const std::uint8_t d[8] = {0x01, 0x05, 0xC8, 0x00, 0x0F, 0x00, 0x00, 0x00};
  JoystickMessage m;
  ASSERT_TRUE(decode_bjm(d, 8, m));
  // X: b0 = 0x01 -> neutral 01, neg 00, pos 00, LSBs 00; b1 = 0x05 -> magnitude 20 but neutral: 0.
  EXPECT_EQ(m.axes[0].state, FieldState::ok);
  EXPECT_DOUBLE_EQ(m.axes[0].position, 0.0);
  // Y: b0 = 0xC8 -> neutral 00, neg 10 (error).
  EXPECT_EQ(m.axes[1].state, FieldState::error);
}

TEST(J1939, RoundTripOfPositionsAndButtons) {
  for (double x : {-1.0, -0.5, -0.001, 0.0, 0.25, 1.0}) {
    for (double y : {-0.75, 0.0, 0.999}) {
      const auto d = encode_bjm(x, y, 0x0A5);  // buttons 1, 3, 6, 8
      JoystickMessage m;
      ASSERT_TRUE(decode_bjm(d.data(), d.size(), m));
      EXPECT_EQ(m.axes[0].state, FieldState::ok);
      EXPECT_NEAR(m.axes[0].position, x, 5e-4);
      EXPECT_NEAR(m.axes[1].position, y, 5e-4);
      for (int n = 1; n <= 12; ++n) {
        EXPECT_EQ(m.pressed[static_cast<std::size_t>(n - 1)], ((0x0A5 >> (n - 1)) & 1) != 0)
            << "button " << n;
        EXPECT_EQ(m.button_state[static_cast<std::size_t>(n - 1)], FieldState::ok);
      }
    }
  }
}

TEST(J1939, ButtonBitPositionsFollowTheStandard) {
  // Button 1 is byte 6 bits 7-8; button 4 byte 6 bits 1-2; button 5 byte 7 bits 7-8; 12: byte 8 bits 1-2.
  EXPECT_EQ(encode_bjm(0, 0, 1u << 0)[5], 0x40);
  EXPECT_EQ(encode_bjm(0, 0, 1u << 3)[5], 0x01);
  EXPECT_EQ(encode_bjm(0, 0, 1u << 4)[6], 0x40);
  EXPECT_EQ(encode_bjm(0, 0, 1u << 11)[7], 0x01);
  // Axis: +100 % = magnitude 1000 = 0b1111101000: LSBs 00 in b0 bits 7-8, 0xFA in b1, positive status.
  const auto d = encode_bjm(1.0, 0.0, 0);
  EXPECT_EQ(d[0], 0x10);
  EXPECT_EQ(d[1], 0xFA);
}

TEST(J1939, ErrorNotAvailableAndInconsistentFields) {
  std::uint8_t d[8] = {};
  JoystickMessage m;
  encode_axis(d, 0.0, 1022);
  encode_axis(d + 2, 0.0, 1023);
  ASSERT_TRUE(decode_bjm(d, 8, m));
  EXPECT_EQ(m.axes[0].state, FieldState::error);
  EXPECT_EQ(m.axes[1].state, FieldState::not_available);

  encode_axis(d, 0.5);
  d[0] |= 0x04;  // negative status on as well as positive: contradictory
  ASSERT_TRUE(decode_bjm(d, 8, m));
  EXPECT_EQ(m.axes[0].state, FieldState::inconsistent);

  d[0] = 0x00;  // no neutral, no direction, magnitude 0x40 << 2 = 256
  d[1] = 0x40;
  ASSERT_TRUE(decode_bjm(d, 8, m));
  EXPECT_EQ(m.axes[0].state, FieldState::inconsistent) << "off neutral without a direction";

  d[0] = 0x10 | 0x40;  // positive, magnitude LSBs 01
  d[1] = 0xFF;         // magnitude 1021: above 1000 but not a code
  ASSERT_TRUE(decode_bjm(d, 8, m));
  EXPECT_EQ(m.axes[0].state, FieldState::inconsistent);

  d[5] = 0x80;  // button 1: status 10 = error
  ASSERT_TRUE(decode_bjm(d, 8, m));
  EXPECT_EQ(m.button_state[0], FieldState::error);
  EXPECT_FALSE(m.pressed[0]);

  EXPECT_FALSE(decode_bjm(d, 7, m)) << "short frame";
}

TEST(J1939, ExtendedJoystickMessageHasThreeAxes) {
  const auto d = encode_ejm(0.1, -0.2, 0.3);
  JoystickMessage m;
  ASSERT_TRUE(decode_ejm(d.data(), 8, m));
  EXPECT_EQ(m.num_axes, 3);
  EXPECT_EQ(m.num_buttons, 0);
  EXPECT_NEAR(m.axes[0].position, 0.1, 1e-9);
  EXPECT_NEAR(m.axes[1].position, -0.2, 1e-9);
  EXPECT_NEAR(m.axes[2].position, 0.3, 1e-9);
}

TEST(BitField, LittleAndBigEndianSignedAndScaled) {
  const std::uint8_t d[8] = {0x34, 0x12, 0xFE, 0xFF, 0x80, 0x00, 0x00, 0x05};
  double v = 0;
  ASSERT_TRUE(decode_bitfield({0, 16, false, false, 1.0, 0.0}, d, 8, v));
  EXPECT_EQ(v, 0x1234);
  ASSERT_TRUE(decode_bitfield({16, 16, false, true, 0.5, 1.0}, d, 8, v));
  EXPECT_EQ(v, -2 * 0.5 + 1.0) << "0xFFFE signed = -2";
  // Motorola: MSB at bit 7 of byte 0 (DBC start bit 7), 16 bits: 0x3412.
  ASSERT_TRUE(decode_bitfield({7, 16, true, false, 1.0, 0.0}, d, 8, v));
  EXPECT_EQ(v, 0x3412);
  ASSERT_TRUE(decode_bitfield({39, 1, false, false, 1.0, 0.0}, d, 8, v));
  EXPECT_EQ(v, 1) << "a one-bit button at bit 39 (byte 4 bit 7)";
  ASSERT_TRUE(decode_bitfield({56, 4, false, false, 1.0, 0.0}, d, 8, v));
  EXPECT_EQ(v, 5);
  EXPECT_FALSE(decode_bitfield({56, 16, false, false, 1.0, 0.0}, d, 8, v)) << "runs past the frame";
  EXPECT_FALSE(decode_bitfield({0, 16, false, false, 1.0, 0.0}, d, 1, v)) << "frame too short";
  EXPECT_EQ(bytes_needed({7, 16, true, false, 1.0, 0.0}), 2);
  EXPECT_EQ(bytes_needed({3, 12, true, false, 1.0, 0.0}), 2);
}

}  // namespace
}  // namespace vmsim::hal::can
