#include "hal/feedback.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vmsim::hal {
namespace {

TEST(SteeringFeel, CentringDampingAndTheAutomationsTorque) {
  SteeringFeel p;
  p.stiffness_Nm_per_rad = 0.5;
  p.damping_Nm_s_per_rad = 0.1;
  p.device_max_torque_Nm = 2.0;
  EXPECT_DOUBLE_EQ(steering_torque_command(p, 0.0, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(steering_torque_command(p, 1.0, 0.0, 0.0), -0.25) << "turned left: pulled back right";
  EXPECT_DOUBLE_EQ(steering_torque_command(p, 0.0, 2.0, 0.0), -0.1) << "damping opposes the rate";
  EXPECT_DOUBLE_EQ(steering_torque_command(p, 0.0, 0.0, 0.6), 0.3) << "automation pulls left";
  EXPECT_DOUBLE_EQ(steering_torque_command(p, 1.0, 0.0, 0.0, 1.0), 0.0) << "centred on the commanded angle";
  EXPECT_DOUBLE_EQ(steering_torque_command(p, -10.0, 0.0, 0.0), 1.0) << "clamped to the device";
  p.max_command = 0.5;
  EXPECT_DOUBLE_EQ(steering_torque_command(p, -10.0, 0.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(steering_torque_command(p, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), 0.0);
}

TEST(SteeringFeel, RateEstimateOfARamp) {
  WheelRateEstimator est(0.005);
  double r = 0.0;
  for (int i = 0; i <= 200; ++i) r = est.update(0.5 * i * 0.0005, i * 0.0005);  // 0.5 rad/s for 0.1 s
  EXPECT_NEAR(r, 0.5, 1e-6);
  est.reset();
  EXPECT_DOUBLE_EQ(est.update(3.0, 10.0), 0.0) << "no jump after a reset";
}

TEST(ForceFeedback, ConstantForceHasANonZeroDirection) {
  // ff-memless: x = sin(direction) * level; direction 0 would give no force.
  EXPECT_EQ(constant_force(0.5, false).direction, 0x4000);
  EXPECT_EQ(constant_force(0.5, true).direction, 0xC000);
  EXPECT_EQ(constant_force(0.5, false).level, 16384);
  EXPECT_EQ(constant_force(-1.0, false).level, -32767);
  EXPECT_EQ(constant_force(3.0, false).level, 32767);
  EXPECT_EQ(constant_force(std::numeric_limits<double>::infinity(), false).level, 0);
  EXPECT_EQ(ff_magnitude(0.75), 49151);
  EXPECT_EQ(ff_magnitude(-1.0), 0);
  EXPECT_EQ(ff_magnitude(2.0), 65535);
}

}  // namespace
}  // namespace vmsim::hal
