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
            "rig.yaml:2:83: sources[0].axes[0].dead_zone: 1.5 is out of range: must be in [0, 0.95]");
  EXPECT_EQ(error_of("sources:\n  - name: a\n    type: evdev\n    device: {name: x}\n    axes:\n      - "
                     "{code: ABS_Q, to: axis0}\n"),
            "rig.yaml:6:16: sources[0].axes[0].code: 'ABS_Q' is not an absolute axis (ABS_X, ABS_RZ, ...)");
  EXPECT_EQ(
      error_of("sources:\n  - name: a\n    type: evdev\n    device: {name: x}\n    axis: []\n"),
      "rig.yaml:5:5: sources[0].axis: unknown key 'axis' (did you mean 'axes'?) (known here: name, type, "
      "device, grab, timeout_s, reopen_interval_s, force_feedback, axes, buttons)");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: joystick}\n"),
            "rig.yaml:2:21: sources[0].type: expected one of evdev, can, replay, got 'joystick'");
  EXPECT_EQ(
      error_of("sources:\n  - {name: a, type: can, interface: can0, axes: [{field: x, to: wheel}]}\n"),
      "rig.yaml:2:65: sources[0].axes[0].to: expected one of steering_wheel_angle_rad, throttle, brake, "
      "clutch, axis0, axis1, axis2, axis3, axis4, axis5, axis6, axis7, steering_wheel_angle, steering, "
      "got 'wheel'");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: can, interface: can0, source_address: 300, axes: "
                     "[{field: x, to: axis0}]}\n"),
            "rig.yaml:2:59: sources[0].source_address: 300 is out of range: must be in [0, 253]");
  EXPECT_NE(error_of("sources: [\n").find("rig.yaml:2:1: YAML syntax"), std::string::npos)
      << error_of("sources: [\n");
  EXPECT_EQ(error_of("{}\n"), "rig.yaml:1:1: (top level): missing key 'sources' (list of maps)");
  EXPECT_EQ(error_of("sources:\n  - {name: a, type: evdev, device: {}}\n"),
            "rig.yaml:2:36: sources[0].device: give at least one of path, name, vendor, product");
  EXPECT_EQ(error_of("sources: []\n"), "rig.yaml:1:10: sources: the list is empty");
  EXPECT_EQ(error_of("sources:\n  - {name: '', type: replay, file: x.csv}\n"),
            "rig.yaml:2:12: sources[0].name: expected a non-empty string");
}

TEST(RigConfig, NestedKeysAreCheckedWithSuggestions) {
  EXPECT_EQ(
      error_of("sources:\n  - {name: a, type: evdev, device: {name: x}, force_feedback: {gian: 0.5}}\n"),
      "rig.yaml:2:64: sources[0].force_feedback.gian: unknown key 'gian' (did you mean 'gain'?) (known "
      "here: enabled, gain, invert, update_hz)");
  EXPECT_EQ(
      error_of("steering_feel: {stifness_Nm_per_rad: 1}\nsources: [{name: r, type: replay, file: x}]\n"),
      "rig.yaml:1:17: steering_feel.stifness_Nm_per_rad: unknown key 'stifness_Nm_per_rad' (did you mean "
      "'stiffness_Nm_per_rad'?) (known here: stiffness_Nm_per_rad, damping_Nm_s_per_rad, "
      "device_max_torque_Nm, max_command)");
  EXPECT_EQ(
      error_of("sources:\n  - {name: a, type: can, interface: c, protocol: j1939, axes: [{field: x, to: "
               "axis0}]}\n"),
      "rig.yaml:2:50: sources[0].protocol: expected one of j1939_bjm, j1939_ejm, generic, got 'j1939'");
  // the keys of one protocol are unknown to the other
  EXPECT_NE(
      error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: axis0, id: 5}]}\n")
          .find("sources[0].axes[0].id: unknown key 'id'"),
      std::string::npos);
  EXPECT_NE(error_of("sources:\n  - {name: a, type: can, interface: c, protocol: generic, message: 2, axes: "
                     "[{id: 5, start_bit: 0, min: 0, max: 1, to: axis0}]}\n")
                .find("sources[0].message: unknown key 'message'"),
            std::string::npos);
  EXPECT_NE(
      error_of("sources:\n  - {name: a, type: can, interface: c, protocol: j1939_ejm, buttons: [{button: 1, "
               "bit: 0}]}\n")
          .find("sources[0].buttons: EJM messages carry no buttons"),
      std::string::npos);
  EXPECT_NE(error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: theta, to: axis0}]}\n")
                .find("sources[0].axes[0].field: 'theta' is not a field of BJM"),
            std::string::npos);
  EXPECT_NE(
      error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: axis0, min: 1, max: "
               "-1}]}\n")
          .find("sources[0].axes[0].max: min (1) must be below max (-1)"),
      std::string::npos);
  EXPECT_NE(error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: axis0, "
                     "full_scale_rad: 2}]}\n")
                .find("sources[0].axes[0].full_scale_rad: only for the steering_wheel_angle_rad channel"),
            std::string::npos);
  // a full lock beyond the steering channel's range (two turns each way) would read values it cannot hold
  const std::string lock = error_of(
      "sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: steering_wheel_angle, "
      "full_scale_rad: 13}]}\n");
  EXPECT_NE(lock.find("sources[0].axes[0].full_scale_rad"), std::string::npos) << lock;
  EXPECT_NE(lock.find("12.56"), std::string::npos) << lock;
}

TEST(RigConfig, ChannelNamesAreTheOperatorChannels) {
  for (int i = 0; i < kNumChannels; ++i) {
    const std::string name = kOperatorChannels[static_cast<std::size_t>(i)].name;
    const RigConfig rig = parse_rig_config(
        "sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: " + name + "}]}\n",
        "rig.yaml");
    EXPECT_EQ(std::get<can::CanSourceConfig>(rig.sources[0]).mapping.axes[0].map.target,
              static_cast<Channel>(i))
        << name;
  }
  for (const char* alias : {"steering_wheel_angle", "steering"}) {
    const RigConfig rig = parse_rig_config(
        std::string("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: ") + alias +
            "}]}\n",
        "rig.yaml");
    EXPECT_EQ(std::get<can::CanSourceConfig>(rig.sources[0]).mapping.axes[0].map.target,
              Channel::steering_wheel_angle)
        << alias;
  }
  EXPECT_NE(error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: buttons}]}\n")
                .find("got 'buttons'"),
            std::string::npos)
      << "not an analog channel";
}

TEST(RigConfig, DefaultsAreTheSchemas) {
  const RigConfig rig = parse_rig_config(
      "sources:\n  - {name: w, type: evdev, device: {vendor: 0x046d}, force_feedback: {}, axes: [{code: "
      "ABS_X, to: "
      "steering}]}\n  - {name: r, type: replay, file: logs/x.csv}\n",
      "rig.yaml", "/rigs");
  const SteeringFeel feel;
  EXPECT_DOUBLE_EQ(rig.steering_feel.stiffness_Nm_per_rad, feel.stiffness_Nm_per_rad);
  EXPECT_DOUBLE_EQ(rig.steering_feel.device_max_torque_Nm, feel.device_max_torque_Nm);
  const auto& w = std::get<evdev::EvdevSourceConfig>(rig.sources[0]);
  EXPECT_EQ(w.match.vendor, 0x046d);
  EXPECT_EQ(w.match.product, -1) << "any";
  EXPECT_TRUE(w.ff.enabled) << "the block's presence enables it";
  EXPECT_DOUBLE_EQ(w.ff.update_hz, 500.0);
  EXPECT_DOUBLE_EQ(w.reopen_interval_s, 0.5);
  EXPECT_NEAR(w.mapping.axes[0].map.full_scale, 7.853981633974483, 1e-15);
  EXPECT_FALSE(w.mapping.axes[0].map.unipolar);
  EXPECT_TRUE(std::isnan(w.mapping.axes[0].map.dead_zone)) << "from the device";
  const auto& r = std::get<replay::ReplayConfig>(rig.sources[1]);
  EXPECT_EQ(r.path, "/rigs/logs/x.csv");
  EXPECT_TRUE(r.interpolate);
  EXPECT_FALSE(r.loop);
  EXPECT_EQ(r.start_at_s, -1e300) << "the first row";
  const RigConfig no_ff =
      parse_rig_config("sources: [{name: w, type: evdev, device: {path: /dev/x}}]\n", "rig.yaml");
  EXPECT_FALSE(std::get<evdev::EvdevSourceConfig>(no_ff.sources[0]).ff.enabled);
}

TEST(RigConfig, SchemasDescribeEveryKey) {
  const std::string top = rig_file_schema().markdown();
  EXPECT_NE(top.find("| `steering_feel.stiffness_Nm_per_rad` | number, [0, 100] N m/rad | `0.35` |"),
            std::string::npos)
      << top;
  EXPECT_NE(top.find("| `sources[].type` | one of evdev, can, replay | required |"), std::string::npos)
      << top;
  std::vector<std::string> names;
  for (const auto& t : rig_source_types()) {
    names.push_back(t.name);
    EXPECT_NE(t.schema.find("name"), nullptr) << t.name;
    EXPECT_NE(t.schema.find("type"), nullptr) << t.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"evdev", "can-j1939", "can-generic", "replay"}));
  const std::string evdev = rig_source_types()[0].schema.markdown();
  EXPECT_NE(evdev.find("| `axes[].dead_zone` | number, [0, 0.95] |  |"), std::string::npos) << evdev;
  const std::string j1939 = rig_source_types()[1].schema.markdown();
  EXPECT_NE(j1939.find("| `axes[].min` | number, [-1e+12, 1e+12] | `-1` |"), std::string::npos) << j1939;
  EXPECT_NE(j1939.find("| `source_address` | integer, [0, 253] |  |"), std::string::npos) << j1939;
  const std::string generic = rig_source_types()[2].schema.markdown();
  EXPECT_NE(generic.find("| `axes[].min` | number, [-1e+12, 1e+12] | required |"), std::string::npos)
      << generic;
}

TEST(RigConfig, OneChannelOneSource) {
  const std::string two = R"(sources:
  - {name: a, type: can, interface: can0, axes: [{field: x, to: axis0}]}
  - {name: b, type: can, interface: can1, axes: [{field: y, to: axis0}]}
)";
  EXPECT_EQ(error_of(two), "rig.yaml:3:65: sources[1].axes[0].to: axis0 is already fed by source 'a'");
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
  EXPECT_EQ(error_of(bits),
            "rig.yaml:3:70: sources[1].buttons[0].bit: button bit 3 is already fed by source 'a'");
  const std::string one_source_two_buttons =
      "sources:\n  - {name: a, type: can, interface: can0, buttons: [{button: 1, bit: 3}, {button: 2, bit: "
      "3}]}\n";
  EXPECT_EQ(error_of(one_source_two_buttons), "no error") << "several buttons of one source may set one bit";
  EXPECT_NE(error_of("sources:\n  - {name: a, type: can, interface: c, axes: [{field: x, to: axis0}]}\n  - "
                     "{name: a, type: can, interface: c, axes: [{field: y, to: axis1}]}\n")
                .find("'a' is used by two sources"),
            std::string::npos);
}

TEST(RigConfig, GenericSignalsNeedTheirCalibration) {
  const std::string e = error_of(
      "sources:\n  - {name: a, type: can, interface: c, protocol: generic, axes: [{id: 0x100, start_bit: 0, "
      "to: axis0}]}\n");
  EXPECT_NE(e.find("sources[0].axes[0]: missing key 'min'"), std::string::npos) << e;
  const std::string big = error_of(
      "sources:\n  - {name: a, type: can, interface: c, protocol: generic, axes: [{id: 0x800, start_bit: 0, "
      "min: 0, max: 1, "
      "to: axis0}]}\n");
  EXPECT_NE(
      big.find("sources[0].axes[0].id: 0x800 is out of range: must be in [0, 2047] for an 11-bit identifier"),
      std::string::npos)
      << big;
  const std::string bit = error_of(
      "sources:\n  - {name: a, type: can, interface: c, protocol: generic, axes: [{id: 1, start_bit: 64, "
      "min: 0, "
      "max: 1, to: axis0}]}\n");
  EXPECT_NE(bit.find("sources[0].axes[0].start_bit: 64 is out of range: must be in [0, 63]"),
            std::string::npos)
      << bit;
  const std::string fit = error_of(
      "sources:\n  - {name: a, type: can, interface: c, protocol: generic, axes: [{id: 1, start_bit: 60, "
      "min: 0, "
      "max: 1, to: axis0}]}\n");
  EXPECT_NE(fit.find("does not fit a frame of 8 bytes"), std::string::npos) << fit;
}

/// A configurable mock source for the composite (style: ros2_control's GenericSystem).
class MockSource final : public OperatorSource {
 public:
  MockSource(std::string name, ChannelSet set) : name_(std::move(name)), set_(set) {}
  std::string_view name() const noexcept override { return name_; }
  bool open() override { return opens; }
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
  bool opens = true;

 private:
  std::string name_;
  ChannelSet set_;
};

TEST(Rig, OpenNamesEverySourceThatDidNotOpenAndWhy) {
  ChannelSet ws, js, ts;
  ws.add(Channel::steering_wheel_angle);
  js.add(Channel::axis0);
  ts.add(Channel::axis1);
  std::vector<std::unique_ptr<OperatorSource>> v;
  v.push_back(std::make_unique<MockSource>("wheel", ws));
  v.push_back(std::make_unique<MockSource>("joy", js));
  v.push_back(std::make_unique<MockSource>("tool", ts));
  auto* wheel = static_cast<MockSource*>(v[0].get());
  auto* tool = static_cast<MockSource*>(v[2].get());
  wheel->opens = tool->opens = false;
  wheel->st.last_fault = "no matching input device";
  tool->st.last_fault = "interface can0 not found";
  Rig rig(std::move(v));
  EXPECT_FALSE(rig.open());
  EXPECT_TRUE(rig.status().fault);
  EXPECT_STREQ(rig.status().last_fault, "wheel: no matching input device; tool: interface can0 not found");
  wheel->opens = tool->opens = true;
  EXPECT_TRUE(rig.open());
  EXPECT_FALSE(rig.status().fault);
  EXPECT_STREQ(rig.status().last_fault, "");
}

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

TEST(RigConfig, TheRigFilesOfTheShippedScenariosAreValid) {
  const RigConfig wheel = load_rig_config(VMSIM_SOURCE_DIR "/scenarios/rig/g29_wheel.yaml");
  auto rig = make_rig(wheel);
  EXPECT_TRUE(rig->channels().has(Channel::steering_wheel_angle));
  EXPECT_TRUE(rig->channels().has(Channel::throttle));
  EXPECT_TRUE(rig->channels().has(Channel::brake));
  const RigConfig pad = load_rig_config(VMSIM_SOURCE_DIR "/scenarios/rig/gamepad.yaml");
  rig = make_rig(pad);
  for (Channel c : {Channel::axis0, Channel::axis1, Channel::axis2, Channel::axis3})
    EXPECT_TRUE(rig->channels().has(c));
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

TEST(RigConfig, DuplicateKeysAndEmptyFilesAreRefusedWithTheirPlace) {
  EXPECT_EQ(error_of("sources:\n  - name: a\n    type: can\n    interface: can0\n    interface: can1\n"),
            "rig.yaml:5:5: sources[0].interface: duplicate key 'interface'");
  EXPECT_EQ(error_of(""), "rig.yaml:1:1: (top level): expected a map of keys, got nothing");
}

TEST(Rig, AReplayLogThatDoesNotLoadIsNamedAtTheRigFilesKey) {
  const RigConfig cfg =
      parse_rig_config("sources:\n  - {name: r, type: replay, file: /nonexistent/x.csv}\n", "rig.yaml");
  try {
    make_rig(cfg);
    FAIL() << "the log does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("rig.yaml:2:35: sources[0].file: /nonexistent/x.csv: cannot open", 0), 0u)
        << e.what();
  }
}

TEST(Rig, ASourceThatDoesNotOpenSaysWhy) {
  const RigConfig cfg = parse_rig_config(
      "sources:\n  - {name: w, type: evdev, device: {path: /nonexistent/event9}, axes: [{code: ABS_X, to: "
      "axis0}]}\n",
      "rig.yaml");
  auto rig = make_rig(cfg);
  EXPECT_FALSE(rig->open());
  EXPECT_TRUE(rig->status().fault);
  EXPECT_STRNE(rig->status().last_fault, "") << "the rig passes on its source's reason";
}

}  // namespace
}  // namespace vmsim::hal
