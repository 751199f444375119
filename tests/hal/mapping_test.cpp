#include "hal/mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vmsim::hal {
namespace {

AxisMapping bipolar(double min, double center, double max) {
  AxisMapping m;
  m.min = min;
  m.center = center;
  m.max = max;
  return m;
}

TEST(Mapping, BipolarIsPiecewiseLinearAroundTheCalibratedCentre) {
  const AxisMapping m = bipolar(0, 400, 1000);  // asymmetric on purpose
  EXPECT_DOUBLE_EQ(normalise(m, 400), 0.0);
  EXPECT_DOUBLE_EQ(normalise(m, 0), -1.0);
  EXPECT_DOUBLE_EQ(normalise(m, 200), -0.5);
  EXPECT_DOUBLE_EQ(normalise(m, 700), 0.5);
  EXPECT_DOUBLE_EQ(normalise(m, 1000), 1.0);
  EXPECT_DOUBLE_EQ(normalise(m, 5000), 1.0) << "clamped beyond the end stop";
  EXPECT_DOUBLE_EQ(normalise(m, -5000), -1.0);
}

TEST(Mapping, InversionAndDeadZone) {
  AxisMapping m = bipolar(-100, 0, 100);
  m.invert = true;
  m.dead_zone = 0.1;
  EXPECT_DOUBLE_EQ(normalise(m, 5), 0.0) << "inside the dead zone";
  EXPECT_DOUBLE_EQ(normalise(m, -10), 0.0) << "at its edge";
  EXPECT_NEAR(normalise(m, 55), -0.5, 1e-12) << "rescaled outside: (0.55 - 0.1) / 0.9, inverted";
  EXPECT_DOUBLE_EQ(normalise(m, -100), 1.0);
}

TEST(Mapping, UnipolarPedalReadingMaxAtRest) {
  AxisMapping m;
  m.unipolar = true;
  m.invert = true;
  m.min = 0;
  m.max = 255;
  m.dead_zone = 0.02;
  EXPECT_DOUBLE_EQ(normalise(m, 255), 0.0) << "released";
  EXPECT_DOUBLE_EQ(normalise(m, 0), 1.0) << "floored";
  EXPECT_NEAR(normalise(m, 127.5), (0.5 - 0.02) / 0.98, 1e-12);
}

TEST(Mapping, PedalWithoutARangeIsNeutral) {
  // A device reporting absinfo minimum == maximum (tests/fuzz/corpus/evdev/regress-pedal-without-range).
  AxisMapping m;
  m.unipolar = true;
  m.min = m.max = 0;
  EXPECT_EQ(normalise(m, 0), 0.0);
  EXPECT_EQ(normalise(m, 9), 0.0);
  m.invert = true;
  EXPECT_EQ(normalise(m, 0), 0.0) << "an inverted pedal too";
}

TEST(Mapping, NonFiniteRawValueIsNeutral) {
  const AxisMapping m = bipolar(-1, 0, 1);
  EXPECT_EQ(normalise(m, std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(normalise(m, std::numeric_limits<double>::infinity()), 0.0);
}

TEST(Mapping, FilterIsAFirstOrderLagInVirtualTime) {
  AxisFilter f;
  EXPECT_DOUBLE_EQ(f.apply(0.1, 0.0, 0.0), 0.0);
  // A step held for one time constant reaches 1 - 1/e, independent of how it is sampled.
  double y = 0.0;
  for (int i = 1; i <= 100; ++i) y = f.apply(0.1, 1.0, i * 0.001);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 1e-12);
  AxisFilter g;
  g.apply(0.1, 0.0, 0.0);
  EXPECT_NEAR(g.apply(0.1, 1.0, 0.1), 1.0 - std::exp(-1.0), 1e-12);
  g.reset();
  EXPECT_DOUBLE_EQ(g.apply(0.1, 0.3, 5.0), 0.3) << "after a reset the first sample passes";
}

TEST(Mapping, MapperWritesOnlyItsChannelsAndButtons) {
  SourceMapping sm;
  AxisMapping steer = bipolar(0, 32768, 65535);
  steer.target = Channel::steering_wheel_angle;
  steer.full_scale = 7.0;
  sm.axes.push_back({0, steer});
  sm.buttons.push_back({0, {3, false}});
  sm.buttons.push_back({1, {4, true}});
  Mapper mapper(sm);
  EXPECT_TRUE(mapper.channels().has(Channel::steering_wheel_angle));
  EXPECT_FALSE(mapper.channels().has(Channel::axis0));
  EXPECT_EQ(mapper.channels().buttons, (1u << 3) | (1u << 4));

  OperatorInputs out;
  out.axes[0] = 0.7;
  out.buttons = 1u;  // bit 0 belongs to someone else
  mapper.write(
      out, 0.0, [](std::size_t) { return 65535.0; }, [](std::size_t i) { return i == 0; });
  EXPECT_DOUBLE_EQ(out.steering_wheel_angle_rad, 7.0);
  EXPECT_DOUBLE_EQ(out.axes[0], 0.7);
  EXPECT_EQ(out.buttons, 1u | (1u << 3) | (1u << 4)) << "bit 4 is inverted: released sets it";
  mapper.neutral(out);
  EXPECT_DOUBLE_EQ(out.steering_wheel_angle_rad, 0.0);
  EXPECT_EQ(out.buttons, 1u);
}

}  // namespace
}  // namespace vmsim::hal
