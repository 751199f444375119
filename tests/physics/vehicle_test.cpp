// Physics of the generated vehicle model, tested as physics: static equilibrium, standstill,
// slope holding, steady cornering against the linear single-track model, roll under a roll
// moment against the roll stiffness, braking to a stop, and which solvers stay stable at 2 kHz.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "physics/support.h"

namespace vmsim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double sum_loads(const veh::Outputs& y) {
  return y.wheel_load_fl_N + y.wheel_load_fr_N + y.wheel_load_rl_N + y.wheel_load_rr_N;
}

void set_brakes(veh::Model& m, double torque_Nm) {
  m.U.brake_torque_fl_Nm = m.U.brake_torque_fr_Nm = m.U.brake_torque_rl_Nm = m.U.brake_torque_rr_Nm =
      torque_Nm;
}

// ---- at rest on flat ground --------------------------------------------------------------------

TEST(VehiclePhysics, StaticWheelLoadsAddUpAndSplitByCentreOfGravity) {
  VehicleRig rig;
  ASSERT_TRUE(rig.run(2.0)) << rig.failure;
  const auto& y = rig.m.Y;
  const double mg = rig.total_mass() * rig.m.P.gravity_mps2;
  EXPECT_NEAR(sum_loads(y), mg, 0.005 * mg);
  EXPECT_NEAR(y.wheel_load_total_N, mg, 0.005 * mg);
  const double front = y.wheel_load_fl_N + y.wheel_load_fr_N;
  const double rear = y.wheel_load_rl_N + y.wheel_load_rr_N;
  EXPECT_NEAR(front, rig.front_static_load_N(), 0.005 * rig.front_static_load_N());
  EXPECT_NEAR(rear, rig.rear_static_load_N(), 0.005 * rig.rear_static_load_N());
  EXPECT_NEAR(y.wheel_load_fl_N, y.wheel_load_fr_N, 0.005 * y.wheel_load_fl_N) << "symmetric vehicle";
  EXPECT_NEAR(y.load_transfer_ratio, 0.0, 1e-6);
}

TEST(VehiclePhysics, StandsStillFor60sWithoutDriftOrGrowingOscillation) {
  VehicleRig rig;
  ASSERT_TRUE(rig.run(1.0)) << rig.failure;
  const double x0 = rig.m.Y.chassis_x_W_m, y0 = rig.m.Y.chassis_y_W_m;
  double max_horizontal = 0.0;
  double early = 0.0, late = 0.0;  // peak |vertical speed| in the first and the last 10 s
  ASSERT_TRUE(rig.run(60.0, [&](VehicleRig& r) {
    const auto& Y = r.m.Y;
    max_horizontal = std::max(max_horizontal, std::hypot(Y.chassis_x_W_m - x0, Y.chassis_y_W_m - y0));
    const double vz = std::abs(Y.chassis_vz_W_mps);
    if (r.m.t_s < 11.0) early = std::max(early, vz);
    if (r.m.t_s > 51.0) late = std::max(late, vz);
  })) << rig.failure;
  std::printf("standstill 60 s: horizontal drift %.3g m, peak |vz| first 10 s %.3g m/s, last 10 s %.3g m/s\n",
              max_horizontal, early, late);
  EXPECT_LT(max_horizontal, 1e-3);
  EXPECT_LE(late, std::max(early, 1e-9)) << "oscillation grows";
  EXPECT_LT(late, 1e-6);
  EXPECT_NEAR(rig.m.Y.chassis_roll_rad, 0.0, 1e-9);
}

// ---- on a 5 degree slope with the brakes on --------------------------------------------------------

TEST(VehiclePhysics, HoldsOnFiveDegreeSlopeWithBrakes) {
  VehicleRig rig;
  rig.m.P.road_grade_rad = 5.0 * kDeg;
  rig.reset();
  set_brakes(rig.m, 4000.0);
  ASSERT_TRUE(rig.run(5.0)) << rig.failure;  // settle onto the slope
  const double x0 = rig.m.Y.chassis_x_W_m;
  double max_speed = 0.0;
  ASSERT_TRUE(rig.run(20.0, [&](VehicleRig& r) {
    if (r.m.t_s > 10.0) max_speed = std::max(max_speed, std::abs(r.m.Y.chassis_vx_W_mps));
  })) << rig.failure;
  const double creep = (rig.m.Y.chassis_x_W_m - x0) / 20.0;
  std::printf("5 deg slope, brakes 4 kN m: creep %.3g m/s, max |v| after 10 s %.3g m/s, settled at %.4f m\n",
              creep, max_speed, x0);
  EXPECT_LT(std::abs(creep), 1e-3);
  EXPECT_LT(max_speed, 1e-3);
  // the tires carry the downhill weight component
  const auto& Y = rig.m.Y;
  const double fx = Y.tire_force_x_fl_N + Y.tire_force_x_fr_N + Y.tire_force_x_rl_N + Y.tire_force_x_rr_N;
  const double downhill = rig.total_mass() * rig.m.P.gravity_mps2 * std::sin(5.0 * kDeg);
  EXPECT_NEAR(fx, downhill, 0.01 * downhill);
}

TEST(VehiclePhysics, RollsAwayOnSlopeWithoutBrakes) {
  // the holding above is the brakes' doing: without them the truck accelerates downhill
  VehicleRig rig;
  rig.m.P.road_grade_rad = 5.0 * kDeg;
  rig.reset();
  ASSERT_TRUE(rig.run(5.0)) << rig.failure;
  EXPECT_LT(rig.m.Y.chassis_vx_W_mps, -1.0);
}

// ---- steady cornering against the linear single-track model -------------------------------------

TEST(VehiclePhysics, SteadyCorneringYawRateMatchesSingleTrackModel) {
  VehicleRig rig;
  const auto& P = rig.m.P;
  const double v = 10.0;
  const double delta = 1.0 * kDeg;  // mean road-wheel angle
  SpeedController sc;
  const double h = rig.h();
  // start rolling at speed
  rig.m.X.vx_B_mps = v;
  for (double* w : {&rig.m.X.wheel_speed_fl_radps, &rig.m.X.wheel_speed_fr_radps,
                    &rig.m.X.wheel_speed_rl_radps, &rig.m.X.wheel_speed_rr_radps}) {
    *w = v / P.tire_rolling_radius_m;
  }
  rig.m.U.steering_wheel_angle_rad = delta * P.steering_ratio;
  auto drive = [&](VehicleRig& r) {
    const double tq = sc.command(v, r.m.Y.chassis_vx_B_mps, h);
    r.m.U.drive_torque_rl_Nm = r.m.U.drive_torque_rr_Nm = tq / 2;
  };
  ASSERT_TRUE(rig.run(30.0, drive)) << rig.failure;
  double r_sum = 0.0, ay = 0.0;
  int n = 0;
  ASSERT_TRUE(rig.run(5.0, [&](VehicleRig& r) {
    drive(r);
    r_sum += r.m.Y.yaw_rate_radps;
    ay += r.m.Y.chassis_ay_B_mps2;
    ++n;
  })) << rig.failure;
  const double r_sim = r_sum / n;
  ay /= n;

  // linear single-track model with the same parameters
  const double m = rig.total_mass();
  const double L = P.wheelbase_m;
  const double lf = (P.chassis_mass_kg * P.cog_to_front_axle_m + P.rear_axle_mass_kg * L) / m;  // total CoG
  const double lr = L - lf;
  const double Cf = P.tire_cornering_stiffness_per_load * rig.front_static_load_N();  // per axle, N/rad
  const double Cr = P.tire_cornering_stiffness_per_load * rig.rear_static_load_N();
  const double K_us = m / L * (lr / Cf - lf / Cr);  // understeer gradient, rad/(m/s^2)
  const double r_lin = v * delta / (L + K_us * v * v);
  std::printf(
      "cornering v = %.1f m/s, delta = %.2f deg: a_y = %.3f m/s^2, yaw rate %.5f rad/s, single-track %.5f "
      "rad/s (%.2f %%), K_us = %.4f rad/(m/s^2)\n",
      v, delta / kDeg, ay, r_sim, r_lin, 100.0 * (r_sim / r_lin - 1.0), K_us);
  EXPECT_LT(std::abs(ay), 0.5 * 9.81 * 0.1) << "low lateral acceleration";
  EXPECT_NEAR(r_sim, r_lin, 0.05 * r_lin);
}

// ---- roll under a roll moment through the wrench input --------------------------------------------

TEST(VehiclePhysics, RollUnderRollMomentMatchesRollStiffness) {
  VehicleRig rig;
  const auto& P = rig.m.P;
  const double Mx = 20000.0;  // N m, about chassis x, at the slew bearing
  rig.m.U.base_moment_x_C_Nm = Mx;
  ASSERT_TRUE(rig.run(10.0)) << rig.failure;
  const double roll = rig.m.Y.chassis_roll_rad;

  // physics.md 1.3: suspension and tires in series, gravity's destabilising part subtracted
  const double g = P.gravity_mps2;
  auto tangent_rate = [&](double k1, double load) {
    const double k2 = P.spring_rate_quadratic_npm2;
    const double d0 = 2 * load / (k1 + std::sqrt(k1 * k1 + 4 * k2 * load));
    return k1 + 2 * k2 * d0;
  };
  const double lr = P.wheelbase_m - P.cog_to_front_axle_m;
  const double kf = tangent_rate(P.spring_rate_front_npm, P.chassis_mass_kg * g * lr / P.wheelbase_m / 2);
  const double kr =
      tangent_rate(P.spring_rate_rear_npm, P.chassis_mass_kg * g * P.cog_to_front_axle_m / P.wheelbase_m / 2);
  const double s = P.spring_track_m;
  const double K_susp = (kf + kr) * s * s / 2;
  const double K_tire = P.tire_vertical_stiffness_npm *
                        (P.track_front_m * P.track_front_m + P.track_rear_m * P.track_rear_m) / 2;
  const double K_roll = 1.0 / (1.0 / K_susp + 1.0 / K_tire);
  const double h_s = P.cog_height_m - 0.5 * (P.roll_centre_height_front_m + P.roll_centre_height_rear_m);
  const double phi_pred = Mx / (K_roll - P.chassis_mass_kg * g * h_s);
  std::printf("roll moment %.0f N m: roll %.5f rad, predicted %.5f rad (%.1f %%); K_roll = %.0f N m/rad\n",
              Mx, roll, phi_pred, 100.0 * (roll / phi_pred - 1.0), K_roll);
  EXPECT_NEAR(roll, phi_pred, 0.10 * phi_pred);
  EXPECT_LT(rig.m.Y.load_transfer_ratio, 0.0)
      << "a positive roll moment (right side down) loads the right wheels";
}

// ---- accelerate to 5 m/s, brake to standstill -------------------------------------------------------

struct StopRecord {
  bool ok = true;
  std::string failure;
  double max_slip_rolling = 0.0;   // |slip| while |v| > 0.5 m/s
  double max_slip = 0.0;           // |slip| over the whole run, standstill included
  double max_force_ratio = 0.0;    // max |F_x| / (mu F_z)
  double max_force_braking = 0.0;  // max |F_x| while braking, N
  double max_force_stop = 0.0;     // max |F_x| after the stop, N
  double max_slip_speed_stop = 0;  // |v - omega r| at standstill, m/s
  double t_stop = -1.0;            // first time the speed fell below 1 cm/s
  std::vector<double> extrema;     // |speed| at its successive extrema after the stop
  double t_settled = -1.0;         // from then on |v| < 1 mm/s
  double final_speed = 0.0;
  double rollback_m = 0.0;
  bool finite = true;
};

// Accelerate to 5 m/s, then brake with `brake_Nm` per wheel, built up over 0.3 s as an air brake's
// pressure is [A].
StopRecord accelerate_and_brake(std::optional<Method> method, double brake_Nm = 6000.0) {
  VehicleRig rig(method);
  SpeedController sc;
  StopRecord rec;
  double path = 0.0, path_stop = 0.0, path_min_after = 1e9;
  double prev_v = 0.0, prev_dv = 0.0;
  const bool ok = rig.run(30.0, [&](VehicleRig& r) {
    auto& U = r.m.U;
    const auto& Y = r.m.Y;
    const double t = r.m.t_s;
    const double v = Y.chassis_vx_B_mps;
    path += v * r.h();
    if (t < 12.0) {
      const double tq = sc.command(std::min(5.0, 0.6 * t), v, r.h());
      U.drive_torque_rl_Nm = U.drive_torque_rr_Nm = tq / 2;
      set_brakes(r.m, 0.0);
    } else {
      U.drive_torque_rl_Nm = U.drive_torque_rr_Nm = 0.0;
      set_brakes(r.m, brake_Nm * std::min(1.0, (t - 12.0) / 0.3));
    }
    const std::array<double, 4> slips{Y.slip_x_fl, Y.slip_x_fr, Y.slip_x_rl, Y.slip_x_rr};
    const std::array<double, 4> fx{Y.tire_force_x_fl_N, Y.tire_force_x_fr_N, Y.tire_force_x_rl_N,
                                   Y.tire_force_x_rr_N};
    const std::array<double, 4> fz{Y.wheel_load_fl_N, Y.wheel_load_fr_N, Y.wheel_load_rl_N,
                                   Y.wheel_load_rr_N};
    for (size_t w = 0; w < 4; ++w) {
      if (!std::isfinite(slips[w]) || !std::isfinite(fx[w])) rec.finite = false;
      rec.max_slip = std::max(rec.max_slip, std::abs(slips[w]));
      rec.max_force_ratio =
          std::max(rec.max_force_ratio, std::abs(fx[w]) / (r.m.P.tire_friction_coefficient * fz[w]));
      if (std::abs(v) > 0.5) rec.max_slip_rolling = std::max(rec.max_slip_rolling, std::abs(slips[w]));
      if (rec.t_stop > 0) rec.max_force_stop = std::max(rec.max_force_stop, std::abs(fx[w]));
      if (t > 12.0 && rec.t_stop < 0)
        rec.max_force_braking = std::max(rec.max_force_braking, std::abs(fx[w]));
    }
    if (t > 12.0 && rec.t_stop < 0 && std::abs(v) < 0.01) {
      rec.t_stop = t;
      path_stop = path;
    }
    if (rec.t_stop > 0) {
      path_min_after = std::min(path_min_after, path);
      rec.max_slip_speed_stop = std::max(rec.max_slip_speed_stop,
                                         std::abs(Y.wheel_speed_fl_radps * r.m.P.tire_rolling_radius_m - v));
      const double dv = v - prev_v;
      if (dv * prev_dv < 0.0 && std::abs(prev_v) > 1e-4) rec.extrema.push_back(std::abs(prev_v));
      prev_dv = dv;
      if (std::abs(v) >= 1e-3) {
        rec.t_settled = -1.0;
      } else if (rec.t_settled < 0) {
        rec.t_settled = t;
      }
    }
    prev_v = v;
  });
  rec.ok = ok;
  rec.failure = rig.failure;
  rec.final_speed = rig.m.Y.chassis_vx_B_mps;
  rec.rollback_m = path_stop - path_min_after;
  return rec;
}

TEST(VehiclePhysics, AcceleratesThenBrakesToStandstillWithoutSpikeOrOscillation) {
  const StopRecord r = accelerate_and_brake(std::nullopt);
  std::string ext;
  for (double e : r.extrema) ext += " " + std::to_string(e);
  std::printf(
      "brake to stop (6 kN m per wheel): max |slip| rolling %.4f, overall %.4f; max |F_x| braking %.0f N, "
      "after "
      "the stop %.0f N, max |F_x|/(mu F_z) %.3f; stopped at %.2f s, settled (|v| < 1 mm/s) at %.2f s, max |v "
      "- w r| "
      "at standstill %.3f m/s, roll-back %.4f m; speed extrema after the stop:%s\n",
      r.max_slip_rolling, r.max_slip, r.max_force_braking, r.max_force_stop, r.max_force_ratio, r.t_stop,
      r.t_settled, r.max_slip_speed_stop, r.rollback_m, ext.c_str());
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(r.finite);
  ASSERT_GT(r.t_stop, 12.0) << "the truck must come to a stop";
  EXPECT_LT(r.max_slip_rolling, 0.1) << "no wheel locks and the slip has no spike";
  // near standstill the slip is a ratio of small speeds (bounded through v_N); the force is what
  // acts, and it must not spike when the truck comes to rest
  EXPECT_LE(r.max_slip, 1.0) << "the slip stays within the paper's bound, also at standstill";
  EXPECT_LT(r.max_force_stop, r.max_force_braking) << "no tire force spike at standstill";
  EXPECT_LT(r.max_force_ratio, 1.0) << "friction limit";
  EXPECT_LT(r.max_slip_speed_stop, 0.2) << "no slip-velocity spike at standstill";
  // the truck rocks back once on its tires and springs; what follows must die out quickly
  for (size_t i = 1; i < r.extrema.size(); ++i)
    EXPECT_LT(r.extrema[i], 0.5 * r.extrema[i - 1]) << "extremum " << i;
  EXPECT_GT(r.t_settled, 0.0);
  EXPECT_LT(r.t_settled - r.t_stop, 3.0) << "settles within 3 s";
  EXPECT_LT(r.rollback_m, 0.05);
  EXPECT_LT(std::abs(r.final_speed), 1e-3);
}

TEST(VehiclePhysics, LockedWheelsKeepSlipBoundedByOne) {
  // 12 kN m per wheel exceeds the rear tires' grip: the rear wheels lock (no ABS), slip -> -1
  const StopRecord r = accelerate_and_brake(std::nullopt, 12000.0);
  std::printf(
      "brake to stop (12 kN m per wheel): max |slip| rolling %.4f, overall %.4f, max |F_x|/(mu F_z) %.3f, "
      "stopped at %.2f s\n",
      r.max_slip_rolling, r.max_slip, r.max_force_ratio, r.t_stop);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(r.finite);
  EXPECT_GT(r.max_slip_rolling, 0.5) << "wheels should lock";
  EXPECT_LT(r.max_slip, 1.1)
      << "the paper's slip is bounded by 1 in braking (plus smoothing and the transient)";
  EXPECT_LT(r.max_force_ratio, 1.1)
      << "the locked tires slide at the friction limit (the patch damper adds a transient)";
  EXPECT_LT(std::abs(r.final_speed), 1e-3);
}

// ---- solvers at 2 kHz ------------------------------------------------------------------------------

// Operating points for the numerics: standstill braked, rolling at 10 m/s, cornering, on a slope.
std::vector<std::pair<std::string, veh::Model>> operating_points() {
  std::vector<std::pair<std::string, veh::Model>> ops;
  {
    VehicleRig r;
    set_brakes(r.m, 6000.0);
    r.run(3.0);
    ops.emplace_back("standstill, brakes 6 kN m", r.m);
  }
  for (double steer : {0.0, 0.35}) {
    VehicleRig r;
    r.m.X.vx_B_mps = 10.0;
    for (double* w : {&r.m.X.wheel_speed_fl_radps, &r.m.X.wheel_speed_fr_radps, &r.m.X.wheel_speed_rl_radps,
                      &r.m.X.wheel_speed_rr_radps}) {
      *w = 10.0 / r.m.P.tire_rolling_radius_m;
    }
    r.m.U.steering_wheel_angle_rad = steer;
    r.run(3.0);
    ops.emplace_back(steer == 0.0 ? "rolling 10 m/s" : "cornering 10 m/s", r.m);
  }
  {
    VehicleRig r;
    r.m.P.road_grade_rad = 5.0 * kDeg;
    r.reset();
    set_brakes(r.m, 4000.0);
    r.run(5.0);
    ops.emplace_back("5 deg slope, braked", r.m);
  }
  return ops;
}

// The linearised model's eigenvalues against each method's stability region at h = 0.5 ms.
TEST(VehicleNumerics, SpectrumLiesInsideRk4StabilityRegionAt2kHz) {
  const double h = 0.0005;
  const Method methods[] = {Method::kEuler, Method::kHeun, Method::kRk3, Method::kRk4, Method::kDopri5};
  std::printf(
      "max |R(h lambda)| over the non-zero eigenvalues at h = 0.5 ms (< 1: stable), stiffest |lambda| h\n");
  std::printf("%-28s %10s %8s %8s %8s %8s %8s\n", "operating point", "|l|h max", "euler", "heun", "rk3",
              "rk4", "dopri5");
  for (const auto& [name, model] : operating_points()) {
    const auto ev = vehicle_spectrum(model);
    double stiff = 0.0;
    for (const auto& l : ev) stiff = std::max(stiff, std::abs(l) * h);
    std::printf("%-28s %10.3f", name.c_str(), stiff);
    for (Method m : methods) {
      double worst = 0.0;
      for (const auto& l : ev) {
        if (std::abs(l) > 1e-3)
          worst = std::max(worst, stability_modulus(m, h * l));  // skip rigid-body zeros
      }
      std::printf(" %8.5f", worst);
      if (m == Method::kRk4 || m == Method::kDopri5) {
        EXPECT_LE(worst, 1.0 + 1e-9) << name << ", " << method_name(m);
      }
    }
    std::printf("\n");
    // the model's own eigenvalues must be stable (no growing mode of the physics itself)
    for (const auto& l : ev) EXPECT_LT(l.real(), 1e-6) << name << ": unstable mode " << l;
  }
}

struct SolverCase {
  std::optional<Method> method;
  const char* name;
};

// Which fixed-step solvers stay stable on the standstill, slope and braking cases, at the 2 kHz of
// the paper and at 800 Hz, where the stiffest mode (about -1900 1/s, wheel spin on the held brake
// and the brake bristles) leaves Euler's and Heun's real-axis limit (h < 2/1900 s) but not RK3's or RK4's.
TEST(VehicleNumerics, WhichSolversStayStable) {
  const SolverCase cases[] = {{std::nullopt, "baked ode4"}, {Method::kEuler, "euler"},
                              {Method::kHeun, "heun"},      {Method::kRk3, "rk3"},
                              {Method::kRk4, "rk4"},        {Method::kDopri5, "dopri5"}};
  // expected outcome per solver at (2 kHz, 800 Hz): recorded here; a change fails the test
  const bool expect_2k[] = {true, true, true, true, true, true};
  const bool expect_800[] = {true, false, false, true, true, true};
  std::printf("%-11s %-12s %-12s %-12s %-12s\n", "solver", "still 2kHz", "slope 2kHz", "brake 2kHz",
              "brake 800Hz");
  for (size_t i = 0; i < std::size(cases); ++i) {
    const auto& c = cases[i];
    VehicleRig still(c.method);
    const bool a = still.run(10.0) && std::abs(still.m.Y.chassis_vz_W_mps) < 1e-3;
    VehicleRig slope(c.method);
    slope.m.P.road_grade_rad = 5.0 * kDeg;
    slope.reset();
    set_brakes(slope.m, 4000.0);
    const bool b = slope.run(10.0) && std::abs(slope.m.Y.chassis_vx_W_mps) < 1e-3;
    const StopRecord r = accelerate_and_brake(c.method);
    const bool cc = r.ok && r.finite && std::abs(r.final_speed) < 1e-3;
    bool d = false;
    if (c.method) {
      VehicleRig coarse(c.method, 1.0 / 800.0);
      set_brakes(coarse.m, 6000.0);
      d = coarse.run(5.0) && std::abs(coarse.m.Y.chassis_vx_W_mps) < 1e-3;
    } else {
      d = true;  // the baked step has its fixed 2 kHz
    }
    auto word = [](bool ok) { return ok ? "stable" : "UNSTABLE"; };
    std::printf("%-11s %-12s %-12s %-12s %-12s\n", c.name, word(a), word(b), word(cc),
                c.method ? word(d) : "(n/a)");
    EXPECT_EQ(a && b && cc, expect_2k[i]) << c.name << " at 2 kHz";
    EXPECT_EQ(d, expect_800[i]) << c.name << " at 800 Hz";
    RecordProperty(std::string(c.name) + "_2kHz", word(a && b && cc));
    RecordProperty(std::string(c.name) + "_800Hz", word(d));
  }
}

}  // namespace
}  // namespace vmsim::test
