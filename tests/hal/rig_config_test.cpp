#include <gtest/gtest.h>
#include <linux/input.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "hal/rig/rig.h"
#include "tests/support/alloc_counter.h"

namespace vmsim::hal {
namespace {

const char* kRig = R"(# a rig: wheel and pedals over evdev, the arm joystick on CAN
steering_feel:
  stiffness_Nm_per_rad: 0.5
sources:
  - name: wheel
    type: evdev
    device: {name: "Logitech G29 Driving Force Racing Wheel", vendor: 0x046d, product: 0xc24f}
    grab: true
    force_feedback: {gain: 0.8, invert: true}
    axes:
      - {code: ABS_X, to: steering_wheel_angle, full_scale_rad: 7.85}
      - {code: ABS_Z, to: throttle, invert: true}
      - {code: ABS_RZ, to: brake, min: 10, max: 245, dead_zone: 0.02}
    buttons:
      - {code: BTN_TRIGGER, bit: 0}
  - name: arm
    type: can
    interface: can0
    source_address: 0x33
    timeout_s: 0.1
    axes:
      - {field: x, to: axis2, dead_zone: 0.05}
      - {field: y, to: axis0, invert: true, filter_tau_s: 0.02}
    buttons:
      - {button: 1, bit: 4}
  - name: tool
    type: can
    interface: can0
    protocol: generic
    fd: true
    axes:
      - {id: 0x18FF0133, extended: true, start_bit: 0, length: 16, signed: true, min: -1000, center: 0, max: 1000, to: axis3}
    buttons:
      - {id: 0x18FF0133, extended: true, start_bit: 16, length: 1, bit: 5}
)";

std::string error_of(const std::string& yaml) {
  try {
    parse_rig_config(yaml, "rig.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RigConfig, ReadsEveryBackend) {
  const RigConfig rig = parse_rig_config(kRig, "rig.yaml");
  ASSERT_EQ(rig.sources.size(), 3u);
  EXPECT_DOUBLE_EQ(rig.steering_feel.stiffness_Nm_per_rad, 0.5);
  const auto& w = std::get<evdev::EvdevSourceConfig>(rig.sources[0]);
  EXPECT_EQ(w.name, "wheel");
  EXPECT_EQ(w.match.vendor, 0x046d);
  EXPECT_EQ(w.match.product, 0xc24f);
  EXPECT_TRUE(w.grab);
  EXPECT_TRUE(w.ff.enabled);
  EXPECT_TRUE(w.ff.invert);
  EXPECT_DOUBLE_EQ(w.ff.gain, 0.8);
  ASSERT_EQ(w.mapping.axes.size(), 3u);
  EXPECT_EQ(w.mapping.axes[0].source, ABS_X);
  EXPECT_DOUBLE_EQ(w.mapping.axes[0].map.full_scale, 7.85);
  EXPECT_TRUE(std::isnan(w.mapping.axes[0].map.min)) << "from the device";
  EXPECT_TRUE(w.mapping.axes[1].map.unipolar) << "pedals default to unipolar";
  EXPECT_TRUE(w.mapping.axes[1].map.invert);
  EXPECT_DOUBLE_EQ(w.mapping.axes[2].map.min, 10);
  EXPECT_EQ(w.mapping.buttons[0].source, BTN_TRIGGER);
  const auto& a = std::get<can::CanSourceConfig>(rig.sources[1]);
  EXPECT_EQ(a.protocol, can::Protocol::j1939_bjm);
  EXPECT_EQ(a.source_address, 0x33);
  EXPECT_EQ(a.mapping.axes[1].source, 1);
  EXPECT_DOUBLE_EQ(a.mapping.axes[1].map.filter_tau_s, 0.02);
  EXPECT_DOUBLE_EQ(a.mapping.axes[0].map.min, -1.0);
  EXPECT_EQ(a.mapping.buttons[0].source, 1);
  const auto& t = std::get<can::CanSourceConfig>(rig.sources[2]);
  EXPECT_EQ(t.protocol, can::Protocol::generic);
  EXPECT_TRUE(t.fd);
  EXPECT_EQ(t.axis_signals[0].id, 0x18FF0133u);
  EXPECT_TRUE(t.axis_signals[0].field.is_signed);
  EXPECT_EQ(t.button_signals[0].field.start_bit, 16);
}

TEST(RigConfig, ErrorsNameFileLineKeyAndValue) {
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: can, interface: can0, axes: [{field: x, to: axis0, "
                     "dead_zone: 1.5}]}\n"),
            "rig.yaml:2:83: sources[0].axes[0].dead_zone: '1.5' is outside [0, 0.95]");
  EXPECT_EQ(error_of("sources:\n  - name: a\n    type: evdev\n    device: {name: x}\n    axes:\n      - "
                     "{code: ABS_Q, to: axis0}\n"),
            "rig.yaml:6:16: sources[0].axes[0].code: 'ABS_Q' is not an absolute axis (ABS_X, ABS_RZ, ...)");
  EXPECT_EQ(error_of("sources:\n  - name: a\n    type: evdev\n    device: {name: x}\n    axis: []\n"),
            "rig.yaml:5:5: sources[0].axis: unknown key");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: joystick}\n"),
            "rig.yaml:2:21: sources[0].type: 'joystick' is not evdev, can or replay");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: can, interface: can0, axes: [{field: x, to: wheel}]}\n"),
            "rig.yaml:2:65: sources[0].axes[0].to: 'wheel' is not a channel (steering_wheel_angle, throttle, "
            "brake, "
            "clutch, axis0..axis7)");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: can, interface: can0, source_address: 300, axes: "
                     "[{field: x, to: axis0}]}\n"),
            "rig.yaml:2:59: sources[0].source_address: '300' is outside [0, 253]");
  EXPECT_NE(error_of("sources: [\n").find("rig.yaml:2:1: YAML syntax"), std::string::npos)
      << error_of("sources: [\n");
  EXPECT_EQ(error_of("{}\n"), "rig.yaml:1:1: sources: missing (required)");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: evdev, device: {}}\n"),
            "rig.yaml:2:36: sources[0].device: give at least one of path, name, vendor, product");
}

TEST(RigConfig, OneChannelOneSource) {
  const std::string two = R"(sources:
  - {name: a, type: can, interface: can0, axes: [{field: x, to: axis0}]}
  - {name: b, type: can, interface: can1, axes: [{field: y, to: axis0}]}
)";
  EXPECT_EQ(error_of(two), "rig.yaml:3:5: sources[1].axes: a channel is already fed by source 'a'");
  const std::string same =
      "sources:\n  - {name: a, type: can, interface: can0, axes: [{field: x, to: axis0}, {field: y, to: "
      "axis0}]}\n";
  EXPECT_NE(error_of(same).find("sources[0].axes[1].to: the channel is already the target of axes[0]"),
            std::string::npos)
      << error_of(same);
  const std::string bits = R"(sources:
  - {name: a, type: can, interface: can0, buttons: [{button: 1, bit: 3}]}
  - {name: b, type: can, interface: can1, buttons: [{button: 2, bit: 3}]}
)";
  EXPECT_EQ(error_of(bits), "rig.yaml:3:5: sources[1].buttons: button bit 3 is already fed by source 'a'");
  EXPECT_NE(error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: axis0}]}\n  - "
                     "{name: a, type: can, interface: c, axes: [{field: y, to: axis1}]}\n")
                .find("'a' is used by two sources"),
            std::string::npos);
}

TEST(RigConfig, GenericSignalsNeedTheirCalibration) {
  const std::string e = error_of(
      "sources:\n  - {name: a, type: can, interface: c, protocol: generic, axes: [{id: 0x100, start_bit: 0, "
      "to: axis0}]}\n");
  EXPECT_NE(e.find("needs min and max"), std::string::npos) << e;
  const std::string big = error_of(
      "sources:\n  - {name: a, type: can, interface: c, protocol: generic, axes: [{id: 0x800, start_bit: 0, "
      "min: 0, max: 1, "
      "to: axis0}]}\n");
  EXPECT_NE(big.find("'0x800' is outside [0, 2047]"), std::string::npos) << big;
}

/// A configurable mock source for the composite (style: ros2_control's GenericSystem).
class MockSource final : public OperatorSource {
 public:
  MockSource(std::string name, ChannelSet set) : name_(std::move(name)), set_(set) {}
  std::string_view name() const noexcept override { return name_; }
  bool open() override { return true; }
  const SourceStatus& poll(double, OperatorInputs& out) noexcept override {
    out = next;
    return st;
  }
  void apply_feedback(const OperatorFeedback& fb) noexcept override { last_fb = fb; }
  const SourceStatus& status() const noexcept override { return st; }
  ChannelSet channels() const noexcept override { return set_; }
  std::vector<std::string> observed_signals() const override { return watches; }
  void observe(const double* values) noexcept override {
    for (std::size_t i = 0; i < seen.size() && i < watches.size(); ++i) seen[i] = values[i];
  }
  std::vector<std::string> watches;
  std::array<double, 4> seen{};
  OperatorInputs next;
  SourceStatus st;
  OperatorFeedback last_fb;

 private:
  std::string name_;
  ChannelSet set_;
};

TEST(Rig, TakesEachChannelFromItsSourceAndNeutralFromAnInvalidOne) {
  ChannelSet ws, js;
  ws.add(Channel::steering_wheel_angle);
  ws.buttons = 0x1;
  js.add(Channel::axis0);
  js.buttons = 0x2;
  auto w = std::make_unique<MockSource>("wheel", ws);
  auto j = std::make_unique<MockSource>("joy", js);
  MockSource* wp = w.get();
  MockSource* jp = j.get();
  std::vector<std::unique_ptr<OperatorSource>> v;
  v.push_back(std::move(w));
  v.push_back(std::move(j));
  Rig rig(std::move(v));
  wp->next.steering_wheel_angle_rad = 1.5;
  wp->next.axes[0] = 0.9;  // not the wheel's channel: ignored
  wp->next.buttons = 0x3;
  wp->next.valid = true;
  jp->next.axes[0] = -0.5;
  jp->next.buttons = 0x2;
  jp->next.valid = true;
  wp->st.connected = jp->st.connected = true;
  wp->st.frames = 10;
  jp->st.frames = 5;
  OperatorInputs in;
  test::Counting guard;
  const auto& st = rig.poll(0.0, in);
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.steering_wheel_angle_rad, 1.5);
  EXPECT_DOUBLE_EQ(in.axes[0], -0.5);
  EXPECT_EQ(in.buttons, 0x3u);
  EXPECT_EQ(st.frames, 15u);
  EXPECT_TRUE(st.connected);
  jp->next.valid = false;
  jp->st.fault = true;
  jp->st.last_fault = "CAN timeout";
  rig.poll(0.001, in);
  EXPECT_FALSE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[0], 0.0) << "an invalid source contributes neutral";
  EXPECT_EQ(in.buttons, 0x1u);
  EXPECT_DOUBLE_EQ(in.steering_wheel_angle_rad, 1.5) << "the wheel still works";
  EXPECT_STREQ(rig.status().last_fault, "CAN timeout");
  OperatorFeedback fb;
  fb.steering_torque = 0.4;
  rig.apply_feedback(fb);
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_DOUBLE_EQ(wp->last_fb.steering_torque, 0.4);
}

TEST(Rig, SynthesisesTheSteeringFeelPlusTheAutomationTorque) {
  ChannelSet ws;
  ws.add(Channel::steering_wheel_angle);
  auto w = std::make_unique<MockSource>("wheel", ws);
  MockSource* wp = w.get();
  std::vector<std::unique_ptr<OperatorSource>> v;
  v.push_back(std::move(w));
  SteeringFeel feel;
  feel.stiffness_Nm_per_rad = 0.5;
  feel.damping_Nm_s_per_rad = 0.0;  // rate-free, so the expected values are exact
  feel.device_max_torque_Nm = 2.0;
  Rig rig(std::move(v), feel);
  wp->next.valid = true;
  wp->next.steering_wheel_angle_rad = 0.8;  // turned left: the spring pulls right
  OperatorInputs in;
  test::Counting guard;
  rig.poll(0.0, in);
  OperatorFeedback fb;
  fb.automation_torque_Nm = 0.1;  // the automation pushes left
  rig.apply_feedback(fb);
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_NEAR(wp->last_fb.steering_torque, (-0.5 * 0.8 + 0.1) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(wp->last_fb.centring_gain, 0.0) << "the runtime centres, not the device";
  EXPECT_DOUBLE_EQ(wp->last_fb.automation_torque_Nm, 0.1);
  // the wheel's source goes invalid: no spring on an angle we cannot see, the automation remains
  wp->next.valid = false;
  rig.poll(0.001, in);
  rig.apply_feedback(fb);
  EXPECT_NEAR(wp->last_fb.steering_torque, 0.1 / 2.0, 1e-12);
  // damping opposes the wheel's motion
  SteeringFeel damped = feel;
  damped.stiffness_Nm_per_rad = 0.0;
  damped.damping_Nm_s_per_rad = 0.2;
  auto w2 = std::make_unique<MockSource>("wheel", ws);
  MockSource* w2p = w2.get();
  std::vector<std::unique_ptr<OperatorSource>> v2;
  v2.push_back(std::move(w2));
  Rig rig2(std::move(v2), damped);
  w2p->next.valid = true;
  for (int i = 0; i <= 200; ++i) {  // turning left at 1 rad/s, polled at 1 kHz
    w2p->next.steering_wheel_angle_rad = 0.001 * i;
    rig2.poll(0.001 * i, in);
  }
  rig2.apply_feedback(OperatorFeedback{});
  EXPECT_NEAR(w2p->last_fb.steering_torque, -0.2 * 1.0 / 2.0, 1e-3);
}

TEST(Rig, HandsEachSourceTheSignalsItObserves) {
  ChannelSet ws, js, hs;
  ws.add(Channel::steering_wheel_angle);
  js.add(Channel::axis0);
  hs.add(Channel::axis1);
  auto w = std::make_unique<MockSource>("wheel", ws);
  auto h1 = std::make_unique<MockSource>("human", js);
  auto h2 = std::make_unique<MockSource>("other", hs);
  h1->watches = {"err.ee_lateral_m", "road.s_m"};
  h2->watches = {"chassis.roll_rad?"};
  MockSource* h1p = h1.get();
  MockSource* h2p = h2.get();
  std::vector<std::unique_ptr<OperatorSource>> v;
  v.push_back(std::move(w));  // a device: observes nothing
  v.push_back(std::move(h1));
  v.push_back(std::move(h2));
  Rig rig(std::move(v));
  EXPECT_EQ(rig.observed_signals(),
            (std::vector<std::string>{"err.ee_lateral_m", "road.s_m", "chassis.roll_rad?"}));
  const double values[3] = {0.25, 45.0, -0.1};
  test::Counting guard;
  rig.observe(values);
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_EQ(h1p->seen[0], 0.25);
  EXPECT_EQ(h1p->seen[1], 45.0);
  EXPECT_EQ(h2p->seen[0], -0.1);
}

TEST(Rig, RefusesTwoSourcesOnOneChannel) {
  std::vector<std::unique_ptr<OperatorSource>> v;
  v.push_back(std::make_unique<MockSource>("a", ChannelSet::all()));
  v.push_back(std::make_unique<MockSource>("b", ChannelSet{1u, 0u}));
  EXPECT_THROW(Rig{std::move(v)}, std::invalid_argument);
}

TEST(RigConfig, TheShippedExampleIsValid) {
  const RigConfig cfg = load_rig_config(VMSIM_SOURCE_DIR "/hal/rig_example.yaml");
  EXPECT_EQ(cfg.sources.size(), 3u);
  EXPECT_NO_THROW(make_rig(cfg));
}

TEST(Rig, BuildsFromAConfig) {
  const RigConfig cfg = parse_rig_config(kRig, "rig.yaml");
  auto rig = make_rig(cfg);
  ASSERT_EQ(rig->size(), 3u);
  EXPECT_EQ(rig->source(1).name(), "arm");
  EXPECT_TRUE(rig->channels().has(Channel::steering_wheel_angle));
  EXPECT_TRUE(rig->channels().has(Channel::axis3));
  EXPECT_FALSE(rig->channels().has(Channel::clutch));
}

}  // namespace
}  // namespace vmsim::hal
