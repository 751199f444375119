// The one forward kinematics (runtime/model/arm_kinematics.h) against the plant model itself: for
// random joint angles and chassis poses the link chain must end where the generated plant puts its
// slew bearing and tool tip, in the chassis frame and in the world.
#include "runtime/model/arm_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "generated/plant/plant.h"
#include "generated/plant/plant_signals.h"
#include "generated/vehicle/vehicle.h"
#include "runtime/model/model_instance.h"

namespace vmsim::kinematics {
namespace {

namespace sig = gen::plant::signals;

constexpr double kTol_m = 1e-9;

TEST(ArmKinematics, PosesAgreeWithThePlantsOwnOutputsForRandomAnglesAndChassisPoses) {
  ModelInstance plant(gen::plant::info());
  const ArmGeometry g = ArmGeometry::plant();
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  for (int run = 0; run < 200; ++run) {
    JointAngles q;
    for (std::size_t j = 0; j < kJoints; ++j) {
      // within the end stops and a little beyond (the kinematics holds there too)
      q[j] = between(g.limits_rad[j][0] - 0.2, g.limits_rad[j][1] + 0.2);
    }
    const ChassisPose c{between(-500, 500), between(-500, 500), between(0.5, 2.0),
                        between(-0.3, 0.3), between(-0.3, 0.3), between(-M_PI, M_PI)};
    plant.reset();
    for (std::size_t j = 0; j < kJoints; ++j) plant.set_state(sig::state::joint_rad[j], q[j]);
    plant.set_state(sig::state::x_W_m, c.x_W_m);
    plant.set_state(sig::state::y_W_m, c.y_W_m);
    plant.set_state(sig::state::z_W_m, c.z_W_m);
    plant.set_state(sig::state::roll_rad, c.roll_rad);
    plant.set_state(sig::state::pitch_rad, c.pitch_rad);
    plant.set_state(sig::state::yaw_rad, c.yaw_rad);
    plant.compute_outputs();
    SCOPED_TRACE("run " + std::to_string(run));

    const Links l = forward_kinematics(g, c, q);
    EXPECT_NEAR(l.chassis.p.x, plant.output(sig::out::chassis_x_W_m), kTol_m);
    EXPECT_NEAR(l.chassis.p.y, plant.output(sig::out::chassis_y_W_m), kTol_m);
    EXPECT_NEAR(l.chassis.p.z, plant.output(sig::out::chassis_z_W_m), kTol_m);
    EXPECT_NEAR(l.slew.p.x, plant.output(sig::out::slew_bearing_x_W_m), kTol_m);
    EXPECT_NEAR(l.slew.p.y, plant.output(sig::out::slew_bearing_y_W_m), kTol_m);
    EXPECT_NEAR(l.slew.p.z, plant.output(sig::out::slew_bearing_z_W_m), kTol_m);
    EXPECT_NEAR(l.tip_W.x, plant.output(sig::out::tool_tip_x_W_m), kTol_m);
    EXPECT_NEAR(l.tip_W.y, plant.output(sig::out::tool_tip_y_W_m), kTol_m);
    EXPECT_NEAR(l.tip_W.z, plant.output(sig::out::tool_tip_z_W_m), kTol_m);

    // The frames one by one (as tf chains them) end at the tool tip in the chassis frame.
    Pose chain;
    for (const JointFrame& f : arm_frames(g, q)) chain = compose(chain, f.pose());
    EXPECT_NEAR(chain.p.x, plant.output(sig::out::tool_tip_x_C_m), kTol_m);
    EXPECT_NEAR(chain.p.y, plant.output(sig::out::tool_tip_y_C_m), kTol_m);
    EXPECT_NEAR(chain.p.z, plant.output(sig::out::tool_tip_z_C_m), kTol_m);
  }
}

TEST(ArmKinematics, RotationsAreProperAndFollowThePlantsAxes) {
  const ArmGeometry g = ArmGeometry::plant();
  const Links l = forward_kinematics(g, {1, 2, 1.3, 0.1, -0.2, 0.7}, {0.4, 0.5, -0.9, 0.3});
  for (const Pose* p : {&l.chassis, &l.slew, &l.boom, &l.arm, &l.tool}) {
    const auto& R = p->R;
    const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                       R[2] * (R[3] * R[7] - R[4] * R[6]);
    EXPECT_NEAR(det, 1.0, 1e-12);
  }
  // a positive boom angle lifts the boom's x axis; a positive slew turns it to the left
  const Links up = forward_kinematics(g, {}, {0.0, 0.3, 0.0, 0.0});
  EXPECT_NEAR(up.boom.rotate({1, 0, 0}).z, std::sin(0.3), 1e-12);
  const Links left = forward_kinematics(g, {}, {0.3, 0.0, 0.0, 0.0});
  EXPECT_NEAR(left.slew.rotate({1, 0, 0}).y, std::sin(0.3), 1e-12);
}

TEST(ArmKinematics, GeometryIsTheModelsParameters) {
  const gen::plant::Params p{};
  const ArmGeometry g = ArmGeometry::plant();
  EXPECT_EQ(g.slew_bearing_m.x, p.slew_bearing_x_m);
  EXPECT_EQ(g.slew_bearing_m.z, p.slew_bearing_z_m);
  EXPECT_EQ(g.boom_length_m, p.boom_length_m);
  EXPECT_EQ(g.tool_length_m, p.tool_length_m);
  EXPECT_EQ(g.limits_rad[1][1], p.boom_max_rad);
  EXPECT_FALSE(ArmGeometry::from_model(gen::vehicle::info()).has_value()) << "the vehicle has no arm";

  ArmGeometry h = g;
  EXPECT_TRUE(h.set_parameter(sig::param::arm_length_m, 4.0));
  EXPECT_EQ(h.arm_length_m, 4.0);
  EXPECT_TRUE(h.set_parameter(sig::param::tool_min_rad, -1.0));
  EXPECT_EQ(h.limits_rad[3][0], -1.0);
  EXPECT_FALSE(h.set_parameter(sig::param::chassis_mass_kg, 1.0));
  EXPECT_FALSE(h.set_parameter(sig::param::boom_length_m, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(h.boom_length_m, g.boom_length_m);
}

}  // namespace
}  // namespace vmsim::kinematics
