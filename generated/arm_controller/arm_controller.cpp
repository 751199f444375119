// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/arm_controller/model.py, codegen_in/arm_controller/controller.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#include "arm_controller/arm_controller.h"

#include <algorithm>
#include <cmath>

namespace vmsim::gen::arm_controller {

namespace {

constexpr SignalInfo kStateInfo[] = {
    {"started", "1", "0 until the first sample has taken over the measured pose"},
    {"joint_slew_ref_rad", "rad", "slew position reference (integrated desired rate)"},
    {"joint_boom_ref_rad", "rad", "boom position reference (integrated desired rate)"},
    {"joint_arm_ref_rad", "rad", "arm position reference (integrated desired rate)"},
    {"joint_tool_ref_rad", "rad", "tool position reference (integrated desired rate)"},
    {"tool_pitch_ref_rad", "rad", "reference of the tool pitch (boom + arm + tool angles)"},
    {"rate_ramp_slew_radps", "rad/s", "slew desired rate after the acceleration ramp"},
    {"rate_ramp_boom_radps", "rad/s", "boom desired rate after the acceleration ramp"},
    {"rate_ramp_arm_radps", "rad/s", "arm desired rate after the acceleration ramp"},
    {"rate_ramp_tool_radps", "rad/s", "tool desired rate after the acceleration ramp"},
};

constexpr SignalInfo kInputInfo[] = {
    {"cmd_reach_mps", "m/s", "commanded tool-tip speed away from the slew axis (arm plane)"},
    {"cmd_height_mps", "m/s", "commanded tool-tip speed upwards"},
    {"cmd_slew_radps", "rad/s", "commanded slew rate, + to the left"},
    {"cmd_tool_pitch_radps", "rad/s", "commanded rate of the tool pitch, + up"},
    {"joint_slew_rad", "rad", "measured slew joint angle"},
    {"joint_boom_rad", "rad", "measured boom joint angle"},
    {"joint_arm_rad", "rad", "measured arm joint angle"},
    {"joint_tool_rad", "rad", "measured tool joint angle"},
    {"joint_slew_rate_radps", "rad/s", "measured slew joint rate"},
    {"joint_boom_rate_radps", "rad/s", "measured boom joint rate"},
    {"joint_arm_rate_radps", "rad/s", "measured arm joint rate"},
    {"joint_tool_rate_radps", "rad/s", "measured tool joint rate"},
    {"p_A_slew_Pa", "Pa", "measured slew chamber A pressure"},
    {"p_A_boom_Pa", "Pa", "measured boom chamber A pressure"},
    {"p_A_arm_Pa", "Pa", "measured arm chamber A pressure"},
    {"p_A_tool_Pa", "Pa", "measured tool chamber A pressure"},
    {"p_B_slew_Pa", "Pa", "measured slew chamber B pressure"},
    {"p_B_boom_Pa", "Pa", "measured boom chamber B pressure"},
    {"p_B_arm_Pa", "Pa", "measured arm chamber B pressure"},
    {"p_B_tool_Pa", "Pa", "measured tool chamber B pressure"},
    {"p_supply_Pa", "Pa", "measured supply pressure"},
};

constexpr SignalInfo kOutputInfo[] = {
    {"valve_cmd_slew", "1", "slew valve command"},
    {"valve_cmd_boom", "1", "boom valve command"},
    {"valve_cmd_arm", "1", "arm valve command"},
    {"valve_cmd_tool", "1", "tool valve command"},
    {"rate_ref_slew_radps", "rad/s", "slew desired joint rate (after scaling and the ramp)"},
    {"rate_ref_boom_radps", "rad/s", "boom desired joint rate (after scaling and the ramp)"},
    {"rate_ref_arm_radps", "rad/s", "arm desired joint rate (after scaling and the ramp)"},
    {"rate_ref_tool_radps", "rad/s", "tool desired joint rate (after scaling and the ramp)"},
    {"ik_rate_slew_radps", "rad/s", "slew joint rate from the IK after scaling, before the ramp"},
    {"ik_rate_boom_radps", "rad/s", "boom joint rate from the IK after scaling, before the ramp"},
    {"ik_rate_arm_radps", "rad/s", "arm joint rate from the IK after scaling, before the ramp"},
    {"ik_rate_tool_radps", "rad/s", "tool joint rate from the IK after scaling, before the ramp"},
    {"joint_slew_ref_rad", "rad", "slew position reference"},
    {"joint_boom_ref_rad", "rad", "boom position reference"},
    {"joint_arm_ref_rad", "rad", "arm position reference"},
    {"joint_tool_ref_rad", "rad", "tool position reference"},
    {"ik_scale", "1", "common scale factor of the joint rates"},
    {"ik_sigma_min", "m", "smallest singular value of the reach/height Jacobian"},
    {"tool_pitch_ref_rad", "rad", "tool pitch reference"},
};

constexpr ParamInfo kParamInfo[] = {
    {"ik_damping_max", "m", "damping lambda of the damped least squares at the singularity (grows as sigma_min falls)", "[A] Buss' adaptive damping (physics.md 3.5)", 0.15,
     0.0, kInfinity, true, true},  // (0, inf)
    {"ik_singular_threshold", "m", "smallest singular value of the 2x3 reach/height Jacobian below which damping sets in", "[A]", 0.3,
     0.0, kInfinity, true, true},  // (0, inf)
    {"ik_tool_pitch_gain_ps", "1/s", "null-space gain holding the tool pitch at its reference", "[A]", 1.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"ik_limit_margin_rad", "rad", "distance from a joint limit where the null-space avoidance starts", "[A]", 0.15,
     0.0, kInfinity, false, true},  // [0, inf)
    {"ik_limit_gain_ps", "1/s", "null-space gain pushing joints away from their limits", "[A]", 2.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"rate_limit_slew_radps", "rad/s", "joint rate limit, slew", "[A] physics.md 3.4", 0.3,
     0.0, kInfinity, true, true},  // (0, inf)
    {"rate_limit_boom_radps", "rad/s", "joint rate limit, boom", "[A] physics.md 3.4", 0.3,
     0.0, kInfinity, true, true},  // (0, inf)
    {"rate_limit_arm_radps", "rad/s", "joint rate limit, arm", "[A] physics.md 3.4", 0.4,
     0.0, kInfinity, true, true},  // (0, inf)
    {"rate_limit_tool_radps", "rad/s", "joint rate limit, tool", "[A] physics.md 3.4", 0.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"flow_margin", "1", "share of the pump's flow the controller plans to use", "[A]", 0.9,
     0.0, 1.0, true, false},  // (0, 1]
    {"position_gain_slew", "1/rad", "valve command per radian of slew position error", "[A]", 1.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"position_gain_boom", "1/rad", "valve command per radian of boom position error", "[A]", 2.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"position_gain_arm", "1/rad", "valve command per radian of arm position error", "[A]", 2.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"position_gain_tool", "1/rad", "valve command per radian of tool position error", "[A]", 2.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"tracking_error_max_rad", "rad", "the integrated position reference stays within this of the measured angle (anti-windup)", "[A] small: a lagging heavy joint must not build up an error that makes it overshoot", 0.01,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_min_pressure_drop_Pa", "Pa", "floor of the valve pressure drop in the flow feed-forward", "[A] physics.md 3.5 (p_min)", 1000000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"accel_limit_slew_radps2", "rad/s^2", "ramp of the desired slew rate (acceleration limit); the slew's oil-spring mode (about 1 Hz) must not be excited", "[A] industrial crane controllers ramp joystick commands", 0.08,
     0.0, kInfinity, true, true},  // (0, inf)
    {"accel_limit_boom_radps2", "rad/s^2", "ramp of the desired boom rate", "[A]", 0.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"accel_limit_arm_radps2", "rad/s^2", "ramp of the desired arm rate", "[A]", 0.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"accel_limit_tool_radps2", "rad/s^2", "ramp of the desired tool rate", "[A]", 1.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"rate_gain_slew", "s/rad", "valve command per rad/s of slew rate error (damps the slew on its oil springs, about 1 Hz)", "[A] tuned: 2 % overshoot for a 0.1 rad/s slew command", 5.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"rate_gain_boom", "s/rad", "valve command per rad/s of boom rate error", "[A] off: the valve's 30 ms lag turns rate feedback at the boom's 10 Hz oil-spring mode into a phase problem", 0.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"rate_gain_arm", "s/rad", "valve command per rad/s of arm rate error", "[A] off, as for the boom", 0.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"rate_gain_tool", "s/rad", "valve command per rad/s of tool rate error", "[A] off, as for the boom (the tool's oil-spring mode is near 20 Hz)", 0.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"boom_length_m", "m", "boom, pivot to elbow", "[A] physics.md 3.3", 3.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_length_m", "m", "arm (stick), elbow to tool joint", "[A] physics.md 3.3", 3.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_length_m", "m", "tool link, tool joint to tool tip (the end effector)", "[A] physics.md 3.3", 1.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_min_rad", "rad", "boom lowest elevation (cylinder retracted)", "[A]", -0.6,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"boom_max_rad", "rad", "boom highest elevation (cylinder extended)", "[A]", 1.2,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"arm_min_rad", "rad", "arm folded down relative to the boom (cylinder retracted)", "[A]", -2.2,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"arm_max_rad", "rad", "arm over-stretched relative to the boom (cylinder extended)", "[A]", 0.25,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"tool_min_rad", "rad", "tool down relative to the arm (cylinder retracted)", "[A]", -1.2,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"tool_max_rad", "rad", "tool up relative to the arm (cylinder extended)", "[A]", 1.2,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"boom_cyl_a_m", "m", "boom cylinder, joint axis to the base pin", "[A] lever arm 0.26-0.45 m over the range (physics.md 2.9, 3.3: r about 0.35 m)", 0.45,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_cyl_c_m", "m", "boom cylinder, joint axis to the rod pin", "[A]", 1.6,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_cyl_gamma0_rad", "rad", "boom cylinder, linkage angle at joint angle 0", "[A]", 1.15,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"arm_cyl_a_m", "m", "arm cylinder, joint axis to the base pin", "[A] lever arm 0.18 m stretched, 0.33 m folded", 0.4,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_cyl_c_m", "m", "arm cylinder, joint axis to the rod pin", "[A]", 1.3,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_cyl_gamma0_rad", "rad", "arm cylinder, linkage angle at joint angle 0", "[A]", 2.55,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"tool_cyl_a_m", "m", "tool cylinder, joint axis to the base pin", "[A] lever arm 0.05-0.19 m", 0.2,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_cyl_c_m", "m", "tool cylinder, joint axis to the rod pin", "[A]", 0.7,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_cyl_gamma0_rad", "rad", "tool cylinder, linkage angle at joint angle 0", "[A]", 1.6,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"boom_bore_m", "m", "boom cylinder bore", "[D] physics.md 3.3 sizing: 110-125 mm for 61 kN m at 200 bar", 0.125,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_rod_m", "m", "boom cylinder rod diameter", "[A]", 0.07,
     0.0, kInfinity, false, true},  // [0, inf)
    {"arm_bore_m", "m", "arm cylinder bore", "[A] holds the stretched arm (23 kN m at r = 0.18 m) below 120 bar", 0.125,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_rod_m", "m", "arm cylinder rod diameter", "[A]", 0.07,
     0.0, kInfinity, false, true},  // [0, inf)
    {"tool_bore_m", "m", "tool cylinder bore", "[A]", 0.08,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_rod_m", "m", "tool cylinder rod diameter", "[A]", 0.045,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_motor_displacement_m3prad", "m^3/rad", "slew motor displacement (50 cm^3/rev)", "[A] physics.md 2.6", 7.96e-06,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_gear_ratio", "1", "slew gear ratio, motor to slew ring", "[A] physics.md 2.6", 100.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"pump_displacement_m3prad", "m^3/rad", "pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm", "[A] physics.md 2.6 (60-120 L/min per function)", 1.59e-05,
     0.0, kInfinity, true, true},  // (0, inf)
    {"pump_volumetric_efficiency", "1", "volumetric efficiency of the pump", "[A]", 0.95,
     0.0, 1.0, true, false},  // (0, 1]
    {"motor_nominal_speed_radps", "rad/s", "nominal speed of the electric motor driving the pump (1500 rpm)", "[A]", 157.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_flow_boom_m3ps", "m^3/s", "nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min)", "[A] physics.md 2.3: 60-200 L/min per function", 0.001667,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_flow_arm_m3ps", "m^3/s", "nominal flow of the arm valve (100 L/min at 35 bar)", "[A]", 0.001667,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_flow_tool_m3ps", "m^3/s", "nominal flow of the tool valve (40 L/min at 35 bar)", "[A]", 0.000667,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_flow_slew_m3ps", "m^3/s", "nominal flow of the slew valve (40 L/min at 35 bar)", "[A]", 0.000667,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_nominal_pressure_Pa", "Pa", "pressure drop per edge at which the nominal flows are given (35 bar)", "[S] Chrono and PATU data sheets (physics.md 2.3)", 3500000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_overlap", "1", "spool overlap (dead band) as a fraction of the stroke; the edges open beyond it", "[A] closed-centre proportional valves have a few per cent overlap", 0.05,
     0.0, 1.0, false, true},  // [0, 1)
};

constexpr double kDefaultInputs[] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2000000.0, 2000000.0, 2000000.0, 2000000.0, 2000000.0, 2000000.0, 2000000.0, 2000000.0, 20000000.0};

}  // namespace

void update_derived_raw(double* p) noexcept {
  (void)p;
  const double ik_singular_threshold = p[1];
  const double ik_damping_max = p[0];
  const double arm_max_rad = p[30];
  const double ik_limit_margin_rad = p[3];
  const double cse0 = -ik_limit_margin_rad;
  const double arm_min_rad = p[29];
  const double boom_max_rad = p[28];
  const double boom_min_rad = p[27];
  const double tool_max_rad = p[32];
  const double tool_min_rad = p[31];
  const double boom_cyl_gamma0_rad = p[35];
  const double boom_cyl_a_m = p[33];
  const double boom_cyl_c_m = p[34];
  const double arm_cyl_gamma0_rad = p[38];
  const double arm_cyl_a_m = p[36];
  const double arm_cyl_c_m = p[37];
  const double tool_cyl_gamma0_rad = p[41];
  const double tool_cyl_a_m = p[39];
  const double tool_cyl_c_m = p[40];
  const double arm_bore_m = p[44];
  const double cse1 = (arm_bore_m*arm_bore_m);
  const double cse2 = M_PI_4;
  const double arm_rod_m = p[45];
  const double boom_bore_m = p[42];
  const double cse3 = (boom_bore_m*boom_bore_m);
  const double boom_rod_m = p[43];
  const double slew_gear_ratio = p[49];
  const double slew_motor_displacement_m3prad = p[48];
  const double cse4 = slew_gear_ratio*slew_motor_displacement_m3prad;
  const double tool_bore_m = p[46];
  const double cse5 = (tool_bore_m*tool_bore_m);
  const double tool_rod_m = p[47];
  const double flow_margin = p[9];
  const double motor_nominal_speed_radps = p[52];
  const double pump_displacement_m3prad = p[50];
  const double pump_volumetric_efficiency = p[51];
  const double valve_overlap = p[58];
  const double valve_flow_slew_m3ps = p[56];
  const double valve_nominal_pressure_Pa = p[57];
  const double cse6 = std::sqrt(valve_nominal_pressure_Pa);
  const double valve_flow_boom_m3ps = p[53];
  const double valve_flow_arm_m3ps = p[54];
  const double valve_flow_tool_m3ps = p[55];
  p[59] = (1.0/(ik_singular_threshold*ik_singular_threshold));  // derived0
  p[60] = (ik_damping_max*ik_damping_max);  // derived1
  p[61] = -arm_max_rad - cse0;  // derived2
  p[62] = arm_min_rad + ik_limit_margin_rad;  // derived3
  p[63] = -boom_max_rad - cse0;  // derived4
  p[64] = boom_min_rad + ik_limit_margin_rad;  // derived5
  p[65] = ik_limit_margin_rad - tool_max_rad;  // derived6
  p[66] = ik_limit_margin_rad + tool_min_rad;  // derived7
  p[67] = std::cos(boom_cyl_gamma0_rad);  // derived8
  p[68] = std::sin(boom_cyl_gamma0_rad);  // derived9
  p[69] = boom_cyl_a_m*boom_cyl_c_m;  // derived10
  p[70] = (boom_cyl_a_m*boom_cyl_a_m) + (boom_cyl_c_m*boom_cyl_c_m);  // derived11
  p[71] = std::cos(arm_cyl_gamma0_rad);  // derived12
  p[72] = std::sin(arm_cyl_gamma0_rad);  // derived13
  p[73] = arm_cyl_a_m*arm_cyl_c_m;  // derived14
  p[74] = (arm_cyl_a_m*arm_cyl_a_m) + (arm_cyl_c_m*arm_cyl_c_m);  // derived15
  p[75] = std::cos(tool_cyl_gamma0_rad);  // derived16
  p[76] = std::sin(tool_cyl_gamma0_rad);  // derived17
  p[77] = tool_cyl_a_m*tool_cyl_c_m;  // derived18
  p[78] = (tool_cyl_a_m*tool_cyl_a_m) + (tool_cyl_c_m*tool_cyl_c_m);  // derived19
  p[79] = cse1*cse2;  // derived20
  p[80] = cse2*(-(arm_rod_m*arm_rod_m) + cse1);  // derived21
  p[81] = cse2*cse3;  // derived22
  p[82] = cse2*(-(boom_rod_m*boom_rod_m) + cse3);  // derived23
  p[83] = cse4;  // derived24
  p[84] = cse2*cse5;  // derived25
  p[85] = cse2*(cse5 - (tool_rod_m*tool_rod_m));  // derived26
  p[86] = flow_margin*motor_nominal_speed_radps*pump_displacement_m3prad*pump_volumetric_efficiency;  // derived27
  p[87] = cse4*valve_overlap;  // derived28
  p[88] = cse4*cse6/valve_flow_slew_m3ps;  // derived29
  p[89] = cse6/valve_flow_boom_m3ps;  // derived30
  p[90] = cse6/valve_flow_arm_m3ps;  // derived31
  p[91] = cse6/valve_flow_tool_m3ps;  // derived32
}

void initial_states_raw(const double* p, double* x) noexcept {
  (void)p;
  (void)x;
  x[0] = 0.0;  // started
  x[1] = 0.0;  // joint_slew_ref_rad
  x[2] = 0.0;  // joint_boom_ref_rad
  x[3] = 0.0;  // joint_arm_ref_rad
  x[4] = 0.0;  // joint_tool_ref_rad
  x[5] = 0.0;  // tool_pitch_ref_rad
  x[6] = 0.0;  // rate_ramp_slew_radps
  x[7] = 0.0;  // rate_ramp_boom_radps
  x[8] = 0.0;  // rate_ramp_arm_radps
  x[9] = 0.0;  // rate_ramp_tool_radps
}

void update_raw(double t, const double* x, const double* u, const double* p, double* xn) noexcept {
  (void)t;
  (void)x;
  (void)u;
  (void)xn;
  const double joint_slew_rad = u[4];
  const double joint_slew_ref_rad = x[1];
  const double rate_ramp_slew_radps = x[6];
  const double rate_ref_slew_radps = rate_ramp_slew_radps;  // [rad/s] slew desired rate
  const double tracking_error_max_rad = p[14];
  const double started = x[0];
  const double cse40 = started == 0.0;
  const double cse41 = -tracking_error_max_rad;
  const double joint_boom_rad = u[5];
  const double joint_boom_ref_rad = x[2];
  const double rate_ramp_boom_radps = x[7];
  const double rate_ref_boom_radps = rate_ramp_boom_radps;  // [rad/s] boom desired rate
  const double joint_arm_rad = u[6];
  const double joint_arm_ref_rad = x[3];
  const double rate_ramp_arm_radps = x[8];
  const double rate_ref_arm_radps = rate_ramp_arm_radps;  // [rad/s] arm desired rate
  const double joint_tool_rad = u[7];
  const double joint_tool_ref_rad = x[4];
  const double rate_ramp_tool_radps = x[9];
  const double rate_ref_tool_radps = rate_ramp_tool_radps;  // [rad/s] tool desired rate
  const double cmd_tool_pitch_radps = u[3];
  const double tool_pitch_ref_rad = x[5];
  const double cse2 = joint_arm_rad + joint_boom_rad;
  const double cse3 = cse2 + joint_tool_rad;
  const double cmd_slew_radps = u[2];
  const double derived12 = p[71];
  const double derived13 = p[72];
  const double derived14 = p[73];
  const double derived15 = p[74];
  const double cse32 = std::sin(joint_arm_rad);
  const double cse33 = std::cos(joint_arm_rad);
  const double arm_lever_m = derived14*(cse32*derived12 + cse33*derived13)/std::sqrt(-2.0*derived14*(-cse32*derived13 + cse33*derived12) + derived15);  // [m] cylinder lever arm
  const double derived10 = p[69];
  const double derived11 = p[70];
  const double derived8 = p[67];
  const double derived9 = p[68];
  const double cse0 = std::sin(joint_boom_rad);
  const double cse1 = std::cos(joint_boom_rad);
  const double boom_lever_m = derived10*(cse0*derived8 + cse1*derived9)/std::sqrt(-2.0*derived10*(-cse0*derived9 + cse1*derived8) + derived11);  // [m] cylinder lever arm
  const double derived20 = p[79];
  const double derived21 = p[80];
  const double derived22 = p[81];
  const double derived23 = p[82];
  const double derived24 = p[83];
  const double derived25 = p[84];
  const double derived26 = p[85];
  const double derived27 = p[86];
  const double cmd_height_mps = u[1];
  const double cmd_reach_mps = u[0];
  const double boom_length_m = p[24];
  const double s_th2 = cse0;
  const double arm_length_m = p[25];
  const double s_th3 = std::sin(cse2);
  const double s_th4 = std::sin(cse3);
  const double tool_length_m = p[26];
  const double cse4 = s_th4*tool_length_m;
  const double cse5 = arm_length_m*s_th3 + cse4;
  const double jac_00 = -boom_length_m*s_th2 - cse5;
  const double jac_01 = -cse5;
  const double jac_02 = -cse4;
  const double c_th2 = cse1;
  const double c_th3 = std::cos(cse2);
  const double c_th4 = std::cos(cse3);
  const double cse6 = c_th4*tool_length_m;
  const double cse7 = arm_length_m*c_th3 + cse6;
  const double jac_10 = boom_length_m*c_th2 + cse7;
  const double jac_11 = cse7;
  const double jac_12 = cse6;
  const double derived0 = p[59];
  const double derived1 = p[60];
  const double cse8 = (jac_00*jac_00);
  const double cse9 = (jac_01*jac_01);
  const double cse10 = (jac_02*jac_02);
  const double cse11 = (jac_10*jac_10);
  const double cse12 = (jac_11*jac_11);
  const double cse13 = (jac_12*jac_12);
  const double cse14 = jac_00*jac_10 + jac_01*jac_11 + jac_02*jac_12;
  const double cse15 = (cse14*cse14);
  const double cse16 = cse10 + cse8 + cse9;
  const double cse17 = cse11 + cse12 + cse13;
  const double ik_sigma_min_sq = (0.5)*cse10 + (0.5)*cse11 + (0.5)*cse12 + (0.5)*cse13 + (0.5)*cse8 + (0.5)*cse9 - 0.5*std::sqrt(std::max(0.0, 4.0*cse15 - 4.0*cse16*cse17 + ((cse16 + cse17)*(cse16 + cse17))));  // [m^2] smallest squared singular value of the reach/height Jacobian
  const double ik_damping_sq = derived1*std::max(0.0, -derived0*ik_sigma_min_sq + 1.0);  // [m^2] damped least squares lambda^2
  const double cse19 = cse17 + ik_damping_sq;
  const double cse22 = -cse14;
  const double cse18 = cse16 + ik_damping_sq;
  const double ik_det = -cse15 + cse18*cse19;
  const double cse20 = (1.0/ik_det);
  const double cse24 = cse20*jac_01;
  const double cse25 = cse20*jac_11;
  const double jpinv_10 = cse19*cse24 + cse22*cse25;
  const double jpinv_11 = cse18*cse25 + cse22*cse24;
  const double derived2 = p[61];
  const double derived3 = p[62];
  const double ik_limit_gain_ps = p[4];
  const double ik_tool_pitch_gain_ps = p[2];
  const double cse28 = ((1.0/3.0))*ik_tool_pitch_gain_ps*(-cse3 + tool_pitch_ref_rad);
  const double cse29 = cse28 + ik_limit_gain_ps*(-std::max(0.0, derived2 + joint_arm_rad) + std::max(0.0, derived3 - joint_arm_rad));
  const double derived6 = p[65];
  const double derived7 = p[66];
  const double cse30 = cse28 + ik_limit_gain_ps*(-std::max(0.0, derived6 + joint_tool_rad) + std::max(0.0, derived7 - joint_tool_rad));
  const double derived4 = p[63];
  const double derived5 = p[64];
  const double cse31 = cse28 + ik_limit_gain_ps*(-std::max(0.0, derived4 + joint_boom_rad) + std::max(0.0, derived5 - joint_boom_rad));
  const double ik_rate_arm_radps = cmd_height_mps*jpinv_11 + cmd_reach_mps*jpinv_10 + cse29*(-jac_01*jpinv_10 - jac_11*jpinv_11 + 1.0) + cse30*(-jac_02*jpinv_10 - jac_12*jpinv_11) + cse31*(-jac_00*jpinv_10 - jac_10*jpinv_11);  // [rad/s] arm rate from the IK, before scaling
  const double cse21 = cse20*jac_00;
  const double cse23 = cse20*jac_10;
  const double jpinv_00 = cse19*cse21 + cse22*cse23;
  const double jpinv_01 = cse18*cse23 + cse21*cse22;
  const double ik_rate_boom_radps = cmd_height_mps*jpinv_01 + cmd_reach_mps*jpinv_00 + cse29*(-jac_01*jpinv_00 - jac_11*jpinv_01) + cse30*(-jac_02*jpinv_00 - jac_12*jpinv_01) + cse31*(-jac_00*jpinv_00 - jac_10*jpinv_01 + 1.0);  // [rad/s] boom rate from the IK, before scaling
  const double cse26 = cse20*jac_02;
  const double cse27 = cse20*jac_12;
  const double jpinv_20 = cse19*cse26 + cse22*cse27;
  const double jpinv_21 = cse18*cse27 + cse22*cse26;
  const double ik_rate_tool_radps = cmd_height_mps*jpinv_21 + cmd_reach_mps*jpinv_20 + cse29*(-jac_01*jpinv_20 - jac_11*jpinv_21) + cse30*(-jac_02*jpinv_20 - jac_12*jpinv_21 + 1.0) + cse31*(-jac_00*jpinv_20 - jac_10*jpinv_21);  // [rad/s] tool rate from the IK, before scaling
  const double rate_limit_arm_radps = p[7];
  const double rate_limit_boom_radps = p[6];
  const double rate_limit_slew_radps = p[5];
  const double rate_limit_tool_radps = p[8];
  const double derived16 = p[75];
  const double derived17 = p[76];
  const double derived18 = p[77];
  const double derived19 = p[78];
  const double cse34 = std::sin(joint_tool_rad);
  const double cse35 = std::cos(joint_tool_rad);
  const double tool_lever_m = derived18*(cse34*derived16 + cse35*derived17)/std::sqrt(-2.0*derived18*(-cse34*derived17 + cse35*derived16) + derived19);  // [m] cylinder lever arm
  const double cse36 = std::fabs(ik_rate_arm_radps);
  const double cse37 = std::fabs(ik_rate_boom_radps);
  const double cse38 = std::fabs(cmd_slew_radps);
  const double cse39 = std::fabs(ik_rate_tool_radps);
  const double ik_scale = std::min(1.0, std::min(rate_limit_arm_radps/std::max((1.0/1000000000.0), cse36), std::min(rate_limit_boom_radps/std::max((1.0/1000000000.0), cse37), std::min(rate_limit_slew_radps/std::max((1.0/1000000000.0), cse38), std::min(rate_limit_tool_radps/std::max((1.0/1000000000.0), cse39), derived27/std::max((1.0/1000000000000.0), arm_lever_m*cse36*((ik_rate_arm_radps >= 0.0) ? (
   derived20
)
: (
   derived21
)) + boom_lever_m*cse37*((ik_rate_boom_radps >= 0.0) ? (
   derived22
)
: (
   derived23
)) + cse38*derived24 + cse39*tool_lever_m*((ik_rate_tool_radps >= 0.0) ? (
   derived25
)
: (
   derived26
))))))));  // [1] common scale factor of the joint rates (<= 1)
  const double accel_limit_slew_radps2 = p[16];
  const double cse42 = ((1.0/1000.0))*accel_limit_slew_radps2;
  const double accel_limit_boom_radps2 = p[17];
  const double cse43 = ((1.0/1000.0))*accel_limit_boom_radps2;
  const double accel_limit_arm_radps2 = p[18];
  const double cse44 = ((1.0/1000.0))*accel_limit_arm_radps2;
  const double accel_limit_tool_radps2 = p[19];
  const double cse45 = ((1.0/1000.0))*accel_limit_tool_radps2;
  xn[0] = 1.0;  // next started
  xn[1] = ((cse40 != 0.0) ? (
   joint_slew_rad
)
: (
   std::max(cse41 + joint_slew_rad, std::min(joint_slew_rad + tracking_error_max_rad, joint_slew_ref_rad + ((1.0/1000.0))*rate_ref_slew_radps))
));  // next joint_slew_ref_rad
  xn[2] = ((cse40 != 0.0) ? (
   joint_boom_rad
)
: (
   std::max(cse41 + joint_boom_rad, std::min(joint_boom_rad + tracking_error_max_rad, joint_boom_ref_rad + ((1.0/1000.0))*rate_ref_boom_radps))
));  // next joint_boom_ref_rad
  xn[3] = ((cse40 != 0.0) ? (
   joint_arm_rad
)
: (
   std::max(cse41 + joint_arm_rad, std::min(joint_arm_rad + tracking_error_max_rad, joint_arm_ref_rad + ((1.0/1000.0))*rate_ref_arm_radps))
));  // next joint_arm_ref_rad
  xn[4] = ((cse40 != 0.0) ? (
   joint_tool_rad
)
: (
   std::max(cse41 + joint_tool_rad, std::min(joint_tool_rad + tracking_error_max_rad, joint_tool_ref_rad + ((1.0/1000.0))*rate_ref_tool_radps))
));  // next joint_tool_ref_rad
  xn[5] = ((cse40 != 0.0) ? (
   cse3
)
: (
   ((1.0/1000.0))*cmd_tool_pitch_radps + tool_pitch_ref_rad
));  // next tool_pitch_ref_rad
  xn[6] = ((cse40 != 0.0) ? (
   0.0
)
: (
   rate_ramp_slew_radps + std::max(-cse42, std::min(cse42, cmd_slew_radps*ik_scale - rate_ramp_slew_radps))
));  // next rate_ramp_slew_radps
  xn[7] = ((cse40 != 0.0) ? (
   0.0
)
: (
   rate_ramp_boom_radps + std::max(-cse43, std::min(cse43, ik_rate_boom_radps*ik_scale - rate_ramp_boom_radps))
));  // next rate_ramp_boom_radps
  xn[8] = ((cse40 != 0.0) ? (
   0.0
)
: (
   rate_ramp_arm_radps + std::max(-cse44, std::min(cse44, ik_rate_arm_radps*ik_scale - rate_ramp_arm_radps))
));  // next rate_ramp_arm_radps
  xn[9] = ((cse40 != 0.0) ? (
   0.0
)
: (
   rate_ramp_tool_radps + std::max(-cse45, std::min(cse45, ik_rate_tool_radps*ik_scale - rate_ramp_tool_radps))
));  // next rate_ramp_tool_radps
}

void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  (void)t;
  (void)x;
  (void)u;
  (void)p;
  const double derived24 = p[83];
  const double derived28 = p[87];
  const double derived29 = p[88];
  const double joint_slew_rad = u[4];
  const double joint_slew_rate_radps = u[8];
  const double p_A_slew_Pa = u[12];
  const double p_B_slew_Pa = u[16];
  const double p_supply_Pa = u[20];
  const double position_gain_slew = p[10];
  const double rate_gain_slew = p[20];
  const double rate_ramp_slew_radps = x[6];
  const double rate_ref_slew_radps = rate_ramp_slew_radps;  // [rad/s] slew desired rate
  const double valve_flow_slew_m3ps = p[56];
  const double valve_min_pressure_drop_Pa = p[15];
  const double joint_slew_ref_rad = x[1];
  const double started = x[0];
  const double cse40 = started == 0.0;
  const double cse41 = ((cse40 != 0.0) ? (
   joint_slew_rad
)
: (
   joint_slew_ref_rad
));
  const double derived30 = p[89];
  const double joint_boom_rad = u[5];
  const double joint_boom_rate_radps = u[9];
  const double p_A_boom_Pa = u[13];
  const double p_B_boom_Pa = u[17];
  const double position_gain_boom = p[11];
  const double rate_gain_boom = p[21];
  const double rate_ramp_boom_radps = x[7];
  const double rate_ref_boom_radps = rate_ramp_boom_radps;  // [rad/s] boom desired rate
  const double valve_flow_boom_m3ps = p[53];
  const double valve_overlap = p[58];
  const double joint_boom_ref_rad = x[2];
  const double cse42 = ((cse40 != 0.0) ? (
   joint_boom_rad
)
: (
   joint_boom_ref_rad
));
  const double cse43 = rate_ref_boom_radps >= 0.0;
  const double derived10 = p[69];
  const double derived11 = p[70];
  const double derived8 = p[67];
  const double derived9 = p[68];
  const double cse0 = std::sin(joint_boom_rad);
  const double cse1 = std::cos(joint_boom_rad);
  const double boom_lever_m = derived10*(cse0*derived8 + cse1*derived9)/std::sqrt(-2.0*derived10*(-cse0*derived9 + cse1*derived8) + derived11);  // [m] cylinder lever arm
  const double derived22 = p[81];
  const double derived23 = p[82];
  const double cse44 = boom_lever_m*rate_ref_boom_radps*((cse43 != 0.0) ? (
   derived22
)
: (
   derived23
));
  const double derived31 = p[90];
  const double joint_arm_rad = u[6];
  const double joint_arm_rate_radps = u[10];
  const double p_A_arm_Pa = u[14];
  const double p_B_arm_Pa = u[18];
  const double position_gain_arm = p[12];
  const double rate_gain_arm = p[22];
  const double rate_ramp_arm_radps = x[8];
  const double rate_ref_arm_radps = rate_ramp_arm_radps;  // [rad/s] arm desired rate
  const double valve_flow_arm_m3ps = p[54];
  const double joint_arm_ref_rad = x[3];
  const double cse45 = ((cse40 != 0.0) ? (
   joint_arm_rad
)
: (
   joint_arm_ref_rad
));
  const double cse46 = rate_ref_arm_radps >= 0.0;
  const double derived12 = p[71];
  const double derived13 = p[72];
  const double derived14 = p[73];
  const double derived15 = p[74];
  const double cse32 = std::sin(joint_arm_rad);
  const double cse33 = std::cos(joint_arm_rad);
  const double arm_lever_m = derived14*(cse32*derived12 + cse33*derived13)/std::sqrt(-2.0*derived14*(-cse32*derived13 + cse33*derived12) + derived15);  // [m] cylinder lever arm
  const double derived20 = p[79];
  const double derived21 = p[80];
  const double cse47 = arm_lever_m*rate_ref_arm_radps*((cse46 != 0.0) ? (
   derived20
)
: (
   derived21
));
  const double derived32 = p[91];
  const double joint_tool_rad = u[7];
  const double joint_tool_rate_radps = u[11];
  const double p_A_tool_Pa = u[15];
  const double p_B_tool_Pa = u[19];
  const double position_gain_tool = p[13];
  const double rate_gain_tool = p[23];
  const double rate_ramp_tool_radps = x[9];
  const double rate_ref_tool_radps = rate_ramp_tool_radps;  // [rad/s] tool desired rate
  const double valve_flow_tool_m3ps = p[55];
  const double joint_tool_ref_rad = x[4];
  const double cse48 = ((cse40 != 0.0) ? (
   joint_tool_rad
)
: (
   joint_tool_ref_rad
));
  const double cse49 = rate_ref_tool_radps >= 0.0;
  const double derived25 = p[84];
  const double derived26 = p[85];
  const double derived16 = p[75];
  const double derived17 = p[76];
  const double derived18 = p[77];
  const double derived19 = p[78];
  const double cse34 = std::sin(joint_tool_rad);
  const double cse35 = std::cos(joint_tool_rad);
  const double tool_lever_m = derived18*(cse34*derived16 + cse35*derived17)/std::sqrt(-2.0*derived18*(-cse34*derived17 + cse35*derived16) + derived19);  // [m] cylinder lever arm
  const double cse50 = rate_ref_tool_radps*tool_lever_m*((cse49 != 0.0) ? (
   derived25
)
: (
   derived26
));
  const double cmd_slew_radps = u[2];
  const double derived27 = p[86];
  const double cmd_height_mps = u[1];
  const double cmd_reach_mps = u[0];
  const double boom_length_m = p[24];
  const double s_th2 = cse0;
  const double arm_length_m = p[25];
  const double cse2 = joint_arm_rad + joint_boom_rad;
  const double s_th3 = std::sin(cse2);
  const double cse3 = cse2 + joint_tool_rad;
  const double s_th4 = std::sin(cse3);
  const double tool_length_m = p[26];
  const double cse4 = s_th4*tool_length_m;
  const double cse5 = arm_length_m*s_th3 + cse4;
  const double jac_00 = -boom_length_m*s_th2 - cse5;
  const double jac_01 = -cse5;
  const double jac_02 = -cse4;
  const double c_th2 = cse1;
  const double c_th3 = std::cos(cse2);
  const double c_th4 = std::cos(cse3);
  const double cse6 = c_th4*tool_length_m;
  const double cse7 = arm_length_m*c_th3 + cse6;
  const double jac_10 = boom_length_m*c_th2 + cse7;
  const double jac_11 = cse7;
  const double jac_12 = cse6;
  const double derived0 = p[59];
  const double derived1 = p[60];
  const double cse8 = (jac_00*jac_00);
  const double cse9 = (jac_01*jac_01);
  const double cse10 = (jac_02*jac_02);
  const double cse11 = (jac_10*jac_10);
  const double cse12 = (jac_11*jac_11);
  const double cse13 = (jac_12*jac_12);
  const double cse14 = jac_00*jac_10 + jac_01*jac_11 + jac_02*jac_12;
  const double cse15 = (cse14*cse14);
  const double cse16 = cse10 + cse8 + cse9;
  const double cse17 = cse11 + cse12 + cse13;
  const double ik_sigma_min_sq = (0.5)*cse10 + (0.5)*cse11 + (0.5)*cse12 + (0.5)*cse13 + (0.5)*cse8 + (0.5)*cse9 - 0.5*std::sqrt(std::max(0.0, 4.0*cse15 - 4.0*cse16*cse17 + ((cse16 + cse17)*(cse16 + cse17))));  // [m^2] smallest squared singular value of the reach/height Jacobian
  const double ik_damping_sq = derived1*std::max(0.0, -derived0*ik_sigma_min_sq + 1.0);  // [m^2] damped least squares lambda^2
  const double cse19 = cse17 + ik_damping_sq;
  const double cse22 = -cse14;
  const double cse18 = cse16 + ik_damping_sq;
  const double ik_det = -cse15 + cse18*cse19;
  const double cse20 = (1.0/ik_det);
  const double cse24 = cse20*jac_01;
  const double cse25 = cse20*jac_11;
  const double jpinv_10 = cse19*cse24 + cse22*cse25;
  const double jpinv_11 = cse18*cse25 + cse22*cse24;
  const double derived2 = p[61];
  const double derived3 = p[62];
  const double ik_limit_gain_ps = p[4];
  const double ik_tool_pitch_gain_ps = p[2];
  const double tool_pitch_ref_rad = x[5];
  const double cse28 = ((1.0/3.0))*ik_tool_pitch_gain_ps*(-cse3 + tool_pitch_ref_rad);
  const double cse29 = cse28 + ik_limit_gain_ps*(-std::max(0.0, derived2 + joint_arm_rad) + std::max(0.0, derived3 - joint_arm_rad));
  const double derived6 = p[65];
  const double derived7 = p[66];
  const double cse30 = cse28 + ik_limit_gain_ps*(-std::max(0.0, derived6 + joint_tool_rad) + std::max(0.0, derived7 - joint_tool_rad));
  const double derived4 = p[63];
  const double derived5 = p[64];
  const double cse31 = cse28 + ik_limit_gain_ps*(-std::max(0.0, derived4 + joint_boom_rad) + std::max(0.0, derived5 - joint_boom_rad));
  const double ik_rate_arm_radps = cmd_height_mps*jpinv_11 + cmd_reach_mps*jpinv_10 + cse29*(-jac_01*jpinv_10 - jac_11*jpinv_11 + 1.0) + cse30*(-jac_02*jpinv_10 - jac_12*jpinv_11) + cse31*(-jac_00*jpinv_10 - jac_10*jpinv_11);  // [rad/s] arm rate from the IK, before scaling
  const double cse21 = cse20*jac_00;
  const double cse23 = cse20*jac_10;
  const double jpinv_00 = cse19*cse21 + cse22*cse23;
  const double jpinv_01 = cse18*cse23 + cse21*cse22;
  const double ik_rate_boom_radps = cmd_height_mps*jpinv_01 + cmd_reach_mps*jpinv_00 + cse29*(-jac_01*jpinv_00 - jac_11*jpinv_01) + cse30*(-jac_02*jpinv_00 - jac_12*jpinv_01) + cse31*(-jac_00*jpinv_00 - jac_10*jpinv_01 + 1.0);  // [rad/s] boom rate from the IK, before scaling
  const double cse26 = cse20*jac_02;
  const double cse27 = cse20*jac_12;
  const double jpinv_20 = cse19*cse26 + cse22*cse27;
  const double jpinv_21 = cse18*cse27 + cse22*cse26;
  const double ik_rate_tool_radps = cmd_height_mps*jpinv_21 + cmd_reach_mps*jpinv_20 + cse29*(-jac_01*jpinv_20 - jac_11*jpinv_21) + cse30*(-jac_02*jpinv_20 - jac_12*jpinv_21 + 1.0) + cse31*(-jac_00*jpinv_20 - jac_10*jpinv_21);  // [rad/s] tool rate from the IK, before scaling
  const double rate_limit_arm_radps = p[7];
  const double rate_limit_boom_radps = p[6];
  const double rate_limit_slew_radps = p[5];
  const double rate_limit_tool_radps = p[8];
  const double cse36 = std::fabs(ik_rate_arm_radps);
  const double cse37 = std::fabs(ik_rate_boom_radps);
  const double cse38 = std::fabs(cmd_slew_radps);
  const double cse39 = std::fabs(ik_rate_tool_radps);
  const double ik_scale = std::min(1.0, std::min(rate_limit_arm_radps/std::max((1.0/1000000000.0), cse36), std::min(rate_limit_boom_radps/std::max((1.0/1000000000.0), cse37), std::min(rate_limit_slew_radps/std::max((1.0/1000000000.0), cse38), std::min(rate_limit_tool_radps/std::max((1.0/1000000000.0), cse39), derived27/std::max((1.0/1000000000000.0), arm_lever_m*cse36*((ik_rate_arm_radps >= 0.0) ? (
   derived20
)
: (
   derived21
)) + boom_lever_m*cse37*((ik_rate_boom_radps >= 0.0) ? (
   derived22
)
: (
   derived23
)) + cse38*derived24 + cse39*tool_lever_m*((ik_rate_tool_radps >= 0.0) ? (
   derived25
)
: (
   derived26
))))))));  // [1] common scale factor of the joint rates (<= 1)
  y[0] = std::max(-1.0, std::min(1.0, derived28*rate_ref_slew_radps/(((1.0/1000.0))*valve_flow_slew_m3ps + std::fabs(derived24*rate_ref_slew_radps)) + derived29*rate_ref_slew_radps/std::sqrt(std::max(valve_min_pressure_drop_Pa, p_supply_Pa - ((rate_ref_slew_radps >= 0.0) ? (
   p_A_slew_Pa
)
: (
   p_B_slew_Pa
)))) + position_gain_slew*(cse41 - joint_slew_rad) + rate_gain_slew*(-joint_slew_rate_radps + rate_ref_slew_radps)));  // valve_cmd_slew
  y[1] = std::max(-1.0, std::min(1.0, cse44*derived30/std::sqrt(std::max(valve_min_pressure_drop_Pa, p_supply_Pa - ((cse43 != 0.0) ? (
   p_A_boom_Pa
)
: (
   p_B_boom_Pa
)))) + cse44*valve_overlap/(((1.0/1000.0))*valve_flow_boom_m3ps + std::fabs(cse44)) + position_gain_boom*(cse42 - joint_boom_rad) + rate_gain_boom*(-joint_boom_rate_radps + rate_ref_boom_radps)));  // valve_cmd_boom
  y[2] = std::max(-1.0, std::min(1.0, cse47*derived31/std::sqrt(std::max(valve_min_pressure_drop_Pa, p_supply_Pa - ((cse46 != 0.0) ? (
   p_A_arm_Pa
)
: (
   p_B_arm_Pa
)))) + cse47*valve_overlap/(((1.0/1000.0))*valve_flow_arm_m3ps + std::fabs(cse47)) + position_gain_arm*(cse45 - joint_arm_rad) + rate_gain_arm*(-joint_arm_rate_radps + rate_ref_arm_radps)));  // valve_cmd_arm
  y[3] = std::max(-1.0, std::min(1.0, cse50*derived32/std::sqrt(std::max(valve_min_pressure_drop_Pa, p_supply_Pa - ((cse49 != 0.0) ? (
   p_A_tool_Pa
)
: (
   p_B_tool_Pa
)))) + cse50*valve_overlap/(((1.0/1000.0))*valve_flow_tool_m3ps + std::fabs(cse50)) + position_gain_tool*(cse48 - joint_tool_rad) + rate_gain_tool*(-joint_tool_rate_radps + rate_ref_tool_radps)));  // valve_cmd_tool
  y[4] = rate_ref_slew_radps;  // rate_ref_slew_radps
  y[5] = rate_ref_boom_radps;  // rate_ref_boom_radps
  y[6] = rate_ref_arm_radps;  // rate_ref_arm_radps
  y[7] = rate_ref_tool_radps;  // rate_ref_tool_radps
  y[8] = cmd_slew_radps*ik_scale;  // ik_rate_slew_radps
  y[9] = ik_rate_boom_radps*ik_scale;  // ik_rate_boom_radps
  y[10] = ik_rate_arm_radps*ik_scale;  // ik_rate_arm_radps
  y[11] = ik_rate_tool_radps*ik_scale;  // ik_rate_tool_radps
  y[12] = cse41;  // joint_slew_ref_rad
  y[13] = cse42;  // joint_boom_ref_rad
  y[14] = cse45;  // joint_arm_ref_rad
  y[15] = cse48;  // joint_tool_ref_rad
  y[16] = ik_scale;  // ik_scale
  y[17] = std::sqrt(std::max(0.0, ik_sigma_min_sq));  // ik_sigma_min
  y[18] = ((cse40 != 0.0) ? (
   cse3
)
: (
   tool_pitch_ref_rad
));  // tool_pitch_ref_rad
}

void update_derived(Model& m) noexcept { update_derived_raw(reinterpret_cast<double*>(&m.P)); }

void initialize(Model& m) noexcept {
  update_derived(m);
  initial_states_raw(reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&m.X));
  m.t_s = 0.0;
  m.tick = 0;
  m.error_status = nullptr;
  outputs(m);
}

void outputs(Model& m) noexcept {
  outputs_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),
              reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&m.Y));
}

void update(Model& m) noexcept {
  double xn[kNumStates > 0 ? kNumStates : 1];
  update_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),
             reinterpret_cast<const double*>(&m.P), xn);
  double* x = reinterpret_cast<double*>(&m.X);
  for (int i = 0; i < kNumStates; ++i) {
    if (!std::isfinite(xn[i])) {
      m.error_status = "non-finite state";
      return;
    }
  }
  for (int i = 0; i < kNumStates; ++i) x[i] = xn[i];
}

void step(Model& m) noexcept {
  if (m.error_status != nullptr) return;
  outputs(m);
  update(m);
  if (m.error_status != nullptr) return;
  ++m.tick;
  m.t_s = static_cast<double>(m.tick) * kBakedStep_s;
}

void terminate(Model& m) noexcept { (void)m; }

const ModelInfo& info() noexcept {
  static constexpr ModelInfo kInfo{
      "arm_controller",
      "The machine's arm controller: velocity IK (damped least squares, null-space tool pitch and joint limits, common scaling) and per-actuator valve control (flow feed-forward + position feedback)",
      "codegen_in/arm_controller/model.py, codegen_in/arm_controller/controller.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml",
      "vmsimgen 0.1.0 (codegen_in/generate.py)",
      kBakedSolver,
      kBakedStep_s,
      kNumStates,
      kNumInputs,
      kNumOutputs,
      kNumParams,
      kStateInfo,
      kInputInfo,
      kOutputInfo,
      kParamInfo,
      kDefaultInputs,
      &initial_states_raw,
      nullptr,
      &outputs_raw,
      ModelKind::kDiscrete,
      &update_raw,
      kNumParamSlots,
      &update_derived_raw,
      nullptr,
      nullptr,
      nullptr,
      nullptr,
      nullptr,
      nullptr,
      nullptr,
      nullptr,
  };
  return kInfo;
}

}  // namespace vmsim::gen::arm_controller
