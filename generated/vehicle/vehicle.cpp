// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#include "vehicle/vehicle.h"

#include <algorithm>
#include <cmath>

namespace vmsim::gen::vehicle {

namespace {

constexpr SignalInfo kStateInfo[] = {
    {"x_W_m", "m", "chassis centre of gravity, world x"},
    {"y_W_m", "m", "chassis centre of gravity, world y"},
    {"z_W_m", "m", "chassis centre of gravity, world z (height above the road)"},
    {"yaw_rad", "rad", "chassis yaw (ZYX Euler angle about world z)"},
    {"pitch_rad", "rad", "chassis pitch (ZYX Euler angle, positive nose down)"},
    {"roll_rad", "rad", "chassis roll (ZYX Euler angle, positive right side down)"},
    {"wx_B_radps", "rad/s", "chassis roll rate, body x"},
    {"wy_B_radps", "rad/s", "chassis pitch rate, body y"},
    {"wz_B_radps", "rad/s", "chassis yaw rate, body z"},
    {"vx_B_mps", "m/s", "chassis velocity, body x (forward)"},
    {"vy_B_mps", "m/s", "chassis velocity, body y (left)"},
    {"vz_B_mps", "m/s", "chassis velocity, body z (up)"},
    {"front_axle_heave_m", "m", "front axle travel up relative to the chassis from the design position"},
    {"front_axle_roll_rad", "rad", "front axle roll relative to the chassis (about chassis x)"},
    {"front_axle_heave_rate_mps", "m/s", "front axle heave rate relative to the chassis"},
    {"front_axle_roll_rate_radps", "rad/s", "front axle roll rate relative to the chassis"},
    {"rear_axle_heave_m", "m", "rear axle travel up relative to the chassis from the design position"},
    {"rear_axle_roll_rad", "rad", "rear axle roll relative to the chassis (about chassis x)"},
    {"rear_axle_heave_rate_mps", "m/s", "rear axle heave rate relative to the chassis"},
    {"rear_axle_roll_rate_radps", "rad/s", "rear axle roll rate relative to the chassis"},
    {"wheel_speed_fl_radps", "rad/s", "spin rate of the front left wheel"},
    {"wheel_speed_fr_radps", "rad/s", "spin rate of the front right wheel"},
    {"wheel_speed_rl_radps", "rad/s", "spin rate of the rear left wheel"},
    {"wheel_speed_rr_radps", "rad/s", "spin rate of the rear right wheel"},
    {"tire_defl_x_fl_m", "m", "longitudinal contact-patch deflection, front left tire"},
    {"tire_defl_x_fr_m", "m", "longitudinal contact-patch deflection, front right tire"},
    {"tire_defl_x_rl_m", "m", "longitudinal contact-patch deflection, rear left tire"},
    {"tire_defl_x_rr_m", "m", "longitudinal contact-patch deflection, rear right tire"},
    {"tire_defl_y_fl_m", "m", "lateral contact-patch deflection, front left tire"},
    {"tire_defl_y_fr_m", "m", "lateral contact-patch deflection, front right tire"},
    {"tire_defl_y_rl_m", "m", "lateral contact-patch deflection, rear left tire"},
    {"tire_defl_y_rr_m", "m", "lateral contact-patch deflection, rear right tire"},
    {"brake_bristle_fl_rad", "rad", "brake bristle deflection, front left wheel"},
    {"brake_bristle_fr_rad", "rad", "brake bristle deflection, front right wheel"},
    {"brake_bristle_rl_rad", "rad", "brake bristle deflection, rear left wheel"},
    {"brake_bristle_rr_rad", "rad", "brake bristle deflection, rear right wheel"},
    {"road_wheel_angle_rad", "rad", "mean road-wheel angle after the power-steering lag"},
};

constexpr SignalInfo kInputInfo[] = {
    {"steering_wheel_angle_rad", "rad", "steering-wheel angle, positive to the left"},
    {"drive_torque_fl_Nm", "N m", "drive torque on the front left wheel"},
    {"drive_torque_fr_Nm", "N m", "drive torque on the front right wheel"},
    {"drive_torque_rl_Nm", "N m", "drive torque on the rear left wheel"},
    {"drive_torque_rr_Nm", "N m", "drive torque on the rear right wheel"},
    {"brake_torque_fl_Nm", "N m", "brake torque capacity at the front left wheel (>= 0)"},
    {"brake_torque_fr_Nm", "N m", "brake torque capacity at the front right wheel (>= 0)"},
    {"brake_torque_rl_Nm", "N m", "brake torque capacity at the rear left wheel (>= 0)"},
    {"brake_torque_rr_Nm", "N m", "brake torque capacity at the rear right wheel (>= 0)"},
    {"base_force_x_C_N", "N", "force of the manipulator on the chassis at the slew bearing, chassis x"},
    {"base_force_y_C_N", "N", "force of the manipulator on the chassis at the slew bearing, chassis y"},
    {"base_force_z_C_N", "N", "force of the manipulator on the chassis at the slew bearing, chassis z"},
    {"base_moment_x_C_Nm", "N m", "moment of the manipulator on the chassis, chassis x"},
    {"base_moment_y_C_Nm", "N m", "moment of the manipulator on the chassis, chassis y"},
    {"base_moment_z_C_Nm", "N m", "moment of the manipulator on the chassis, chassis z"},
};

constexpr SignalInfo kOutputInfo[] = {
    {"chassis_x_W_m", "m", "chassis centre of gravity, world x"},
    {"chassis_y_W_m", "m", "chassis centre of gravity, world y"},
    {"chassis_z_W_m", "m", "chassis centre of gravity, world z"},
    {"chassis_roll_rad", "rad", "chassis roll angle (positive right side down)"},
    {"chassis_pitch_rad", "rad", "chassis pitch angle (positive nose down)"},
    {"chassis_yaw_rad", "rad", "chassis yaw angle"},
    {"chassis_vx_W_mps", "m/s", "chassis velocity, world x"},
    {"chassis_vy_W_mps", "m/s", "chassis velocity, world y"},
    {"chassis_vz_W_mps", "m/s", "chassis velocity, world z"},
    {"chassis_vx_B_mps", "m/s", "chassis velocity, body x"},
    {"chassis_vy_B_mps", "m/s", "chassis velocity, body y"},
    {"chassis_vz_B_mps", "m/s", "chassis velocity, body z"},
    {"chassis_wx_B_radps", "rad/s", "chassis angular velocity, body x"},
    {"chassis_wy_B_radps", "rad/s", "chassis angular velocity, body y"},
    {"chassis_wz_B_radps", "rad/s", "chassis angular velocity, body z"},
    {"yaw_rate_radps", "rad/s", "yaw rate d(yaw)/dt"},
    {"chassis_ax_B_mps2", "m/s^2", "chassis acceleration of the centre of gravity, body x (without gravity)"},
    {"chassis_ay_B_mps2", "m/s^2", "chassis acceleration of the centre of gravity, body y (without gravity)"},
    {"chassis_az_B_mps2", "m/s^2", "chassis acceleration of the centre of gravity, body z (without gravity)"},
    {"front_axle_heave_m", "m", "front axle travel up relative to the chassis"},
    {"front_axle_roll_rad", "rad", "front axle roll relative to the chassis"},
    {"rear_axle_heave_m", "m", "rear axle travel up relative to the chassis"},
    {"rear_axle_roll_rad", "rad", "rear axle roll relative to the chassis"},
    {"spring_force_front_left_N", "N", "front left suspension force"},
    {"spring_force_front_right_N", "N", "front right suspension force"},
    {"spring_force_rear_left_N", "N", "rear left suspension force"},
    {"spring_force_rear_right_N", "N", "rear right suspension force"},
    {"wheel_load_fl_N", "N", "front left wheel load F_z"},
    {"tire_force_x_fl_N", "N", "front left tire force along the wheel heading"},
    {"tire_force_y_fl_N", "N", "front left tire force to the wheel's left"},
    {"slip_x_fl", "1", "front left longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)"},
    {"slip_y_fl", "1", "front left lateral slip -v_y/max(|v|, r_D |w|, v_N)"},
    {"wheel_speed_fl_radps", "rad/s", "front left wheel spin rate"},
    {"road_wheel_angle_fl_rad", "rad", "front left road-wheel angle"},
    {"wheel_centre_fl_x_W_m", "m", "front left wheel centre, world x"},
    {"wheel_centre_fl_y_W_m", "m", "front left wheel centre, world y"},
    {"wheel_centre_fl_z_W_m", "m", "front left wheel centre, world z"},
    {"wheel_centre_fl_x_C_m", "m", "front left wheel centre, chassis x (from the centre of gravity)"},
    {"wheel_centre_fl_y_C_m", "m", "front left wheel centre, chassis y (from the centre of gravity)"},
    {"wheel_centre_fl_z_C_m", "m", "front left wheel centre, chassis z (from the centre of gravity)"},
    {"wheel_load_fr_N", "N", "front right wheel load F_z"},
    {"tire_force_x_fr_N", "N", "front right tire force along the wheel heading"},
    {"tire_force_y_fr_N", "N", "front right tire force to the wheel's left"},
    {"slip_x_fr", "1", "front right longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)"},
    {"slip_y_fr", "1", "front right lateral slip -v_y/max(|v|, r_D |w|, v_N)"},
    {"wheel_speed_fr_radps", "rad/s", "front right wheel spin rate"},
    {"road_wheel_angle_fr_rad", "rad", "front right road-wheel angle"},
    {"wheel_centre_fr_x_W_m", "m", "front right wheel centre, world x"},
    {"wheel_centre_fr_y_W_m", "m", "front right wheel centre, world y"},
    {"wheel_centre_fr_z_W_m", "m", "front right wheel centre, world z"},
    {"wheel_centre_fr_x_C_m", "m", "front right wheel centre, chassis x (from the centre of gravity)"},
    {"wheel_centre_fr_y_C_m", "m", "front right wheel centre, chassis y (from the centre of gravity)"},
    {"wheel_centre_fr_z_C_m", "m", "front right wheel centre, chassis z (from the centre of gravity)"},
    {"wheel_load_rl_N", "N", "rear left wheel load F_z"},
    {"tire_force_x_rl_N", "N", "rear left tire force along the wheel heading"},
    {"tire_force_y_rl_N", "N", "rear left tire force to the wheel's left"},
    {"slip_x_rl", "1", "rear left longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)"},
    {"slip_y_rl", "1", "rear left lateral slip -v_y/max(|v|, r_D |w|, v_N)"},
    {"wheel_speed_rl_radps", "rad/s", "rear left wheel spin rate"},
    {"road_wheel_angle_rl_rad", "rad", "rear left road-wheel angle"},
    {"wheel_centre_rl_x_W_m", "m", "rear left wheel centre, world x"},
    {"wheel_centre_rl_y_W_m", "m", "rear left wheel centre, world y"},
    {"wheel_centre_rl_z_W_m", "m", "rear left wheel centre, world z"},
    {"wheel_centre_rl_x_C_m", "m", "rear left wheel centre, chassis x (from the centre of gravity)"},
    {"wheel_centre_rl_y_C_m", "m", "rear left wheel centre, chassis y (from the centre of gravity)"},
    {"wheel_centre_rl_z_C_m", "m", "rear left wheel centre, chassis z (from the centre of gravity)"},
    {"wheel_load_rr_N", "N", "rear right wheel load F_z"},
    {"tire_force_x_rr_N", "N", "rear right tire force along the wheel heading"},
    {"tire_force_y_rr_N", "N", "rear right tire force to the wheel's left"},
    {"slip_x_rr", "1", "rear right longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)"},
    {"slip_y_rr", "1", "rear right lateral slip -v_y/max(|v|, r_D |w|, v_N)"},
    {"wheel_speed_rr_radps", "rad/s", "rear right wheel spin rate"},
    {"road_wheel_angle_rr_rad", "rad", "rear right road-wheel angle"},
    {"wheel_centre_rr_x_W_m", "m", "rear right wheel centre, world x"},
    {"wheel_centre_rr_y_W_m", "m", "rear right wheel centre, world y"},
    {"wheel_centre_rr_z_W_m", "m", "rear right wheel centre, world z"},
    {"wheel_centre_rr_x_C_m", "m", "rear right wheel centre, chassis x (from the centre of gravity)"},
    {"wheel_centre_rr_y_C_m", "m", "rear right wheel centre, chassis y (from the centre of gravity)"},
    {"wheel_centre_rr_z_C_m", "m", "rear right wheel centre, chassis z (from the centre of gravity)"},
    {"wheel_load_total_N", "N", "sum of the four wheel loads"},
    {"load_transfer_ratio", "1", "lateral load transfer (F_left - F_right) / F_total; +-1 = a side lifts off (tipping)"},
    {"slew_bearing_x_W_m", "m", "slew bearing centre, world x"},
    {"slew_bearing_y_W_m", "m", "slew bearing centre, world y"},
    {"slew_bearing_z_W_m", "m", "slew bearing centre, world z"},
};

constexpr ParamInfo kParamInfo[] = {
    {"gravity_mps2", "m/s^2", "gravitational acceleration", "[K] standard gravity, rounded", 9.81},
    {"road_grade_rad", "rad", "road inclination about the world y axis, positive uphill along +x (gravity gets a -x part)", "[K] flat road; scenarios set slopes", 0.0},
    {"road_bank_rad", "rad", "road cross slope about the world x axis, positive when the right (-y) side is higher (gravity gets a +y part)", "[K] flat road; scenarios set slopes", 0.0},
    {"chassis_mass_kg", "kg", "sprung mass of the chassis (cab, frame, body; without axles and arm)", "[A] between the MAN 5t (7085 kg) and MAN 10t (10785 kg) chassis [S] of physics.md 1.8; total vehicle 11.8 t", 10000.0},
    {"chassis_ixx_kgm2", "kg m^2", "chassis roll inertia about its centre of gravity", "[D] MAN 10t chassis Ixx 5238 kg m^2 [S] scaled by the mass ratio 10000/10785", 4857.0},
    {"chassis_iyy_kgm2", "kg m^2", "chassis pitch inertia about its centre of gravity", "[D] MAN 10t chassis Iyy 43361 kg m^2 [S] scaled by the mass ratio 10000/10785", 40205.0},
    {"chassis_izz_kgm2", "kg m^2", "chassis yaw inertia about its centre of gravity", "[D] MAN 10t chassis Izz 44746 kg m^2 [S] scaled by the mass ratio 10000/10785", 41489.0},
    {"wheelbase_m", "m", "distance from the front to the rear axle", "[S] MAN 5t wheelbase (physics.md 1.8)", 4.5},
    {"cog_to_front_axle_m", "m", "longitudinal distance from the chassis centre of gravity back to the front axle", "[A] Kraz tractor 2.0 m [S]; MAN 5t 1.748 m, MAN 10t 2.248 m [S]", 2.0},
    {"cog_height_m", "m", "height of the chassis centre of gravity above the road at the design position", "[A] loaded truck chassis", 1.3},
    {"roll_centre_height_front_m", "m", "height of the front axle's roll centre (its joint to the chassis) above the road", "[A] rigid axle on leaf springs, near the spring seats", 0.6},
    {"roll_centre_height_rear_m", "m", "height of the rear axle's roll centre (its joint to the chassis) above the road", "[A] rigid axle on leaf springs, near the spring seats", 0.6},
    {"front_axle_mass_kg", "kg", "front axle with knuckles and both wheels", "[D] MAN 5t front axle tube 405 kg + knuckles 2 x 145.6 kg + tires 2 x 104 kg [S]", 904.0},
    {"rear_axle_mass_kg", "kg", "rear axle with both wheels", "[D] MAN 5t rear axle tube 709 kg + tires 2 x 104 kg [S]", 917.0},
    {"axle_ixx_kgm2", "kg m^2", "roll inertia of an axle about its centre (wheels included)", "[D] MAN 5t rear axle tube Ixx 329 kg m^2 [S] + 2 x 104 kg tires at 1.035 m", 552.0},
    {"axle_iyy_kgm2", "kg m^2", "pitch inertia of an axle about its centre, without the wheels' spin inertia", "[S] MAN 5t rear axle tube Iyy", 16.5},
    {"axle_izz_kgm2", "kg m^2", "yaw inertia of an axle about its centre (wheels included)", "[D] MAN 5t rear axle tube Izz 330 kg m^2 [S] + 2 x 104 kg tires at 1.035 m", 553.0},
    {"track_front_m", "m", "front wheel track (distance between the tire contact centres)", "[S] MAN 5t spindle y = +-1.033 m (physics.md 1.8)", 2.066},
    {"track_rear_m", "m", "rear wheel track", "[S] MAN 5t spindle y = +-1.035 m (physics.md 1.8)", 2.07},
    {"spring_track_m", "m", "lateral distance between the left and right spring of an axle", "[D] physics.md 1.4 roll check (s = 1.0 m); MAN 5t 1.14-1.24 m [S]", 1.0},
    {"spring_rate_front_npm", "N/m", "linear rate of one front spring", "[D] physics.md 1.4 roll check (k = 300 kN/m per spring)", 300000.0},
    {"spring_rate_rear_npm", "N/m", "linear rate of one rear spring", "[D] physics.md 1.4 roll check (k = 300 kN/m per spring)", 300000.0},
    {"spring_rate_quadratic_npm2", "N/m^2", "progressive (quadratic) spring term k2 in F = k1 d + k2 d |d|, front and rear", "[A] near the MAN 5t rear spring k2 = 621.6 kN/m^2 [S]", 600000.0},
    {"damper_compression_nspm", "N s/m", "damper coefficient c in compression, F = c v / (1 + kappa |v|)", "[S] MAN 5t damper, compression (physics.md 1.8)", 52500.0},
    {"damper_compression_degression_spm", "s/m", "damper degression kappa in compression", "[S] MAN 5t damper, compression (physics.md 1.8)", 3.0},
    {"damper_expansion_nspm", "N s/m", "damper coefficient c in expansion (rebound)", "[S] MAN 5t damper, expansion (physics.md 1.8)", 98700.0},
    {"damper_expansion_degression_spm", "s/m", "damper degression kappa in expansion", "[S] MAN 5t damper, expansion (physics.md 1.8)", 4.78},
    {"bump_stop_rate_npm2", "N/m^2", "quadratic rate of the bump and rebound stops beyond the travel limits", "[D] fits Chrono's truck stop table (12.5 kN at 50 mm beyond the limit) [S] with F = k e^2", 5000000.0},
    {"travel_compression_m", "m", "spring compression travel from the design position to the bump stop", "[A] truck leaf suspension", 0.08},
    {"travel_rebound_m", "m", "spring extension travel from the design position to the rebound stop", "[A] truck leaf suspension", 0.1},
    {"tire_radius_m", "m", "unloaded tire radius", "[D] TMeasy truck guess for 315/80R22.5 (physics.md 1.8)", 0.538},
    {"tire_rolling_radius_m", "m", "dynamic rolling radius r_D (slip and wheel torque arm)", "[D] r_D = 0.5 r_0 + 0.5 r_static with r_static = 0.503 m (physics.md 1.6, rho = 0.5)", 0.52},
    {"tire_vertical_stiffness_npm", "N/m", "tire radial stiffness c_z", "[A] between the TMeasy guess 487 kN/m [D] and measured 0.8-1.2 MN/m [A] (physics.md 1.8)", 800000.0},
    {"tire_vertical_damping_nspm", "N s/m", "tire radial damping d_z", "[A] radial damping ratio about 0.05 on the axle mass", 2000.0},
    {"tire_long_stiffness_npm", "N/m", "longitudinal stiffness c_x of the contact patch deflection (tire relaxation state)", "[D] c_x = 0.9 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6)", 720000.0},
    {"tire_lat_stiffness_npm", "N/m", "lateral stiffness c_y of the contact patch deflection", "[D] c_y = 0.8 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6)", 640000.0},
    {"tire_long_damping_nspm", "N s/m", "longitudinal patch damping d_x at speed", "[D] d = 0.05 sqrt(c_x m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6)", 433.0},
    {"tire_lat_damping_nspm", "N s/m", "lateral patch damping d_y at speed", "[D] d = 0.05 sqrt(c_y m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6)", 408.0},
    {"tire_standstill_damping_nspm", "N s/m", "extra patch damping at standstill, fading with speed, so the vehicle on its tires does not ring", "[A] damps the chassis-on-tire mode (about 15 rad/s), so a truck stopping under brakes rocks back once, not ringing", 100000.0},
    {"tire_standstill_speed_mps", "m/s", "contact speed at which the standstill damping has fallen to half", "[A]", 0.5},
    {"tire_slip_stiffness_per_load", "1", "longitudinal slip stiffness per unit wheel load, dF_x/ds / F_z (linear tire)", "[S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8)", 17.7},
    {"tire_cornering_stiffness_per_load", "1/rad", "cornering stiffness per unit wheel load, dF_y/ds_y / F_z (linear tire)", "[S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8)", 5.9},
    {"tire_friction_coefficient", "1", "road friction coefficient; the linear tire force saturates smoothly at mu F_z", "[S] TMeasy default peak friction (physics.md 1.8)", 0.8},
    {"tire_rolling_resistance", "1", "rolling resistance coefficient (torque f F_z r_D against the spin)", "[S] Chrono TMeasy (physics.md 1.8)", 0.015},
    {"slip_speed_threshold_mps", "m/s", "numerical threshold v_N in the slip denominator max(|v|, r_D |omega|, v_N) (paper, after Rill)", "[A] physics.md 1.6 recommends 0.01-0.1 m/s with tire deflection states; it sets the creep on a slope, v_N F_x / C", 0.02},
    {"wheel_spin_inertia_kgm2", "kg m^2", "spin inertia of one wheel about its axle", "[S] MAN 5t 14.00R20 tire Iyy (physics.md 1.8)", 31.7},
    {"brake_presliding_angle_rad", "rad", "wheel rotation at which a held brake reaches its full torque (bristle stiffness = torque / this)", "[A] holding stiffness of the brake at standstill (LuGre-type bristle state)", 0.01},
    {"brake_damping_time_s", "s", "bristle damping time of the brake (damping = stiffness x this)", "[A] damps the wheel-on-brake mode; its pole (torque/angle x this / wheel inertia) stays below 2400 1/s", 0.05},
    {"brake_torque_max_Nm", "N m", "brake torque capacity per wheel; larger commands are clamped", "[A] about 0.5 g deceleration of the loaded truck", 15000.0},
    {"steering_ratio", "1", "steering-wheel angle per mean road-wheel angle", "[A] physics.md 1.7 (18-24)", 20.0},
    {"steering_time_constant_s", "s", "first-order lag of the power steering", "[A] physics.md 1.7", 0.1},
    {"max_road_wheel_angle_rad", "rad", "limit of the mean road-wheel angle (39 deg)", "[S] Chrono MAN 5t (physics.md 1.7)", 0.6807},
    {"kingpin_track_m", "m", "distance between the front steering axes (Ackermann geometry)", "[A] slightly inside the 2.066 m front track", 1.8},
    {"slew_bearing_x_m", "m", "slew bearing centre ahead of the chassis centre of gravity (chassis x)", "[A] arm mounted behind the cab", 0.5},
    {"slew_bearing_y_m", "m", "slew bearing centre left of the chassis centre of gravity (chassis y)", "[A] on the centre line", 0.0},
    {"slew_bearing_z_m", "m", "slew bearing centre above the chassis centre of gravity (chassis z)", "[A] on top of the frame", 0.3},
};

constexpr double kDefaultInputs[] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

}  // namespace

void initial_states_raw(const double* p, double* x) noexcept {
  (void)p;
  (void)x;
  const double cog_height_m = p[9];
  x[0] = 0.0;  // x_W_m
  x[1] = 0.0;  // y_W_m
  x[2] = cog_height_m;  // z_W_m
  x[3] = 0.0;  // yaw_rad
  x[4] = 0.0;  // pitch_rad
  x[5] = 0.0;  // roll_rad
  x[6] = 0.0;  // wx_B_radps
  x[7] = 0.0;  // wy_B_radps
  x[8] = 0.0;  // wz_B_radps
  x[9] = 0.0;  // vx_B_mps
  x[10] = 0.0;  // vy_B_mps
  x[11] = 0.0;  // vz_B_mps
  x[12] = 0.0;  // front_axle_heave_m
  x[13] = 0.0;  // front_axle_roll_rad
  x[14] = 0.0;  // front_axle_heave_rate_mps
  x[15] = 0.0;  // front_axle_roll_rate_radps
  x[16] = 0.0;  // rear_axle_heave_m
  x[17] = 0.0;  // rear_axle_roll_rad
  x[18] = 0.0;  // rear_axle_heave_rate_mps
  x[19] = 0.0;  // rear_axle_roll_rate_radps
  x[20] = 0.0;  // wheel_speed_fl_radps
  x[21] = 0.0;  // wheel_speed_fr_radps
  x[22] = 0.0;  // wheel_speed_rl_radps
  x[23] = 0.0;  // wheel_speed_rr_radps
  x[24] = 0.0;  // tire_defl_x_fl_m
  x[25] = 0.0;  // tire_defl_x_fr_m
  x[26] = 0.0;  // tire_defl_x_rl_m
  x[27] = 0.0;  // tire_defl_x_rr_m
  x[28] = 0.0;  // tire_defl_y_fl_m
  x[29] = 0.0;  // tire_defl_y_fr_m
  x[30] = 0.0;  // tire_defl_y_rl_m
  x[31] = 0.0;  // tire_defl_y_rr_m
  x[32] = 0.0;  // brake_bristle_fl_rad
  x[33] = 0.0;  // brake_bristle_fr_rad
  x[34] = 0.0;  // brake_bristle_rl_rad
  x[35] = 0.0;  // brake_bristle_rr_rad
  x[36] = 0.0;  // road_wheel_angle_rad
}

void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept {
  (void)t;
  const double axle_ixx_kgm2 = p[14];
  const double front_axle_mass_kg = p[12];
  const double cog_to_front_axle_m = p[8];
  const double wheelbase_m = p[7];
  const double cse0 = -wheelbase_m;
  const double cse1 = cog_to_front_axle_m + cse0;
  const double cse2 = -cse1;
  const double chassis_mass_kg = p[3];
  const double cse3 = chassis_mass_kg/wheelbase_m;
  const double cse4 = cse2*cse3;
  const double gravity_mps2 = p[0];
  const double cse5 = (0.5)*gravity_mps2;
  const double front_tire_static_N = cse5*(cse4 + front_axle_mass_kg);  // [N] static load of one tire
  const double roll_centre_height_front_m = p[10];
  const double tire_radius_m = p[30];
  const double cse68 = -tire_radius_m;
  const double tire_vertical_stiffness_npm = p[32];
  const double cse69 = (1.0/tire_vertical_stiffness_npm);
  const double cse70 = cse68 + cse69*front_tire_static_N + roll_centre_height_front_m;
  const double cse248 = axle_ixx_kgm2 + (cse70*cse70)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_00 = cse248;
  const double front_axle_roll_rad = x[13];
  const double c_front_axle_roll = std::cos(front_axle_roll_rad);
  const double cse249 = cse70*front_axle_mass_kg;
  const double cse250 = c_front_axle_roll*cse249;
  const double Ic_front_axle_in_parent_40 = cse250;
  const double front_axle_heave_m = x[12];
  const double cog_height_m = p[9];
  const double cse61 = -cog_height_m;
  const double cse62 = cse61 + front_axle_heave_m + roll_centre_height_front_m;
  const double cse63 = -cse62;
  const double Ic_front_axle_in_parent_04 = cse250;
  const double s_front_axle_roll = std::sin(front_axle_roll_rad);
  const double cse252 = (s_front_axle_roll*s_front_axle_roll);
  const double cse253 = (c_front_axle_roll*c_front_axle_roll);
  const double cse259 = cse252*front_axle_mass_kg + cse253*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_44 = cse259;
  const double cse260 = Ic_front_axle_in_parent_44*cse63;
  const double cse261 = Ic_front_axle_in_parent_04 + cse260;
  const double Ic_front_axle_slider_in_parent_00 = Ic_front_axle_in_parent_00 + Ic_front_axle_in_parent_40*cse63 + cse261*cse63;
  const double rear_axle_mass_kg = p[13];
  const double cse6 = cog_to_front_axle_m*cse3;
  const double rear_tire_static_N = cse5*(cse6 + rear_axle_mass_kg);  // [N] static load of one tire
  const double roll_centre_height_rear_m = p[11];
  const double cse157 = cse68 + cse69*rear_tire_static_N + roll_centre_height_rear_m;
  const double cse230 = axle_ixx_kgm2 + (cse157*cse157)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_00 = cse230;
  const double rear_axle_roll_rad = x[17];
  const double c_rear_axle_roll = std::cos(rear_axle_roll_rad);
  const double cse231 = cse157*rear_axle_mass_kg;
  const double cse232 = c_rear_axle_roll*cse231;
  const double Ic_rear_axle_in_parent_40 = cse232;
  const double rear_axle_heave_m = x[16];
  const double cse64 = cse61 + rear_axle_heave_m + roll_centre_height_rear_m;
  const double cse65 = -cse64;
  const double Ic_rear_axle_in_parent_04 = cse232;
  const double s_rear_axle_roll = std::sin(rear_axle_roll_rad);
  const double cse234 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse235 = (c_rear_axle_roll*c_rear_axle_roll);
  const double cse241 = cse234*rear_axle_mass_kg + cse235*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_44 = cse241;
  const double cse242 = Ic_rear_axle_in_parent_44*cse65;
  const double cse243 = Ic_rear_axle_in_parent_04 + cse242;
  const double Ic_rear_axle_slider_in_parent_00 = Ic_rear_axle_in_parent_00 + Ic_rear_axle_in_parent_40*cse65 + cse243*cse65;
  const double chassis_ixx_kgm2 = p[4];
  const double cse251 = cse249*s_front_axle_roll;
  const double Ic_front_axle_in_parent_50 = cse251;
  const double Ic_front_axle_slider_in_parent_10 = -Ic_front_axle_in_parent_50*cog_to_front_axle_m;
  const double cse233 = cse231*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_50 = cse233;
  const double Ic_rear_axle_slider_in_parent_10 = Ic_rear_axle_in_parent_50*cse2;
  const double axle_izz_kgm2 = p[16];
  const double axle_iyy_kgm2 = p[15];
  const double cse71 = -cse70;
  const double cse254 = axle_iyy_kgm2 + (cse71*cse71)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_11 = axle_izz_kgm2*cse252 + cse253*cse254;
  const double cse256 = cse71*front_axle_mass_kg;
  const double cse257 = c_front_axle_roll*cse256;
  const double Ic_front_axle_in_parent_31 = cse257;
  const double Ic_front_axle_in_parent_55 = cse259;
  const double cse262 = (cog_to_front_axle_m*cog_to_front_axle_m);
  const double Ic_front_axle_in_parent_13 = cse257;
  const double cse263 = cse62*front_axle_mass_kg;
  const double cse264 = Ic_front_axle_in_parent_13 + cse263;
  const double Ic_front_axle_slider_in_parent_11 = Ic_front_axle_in_parent_11 + Ic_front_axle_in_parent_31*cse62 + Ic_front_axle_in_parent_55*cse262 + cse264*cse62;
  const double cse158 = -cse157;
  const double cse236 = axle_iyy_kgm2 + (cse158*cse158)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_11 = axle_izz_kgm2*cse234 + cse235*cse236;
  const double cse238 = cse158*rear_axle_mass_kg;
  const double cse239 = c_rear_axle_roll*cse238;
  const double Ic_rear_axle_in_parent_31 = cse239;
  const double Ic_rear_axle_in_parent_55 = cse241;
  const double Ic_rear_axle_in_parent_13 = cse239;
  const double cse244 = cse64*rear_axle_mass_kg;
  const double cse245 = Ic_rear_axle_in_parent_13 + cse244;
  const double Ic_rear_axle_slider_in_parent_11 = Ic_rear_axle_in_parent_11 + Ic_rear_axle_in_parent_31*cse64 + Ic_rear_axle_in_parent_55*(cse2*cse2) + cse245*cse64;
  const double chassis_iyy_kgm2 = p[5];
  const double Ic_front_axle_slider_in_parent_20 = Ic_front_axle_in_parent_40*cog_to_front_axle_m + cog_to_front_axle_m*cse260;
  const double Ic_rear_axle_slider_in_parent_20 = Ic_rear_axle_in_parent_40*cse1 + cse1*cse242;
  const double cse255 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*cse254*s_front_axle_roll;
  const double Ic_front_axle_in_parent_21 = cse255;
  const double cse258 = cse256*s_front_axle_roll;
  const double Ic_front_axle_in_parent_23 = cse258;
  const double Ic_front_axle_slider_in_parent_21 = Ic_front_axle_in_parent_21 + Ic_front_axle_in_parent_23*cse62;
  const double cse237 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*cse236*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_21 = cse237;
  const double cse240 = cse238*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_23 = cse240;
  const double Ic_rear_axle_slider_in_parent_21 = Ic_rear_axle_in_parent_21 + Ic_rear_axle_in_parent_23*cse64;
  const double Ic_front_axle_in_parent_22 = axle_izz_kgm2*cse253 + cse252*cse254;
  const double Ic_front_axle_slider_in_parent_22 = Ic_front_axle_in_parent_22 + Ic_front_axle_in_parent_44*cse262;
  const double Ic_rear_axle_in_parent_22 = axle_izz_kgm2*cse235 + cse234*cse236;
  const double Ic_rear_axle_slider_in_parent_22 = Ic_rear_axle_in_parent_22 + Ic_rear_axle_in_parent_44*(cse1*cse1);
  const double chassis_izz_kgm2 = p[6];
  const double Ic_front_axle_slider_in_parent_31 = Ic_front_axle_in_parent_31 + cse263;
  const double Ic_rear_axle_slider_in_parent_31 = Ic_rear_axle_in_parent_31 + cse244;
  const double Ic_front_axle_in_parent_32 = cse258;
  const double Ic_rear_axle_in_parent_32 = cse240;
  const double Ic_front_axle_slider_in_parent_40 = Ic_front_axle_in_parent_40 + cse260;
  const double Ic_rear_axle_slider_in_parent_40 = Ic_rear_axle_in_parent_40 + cse242;
  const double cse266 = Ic_front_axle_in_parent_44*cog_to_front_axle_m;
  const double Ic_front_axle_slider_in_parent_42 = cse266;
  const double cse247 = Ic_rear_axle_in_parent_44*cse1;
  const double Ic_rear_axle_slider_in_parent_42 = cse247;
  const double cse265 = -Ic_front_axle_in_parent_55*cog_to_front_axle_m;
  const double Ic_front_axle_slider_in_parent_51 = cse265;
  const double cse246 = Ic_rear_axle_in_parent_55*cse2;
  const double Ic_rear_axle_slider_in_parent_51 = cse246;
  const double Ic_front_axle_in_parent_05 = cse251;
  const double Ic_rear_axle_in_parent_05 = cse233;
  const double base_force_y_C_N = u[10];
  const double base_force_z_C_N = u[11];
  const double base_moment_x_C_Nm = u[12];
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double yaw_rad = x[3];
  const double c_yaw = std::cos(yaw_rad);
  const double pitch_rad = x[4];
  const double s_pitch = std::sin(pitch_rad);
  const double roll_rad = x[5];
  const double s_roll = std::sin(roll_rad);
  const double c_roll = std::cos(roll_rad);
  const double s_yaw = std::sin(yaw_rad);
  const double cse51 = c_roll*s_yaw;
  const double cse52 = c_yaw*s_pitch*s_roll - cse51;
  const double cse53 = s_roll*s_yaw;
  const double cse54 = c_roll*c_yaw;
  const double cse57 = cse53*s_pitch + cse54;
  const double c_pitch = std::cos(pitch_rad);
  const double cse59 = c_pitch*s_roll;
  const double road_grade_rad = p[1];
  const double cse267 = std::sin(road_grade_rad);
  const double cse268 = cse267*gravity_mps2;
  const double road_bank_rad = p[2];
  const double cse269 = gravity_mps2*std::cos(road_grade_rad);
  const double cse270 = cse269*std::cos(road_bank_rad);
  const double cse272 = cse269*std::sin(road_bank_rad);
  const double cse275 = cse268*cse52 + cse270*cse59 - cse272*cse57;
  const double a_front_axle_slider_4 = cse275 - front_axle_heave_rate_mps*wx_B_radps;
  const double cse55 = cse53 + cse54*s_pitch;
  const double cse58 = -c_yaw*s_roll + cse51*s_pitch;
  const double cse60 = c_pitch*c_roll;
  const double cse276 = cse268*cse55 + cse270*cse60 - cse272*cse58;
  const double a_front_axle_slider_5 = cse276;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse63*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + front_axle_roll_rate_radps*v_front_axle_5;
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double R_W_front_axle_slider_21 = cse59;
  const double R_W_front_axle_slider_22 = cse60;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double track_front_m = p[17];
  const double cse66 = (0.5)*track_front_m;
  const double cse67 = R_W_front_axle_21*cse66;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double z_W_m = x[2];
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse60*cse62 + z_W_m;
  const double cse72 = R_W_front_axle_22*cse71 + p_W_front_axle_slider_2;
  const double wheel_height_fl_m = cse67 + cse72;  // [m] front left wheel centre above the road
  const double cse86 = -R_W_front_axle_21*wheel_height_fl_m + cse66;
  const double cse88 = -R_W_front_axle_22*wheel_height_fl_m - cse70;
  const double wheel_height_fr_m = -cse67 + cse72;  // [m] front right wheel centre above the road
  const double cse127 = -R_W_front_axle_21*wheel_height_fr_m - cse66;
  const double cse129 = -R_W_front_axle_22*wheel_height_fr_m - cse70;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse295 = v_front_axle_1*v_front_axle_2;
  const double vx_B_mps = x[9];
  const double v_front_axle_slider_3 = cse62*wy_B_radps + vx_B_mps;
  const double cse296 = front_axle_mass_kg*v_front_axle_slider_3;
  const double tire_vertical_damping_nspm = p[33];
  const double cse73 = cse66*v_front_axle_0;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double cse74 = cse71*v_front_axle_0;
  const double cse75 = R_W_front_axle_21*(-cse74 + v_front_axle_4);
  const double cse76 = cse66*v_front_axle_2;
  const double cse77 = cse71*v_front_axle_1;
  const double cse78 = cse77 + v_front_axle_slider_3;
  const double wheel_height_rate_fl_mps = R_W_front_axle_22*(cse73 + v_front_axle_5) + cse75 - s_pitch*(-cse76 + cse78);  // [m/s]
  const double cse79 = tire_vertical_damping_nspm*wheel_height_rate_fl_mps;
  const double cse80 = tire_radius_m - wheel_height_fl_m;
  const double Fz_fl_N = -0.5*cse79 + (0.5)*cse80*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse79 + cse80*tire_vertical_stiffness_npm)*(-cse79 + cse80*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front left wheel load (lift-off at 0)
  const double R_W_front_axle_slider_01 = cse52;
  const double R_W_front_axle_slider_02 = cse55;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse57;
  const double R_W_front_axle_slider_12 = cse58;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double slip_speed_threshold_mps = p[44];
  const double cse96 = (0.5)*slip_speed_threshold_mps;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double cse56 = c_pitch*s_yaw;
  const double R_W_front_axle_slider_10 = cse56;
  const double cse85 = s_pitch*wheel_height_fl_m;
  const double cse87 = -cse85*v_front_axle_1 + cse86*v_front_axle_0 + v_front_axle_5;
  const double cse89 = cse85*v_front_axle_2 - cse88*v_front_axle_0 + v_front_axle_4;
  const double cse90 = -cse86*v_front_axle_2 + cse88*v_front_axle_1 + v_front_axle_slider_3;
  const double cse91 = R_W_front_axle_11*cse89 + R_W_front_axle_12*cse87 + R_W_front_axle_slider_10*cse90;
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
  const double cse48 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse49 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse49/(-cse0 - cse48);
  const double cse81 = (1.0/std::sqrt((tan_steer_fl*tan_steer_fl) + 1.0));
  const double cse82 = cse81*tan_steer_fl;
  const double cse83 = cse56*cse81 + cse57*cse82;
  const double cse50 = c_pitch*c_yaw;
  const double cse84 = cse50*cse81 + cse52*cse82;
  const double heading_norm_fl = std::sqrt((cse83*cse83) + (cse84*cse84));
  const double cse92 = (1.0/heading_norm_fl);
  const double cse93 = cse83*cse92;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse50;
  const double cse94 = R_W_front_axle_01*cse89 + R_W_front_axle_02*cse87 + R_W_front_axle_slider_00*cse90;
  const double cse95 = cse84*cse92;
  const double contact_vx_fl_mps = cse91*cse93 + cse94*cse95;  // [m/s] contact point speed along the wheel
  const double cse97 = (contact_vx_fl_mps*contact_vx_fl_mps);
  const double cse98 = std::sqrt(cse97 + (1.0/1000000.0));
  const double tire_rolling_radius_m = p[31];
  const double wheel_speed_fl_radps = x[20];
  const double cse99 = (wheel_speed_fl_radps*wheel_speed_fl_radps);
  const double cse100 = tire_rolling_radius_m*std::sqrt(cse99 + (1.0/1000000.0));
  const double cse101 = std::sqrt(((-cse100 + cse98)*(-cse100 + cse98)) + (1.0/1000000.0));
  const double cse102 = -slip_speed_threshold_mps;
  const double slip_speed_fl_mps = (0.25)*cse100 + (0.25)*cse101 + cse96 + (0.25)*cse98 + (0.5)*std::sqrt((((0.5)*cse100 + (0.5)*cse101 + cse102 + (0.5)*cse98)*((0.5)*cse100 + (0.5)*cse101 + cse102 + (0.5)*cse98)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse104 = contact_vx_fl_mps - tire_rolling_radius_m*wheel_speed_fl_radps;
  const double tire_defl_x_fl_m = x[24];
  const double tire_long_stiffness_npm = p[34];
  const double cse110 = tire_defl_x_fl_m*tire_long_stiffness_npm;
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_friction_coefficient = p[42];
  const double cse105 = Fz_fl_N*tire_friction_coefficient + 1.0;
  const double cse103 = (1.0/slip_speed_fl_mps);
  const double slip_x_fl = -cse103*cse104;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fl_mps = cse91*cse95 - cse93*cse94;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fl = -contact_vy_fl_mps*cse103;  // [1] lateral slip (~ -tan alpha)
  const double cse106 = (Fz_fl_N*Fz_fl_N);
  const double cse107 = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);
  const double tire_cornering_stiffness_per_load = p[41];
  const double cse108 = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);
  const double cse109 = std::sqrt(cse106*cse107*(slip_x_fl*slip_x_fl) + cse106*cse108*(slip_y_fl*slip_y_fl) + 1.0);
  const double friction_factor_fl = cse105*std::tanh(cse109/cse105)/cse109;  // [1] saturation of the linear force at mu F_z
  const double cse111 = Fz_fl_N*friction_factor_fl;
  const double cse112 = cse111*tire_slip_stiffness_per_load;
  const double tire_long_damping_nspm = p[36];
  const double tire_standstill_damping_nspm = p[38];
  const double tire_standstill_speed_mps = p[39];
  const double cse113 = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));
  const double cse114 = tire_standstill_damping_nspm/(cse113*((contact_vy_fl_mps*contact_vy_fl_mps) + cse97) + 1.0);
  const double cse115 = cse114 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fl_mps = (-cse104*cse112 - cse110*slip_speed_fl_mps)/(cse112 + cse115*slip_speed_fl_mps);  // [m/s]
  const double Fx_fl_N = cse110 + cse115*tire_defl_rate_x_fl_mps;  // [N] front left tire force along the wheel heading
  const double tire_defl_y_fl_m = x[28];
  const double tire_lat_stiffness_npm = p[35];
  const double cse116 = tire_defl_y_fl_m*tire_lat_stiffness_npm;
  const double cse117 = cse111*tire_cornering_stiffness_per_load;
  const double tire_lat_damping_nspm = p[37];
  const double cse118 = cse114 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fl_mps = (-contact_vy_fl_mps*cse117 - cse116*slip_speed_fl_mps)/(cse117 + cse118*slip_speed_fl_mps);  // [m/s]
  const double Fy_fl_N = cse116 + cse118*tire_defl_rate_y_fl_mps;  // [N] front left tire force to the wheel's left
  const double cse297 = Fx_fl_N*cse93 + Fy_fl_N*cse95;
  const double cse298 = Fx_fl_N*cse95 - Fy_fl_N*cse93;
  const double cse299 = Fz_fl_N*R_W_front_axle_22 + R_W_front_axle_02*cse298 + R_W_front_axle_12*cse297;
  const double wheel_height_rate_fr_mps = R_W_front_axle_22*(-cse73 + v_front_axle_5) + cse75 - s_pitch*(cse76 + cse78);  // [m/s]
  const double cse120 = tire_vertical_damping_nspm*wheel_height_rate_fr_mps;
  const double cse121 = tire_radius_m - wheel_height_fr_m;
  const double Fz_fr_N = -0.5*cse120 + (0.5)*cse121*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse120 + cse121*tire_vertical_stiffness_npm)*(-cse120 + cse121*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front right wheel load (lift-off at 0)
  const double cse126 = s_pitch*wheel_height_fr_m;
  const double cse128 = -cse126*v_front_axle_1 + cse127*v_front_axle_0 + v_front_axle_5;
  const double cse130 = cse126*v_front_axle_2 - cse129*v_front_axle_0 + v_front_axle_4;
  const double cse131 = -cse127*v_front_axle_2 + cse129*v_front_axle_1 + v_front_axle_slider_3;
  const double cse132 = R_W_front_axle_11*cse130 + R_W_front_axle_12*cse128 + R_W_front_axle_slider_10*cse131;
  const double tan_steer_fr = cse49/(cse48 + wheelbase_m);
  const double cse122 = (1.0/std::sqrt((tan_steer_fr*tan_steer_fr) + 1.0));
  const double cse123 = cse122*tan_steer_fr;
  const double cse124 = cse122*cse56 + cse123*cse57;
  const double cse125 = cse122*cse50 + cse123*cse52;
  const double heading_norm_fr = std::sqrt((cse124*cse124) + (cse125*cse125));
  const double cse133 = (1.0/heading_norm_fr);
  const double cse134 = cse124*cse133;
  const double cse135 = R_W_front_axle_01*cse130 + R_W_front_axle_02*cse128 + R_W_front_axle_slider_00*cse131;
  const double cse136 = cse125*cse133;
  const double contact_vx_fr_mps = cse132*cse134 + cse135*cse136;  // [m/s] contact point speed along the wheel
  const double cse137 = (contact_vx_fr_mps*contact_vx_fr_mps);
  const double cse138 = std::sqrt(cse137 + (1.0/1000000.0));
  const double wheel_speed_fr_radps = x[21];
  const double cse139 = (wheel_speed_fr_radps*wheel_speed_fr_radps);
  const double cse140 = tire_rolling_radius_m*std::sqrt(cse139 + (1.0/1000000.0));
  const double cse141 = std::sqrt(((cse138 - cse140)*(cse138 - cse140)) + (1.0/1000000.0));
  const double slip_speed_fr_mps = (0.25)*cse138 + (0.25)*cse140 + (0.25)*cse141 + cse96 + (0.5)*std::sqrt(((cse102 + (0.5)*cse138 + (0.5)*cse140 + (0.5)*cse141)*(cse102 + (0.5)*cse138 + (0.5)*cse140 + (0.5)*cse141)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse143 = contact_vx_fr_mps - tire_rolling_radius_m*wheel_speed_fr_radps;
  const double tire_defl_x_fr_m = x[25];
  const double cse147 = tire_defl_x_fr_m*tire_long_stiffness_npm;
  const double cse144 = Fz_fr_N*tire_friction_coefficient + 1.0;
  const double cse142 = (1.0/slip_speed_fr_mps);
  const double slip_x_fr = -cse142*cse143;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fr_mps = cse132*cse136 - cse134*cse135;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fr = -contact_vy_fr_mps*cse142;  // [1] lateral slip (~ -tan alpha)
  const double cse145 = (Fz_fr_N*Fz_fr_N);
  const double cse146 = std::sqrt(cse107*cse145*(slip_x_fr*slip_x_fr) + cse108*cse145*(slip_y_fr*slip_y_fr) + 1.0);
  const double friction_factor_fr = cse144*std::tanh(cse146/cse144)/cse146;  // [1] saturation of the linear force at mu F_z
  const double cse148 = Fz_fr_N*friction_factor_fr;
  const double cse149 = cse148*tire_slip_stiffness_per_load;
  const double cse150 = tire_standstill_damping_nspm/(cse113*((contact_vy_fr_mps*contact_vy_fr_mps) + cse137) + 1.0);
  const double cse151 = cse150 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fr_mps = (-cse143*cse149 - cse147*slip_speed_fr_mps)/(cse149 + cse151*slip_speed_fr_mps);  // [m/s]
  const double Fx_fr_N = cse147 + cse151*tire_defl_rate_x_fr_mps;  // [N] front right tire force along the wheel heading
  const double tire_defl_y_fr_m = x[29];
  const double cse152 = tire_defl_y_fr_m*tire_lat_stiffness_npm;
  const double cse153 = cse148*tire_cornering_stiffness_per_load;
  const double cse154 = cse150 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fr_mps = (-contact_vy_fr_mps*cse153 - cse152*slip_speed_fr_mps)/(cse153 + cse154*slip_speed_fr_mps);  // [m/s]
  const double Fy_fr_N = cse152 + cse154*tire_defl_rate_y_fr_mps;  // [N] front right tire force to the wheel's left
  const double cse300 = Fx_fr_N*cse134 + Fy_fr_N*cse136;
  const double cse301 = Fx_fr_N*cse136 - Fy_fr_N*cse134;
  const double cse302 = Fz_fr_N*R_W_front_axle_22 + R_W_front_axle_02*cse301 + R_W_front_axle_12*cse300;
  const double cse303 = Fz_fl_N*R_W_front_axle_21 + R_W_front_axle_01*cse298 + R_W_front_axle_11*cse297;
  const double cse304 = Fz_fr_N*R_W_front_axle_21 + R_W_front_axle_01*cse301 + R_W_front_axle_11*cse300;
  const double cse305 = -a_front_axle_4*cse70*front_axle_mass_kg - axle_izz_kgm2*cse295 + cse127*cse302 - cse129*cse304 + cse249*v_front_axle_0*v_front_axle_5 + cse254*cse295 + cse296*cse71*v_front_axle_2 + cse299*cse86 - cse303*cse88;
  const double f_front_axle_0 = -cse305;
  const double cse309 = front_axle_mass_kg*v_front_axle_5;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg - cse303 - cse304 - cse309*v_front_axle_0 + cse71*front_axle_mass_kg*v_front_axle_1*v_front_axle_2 + front_axle_mass_kg*v_front_axle_2*v_front_axle_slider_3;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - front_axle_roll_rate_radps*v_front_axle_4;
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg - cse256*(v_front_axle_1*v_front_axle_1) - cse296*v_front_axle_1 - cse299 - cse302 + cse70*front_axle_mass_kg*(v_front_axle_0*v_front_axle_0) + front_axle_mass_kg*v_front_axle_0*v_front_axle_4;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double rear_axle_heave_rate_mps = x[18];
  const double a_rear_axle_slider_4 = cse275 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_5 = cse276;
  const double rear_axle_roll_rate_radps = x[19];
  const double v_rear_axle_slider_4 = cse1*wz_B_radps + cse65*wx_B_radps + vy_B_mps;
  const double v_rear_axle_slider_5 = cse2*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + rear_axle_roll_rate_radps*v_rear_axle_5;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double R_W_rear_axle_slider_21 = cse59;
  const double R_W_rear_axle_slider_22 = cse60;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double track_rear_m = p[18];
  const double cse155 = (0.5)*track_rear_m;
  const double cse156 = R_W_rear_axle_21*cse155;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double p_W_rear_axle_slider_2 = -cse1*s_pitch + cse60*cse64 + z_W_m;
  const double cse159 = R_W_rear_axle_22*cse158 + p_W_rear_axle_slider_2;
  const double wheel_height_rl_m = cse156 + cse159;  // [m] rear left wheel centre above the road
  const double cse171 = -R_W_rear_axle_21*wheel_height_rl_m + cse155;
  const double cse173 = -R_W_rear_axle_22*wheel_height_rl_m - cse157;
  const double wheel_height_rr_m = -cse156 + cse159;  // [m] rear right wheel centre above the road
  const double cse202 = -R_W_rear_axle_21*wheel_height_rr_m - cse155;
  const double cse204 = -R_W_rear_axle_22*wheel_height_rr_m - cse157;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse277 = v_rear_axle_1*v_rear_axle_2;
  const double v_rear_axle_slider_3 = cse64*wy_B_radps + vx_B_mps;
  const double cse278 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse160 = cse155*v_rear_axle_0;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double cse161 = cse158*v_rear_axle_0;
  const double cse162 = R_W_rear_axle_21*(-cse161 + v_rear_axle_4);
  const double cse163 = cse155*v_rear_axle_2;
  const double cse164 = cse158*v_rear_axle_1;
  const double cse165 = cse164 + v_rear_axle_slider_3;
  const double wheel_height_rate_rl_mps = R_W_rear_axle_22*(cse160 + v_rear_axle_5) + cse162 - s_pitch*(-cse163 + cse165);  // [m/s]
  const double cse166 = tire_vertical_damping_nspm*wheel_height_rate_rl_mps;
  const double cse167 = tire_radius_m - wheel_height_rl_m;
  const double Fz_rl_N = -0.5*cse166 + (0.5)*cse167*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse166 + cse167*tire_vertical_stiffness_npm)*(-cse166 + cse167*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear left wheel load (lift-off at 0)
  const double R_W_rear_axle_slider_01 = cse52;
  const double R_W_rear_axle_slider_02 = cse55;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse57;
  const double R_W_rear_axle_slider_12 = cse58;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse50;
  const double cse170 = s_pitch*wheel_height_rl_m;
  const double cse172 = -cse170*v_rear_axle_1 + cse171*v_rear_axle_0 + v_rear_axle_5;
  const double cse174 = cse170*v_rear_axle_2 - cse173*v_rear_axle_0 + v_rear_axle_4;
  const double cse175 = -cse171*v_rear_axle_2 + cse173*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse176 = R_W_rear_axle_01*cse174 + R_W_rear_axle_02*cse172 + R_W_rear_axle_slider_00*cse175;
  const double cse168 = (c_pitch*c_pitch);
  const double cse169 = std::sqrt((c_yaw*c_yaw)*cse168 + cse168*(s_yaw*s_yaw));
  const double heading_norm_rl = cse169;
  const double cse177 = (1.0/heading_norm_rl);
  const double cse178 = cse177*cse50;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_slider_10 = cse56;
  const double cse179 = R_W_rear_axle_11*cse174 + R_W_rear_axle_12*cse172 + R_W_rear_axle_slider_10*cse175;
  const double cse180 = cse177*cse56;
  const double contact_vx_rl_mps = cse176*cse178 + cse179*cse180;  // [m/s] contact point speed along the wheel
  const double cse181 = (contact_vx_rl_mps*contact_vx_rl_mps);
  const double cse182 = std::sqrt(cse181 + (1.0/1000000.0));
  const double wheel_speed_rl_radps = x[22];
  const double cse183 = (wheel_speed_rl_radps*wheel_speed_rl_radps);
  const double cse184 = tire_rolling_radius_m*std::sqrt(cse183 + (1.0/1000000.0));
  const double cse185 = std::sqrt(((cse182 - cse184)*(cse182 - cse184)) + (1.0/1000000.0));
  const double slip_speed_rl_mps = (0.25)*cse182 + (0.25)*cse184 + (0.25)*cse185 + cse96 + (0.5)*std::sqrt(((cse102 + (0.5)*cse182 + (0.5)*cse184 + (0.5)*cse185)*(cse102 + (0.5)*cse182 + (0.5)*cse184 + (0.5)*cse185)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse187 = contact_vx_rl_mps - tire_rolling_radius_m*wheel_speed_rl_radps;
  const double tire_defl_x_rl_m = x[26];
  const double cse191 = tire_defl_x_rl_m*tire_long_stiffness_npm;
  const double cse188 = Fz_rl_N*tire_friction_coefficient + 1.0;
  const double cse186 = (1.0/slip_speed_rl_mps);
  const double slip_x_rl = -cse186*cse187;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rl_mps = -cse176*cse180 + cse178*cse179;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rl = -contact_vy_rl_mps*cse186;  // [1] lateral slip (~ -tan alpha)
  const double cse189 = (Fz_rl_N*Fz_rl_N);
  const double cse190 = std::sqrt(cse107*cse189*(slip_x_rl*slip_x_rl) + cse108*cse189*(slip_y_rl*slip_y_rl) + 1.0);
  const double friction_factor_rl = cse188*std::tanh(cse190/cse188)/cse190;  // [1] saturation of the linear force at mu F_z
  const double cse192 = Fz_rl_N*friction_factor_rl;
  const double cse193 = cse192*tire_slip_stiffness_per_load;
  const double cse194 = tire_standstill_damping_nspm/(cse113*((contact_vy_rl_mps*contact_vy_rl_mps) + cse181) + 1.0);
  const double cse195 = cse194 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rl_mps = (-cse187*cse193 - cse191*slip_speed_rl_mps)/(cse193 + cse195*slip_speed_rl_mps);  // [m/s]
  const double Fx_rl_N = cse191 + cse195*tire_defl_rate_x_rl_mps;  // [N] rear left tire force along the wheel heading
  const double tire_defl_y_rl_m = x[30];
  const double cse196 = tire_defl_y_rl_m*tire_lat_stiffness_npm;
  const double cse197 = cse192*tire_cornering_stiffness_per_load;
  const double cse198 = cse194 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rl_mps = (-contact_vy_rl_mps*cse197 - cse196*slip_speed_rl_mps)/(cse197 + cse198*slip_speed_rl_mps);  // [m/s]
  const double Fy_rl_N = cse196 + cse198*tire_defl_rate_y_rl_mps;  // [N] rear left tire force to the wheel's left
  const double cse279 = Fx_rl_N*cse180 + Fy_rl_N*cse178;
  const double cse280 = Fx_rl_N*cse178 - Fy_rl_N*cse180;
  const double cse281 = Fz_rl_N*R_W_rear_axle_22 + R_W_rear_axle_02*cse280 + R_W_rear_axle_12*cse279;
  const double wheel_height_rate_rr_mps = R_W_rear_axle_22*(-cse160 + v_rear_axle_5) + cse162 - s_pitch*(cse163 + cse165);  // [m/s]
  const double cse199 = tire_vertical_damping_nspm*wheel_height_rate_rr_mps;
  const double cse200 = tire_radius_m - wheel_height_rr_m;
  const double Fz_rr_N = -0.5*cse199 + (0.5)*cse200*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse199 + cse200*tire_vertical_stiffness_npm)*(-cse199 + cse200*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear right wheel load (lift-off at 0)
  const double cse201 = s_pitch*wheel_height_rr_m;
  const double cse203 = -cse201*v_rear_axle_1 + cse202*v_rear_axle_0 + v_rear_axle_5;
  const double cse205 = cse201*v_rear_axle_2 - cse204*v_rear_axle_0 + v_rear_axle_4;
  const double cse206 = -cse202*v_rear_axle_2 + cse204*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse207 = R_W_rear_axle_01*cse205 + R_W_rear_axle_02*cse203 + R_W_rear_axle_slider_00*cse206;
  const double heading_norm_rr = cse169;
  const double cse208 = (1.0/heading_norm_rr);
  const double cse209 = cse208*cse50;
  const double cse210 = R_W_rear_axle_11*cse205 + R_W_rear_axle_12*cse203 + R_W_rear_axle_slider_10*cse206;
  const double cse211 = cse208*cse56;
  const double contact_vx_rr_mps = cse207*cse209 + cse210*cse211;  // [m/s] contact point speed along the wheel
  const double cse212 = (contact_vx_rr_mps*contact_vx_rr_mps);
  const double cse213 = std::sqrt(cse212 + (1.0/1000000.0));
  const double wheel_speed_rr_radps = x[23];
  const double cse214 = (wheel_speed_rr_radps*wheel_speed_rr_radps);
  const double cse215 = tire_rolling_radius_m*std::sqrt(cse214 + (1.0/1000000.0));
  const double cse216 = std::sqrt(((cse213 - cse215)*(cse213 - cse215)) + (1.0/1000000.0));
  const double slip_speed_rr_mps = (0.25)*cse213 + (0.25)*cse215 + (0.25)*cse216 + cse96 + (0.5)*std::sqrt(((cse102 + (0.5)*cse213 + (0.5)*cse215 + (0.5)*cse216)*(cse102 + (0.5)*cse213 + (0.5)*cse215 + (0.5)*cse216)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse218 = contact_vx_rr_mps - tire_rolling_radius_m*wheel_speed_rr_radps;
  const double tire_defl_x_rr_m = x[27];
  const double cse222 = tire_defl_x_rr_m*tire_long_stiffness_npm;
  const double cse219 = Fz_rr_N*tire_friction_coefficient + 1.0;
  const double cse217 = (1.0/slip_speed_rr_mps);
  const double slip_x_rr = -cse217*cse218;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rr_mps = -cse207*cse211 + cse209*cse210;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rr = -contact_vy_rr_mps*cse217;  // [1] lateral slip (~ -tan alpha)
  const double cse220 = (Fz_rr_N*Fz_rr_N);
  const double cse221 = std::sqrt(cse107*cse220*(slip_x_rr*slip_x_rr) + cse108*cse220*(slip_y_rr*slip_y_rr) + 1.0);
  const double friction_factor_rr = cse219*std::tanh(cse221/cse219)/cse221;  // [1] saturation of the linear force at mu F_z
  const double cse223 = Fz_rr_N*friction_factor_rr;
  const double cse224 = cse223*tire_slip_stiffness_per_load;
  const double cse225 = tire_standstill_damping_nspm/(cse113*((contact_vy_rr_mps*contact_vy_rr_mps) + cse212) + 1.0);
  const double cse226 = cse225 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rr_mps = (-cse218*cse224 - cse222*slip_speed_rr_mps)/(cse224 + cse226*slip_speed_rr_mps);  // [m/s]
  const double Fx_rr_N = cse222 + cse226*tire_defl_rate_x_rr_mps;  // [N] rear right tire force along the wheel heading
  const double tire_defl_y_rr_m = x[31];
  const double cse227 = tire_defl_y_rr_m*tire_lat_stiffness_npm;
  const double cse228 = cse223*tire_cornering_stiffness_per_load;
  const double cse229 = cse225 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rr_mps = (-contact_vy_rr_mps*cse228 - cse227*slip_speed_rr_mps)/(cse228 + cse229*slip_speed_rr_mps);  // [m/s]
  const double Fy_rr_N = cse227 + cse229*tire_defl_rate_y_rr_mps;  // [N] rear right tire force to the wheel's left
  const double cse282 = Fx_rr_N*cse211 + Fy_rr_N*cse209;
  const double cse283 = Fx_rr_N*cse209 - Fy_rr_N*cse211;
  const double cse284 = Fz_rr_N*R_W_rear_axle_22 + R_W_rear_axle_02*cse283 + R_W_rear_axle_12*cse282;
  const double cse285 = Fz_rl_N*R_W_rear_axle_21 + R_W_rear_axle_01*cse280 + R_W_rear_axle_11*cse279;
  const double cse286 = Fz_rr_N*R_W_rear_axle_21 + R_W_rear_axle_01*cse283 + R_W_rear_axle_11*cse282;
  const double cse287 = -a_rear_axle_4*cse157*rear_axle_mass_kg - axle_izz_kgm2*cse277 + cse158*cse278*v_rear_axle_2 + cse171*cse281 - cse173*cse285 + cse202*cse284 - cse204*cse286 + cse231*v_rear_axle_0*v_rear_axle_5 + cse236*cse277;
  const double f_rear_axle_0 = -cse287;
  const double cse291 = rear_axle_mass_kg*v_rear_axle_5;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse158*rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_2 - cse285 - cse286 - cse291*v_rear_axle_0 + rear_axle_mass_kg*v_rear_axle_2*v_rear_axle_slider_3;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - rear_axle_roll_rate_radps*v_rear_axle_4;
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg + cse157*rear_axle_mass_kg*(v_rear_axle_0*v_rear_axle_0) - cse238*(v_rear_axle_1*v_rear_axle_1) - cse278*v_rear_axle_1 - cse281 - cse284 + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double base_force_x_C_N = u[9];
  const double base_moment_y_C_Nm = u[13];
  const double a_front_axle_1 = front_axle_roll_rate_radps*v_front_axle_2;
  const double cse271 = cse270*s_pitch;
  const double cse273 = cse272*cse56;
  const double cse274 = cse268*cse50 - cse271 - cse273;
  const double a_front_axle_slider_3 = cse274 + front_axle_heave_rate_mps*wy_B_radps;
  const double cse306 = v_front_axle_0*v_front_axle_2;
  const double cse307 = front_axle_mass_kg*v_front_axle_4;
  const double cse308 = cse307*v_front_axle_2;
  const double cse310 = -Fz_fl_N*s_pitch + R_W_front_axle_slider_00*cse298 + R_W_front_axle_slider_10*cse297;
  const double cse311 = -Fz_fr_N*s_pitch + R_W_front_axle_slider_00*cse301 + R_W_front_axle_slider_10*cse300;
  const double f_front_axle_3 = a_front_axle_1*cse71*front_axle_mass_kg + a_front_axle_slider_3*front_axle_mass_kg - cse249*cse306 - cse308 - cse310 - cse311 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5;
  const double f_front_axle_1 = a_front_axle_1*cse254 + a_front_axle_slider_3*cse71*front_axle_mass_kg - axle_izz_kgm2*cse306 + cse126*cse302 - cse129*cse311 + cse248*cse306 + cse299*cse85 + cse308*cse70 + cse309*cse77 - cse310*cse88;
  const double a_front_axle_2 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 - cse126*cse304 + cse127*cse311 - cse303*cse85 + cse310*cse86 + v_front_axle_0*(-cse248*v_front_axle_1 + cse296*cse70) + v_front_axle_1*(cse254*v_front_axle_0 - cse307*cse71) + v_front_axle_4*(-cse249*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse307 + cse74*front_axle_mass_kg);
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse312 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse312;
  const double a_rear_axle_1 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_slider_3 = cse274 + rear_axle_heave_rate_mps*wy_B_radps;
  const double cse288 = v_rear_axle_0*v_rear_axle_2;
  const double cse289 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse290 = cse289*v_rear_axle_2;
  const double cse292 = -Fz_rl_N*s_pitch + R_W_rear_axle_slider_00*cse280 + R_W_rear_axle_slider_10*cse279;
  const double cse293 = -Fz_rr_N*s_pitch + R_W_rear_axle_slider_00*cse283 + R_W_rear_axle_slider_10*cse282;
  const double f_rear_axle_3 = a_rear_axle_1*cse158*rear_axle_mass_kg + a_rear_axle_slider_3*rear_axle_mass_kg - cse231*cse288 - cse290 - cse292 - cse293 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5;
  const double f_rear_axle_1 = a_rear_axle_1*cse236 + a_rear_axle_slider_3*cse158*rear_axle_mass_kg - axle_izz_kgm2*cse288 + cse157*cse290 + cse164*cse291 + cse170*cse281 - cse173*cse292 + cse201*cse284 - cse204*cse293 + cse230*cse288;
  const double a_rear_axle_2 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 - cse170*cse285 + cse171*cse292 - cse201*cse286 + cse202*cse293 + v_rear_axle_0*(cse157*cse278 - cse230*v_rear_axle_1) + v_rear_axle_1*(-cse158*cse289 + cse236*v_rear_axle_0) + v_rear_axle_4*(-cse231*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(cse161*rear_axle_mass_kg - cse289);
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse294 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse294;
  const double slew_bearing_x_m = p[53];
  const double base_moment_z_C_Nm = u[14];
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double bump_stop_rate_npm2 = p[27];
  const double damper_compression_degression_spm = p[24];
  const double damper_compression_nspm = p[23];
  const double damper_expansion_degression_spm = p[26];
  const double damper_expansion_nspm = p[25];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_quadratic_npm2 = p[22];
  const double travel_rebound_m = p[29];
  const double spring_track_m = p[19];
  const double cse8 = s_front_axle_roll*spring_track_m;
  const double cse9 = (0.5)*cse8;
  const double cse10 = cse9 + front_axle_heave_m;
  const double front_spring_static_N = cse4*cse5;  // [N] static load of one spring
  const double cse7 = 4.0*spring_rate_quadratic_npm2;
  const double front_spring_preload_m = 2.0*front_spring_static_N/(spring_rate_front_npm + std::sqrt(cse7*front_spring_static_N + (spring_rate_front_npm*spring_rate_front_npm)));  // [m] static spring compression at the design position
  const double cse11 = cse10 + front_spring_preload_m;
  const double travel_compression_m = p[28];
  const double cse12 = -travel_compression_m;
  const double cse13 = -0.5*travel_compression_m;
  const double cse14 = (0.5)*front_axle_heave_m;
  const double cse15 = (0.25)*cse8;
  const double cse16 = cse14 + cse15;
  const double cse17 = (0.5)*travel_rebound_m;
  const double cse18 = (0.5)*spring_track_m;
  const double cse19 = c_front_axle_roll*cse18;
  const double cse20 = cse19*front_axle_roll_rate_radps;
  const double cse21 = cse20 + front_axle_heave_rate_mps;
  const double cse22 = std::sqrt((cse21*cse21) + (1.0/1000000.0));
  const double cse23 = (0.5)*cse21/cse22;
  const double front_spring_left_N = bump_stop_rate_npm2*((cse13 + cse16 + (0.5)*std::sqrt(((cse10 + cse12)*(cse10 + cse12)) + (1.0/1000000.0)))*(cse13 + cse16 + (0.5)*std::sqrt(((cse10 + cse12)*(cse10 + cse12)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse16 - cse17 + (0.5)*std::sqrt(((-cse10 - travel_rebound_m)*(-cse10 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse16 - cse17 + (0.5)*std::sqrt(((-cse10 - travel_rebound_m)*(-cse10 - travel_rebound_m)) + (1.0/1000000.0)))) + cse11*spring_rate_front_npm + cse11*spring_rate_quadratic_npm2*std::sqrt((cse11*cse11) + (1.0/100000000.0)) + cse21*(damper_compression_nspm*(cse23 + 0.5)/(cse22*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse23)/(cse22*damper_expansion_degression_spm + 1.0));  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse24 = -cse9 + front_axle_heave_m;
  const double cse25 = cse24 + front_spring_preload_m;
  const double cse26 = cse14 - cse15;
  const double cse27 = -cse20 + front_axle_heave_rate_mps;
  const double cse28 = std::sqrt((cse27*cse27) + (1.0/1000000.0));
  const double cse29 = (0.5)*cse27/cse28;
  const double front_spring_right_N = bump_stop_rate_npm2*((cse13 + cse26 + (0.5)*std::sqrt(((-cse9 + front_axle_heave_m - travel_compression_m)*(-cse9 + front_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))*(cse13 + cse26 + (0.5)*std::sqrt(((-cse9 + front_axle_heave_m - travel_compression_m)*(-cse9 + front_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse17 - cse26 + (0.5)*std::sqrt(((-cse24 - travel_rebound_m)*(-cse24 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse17 - cse26 + (0.5)*std::sqrt(((-cse24 - travel_rebound_m)*(-cse24 - travel_rebound_m)) + (1.0/1000000.0)))) + cse25*spring_rate_front_npm + cse25*spring_rate_quadratic_npm2*std::sqrt((cse25*cse25) + (1.0/100000000.0)) + cse27*(damper_compression_nspm*(cse29 + 0.5)/(cse28*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse29)/(cse28*damper_expansion_degression_spm + 1.0));  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rate_rear_npm = p[21];
  const double cse30 = s_rear_axle_roll*spring_track_m;
  const double cse31 = (0.5)*cse30;
  const double cse32 = cse31 + rear_axle_heave_m;
  const double rear_spring_static_N = cse5*cse6;  // [N] static load of one spring
  const double rear_spring_preload_m = 2.0*rear_spring_static_N/(spring_rate_rear_npm + std::sqrt(cse7*rear_spring_static_N + (spring_rate_rear_npm*spring_rate_rear_npm)));  // [m] static spring compression at the design position
  const double cse33 = cse32 + rear_spring_preload_m;
  const double cse34 = (0.5)*rear_axle_heave_m;
  const double cse35 = (0.25)*cse30;
  const double cse36 = cse34 + cse35;
  const double cse37 = c_rear_axle_roll*cse18;
  const double cse38 = cse37*rear_axle_roll_rate_radps;
  const double cse39 = cse38 + rear_axle_heave_rate_mps;
  const double cse40 = std::sqrt((cse39*cse39) + (1.0/1000000.0));
  const double cse41 = (0.5)*cse39/cse40;
  const double rear_spring_left_N = bump_stop_rate_npm2*((cse13 + cse36 + (0.5)*std::sqrt(((cse12 + cse32)*(cse12 + cse32)) + (1.0/1000000.0)))*(cse13 + cse36 + (0.5)*std::sqrt(((cse12 + cse32)*(cse12 + cse32)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse17 - cse36 + (0.5)*std::sqrt(((-cse32 - travel_rebound_m)*(-cse32 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse17 - cse36 + (0.5)*std::sqrt(((-cse32 - travel_rebound_m)*(-cse32 - travel_rebound_m)) + (1.0/1000000.0)))) + cse33*spring_rate_quadratic_npm2*std::sqrt((cse33*cse33) + (1.0/100000000.0)) + cse33*spring_rate_rear_npm + cse39*(damper_compression_nspm*(cse41 + 0.5)/(cse40*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse41)/(cse40*damper_expansion_degression_spm + 1.0));  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse42 = -cse31 + rear_axle_heave_m;
  const double cse43 = cse42 + rear_spring_preload_m;
  const double cse44 = cse34 - cse35;
  const double cse45 = -cse38 + rear_axle_heave_rate_mps;
  const double cse46 = std::sqrt((cse45*cse45) + (1.0/1000000.0));
  const double cse47 = (0.5)*cse45/cse46;
  const double rear_spring_right_N = bump_stop_rate_npm2*((cse13 + cse44 + (0.5)*std::sqrt(((-cse31 + rear_axle_heave_m - travel_compression_m)*(-cse31 + rear_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))*(cse13 + cse44 + (0.5)*std::sqrt(((-cse31 + rear_axle_heave_m - travel_compression_m)*(-cse31 + rear_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse17 - cse44 + (0.5)*std::sqrt(((-cse42 - travel_rebound_m)*(-cse42 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse17 - cse44 + (0.5)*std::sqrt(((-cse42 - travel_rebound_m)*(-cse42 - travel_rebound_m)) + (1.0/1000000.0)))) + cse43*spring_rate_quadratic_npm2*std::sqrt((cse43*cse43) + (1.0/100000000.0)) + cse43*spring_rate_rear_npm + cse45*(damper_compression_nspm*(cse47 + 0.5)/(cse46*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse47)/(cse46*damper_expansion_degression_spm + 1.0));  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse313 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
  const double brake_bristle_fl_rad = x[32];
  const double brake_presliding_angle_rad = p[46];
  const double cse119 = (1.0/brake_presliding_angle_rad);
  const double brake_bristle_rate_fl_radps = -brake_bristle_fl_rad*cse119*std::sqrt(cse99 + (1.0/10000000000.0)) + wheel_speed_fl_radps;  // [rad/s]
  const double brake_damping_time_s = p[47];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double brake_acting_torque_fl_Nm = cse119*(brake_bristle_fl_rad + brake_bristle_rate_fl_radps*brake_damping_time_s)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));  // [N m] front left brake torque (against positive spin)
  const double drive_torque_fl_Nm = u[1];
  const double tire_rolling_resistance = p[43];
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse314 = (1.0/wheel_spin_inertia_kgm2);
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rate_fr_radps = -brake_bristle_fr_rad*cse119*std::sqrt(cse139 + (1.0/10000000000.0)) + wheel_speed_fr_radps;  // [rad/s]
  const double brake_torque_fr_Nm = u[6];
  const double brake_acting_torque_fr_Nm = cse119*(brake_bristle_fr_rad + brake_bristle_rate_fr_radps*brake_damping_time_s)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));  // [N m] front right brake torque (against positive spin)
  const double drive_torque_fr_Nm = u[2];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rate_rl_radps = -brake_bristle_rl_rad*cse119*std::sqrt(cse183 + (1.0/10000000000.0)) + wheel_speed_rl_radps;  // [rad/s]
  const double brake_torque_rl_Nm = u[7];
  const double brake_acting_torque_rl_Nm = cse119*(brake_bristle_rate_rl_radps*brake_damping_time_s + brake_bristle_rl_rad)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));  // [N m] rear left brake torque (against positive spin)
  const double drive_torque_rl_Nm = u[3];
  const double brake_bristle_rr_rad = x[35];
  const double brake_bristle_rate_rr_radps = -brake_bristle_rr_rad*cse119*std::sqrt(cse214 + (1.0/10000000000.0)) + wheel_speed_rr_radps;  // [rad/s]
  const double brake_torque_rr_Nm = u[8];
  const double brake_acting_torque_rr_Nm = cse119*(brake_bristle_rate_rr_radps*brake_damping_time_s + brake_bristle_rr_rad)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));  // [N m] rear right brake torque (against positive spin)
  const double drive_torque_rr_Nm = u[4];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_ratio = p[49];
  const double steering_time_constant_s = p[50];
  const double steering_wheel_angle_rad = u[0];
  // LDL^T solve of the 10 x 10 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ic_front_axle_slider_in_parent_00 + Ic_rear_axle_slider_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ic_front_axle_slider_in_parent_10 + Ic_rear_axle_slider_in_parent_10;
  double mm1_1 = Ic_front_axle_slider_in_parent_11 + Ic_rear_axle_slider_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ic_front_axle_slider_in_parent_20 + Ic_rear_axle_slider_in_parent_20;
  double mm2_1 = Ic_front_axle_slider_in_parent_21 + Ic_rear_axle_slider_in_parent_21;
  double mm2_2 = Ic_front_axle_slider_in_parent_22 + Ic_rear_axle_slider_in_parent_22 + chassis_izz_kgm2;
  double mm3_1 = Ic_front_axle_slider_in_parent_31 + Ic_rear_axle_slider_in_parent_31;
  double mm3_2 = Ic_front_axle_in_parent_32 + Ic_rear_axle_in_parent_32;
  double mm3_3 = chassis_mass_kg + front_axle_mass_kg + rear_axle_mass_kg;
  double mm4_0 = Ic_front_axle_slider_in_parent_40 + Ic_rear_axle_slider_in_parent_40;
  double mm4_2 = Ic_front_axle_slider_in_parent_42 + Ic_rear_axle_slider_in_parent_42;
  double mm4_4 = Ic_front_axle_in_parent_44 + Ic_rear_axle_in_parent_44 + chassis_mass_kg;
  double mm5_0 = Ic_front_axle_in_parent_50 + Ic_rear_axle_in_parent_50;
  double mm5_1 = Ic_front_axle_slider_in_parent_51 + Ic_rear_axle_slider_in_parent_51;
  double mm5_5 = Ic_front_axle_in_parent_55 + Ic_rear_axle_in_parent_55 + chassis_mass_kg;
  double mm6_0 = Ic_front_axle_in_parent_05;
  double mm6_1 = cse265;
  double mm6_5 = Ic_front_axle_in_parent_55;
  double mm6_6 = Ic_front_axle_in_parent_55;
  double mm7_0 = cse248 + cse250*cse63;
  double mm7_1 = -cog_to_front_axle_m*cse251;
  double mm7_2 = cog_to_front_axle_m*cse250;
  double mm7_4 = cse250;
  double mm7_5 = cse251;
  double mm7_6 = cse251;
  double mm7_7 = cse248;
  double mm8_0 = Ic_rear_axle_in_parent_05;
  double mm8_1 = cse246;
  double mm8_5 = Ic_rear_axle_in_parent_55;
  double mm8_8 = Ic_rear_axle_in_parent_55;
  double mm9_0 = cse230 + cse232*cse65;
  double mm9_1 = cse2*cse233;
  double mm9_2 = cse1*cse232;
  double mm9_4 = cse232;
  double mm9_5 = cse233;
  double mm9_8 = cse233;
  double mm9_9 = cse230;
  double acc0 = -base_force_y_C_N*slew_bearing_z_m + base_force_z_C_N*slew_bearing_y_m + base_moment_x_C_Nm + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse63*f_front_axle_slider_4 - cse65*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0;
  double acc1 = base_force_x_C_N*slew_bearing_z_m - base_force_z_C_N*slew_bearing_x_m + base_moment_y_C_Nm - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse2*f_rear_axle_slider_5 - cse62*f_front_axle_3 - cse64*f_rear_axle_3 - f_front_axle_slider_1 - f_rear_axle_slider_1;
  double acc2 = -base_force_x_C_N*slew_bearing_y_m + base_force_y_C_N*slew_bearing_x_m + base_moment_z_C_Nm + chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - cse1*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2;
  double acc3 = base_force_x_C_N + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*vz_B_mps*wy_B_radps - chassis_mass_kg*(c_pitch*c_yaw*cse267*gravity_mps2 - cse271 - cse273) - f_front_axle_3 - f_rear_axle_3;
  double acc4 = base_force_y_C_N - chassis_mass_kg*cse275 - chassis_mass_kg*vx_B_mps*wz_B_radps + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4;
  double acc5 = base_force_z_C_N - chassis_mass_kg*cse276 + chassis_mass_kg*vx_B_mps*wy_B_radps - chassis_mass_kg*vy_B_mps*wx_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5;
  double acc6 = -cse312 - front_spring_left_N - front_spring_right_N;
  double acc7 = -cse19*front_spring_left_N + cse19*front_spring_right_N + cse305;
  double acc8 = -cse294 - rear_spring_left_N - rear_spring_right_N;
  double acc9 = cse287 - cse37*rear_spring_left_N + cse37*rear_spring_right_N;
  const double inv_d9 = 1.0 / mm9_9;
  const double l8_9 = mm9_8 * inv_d9;
  const double l5_9 = mm9_5 * inv_d9;
  const double l4_9 = mm9_4 * inv_d9;
  const double l2_9 = mm9_2 * inv_d9;
  const double l1_9 = mm9_1 * inv_d9;
  const double l0_9 = mm9_0 * inv_d9;
  mm8_8 -= l8_9 * mm9_8;
  mm8_5 -= l5_9 * mm9_8;
  mm5_5 -= l5_9 * mm9_5;
  double mm8_4 = -(l4_9 * mm9_8);  // fill-in
  double mm5_4 = -(l4_9 * mm9_5);  // fill-in
  mm4_4 -= l4_9 * mm9_4;
  double mm8_2 = -(l2_9 * mm9_8);  // fill-in
  double mm5_2 = -(l2_9 * mm9_5);  // fill-in
  mm4_2 -= l2_9 * mm9_4;
  mm2_2 -= l2_9 * mm9_2;
  mm8_1 -= l1_9 * mm9_8;
  mm5_1 -= l1_9 * mm9_5;
  double mm4_1 = -(l1_9 * mm9_4);  // fill-in
  mm2_1 -= l1_9 * mm9_2;
  mm1_1 -= l1_9 * mm9_1;
  mm8_0 -= l0_9 * mm9_8;
  mm5_0 -= l0_9 * mm9_5;
  mm4_0 -= l0_9 * mm9_4;
  mm2_0 -= l0_9 * mm9_2;
  mm1_0 -= l0_9 * mm9_1;
  mm0_0 -= l0_9 * mm9_0;
  const double inv_d8 = 1.0 / mm8_8;
  const double l5_8 = mm8_5 * inv_d8;
  const double l4_8 = mm8_4 * inv_d8;
  const double l2_8 = mm8_2 * inv_d8;
  const double l1_8 = mm8_1 * inv_d8;
  const double l0_8 = mm8_0 * inv_d8;
  mm5_5 -= l5_8 * mm8_5;
  mm5_4 -= l4_8 * mm8_5;
  mm4_4 -= l4_8 * mm8_4;
  mm5_2 -= l2_8 * mm8_5;
  mm4_2 -= l2_8 * mm8_4;
  mm2_2 -= l2_8 * mm8_2;
  mm5_1 -= l1_8 * mm8_5;
  mm4_1 -= l1_8 * mm8_4;
  mm2_1 -= l1_8 * mm8_2;
  mm1_1 -= l1_8 * mm8_1;
  mm5_0 -= l0_8 * mm8_5;
  mm4_0 -= l0_8 * mm8_4;
  mm2_0 -= l0_8 * mm8_2;
  mm1_0 -= l0_8 * mm8_1;
  mm0_0 -= l0_8 * mm8_0;
  const double inv_d7 = 1.0 / mm7_7;
  const double l6_7 = mm7_6 * inv_d7;
  const double l5_7 = mm7_5 * inv_d7;
  const double l4_7 = mm7_4 * inv_d7;
  const double l2_7 = mm7_2 * inv_d7;
  const double l1_7 = mm7_1 * inv_d7;
  const double l0_7 = mm7_0 * inv_d7;
  mm6_6 -= l6_7 * mm7_6;
  mm6_5 -= l5_7 * mm7_6;
  mm5_5 -= l5_7 * mm7_5;
  double mm6_4 = -(l4_7 * mm7_6);  // fill-in
  mm5_4 -= l4_7 * mm7_5;
  mm4_4 -= l4_7 * mm7_4;
  double mm6_2 = -(l2_7 * mm7_6);  // fill-in
  mm5_2 -= l2_7 * mm7_5;
  mm4_2 -= l2_7 * mm7_4;
  mm2_2 -= l2_7 * mm7_2;
  mm6_1 -= l1_7 * mm7_6;
  mm5_1 -= l1_7 * mm7_5;
  mm4_1 -= l1_7 * mm7_4;
  mm2_1 -= l1_7 * mm7_2;
  mm1_1 -= l1_7 * mm7_1;
  mm6_0 -= l0_7 * mm7_6;
  mm5_0 -= l0_7 * mm7_5;
  mm4_0 -= l0_7 * mm7_4;
  mm2_0 -= l0_7 * mm7_2;
  mm1_0 -= l0_7 * mm7_1;
  mm0_0 -= l0_7 * mm7_0;
  const double inv_d6 = 1.0 / mm6_6;
  const double l5_6 = mm6_5 * inv_d6;
  const double l4_6 = mm6_4 * inv_d6;
  const double l2_6 = mm6_2 * inv_d6;
  const double l1_6 = mm6_1 * inv_d6;
  const double l0_6 = mm6_0 * inv_d6;
  mm5_5 -= l5_6 * mm6_5;
  mm5_4 -= l4_6 * mm6_5;
  mm4_4 -= l4_6 * mm6_4;
  mm5_2 -= l2_6 * mm6_5;
  mm4_2 -= l2_6 * mm6_4;
  mm2_2 -= l2_6 * mm6_2;
  mm5_1 -= l1_6 * mm6_5;
  mm4_1 -= l1_6 * mm6_4;
  mm2_1 -= l1_6 * mm6_2;
  mm1_1 -= l1_6 * mm6_1;
  mm5_0 -= l0_6 * mm6_5;
  mm4_0 -= l0_6 * mm6_4;
  mm2_0 -= l0_6 * mm6_2;
  mm1_0 -= l0_6 * mm6_1;
  mm0_0 -= l0_6 * mm6_0;
  const double inv_d5 = 1.0 / mm5_5;
  const double l4_5 = mm5_4 * inv_d5;
  const double l2_5 = mm5_2 * inv_d5;
  const double l1_5 = mm5_1 * inv_d5;
  const double l0_5 = mm5_0 * inv_d5;
  mm4_4 -= l4_5 * mm5_4;
  mm4_2 -= l2_5 * mm5_4;
  mm2_2 -= l2_5 * mm5_2;
  mm4_1 -= l1_5 * mm5_4;
  mm2_1 -= l1_5 * mm5_2;
  mm1_1 -= l1_5 * mm5_1;
  mm4_0 -= l0_5 * mm5_4;
  mm2_0 -= l0_5 * mm5_2;
  mm1_0 -= l0_5 * mm5_1;
  mm0_0 -= l0_5 * mm5_0;
  const double inv_d4 = 1.0 / mm4_4;
  const double l2_4 = mm4_2 * inv_d4;
  const double l1_4 = mm4_1 * inv_d4;
  const double l0_4 = mm4_0 * inv_d4;
  mm2_2 -= l2_4 * mm4_2;
  mm2_1 -= l1_4 * mm4_2;
  mm1_1 -= l1_4 * mm4_1;
  mm2_0 -= l0_4 * mm4_2;
  mm1_0 -= l0_4 * mm4_1;
  mm0_0 -= l0_4 * mm4_0;
  const double inv_d3 = 1.0 / mm3_3;
  const double l2_3 = mm3_2 * inv_d3;
  const double l1_3 = mm3_1 * inv_d3;
  mm2_2 -= l2_3 * mm3_2;
  mm2_1 -= l1_3 * mm3_2;
  mm1_1 -= l1_3 * mm3_1;
  const double inv_d2 = 1.0 / mm2_2;
  const double l1_2 = mm2_1 * inv_d2;
  const double l0_2 = mm2_0 * inv_d2;
  mm1_1 -= l1_2 * mm2_1;
  mm1_0 -= l0_2 * mm2_1;
  mm0_0 -= l0_2 * mm2_0;
  const double inv_d1 = 1.0 / mm1_1;
  const double l0_1 = mm1_0 * inv_d1;
  mm0_0 -= l0_1 * mm1_0;
  const double inv_d0 = 1.0 / mm0_0;
  acc8 -= l8_9 * acc9;
  acc5 -= l5_9 * acc9;
  acc4 -= l4_9 * acc9;
  acc2 -= l2_9 * acc9;
  acc1 -= l1_9 * acc9;
  acc0 -= l0_9 * acc9;
  acc5 -= l5_8 * acc8;
  acc4 -= l4_8 * acc8;
  acc2 -= l2_8 * acc8;
  acc1 -= l1_8 * acc8;
  acc0 -= l0_8 * acc8;
  acc6 -= l6_7 * acc7;
  acc5 -= l5_7 * acc7;
  acc4 -= l4_7 * acc7;
  acc2 -= l2_7 * acc7;
  acc1 -= l1_7 * acc7;
  acc0 -= l0_7 * acc7;
  acc5 -= l5_6 * acc6;
  acc4 -= l4_6 * acc6;
  acc2 -= l2_6 * acc6;
  acc1 -= l1_6 * acc6;
  acc0 -= l0_6 * acc6;
  acc4 -= l4_5 * acc5;
  acc2 -= l2_5 * acc5;
  acc1 -= l1_5 * acc5;
  acc0 -= l0_5 * acc5;
  acc2 -= l2_4 * acc4;
  acc1 -= l1_4 * acc4;
  acc0 -= l0_4 * acc4;
  acc2 -= l2_3 * acc3;
  acc1 -= l1_3 * acc3;
  acc1 -= l1_2 * acc2;
  acc0 -= l0_2 * acc2;
  acc0 -= l0_1 * acc1;
  acc9 *= inv_d9;
  acc8 *= inv_d8;
  acc7 *= inv_d7;
  acc6 *= inv_d6;
  acc5 *= inv_d5;
  acc4 *= inv_d4;
  acc3 *= inv_d3;
  acc2 *= inv_d2;
  acc1 *= inv_d1;
  acc0 *= inv_d0;
  acc1 -= l0_1 * acc0;
  acc2 -= l1_2 * acc1;
  acc2 -= l0_2 * acc0;
  acc3 -= l2_3 * acc2;
  acc3 -= l1_3 * acc1;
  acc4 -= l2_4 * acc2;
  acc4 -= l1_4 * acc1;
  acc4 -= l0_4 * acc0;
  acc5 -= l4_5 * acc4;
  acc5 -= l2_5 * acc2;
  acc5 -= l1_5 * acc1;
  acc5 -= l0_5 * acc0;
  acc6 -= l5_6 * acc5;
  acc6 -= l4_6 * acc4;
  acc6 -= l2_6 * acc2;
  acc6 -= l1_6 * acc1;
  acc6 -= l0_6 * acc0;
  acc7 -= l6_7 * acc6;
  acc7 -= l5_7 * acc5;
  acc7 -= l4_7 * acc4;
  acc7 -= l2_7 * acc2;
  acc7 -= l1_7 * acc1;
  acc7 -= l0_7 * acc0;
  acc8 -= l5_8 * acc5;
  acc8 -= l4_8 * acc4;
  acc8 -= l2_8 * acc2;
  acc8 -= l1_8 * acc1;
  acc8 -= l0_8 * acc0;
  acc9 -= l8_9 * acc8;
  acc9 -= l5_9 * acc5;
  acc9 -= l4_9 * acc4;
  acc9 -= l2_9 * acc2;
  acc9 -= l1_9 * acc1;
  acc9 -= l0_9 * acc0;
  dx[6] = acc0;  // d/dt wx_B_radps
  dx[7] = acc1;  // d/dt wy_B_radps
  dx[8] = acc2;  // d/dt wz_B_radps
  dx[9] = acc3;  // d/dt vx_B_mps
  dx[10] = acc4;  // d/dt vy_B_mps
  dx[11] = acc5;  // d/dt vz_B_mps
  dx[14] = acc6;  // d/dt front_axle_heave_rate_mps
  dx[15] = acc7;  // d/dt front_axle_roll_rate_radps
  dx[18] = acc8;  // d/dt rear_axle_heave_rate_mps
  dx[19] = acc9;  // d/dt rear_axle_roll_rate_radps
  dx[0] = cse50*vx_B_mps + cse52*vy_B_mps + cse55*vz_B_mps;  // d/dt x_W_m
  dx[1] = cse56*vx_B_mps + cse57*vy_B_mps + cse58*vz_B_mps;  // d/dt y_W_m
  dx[2] = cse59*vy_B_mps + cse60*vz_B_mps - s_pitch*vx_B_mps;  // d/dt z_W_m
  dx[3] = cse313;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse313*s_pitch + wx_B_radps;  // d/dt roll_rad
  dx[12] = front_axle_heave_rate_mps;  // d/dt front_axle_heave_m
  dx[13] = front_axle_roll_rate_radps;  // d/dt front_axle_roll_rad
  dx[16] = rear_axle_heave_rate_mps;  // d/dt rear_axle_heave_m
  dx[17] = rear_axle_roll_rate_radps;  // d/dt rear_axle_roll_rad
  dx[20] = cse314*(-Fx_fl_N*tire_rolling_radius_m - Fz_fl_N*tire_rolling_radius_m*tire_rolling_resistance*wheel_speed_fl_radps/std::sqrt(cse99 + (1.0/100.0)) - brake_acting_torque_fl_Nm + drive_torque_fl_Nm);  // d/dt wheel_speed_fl_radps
  dx[21] = cse314*(-Fx_fr_N*tire_rolling_radius_m - Fz_fr_N*tire_rolling_radius_m*tire_rolling_resistance*wheel_speed_fr_radps/std::sqrt(cse139 + (1.0/100.0)) - brake_acting_torque_fr_Nm + drive_torque_fr_Nm);  // d/dt wheel_speed_fr_radps
  dx[22] = cse314*(-Fx_rl_N*tire_rolling_radius_m - Fz_rl_N*tire_rolling_radius_m*tire_rolling_resistance*wheel_speed_rl_radps/std::sqrt(cse183 + (1.0/100.0)) - brake_acting_torque_rl_Nm + drive_torque_rl_Nm);  // d/dt wheel_speed_rl_radps
  dx[23] = cse314*(-Fx_rr_N*tire_rolling_radius_m - Fz_rr_N*tire_rolling_radius_m*tire_rolling_resistance*wheel_speed_rr_radps/std::sqrt(cse214 + (1.0/100.0)) - brake_acting_torque_rr_Nm + drive_torque_rr_Nm);  // d/dt wheel_speed_rr_radps
  dx[24] = tire_defl_rate_x_fl_mps;  // d/dt tire_defl_x_fl_m
  dx[25] = tire_defl_rate_x_fr_mps;  // d/dt tire_defl_x_fr_m
  dx[26] = tire_defl_rate_x_rl_mps;  // d/dt tire_defl_x_rl_m
  dx[27] = tire_defl_rate_x_rr_mps;  // d/dt tire_defl_x_rr_m
  dx[28] = tire_defl_rate_y_fl_mps;  // d/dt tire_defl_y_fl_m
  dx[29] = tire_defl_rate_y_fr_mps;  // d/dt tire_defl_y_fr_m
  dx[30] = tire_defl_rate_y_rl_mps;  // d/dt tire_defl_y_rl_m
  dx[31] = tire_defl_rate_y_rr_mps;  // d/dt tire_defl_y_rr_m
  dx[32] = brake_bristle_rate_fl_radps;  // d/dt brake_bristle_fl_rad
  dx[33] = brake_bristle_rate_fr_radps;  // d/dt brake_bristle_fr_rad
  dx[34] = brake_bristle_rate_rl_radps;  // d/dt brake_bristle_rl_rad
  dx[35] = brake_bristle_rate_rr_radps;  // d/dt brake_bristle_rr_rad
  dx[36] = (-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, steering_wheel_angle_rad/steering_ratio)))/steering_time_constant_s;  // d/dt road_wheel_angle_rad
}

void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  (void)t;
  (void)x;
  (void)u;
  (void)p;
  double dx[kNumStates];
  derivatives_raw(t, x, u, p, dx);
  const double x_W_m = x[0];
  const double y_W_m = x[1];
  const double z_W_m = x[2];
  const double roll_rad = x[5];
  const double pitch_rad = x[4];
  const double yaw_rad = x[3];
  const double vx_B_mps = x[9];
  const double vy_B_mps = x[10];
  const double vz_B_mps = x[11];
  const double c_pitch = std::cos(pitch_rad);
  const double c_yaw = std::cos(yaw_rad);
  const double cse48 = c_pitch*c_yaw;
  const double s_pitch = std::sin(pitch_rad);
  const double s_roll = std::sin(roll_rad);
  const double c_roll = std::cos(roll_rad);
  const double s_yaw = std::sin(yaw_rad);
  const double cse49 = c_roll*s_yaw;
  const double cse50 = c_yaw*s_pitch*s_roll - cse49;
  const double cse51 = s_roll*s_yaw;
  const double cse52 = c_roll*c_yaw;
  const double cse53 = cse51 + cse52*s_pitch;
  const double cse54 = c_pitch*s_yaw;
  const double cse55 = cse51*s_pitch + cse52;
  const double cse56 = -c_yaw*s_roll + cse49*s_pitch;
  const double cse57 = c_pitch*s_roll;
  const double cse58 = c_pitch*c_roll;
  const double wx_B_radps = x[6];
  const double wy_B_radps = x[7];
  const double wz_B_radps = x[8];
  const double d_vx_B_mps = dx[9];
  const double d_vy_B_mps = dx[10];
  const double d_vz_B_mps = dx[11];
  const double front_axle_heave_m = x[12];
  const double front_axle_roll_rad = x[13];
  const double rear_axle_heave_m = x[16];
  const double rear_axle_roll_rad = x[17];
  const double bump_stop_rate_npm2 = p[27];
  const double damper_compression_degression_spm = p[24];
  const double damper_compression_nspm = p[23];
  const double damper_expansion_degression_spm = p[26];
  const double damper_expansion_nspm = p[25];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_quadratic_npm2 = p[22];
  const double travel_rebound_m = p[29];
  const double s_front_axle_roll = std::sin(front_axle_roll_rad);
  const double spring_track_m = p[19];
  const double cse8 = s_front_axle_roll*spring_track_m;
  const double cse9 = (0.5)*cse8;
  const double cse10 = cse9 + front_axle_heave_m;
  const double cog_to_front_axle_m = p[8];
  const double wheelbase_m = p[7];
  const double cse0 = -wheelbase_m;
  const double cse1 = cog_to_front_axle_m + cse0;
  const double cse2 = -cse1;
  const double chassis_mass_kg = p[3];
  const double cse3 = chassis_mass_kg/wheelbase_m;
  const double cse4 = cse2*cse3;
  const double gravity_mps2 = p[0];
  const double cse5 = (0.5)*gravity_mps2;
  const double front_spring_static_N = cse4*cse5;  // [N] static load of one spring
  const double cse7 = 4.0*spring_rate_quadratic_npm2;
  const double front_spring_preload_m = 2.0*front_spring_static_N/(spring_rate_front_npm + std::sqrt(cse7*front_spring_static_N + (spring_rate_front_npm*spring_rate_front_npm)));  // [m] static spring compression at the design position
  const double cse11 = cse10 + front_spring_preload_m;
  const double travel_compression_m = p[28];
  const double cse12 = -travel_compression_m;
  const double cse13 = -0.5*travel_compression_m;
  const double cse14 = (0.5)*front_axle_heave_m;
  const double cse15 = (0.25)*cse8;
  const double cse16 = cse14 + cse15;
  const double cse17 = (0.5)*travel_rebound_m;
  const double front_axle_heave_rate_mps = x[14];
  const double c_front_axle_roll = std::cos(front_axle_roll_rad);
  const double front_axle_roll_rate_radps = x[15];
  const double cse18 = (0.5)*spring_track_m;
  const double cse19 = c_front_axle_roll*cse18*front_axle_roll_rate_radps;
  const double cse20 = cse19 + front_axle_heave_rate_mps;
  const double cse21 = std::sqrt((cse20*cse20) + (1.0/1000000.0));
  const double cse22 = (0.5)*cse20/cse21;
  const double front_spring_left_N = bump_stop_rate_npm2*((cse13 + cse16 + (0.5)*std::sqrt(((cse10 + cse12)*(cse10 + cse12)) + (1.0/1000000.0)))*(cse13 + cse16 + (0.5)*std::sqrt(((cse10 + cse12)*(cse10 + cse12)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse16 - cse17 + (0.5)*std::sqrt(((-cse10 - travel_rebound_m)*(-cse10 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse16 - cse17 + (0.5)*std::sqrt(((-cse10 - travel_rebound_m)*(-cse10 - travel_rebound_m)) + (1.0/1000000.0)))) + cse11*spring_rate_front_npm + cse11*spring_rate_quadratic_npm2*std::sqrt((cse11*cse11) + (1.0/100000000.0)) + cse20*(damper_compression_nspm*(cse22 + 0.5)/(cse21*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse22)/(cse21*damper_expansion_degression_spm + 1.0));  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse23 = -cse9 + front_axle_heave_m;
  const double cse24 = cse23 + front_spring_preload_m;
  const double cse25 = cse14 - cse15;
  const double cse26 = -cse19 + front_axle_heave_rate_mps;
  const double cse27 = std::sqrt((cse26*cse26) + (1.0/1000000.0));
  const double cse28 = (0.5)*cse26/cse27;
  const double front_spring_right_N = bump_stop_rate_npm2*((cse13 + cse25 + (0.5)*std::sqrt(((-cse9 + front_axle_heave_m - travel_compression_m)*(-cse9 + front_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))*(cse13 + cse25 + (0.5)*std::sqrt(((-cse9 + front_axle_heave_m - travel_compression_m)*(-cse9 + front_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse17 - cse25 + (0.5)*std::sqrt(((-cse23 - travel_rebound_m)*(-cse23 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse17 - cse25 + (0.5)*std::sqrt(((-cse23 - travel_rebound_m)*(-cse23 - travel_rebound_m)) + (1.0/1000000.0)))) + cse24*spring_rate_front_npm + cse24*spring_rate_quadratic_npm2*std::sqrt((cse24*cse24) + (1.0/100000000.0)) + cse26*(damper_compression_nspm*(cse28 + 0.5)/(cse27*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse28)/(cse27*damper_expansion_degression_spm + 1.0));  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rate_rear_npm = p[21];
  const double s_rear_axle_roll = std::sin(rear_axle_roll_rad);
  const double cse29 = s_rear_axle_roll*spring_track_m;
  const double cse30 = (0.5)*cse29;
  const double cse31 = cse30 + rear_axle_heave_m;
  const double cse6 = cog_to_front_axle_m*cse3;
  const double rear_spring_static_N = cse5*cse6;  // [N] static load of one spring
  const double rear_spring_preload_m = 2.0*rear_spring_static_N/(spring_rate_rear_npm + std::sqrt(cse7*rear_spring_static_N + (spring_rate_rear_npm*spring_rate_rear_npm)));  // [m] static spring compression at the design position
  const double cse32 = cse31 + rear_spring_preload_m;
  const double cse33 = (0.5)*rear_axle_heave_m;
  const double cse34 = (0.25)*cse29;
  const double cse35 = cse33 + cse34;
  const double rear_axle_heave_rate_mps = x[18];
  const double c_rear_axle_roll = std::cos(rear_axle_roll_rad);
  const double rear_axle_roll_rate_radps = x[19];
  const double cse36 = c_rear_axle_roll*cse18*rear_axle_roll_rate_radps;
  const double cse37 = cse36 + rear_axle_heave_rate_mps;
  const double cse38 = std::sqrt((cse37*cse37) + (1.0/1000000.0));
  const double cse39 = (0.5)*cse37/cse38;
  const double rear_spring_left_N = bump_stop_rate_npm2*((cse13 + cse35 + (0.5)*std::sqrt(((cse12 + cse31)*(cse12 + cse31)) + (1.0/1000000.0)))*(cse13 + cse35 + (0.5)*std::sqrt(((cse12 + cse31)*(cse12 + cse31)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse17 - cse35 + (0.5)*std::sqrt(((-cse31 - travel_rebound_m)*(-cse31 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse17 - cse35 + (0.5)*std::sqrt(((-cse31 - travel_rebound_m)*(-cse31 - travel_rebound_m)) + (1.0/1000000.0)))) + cse32*spring_rate_quadratic_npm2*std::sqrt((cse32*cse32) + (1.0/100000000.0)) + cse32*spring_rate_rear_npm + cse37*(damper_compression_nspm*(cse39 + 0.5)/(cse38*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse39)/(cse38*damper_expansion_degression_spm + 1.0));  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse40 = -cse30 + rear_axle_heave_m;
  const double cse41 = cse40 + rear_spring_preload_m;
  const double cse42 = cse33 - cse34;
  const double cse43 = -cse36 + rear_axle_heave_rate_mps;
  const double cse44 = std::sqrt((cse43*cse43) + (1.0/1000000.0));
  const double cse45 = (0.5)*cse43/cse44;
  const double rear_spring_right_N = bump_stop_rate_npm2*((cse13 + cse42 + (0.5)*std::sqrt(((-cse30 + rear_axle_heave_m - travel_compression_m)*(-cse30 + rear_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))*(cse13 + cse42 + (0.5)*std::sqrt(((-cse30 + rear_axle_heave_m - travel_compression_m)*(-cse30 + rear_axle_heave_m - travel_compression_m)) + (1.0/1000000.0)))) - bump_stop_rate_npm2*((-cse17 - cse42 + (0.5)*std::sqrt(((-cse40 - travel_rebound_m)*(-cse40 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse17 - cse42 + (0.5)*std::sqrt(((-cse40 - travel_rebound_m)*(-cse40 - travel_rebound_m)) + (1.0/1000000.0)))) + cse41*spring_rate_quadratic_npm2*std::sqrt((cse41*cse41) + (1.0/100000000.0)) + cse41*spring_rate_rear_npm + cse43*(damper_compression_nspm*(cse45 + 0.5)/(cse44*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse45)/(cse44*damper_expansion_degression_spm + 1.0));  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double tire_vertical_stiffness_npm = p[32];
  const double tire_vertical_damping_nspm = p[33];
  const double R_W_front_axle_slider_21 = cse57;
  const double R_W_front_axle_slider_22 = cse58;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double roll_centre_height_front_m = p[10];
  const double cog_height_m = p[9];
  const double cse59 = -cog_height_m;
  const double cse60 = cse59 + front_axle_heave_m + roll_centre_height_front_m;
  const double cse61 = -cse60;
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse61*wx_B_radps + vy_B_mps;
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double track_front_m = p[17];
  const double cse64 = (0.5)*track_front_m;
  const double cse72 = cse64*v_front_axle_0;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double front_axle_mass_kg = p[12];
  const double front_tire_static_N = cse5*(cse4 + front_axle_mass_kg);  // [N] static load of one tire
  const double tire_radius_m = p[30];
  const double cse66 = -tire_radius_m;
  const double cse67 = (1.0/tire_vertical_stiffness_npm);
  const double cse68 = cse66 + cse67*front_tire_static_N + roll_centre_height_front_m;
  const double cse69 = -cse68;
  const double cse73 = cse69*v_front_axle_0;
  const double cse74 = R_W_front_axle_21*(-cse73 + v_front_axle_4);
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double cse75 = cse64*v_front_axle_2;
  const double v_front_axle_slider_3 = cse60*wy_B_radps + vx_B_mps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse76 = cse69*v_front_axle_1;
  const double cse77 = cse76 + v_front_axle_slider_3;
  const double wheel_height_rate_fl_mps = R_W_front_axle_22*(cse72 + v_front_axle_5) + cse74 - s_pitch*(-cse75 + cse77);  // [m/s]
  const double cse78 = tire_vertical_damping_nspm*wheel_height_rate_fl_mps;
  const double cse65 = R_W_front_axle_21*cse64;
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse58*cse60 + z_W_m;
  const double cse70 = R_W_front_axle_22*cse69 + p_W_front_axle_slider_2;
  const double cse71 = cse65 + cse70;
  const double wheel_height_fl_m = cse71;  // [m] front left wheel centre above the road
  const double cse79 = tire_radius_m - wheel_height_fl_m;
  const double Fz_fl_N = -0.5*cse78 + (0.5)*cse79*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse78 + cse79*tire_vertical_stiffness_npm)*(-cse78 + cse79*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front left wheel load (lift-off at 0)
  const double slip_speed_threshold_mps = p[44];
  const double cse95 = (0.5)*slip_speed_threshold_mps;
  const double R_W_front_axle_slider_11 = cse55;
  const double R_W_front_axle_slider_12 = cse56;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_10 = cse54;
  const double cse84 = s_pitch*wheel_height_fl_m;
  const double cse85 = -R_W_front_axle_21*wheel_height_fl_m + cse64;
  const double cse86 = -cse84*v_front_axle_1 + cse85*v_front_axle_0 + v_front_axle_5;
  const double cse87 = -R_W_front_axle_22*wheel_height_fl_m - cse68;
  const double cse88 = cse84*v_front_axle_2 - cse87*v_front_axle_0 + v_front_axle_4;
  const double cse89 = -cse85*v_front_axle_2 + cse87*v_front_axle_1 + v_front_axle_slider_3;
  const double cse90 = R_W_front_axle_11*cse88 + R_W_front_axle_12*cse86 + R_W_front_axle_slider_10*cse89;
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
  const double cse46 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse47 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse47/(-cse0 - cse46);
  const double cse80 = (1.0/std::sqrt((tan_steer_fl*tan_steer_fl) + 1.0));
  const double cse81 = cse80*tan_steer_fl;
  const double cse82 = cse54*cse80 + cse55*cse81;
  const double cse83 = cse48*cse80 + cse50*cse81;
  const double heading_norm_fl = std::sqrt((cse82*cse82) + (cse83*cse83));
  const double cse91 = (1.0/heading_norm_fl);
  const double cse92 = cse82*cse91;
  const double R_W_front_axle_slider_01 = cse50;
  const double R_W_front_axle_slider_02 = cse53;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse48;
  const double cse93 = R_W_front_axle_01*cse88 + R_W_front_axle_02*cse86 + R_W_front_axle_slider_00*cse89;
  const double cse94 = cse83*cse91;
  const double contact_vx_fl_mps = cse90*cse92 + cse93*cse94;  // [m/s] contact point speed along the wheel
  const double cse96 = (contact_vx_fl_mps*contact_vx_fl_mps);
  const double cse97 = std::sqrt(cse96 + (1.0/1000000.0));
  const double tire_rolling_radius_m = p[31];
  const double wheel_speed_fl_radps = x[20];
  const double cse98 = (wheel_speed_fl_radps*wheel_speed_fl_radps);
  const double cse99 = tire_rolling_radius_m*std::sqrt(cse98 + (1.0/1000000.0));
  const double cse100 = std::sqrt(((cse97 - cse99)*(cse97 - cse99)) + (1.0/1000000.0));
  const double cse101 = -slip_speed_threshold_mps;
  const double slip_speed_fl_mps = (0.25)*cse100 + cse95 + (0.25)*cse97 + (0.25)*cse99 + (0.5)*std::sqrt((((0.5)*cse100 + cse101 + (0.5)*cse97 + (0.5)*cse99)*((0.5)*cse100 + cse101 + (0.5)*cse97 + (0.5)*cse99)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse103 = contact_vx_fl_mps - tire_rolling_radius_m*wheel_speed_fl_radps;
  const double tire_defl_x_fl_m = x[24];
  const double tire_long_stiffness_npm = p[34];
  const double cse109 = tire_defl_x_fl_m*tire_long_stiffness_npm;
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_friction_coefficient = p[42];
  const double cse104 = Fz_fl_N*tire_friction_coefficient + 1.0;
  const double cse102 = (1.0/slip_speed_fl_mps);
  const double slip_x_fl = -cse102*cse103;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fl_mps = cse90*cse94 - cse92*cse93;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fl = -contact_vy_fl_mps*cse102;  // [1] lateral slip (~ -tan alpha)
  const double cse105 = (Fz_fl_N*Fz_fl_N);
  const double cse106 = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);
  const double tire_cornering_stiffness_per_load = p[41];
  const double cse107 = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);
  const double cse108 = std::sqrt(cse105*cse106*(slip_x_fl*slip_x_fl) + cse105*cse107*(slip_y_fl*slip_y_fl) + 1.0);
  const double friction_factor_fl = cse104*std::tanh(cse108/cse104)/cse108;  // [1] saturation of the linear force at mu F_z
  const double cse110 = Fz_fl_N*friction_factor_fl;
  const double cse111 = cse110*tire_slip_stiffness_per_load;
  const double tire_long_damping_nspm = p[36];
  const double tire_standstill_damping_nspm = p[38];
  const double tire_standstill_speed_mps = p[39];
  const double cse112 = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));
  const double cse113 = tire_standstill_damping_nspm/(cse112*((contact_vy_fl_mps*contact_vy_fl_mps) + cse96) + 1.0);
  const double cse114 = cse113 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fl_mps = (-cse103*cse111 - cse109*slip_speed_fl_mps)/(cse111 + cse114*slip_speed_fl_mps);  // [m/s]
  const double Fx_fl_N = cse109 + cse114*tire_defl_rate_x_fl_mps;  // [N] front left tire force along the wheel heading
  const double tire_defl_y_fl_m = x[28];
  const double tire_lat_stiffness_npm = p[35];
  const double cse115 = tire_defl_y_fl_m*tire_lat_stiffness_npm;
  const double cse116 = cse110*tire_cornering_stiffness_per_load;
  const double tire_lat_damping_nspm = p[37];
  const double cse117 = cse113 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fl_mps = (-contact_vy_fl_mps*cse116 - cse115*slip_speed_fl_mps)/(cse116 + cse117*slip_speed_fl_mps);  // [m/s]
  const double Fy_fl_N = cse115 + cse117*tire_defl_rate_y_fl_mps;  // [N] front left tire force to the wheel's left
  const double cse308 = R_W_front_axle_01*cse64;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse48 + cse53*cse60 + x_W_m;
  const double cse309 = R_W_front_axle_02*cse69 + p_W_front_axle_slider_0;
  const double cse310 = R_W_front_axle_11*cse64;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse54 + cse56*cse60 + y_W_m;
  const double cse311 = R_W_front_axle_12*cse69 + p_W_front_axle_slider_1;
  const double cse261 = cse69*s_front_axle_roll;
  const double cse312 = c_front_axle_roll*cse64;
  const double cse313 = cse64*s_front_axle_roll;
  const double cse259 = c_front_axle_roll*cse69;
  const double cse314 = cse259 + cse60;
  const double wheel_height_rate_fr_mps = R_W_front_axle_22*(-cse72 + v_front_axle_5) + cse74 - s_pitch*(cse75 + cse77);  // [m/s]
  const double cse120 = tire_vertical_damping_nspm*wheel_height_rate_fr_mps;
  const double cse119 = -cse65 + cse70;
  const double wheel_height_fr_m = cse119;  // [m] front right wheel centre above the road
  const double cse121 = tire_radius_m - wheel_height_fr_m;
  const double Fz_fr_N = -0.5*cse120 + (0.5)*cse121*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse120 + cse121*tire_vertical_stiffness_npm)*(-cse120 + cse121*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front right wheel load (lift-off at 0)
  const double cse126 = s_pitch*wheel_height_fr_m;
  const double cse127 = -R_W_front_axle_21*wheel_height_fr_m - cse64;
  const double cse128 = -cse126*v_front_axle_1 + cse127*v_front_axle_0 + v_front_axle_5;
  const double cse129 = -R_W_front_axle_22*wheel_height_fr_m - cse68;
  const double cse130 = cse126*v_front_axle_2 - cse129*v_front_axle_0 + v_front_axle_4;
  const double cse131 = -cse127*v_front_axle_2 + cse129*v_front_axle_1 + v_front_axle_slider_3;
  const double cse132 = R_W_front_axle_11*cse130 + R_W_front_axle_12*cse128 + R_W_front_axle_slider_10*cse131;
  const double tan_steer_fr = cse47/(cse46 + wheelbase_m);
  const double cse122 = (1.0/std::sqrt((tan_steer_fr*tan_steer_fr) + 1.0));
  const double cse123 = cse122*tan_steer_fr;
  const double cse124 = cse122*cse54 + cse123*cse55;
  const double cse125 = cse122*cse48 + cse123*cse50;
  const double heading_norm_fr = std::sqrt((cse124*cse124) + (cse125*cse125));
  const double cse133 = (1.0/heading_norm_fr);
  const double cse134 = cse124*cse133;
  const double cse135 = R_W_front_axle_01*cse130 + R_W_front_axle_02*cse128 + R_W_front_axle_slider_00*cse131;
  const double cse136 = cse125*cse133;
  const double contact_vx_fr_mps = cse132*cse134 + cse135*cse136;  // [m/s] contact point speed along the wheel
  const double cse137 = (contact_vx_fr_mps*contact_vx_fr_mps);
  const double cse138 = std::sqrt(cse137 + (1.0/1000000.0));
  const double wheel_speed_fr_radps = x[21];
  const double cse139 = (wheel_speed_fr_radps*wheel_speed_fr_radps);
  const double cse140 = tire_rolling_radius_m*std::sqrt(cse139 + (1.0/1000000.0));
  const double cse141 = std::sqrt(((cse138 - cse140)*(cse138 - cse140)) + (1.0/1000000.0));
  const double slip_speed_fr_mps = (0.25)*cse138 + (0.25)*cse140 + (0.25)*cse141 + cse95 + (0.5)*std::sqrt(((cse101 + (0.5)*cse138 + (0.5)*cse140 + (0.5)*cse141)*(cse101 + (0.5)*cse138 + (0.5)*cse140 + (0.5)*cse141)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse143 = contact_vx_fr_mps - tire_rolling_radius_m*wheel_speed_fr_radps;
  const double tire_defl_x_fr_m = x[25];
  const double cse147 = tire_defl_x_fr_m*tire_long_stiffness_npm;
  const double cse144 = Fz_fr_N*tire_friction_coefficient + 1.0;
  const double cse142 = (1.0/slip_speed_fr_mps);
  const double slip_x_fr = -cse142*cse143;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fr_mps = cse132*cse136 - cse134*cse135;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fr = -contact_vy_fr_mps*cse142;  // [1] lateral slip (~ -tan alpha)
  const double cse145 = (Fz_fr_N*Fz_fr_N);
  const double cse146 = std::sqrt(cse106*cse145*(slip_x_fr*slip_x_fr) + cse107*cse145*(slip_y_fr*slip_y_fr) + 1.0);
  const double friction_factor_fr = cse144*std::tanh(cse146/cse144)/cse146;  // [1] saturation of the linear force at mu F_z
  const double cse148 = Fz_fr_N*friction_factor_fr;
  const double cse149 = cse148*tire_slip_stiffness_per_load;
  const double cse150 = tire_standstill_damping_nspm/(cse112*((contact_vy_fr_mps*contact_vy_fr_mps) + cse137) + 1.0);
  const double cse151 = cse150 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fr_mps = (-cse143*cse149 - cse147*slip_speed_fr_mps)/(cse149 + cse151*slip_speed_fr_mps);  // [m/s]
  const double Fx_fr_N = cse147 + cse151*tire_defl_rate_x_fr_mps;  // [N] front right tire force along the wheel heading
  const double tire_defl_y_fr_m = x[29];
  const double cse152 = tire_defl_y_fr_m*tire_lat_stiffness_npm;
  const double cse153 = cse148*tire_cornering_stiffness_per_load;
  const double cse154 = cse150 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fr_mps = (-contact_vy_fr_mps*cse153 - cse152*slip_speed_fr_mps)/(cse153 + cse154*slip_speed_fr_mps);  // [m/s]
  const double Fy_fr_N = cse152 + cse154*tire_defl_rate_y_fr_mps;  // [N] front right tire force to the wheel's left
  const double R_W_rear_axle_slider_21 = cse57;
  const double R_W_rear_axle_slider_22 = cse58;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double roll_centre_height_rear_m = p[11];
  const double cse62 = cse59 + rear_axle_heave_m + roll_centre_height_rear_m;
  const double cse63 = -cse62;
  const double v_rear_axle_slider_4 = cse1*wz_B_radps + cse63*wx_B_radps + vy_B_mps;
  const double v_rear_axle_slider_5 = cse2*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double track_rear_m = p[18];
  const double cse155 = (0.5)*track_rear_m;
  const double cse161 = cse155*v_rear_axle_0;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double rear_axle_mass_kg = p[13];
  const double rear_tire_static_N = cse5*(cse6 + rear_axle_mass_kg);  // [N] static load of one tire
  const double cse157 = cse66 + cse67*rear_tire_static_N + roll_centre_height_rear_m;
  const double cse158 = -cse157;
  const double cse162 = cse158*v_rear_axle_0;
  const double cse163 = R_W_rear_axle_21*(-cse162 + v_rear_axle_4);
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double cse164 = cse155*v_rear_axle_2;
  const double v_rear_axle_slider_3 = cse62*wy_B_radps + vx_B_mps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse165 = cse158*v_rear_axle_1;
  const double cse166 = cse165 + v_rear_axle_slider_3;
  const double wheel_height_rate_rl_mps = R_W_rear_axle_22*(cse161 + v_rear_axle_5) + cse163 - s_pitch*(-cse164 + cse166);  // [m/s]
  const double cse167 = tire_vertical_damping_nspm*wheel_height_rate_rl_mps;
  const double cse156 = R_W_rear_axle_21*cse155;
  const double p_W_rear_axle_slider_2 = -cse1*s_pitch + cse58*cse62 + z_W_m;
  const double cse159 = R_W_rear_axle_22*cse158 + p_W_rear_axle_slider_2;
  const double cse160 = cse156 + cse159;
  const double wheel_height_rl_m = cse160;  // [m] rear left wheel centre above the road
  const double cse168 = tire_radius_m - wheel_height_rl_m;
  const double Fz_rl_N = -0.5*cse167 + (0.5)*cse168*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse167 + cse168*tire_vertical_stiffness_npm)*(-cse167 + cse168*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear left wheel load (lift-off at 0)
  const double R_W_rear_axle_slider_01 = cse50;
  const double R_W_rear_axle_slider_02 = cse53;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse48;
  const double cse171 = s_pitch*wheel_height_rl_m;
  const double cse172 = -R_W_rear_axle_21*wheel_height_rl_m + cse155;
  const double cse173 = -cse171*v_rear_axle_1 + cse172*v_rear_axle_0 + v_rear_axle_5;
  const double cse174 = -R_W_rear_axle_22*wheel_height_rl_m - cse157;
  const double cse175 = cse171*v_rear_axle_2 - cse174*v_rear_axle_0 + v_rear_axle_4;
  const double cse176 = -cse172*v_rear_axle_2 + cse174*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse177 = R_W_rear_axle_01*cse175 + R_W_rear_axle_02*cse173 + R_W_rear_axle_slider_00*cse176;
  const double cse169 = (c_pitch*c_pitch);
  const double cse170 = std::sqrt((c_yaw*c_yaw)*cse169 + cse169*(s_yaw*s_yaw));
  const double heading_norm_rl = cse170;
  const double cse178 = (1.0/heading_norm_rl);
  const double cse179 = cse178*cse48;
  const double R_W_rear_axle_slider_11 = cse55;
  const double R_W_rear_axle_slider_12 = cse56;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_10 = cse54;
  const double cse180 = R_W_rear_axle_11*cse175 + R_W_rear_axle_12*cse173 + R_W_rear_axle_slider_10*cse176;
  const double cse181 = cse178*cse54;
  const double contact_vx_rl_mps = cse177*cse179 + cse180*cse181;  // [m/s] contact point speed along the wheel
  const double cse182 = (contact_vx_rl_mps*contact_vx_rl_mps);
  const double cse183 = std::sqrt(cse182 + (1.0/1000000.0));
  const double wheel_speed_rl_radps = x[22];
  const double cse184 = (wheel_speed_rl_radps*wheel_speed_rl_radps);
  const double cse185 = tire_rolling_radius_m*std::sqrt(cse184 + (1.0/1000000.0));
  const double cse186 = std::sqrt(((cse183 - cse185)*(cse183 - cse185)) + (1.0/1000000.0));
  const double slip_speed_rl_mps = (0.25)*cse183 + (0.25)*cse185 + (0.25)*cse186 + cse95 + (0.5)*std::sqrt(((cse101 + (0.5)*cse183 + (0.5)*cse185 + (0.5)*cse186)*(cse101 + (0.5)*cse183 + (0.5)*cse185 + (0.5)*cse186)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse188 = contact_vx_rl_mps - tire_rolling_radius_m*wheel_speed_rl_radps;
  const double tire_defl_x_rl_m = x[26];
  const double cse192 = tire_defl_x_rl_m*tire_long_stiffness_npm;
  const double cse189 = Fz_rl_N*tire_friction_coefficient + 1.0;
  const double cse187 = (1.0/slip_speed_rl_mps);
  const double slip_x_rl = -cse187*cse188;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rl_mps = -cse177*cse181 + cse179*cse180;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rl = -contact_vy_rl_mps*cse187;  // [1] lateral slip (~ -tan alpha)
  const double cse190 = (Fz_rl_N*Fz_rl_N);
  const double cse191 = std::sqrt(cse106*cse190*(slip_x_rl*slip_x_rl) + cse107*cse190*(slip_y_rl*slip_y_rl) + 1.0);
  const double friction_factor_rl = cse189*std::tanh(cse191/cse189)/cse191;  // [1] saturation of the linear force at mu F_z
  const double cse193 = Fz_rl_N*friction_factor_rl;
  const double cse194 = cse193*tire_slip_stiffness_per_load;
  const double cse195 = tire_standstill_damping_nspm/(cse112*((contact_vy_rl_mps*contact_vy_rl_mps) + cse182) + 1.0);
  const double cse196 = cse195 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rl_mps = (-cse188*cse194 - cse192*slip_speed_rl_mps)/(cse194 + cse196*slip_speed_rl_mps);  // [m/s]
  const double Fx_rl_N = cse192 + cse196*tire_defl_rate_x_rl_mps;  // [N] rear left tire force along the wheel heading
  const double tire_defl_y_rl_m = x[30];
  const double cse197 = tire_defl_y_rl_m*tire_lat_stiffness_npm;
  const double cse198 = cse193*tire_cornering_stiffness_per_load;
  const double cse199 = cse195 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rl_mps = (-contact_vy_rl_mps*cse198 - cse197*slip_speed_rl_mps)/(cse198 + cse199*slip_speed_rl_mps);  // [m/s]
  const double Fy_rl_N = cse197 + cse199*tire_defl_rate_y_rl_mps;  // [N] rear left tire force to the wheel's left
  const double cse315 = R_W_rear_axle_01*cse155;
  const double p_W_rear_axle_slider_0 = cse1*cse48 + cse53*cse62 + x_W_m;
  const double cse316 = R_W_rear_axle_02*cse158 + p_W_rear_axle_slider_0;
  const double cse317 = R_W_rear_axle_11*cse155;
  const double p_W_rear_axle_slider_1 = cse1*cse54 + cse56*cse62 + y_W_m;
  const double cse318 = R_W_rear_axle_12*cse158 + p_W_rear_axle_slider_1;
  const double cse242 = cse158*s_rear_axle_roll;
  const double cse319 = c_rear_axle_roll*cse155;
  const double cse320 = cse155*s_rear_axle_roll;
  const double cse240 = c_rear_axle_roll*cse158;
  const double cse321 = cse240 + cse62;
  const double wheel_height_rate_rr_mps = R_W_rear_axle_22*(-cse161 + v_rear_axle_5) + cse163 - s_pitch*(cse164 + cse166);  // [m/s]
  const double cse201 = tire_vertical_damping_nspm*wheel_height_rate_rr_mps;
  const double cse200 = -cse156 + cse159;
  const double wheel_height_rr_m = cse200;  // [m] rear right wheel centre above the road
  const double cse202 = tire_radius_m - wheel_height_rr_m;
  const double Fz_rr_N = -0.5*cse201 + (0.5)*cse202*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse201 + cse202*tire_vertical_stiffness_npm)*(-cse201 + cse202*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear right wheel load (lift-off at 0)
  const double cse203 = s_pitch*wheel_height_rr_m;
  const double cse204 = -R_W_rear_axle_21*wheel_height_rr_m - cse155;
  const double cse205 = -cse203*v_rear_axle_1 + cse204*v_rear_axle_0 + v_rear_axle_5;
  const double cse206 = -R_W_rear_axle_22*wheel_height_rr_m - cse157;
  const double cse207 = cse203*v_rear_axle_2 - cse206*v_rear_axle_0 + v_rear_axle_4;
  const double cse208 = -cse204*v_rear_axle_2 + cse206*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse209 = R_W_rear_axle_01*cse207 + R_W_rear_axle_02*cse205 + R_W_rear_axle_slider_00*cse208;
  const double heading_norm_rr = cse170;
  const double cse210 = (1.0/heading_norm_rr);
  const double cse211 = cse210*cse48;
  const double cse212 = R_W_rear_axle_11*cse207 + R_W_rear_axle_12*cse205 + R_W_rear_axle_slider_10*cse208;
  const double cse213 = cse210*cse54;
  const double contact_vx_rr_mps = cse209*cse211 + cse212*cse213;  // [m/s] contact point speed along the wheel
  const double cse214 = (contact_vx_rr_mps*contact_vx_rr_mps);
  const double cse215 = std::sqrt(cse214 + (1.0/1000000.0));
  const double wheel_speed_rr_radps = x[23];
  const double cse216 = (wheel_speed_rr_radps*wheel_speed_rr_radps);
  const double cse217 = tire_rolling_radius_m*std::sqrt(cse216 + (1.0/1000000.0));
  const double cse218 = std::sqrt(((cse215 - cse217)*(cse215 - cse217)) + (1.0/1000000.0));
  const double slip_speed_rr_mps = (0.25)*cse215 + (0.25)*cse217 + (0.25)*cse218 + cse95 + (0.5)*std::sqrt(((cse101 + (0.5)*cse215 + (0.5)*cse217 + (0.5)*cse218)*(cse101 + (0.5)*cse215 + (0.5)*cse217 + (0.5)*cse218)) + (1.0/1000000.0));  // [m/s] slip denominator max(|v|, r_D |w|, v_N)
  const double cse220 = contact_vx_rr_mps - tire_rolling_radius_m*wheel_speed_rr_radps;
  const double tire_defl_x_rr_m = x[27];
  const double cse224 = tire_defl_x_rr_m*tire_long_stiffness_npm;
  const double cse221 = Fz_rr_N*tire_friction_coefficient + 1.0;
  const double cse219 = (1.0/slip_speed_rr_mps);
  const double slip_x_rr = -cse219*cse220;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rr_mps = -cse209*cse213 + cse211*cse212;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rr = -contact_vy_rr_mps*cse219;  // [1] lateral slip (~ -tan alpha)
  const double cse222 = (Fz_rr_N*Fz_rr_N);
  const double cse223 = std::sqrt(cse106*cse222*(slip_x_rr*slip_x_rr) + cse107*cse222*(slip_y_rr*slip_y_rr) + 1.0);
  const double friction_factor_rr = cse221*std::tanh(cse223/cse221)/cse223;  // [1] saturation of the linear force at mu F_z
  const double cse225 = Fz_rr_N*friction_factor_rr;
  const double cse226 = cse225*tire_slip_stiffness_per_load;
  const double cse227 = tire_standstill_damping_nspm/(cse112*((contact_vy_rr_mps*contact_vy_rr_mps) + cse214) + 1.0);
  const double cse228 = cse227 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rr_mps = (-cse220*cse226 - cse224*slip_speed_rr_mps)/(cse226 + cse228*slip_speed_rr_mps);  // [m/s]
  const double Fx_rr_N = cse224 + cse228*tire_defl_rate_x_rr_mps;  // [N] rear right tire force along the wheel heading
  const double tire_defl_y_rr_m = x[31];
  const double cse229 = tire_defl_y_rr_m*tire_lat_stiffness_npm;
  const double cse230 = cse225*tire_cornering_stiffness_per_load;
  const double cse231 = cse227 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rr_mps = (-contact_vy_rr_mps*cse230 - cse229*slip_speed_rr_mps)/(cse230 + cse231*slip_speed_rr_mps);  // [m/s]
  const double Fy_rr_N = cse229 + cse231*tire_defl_rate_y_rr_mps;  // [N] rear right tire force to the wheel's left
  const double cse322 = Fz_fl_N + Fz_rl_N;
  const double cse323 = Fz_fr_N + Fz_rr_N + cse322;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse48*vx_B_mps + cse50*vy_B_mps + cse53*vz_B_mps;  // chassis_vx_W_mps
  y[7] = cse54*vx_B_mps + cse55*vy_B_mps + cse56*vz_B_mps;  // chassis_vy_W_mps
  y[8] = cse57*vy_B_mps + cse58*vz_B_mps - s_pitch*vx_B_mps;  // chassis_vz_W_mps
  y[9] = vx_B_mps;  // chassis_vx_B_mps
  y[10] = vy_B_mps;  // chassis_vy_B_mps
  y[11] = vz_B_mps;  // chassis_vz_B_mps
  y[12] = wx_B_radps;  // chassis_wx_B_radps
  y[13] = wy_B_radps;  // chassis_wy_B_radps
  y[14] = wz_B_radps;  // chassis_wz_B_radps
  y[15] = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;  // yaw_rate_radps
  y[16] = d_vx_B_mps - vy_B_mps*wz_B_radps + vz_B_mps*wy_B_radps;  // chassis_ax_B_mps2
  y[17] = d_vy_B_mps + vx_B_mps*wz_B_radps - vz_B_mps*wx_B_radps;  // chassis_ay_B_mps2
  y[18] = d_vz_B_mps - vx_B_mps*wy_B_radps + vy_B_mps*wx_B_radps;  // chassis_az_B_mps2
  y[19] = front_axle_heave_m;  // front_axle_heave_m
  y[20] = front_axle_roll_rad;  // front_axle_roll_rad
  y[21] = rear_axle_heave_m;  // rear_axle_heave_m
  y[22] = rear_axle_roll_rad;  // rear_axle_roll_rad
  y[23] = front_spring_left_N;  // spring_force_front_left_N
  y[24] = front_spring_right_N;  // spring_force_front_right_N
  y[25] = rear_spring_left_N;  // spring_force_rear_left_N
  y[26] = rear_spring_right_N;  // spring_force_rear_right_N
  y[27] = Fz_fl_N;  // wheel_load_fl_N
  y[28] = Fx_fl_N;  // tire_force_x_fl_N
  y[29] = Fy_fl_N;  // tire_force_y_fl_N
  y[30] = slip_x_fl;  // slip_x_fl
  y[31] = slip_y_fl;  // slip_y_fl
  y[32] = wheel_speed_fl_radps;  // wheel_speed_fl_radps
  y[33] = std::atan(tan_steer_fl);  // road_wheel_angle_fl_rad
  y[34] = cse308 + cse309;  // wheel_centre_fl_x_W_m
  y[35] = cse310 + cse311;  // wheel_centre_fl_y_W_m
  y[36] = cse71;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = -cse261 + cse312;  // wheel_centre_fl_y_C_m
  y[39] = cse313 + cse314;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse308 + cse309;  // wheel_centre_fr_x_W_m
  y[48] = -cse310 + cse311;  // wheel_centre_fr_y_W_m
  y[49] = cse119;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse261 - cse312;  // wheel_centre_fr_y_C_m
  y[52] = -cse313 + cse314;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse315 + cse316;  // wheel_centre_rl_x_W_m
  y[61] = cse317 + cse318;  // wheel_centre_rl_y_W_m
  y[62] = cse160;  // wheel_centre_rl_z_W_m
  y[63] = cse1;  // wheel_centre_rl_x_C_m
  y[64] = -cse242 + cse319;  // wheel_centre_rl_y_C_m
  y[65] = cse320 + cse321;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse315 + cse316;  // wheel_centre_rr_x_W_m
  y[74] = -cse317 + cse318;  // wheel_centre_rr_y_W_m
  y[75] = cse200;  // wheel_centre_rr_z_W_m
  y[76] = cse1;  // wheel_centre_rr_x_C_m
  y[77] = -cse242 - cse319;  // wheel_centre_rr_y_C_m
  y[78] = -cse320 + cse321;  // wheel_centre_rr_z_C_m
  y[79] = cse323;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse322)/cse323;  // load_transfer_ratio
  y[81] = cse48*slew_bearing_x_m + cse50*slew_bearing_y_m + cse53*slew_bearing_z_m + x_W_m;  // slew_bearing_x_W_m
  y[82] = cse54*slew_bearing_x_m + cse55*slew_bearing_y_m + cse56*slew_bearing_z_m + y_W_m;  // slew_bearing_y_W_m
  y[83] = cse57*slew_bearing_y_m + cse58*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;  // slew_bearing_z_W_m
}

void initialize(Model& m) noexcept {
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

void derivatives(const Model& m, States& dX) noexcept {
  derivatives_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),
                  reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&dX));
}

void step(Model& m) noexcept {
  if (m.error_status != nullptr) return;
  outputs(m);
  const double h = kBakedStep_s;
  const double t = m.t_s;
  double* x = reinterpret_cast<double*>(&m.X);
  const double* u = reinterpret_cast<const double*>(&m.U);
  const double* p = reinterpret_cast<const double*>(&m.P);
  double k[4][kNumStates];
  double xs[kNumStates];
  derivatives_raw(t, x, u, p, k[0]);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * (0.5 * k[0][i]);
  derivatives_raw(t + 0.5 * h, xs, u, p, k[1]);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * (0.5 * k[1][i]);
  derivatives_raw(t + 0.5 * h, xs, u, p, k[2]);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * (1.0 * k[2][i]);
  derivatives_raw(t + 1.0 * h, xs, u, p, k[3]);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * ((1.0/6.0) * k[0][i] + (1.0/3.0) * k[1][i] + (1.0/3.0) * k[2][i] + (1.0/6.0) * k[3][i]);
  for (int i = 0; i < kNumStates; ++i) {
    if (!std::isfinite(xs[i])) {
      m.error_status = "non-finite state";
      return;
    }
  }
  for (int i = 0; i < kNumStates; ++i) x[i] = xs[i];
  ++m.tick;
  m.t_s = static_cast<double>(m.tick) * h;
}

void terminate(Model& m) noexcept { (void)m; }

const ModelInfo& info() noexcept {
  static constexpr ModelInfo kInfo{
      "vehicle",
      "Nonlinear 3D truck: chassis, two 2D axle suspensions, four wheels with a linear tire (paper: Das Modell des Fahrzeugs)",
      "codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml",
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
      &derivatives_raw,
      &outputs_raw,
      ModelKind::kContinuous,
      nullptr,
  };
  return kInfo;
}

}  // namespace vmsim::gen::vehicle
