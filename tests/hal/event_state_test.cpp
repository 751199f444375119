// The evdev state machine over recorded input events (as evtest / evemu-record print them).
#include "hal/evdev/event_state.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <vector>

namespace vmsim::hal::evdev {
namespace {

input_event ev(std::uint16_t type, std::uint16_t code, std::int32_t value) {
  input_event e{};
  e.type = type;
  e.code = code;
  e.value = value;
  return e;
}
const input_event kReport = ev(EV_SYN, SYN_REPORT, 0);
const input_event kDropped = ev(EV_SYN, SYN_DROPPED, 0);

// A wheel (ABS_X), a pedal (ABS_Z) and two buttons.
EventState wheel() {
  EventState s({ABS_X, ABS_Z}, {BTN_TRIGGER, BTN_THUMB});
  s.set_abs(ABS_X, 32768);
  s.set_abs(ABS_Z, 255);
  s.finish_resync();
  return s;
}

int feed(EventState& s, const std::vector<input_event>& events) {
  int frames = 0;
  for (const auto& e : events) frames += s.on_event(e) == EventState::Result::frame;
  return frames;
}

TEST(EventState, ValuesTakeEffectAtSynReport) {
  EventState s = wheel();
  ASSERT_TRUE(s.has_state());
  EXPECT_EQ(s.on_event(ev(EV_ABS, ABS_X, 40000)), EventState::Result::none);
  EXPECT_EQ(s.on_event(ev(EV_KEY, BTN_THUMB, 1)), EventState::Result::none);
  EXPECT_EQ(s.abs_value(0), 32768) << "pending until the frame ends";
  EXPECT_FALSE(s.key_pressed(1));
  EXPECT_EQ(s.on_event(kReport), EventState::Result::frame);
  EXPECT_EQ(s.abs_value(0), 40000);
  EXPECT_EQ(s.abs_value(1), 255) << "untouched axes keep their value";
  EXPECT_TRUE(s.key_pressed(1));
  EXPECT_FALSE(s.key_pressed(0));
}

TEST(EventState, UntrackedCodesAndOtherTypesAreIgnored) {
  EventState s = wheel();
  const int frames = feed(s, {ev(EV_ABS, ABS_RZ, 7), ev(EV_KEY, KEY_A, 1), ev(EV_MSC, MSC_SCAN, 0x90001),
                              ev(EV_ABS, ABS_X, 100), kReport, ev(EV_KEY, BTN_TRIGGER, 2), kReport});
  EXPECT_EQ(frames, 2);
  EXPECT_EQ(s.abs_value(0), 100);
  EXPECT_TRUE(s.key_pressed(0)) << "autorepeat (2) counts as pressed";
}

TEST(EventState, SynDroppedDiscardsTheBrokenFrameUntilTheNextReport) {
  EventState s = wheel();
  // A recorded overflow: half a frame, SYN_DROPPED, stale events, the report that ends them.
  const int frames =
      feed(s, {ev(EV_ABS, ABS_X, 1000), kDropped, ev(EV_ABS, ABS_X, 2000), ev(EV_ABS, ABS_Z, 3), kReport});
  EXPECT_EQ(frames, 0);
  EXPECT_TRUE(s.resyncing());
  EXPECT_EQ(s.abs_value(0), 32768) << "neither the pending nor the stale values were taken";
  EXPECT_EQ(s.abs_value(1), 255);
  // The glue re-reads the device (EVIOCGABS / libevdev) and finishes the resync.
  s.set_abs(ABS_X, 50000);
  s.set_abs(ABS_Z, 0);
  s.set_key(BTN_TRIGGER, true);
  s.finish_resync();
  EXPECT_FALSE(s.resyncing());
  EXPECT_EQ(s.abs_value(0), 50000);
  EXPECT_TRUE(s.key_pressed(0));
  EXPECT_EQ(feed(s, {ev(EV_ABS, ABS_X, 50001), kReport}), 1) << "normal frames again";
  EXPECT_EQ(s.abs_value(0), 50001);
}

TEST(EventState, LibevdevStyleResyncRightAfterSynDropped) {
  EventState s = wheel();
  EXPECT_EQ(s.on_event(kDropped), EventState::Result::dropped);
  s.set_abs(ABS_X, 12345);
  s.finish_resync();  // libevdev has already eaten the broken frame
  EXPECT_EQ(feed(s, {ev(EV_ABS, ABS_Z, 17), kReport}), 1);
  EXPECT_EQ(s.abs_value(0), 12345);
  EXPECT_EQ(s.abs_value(1), 17);
}

TEST(EventState, ResetIsTheUnpluggedState) {
  EventState s = wheel();
  feed(s, {ev(EV_KEY, BTN_TRIGGER, 1), kReport});
  s.reset();
  EXPECT_FALSE(s.has_state());
  EXPECT_FALSE(s.key_pressed(0));
  EXPECT_EQ(s.abs_value(0), 0);
}

TEST(EventState, RejectsCodesOutOfRange) {
  EXPECT_THROW(EventState({ABS_MAX + 1}, {}), std::invalid_argument);
  EXPECT_THROW(EventState({}, {-1}), std::invalid_argument);
}

TEST(EventState, CalibrationFromTheDeviceKeepsTheDeadZoneInRange) {
  AxisMapping unset;
  unset.min = unset.center = unset.max = unset.dead_zone = std::numeric_limits<double>::quiet_NaN();
  input_absinfo ai{};
  ai.minimum = 0;
  ai.maximum = 1000;
  ai.flat = 50;
  EXPECT_EQ(axis_calibration(unset, ai), (std::array<double, 4>{0, 500, 1000, 0.1}));
  ai.flat = -3;  // tests/fuzz/corpus/evdev/regress-negative-flat
  EXPECT_EQ(axis_calibration(unset, ai)[3], 0.0);
  ai.flat = 900;
  EXPECT_EQ(axis_calibration(unset, ai)[3], 0.5);
  AxisMapping given = unset;
  given.dead_zone = 0.02;
  given.min = -7;
  EXPECT_EQ(axis_calibration(given, ai), (std::array<double, 4>{-7, 500, 1000, 0.02}));
}

}  // namespace
}  // namespace vmsim::hal::evdev
