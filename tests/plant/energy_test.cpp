// Energy of the coupled machine: conserved with zero actuator torque and every friction and
// damping off; never rising with dissipation on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plant/machine.h"

namespace vmsim::test {
namespace {

// Zero actuator torque: no gravity, so the holding pressures are zero, and a zero bulk modulus
// keeps every chamber at zero pressure.
void zero_actuators(pl::Params& P) {
  P.gravity_mps2 = 0.0;
  P.initial_rod_pressure_Pa = 0.0;
  P.oil_bulk_modulus_Pa = 0.0;
}

void no_dissipation(pl::Params& P) {
  P.damper_compression_nspm = P.damper_expansion_nspm = 0.0;
  P.tire_vertical_damping_nspm = 0.0;
  P.cyl_viscous_nspm = P.cyl_bristle_stiffness_npm = P.cyl_bristle_damping_nspm = 0.0;
  P.slew_viscous_Nmsprad = P.slew_bristle_stiffness_Nmprad = P.slew_bristle_damping_Nmsprad = 0.0;
  P.cylinder_stop_damping_nspm = P.slew_stop_damping_Nmsprad = 0.0;
  P.tire_rolling_resistance = 0.0;
}

// Lifted clear of the road and set in motion: chassis tumbling slowly, axles bouncing on their
// springs, every arm joint swinging, wheels spinning.
void launch(pl::Model& m) {
  auto& X = m.X;
  X.z_W_m = 10.0;
  X.wx_B_radps = 0.05, X.wy_B_radps = -0.03, X.wz_B_radps = 0.1;
  X.vx_B_mps = 1.0, X.vy_B_mps = -0.5, X.vz_B_mps = 0.2;
  X.front_axle_heave_rate_mps = 0.1, X.rear_axle_roll_rate_radps = -0.2;
  X.joint_slew_rate_radps = 0.15, X.joint_boom_rate_radps = 0.05;
  X.joint_arm_rate_radps = -0.08, X.joint_tool_rate_radps = 0.2;
  X.wheel_speed_fl_radps = 3.0, X.wheel_speed_rr_radps = -2.0;
  pl::outputs(m);
}

TEST(PlantEnergy, ConservedWithoutActuatorsFrictionAndDamping) {
  Machine mc(std::nullopt, pl::kBakedStep_s, /*with_controller=*/false);
  zero_actuators(mc.plant.P);
  no_dissipation(mc.plant.P);
  mc.reset();
  launch(mc.plant);
  const double E0 = mc.plant.Y.energy_mechanical_J;
  ASSERT_GT(mc.plant.Y.energy_kinetic_J, 100.0) << "the machine must be moving";
  double worst = 0.0, kin_min = 1e300, kin_max = 0.0;
  ASSERT_TRUE(mc.run(10.0, [&](Machine& m) {
    worst = std::max(worst, std::abs(m.plant.Y.energy_mechanical_J - E0) / E0);
    kin_min = std::min(kin_min, m.plant.Y.energy_kinetic_J);
    kin_max = std::max(kin_max, m.plant.Y.energy_kinetic_J);
  })) << mc.failure;
  std::printf(
      "energy over 10 s at 2 kHz (baked RK4): E0 = %.3f J, worst relative drift %.2e; kinetic energy "
      "swings between %.1f and %.1f J (energy moves between bodies and springs)\n",
      E0, worst, kin_min, kin_max);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(kin_max - kin_min, 1.0) << "energy must actually be exchanged for the test to mean something";
}

TEST(PlantEnergy, NeverRisesWithDissipationInTheAir) {
  Machine mc(std::nullopt, pl::kBakedStep_s, false);
  zero_actuators(mc.plant.P);
  mc.reset();
  launch(mc.plant);
  double prev = mc.plant.Y.energy_mechanical_J;
  const double E0 = prev;
  double worst_rise = 0.0;
  ASSERT_TRUE(mc.run(10.0, [&](Machine& m) {
    const double E = m.plant.Y.energy_mechanical_J;
    worst_rise = std::max(worst_rise, (E - prev) / E0);
    prev = E;
  })) << mc.failure;
  std::printf("with dissipation, in the air: energy %.3f J -> %.3f J, largest rise in one step %.2e of E0\n",
              E0, prev, worst_rise);
  // the tumbling chassis keeps most of its energy (nothing acts on it in the air); the internal
  // motion is what the friction and the dampers take
  EXPECT_LT(prev, E0 - 100.0) << "friction and damping must dissipate";
  EXPECT_LT(worst_rise, 1e-9);
}

TEST(PlantEnergy, NeverRisesWhileSettlingOnTheRoad) {
  // gravity on, valves closed, the default machine released from its design position on the road:
  // the truck rolls under the arm and settles; the hydraulics hold the arm (their oil stores energy
  // too, so only the mechanical part with the actuators off is tested: zero bulk modulus, the arm
  // falls into its end stops).
  Machine mc(std::nullopt, pl::kBakedStep_s, false);
  mc.plant.P.oil_bulk_modulus_Pa = 0.0;
  mc.plant.P.initial_rod_pressure_Pa = 0.0;
  mc.reset();
  // zero the holding pressures: no actuator torque at all
  auto& X = mc.plant.X;
  X.p_A_boom_Pa = X.p_B_boom_Pa = X.p_A_arm_Pa = X.p_B_arm_Pa = X.p_A_tool_Pa = X.p_B_tool_Pa = 0.0;
  X.p_A_slew_Pa = X.p_B_slew_Pa = 0.0;
  pl::outputs(mc.plant);
  double prev = mc.plant.Y.energy_mechanical_J;
  const double E0 = prev;
  double worst_rise = 0.0;
  ASSERT_TRUE(mc.run(10.0, [&](Machine& m) {
    const double E = m.plant.Y.energy_mechanical_J;
    worst_rise = std::max(worst_rise, (E - prev) / std::abs(E0));
    prev = E;
  })) << mc.failure;
  std::printf("settling on the road: energy %.1f J -> %.1f J, largest rise in one step %.2e of |E0|\n", E0,
              prev, worst_rise);
  EXPECT_LT(prev, E0);
  EXPECT_LT(worst_rise, 1e-9);
}

}  // namespace
}  // namespace vmsim::test
