// The real HAL code against real kernel devices: vcan (driven by can-utils) and uinput (a joystick
// and a force-feedback wheel), and `vmsim run` of the shipped rig scenarios with uinput devices as
// their rig files ask. Runs inside the qemu guest that run_qemu_tests.sh boots; on a host without
// vcan0 and /dev/uinput every test fails, loudly.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hal/can/can_source.h"
#include "hal/cli/devices_command.h"
#include "hal/evdev/evdev_source.h"
#include "hal/feedback.h"
#include "hal/rig/rig.h"
#include "tests/support/alloc_counter.h"
#include "uinput_device.h"

namespace vmsim::hal {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string hex(const std::uint8_t* d, std::size_t n) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[d[i] >> 4];
    s += digits[d[i] & 15];
  }
  return s;
}

std::string bjm_frame(double x, double y, std::uint16_t buttons, std::uint8_t sa = 0x33) {
  const auto d = can::encode_bjm(x, y, buttons);
  char id[16];
  std::snprintf(id, sizeof id, "%08X", can::j1939_id(can::kPgnBjm1, sa));
  return std::string(id) + "#" + hex(d.data(), d.size());
}

/// Polls `src` every 0.5 ms (as the runtime would at 2 kHz) until `done` or `timeout_s`.
bool poll_until(OperatorSource& src, OperatorInputs& in, double timeout_s,
                const std::function<bool()>& done) {
  const double end = now_s() + timeout_s;
  while (now_s() < end) {
    src.poll(now_s(), in);
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

class VmEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    ASSERT_EQ(::access("/dev/uinput", R_OK | W_OK), 0)
        << "no /dev/uinput: run this binary through run_qemu_tests.sh";
    ASSERT_EQ(sh("ip link show vcan0 >/dev/null 2>&1"), 0)
        << "no vcan0: run this binary through run_qemu_tests.sh";
  }
};
const auto* const kEnv = ::testing::AddGlobalTestEnvironment(new VmEnvironment);

can::CanSourceConfig bjm_config(double timeout_s = 2.0) {
  can::CanSourceConfig c;
  c.name = "arm";
  c.interface = "vcan0";
  c.source_address = 0x33;
  c.timeout_s = timeout_s;
  c.reopen_interval_s = 0.2;
  AxisMapping x;
  x.target = Channel::axis2;
  AxisMapping y;
  y.target = Channel::axis0;
  c.mapping.axes = {{0, x}, {1, y}};
  c.mapping.buttons = {{1, {0, false}}, {2, {1, false}}};
  return c;
}

void restore_vcan0() {
  sh("ip link add dev vcan0 type vcan 2>/dev/null; ip link set vcan0 mtu 72; ip link set vcan0 up");
}

// ----------------------------------------------------------------------------------------- CAN

TEST(VmCan, CansendFramesAreDecodedAndOtherSourceAddressesFiltered) {
  can::CanSource src(bjm_config());
  ASSERT_TRUE(src.open()) << src.status().last_fault;
  OperatorInputs in;
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.5, -0.25, 0x3)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; })) << src.status().last_fault;
  EXPECT_DOUBLE_EQ(in.axes[2], 0.5);
  EXPECT_DOUBLE_EQ(in.axes[0], -0.25);
  EXPECT_EQ(in.buttons, 0x3u);
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(-1.0, 1.0, 0, 0x34)), 0);  // another joystick
  ASSERT_EQ(sh("cansend vcan0 123#DEADBEEF"), 0);                      // unrelated traffic
  poll_until(src, in, 0.3, [] { return false; });
  EXPECT_DOUBLE_EQ(in.axes[2], 0.5) << "SA 0x34 must not reach the source";
  EXPECT_EQ(src.status().frames, 1u);
  EXPECT_EQ(src.status().rejected, 0u);
}

TEST(VmCan, CanplayerLogPlaysBackThenTheTimeoutGoesNeutral) {
  // A candump log: the lever moving out in 10 steps, one frame every 20 ms (a JS6000's rate).
  std::ofstream log("/tmp/bjm.log");
  for (int i = 1; i <= 10; ++i) {
    char ts[32];
    std::snprintf(ts, sizeof ts, "(%d.%06d)", 100 + (i * 20) / 1000, (i * 20000) % 1000000);
    log << ts << " vcan0 " << bjm_frame(0.1 * i, 0.0, 0) << "\n";
  }
  log.close();
  can::CanSource src(bjm_config(0.1));
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_EQ(sh("canplayer -I /tmp/bjm.log vcan0=vcan0 &"), 0);
  // Starting canplayer under emulation can take longer than timeout_s: that counts as one
  // "no frame since open" timeout, so the count is taken from the first frame on.
  ASSERT_TRUE(poll_until(src, in, 10.0, [&] { return in.valid; }));
  const auto timeouts_at_start = src.status().timeouts;
  ASSERT_TRUE(poll_until(src, in, 10.0, [&] { return in.axes[2] >= 0.999; }))
      << "frames seen: " << src.status().frames;
  EXPECT_TRUE(in.valid);
  EXPECT_EQ(src.status().frames, 10u);
  const auto timeouts_in_playback =
      src.status().timeouts - timeouts_at_start;  // 20 ms gaps: 0 unless the VM stalls
  // The log has ended: within timeout_s (plus one poll) the inputs are neutral, with a fault.
  const double last = now_s();
  ASSERT_TRUE(poll_until(src, in, 2.0, [&] { return !in.valid; }));
  const double gone = now_s() - last;
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_TRUE(src.status().fault);
  EXPECT_EQ(src.status().timeouts, timeouts_at_start + timeouts_in_playback + 1);
  EXPECT_STREQ(src.status().last_fault, "CAN timeout: no valid frame within timeout_s");
  std::printf(
      "[ info ] canplayer: 10 frames, %llu timeouts in playback; neutral %.3f s after the last poll that saw "
      "x = 1 (timeout 0.1 s)\n",
      static_cast<unsigned long long>(timeouts_in_playback), gone);
}

TEST(VmCan, GarbageErrorFramesAndErrorValuesAreRejectedAndCounted) {
  can::CanSource src(bjm_config());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.7, 0.0, 0)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  ASSERT_EQ(sh("cansend vcan0 0CFDD633#01020304"), 0);  // BJM with 4 bytes
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return src.status().rejected == 1; }));
  EXPECT_TRUE(in.valid) << "a short frame is dropped, the last good sample holds";
  // An error frame (CAN_ERR_FLAG | CAN_ERR_CRTL, controller error-passive): vcan delivers it to
  // sockets that ask for error frames. cansend takes "20000004#..." as an error frame.
  ASSERT_EQ(sh("cansend vcan0 20000004#0010000000000000"), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return src.status().error_frames == 1; }))
      << "error frames seen: " << src.status().error_frames;
  // An axis reporting 1022 (error): neutral at once.
  auto d = can::encode_bjm(0.7, 0.0, 0);
  can::encode_axis(d.data(), 0.0, 1022);
  ASSERT_EQ(sh("cansend vcan0 0CFDD633#" + hex(d.data(), 8)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return !in.valid; }));
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_STREQ(src.status().last_fault, "joystick axis reports an error (1022)");
  EXPECT_EQ(src.status().rejected, 2u);
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.2, 0.0, 0)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  EXPECT_DOUBLE_EQ(in.axes[2], 0.2);
}

TEST(VmCan, CanFdFramesOnAnFdInterface) {
  auto c = bjm_config();
  c.fd = true;
  can::CanSource src(c);
  ASSERT_TRUE(src.open()) << src.status().last_fault;
  OperatorInputs in;
  const auto d = can::encode_bjm(-0.6, 0.3, 0x2);
  // "##<flags>": a CAN FD frame (flags 1 = bit-rate switch), 12 bytes, the BJM in the first 8.
  ASSERT_EQ(sh("cansend vcan0 0CFDD633##1" + hex(d.data(), 8) + "00000000"), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; })) << src.status().last_fault;
  EXPECT_DOUBLE_EQ(in.axes[2], -0.6);
  EXPECT_DOUBLE_EQ(in.axes[0], 0.3);
  EXPECT_EQ(in.buttons, 0x2u);
}

TEST(VmCan, InterfaceDownIsSurvivedOnTheSameSocket) {
  can::CanSource src(bjm_config(0.1));
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.4, 0.0, 0)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  ASSERT_EQ(sh("ip link set vcan0 down"), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return !in.valid; }));
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_STREQ(src.status().last_fault, "CAN interface down (ENETDOWN)");
  EXPECT_FALSE(src.status().connected);
  const auto timeouts = src.status().timeouts;
  poll_until(src, in, 0.3, [] { return false; });  // down for longer than timeout_s
  EXPECT_STREQ(src.status().last_fault, "CAN interface down (ENETDOWN)") << "the cause stays visible";
  EXPECT_EQ(src.status().timeouts, timeouts) << "a down interface is its own fault, not a timeout";
  ASSERT_EQ(sh("ip link set vcan0 up"), 0);
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.6, 0.0, 0)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  EXPECT_DOUBLE_EQ(in.axes[2], 0.6);
  EXPECT_EQ(src.status().reconnects, 0u) << "ENETDOWN keeps the socket";
}

TEST(VmCan, DeletedInterfaceIsReopenedWhenItComesBack) {
  can::CanSource src(bjm_config());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.4, 0.0, 0)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  ASSERT_EQ(sh("ip link del vcan0"), 0);  // a USB adapter pulled out
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return !in.valid; }));
  EXPECT_DOUBLE_EQ(in.axes[2], 0.0);
  EXPECT_STREQ(src.status().last_fault, "CAN interface gone (ENODEV)");
  poll_until(src, in, 0.5, [] { return false; });
  EXPECT_STREQ(src.status().last_fault, "no such CAN interface");
  restore_vcan0();
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return src.status().reconnects == 1; }));
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(-0.3, 0.0, 0)), 0);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  EXPECT_DOUBLE_EQ(in.axes[2], -0.3);
}

TEST(VmCan, PollAllocatesNothingOnRealSockets) {
  can::CanSource src(bjm_config(0.05));
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.4, 0.0, 0)), 0);
  // Frames and a timeout on the real-time path.
  long allocations = 0;
  {
    test::Counting guard;
    poll_until(src, in, 0.3, [] { return false; });
    allocations = guard.allocations();
  }
  EXPECT_EQ(allocations, 0) << (test::counts_malloc() ? "" : "(operator new only in a sanitizer build)");
  EXPECT_EQ(src.status().timeouts, 1u);
}

// --------------------------------------------------------------------------------------- evdev

evdev::EvdevSourceConfig joystick_config() {
  evdev::EvdevSourceConfig c;
  c.name = "joystick";
  c.match.name = "vmsim test joystick";
  c.reopen_interval_s = 0.1;
  AxisMapping x;
  x.target = Channel::axis1;
  x.min = x.center = x.max = x.dead_zone = std::numeric_limits<double>::quiet_NaN();  // from absinfo
  AxisMapping y = x;
  y.target = Channel::axis3;
  y.invert = true;
  c.mapping.axes = {{ABS_X, x}, {ABS_Y, y}};
  c.mapping.buttons = {{BTN_TRIGGER, {2, false}}, {BTN_THUMB, {3, false}}};
  return c;
}

std::unique_ptr<test::UinputDevice> make_joystick() {
  return std::make_unique<test::UinputDevice>(
      "vmsim test joystick",
      std::vector<test::AbsAxis>{{ABS_X, -32768, 32767, 0, 0}, {ABS_Y, -32768, 32767, 0, 0}},
      std::vector<int>{BTN_TRIGGER, BTN_THUMB});
}

TEST(VmEvdev, JoystickAxesAndButtonsWithCalibrationFromTheDevice) {
  auto joy = make_joystick();
  evdev::EvdevSource src(joystick_config());
  ASSERT_TRUE(src.open()) << src.status().last_fault;
  OperatorInputs in;
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; })) << src.status().last_fault;
  EXPECT_EQ(src.device_path(), joy->event_path());
  joy->emit(EV_ABS, ABS_X, 32767);
  joy->emit(EV_ABS, ABS_Y, -16384);
  joy->emit(EV_KEY, BTN_THUMB, 1);
  joy->syn();
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return src.status().frames >= 1; }));
  EXPECT_NEAR(in.axes[1], 1.0, 1e-9);
  EXPECT_NEAR(in.axes[3], 16383.5 / 32767.5, 1e-9) << "inverted; the centre of -32768..32767 is -0.5";
  EXPECT_EQ(in.buttons, 1u << 3);
  EXPECT_FALSE(src.status().fault);
}

TEST(VmEvdev, SynDroppedResyncsToTheDevicesLastState) {
  auto joy = make_joystick();
  evdev::EvdevSource src(joystick_config());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  // 4000 frames without reading: the client buffer overflows, the kernel inserts SYN_DROPPED.
  for (int i = 0; i < 4000; ++i) {
    joy->emit(EV_ABS, ABS_X, (i % 2000) * 16);
    joy->syn();
  }
  joy->emit(EV_ABS, ABS_X, -32768);
  joy->emit(EV_KEY, BTN_TRIGGER, 1);
  joy->syn();
  poll_until(src, in, 0.2, [] { return false; });
  EXPECT_GE(src.status().resyncs, 1u);
  EXPECT_NEAR(in.axes[1], -1.0, 1e-9) << "the last value written, not a stale one";
  EXPECT_EQ(in.buttons, 1u << 2);
  std::printf("[ info ] SYN_DROPPED: %llu resyncs, %llu frames read of 4001 written\n",
              static_cast<unsigned long long>(src.status().resyncs),
              static_cast<unsigned long long>(src.status().frames));
}

TEST(VmEvdev, UnplugGoesNeutralInOnePollAndReplugIsTakenUp) {
  auto joy = make_joystick();
  evdev::EvdevSource src(joystick_config());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  joy->emit(EV_ABS, ABS_X, 32767);
  joy->emit(EV_KEY, BTN_TRIGGER, 1);
  joy->syn();
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.axes[1] > 0.99; }));
  joy->destroy();
  src.poll(now_s(), in);  // the very next poll
  EXPECT_FALSE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[1], 0.0);
  EXPECT_EQ(in.buttons, 0u);
  EXPECT_FALSE(src.status().connected);
  EXPECT_TRUE(src.status().fault);
  EXPECT_STREQ(src.status().last_fault, "input device unplugged (ENODEV)");
  poll_until(src, in, 0.3, [] { return false; });
  EXPECT_FALSE(in.valid);
  const double plug = now_s();
  joy->create();
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; })) << src.status().last_fault;
  std::printf("[ info ] replug: taken up %.3f s after the device came back (reopen_interval_s 0.1)\n",
              now_s() - plug);
  EXPECT_EQ(src.status().reconnects, 1u);
  EXPECT_FALSE(src.status().fault);
  joy->emit(EV_ABS, ABS_X, -32768);
  joy->syn();
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.axes[1] < -0.99; }));
}

TEST(VmEvdev, PollAllocatesNothingWithRealEventsAndResyncs) {
  auto joy = make_joystick();
  evdev::EvdevSource src(joystick_config());
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  long allocations = 0;
  {
    test::Counting guard;  // counts this (the polling) thread only
    for (int round = 0; round < 20; ++round) {
      for (int i = 0; i < (round == 10 ? 3000 : 5); ++i) {  // round 10 overflows the buffer
        joy->emit(EV_ABS, ABS_X, i * 7);
        joy->emit(EV_KEY, BTN_TRIGGER, i % 2);
        joy->syn();
      }
      src.poll(now_s(), in);
    }
    allocations = guard.allocations();
  }
  EXPECT_EQ(allocations, 0) << (test::counts_malloc() ? "" : "(operator new only in a sanitizer build)");
  EXPECT_GE(src.status().resyncs, 1u);
}

TEST(VmEvdev, ForceFeedbackWheelGetsConstantForceGainAndAutocentre) {
  test::UinputDevice wheel("vmsim test wheel", {{ABS_X, 0, 65535, 0, 32768}, {ABS_Z, 0, 255, 0, 255}},
                           {BTN_BASE}, true, 0x046d, 0xc24f);
  evdev::EvdevSourceConfig c;
  c.name = "wheel";
  c.match.vendor = 0x046d;
  c.match.product = 0xc24f;
  c.ff.enabled = true;
  c.ff.gain = 0.75;
  AxisMapping steer;
  steer.target = Channel::steering_wheel_angle;
  steer.min = steer.center = steer.max = steer.dead_zone = std::numeric_limits<double>::quiet_NaN();
  steer.full_scale = 7.853981633974483;
  AxisMapping pedal;
  pedal.target = Channel::throttle;
  pedal.unipolar = true;
  pedal.invert = true;
  pedal.min = 0;
  pedal.max = 255;
  pedal.dead_zone = 0;
  c.mapping.axes = {{ABS_X, steer}, {ABS_Z, pedal}};
  evdev::EvdevSource src(c);
  ASSERT_TRUE(src.open()) << src.status().last_fault;
  OperatorInputs in;
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.valid; }));
  EXPECT_NEAR(in.steering_wheel_angle_rad, 0.5 / 32767.5 * 7.853981633974483, 1e-9);
  EXPECT_DOUBLE_EQ(in.throttle, 0.0) << "pedal at rest reads 255, inverted";
  wheel.emit(EV_ABS, ABS_X, 0);
  wheel.emit(EV_ABS, ABS_Z, 0);
  wheel.syn();
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return in.throttle > 0.99; }));
  EXPECT_NEAR(in.steering_wheel_angle_rad, -7.853981633974483, 1e-9);

  // The runtime's feel: wheel turned right by 1 rad, automation pulling left with 0.4 N m.
  SteeringFeel feel;
  const double cmd = steering_torque_command(feel, -1.0, 0.0, 0.4);
  OperatorFeedback fb;
  fb.steering_torque = cmd;
  fb.centring_gain = 0.25;
  const auto want = constant_force(cmd, false);
  src.apply_feedback(fb);
  const auto seen = [&](std::int16_t level) {
    for (const auto& u : wheel.uploads())
      if (u.effect.type == FF_CONSTANT && u.effect.u.constant.level == level) return true;
    return false;
  };
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return seen(want.level); })) << src.ff_error();
  const auto ups = wheel.uploads();
  const auto& e = ups.back().effect;
  EXPECT_EQ(e.direction, 0x4000) << "direction 0 would give no force under ff-memless";
  EXPECT_EQ(e.replay.length, 0);
  EXPECT_GT(want.level, 0);
  const int id = e.id;
  fb.steering_torque = -0.5;
  src.apply_feedback(fb);
  ASSERT_TRUE(poll_until(src, in, 5.0, [&] { return seen(-16384); }));
  EXPECT_EQ(wheel.uploads().back().effect.id, id) << "updated in place, same effect id";
  bool gain = false, centre = false, play = false;
  ASSERT_TRUE(poll_until(src, in, 5.0,
                         [&] {
                           for (const auto& f : wheel.ff_events()) {
                             gain = gain || (f.code == FF_GAIN && f.value == ff_magnitude(0.75));
                             centre = centre || (f.code == FF_AUTOCENTER && f.value == ff_magnitude(0.25));
                             play = play || (f.code == id && f.value == 1);
                           }
                           return gain && centre && play;
                         }))
      << "gain " << gain << " autocentre " << centre << " play " << play;
  std::printf("[ info ] force feedback: %zu uploads, first level %d for command %.3f\n",
              wheel.uploads().size(), ups.front().effect.u.constant.level, cmd);
  src.close();
  EXPECT_GE(wheel.erases(), 1) << "the effect is erased (the force stops) on close";
}

// ----------------------------------------------------------------------------- rig and devices

TEST(VmRig, YamlRigWithAWheelAndACanJoystick) {
  test::UinputDevice wheel("vmsim rig wheel", {{ABS_X, 0, 1023, 0, 512}}, {BTN_BASE});
  std::ofstream("/tmp/rig.yaml") << R"(sources:
  - name: wheel
    type: evdev
    device: {name: "vmsim rig wheel"}
    axes:
      - {code: ABS_X, to: steering_wheel_angle, full_scale_rad: 2.0, min: 0, center: 512, max: 1023}
    buttons:
      - {code: BTN_BASE, bit: 7}
  - name: arm
    type: can
    interface: vcan0
    source_address: 0x33
    timeout_s: 2
    axes:
      - {field: y, to: axis1}
)";
  auto rig = make_rig(load_rig_config("/tmp/rig.yaml"));
  rig->open();
  OperatorInputs in;
  wheel.emit(EV_ABS, ABS_X, 1023);
  wheel.emit(EV_KEY, BTN_BASE, 1);
  wheel.syn();
  ASSERT_EQ(sh("cansend vcan0 " + bjm_frame(0.0, 0.8, 0)), 0);
  ASSERT_TRUE(poll_until(*rig, in, 5.0, [&] { return in.valid && in.axes[1] > 0.0 && in.buttons != 0; }))
      << rig->status().last_fault;
  EXPECT_DOUBLE_EQ(in.steering_wheel_angle_rad, 2.0);
  EXPECT_DOUBLE_EQ(in.axes[1], 0.8);
  EXPECT_EQ(in.buttons, 1u << 7);
  rig->close();
}

TEST(VmDevices, ListShowsAxesForceFeedbackAndCanInterfaces) {
  test::UinputDevice wheel("vmsim listed wheel", {{ABS_X, 0, 65535, 128, 32768}}, {BTN_BASE}, true);
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  DevicesOptions o;
  EXPECT_EQ(run_devices(o, f, stderr), 0);
  std::rewind(f);
  std::string text;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, f)) text += buf;
  std::fclose(f);
  EXPECT_NE(text.find("\"vmsim listed wheel\"  vendor 0x1234 product 0x5678"), std::string::npos) << text;
  EXPECT_NE(text.find("ABS_X          value   32768  range       0..65535    flat   128"), std::string::npos)
      << text;
  EXPECT_NE(text.find("force feedback (16 effects): FF_CONSTANT FF_GAIN FF_AUTOCENTER"), std::string::npos)
      << text;
  EXPECT_NE(text.find("vcan0    mtu 72 (CAN FD)"), std::string::npos) << text;
}

TEST(VmDevices, TheStandaloneBinaryMonitorsARig) {
  test::UinputDevice wheel("vmsim monitored wheel", {{ABS_X, 0, 1023, 0, 1023}}, {});
  std::ofstream("/tmp/mon.yaml")
      << "sources:\n  - name: w\n    type: evdev\n    device: {name: \"vmsim monitored wheel\"}\n"
         "    axes:\n      - {code: ABS_X, to: axis4}\n";
  ASSERT_EQ(sh("vmsim-devices devices check /tmp/mon.yaml > /tmp/check.txt"), 0);
  ASSERT_EQ(sh("vmsim-devices devices monitor --rig /tmp/mon.yaml --duration 0.5 --rate 20 > /tmp/mon.txt"),
            0);
  std::stringstream ss;
  ss << std::ifstream("/tmp/mon.txt").rdbuf();
  EXPECT_NE(ss.str().find("axis4 +1.000  valid | w: ok"), std::string::npos) << ss.str();
  EXPECT_EQ(sh("vmsim-devices devices check /nonexistent.yaml 2>/dev/null"), 2) << "bad input: exit code 2";
  std::ofstream("/tmp/bad.yaml")
      << "sources:\n  - {name: w, type: evdev, device: {name: x}, axes: [{code: ABS_X, to: axis9}]}\n";
  EXPECT_EQ(sh("vmsim-devices devices check /tmp/bad.yaml 2>/tmp/bad.txt"), 2);
  std::stringstream bad;
  bad << std::ifstream("/tmp/bad.txt").rdbuf();
  EXPECT_NE(bad.str().find("/tmp/bad.yaml:2:"), std::string::npos) << bad.str();
}

// ------------------------------------------------------ the shipped rig scenarios, run by vmsim

/// The columns of a vmsim CSV log (header "name [unit]"), by name.
std::map<std::string, std::vector<double>> read_log(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  if (!std::getline(f, line)) return cols;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell.substr(0, cell.find(" [")));
  while (std::getline(f, line)) {
    std::stringstream row(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(row, cell, ',') && i < names.size(); ++i)
      cols[names[i]].push_back(std::strtod(cell.c_str(), nullptr));
  }
  return cols;
}

std::string read_text(const std::string& path) {
  std::stringstream ss;
  ss << std::ifstream(path).rdbuf();
  return ss.str();
}

/// Waits until the device's node exists (devtmpfs creates it just after UI_DEV_CREATE returns), so
/// that the run finds the device when it opens its sources.
void wait_for_node(const test::UinputDevice& dev) {
  for (int i = 0; i < 200 && (dev.event_path().empty() || ::access(dev.event_path().c_str(), R_OK) != 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(::access(dev.event_path().c_str(), R_OK), 0) << dev.event_path();
}

/// `vmsim run` of a shipped scenario (copied to /scenarios by run_qemu_tests.sh) for 0.5 s in SIL
/// (emulated, it takes about 4 times as long: 0.4 s to start, the rest simulating).
void run_scenario(const std::string& name, const std::string& out) {
  ASSERT_EQ(::access("/bin/vmsim", X_OK), 0) << "no vmsim in the guest: give run_qemu_tests.sh --vmsim";
  const double t0 = now_s();
  const int rc = sh("vmsim run /scenarios/" + name + ".yaml --mode sil --duration 0.5 -q --out " + out +
                    " 2>" + out + ".err");
  std::printf("[ info ] vmsim run %s: 0.5 s simulated in %.2f s wall (rc %d)\n", name.c_str(), now_s() - t0,
              rc);
  ASSERT_EQ(rc, 0) << read_text(out + ".err");
  const std::string summary = read_text(out + "/summary.json");
  EXPECT_NE(summary.find("\"connected\": true,\n      \"fault\": false,"), std::string::npos)
      << "the rig's device is connected and healthy in the run's summary:\n"
      << summary;
}

TEST(VmRun, RigTruckTheWheelAndPedalsDriveTheTruckAndTheWheelFeelsTheCentring) {
  // What scenarios/rig/g29_wheel.yaml asks for: the G29's name and ids, force feedback. The wheel
  // stands a quarter of the way to its left lock (ABS_X reads its minimum at the left), the
  // throttle is floored and the brake released (both pedals read their maximum at rest).
  test::UinputDevice wheel("Logitech G29 Driving Force Racing Wheel",
                           {{ABS_X, 0, 65535, 0, 16384}, {ABS_Z, 0, 255, 0, 0}, {ABS_RZ, 0, 255, 0, 255}}, {},
                           true, 0x046d, 0xc24f);
  wait_for_node(wheel);
  run_scenario("rig_truck", "/tmp/rig_truck");
  auto log = read_log("/tmp/rig_truck/log.csv");
  ASSERT_GE(log["t"].size(), 45u);
  const std::size_t end = log["t"].size() - 1;
  const double angle = (16384 - 32767.5) / 32767.5 * -7.854;  // inverted: positive to the left
  EXPECT_NEAR(log["operator.steering_wheel_angle_rad"][1], angle, 1e-6);
  EXPECT_NEAR(log["operator.steering_wheel_angle_rad"][end], angle, 1e-6);
  EXPECT_DOUBLE_EQ(log["operator.throttle"][end], 1.0);
  EXPECT_DOUBLE_EQ(log["operator.brake"][end], 0.0);
  EXPECT_DOUBLE_EQ(log["operator.valid"][end], 1.0);
  EXPECT_GT(log["chassis_vx_B_mps"][end], 0.1) << "the throttle drives the truck";
  EXPECT_GT(log["road_wheel_angle_fl_rad"][end], 0.01) << "the wheel steers it left";
  std::printf("[ info ] rig_truck after 0.5 s: %.3f m/s, road wheel %.4f rad\n", log["chassis_vx_B_mps"][end],
              log["road_wheel_angle_fl_rad"][end]);
  const auto ups = wheel.uploads();
  ASSERT_FALSE(ups.empty()) << "the run's steering feel reaches the wheel";
  EXPECT_LT(ups.back().effect.u.constant.level, 0) << "the centring spring pulls the wheel back to the right";
  EXPECT_EQ(ups.back().effect.direction, 0x4000);
}

TEST(VmRun, RigArmTheJoystickWorksTheArm) {
  // scenarios/rig/gamepad.yaml takes /dev/input/vmsim-joystick (the udev link of docs/hal.md): made
  // here by hand. The left stick is pushed fully forward: reach out at full speed.
  test::UinputDevice pad("vmsim test gamepad",
                         {{ABS_X, -32768, 32767, 0, 0},
                          {ABS_Y, -32768, 32767, 0, -32768},
                          {ABS_RX, -32768, 32767, 0, 0},
                          {ABS_RY, -32768, 32767, 0, 0}},
                         {});
  wait_for_node(pad);
  ::unlink("/dev/input/vmsim-joystick");
  ASSERT_EQ(::symlink(pad.event_path().c_str(), "/dev/input/vmsim-joystick"), 0) << std::strerror(errno);
  run_scenario("rig_arm", "/tmp/rig_arm");
  ::unlink("/dev/input/vmsim-joystick");
  auto log = read_log("/tmp/rig_arm/log.csv");
  ASSERT_GE(log["t"].size(), 45u);
  const std::size_t end = log["t"].size() - 1;
  for (std::size_t i = 1; i <= end; i += end / 4) {
    EXPECT_DOUBLE_EQ(log["operator.axis0"][i], 1.0) << "row " << i;
    EXPECT_DOUBLE_EQ(log["operator.axis1"][i], 0.0) << "row " << i << ": in the dead zone";
    EXPECT_DOUBLE_EQ(log["operator.axis2"][i], 0.0) << "row " << i;
    EXPECT_DOUBLE_EQ(log["operator.axis3"][i], 0.0) << "row " << i;
    EXPECT_DOUBLE_EQ(log["operator.valid"][i], 1.0) << "row " << i;
  }
  const double reach = log["tool_reach_m"][end] - log["tool_reach_m"][0];
  std::printf("[ info ] rig_arm after 0.5 s of full stick: reach +%.3f m (command 0.3 m/s)\n", reach);
  EXPECT_GT(reach, 0.05) << "the arm reaches out";
  EXPECT_LT(reach, 0.5 * 0.3 + 0.05) << "at most the commanded speed";
}

}  // namespace
}  // namespace vmsim::hal
