// The hydraulic manipulator on the truck, with its controller: holding a load, following an
// end-effector velocity command like a heavy hydraulic arm, the IK's accuracy, scaling and
// singularity behaviour, the roll the arm causes, and what the solvers do to the oil model.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "plant/machine.h"

namespace vmsim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The arm stretched out sideways (to the right) and horizontal: the pose of the largest roll moment.
void stretched_sideways(pl::Params& P) {
  P.initial_slew_rad = -kPi / 2;
  P.initial_boom_rad = 0.0;
  P.initial_arm_rad = 0.0;
  P.initial_tool_rad = 0.0;
}

struct HoldResult {
  std::array<double, 4> drift{};       // rad, over the 60 s
  std::array<double, 3> dp_rel{};      // relative change of p_A of boom, arm, tool
  double max_abs_flow = 0.0;           // m^3/s into any chamber
  std::array<double, 3> load_error{};  // (F_hyd - F_static) / F_static, boom, arm, tool
  std::array<double, 3> leak_drift{};  // rad: the internal leakage's share, C_li dp / (A_A r) * 60 s
};

HoldResult hold(double internal_leak, double valve_leak, double external_leak) {
  Machine mc(std::nullopt, pl::kBakedStep_s, /*with_controller=*/false);  // valves closed
  stretched_sideways(mc.plant.P);
  mc.plant.P.cylinder_internal_leakage_m3psPa = internal_leak;
  mc.plant.P.valve_leak_opening = valve_leak;
  mc.plant.P.cylinder_external_leakage_m3psPa = external_leak;
  mc.reset();
  EXPECT_TRUE(mc.run(30.0)) << mc.failure;  // the truck settles under the arm
  const auto& Y = mc.plant.Y;
  const std::array<double, 4> q0{Y.joint_slew_rad, Y.joint_boom_rad, Y.joint_arm_rad, Y.joint_tool_rad};
  const std::array<double, 3> p0{Y.p_A_boom_Pa, Y.p_A_arm_Pa, Y.p_A_tool_Pa};
  HoldResult r;
  // leakage-explained sinking rate of each cylinder at the start, from its pressure difference
  const auto& P = mc.plant.P;
  const std::array<double, 3> dp{Y.p_A_boom_Pa - Y.p_B_boom_Pa, Y.p_A_arm_Pa - Y.p_B_arm_Pa,
                                 Y.p_A_tool_Pa - Y.p_B_tool_Pa};
  const std::array<double, 3> bore{P.boom_bore_m, P.arm_bore_m, P.tool_bore_m};
  const std::array<double, 3> lever{Y.boom_lever_m, Y.arm_lever_m, Y.tool_lever_m};
  for (size_t i = 0; i < 3; ++i) {
    const double A_A = kPi * bore[i] * bore[i] / 4;
    r.leak_drift[i] = internal_leak * dp[i] / (A_A * lever[i]) * 60.0;
  }
  EXPECT_TRUE(mc.run(60.0, [&](Machine& m) {
    const auto& y = m.plant.Y;
    for (double q : {y.Q_A_boom_m3ps, y.Q_B_boom_m3ps, y.Q_A_arm_m3ps, y.Q_B_arm_m3ps, y.Q_A_tool_m3ps,
                     y.Q_B_tool_m3ps, y.Q_A_slew_m3ps, y.Q_B_slew_m3ps}) {
      r.max_abs_flow = std::max(r.max_abs_flow, std::abs(q));
    }
  })) << mc.failure;
  const std::array<double, 4> q1{Y.joint_slew_rad, Y.joint_boom_rad, Y.joint_arm_rad, Y.joint_tool_rad};
  const std::array<double, 3> p1{Y.p_A_boom_Pa, Y.p_A_arm_Pa, Y.p_A_tool_Pa};
  for (size_t i = 0; i < 4; ++i) r.drift[i] = q1[i] - q0[i];
  for (size_t i = 0; i < 3; ++i) r.dp_rel[i] = (p1[i] - p0[i]) / p0[i];
  // the static load each cylinder must carry: gravity's generalised force at rest, by the exported
  // rigid-body bias (zero velocities), divided by the lever arm
  pl::Model still = mc.plant;
  double* u = &still.X.wx_B_radps;
  (void)u;
  for (double* v :
       {&still.X.wx_B_radps, &still.X.wy_B_radps, &still.X.wz_B_radps, &still.X.vx_B_mps, &still.X.vy_B_mps,
        &still.X.vz_B_mps, &still.X.front_axle_heave_rate_mps, &still.X.front_axle_roll_rate_radps,
        &still.X.rear_axle_heave_rate_mps, &still.X.rear_axle_roll_rate_radps, &still.X.joint_slew_rate_radps,
        &still.X.joint_boom_rate_radps, &still.X.joint_arm_rate_radps, &still.X.joint_tool_rate_radps}) {
    *v = 0.0;
  }
  std::array<double, pl::kNumDof> c{};
  pl::rigid_bias_raw(0.0, reinterpret_cast<const double*>(&still.X),
                     reinterpret_cast<const double*>(&still.U), reinterpret_cast<const double*>(&still.P),
                     c.data());
  const std::array<double, 3> F{Y.boom_actuator_force, Y.arm_actuator_force, Y.tool_actuator_force};
  for (size_t i = 0; i < 3; ++i) {
    const double F_static = c[11 + i] / lever[i];  // boom, arm, tool are generalised coordinates 11..13
    r.load_error[i] = (F[i] - F_static) / F_static;
  }
  return r;
}

void print(const char* what, const HoldResult& r) {
  std::printf(
      "%s: drift over 60 s slew %.2e boom %.2e arm %.2e tool %.2e rad (leakage explains %.2e %.2e %.2e); "
      "p_A change %.2e %.2e %.2e; max |Q| %.2e m^3/s; piston force vs static load %+.2e %+.2e %+.2e\n",
      what, r.drift[0], r.drift[1], r.drift[2], r.drift[3], r.leak_drift[0], r.leak_drift[1], r.leak_drift[2],
      r.dp_rel[0], r.dp_rel[1], r.dp_rel[2], r.max_abs_flow, r.load_error[0], r.load_error[1],
      r.load_error[2]);
}

TEST(ArmHolding, ValvesClosedStretchedArmHoldsFor60s) {
  const HoldResult tight = hold(0.0, 0.0, 0.0);
  print("holding, no leakage", tight);
  for (double d : tight.drift) EXPECT_LT(std::abs(d), 1e-3);
  for (double d : tight.dp_rel) EXPECT_LT(std::abs(d), 0.01) << "pressures steady";
  EXPECT_LT(tight.max_abs_flow, 1e-6) << "flow about zero (1e-6 m^3/s = 0.06 L/min)";
  for (double e : tight.load_error)
    EXPECT_LT(std::abs(e), 0.02) << "p_A A_A - p_B A_B carries the static load";
}

TEST(ArmHolding, LeakageExplainsTheDrift) {
  const HoldResult def = hold(pl::Params{}.cylinder_internal_leakage_m3psPa, pl::Params{}.valve_leak_opening,
                              pl::Params{}.cylinder_external_leakage_m3psPa);
  print("holding, default leakage", def);
  const HoldResult worn =
      hold(1e-13, pl::Params{}.valve_leak_opening, pl::Params{}.cylinder_external_leakage_m3psPa);
  print("holding, worn seals (1e-13)", worn);
  for (size_t i = 0; i < 3; ++i) {
    // the boom, arm and tool sink (negative drift), by at most 1 mrad plus the leakage's share
    EXPECT_LT(std::abs(def.drift[i + 1]), 1e-3 + 2.0 * std::abs(def.leak_drift[i]));
    EXPECT_LT(std::abs(worn.drift[i + 1]), 1e-3 + 2.0 * std::abs(worn.leak_drift[i]));
  }
  // ten times the leakage: the boom sinks clearly more, in the direction the load pulls
  EXPECT_LT(worn.drift[1], def.drift[1]);
  EXPECT_GT(std::abs(worn.drift[1]), 0.5 * std::abs(worn.leak_drift[0])) << "the leakage must show";
}

// ---- closed loop: an end-effector velocity command -------------------------------------------------

struct StepResponse {
  bool ok = true;
  std::string failure;
  std::array<double, 4> desired{};  // steady desired joint rate, rad/s
  std::array<double, 4> actual{};   // steady actual joint rate
  std::array<double, 4> peak{};     // peak actual rate over the peak desired one (same sign as desired)
  std::array<double, 4> peak_vs_steady{};  // peak actual rate over the steady desired one
  std::array<double, 4> t63{};             // s to reach 63 % of the desired rate (the lag)
  double max_pressure = 0.0, relief = 0.0;
  double tip_speed = 0.0, commanded = 0.0;  // m/s, in the arm plane
  bool finite = true;
};

StepResponse step_response(double reach, double height, double slew,
                           std::optional<Method> method = std::nullopt) {
  Machine mc(method);
  StepResponse r;
  r.relief = mc.plant.P.relief_pressure_Pa;
  r.commanded = std::hypot(reach, height);
  r.ok = mc.run(3.0);  // settle
  const double t0 = mc.plant.t_s;
  std::array<double, 4> got63{};
  std::array<std::vector<double>, 4> acts, dess;
  std::vector<double> reach_log, height_log;
  r.ok = r.ok && mc.run(5.0, [&](Machine& m) {
    m.ctrl.U.cmd_reach_mps = reach;
    m.ctrl.U.cmd_height_mps = height;
    m.ctrl.U.cmd_slew_radps = slew;
    const auto& Y = m.plant.Y;
    const double t = m.plant.t_s - t0;
    const std::array<double, 4> act{Y.joint_slew_rate_radps, Y.joint_boom_rate_radps, Y.joint_arm_rate_radps,
                                    Y.joint_tool_rate_radps};
    // desired: the IK's joint rates; the machine (ramp, valves, oil, inertia) lags them
    const std::array<double, 4> des{m.ctrl.Y.ik_rate_slew_radps, m.ctrl.Y.ik_rate_boom_radps,
                                    m.ctrl.Y.ik_rate_arm_radps, m.ctrl.Y.ik_rate_tool_radps};
    for (size_t i = 0; i < 4; ++i) {
      acts[i].push_back(act[i]);
      dess[i].push_back(des[i]);
      if (got63[i] == 0.0 && std::abs(des[i]) > 1e-3 && act[i] / des[i] > 0.63) got63[i] = t;
      if (t > 4.0) {
        r.desired[i] += des[i] / 2000.0;
        r.actual[i] += act[i] / 2000.0;
      }
    }
    for (double p : {Y.p_A_boom_Pa, Y.p_B_boom_Pa, Y.p_A_arm_Pa, Y.p_B_arm_Pa, Y.p_A_tool_Pa, Y.p_B_tool_Pa,
                     Y.p_A_slew_Pa, Y.p_B_slew_Pa, Y.p_supply_Pa}) {
      r.max_pressure = std::max(r.max_pressure, p);
      if (!std::isfinite(p)) r.finite = false;
    }
    reach_log.push_back(Y.tool_reach_m);
    height_log.push_back(Y.tool_height_m);
  });
  r.failure = mc.failure;
  r.t63 = got63;
  // overshoot: the largest actual rate in the direction of the steady desired one, relative to the
  // largest desired rate. The desired rates are not constant: for a constant tool-tip velocity the
  // IK's joint rates change with the pose, so the response is compared with the largest of them.
  for (size_t i = 0; i < 4; ++i) {
    const double sgn = r.desired[i] >= 0 ? 1.0 : -1.0;
    double peak = 0.0, peak_des = 0.0;
    for (double a : acts[i]) peak = std::max(peak, sgn * a);
    for (double d : dess[i]) peak_des = std::max(peak_des, sgn * d);
    r.peak[i] = peak_des > 0 ? peak / peak_des : 0.0;
    r.peak_vs_steady[i] = std::abs(r.desired[i]) > 0 ? peak / std::abs(r.desired[i]) : 0.0;
  }
  // tool-tip speed in the arm plane over the last second
  const size_t n = reach_log.size();
  if (n > 2000) {
    r.tip_speed =
        std::hypot(reach_log[n - 1] - reach_log[n - 2001], height_log[n - 1] - height_log[n - 2001]) / 1.0;
  }
  return r;
}

TEST(ArmClosedLoop, FollowsAnEndEffectorVelocityCommandLikeAHeavyHydraulicArm) {
  const StepResponse r = step_response(0.25, 0.10, 0.1);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(r.finite);
  const char* names[] = {"slew", "boom", "arm", "tool"};
  for (size_t i = 0; i < 4; ++i) {
    std::printf(
        "%-5s desired %+.4f rad/s, actual %+.4f rad/s, peak %.3f of the largest desired rate (%.3f of the "
        "steady one), 63 %% after %.3f s\n",
        names[i], r.desired[i], r.actual[i], r.peak[i], r.peak_vs_steady[i], r.t63[i]);
  }
  std::printf("tool tip speed %.4f m/s for %.4f m/s commanded; max pressure %.1f bar (relief %.0f bar)\n",
              r.tip_speed, r.commanded, r.max_pressure / 1e5, r.relief / 1e5);
  for (size_t i = 0; i < 4; ++i) {
    if (std::abs(r.desired[i]) < 0.01) continue;  // joints the IK hardly uses
    EXPECT_NEAR(r.actual[i], r.desired[i], 0.05 * std::abs(r.desired[i]) + 0.002) << names[i] << " follows";
    EXPECT_LE(r.peak[i], 1.10) << names[i] << ": overshoot at most 10 %";
    EXPECT_GT(r.t63[i], 0.05) << names[i] << ": a heavy hydraulic joint lags its command";
    EXPECT_LE(std::abs(r.actual[i]), 0.5)
        << names[i] << ": hydraulic rates of physics.md 3.4 (0.1-0.5 rad/s)";
  }
  EXPECT_GE(std::abs(r.actual[1]) + std::abs(r.actual[2]), 0.05) << "the arm moves";
  EXPECT_LT(r.max_pressure, r.relief + 20e5) << "pressures within the relief setting";
}

// ---- the IK on its own ------------------------------------------------------------------------------

// Reach and height of the tool tip from the plant's own kinematics (an independent Jacobian).
std::pair<double, double> reach_height(pl::Model m, double boom, double arm, double tool) {
  m.X.joint_boom_rad = boom, m.X.joint_arm_rad = arm, m.X.joint_tool_rad = tool;
  pl::outputs(m);
  return {m.Y.tool_reach_m, m.Y.tool_height_m};
}

struct IkOut {
  std::array<double, 4> rate{};
  double scale = 1.0;
  double tip_reach = 0.0, tip_height = 0.0;  // J rate, by finite differences of the plant
};

IkOut ik(double boom, double arm, double tool, double reach, double height, double slew = 0.0) {
  ac::Model c;
  ac::initialize(c);
  c.U.joint_slew_rad = -kPi / 2, c.U.joint_boom_rad = boom, c.U.joint_arm_rad = arm,
  c.U.joint_tool_rad = tool;
  c.U.cmd_reach_mps = reach, c.U.cmd_height_mps = height, c.U.cmd_slew_radps = slew;
  ac::step(c);  // first sample: takes over the pose (tool pitch reference = current pitch)
  ac::outputs(c);
  IkOut o;
  o.rate = {c.Y.ik_rate_slew_radps, c.Y.ik_rate_boom_radps, c.Y.ik_rate_arm_radps, c.Y.ik_rate_tool_radps};
  o.scale = c.Y.ik_scale;
  pl::Model m;
  pl::initialize(m);
  const double e = 1e-6;
  const auto a = reach_height(m, boom - e * o.rate[1], arm - e * o.rate[2], tool - e * o.rate[3]);
  const auto b = reach_height(m, boom + e * o.rate[1], arm + e * o.rate[2], tool + e * o.rate[3]);
  o.tip_reach = (b.first - a.first) / (2 * e);
  o.tip_height = (b.second - a.second) / (2 * e);
  return o;
}

TEST(ArmIk, ReachesTheCommandedVelocityWhereNoLimitIsActive) {
  // poses across the workspace, away from limits and the stretched singularity
  const std::array<std::array<double, 3>, 5> poses{
      {{0.5, -1.5, -0.4}, {0.2, -1.0, 0.3}, {0.8, -2.0, -0.8}, {-0.3, -0.8, 0.5}, {0.0, -1.3, 0.0}}};
  const std::array<std::array<double, 2>, 4> cmds{{{0.2, 0.0}, {0.0, 0.2}, {-0.15, 0.1}, {0.1, -0.1}}};
  double worst = 0.0;
  for (const auto& p : poses) {
    for (const auto& c : cmds) {
      const IkOut o = ik(p[0], p[1], p[2], c[0], c[1]);
      ASSERT_DOUBLE_EQ(o.scale, 1.0) << "no limit should be active";
      const double err = std::hypot(o.tip_reach - c[0], o.tip_height - c[1]) / std::hypot(c[0], c[1]);
      worst = std::max(worst, err);
      EXPECT_LT(err, 0.02) << "pose " << p[0] << " " << p[1] << " " << p[2] << ", command " << c[0] << " "
                           << c[1];
    }
  }
  std::printf("IK: worst relative error of the tool-tip velocity %.2e (20 poses and commands)\n", worst);
}

TEST(ArmIk, ScalingKeepsTheDirection) {
  const IkOut o = ik(0.5, -1.5, -0.4, 2.0, 1.0, 0.5);  // far beyond the rate limits and the pump
  std::printf("IK scaling: scale %.4f, tip velocity (%.4f, %.4f) for a command (2, 1), slew %.4f for 0.5\n",
              o.scale, o.tip_reach, o.tip_height, o.rate[0]);
  EXPECT_LT(o.scale, 1.0);
  EXPECT_GT(o.scale, 0.0);
  const double angle = std::atan2(o.tip_height, o.tip_reach) - std::atan2(1.0, 2.0);
  EXPECT_LT(std::abs(angle), 0.01) << "direction of the tool tip kept";
  EXPECT_NEAR(o.rate[0], 0.5 * o.scale, 1e-9) << "the slew shares the one scale factor";
  const std::array<double, 4> lim{0.3, 0.3, 0.4, 0.5};
  for (size_t i = 0; i < 4; ++i) EXPECT_LE(std::abs(o.rate[i]), lim[i] * (1 + 1e-9)) << "joint " << i;
}

TEST(ArmIk, RatesStayBoundedAtTheStretchedArmSingularity) {
  // arm stretched in line with the boom, commanded further out: the Jacobian loses rank
  double worst = 0.0;
  for (double arm : {0.0, 1e-4, -1e-3, -0.01}) {
    const IkOut o = ik(0.1, arm, 0.0, 0.3, 0.0);
    for (double r : o.rate) {
      ASSERT_TRUE(std::isfinite(r));
      worst = std::max(worst, std::abs(r));
    }
  }
  std::printf("IK at the stretched-arm singularity: largest joint rate %.4f rad/s\n", worst);
  EXPECT_LE(worst, 0.5 + 1e-9);
}

// ---- roll: the arm sideways at full reach ------------------------------------------------------------

TEST(ArmRoll, SidewaysAtFullReachRollsTheTruckAsThePaperReports) {
  Machine mc(std::nullopt, pl::kBakedStep_s, false);
  stretched_sideways(mc.plant.P);
  mc.reset();
  ASSERT_TRUE(mc.run(30.0)) << mc.failure;
  const auto& Y = mc.plant.Y;
  std::printf(
      "arm sideways, reach %.2f m: roll %.4f rad, pitch %.4f rad; wheel loads %.0f %.0f %.0f %.0f N, "
      "load transfer %.3f\n",
      Y.tool_reach_m, Y.chassis_roll_rad, Y.chassis_pitch_rad, Y.wheel_load_fl_N, Y.wheel_load_fr_N,
      Y.wheel_load_rl_N, Y.wheel_load_rr_N, Y.load_transfer_ratio);
  EXPECT_GT(Y.chassis_roll_rad, 0.2);
  EXPECT_LT(Y.chassis_roll_rad, 0.4);
  // moment balance about the machine's centre of gravity: the wheel loads carry the weight and
  // have no moment about it (the tire contacts are below the wheel centres)
  const std::array<double, 4> Fz{Y.wheel_load_fl_N, Y.wheel_load_fr_N, Y.wheel_load_rl_N, Y.wheel_load_rr_N};
  const std::array<double, 4> yw{Y.wheel_centre_fl_y_W_m, Y.wheel_centre_fr_y_W_m, Y.wheel_centre_rl_y_W_m,
                                 Y.wheel_centre_rr_y_W_m};
  const std::array<double, 4> xw{Y.wheel_centre_fl_x_W_m, Y.wheel_centre_fr_x_W_m, Y.wheel_centre_rl_x_W_m,
                                 Y.wheel_centre_rr_x_W_m};
  const auto& P = mc.plant.P;
  const double mass = P.chassis_mass_kg + P.front_axle_mass_kg + P.rear_axle_mass_kg + P.slew_mass_kg +
                      P.boom_mass_kg + P.arm_mass_kg + P.tool_mass_kg;
  const double W = mass * P.gravity_mps2;
  double sum = 0.0, mx = 0.0, my = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    sum += Fz[i];
    mx += Fz[i] * (yw[i] - Y.machine_com_y_W_m);
    my += Fz[i] * (xw[i] - Y.machine_com_x_W_m);
  }
  const double half_track = P.track_front_m / 2;
  std::printf(
      "  sum of wheel loads %.0f N for a weight of %.0f N; moments about the centre of gravity %.0f N m "
      "(roll), "
      "%.0f N m (pitch)\n",
      sum, W, mx, my);
  EXPECT_NEAR(sum, W, 0.01 * W);
  EXPECT_LT(std::abs(mx), 0.03 * W * half_track) << "roll moment balance";
  EXPECT_LT(std::abs(my), 0.03 * W * half_track) << "pitch moment balance";
  EXPECT_LT(Y.load_transfer_ratio, 0.0) << "the right wheels carry more";
}

// ---- solvers: the oil model's high-frequency oscillation -----------------------------------------------

// RMS (bar) of a pressure's high-frequency part: the signal minus its 50 ms moving average.
double hf_rms_bar(const std::vector<double>& p, size_t from, size_t to) {
  const size_t w = 100;
  double acc = 0.0;
  size_t n = 0;
  for (size_t i = from; i + w / 2 < to && i >= w / 2; ++i) {
    double avg = 0.0;
    for (size_t k = i - w / 2; k < i + w / 2; ++k) avg += p[k];
    avg /= static_cast<double>(w);
    acc += (p[i] - avg) * (p[i] - avg);
    ++n;
  }
  return n ? std::sqrt(acc / static_cast<double>(n)) / 1e5 : 0.0;
}

std::vector<double> tool_pressure(std::optional<Method> method, int substeps, bool* ok) {
  // the arm moves for 3 s and stops; the tool chamber is sampled at 2 kHz
  Machine mc(method, pl::kBakedStep_s / substeps);
  std::vector<double> p;
  *ok = mc.run(8.0, [&](Machine& m) {
    const double t = m.plant.t_s;
    m.ctrl.U.cmd_reach_mps = (t > 2 && t < 5) ? 0.2 : 0.0;
    m.ctrl.U.cmd_height_mps = (t > 2 && t < 5) ? 0.1 : 0.0;
    if (m.plant.tick % static_cast<std::uint64_t>(substeps) == 0) p.push_back(m.plant.Y.p_A_tool_Pa);
  });
  return p;
}

TEST(ArmNumerics, EulerShowsTheOilModelsHighFrequencyOscillationAndRk4DoesNot) {
  bool ok = false;
  const auto ref = tool_pressure(Method::kRk4, 8, &ok);  // 16 kHz reference
  ASSERT_TRUE(ok);
  const size_t a = 12000, b = 16000;  // 6-8 s: after the motion, while the oil springs ring
  const double hf_ref = hf_rms_bar(ref, a, b);
  std::printf(
      "high-frequency RMS of the tool's chamber A pressure, 6-8 s: reference (RK4, 16 kHz) %.3f bar\n",
      hf_ref);
  double hf_euler = 0, hf_heun = 0, hf_rk4 = 0;
  for (Method m : {Method::kEuler, Method::kHeun, Method::kRk3, Method::kRk4}) {
    const auto p = tool_pressure(m, 1, &ok);
    ASSERT_TRUE(ok) << method_name(m);
    const double hf = hf_rms_bar(p, a, b);
    std::printf("  %-6s at 2 kHz: %.3f bar (%.2f x the reference)\n", std::string(method_name(m)).c_str(), hf,
                hf / hf_ref);
    if (m == Method::kEuler) hf_euler = hf;
    if (m == Method::kHeun) hf_heun = hf;
    if (m == Method::kRk4) hf_rk4 = hf;
    RecordProperty(std::string(method_name(m)) + "_hf_ratio", std::to_string(hf / hf_ref));
  }
  EXPECT_GT(hf_euler, 2.0 * hf_ref) << "explicit Euler must show the numerical oscillation";
  EXPECT_NEAR(hf_rk4, hf_ref, 0.05 * hf_ref) << "RK4 at 2 kHz must not add oscillation";
  (void)hf_heun;
}

// A force on the tool tip enters the equations of motion as J^T F (virtual work), with J the
// Jacobian of the tip's world velocity over the 14 generalised velocities: M (a_F - a_0) = J^T F.
TEST(ArmTipForce, EntersTheEquationsAsTheJacobianTransposedTimesTheForce) {
  pl::Model m;
  initialize(m);
  m.X.joint_slew_rad = 0.7;
  m.X.joint_boom_rad = 0.3;
  m.X.joint_arm_rad = -0.9;
  m.X.joint_tool_rad = 0.4;
  m.X.roll_rad = 0.05;
  m.X.pitch_rad = -0.03;
  m.X.yaw_rad = 0.4;
  m.X.front_axle_roll_rad = 0.02;
  const gen::ModelInfo& info = pl::info();
  // indices into the state and output vectors
  auto state = [&](const std::string& name) -> size_t {
    for (int i = 0; i < info.num_states; ++i)
      if (name == info.states[i].name) return static_cast<size_t>(i);
    ADD_FAILURE() << "no state " << name;
    return 0;
  };
  auto output = [&](const std::string& name) -> size_t {
    for (int i = 0; i < info.num_outputs; ++i)
      if (name == info.outputs[i].name) return static_cast<size_t>(i);
    ADD_FAILURE() << "no output " << name;
    return 0;
  };
  constexpr size_t kDof = pl::kNumDof;
  // the generalised velocities in the mass matrix's order
  const std::array<const char*, pl::kNumDof> dof = {"wx_B_radps",
                                                    "wy_B_radps",
                                                    "wz_B_radps",
                                                    "vx_B_mps",
                                                    "vy_B_mps",
                                                    "vz_B_mps",
                                                    "front_axle_heave_rate_mps",
                                                    "front_axle_roll_rate_radps",
                                                    "rear_axle_heave_rate_mps",
                                                    "rear_axle_roll_rate_radps",
                                                    "joint_slew_rate_radps",
                                                    "joint_boom_rate_radps",
                                                    "joint_arm_rate_radps",
                                                    "joint_tool_rate_radps"};
  std::array<size_t, kDof> u_index{};
  for (size_t k = 0; k < kDof; ++k) u_index[k] = state(dof[k]);
  const std::array<size_t, 3> tip_v = {output("tool_tip_vx_W_mps"), output("tool_tip_vy_W_mps"),
                                       output("tool_tip_vz_W_mps")};
  const double* p = reinterpret_cast<const double*>(&m.P);
  std::vector<double> x(reinterpret_cast<const double*>(&m.X),
                        reinterpret_cast<const double*>(&m.X) + pl::kNumStates);
  for (size_t i : u_index) x[i] = 0.0;
  pl::Inputs u0 = m.U;
  pl::Inputs uF = m.U;
  const std::array<double, 3> F = {1.5e3, -2.0e3, -4.0e3};  // N, world frame
  uF.tool_force_x_W_N = F[0];
  uF.tool_force_y_W_N = F[1];
  uF.tool_force_z_W_N = F[2];
  // J column by column: the tip velocity for one unit generalised velocity
  std::array<std::array<double, pl::kNumDof>, 3> J{};
  std::vector<double> y(pl::kNumOutputs);
  for (size_t k = 0; k < kDof; ++k) {
    std::vector<double> xk = x;
    xk[u_index[k]] = 1.0;
    pl::outputs_raw(0.0, xk.data(), reinterpret_cast<const double*>(&u0), p, y.data());
    for (size_t r = 0; r < 3; ++r) J[r][k] = y[tip_v[r]];
  }
  std::vector<double> dx0(pl::kNumStates), dxF(pl::kNumStates);
  pl::derivatives_raw(0.0, x.data(), reinterpret_cast<const double*>(&u0), p, dx0.data());
  pl::derivatives_raw(0.0, x.data(), reinterpret_cast<const double*>(&uF), p, dxF.data());
  std::vector<double> M(pl::kNumDof * pl::kNumDof);
  pl::mass_matrix_raw(0.0, x.data(), reinterpret_cast<const double*>(&u0), p, M.data());
  double scale = 0.0;
  std::array<double, pl::kNumDof> JtF{};
  for (size_t k = 0; k < kDof; ++k) {
    for (size_t r = 0; r < 3; ++r) JtF[k] += J[r][k] * F[r];
    scale = std::max(scale, std::abs(JtF[k]));
  }
  ASSERT_GT(scale, 1e3);  // the force does work on the machine
  for (size_t k = 0; k < kDof; ++k) {
    double Mda = 0.0;
    for (size_t j = 0; j < kDof; ++j) Mda += M[k * kDof + j] * (dxF[u_index[j]] - dx0[u_index[j]]);
    EXPECT_NEAR(Mda, JtF[k], 1e-9 * scale) << dof[k];
  }
}

}  // namespace
}  // namespace vmsim::test
