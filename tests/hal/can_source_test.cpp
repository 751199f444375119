// The CAN source against socketpair(AF_UNIX, SOCK_SEQPACKET) "interfaces": message boundaries are
// kept, so 16-byte writes read as classic frames and 72-byte writes as CAN FD frames.
#include "hal/can/can_source.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "tests/support/alloc_counter.h"

namespace vmsim::hal::can {
namespace {

/// Hands out socketpair ends as "CAN sockets"; the test writes frames into the other end.
struct FakeBus {
  int peer = -1;
  bool available = true;
  int opens = 0;
  ~FakeBus() {
    if (peer >= 0) ::close(peer);
  }
  SocketOpener opener() {
    return [this](const char** error) {
      if (!available) {
        *error = "no such CAN interface";
        return -1;
      }
      int sv[2];
      if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv) != 0) return -1;
      if (peer >= 0) ::close(peer);
      peer = sv[1];
      ++opens;
      return sv[0];
    };
  }
  void unplug() {
    ::close(peer);
    peer = -1;
    available = false;
  }
  void send(std::uint32_t id, const std::uint8_t* data, std::uint8_t len) const {
    can_frame f{};
    f.can_id = id;
    f.len = len;
    std::memcpy(f.data, data, len);
    ASSERT_EQ(::write(peer, &f, sizeof f), static_cast<ssize_t>(CAN_MTU));
  }
  void send_fd(std::uint32_t id, const std::uint8_t* data, std::uint8_t len) const {
    canfd_frame f{};
    f.can_id = id;
    f.len = len;
    std::memcpy(f.data, data, len);
    ASSERT_EQ(::write(peer, &f, sizeof f), static_cast<ssize_t>(CANFD_MTU));
  }
  void send_bjm(double x, double y, std::uint16_t buttons, std::uint8_t sa = 0x33) const {
    const auto d = encode_bjm(x, y, buttons);
    send(CAN_EFF_FLAG | j1939_id(kPgnBjm1, sa), d.data(), 8);
  }
};

CanSourceConfig bjm_config() {
  CanSourceConfig c;
  c.name = "arm";
  c.interface = "vcan0";
  c.source_address = 0x33;
  c.timeout_s = 0.1;
  c.reopen_interval_s = 0.5;
  AxisMapping x;
  x.target = Channel::axis2;
  AxisMapping y;
  y.target = Channel::axis0;
  y.invert = true;
  c.mapping.axes = {{0, x}, {1, y}};
  c.mapping.buttons = {{1, {0, false}}, {12, {5, false}}};
  return c;
}

TEST(CanSource, DecodesBjmFramesFromTheConfiguredSourceAddress) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  bus.send_bjm(0.5, -0.25, 0x801);   // buttons 1 and 12
  bus.send_bjm(-1.0, 1.0, 0, 0x34);  // another joystick: ignored
  const auto& st = src.poll(0.0, in);
  EXPECT_TRUE(in.valid);
  EXPECT_TRUE(st.connected);
  EXPECT_FALSE(st.fault);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.5);
  EXPECT_DOUBLE_EQ(in.axes[0], 0.25) << "inverted";
  EXPECT_EQ(in.buttons, (1u << 0) | (1u << 5));
  EXPECT_EQ(st.frames, 1u);
  EXPECT_EQ(st.rejected, 0u);
}

TEST(CanSource, HoldsTheLastSampleThenTimesOutToNeutralAndRecovers) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  bus.send_bjm(0.8, 0.0, 0);
  src.poll(1.0, in);
  src.poll(1.09375, in);  // 94 ms: still within the 100 ms timeout
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.8);
  const auto& st = src.poll(1.1015625, in);  // past it: neutral at once
  EXPECT_FALSE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_TRUE(st.fault);
  EXPECT_EQ(st.timeouts, 1u);
  src.poll(1.2, in);
  EXPECT_EQ(src.status().timeouts, 1u) << "one timeout per outage";
  bus.send_bjm(0.1, 0.0, 0);
  src.poll(1.3, in);
  EXPECT_TRUE(in.valid);
  EXPECT_FALSE(src.status().fault);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.1);
}

TEST(CanSource, NoFrameAtAllSinceOpenIsATimeoutToo) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  src.poll(0.0, in);
  EXPECT_FALSE(in.valid);
  EXPECT_FALSE(src.status().fault) << "not yet: the joystick has timeout_s to speak";
  src.poll(0.2, in);
  EXPECT_TRUE(src.status().fault);
  EXPECT_EQ(src.status().timeouts, 1u);
}

TEST(CanSource, AFaultAfterValidFramesIsNotReportedAsNoFrameSinceOpen) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  bus.send_bjm(0.5, 0.0, 0);
  src.poll(0.0, in);
  auto d = encode_bjm(0.5, 0.0, 0);
  encode_axis(d.data(), 0.0, 1022);
  bus.send(CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33), d.data(), 8);
  for (double t = 0.01; t < 1.0; t += 0.01) src.poll(t, in);
  EXPECT_FALSE(in.valid);
  EXPECT_STREQ(src.status().last_fault, "joystick axis reports an error (1022)");
  EXPECT_EQ(src.status().timeouts, 0u) << "the device said what is wrong: that is not a timeout";
}

TEST(CanSource, ErrorAndNotAvailableValuesGoNeutralAtOnce) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  bus.send_bjm(0.6, 0.0, 0);
  src.poll(0.0, in);
  ASSERT_TRUE(in.valid);
  auto d = encode_bjm(0.6, 0.0, 0);
  encode_axis(d.data(), 0.0, 1022);
  bus.send(CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33), d.data(), 8);
  src.poll(0.01, in);
  EXPECT_FALSE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_TRUE(src.status().fault);
  EXPECT_STREQ(src.status().last_fault, "joystick axis reports an error (1022)");
  EXPECT_EQ(src.status().rejected, 1u);
  encode_axis(d.data(), 0.0, 1023);
  bus.send(CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33), d.data(), 8);
  src.poll(0.02, in);
  EXPECT_FALSE(in.valid);
  EXPECT_STREQ(src.status().last_fault, "joystick axis not available (1023)");
  bus.send_bjm(0.3, 0.0, 0);
  src.poll(0.03, in);
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.3);
}

TEST(CanSource, GarbageIsRejectedAndCounted) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(::write(bus.peer, junk, sizeof junk), 5);  // neither 16 nor 72 bytes
  const auto d = encode_bjm(0.5, 0.0, 0);
  bus.send(CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33), d.data(), 4);     // BJM with 4 bytes
  bus.send_fd(CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33), d.data(), 8);  // FD on a classic source
  can_frame bad{};
  bad.can_id = CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33);
  bad.len = 15;  // length field out of range
  ASSERT_EQ(::write(bus.peer, &bad, sizeof bad), static_cast<ssize_t>(CAN_MTU));
  src.poll(0.0, in);
  EXPECT_EQ(src.status().rejected, 4u);
  EXPECT_EQ(src.status().frames, 0u);
  EXPECT_FALSE(in.valid);
}

TEST(CanSource, ErrorFramesAreCountedAndBusOffIsAFault) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  std::uint8_t e[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 0, 0};
  bus.send(CAN_ERR_FLAG | CAN_ERR_CRTL, e, CAN_ERR_DLC);
  bus.send_bjm(0.2, 0.0, 0);
  src.poll(0.0, in);
  EXPECT_EQ(src.status().error_frames, 1u);
  EXPECT_TRUE(in.valid) << "an error-passive warning alone does not stop valid frames";
  bus.send(CAN_ERR_FLAG | CAN_ERR_BUSOFF, e, CAN_ERR_DLC);
  src.poll(0.01, in);
  EXPECT_EQ(src.status().error_frames, 2u);
  EXPECT_STREQ(src.status().last_fault, "CAN bus-off");
}

TEST(CanSource, CanFdFramesWhenEnabled) {
  FakeBus bus;
  auto c = bjm_config();
  c.fd = true;
  CanSource src(c, bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  std::uint8_t d[12] = {};
  const auto b = encode_bjm(-0.4, 0.0, 0);
  std::memcpy(d, b.data(), 8);
  bus.send_fd(CAN_EFF_FLAG | j1939_id(kPgnBjm1, 0x33), d, 12);
  src.poll(0.0, in);
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], -0.4);
}

TEST(CanSource, VanishedInterfaceIsReopenedAtABoundedRate) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  bus.send_bjm(0.9, 0.0, 0);
  src.poll(0.0, in);
  ASSERT_TRUE(in.valid);
  bus.unplug();
  src.poll(0.0005, in);  // the next HAL period: neutral, fault
  EXPECT_FALSE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_FALSE(src.status().connected);
  EXPECT_TRUE(src.status().fault);
  for (double t = 0.001; t < 2.0; t += 0.0005) src.poll(t, in);
  EXPECT_EQ(bus.opens, 1) << "the interface is still away";
  EXPECT_STREQ(src.status().last_fault, "no such CAN interface");
  bus.available = true;
  src.poll(2.6, in);  // at most reopen_interval_s after the interface is back
  EXPECT_EQ(bus.opens, 2);
  EXPECT_EQ(src.status().reconnects, 1u);
  bus.send_bjm(0.4, 0.0, 0);
  src.poll(2.601, in);
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[2], 0.4);
}

TEST(CanSource, GenericLayoutWithTwoIdentifiers) {
  FakeBus bus;
  CanSourceConfig c;
  c.name = "own-layout";
  c.protocol = Protocol::generic;
  c.timeout_s = 0.05;
  CanSignal x;
  x.id = 0x181;
  x.field = {0, 16, false, true, 1.0, 0.0};
  x.valid_min = -1000;
  x.valid_max = 1000;
  CanSignal y = x;
  y.id = 0x18FF1234;
  y.extended = true;
  y.field = {7, 12, true, false, 1.0, -2048.0};
  y.valid_min = -2048;
  y.valid_max = 2047;
  CanSignal btn;
  btn.id = 0x181;
  btn.field = {16, 1, false, false, 1.0, 0.0};
  c.axis_signals = {x, y};
  c.button_signals = {btn};
  AxisMapping ax;
  ax.target = Channel::axis1;
  ax.min = -1000;
  ax.center = 0;
  ax.max = 1000;
  AxisMapping ay = ax;
  ay.target = Channel::axis3;
  ay.min = -2048;
  ay.max = 2047;
  c.mapping.axes = {{0, ax}, {1, ay}};
  c.mapping.buttons = {{0, {2, false}}};
  CanSource src(c, bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  const std::uint8_t f1[3] = {0x0C, 0xFE, 0x01};  // x = -500, button pressed
  bus.send(0x181, f1, 3);
  src.poll(0.0, in);
  EXPECT_FALSE(in.valid) << "the second identifier has not been seen yet";
  const std::uint8_t f2[2] = {0xC0, 0x00};  // Motorola 12 bits: 0xC00 = 3072, -2048 -> 1024
  bus.send(CAN_EFF_FLAG | 0x18FF1234, f2, 2);
  src.poll(0.01, in);
  ASSERT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[1], -0.5);
  EXPECT_NEAR(in.axes[3], 1024.0 / 2047.0, 1e-12);
  EXPECT_EQ(in.buttons, 1u << 2);
  const std::uint8_t f3[3] = {0xD0, 0x07, 0x00};  // x = 2000: outside the valid range
  bus.send(0x181, f3, 3);
  src.poll(0.02, in);
  EXPECT_FALSE(in.valid);
  EXPECT_STREQ(src.status().last_fault, "CAN signal outside its valid range");
  bus.send(0x181, f1, 3);
  src.poll(0.03, in);
  EXPECT_TRUE(in.valid);
  src.poll(0.07, in);
  EXPECT_FALSE(in.valid) << "0x18FF1234 last seen at 0.01: older than 50 ms";
}

TEST(CanSource, ConfigErrorsNameTheSource) {
  auto c = bjm_config();
  c.mapping.axes[0].source = 2;  // theta: EJM only
  EXPECT_THROW(
      {
        try {
          CanSource s(c);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("CAN source 'arm'"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  c = bjm_config();
  c.mapping.buttons[0].source = 13;
  EXPECT_THROW(CanSource{c}, std::invalid_argument);
}

TEST(CanSource, PollAllocatesNothing) {
  FakeBus bus;
  CanSource src(bjm_config(), bus.opener());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  double t = 0.0;
  {
    test::Counting guard;
    for (int i = 0; i < 2000; ++i, t += 0.0005) {
      if (i % 20 == 0) bus.send_bjm(0.001 * i / 20, 0.0, 1);
      src.poll(t, in);
    }
    bus.unplug();  // loss and reopen attempts on the real-time path too
    for (int i = 0; i < 4000; ++i, t += 0.0005) src.poll(t, in);
    bus.available = true;
    for (int i = 0; i < 10; ++i, t += 0.0005) src.poll(t, in);
    EXPECT_EQ(guard.allocations(), 0)
        << (test::counts_malloc() ? "" : "(operator new only in a sanitizer build)");
  }
  EXPECT_EQ(bus.opens, 2);
}

}  // namespace
}  // namespace vmsim::hal::can
