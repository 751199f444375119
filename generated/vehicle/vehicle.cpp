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
    {"energy_kinetic_J", "J", "kinetic energy of all bodies and the wheels' spin"},
    {"energy_potential_J", "J", "gravity potential (zero at the road) plus the elastic energy of springs, stops, tires and bristles"},
    {"energy_mechanical_J", "J", "kinetic + potential energy"},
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

void update_derived_raw(double* p) noexcept {
  (void)p;
  const double cog_to_front_axle_m = p[8];
  const double wheelbase_m = p[7];
  const double cse0 = cog_to_front_axle_m - wheelbase_m;
  const double cse1 = -cse0;
  const double chassis_mass_kg = p[3];
  const double cse2 = chassis_mass_kg/wheelbase_m;
  const double cse3 = cse1*cse2;
  const double gravity_mps2 = p[0];
  const double cse4 = (0.5)*gravity_mps2;
  const double front_axle_mass_kg = p[12];
  const double cse5 = cog_to_front_axle_m*cse2;
  const double rear_axle_mass_kg = p[13];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_rear_npm = p[21];
  const double cog_height_m = p[9];
  const double roll_centre_height_front_m = p[10];
  const double cse6 = cog_height_m - roll_centre_height_front_m;
  const double roll_centre_height_rear_m = p[11];
  const double cse7 = cog_height_m - roll_centre_height_rear_m;
  const double tire_vertical_stiffness_npm = p[32];
  const double tire_radius_m = p[30];
  const double cse8 = -tire_radius_m;
  const double cse9 = cse8 + roll_centre_height_front_m;
  const double tire_rolling_radius_m = p[31];
  const double slip_speed_threshold_mps = p[44];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_standstill_speed_mps = p[39];
  const double brake_presliding_angle_rad = p[46];
  const double cse10 = cse8 + roll_centre_height_rear_m;
  const double road_grade_rad = p[1];
  const double road_bank_rad = p[2];
  const double cse11 = gravity_mps2*std::cos(road_grade_rad);
  const double tire_rolling_resistance = p[43];
  const double wheel_spin_inertia_kgm2 = p[45];
  const double steering_ratio = p[49];
  const double steering_time_constant_s = p[50];
  p[56] = cse3*cse4;  // derived0
  p[57] = cse4*(cse3 + front_axle_mass_kg);  // derived1
  p[58] = cse4*cse5;  // derived2
  p[59] = cse4*(cse5 + rear_axle_mass_kg);  // derived3
  p[60] = (spring_rate_front_npm*spring_rate_front_npm);  // derived4
  p[61] = (spring_rate_rear_npm*spring_rate_rear_npm);  // derived5
  p[62] = -cse6;  // derived6
  p[63] = cse6;  // derived7
  p[64] = -cse7;  // derived8
  p[65] = cse0;  // derived9
  p[66] = cse7;  // derived10
  p[67] = cse1;  // derived11
  p[68] = (1.0/tire_vertical_stiffness_npm);  // derived12
  p[69] = -cse9;  // derived13
  p[70] = (tire_rolling_radius_m*tire_rolling_radius_m);  // derived14
  p[71] = (slip_speed_threshold_mps*slip_speed_threshold_mps);  // derived15
  p[72] = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);  // derived16
  p[73] = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);  // derived17
  p[74] = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));  // derived18
  p[75] = (1.0/brake_presliding_angle_rad);  // derived19
  p[76] = -cse10;  // derived20
  p[77] = cse10;  // derived21
  p[78] = (cse1*cse1);  // derived22
  p[79] = (cse0*cse0);  // derived23
  p[80] = cse9;  // derived24
  p[81] = (cog_to_front_axle_m*cog_to_front_axle_m);  // derived25
  p[82] = gravity_mps2*std::sin(road_grade_rad);  // derived26
  p[83] = cse11*std::cos(road_bank_rad);  // derived27
  p[84] = cse11*std::sin(road_bank_rad);  // derived28
  p[85] = chassis_mass_kg + front_axle_mass_kg + rear_axle_mass_kg;  // derived29
  p[86] = cog_to_front_axle_m*front_axle_mass_kg;  // derived30
  p[87] = cse1*rear_axle_mass_kg;  // derived31
  p[88] = cse0*rear_axle_mass_kg;  // derived32
  p[89] = tire_rolling_radius_m*tire_rolling_resistance;  // derived33
  p[90] = (1.0/wheel_spin_inertia_kgm2);  // derived34
  p[91] = (1.0/steering_ratio);  // derived35
  p[92] = (1.0/steering_time_constant_s);  // derived36
  p[93] = (tire_vertical_stiffness_npm*tire_vertical_stiffness_npm);  // derived37
}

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
  // sines and cosines of the 5 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[13], x[17], x[3], x[4], x[5], 0.0, 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double axle_ixx_kgm2 = p[14];
  const double front_axle_mass_kg = p[12];
  const double derived24 = p[80];
  const double derived12 = p[68];
  const double derived1 = p[57];
  const double front_tire_static_N = derived1;  // [N] static load of one tire
  const double cse62 = derived12*front_tire_static_N;
  const double cse214 = cse62 + derived24;
  const double cse215 = axle_ixx_kgm2 + (cse214*cse214)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_00 = cse215;
  const double c_front_axle_roll = trig_cos[0];
  const double cse216 = cse214*front_axle_mass_kg;
  const double cse217 = c_front_axle_roll*cse216;
  const double Ic_front_axle_in_parent_04 = cse217;
  const double derived7 = p[63];
  const double front_axle_heave_m = x[12];
  const double cse19 = -front_axle_heave_m;
  const double cse57 = cse19 + derived7;
  const double s_front_axle_roll = trig_sin[0];
  const double cse219 = (s_front_axle_roll*s_front_axle_roll);
  const double cse220 = (c_front_axle_roll*c_front_axle_roll);
  const double Ic_front_axle_in_parent_44 = cse219*front_axle_mass_kg + cse220*front_axle_mass_kg;
  const double cse223 = Ic_front_axle_in_parent_04 + Ic_front_axle_in_parent_44*cse57;
  const double Ic_front_axle_slider_in_parent_00 = Ic_front_axle_in_parent_00 + Ic_front_axle_in_parent_04*cse57 + cse223*cse57;
  const double rear_axle_mass_kg = p[13];
  const double derived21 = p[77];
  const double derived3 = p[59];
  const double rear_tire_static_N = derived3;  // [N] static load of one tire
  const double cse136 = derived12*rear_tire_static_N;
  const double cse202 = cse136 + derived21;
  const double cse203 = axle_ixx_kgm2 + (cse202*cse202)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_00 = cse203;
  const double c_rear_axle_roll = trig_cos[1];
  const double cse204 = cse202*rear_axle_mass_kg;
  const double cse205 = c_rear_axle_roll*cse204;
  const double Ic_rear_axle_in_parent_04 = cse205;
  const double derived10 = p[66];
  const double rear_axle_heave_m = x[16];
  const double cse38 = -rear_axle_heave_m;
  const double cse59 = cse38 + derived10;
  const double s_rear_axle_roll = trig_sin[1];
  const double cse207 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse208 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ic_rear_axle_in_parent_44 = cse207*rear_axle_mass_kg + cse208*rear_axle_mass_kg;
  const double cse211 = Ic_rear_axle_in_parent_04 + Ic_rear_axle_in_parent_44*cse59;
  const double Ic_rear_axle_slider_in_parent_00 = Ic_rear_axle_in_parent_00 + Ic_rear_axle_in_parent_04*cse59 + cse211*cse59;
  const double chassis_ixx_kgm2 = p[4];
  const double cse218 = cse216*s_front_axle_roll;
  const double Ic_front_axle_in_parent_05 = cse218;
  const double cog_to_front_axle_m = p[8];
  const double Ic_front_axle_slider_in_parent_01 = -Ic_front_axle_in_parent_05*cog_to_front_axle_m;
  const double cse206 = cse204*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_05 = cse206;
  const double derived11 = p[67];
  const double Ic_rear_axle_slider_in_parent_01 = Ic_rear_axle_in_parent_05*derived11;
  const double axle_izz_kgm2 = p[16];
  const double axle_iyy_kgm2 = p[15];
  const double derived13 = p[69];
  const double cse63 = cse62 - derived13;
  const double cse64 = -cse63;
  const double cse221 = axle_iyy_kgm2 + (cse64*cse64)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_11 = axle_izz_kgm2*cse219 + cse220*cse221;
  const double cse222 = cse64*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_13 = c_front_axle_roll*cse222;
  const double derived6 = p[62];
  const double cse56 = derived6 + front_axle_heave_m;
  const double derived25 = p[81];
  const double cse224 = Ic_front_axle_in_parent_44*derived25;
  const double cse225 = Ic_front_axle_in_parent_13 + cse56*front_axle_mass_kg;
  const double Ic_front_axle_slider_in_parent_11 = Ic_front_axle_in_parent_11 + Ic_front_axle_in_parent_13*cse56 + cse224 + cse225*cse56;
  const double derived20 = p[76];
  const double cse137 = cse136 - derived20;
  const double cse138 = -cse137;
  const double cse209 = axle_iyy_kgm2 + (cse138*cse138)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_11 = axle_izz_kgm2*cse207 + cse208*cse209;
  const double cse210 = cse138*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_13 = c_rear_axle_roll*cse210;
  const double derived22 = p[78];
  const double derived8 = p[64];
  const double cse58 = derived8 + rear_axle_heave_m;
  const double cse212 = Ic_rear_axle_in_parent_13 + cse58*rear_axle_mass_kg;
  const double Ic_rear_axle_slider_in_parent_11 = Ic_rear_axle_in_parent_11 + Ic_rear_axle_in_parent_13*cse58 + Ic_rear_axle_in_parent_44*derived22 + cse212*cse58;
  const double chassis_iyy_kgm2 = p[5];
  const double Ic_front_axle_slider_in_parent_02 = cog_to_front_axle_m*cse223;
  const double derived9 = p[65];
  const double Ic_rear_axle_slider_in_parent_02 = cse211*derived9;
  const double Ic_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*cse221*s_front_axle_roll;
  const double Ic_front_axle_in_parent_23 = cse222*s_front_axle_roll;
  const double Ic_front_axle_slider_in_parent_12 = Ic_front_axle_in_parent_12 + Ic_front_axle_in_parent_23*cse56;
  const double Ic_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*cse209*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_23 = cse210*s_rear_axle_roll;
  const double Ic_rear_axle_slider_in_parent_12 = Ic_rear_axle_in_parent_12 + Ic_rear_axle_in_parent_23*cse58;
  const double Ic_front_axle_in_parent_22 = axle_izz_kgm2*cse220 + cse219*cse221;
  const double Ic_front_axle_slider_in_parent_22 = Ic_front_axle_in_parent_22 + cse224;
  const double Ic_rear_axle_in_parent_22 = axle_izz_kgm2*cse208 + cse207*cse209;
  const double derived23 = p[79];
  const double Ic_rear_axle_slider_in_parent_22 = Ic_rear_axle_in_parent_22 + Ic_rear_axle_in_parent_44*derived23;
  const double chassis_izz_kgm2 = p[6];
  const double Ic_front_axle_slider_in_parent_13 = cse225;
  const double Ic_rear_axle_slider_in_parent_13 = cse212;
  const double derived29 = p[85];
  const double Ic_front_axle_slider_in_parent_04 = cse223;
  const double Ic_rear_axle_slider_in_parent_04 = cse211;
  const double cse226 = Ic_front_axle_in_parent_44*cog_to_front_axle_m;
  const double Ic_front_axle_slider_in_parent_24 = cse226;
  const double Ic_rear_axle_slider_in_parent_24 = Ic_rear_axle_in_parent_44*derived9;
  const double chassis_mass_kg = p[3];
  const double cse269 = Ic_front_axle_in_parent_44 + Ic_rear_axle_in_parent_44 + chassis_mass_kg;
  const double cse227 = -cse226;
  const double Ic_front_axle_slider_in_parent_15 = cse227;
  const double cse213 = Ic_rear_axle_in_parent_44*derived11;
  const double Ic_rear_axle_slider_in_parent_15 = cse213;
  const double derived30 = p[86];
  const double cse270 = cse214*derived30;
  const double derived31 = p[87];
  const double derived32 = p[88];
  const double base_force_y_C_N = u[10];
  const double base_force_z_C_N = u[11];
  const double base_moment_x_C_Nm = u[12];
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived26 = p[82];
  const double derived27 = p[83];
  const double derived28 = p[84];
  const double c_yaw = trig_cos[2];
  const double s_pitch = trig_sin[3];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double s_yaw = trig_sin[2];
  const double cse46 = c_roll*s_yaw;
  const double cse47 = c_yaw*s_pitch*s_roll - cse46;
  const double cse48 = s_roll*s_yaw;
  const double cse49 = c_roll*c_yaw;
  const double cse52 = cse48*s_pitch + cse49;
  const double c_pitch = trig_cos[3];
  const double cse54 = c_pitch*s_roll;
  const double cse231 = cse47*derived26 - cse52*derived28 + cse54*derived27;
  const double a_front_axle_slider_4 = cse231 - front_axle_heave_rate_mps*wx_B_radps;
  const double cse50 = cse48 + cse49*s_pitch;
  const double cse53 = -c_yaw*s_roll + cse46*s_pitch;
  const double cse55 = c_pitch*c_roll;
  const double cse232 = cse50*derived26 - cse53*derived28 + cse55*derived27;
  const double a_front_axle_slider_5 = cse232;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse57*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + front_axle_roll_rate_radps*v_front_axle_5;
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double R_W_front_axle_slider_21 = cse54;
  const double R_W_front_axle_slider_22 = cse55;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double track_front_m = p[17];
  const double cse60 = (0.5)*track_front_m;
  const double cse61 = R_W_front_axle_21*cse60;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double z_W_m = x[2];
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse55*cse56 + z_W_m;
  const double cse65 = R_W_front_axle_22*cse64 + p_W_front_axle_slider_2;
  const double wheel_height_fl_m = cse61 + cse65;  // [m] front left wheel centre above the road
  const double cse79 = -R_W_front_axle_21*wheel_height_fl_m + cse60;
  const double cse81 = -R_W_front_axle_22*wheel_height_fl_m - cse63;
  const double wheel_height_fr_m = -cse61 + cse65;  // [m] front right wheel centre above the road
  const double cse110 = -R_W_front_axle_21*wheel_height_fr_m - cse60;
  const double cse112 = -R_W_front_axle_22*wheel_height_fr_m - cse63;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse251 = v_front_axle_1*v_front_axle_2;
  const double vx_B_mps = x[9];
  const double v_front_axle_slider_3 = cse56*wy_B_radps + vx_B_mps;
  const double cse252 = front_axle_mass_kg*v_front_axle_slider_3;
  const double tire_vertical_stiffness_npm = p[32];
  const double tire_vertical_damping_nspm = p[33];
  const double cse66 = cse60*v_front_axle_0;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double cse67 = cse64*v_front_axle_0;
  const double cse68 = R_W_front_axle_21*(-cse67 + v_front_axle_4);
  const double cse69 = cse60*v_front_axle_2;
  const double cse70 = cse64*v_front_axle_1;
  const double cse71 = cse70 + v_front_axle_slider_3;
  const double wheel_height_rate_fl_mps = R_W_front_axle_22*(cse66 + v_front_axle_5) + cse68 - s_pitch*(-cse69 + cse71);  // [m/s]
  const double cse72 = tire_vertical_damping_nspm*wheel_height_rate_fl_mps;
  const double tire_radius_m = p[30];
  const double cse73 = tire_radius_m - wheel_height_fl_m;
  const double Fz_fl_N = -0.5*cse72 + (0.5)*cse73*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse72 + cse73*tire_vertical_stiffness_npm)*(-cse72 + cse73*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front left wheel load (lift-off at 0)
  const double R_W_front_axle_slider_01 = cse47;
  const double R_W_front_axle_slider_02 = cse50;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse52;
  const double R_W_front_axle_slider_12 = cse53;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double derived15 = p[71];
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double cse51 = c_pitch*s_yaw;
  const double R_W_front_axle_slider_10 = cse51;
  const double cse78 = s_pitch*wheel_height_fl_m;
  const double cse80 = -cse78*v_front_axle_1 + cse79*v_front_axle_0 + v_front_axle_5;
  const double cse82 = cse78*v_front_axle_2 - cse81*v_front_axle_0 + v_front_axle_4;
  const double cse83 = -cse79*v_front_axle_2 + cse81*v_front_axle_1 + v_front_axle_slider_3;
  const double cse84 = R_W_front_axle_11*cse82 + R_W_front_axle_12*cse80 + R_W_front_axle_slider_10*cse83;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
  const double cse43 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse44 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse44/(-cse43 + wheelbase_m);
  const double cse74 = (1.0/std::sqrt((tan_steer_fl*tan_steer_fl) + 1.0));
  const double cse75 = cse74*tan_steer_fl;
  const double cse76 = cse51*cse74 + cse52*cse75;
  const double cse45 = c_pitch*c_yaw;
  const double cse77 = cse45*cse74 + cse47*cse75;
  const double heading_norm_fl = std::sqrt((cse76*cse76) + (cse77*cse77));
  const double cse85 = (1.0/heading_norm_fl);
  const double cse86 = cse76*cse85;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse45;
  const double cse87 = R_W_front_axle_01*cse82 + R_W_front_axle_02*cse80 + R_W_front_axle_slider_00*cse83;
  const double cse88 = cse77*cse85;
  const double contact_vx_fl_mps = cse84*cse86 + cse87*cse88;  // [m/s] contact point speed along the wheel
  const double cse89 = (contact_vx_fl_mps*contact_vx_fl_mps);
  const double derived14 = p[70];
  const double wheel_speed_fl_radps = x[20];
  const double cse90 = (wheel_speed_fl_radps*wheel_speed_fl_radps);
  const double cse91 = cse90*derived14;
  const double slip_speed_fl_mps = std::sqrt((0.5)*cse89 + (0.5)*cse91 + derived15 + (0.5)*std::sqrt(((cse89 - cse91)*(cse89 - cse91)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double tire_rolling_radius_m = p[31];
  const double cse93 = contact_vx_fl_mps - tire_rolling_radius_m*wheel_speed_fl_radps;
  const double tire_defl_x_fl_m = x[24];
  const double tire_long_stiffness_npm = p[34];
  const double cse95 = tire_defl_x_fl_m*tire_long_stiffness_npm;
  const double tire_slip_stiffness_per_load = p[40];
  const double derived16 = p[72];
  const double derived17 = p[73];
  const double cse92 = (1.0/slip_speed_fl_mps);
  const double slip_x_fl = -cse92*cse93;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fl_mps = cse84*cse88 - cse86*cse87;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fl = -contact_vy_fl_mps*cse92;  // [1] lateral slip (~ -tan alpha)
  const double tire_friction_coefficient = p[42];
  const double cse94 = (Fz_fl_N*Fz_fl_N);
  const double friction_factor_fl = (1.0/std::sqrt(1.0 + (cse94*derived16*(slip_x_fl*slip_x_fl) + cse94*derived17*(slip_y_fl*slip_y_fl) + 1.0)/((Fz_fl_N*tire_friction_coefficient + 1.0)*(Fz_fl_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse96 = Fz_fl_N*friction_factor_fl;
  const double cse97 = cse96*tire_slip_stiffness_per_load;
  const double tire_long_damping_nspm = p[36];
  const double derived18 = p[74];
  const double tire_standstill_damping_nspm = p[38];
  const double cse98 = tire_standstill_damping_nspm/(derived18*((contact_vy_fl_mps*contact_vy_fl_mps) + cse89) + 1.0);
  const double cse99 = cse98 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fl_mps = (-cse93*cse97 - cse95*slip_speed_fl_mps)/(cse97 + cse99*slip_speed_fl_mps);  // [m/s]
  const double Fx_fl_N = cse95 + cse99*tire_defl_rate_x_fl_mps;  // [N] front left tire force along the wheel heading
  const double tire_defl_y_fl_m = x[28];
  const double tire_lat_stiffness_npm = p[35];
  const double cse100 = tire_defl_y_fl_m*tire_lat_stiffness_npm;
  const double tire_cornering_stiffness_per_load = p[41];
  const double cse101 = cse96*tire_cornering_stiffness_per_load;
  const double tire_lat_damping_nspm = p[37];
  const double cse102 = cse98 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fl_mps = (-contact_vy_fl_mps*cse101 - cse100*slip_speed_fl_mps)/(cse101 + cse102*slip_speed_fl_mps);  // [m/s]
  const double Fy_fl_N = cse100 + cse102*tire_defl_rate_y_fl_mps;  // [N] front left tire force to the wheel's left
  const double cse253 = Fx_fl_N*cse86 + Fy_fl_N*cse88;
  const double cse254 = Fx_fl_N*cse88 - Fy_fl_N*cse86;
  const double cse255 = Fz_fl_N*R_W_front_axle_22 + R_W_front_axle_02*cse254 + R_W_front_axle_12*cse253;
  const double wheel_height_rate_fr_mps = R_W_front_axle_22*(-cse66 + v_front_axle_5) + cse68 - s_pitch*(cse69 + cse71);  // [m/s]
  const double cse103 = tire_vertical_damping_nspm*wheel_height_rate_fr_mps;
  const double cse104 = tire_radius_m - wheel_height_fr_m;
  const double Fz_fr_N = -0.5*cse103 + (0.5)*cse104*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse103 + cse104*tire_vertical_stiffness_npm)*(-cse103 + cse104*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front right wheel load (lift-off at 0)
  const double cse109 = s_pitch*wheel_height_fr_m;
  const double cse111 = -cse109*v_front_axle_1 + cse110*v_front_axle_0 + v_front_axle_5;
  const double cse113 = cse109*v_front_axle_2 - cse112*v_front_axle_0 + v_front_axle_4;
  const double cse114 = -cse110*v_front_axle_2 + cse112*v_front_axle_1 + v_front_axle_slider_3;
  const double cse115 = R_W_front_axle_11*cse113 + R_W_front_axle_12*cse111 + R_W_front_axle_slider_10*cse114;
  const double tan_steer_fr = cse44/(cse43 + wheelbase_m);
  const double cse105 = (1.0/std::sqrt((tan_steer_fr*tan_steer_fr) + 1.0));
  const double cse106 = cse105*tan_steer_fr;
  const double cse107 = cse105*cse51 + cse106*cse52;
  const double cse108 = cse105*cse45 + cse106*cse47;
  const double heading_norm_fr = std::sqrt((cse107*cse107) + (cse108*cse108));
  const double cse116 = (1.0/heading_norm_fr);
  const double cse117 = cse107*cse116;
  const double cse118 = R_W_front_axle_01*cse113 + R_W_front_axle_02*cse111 + R_W_front_axle_slider_00*cse114;
  const double cse119 = cse108*cse116;
  const double contact_vx_fr_mps = cse115*cse117 + cse118*cse119;  // [m/s] contact point speed along the wheel
  const double cse120 = (contact_vx_fr_mps*contact_vx_fr_mps);
  const double wheel_speed_fr_radps = x[21];
  const double cse121 = (wheel_speed_fr_radps*wheel_speed_fr_radps);
  const double cse122 = cse121*derived14;
  const double slip_speed_fr_mps = std::sqrt((0.5)*cse120 + (0.5)*cse122 + derived15 + (0.5)*std::sqrt(((cse120 - cse122)*(cse120 - cse122)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse124 = contact_vx_fr_mps - tire_rolling_radius_m*wheel_speed_fr_radps;
  const double tire_defl_x_fr_m = x[25];
  const double cse126 = tire_defl_x_fr_m*tire_long_stiffness_npm;
  const double cse123 = (1.0/slip_speed_fr_mps);
  const double slip_x_fr = -cse123*cse124;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fr_mps = cse115*cse119 - cse117*cse118;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fr = -contact_vy_fr_mps*cse123;  // [1] lateral slip (~ -tan alpha)
  const double cse125 = (Fz_fr_N*Fz_fr_N);
  const double friction_factor_fr = (1.0/std::sqrt(1.0 + (cse125*derived16*(slip_x_fr*slip_x_fr) + cse125*derived17*(slip_y_fr*slip_y_fr) + 1.0)/((Fz_fr_N*tire_friction_coefficient + 1.0)*(Fz_fr_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse127 = Fz_fr_N*friction_factor_fr;
  const double cse128 = cse127*tire_slip_stiffness_per_load;
  const double cse129 = tire_standstill_damping_nspm/(derived18*((contact_vy_fr_mps*contact_vy_fr_mps) + cse120) + 1.0);
  const double cse130 = cse129 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fr_mps = (-cse124*cse128 - cse126*slip_speed_fr_mps)/(cse128 + cse130*slip_speed_fr_mps);  // [m/s]
  const double Fx_fr_N = cse126 + cse130*tire_defl_rate_x_fr_mps;  // [N] front right tire force along the wheel heading
  const double tire_defl_y_fr_m = x[29];
  const double cse131 = tire_defl_y_fr_m*tire_lat_stiffness_npm;
  const double cse132 = cse127*tire_cornering_stiffness_per_load;
  const double cse133 = cse129 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fr_mps = (-contact_vy_fr_mps*cse132 - cse131*slip_speed_fr_mps)/(cse132 + cse133*slip_speed_fr_mps);  // [m/s]
  const double Fy_fr_N = cse131 + cse133*tire_defl_rate_y_fr_mps;  // [N] front right tire force to the wheel's left
  const double cse256 = Fx_fr_N*cse117 + Fy_fr_N*cse119;
  const double cse257 = Fx_fr_N*cse119 - Fy_fr_N*cse117;
  const double cse258 = Fz_fr_N*R_W_front_axle_22 + R_W_front_axle_02*cse257 + R_W_front_axle_12*cse256;
  const double cse259 = Fz_fl_N*R_W_front_axle_21 + R_W_front_axle_01*cse254 + R_W_front_axle_11*cse253;
  const double cse260 = Fz_fr_N*R_W_front_axle_21 + R_W_front_axle_01*cse257 + R_W_front_axle_11*cse256;
  const double cse261 = -a_front_axle_4*cse214*front_axle_mass_kg - axle_izz_kgm2*cse251 + cse110*cse258 - cse112*cse260 + cse216*v_front_axle_0*v_front_axle_5 + cse221*cse251 + cse252*cse64*v_front_axle_2 + cse255*cse79 - cse259*cse81;
  const double f_front_axle_0 = -cse261;
  const double cse265 = front_axle_mass_kg*v_front_axle_5;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg - cse259 - cse260 - cse265*v_front_axle_0 + cse64*front_axle_mass_kg*v_front_axle_1*v_front_axle_2 + front_axle_mass_kg*v_front_axle_2*v_front_axle_slider_3;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - front_axle_roll_rate_radps*v_front_axle_4;
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg + cse214*front_axle_mass_kg*(v_front_axle_0*v_front_axle_0) - cse222*(v_front_axle_1*v_front_axle_1) - cse252*v_front_axle_1 - cse255 - cse258 + front_axle_mass_kg*v_front_axle_0*v_front_axle_4;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double rear_axle_heave_rate_mps = x[18];
  const double a_rear_axle_slider_4 = cse231 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_5 = cse232;
  const double rear_axle_roll_rate_radps = x[19];
  const double v_rear_axle_slider_4 = cse59*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + rear_axle_roll_rate_radps*v_rear_axle_5;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double R_W_rear_axle_slider_21 = cse54;
  const double R_W_rear_axle_slider_22 = cse55;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double track_rear_m = p[18];
  const double cse134 = (0.5)*track_rear_m;
  const double cse135 = R_W_rear_axle_21*cse134;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double p_W_rear_axle_slider_2 = cse55*cse58 - derived9*s_pitch + z_W_m;
  const double cse139 = R_W_rear_axle_22*cse138 + p_W_rear_axle_slider_2;
  const double wheel_height_rl_m = cse135 + cse139;  // [m] rear left wheel centre above the road
  const double cse151 = -R_W_rear_axle_21*wheel_height_rl_m + cse134;
  const double cse153 = -R_W_rear_axle_22*wheel_height_rl_m - cse137;
  const double wheel_height_rr_m = -cse135 + cse139;  // [m] rear right wheel centre above the road
  const double cse178 = -R_W_rear_axle_21*wheel_height_rr_m - cse134;
  const double cse180 = -R_W_rear_axle_22*wheel_height_rr_m - cse137;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse233 = v_rear_axle_1*v_rear_axle_2;
  const double v_rear_axle_slider_3 = cse58*wy_B_radps + vx_B_mps;
  const double cse234 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse140 = cse134*v_rear_axle_0;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double cse141 = cse138*v_rear_axle_0;
  const double cse142 = R_W_rear_axle_21*(-cse141 + v_rear_axle_4);
  const double cse143 = cse134*v_rear_axle_2;
  const double cse144 = cse138*v_rear_axle_1;
  const double cse145 = cse144 + v_rear_axle_slider_3;
  const double wheel_height_rate_rl_mps = R_W_rear_axle_22*(cse140 + v_rear_axle_5) + cse142 - s_pitch*(-cse143 + cse145);  // [m/s]
  const double cse146 = tire_vertical_damping_nspm*wheel_height_rate_rl_mps;
  const double cse147 = tire_radius_m - wheel_height_rl_m;
  const double Fz_rl_N = -0.5*cse146 + (0.5)*cse147*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse146 + cse147*tire_vertical_stiffness_npm)*(-cse146 + cse147*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear left wheel load (lift-off at 0)
  const double R_W_rear_axle_slider_01 = cse47;
  const double R_W_rear_axle_slider_02 = cse50;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse52;
  const double R_W_rear_axle_slider_12 = cse53;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse45;
  const double cse150 = s_pitch*wheel_height_rl_m;
  const double cse152 = -cse150*v_rear_axle_1 + cse151*v_rear_axle_0 + v_rear_axle_5;
  const double cse154 = cse150*v_rear_axle_2 - cse153*v_rear_axle_0 + v_rear_axle_4;
  const double cse155 = -cse151*v_rear_axle_2 + cse153*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse156 = R_W_rear_axle_01*cse154 + R_W_rear_axle_02*cse152 + R_W_rear_axle_slider_00*cse155;
  const double cse148 = (c_pitch*c_pitch);
  const double cse149 = std::sqrt((c_yaw*c_yaw)*cse148 + cse148*(s_yaw*s_yaw));
  const double heading_norm_rl = cse149;
  const double cse157 = (1.0/heading_norm_rl);
  const double cse158 = cse157*cse45;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_slider_10 = cse51;
  const double cse159 = R_W_rear_axle_11*cse154 + R_W_rear_axle_12*cse152 + R_W_rear_axle_slider_10*cse155;
  const double cse160 = cse157*cse51;
  const double contact_vx_rl_mps = cse156*cse158 + cse159*cse160;  // [m/s] contact point speed along the wheel
  const double cse161 = (contact_vx_rl_mps*contact_vx_rl_mps);
  const double wheel_speed_rl_radps = x[22];
  const double cse162 = (wheel_speed_rl_radps*wheel_speed_rl_radps);
  const double cse163 = cse162*derived14;
  const double slip_speed_rl_mps = std::sqrt((0.5)*cse161 + (0.5)*cse163 + derived15 + (0.5)*std::sqrt(((cse161 - cse163)*(cse161 - cse163)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse165 = contact_vx_rl_mps - tire_rolling_radius_m*wheel_speed_rl_radps;
  const double tire_defl_x_rl_m = x[26];
  const double cse167 = tire_defl_x_rl_m*tire_long_stiffness_npm;
  const double cse164 = (1.0/slip_speed_rl_mps);
  const double slip_x_rl = -cse164*cse165;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rl_mps = -cse156*cse160 + cse158*cse159;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rl = -contact_vy_rl_mps*cse164;  // [1] lateral slip (~ -tan alpha)
  const double cse166 = (Fz_rl_N*Fz_rl_N);
  const double friction_factor_rl = (1.0/std::sqrt(1.0 + (cse166*derived16*(slip_x_rl*slip_x_rl) + cse166*derived17*(slip_y_rl*slip_y_rl) + 1.0)/((Fz_rl_N*tire_friction_coefficient + 1.0)*(Fz_rl_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse168 = Fz_rl_N*friction_factor_rl;
  const double cse169 = cse168*tire_slip_stiffness_per_load;
  const double cse170 = tire_standstill_damping_nspm/(derived18*((contact_vy_rl_mps*contact_vy_rl_mps) + cse161) + 1.0);
  const double cse171 = cse170 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rl_mps = (-cse165*cse169 - cse167*slip_speed_rl_mps)/(cse169 + cse171*slip_speed_rl_mps);  // [m/s]
  const double Fx_rl_N = cse167 + cse171*tire_defl_rate_x_rl_mps;  // [N] rear left tire force along the wheel heading
  const double tire_defl_y_rl_m = x[30];
  const double cse172 = tire_defl_y_rl_m*tire_lat_stiffness_npm;
  const double cse173 = cse168*tire_cornering_stiffness_per_load;
  const double cse174 = cse170 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rl_mps = (-contact_vy_rl_mps*cse173 - cse172*slip_speed_rl_mps)/(cse173 + cse174*slip_speed_rl_mps);  // [m/s]
  const double Fy_rl_N = cse172 + cse174*tire_defl_rate_y_rl_mps;  // [N] rear left tire force to the wheel's left
  const double cse235 = Fx_rl_N*cse160 + Fy_rl_N*cse158;
  const double cse236 = Fx_rl_N*cse158 - Fy_rl_N*cse160;
  const double cse237 = Fz_rl_N*R_W_rear_axle_22 + R_W_rear_axle_02*cse236 + R_W_rear_axle_12*cse235;
  const double wheel_height_rate_rr_mps = R_W_rear_axle_22*(-cse140 + v_rear_axle_5) + cse142 - s_pitch*(cse143 + cse145);  // [m/s]
  const double cse175 = tire_vertical_damping_nspm*wheel_height_rate_rr_mps;
  const double cse176 = tire_radius_m - wheel_height_rr_m;
  const double Fz_rr_N = -0.5*cse175 + (0.5)*cse176*tire_vertical_stiffness_npm + (0.5)*std::sqrt(((-cse175 + cse176*tire_vertical_stiffness_npm)*(-cse175 + cse176*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear right wheel load (lift-off at 0)
  const double cse177 = s_pitch*wheel_height_rr_m;
  const double cse179 = -cse177*v_rear_axle_1 + cse178*v_rear_axle_0 + v_rear_axle_5;
  const double cse181 = cse177*v_rear_axle_2 - cse180*v_rear_axle_0 + v_rear_axle_4;
  const double cse182 = -cse178*v_rear_axle_2 + cse180*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse183 = R_W_rear_axle_01*cse181 + R_W_rear_axle_02*cse179 + R_W_rear_axle_slider_00*cse182;
  const double heading_norm_rr = cse149;
  const double cse184 = (1.0/heading_norm_rr);
  const double cse185 = cse184*cse45;
  const double cse186 = R_W_rear_axle_11*cse181 + R_W_rear_axle_12*cse179 + R_W_rear_axle_slider_10*cse182;
  const double cse187 = cse184*cse51;
  const double contact_vx_rr_mps = cse183*cse185 + cse186*cse187;  // [m/s] contact point speed along the wheel
  const double cse188 = (contact_vx_rr_mps*contact_vx_rr_mps);
  const double wheel_speed_rr_radps = x[23];
  const double cse189 = (wheel_speed_rr_radps*wheel_speed_rr_radps);
  const double cse190 = cse189*derived14;
  const double slip_speed_rr_mps = std::sqrt((0.5)*cse188 + (0.5)*cse190 + derived15 + (0.5)*std::sqrt(((cse188 - cse190)*(cse188 - cse190)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse192 = contact_vx_rr_mps - tire_rolling_radius_m*wheel_speed_rr_radps;
  const double tire_defl_x_rr_m = x[27];
  const double cse194 = tire_defl_x_rr_m*tire_long_stiffness_npm;
  const double cse191 = (1.0/slip_speed_rr_mps);
  const double slip_x_rr = -cse191*cse192;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rr_mps = -cse183*cse187 + cse185*cse186;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rr = -contact_vy_rr_mps*cse191;  // [1] lateral slip (~ -tan alpha)
  const double cse193 = (Fz_rr_N*Fz_rr_N);
  const double friction_factor_rr = (1.0/std::sqrt(1.0 + (cse193*derived16*(slip_x_rr*slip_x_rr) + cse193*derived17*(slip_y_rr*slip_y_rr) + 1.0)/((Fz_rr_N*tire_friction_coefficient + 1.0)*(Fz_rr_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse195 = Fz_rr_N*friction_factor_rr;
  const double cse196 = cse195*tire_slip_stiffness_per_load;
  const double cse197 = tire_standstill_damping_nspm/(derived18*((contact_vy_rr_mps*contact_vy_rr_mps) + cse188) + 1.0);
  const double cse198 = cse197 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rr_mps = (-cse192*cse196 - cse194*slip_speed_rr_mps)/(cse196 + cse198*slip_speed_rr_mps);  // [m/s]
  const double Fx_rr_N = cse194 + cse198*tire_defl_rate_x_rr_mps;  // [N] rear right tire force along the wheel heading
  const double tire_defl_y_rr_m = x[31];
  const double cse199 = tire_defl_y_rr_m*tire_lat_stiffness_npm;
  const double cse200 = cse195*tire_cornering_stiffness_per_load;
  const double cse201 = cse197 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rr_mps = (-contact_vy_rr_mps*cse200 - cse199*slip_speed_rr_mps)/(cse200 + cse201*slip_speed_rr_mps);  // [m/s]
  const double Fy_rr_N = cse199 + cse201*tire_defl_rate_y_rr_mps;  // [N] rear right tire force to the wheel's left
  const double cse238 = Fx_rr_N*cse187 + Fy_rr_N*cse185;
  const double cse239 = Fx_rr_N*cse185 - Fy_rr_N*cse187;
  const double cse240 = Fz_rr_N*R_W_rear_axle_22 + R_W_rear_axle_02*cse239 + R_W_rear_axle_12*cse238;
  const double cse241 = Fz_rl_N*R_W_rear_axle_21 + R_W_rear_axle_01*cse236 + R_W_rear_axle_11*cse235;
  const double cse242 = Fz_rr_N*R_W_rear_axle_21 + R_W_rear_axle_01*cse239 + R_W_rear_axle_11*cse238;
  const double cse243 = -a_rear_axle_4*cse202*rear_axle_mass_kg - axle_izz_kgm2*cse233 + cse138*cse234*v_rear_axle_2 + cse151*cse237 - cse153*cse241 + cse178*cse240 - cse180*cse242 + cse204*v_rear_axle_0*v_rear_axle_5 + cse209*cse233;
  const double f_rear_axle_0 = -cse243;
  const double cse247 = rear_axle_mass_kg*v_rear_axle_5;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse138*rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_2 - cse241 - cse242 - cse247*v_rear_axle_0 + rear_axle_mass_kg*v_rear_axle_2*v_rear_axle_slider_3;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - rear_axle_roll_rate_radps*v_rear_axle_4;
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg + cse202*rear_axle_mass_kg*(v_rear_axle_0*v_rear_axle_0) - cse210*(v_rear_axle_1*v_rear_axle_1) - cse234*v_rear_axle_1 - cse237 - cse240 + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double base_force_x_C_N = u[9];
  const double base_moment_y_C_Nm = u[13];
  const double a_front_axle_1 = front_axle_roll_rate_radps*v_front_axle_2;
  const double cse228 = derived27*s_pitch;
  const double cse229 = cse51*derived28;
  const double cse230 = -cse228 - cse229 + cse45*derived26;
  const double a_front_axle_slider_3 = cse230 + front_axle_heave_rate_mps*wy_B_radps;
  const double cse262 = v_front_axle_0*v_front_axle_2;
  const double cse263 = front_axle_mass_kg*v_front_axle_4;
  const double cse264 = cse263*v_front_axle_2;
  const double cse266 = -Fz_fl_N*s_pitch + R_W_front_axle_slider_00*cse254 + R_W_front_axle_slider_10*cse253;
  const double cse267 = -Fz_fr_N*s_pitch + R_W_front_axle_slider_00*cse257 + R_W_front_axle_slider_10*cse256;
  const double f_front_axle_3 = a_front_axle_1*cse64*front_axle_mass_kg + a_front_axle_slider_3*front_axle_mass_kg - cse216*cse262 - cse264 - cse266 - cse267 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5;
  const double f_front_axle_1 = a_front_axle_1*cse221 + a_front_axle_slider_3*cse64*front_axle_mass_kg - axle_izz_kgm2*cse262 + cse109*cse258 - cse112*cse267 + cse214*cse264 + cse215*cse262 + cse255*cse78 + cse265*cse70 - cse266*cse81;
  const double a_front_axle_2 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 - cse109*cse260 + cse110*cse267 - cse259*cse78 + cse266*cse79 + v_front_axle_0*(cse214*cse252 - cse215*v_front_axle_1) + v_front_axle_1*(cse221*v_front_axle_0 - cse263*cse64) + v_front_axle_4*(-cse216*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse263 + cse67*front_axle_mass_kg);
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse268 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse268;
  const double a_rear_axle_1 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_slider_3 = cse230 + rear_axle_heave_rate_mps*wy_B_radps;
  const double cse244 = v_rear_axle_0*v_rear_axle_2;
  const double cse245 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse246 = cse245*v_rear_axle_2;
  const double cse248 = -Fz_rl_N*s_pitch + R_W_rear_axle_slider_00*cse236 + R_W_rear_axle_slider_10*cse235;
  const double cse249 = -Fz_rr_N*s_pitch + R_W_rear_axle_slider_00*cse239 + R_W_rear_axle_slider_10*cse238;
  const double f_rear_axle_3 = a_rear_axle_1*cse138*rear_axle_mass_kg + a_rear_axle_slider_3*rear_axle_mass_kg - cse204*cse244 - cse246 - cse248 - cse249 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5;
  const double f_rear_axle_1 = a_rear_axle_1*cse209 + a_rear_axle_slider_3*cse138*rear_axle_mass_kg - axle_izz_kgm2*cse244 + cse144*cse247 + cse150*cse237 - cse153*cse248 + cse177*cse240 - cse180*cse249 + cse202*cse246 + cse203*cse244;
  const double a_rear_axle_2 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 - cse150*cse241 + cse151*cse248 - cse177*cse242 + cse178*cse249 + v_rear_axle_0*(cse202*cse234 - cse203*v_rear_axle_1) + v_rear_axle_1*(-cse138*cse245 + cse209*v_rear_axle_0) + v_rear_axle_4*(-cse204*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(cse141*rear_axle_mass_kg - cse245);
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse250 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse250;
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
  const double cse1 = s_front_axle_roll*spring_track_m;
  const double cse2 = (0.5)*cse1;
  const double cse3 = cse2 + front_axle_heave_m;
  const double derived4 = p[60];
  const double derived0 = p[56];
  const double front_spring_static_N = derived0;  // [N] static load of one spring
  const double cse0 = 4.0*spring_rate_quadratic_npm2;
  const double front_spring_preload_m = 2.0*front_spring_static_N/(spring_rate_front_npm + std::sqrt(cse0*front_spring_static_N + derived4));  // [m] static spring compression at the design position
  const double cse4 = cse3 + front_spring_preload_m;
  const double travel_compression_m = p[28];
  const double cse5 = -travel_compression_m;
  const double cse6 = -0.5*travel_compression_m;
  const double cse7 = (0.5)*front_axle_heave_m;
  const double cse8 = (0.25)*cse1;
  const double cse9 = cse7 + cse8;
  const double cse10 = (0.5)*travel_rebound_m;
  const double cse11 = (0.5)*spring_track_m;
  const double cse12 = c_front_axle_roll*cse11;
  const double cse13 = cse12*front_axle_roll_rate_radps;
  const double cse14 = cse13 + front_axle_heave_rate_mps;
  const double cse15 = std::sqrt((cse14*cse14) + (1.0/1000000.0));
  const double cse16 = (0.5)*cse14/cse15;
  const double front_spring_left_N = -bump_stop_rate_npm2*((-cse10 - cse9 + (0.5)*std::sqrt(((-cse3 - travel_rebound_m)*(-cse3 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse10 - cse9 + (0.5)*std::sqrt(((-cse3 - travel_rebound_m)*(-cse3 - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((cse6 + cse9 + (0.5)*std::sqrt(((cse3 + cse5)*(cse3 + cse5)) + (1.0/1000000.0)))*(cse6 + cse9 + (0.5)*std::sqrt(((cse3 + cse5)*(cse3 + cse5)) + (1.0/1000000.0)))) + cse14*(damper_compression_nspm*(cse16 + 0.5)/(cse15*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse16)/(cse15*damper_expansion_degression_spm + 1.0)) + cse4*spring_rate_front_npm + cse4*spring_rate_quadratic_npm2*std::sqrt((cse4*cse4) + (1.0/100000000.0));  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse17 = -cse2 + front_axle_heave_m;
  const double cse18 = cse17 + front_spring_preload_m;
  const double cse20 = cse7 - cse8;
  const double cse21 = -cse13 + front_axle_heave_rate_mps;
  const double cse22 = std::sqrt((cse21*cse21) + (1.0/1000000.0));
  const double cse23 = (0.5)*cse21/cse22;
  const double front_spring_right_N = -bump_stop_rate_npm2*((-cse10 - cse20 + (0.5)*std::sqrt(((-cse17 - travel_rebound_m)*(-cse17 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse10 - cse20 + (0.5)*std::sqrt(((-cse17 - travel_rebound_m)*(-cse17 - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((cse20 + cse6 + (0.5)*std::sqrt(((-cse19 - cse2 - travel_compression_m)*(-cse19 - cse2 - travel_compression_m)) + (1.0/1000000.0)))*(cse20 + cse6 + (0.5)*std::sqrt(((-cse19 - cse2 - travel_compression_m)*(-cse19 - cse2 - travel_compression_m)) + (1.0/1000000.0)))) + cse18*spring_rate_front_npm + cse18*spring_rate_quadratic_npm2*std::sqrt((cse18*cse18) + (1.0/100000000.0)) + cse21*(damper_compression_nspm*(cse23 + 0.5)/(cse22*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse23)/(cse22*damper_expansion_degression_spm + 1.0));  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rate_rear_npm = p[21];
  const double cse24 = s_rear_axle_roll*spring_track_m;
  const double cse25 = (0.5)*cse24;
  const double cse26 = cse25 + rear_axle_heave_m;
  const double derived5 = p[61];
  const double derived2 = p[58];
  const double rear_spring_static_N = derived2;  // [N] static load of one spring
  const double rear_spring_preload_m = 2.0*rear_spring_static_N/(spring_rate_rear_npm + std::sqrt(cse0*rear_spring_static_N + derived5));  // [m] static spring compression at the design position
  const double cse27 = cse26 + rear_spring_preload_m;
  const double cse28 = (0.5)*rear_axle_heave_m;
  const double cse29 = (0.25)*cse24;
  const double cse30 = cse28 + cse29;
  const double cse31 = c_rear_axle_roll*cse11;
  const double cse32 = cse31*rear_axle_roll_rate_radps;
  const double cse33 = cse32 + rear_axle_heave_rate_mps;
  const double cse34 = std::sqrt((cse33*cse33) + (1.0/1000000.0));
  const double cse35 = (0.5)*cse33/cse34;
  const double rear_spring_left_N = -bump_stop_rate_npm2*((-cse10 - cse30 + (0.5)*std::sqrt(((-cse26 - travel_rebound_m)*(-cse26 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse10 - cse30 + (0.5)*std::sqrt(((-cse26 - travel_rebound_m)*(-cse26 - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((cse30 + cse6 + (0.5)*std::sqrt(((cse26 + cse5)*(cse26 + cse5)) + (1.0/1000000.0)))*(cse30 + cse6 + (0.5)*std::sqrt(((cse26 + cse5)*(cse26 + cse5)) + (1.0/1000000.0)))) + cse27*spring_rate_quadratic_npm2*std::sqrt((cse27*cse27) + (1.0/100000000.0)) + cse27*spring_rate_rear_npm + cse33*(damper_compression_nspm*(cse35 + 0.5)/(cse34*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse35)/(cse34*damper_expansion_degression_spm + 1.0));  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse36 = -cse25 + rear_axle_heave_m;
  const double cse37 = cse36 + rear_spring_preload_m;
  const double cse39 = cse28 - cse29;
  const double cse40 = -cse32 + rear_axle_heave_rate_mps;
  const double cse41 = std::sqrt((cse40*cse40) + (1.0/1000000.0));
  const double cse42 = (0.5)*cse40/cse41;
  const double rear_spring_right_N = -bump_stop_rate_npm2*((-cse10 - cse39 + (0.5)*std::sqrt(((-cse36 - travel_rebound_m)*(-cse36 - travel_rebound_m)) + (1.0/1000000.0)))*(-cse10 - cse39 + (0.5)*std::sqrt(((-cse36 - travel_rebound_m)*(-cse36 - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((cse39 + cse6 + (0.5)*std::sqrt(((-cse25 - cse38 - travel_compression_m)*(-cse25 - cse38 - travel_compression_m)) + (1.0/1000000.0)))*(cse39 + cse6 + (0.5)*std::sqrt(((-cse25 - cse38 - travel_compression_m)*(-cse25 - cse38 - travel_compression_m)) + (1.0/1000000.0)))) + cse37*spring_rate_quadratic_npm2*std::sqrt((cse37*cse37) + (1.0/100000000.0)) + cse37*spring_rate_rear_npm + cse40*(damper_compression_nspm*(cse42 + 0.5)/(cse41*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse42)/(cse41*damper_expansion_degression_spm + 1.0));  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse271 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
  const double brake_bristle_fl_rad = x[32];
  const double derived19 = p[75];
  const double brake_bristle_rate_fl_radps = -brake_bristle_fl_rad*derived19*std::sqrt(cse90 + (1.0/10000000000.0)) + wheel_speed_fl_radps;  // [rad/s]
  const double brake_damping_time_s = p[47];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double brake_acting_torque_fl_Nm = derived19*(brake_bristle_fl_rad + brake_bristle_rate_fl_radps*brake_damping_time_s)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));  // [N m] front left brake torque (against positive spin)
  const double derived33 = p[89];
  const double derived34 = p[90];
  const double drive_torque_fl_Nm = u[1];
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rate_fr_radps = -brake_bristle_fr_rad*derived19*std::sqrt(cse121 + (1.0/10000000000.0)) + wheel_speed_fr_radps;  // [rad/s]
  const double brake_torque_fr_Nm = u[6];
  const double brake_acting_torque_fr_Nm = derived19*(brake_bristle_fr_rad + brake_bristle_rate_fr_radps*brake_damping_time_s)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));  // [N m] front right brake torque (against positive spin)
  const double drive_torque_fr_Nm = u[2];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rate_rl_radps = -brake_bristle_rl_rad*derived19*std::sqrt(cse162 + (1.0/10000000000.0)) + wheel_speed_rl_radps;  // [rad/s]
  const double brake_torque_rl_Nm = u[7];
  const double brake_acting_torque_rl_Nm = derived19*(brake_bristle_rate_rl_radps*brake_damping_time_s + brake_bristle_rl_rad)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));  // [N m] rear left brake torque (against positive spin)
  const double drive_torque_rl_Nm = u[3];
  const double brake_bristle_rr_rad = x[35];
  const double brake_bristle_rate_rr_radps = -brake_bristle_rr_rad*derived19*std::sqrt(cse189 + (1.0/10000000000.0)) + wheel_speed_rr_radps;  // [rad/s]
  const double brake_torque_rr_Nm = u[8];
  const double brake_acting_torque_rr_Nm = derived19*(brake_bristle_rate_rr_radps*brake_damping_time_s + brake_bristle_rr_rad)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));  // [N m] rear right brake torque (against positive spin)
  const double drive_torque_rr_Nm = u[4];
  const double derived35 = p[91];
  const double derived36 = p[92];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  // LDL^T solve of the 10 x 10 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ic_front_axle_slider_in_parent_00 + Ic_rear_axle_slider_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ic_front_axle_slider_in_parent_01 + Ic_rear_axle_slider_in_parent_01;
  double mm1_1 = Ic_front_axle_slider_in_parent_11 + Ic_rear_axle_slider_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ic_front_axle_slider_in_parent_02 + Ic_rear_axle_slider_in_parent_02;
  double mm2_1 = Ic_front_axle_slider_in_parent_12 + Ic_rear_axle_slider_in_parent_12;
  double mm2_2 = Ic_front_axle_slider_in_parent_22 + Ic_rear_axle_slider_in_parent_22 + chassis_izz_kgm2;
  double mm3_1 = Ic_front_axle_slider_in_parent_13 + Ic_rear_axle_slider_in_parent_13;
  double mm3_2 = Ic_front_axle_in_parent_23 + Ic_rear_axle_in_parent_23;
  double mm3_3 = derived29;
  double mm4_0 = Ic_front_axle_slider_in_parent_04 + Ic_rear_axle_slider_in_parent_04;
  double mm4_2 = Ic_front_axle_slider_in_parent_24 + Ic_rear_axle_slider_in_parent_24;
  double mm4_4 = cse269;
  double mm5_0 = Ic_front_axle_in_parent_05 + Ic_rear_axle_in_parent_05;
  double mm5_1 = Ic_front_axle_slider_in_parent_15 + Ic_rear_axle_slider_in_parent_15;
  double mm5_5 = cse269;
  double mm6_0 = Ic_front_axle_in_parent_05;
  double mm6_1 = cse227;
  double mm6_5 = Ic_front_axle_in_parent_44;
  double mm6_6 = Ic_front_axle_in_parent_44;
  double mm7_0 = cse215 + cse217*cse57;
  double mm7_1 = -cse270*s_front_axle_roll;
  double mm7_2 = c_front_axle_roll*cse270;
  double mm7_4 = cse217;
  double mm7_5 = cse218;
  double mm7_6 = cse218;
  double mm7_7 = cse215;
  double mm8_0 = Ic_rear_axle_in_parent_05;
  double mm8_1 = cse213;
  double mm8_5 = Ic_rear_axle_in_parent_44;
  double mm8_8 = Ic_rear_axle_in_parent_44;
  double mm9_0 = cse203 + cse205*cse59;
  double mm9_1 = cse202*derived31*s_rear_axle_roll;
  double mm9_2 = c_rear_axle_roll*cse202*derived32;
  double mm9_4 = cse205;
  double mm9_5 = cse206;
  double mm9_8 = cse206;
  double mm9_9 = cse203;
  double acc0 = -base_force_y_C_N*slew_bearing_z_m + base_force_z_C_N*slew_bearing_y_m + base_moment_x_C_Nm + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse57*f_front_axle_slider_4 - cse59*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0;
  double acc1 = base_force_x_C_N*slew_bearing_z_m - base_force_z_C_N*slew_bearing_x_m + base_moment_y_C_Nm - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse56*f_front_axle_3 - cse58*f_rear_axle_3 - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1;
  double acc2 = -base_force_x_C_N*slew_bearing_y_m + base_force_y_C_N*slew_bearing_x_m + base_moment_z_C_Nm + chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2;
  double acc3 = base_force_x_C_N + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*vz_B_mps*wy_B_radps - chassis_mass_kg*(c_pitch*c_yaw*derived26 - cse228 - cse229) - f_front_axle_3 - f_rear_axle_3;
  double acc4 = base_force_y_C_N - chassis_mass_kg*cse231 - chassis_mass_kg*vx_B_mps*wz_B_radps + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4;
  double acc5 = base_force_z_C_N - chassis_mass_kg*cse232 + chassis_mass_kg*vx_B_mps*wy_B_radps - chassis_mass_kg*vy_B_mps*wx_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5;
  double acc6 = -cse268 - front_spring_left_N - front_spring_right_N;
  double acc7 = -cse12*front_spring_left_N + cse12*front_spring_right_N + cse261;
  double acc8 = -cse250 - rear_spring_left_N - rear_spring_right_N;
  double acc9 = cse243 - cse31*rear_spring_left_N + cse31*rear_spring_right_N;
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
  dx[0] = cse45*vx_B_mps + cse47*vy_B_mps + cse50*vz_B_mps;  // d/dt x_W_m
  dx[1] = cse51*vx_B_mps + cse52*vy_B_mps + cse53*vz_B_mps;  // d/dt y_W_m
  dx[2] = cse54*vy_B_mps + cse55*vz_B_mps - s_pitch*vx_B_mps;  // d/dt z_W_m
  dx[3] = cse271;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse271*s_pitch + wx_B_radps;  // d/dt roll_rad
  dx[12] = front_axle_heave_rate_mps;  // d/dt front_axle_heave_m
  dx[13] = front_axle_roll_rate_radps;  // d/dt front_axle_roll_rad
  dx[16] = rear_axle_heave_rate_mps;  // d/dt rear_axle_heave_m
  dx[17] = rear_axle_roll_rate_radps;  // d/dt rear_axle_roll_rad
  dx[20] = derived34*(-Fx_fl_N*tire_rolling_radius_m - Fz_fl_N*derived33*wheel_speed_fl_radps/std::sqrt(cse90 + (1.0/100.0)) - brake_acting_torque_fl_Nm + drive_torque_fl_Nm);  // d/dt wheel_speed_fl_radps
  dx[21] = derived34*(-Fx_fr_N*tire_rolling_radius_m - Fz_fr_N*derived33*wheel_speed_fr_radps/std::sqrt(cse121 + (1.0/100.0)) - brake_acting_torque_fr_Nm + drive_torque_fr_Nm);  // d/dt wheel_speed_fr_radps
  dx[22] = derived34*(-Fx_rl_N*tire_rolling_radius_m - Fz_rl_N*derived33*wheel_speed_rl_radps/std::sqrt(cse162 + (1.0/100.0)) - brake_acting_torque_rl_Nm + drive_torque_rl_Nm);  // d/dt wheel_speed_rl_radps
  dx[23] = derived34*(-Fx_rr_N*tire_rolling_radius_m - Fz_rr_N*derived33*wheel_speed_rr_radps/std::sqrt(cse189 + (1.0/100.0)) - brake_acting_torque_rr_Nm + drive_torque_rr_Nm);  // d/dt wheel_speed_rr_radps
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
  dx[36] = derived36*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived35*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
}

void outputs_dx_raw(double t, const double* x, const double* u, const double* p, const double* dx,
                    double* y) noexcept {
  (void)t;
  (void)x;
  (void)u;
  (void)p;
  (void)dx;
  // sines and cosines of the 5 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[4], x[3], x[5], x[13], x[17], 0.0, 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double x_W_m = x[0];
  const double y_W_m = x[1];
  const double z_W_m = x[2];
  const double roll_rad = x[5];
  const double pitch_rad = x[4];
  const double yaw_rad = x[3];
  const double vx_B_mps = x[9];
  const double vy_B_mps = x[10];
  const double vz_B_mps = x[11];
  const double c_pitch = trig_cos[0];
  const double c_yaw = trig_cos[1];
  const double cse67 = c_pitch*c_yaw;
  const double s_pitch = trig_sin[0];
  const double s_roll = trig_sin[2];
  const double c_roll = trig_cos[2];
  const double s_yaw = trig_sin[1];
  const double cse68 = c_roll*s_yaw;
  const double cse69 = c_yaw*s_pitch*s_roll - cse68;
  const double cse70 = s_roll*s_yaw;
  const double cse71 = c_roll*c_yaw;
  const double cse72 = cse70 + cse71*s_pitch;
  const double cse73 = c_pitch*s_yaw;
  const double cse74 = cse70*s_pitch + cse71;
  const double cse75 = -c_yaw*s_roll + cse68*s_pitch;
  const double cse76 = c_pitch*s_roll;
  const double cse77 = c_pitch*c_roll;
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
  const double derived4 = p[60];
  const double derived0 = p[56];
  const double front_spring_static_N = derived0;  // [N] static load of one spring
  const double cse0 = 4.0*spring_rate_quadratic_npm2;
  const double front_spring_preload_m = 2.0*front_spring_static_N/(spring_rate_front_npm + std::sqrt(cse0*front_spring_static_N + derived4));  // [m] static spring compression at the design position
  const double s_front_axle_roll = trig_sin[3];
  const double spring_track_m = p[19];
  const double cse1 = s_front_axle_roll*spring_track_m;
  const double cse2 = (0.5)*cse1;
  const double cse3 = cse2 + front_axle_heave_m;
  const double cse4 = cse3 + front_spring_preload_m;
  const double cse5 = (cse4*cse4);
  const double cse6 = cse5 + (1.0/100000000.0);
  const double travel_compression_m = p[28];
  const double cse7 = -travel_compression_m;
  const double cse8 = cse3 + cse7;
  const double cse9 = (cse8*cse8) + (1.0/1000000.0);
  const double cse10 = -0.5*travel_compression_m;
  const double cse11 = (0.5)*front_axle_heave_m;
  const double cse12 = (0.25)*cse1;
  const double cse13 = cse11 + cse12;
  const double travel_rebound_m = p[29];
  const double cse14 = (0.5)*travel_rebound_m;
  const double cse15 = -cse3 - travel_rebound_m;
  const double cse16 = (cse15*cse15) + (1.0/1000000.0);
  const double front_axle_heave_rate_mps = x[14];
  const double c_front_axle_roll = trig_cos[3];
  const double front_axle_roll_rate_radps = x[15];
  const double cse17 = (0.5)*spring_track_m;
  const double cse18 = c_front_axle_roll*cse17*front_axle_roll_rate_radps;
  const double cse19 = cse18 + front_axle_heave_rate_mps;
  const double cse20 = std::sqrt((cse19*cse19) + (1.0/1000000.0));
  const double cse21 = (0.5)*cse19/cse20;
  const double front_spring_left_N = bump_stop_rate_npm2*((cse10 + cse13 + (0.5)*std::sqrt(cse9))*(cse10 + cse13 + (0.5)*std::sqrt(cse9))) - bump_stop_rate_npm2*((-cse13 - cse14 + (0.5)*std::sqrt(cse16))*(-cse13 - cse14 + (0.5)*std::sqrt(cse16))) + cse19*(damper_compression_nspm*(cse21 + 0.5)/(cse20*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse21)/(cse20*damper_expansion_degression_spm + 1.0)) + cse4*std::sqrt(cse6)*spring_rate_quadratic_npm2 + cse4*spring_rate_front_npm;  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse22 = -cse2 + front_axle_heave_m;
  const double cse23 = cse22 + front_spring_preload_m;
  const double cse24 = (cse23*cse23);
  const double cse25 = cse24 + (1.0/100000000.0);
  const double cse26 = -front_axle_heave_m;
  const double cse27 = -cse2 - cse26 - travel_compression_m;
  const double cse28 = (cse27*cse27) + (1.0/1000000.0);
  const double cse29 = cse11 - cse12;
  const double cse30 = -cse22 - travel_rebound_m;
  const double cse31 = (cse30*cse30) + (1.0/1000000.0);
  const double cse32 = -cse18 + front_axle_heave_rate_mps;
  const double cse33 = std::sqrt((cse32*cse32) + (1.0/1000000.0));
  const double cse34 = (0.5)*cse32/cse33;
  const double front_spring_right_N = bump_stop_rate_npm2*((cse10 + (0.5)*std::sqrt(cse28) + cse29)*(cse10 + (0.5)*std::sqrt(cse28) + cse29)) - bump_stop_rate_npm2*((-cse14 - cse29 + (0.5)*std::sqrt(cse31))*(-cse14 - cse29 + (0.5)*std::sqrt(cse31))) + cse23*std::sqrt(cse25)*spring_rate_quadratic_npm2 + cse23*spring_rate_front_npm + cse32*(damper_compression_nspm*(cse34 + 0.5)/(cse33*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse34)/(cse33*damper_expansion_degression_spm + 1.0));  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rate_rear_npm = p[21];
  const double derived5 = p[61];
  const double derived2 = p[58];
  const double rear_spring_static_N = derived2;  // [N] static load of one spring
  const double rear_spring_preload_m = 2.0*rear_spring_static_N/(spring_rate_rear_npm + std::sqrt(cse0*rear_spring_static_N + derived5));  // [m] static spring compression at the design position
  const double s_rear_axle_roll = trig_sin[4];
  const double cse35 = s_rear_axle_roll*spring_track_m;
  const double cse36 = (0.5)*cse35;
  const double cse37 = cse36 + rear_axle_heave_m;
  const double cse38 = cse37 + rear_spring_preload_m;
  const double cse39 = (cse38*cse38);
  const double cse40 = cse39 + (1.0/100000000.0);
  const double cse41 = cse37 + cse7;
  const double cse42 = (cse41*cse41) + (1.0/1000000.0);
  const double cse43 = (0.5)*rear_axle_heave_m;
  const double cse44 = (0.25)*cse35;
  const double cse45 = cse43 + cse44;
  const double cse46 = -cse37 - travel_rebound_m;
  const double cse47 = (cse46*cse46) + (1.0/1000000.0);
  const double rear_axle_heave_rate_mps = x[18];
  const double c_rear_axle_roll = trig_cos[4];
  const double rear_axle_roll_rate_radps = x[19];
  const double cse48 = c_rear_axle_roll*cse17*rear_axle_roll_rate_radps;
  const double cse49 = cse48 + rear_axle_heave_rate_mps;
  const double cse50 = std::sqrt((cse49*cse49) + (1.0/1000000.0));
  const double cse51 = (0.5)*cse49/cse50;
  const double rear_spring_left_N = bump_stop_rate_npm2*((cse10 + (0.5)*std::sqrt(cse42) + cse45)*(cse10 + (0.5)*std::sqrt(cse42) + cse45)) - bump_stop_rate_npm2*((-cse14 - cse45 + (0.5)*std::sqrt(cse47))*(-cse14 - cse45 + (0.5)*std::sqrt(cse47))) + cse38*std::sqrt(cse40)*spring_rate_quadratic_npm2 + cse38*spring_rate_rear_npm + cse49*(damper_compression_nspm*(cse51 + 0.5)/(cse50*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse51)/(cse50*damper_expansion_degression_spm + 1.0));  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse52 = -cse36 + rear_axle_heave_m;
  const double cse53 = cse52 + rear_spring_preload_m;
  const double cse54 = (cse53*cse53);
  const double cse55 = cse54 + (1.0/100000000.0);
  const double cse56 = -rear_axle_heave_m;
  const double cse57 = -cse36 - cse56 - travel_compression_m;
  const double cse58 = (cse57*cse57) + (1.0/1000000.0);
  const double cse59 = cse43 - cse44;
  const double cse60 = -cse52 - travel_rebound_m;
  const double cse61 = (cse60*cse60) + (1.0/1000000.0);
  const double cse62 = -cse48 + rear_axle_heave_rate_mps;
  const double cse63 = std::sqrt((cse62*cse62) + (1.0/1000000.0));
  const double cse64 = (0.5)*cse62/cse63;
  const double rear_spring_right_N = bump_stop_rate_npm2*((cse10 + (0.5)*std::sqrt(cse58) + cse59)*(cse10 + (0.5)*std::sqrt(cse58) + cse59)) - bump_stop_rate_npm2*((-cse14 - cse59 + (0.5)*std::sqrt(cse61))*(-cse14 - cse59 + (0.5)*std::sqrt(cse61))) + cse53*std::sqrt(cse55)*spring_rate_quadratic_npm2 + cse53*spring_rate_rear_npm + cse62*(damper_compression_nspm*(cse64 + 0.5)/(cse63*damper_compression_degression_spm + 1.0) + damper_expansion_nspm*(0.5 - cse64)/(cse63*damper_expansion_degression_spm + 1.0));  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double tire_vertical_stiffness_npm = p[32];
  const double tire_vertical_damping_nspm = p[33];
  const double R_W_front_axle_slider_21 = cse76;
  const double R_W_front_axle_slider_22 = cse77;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double cog_to_front_axle_m = p[8];
  const double derived7 = p[63];
  const double cse79 = cse26 + derived7;
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse79*wx_B_radps + vy_B_mps;
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double track_front_m = p[17];
  const double cse82 = (0.5)*track_front_m;
  const double cse89 = cse82*v_front_axle_0;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double derived13 = p[69];
  const double derived12 = p[68];
  const double derived1 = p[57];
  const double front_tire_static_N = derived1;  // [N] static load of one tire
  const double cse84 = derived12*front_tire_static_N;
  const double cse85 = cse84 - derived13;
  const double cse86 = -cse85;
  const double cse90 = cse86*v_front_axle_0;
  const double cse91 = R_W_front_axle_21*(-cse90 + v_front_axle_4);
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double cse92 = cse82*v_front_axle_2;
  const double derived6 = p[62];
  const double cse78 = derived6 + front_axle_heave_m;
  const double v_front_axle_slider_3 = cse78*wy_B_radps + vx_B_mps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse93 = cse86*v_front_axle_1;
  const double cse94 = cse93 + v_front_axle_slider_3;
  const double wheel_height_rate_fl_mps = R_W_front_axle_22*(cse89 + v_front_axle_5) + cse91 - s_pitch*(-cse92 + cse94);  // [m/s]
  const double cse95 = tire_vertical_damping_nspm*wheel_height_rate_fl_mps;
  const double tire_radius_m = p[30];
  const double cse83 = R_W_front_axle_21*cse82;
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse77*cse78 + z_W_m;
  const double cse87 = R_W_front_axle_22*cse86 + p_W_front_axle_slider_2;
  const double cse88 = cse83 + cse87;
  const double wheel_height_fl_m = cse88;  // [m] front left wheel centre above the road
  const double cse96 = tire_radius_m - wheel_height_fl_m;
  const double cse97 = cse96*tire_vertical_stiffness_npm;
  const double Fz_fl_N = -0.5*cse95 + (0.5)*cse97 + (0.5)*std::sqrt(((-cse95 + cse96*tire_vertical_stiffness_npm)*(-cse95 + cse96*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front left wheel load (lift-off at 0)
  const double derived15 = p[71];
  const double R_W_front_axle_slider_11 = cse74;
  const double R_W_front_axle_slider_12 = cse75;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_10 = cse73;
  const double cse102 = s_pitch*wheel_height_fl_m;
  const double cse103 = -R_W_front_axle_21*wheel_height_fl_m + cse82;
  const double cse104 = -cse102*v_front_axle_1 + cse103*v_front_axle_0 + v_front_axle_5;
  const double cse105 = -R_W_front_axle_22*wheel_height_fl_m - cse85;
  const double cse106 = cse102*v_front_axle_2 - cse105*v_front_axle_0 + v_front_axle_4;
  const double cse107 = -cse103*v_front_axle_2 + cse105*v_front_axle_1 + v_front_axle_slider_3;
  const double cse108 = R_W_front_axle_11*cse106 + R_W_front_axle_12*cse104 + R_W_front_axle_slider_10*cse107;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
  const double cse65 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse66 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse66/(-cse65 + wheelbase_m);
  const double cse98 = (1.0/std::sqrt((tan_steer_fl*tan_steer_fl) + 1.0));
  const double cse99 = cse98*tan_steer_fl;
  const double cse100 = cse73*cse98 + cse74*cse99;
  const double cse101 = cse67*cse98 + cse69*cse99;
  const double heading_norm_fl = std::sqrt((cse100*cse100) + (cse101*cse101));
  const double cse109 = (1.0/heading_norm_fl);
  const double cse110 = cse100*cse109;
  const double R_W_front_axle_slider_01 = cse69;
  const double R_W_front_axle_slider_02 = cse72;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse67;
  const double cse111 = R_W_front_axle_01*cse106 + R_W_front_axle_02*cse104 + R_W_front_axle_slider_00*cse107;
  const double cse112 = cse101*cse109;
  const double contact_vx_fl_mps = cse108*cse110 + cse111*cse112;  // [m/s] contact point speed along the wheel
  const double cse113 = (contact_vx_fl_mps*contact_vx_fl_mps);
  const double derived14 = p[70];
  const double wheel_speed_fl_radps = x[20];
  const double cse114 = (wheel_speed_fl_radps*wheel_speed_fl_radps);
  const double cse115 = cse114*derived14;
  const double slip_speed_fl_mps = std::sqrt((0.5)*cse113 + (0.5)*cse115 + derived15 + (0.5)*std::sqrt(((cse113 - cse115)*(cse113 - cse115)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double tire_rolling_radius_m = p[31];
  const double cse117 = contact_vx_fl_mps - tire_rolling_radius_m*wheel_speed_fl_radps;
  const double tire_defl_x_fl_m = x[24];
  const double tire_long_stiffness_npm = p[34];
  const double cse119 = tire_defl_x_fl_m*tire_long_stiffness_npm;
  const double tire_slip_stiffness_per_load = p[40];
  const double derived16 = p[72];
  const double derived17 = p[73];
  const double cse116 = (1.0/slip_speed_fl_mps);
  const double slip_x_fl = -cse116*cse117;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fl_mps = cse108*cse112 - cse110*cse111;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fl = -contact_vy_fl_mps*cse116;  // [1] lateral slip (~ -tan alpha)
  const double tire_friction_coefficient = p[42];
  const double cse118 = (Fz_fl_N*Fz_fl_N);
  const double friction_factor_fl = (1.0/std::sqrt(1.0 + (cse118*derived16*(slip_x_fl*slip_x_fl) + cse118*derived17*(slip_y_fl*slip_y_fl) + 1.0)/((Fz_fl_N*tire_friction_coefficient + 1.0)*(Fz_fl_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse120 = Fz_fl_N*friction_factor_fl;
  const double cse121 = cse120*tire_slip_stiffness_per_load;
  const double tire_long_damping_nspm = p[36];
  const double derived18 = p[74];
  const double tire_standstill_damping_nspm = p[38];
  const double cse122 = tire_standstill_damping_nspm/(derived18*((contact_vy_fl_mps*contact_vy_fl_mps) + cse113) + 1.0);
  const double cse123 = cse122 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fl_mps = (-cse117*cse121 - cse119*slip_speed_fl_mps)/(cse121 + cse123*slip_speed_fl_mps);  // [m/s]
  const double Fx_fl_N = cse119 + cse123*tire_defl_rate_x_fl_mps;  // [N] front left tire force along the wheel heading
  const double tire_defl_y_fl_m = x[28];
  const double tire_lat_stiffness_npm = p[35];
  const double cse124 = tire_defl_y_fl_m*tire_lat_stiffness_npm;
  const double tire_cornering_stiffness_per_load = p[41];
  const double cse125 = cse120*tire_cornering_stiffness_per_load;
  const double tire_lat_damping_nspm = p[37];
  const double cse126 = cse122 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fl_mps = (-contact_vy_fl_mps*cse125 - cse124*slip_speed_fl_mps)/(cse125 + cse126*slip_speed_fl_mps);  // [m/s]
  const double Fy_fl_N = cse124 + cse126*tire_defl_rate_y_fl_mps;  // [N] front left tire force to the wheel's left
  const double cse295 = R_W_front_axle_01*cse82;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse67 + cse72*cse78 + x_W_m;
  const double cse296 = R_W_front_axle_02*cse86 + p_W_front_axle_slider_0;
  const double cse297 = R_W_front_axle_11*cse82;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse73 + cse75*cse78 + y_W_m;
  const double cse298 = R_W_front_axle_12*cse86 + p_W_front_axle_slider_1;
  const double cse253 = cse86*s_front_axle_roll;
  const double cse299 = c_front_axle_roll*cse82;
  const double cse300 = cse82*s_front_axle_roll;
  const double cse252 = c_front_axle_roll*cse86;
  const double cse301 = cse252 + cse78;
  const double wheel_height_rate_fr_mps = R_W_front_axle_22*(-cse89 + v_front_axle_5) + cse91 - s_pitch*(cse92 + cse94);  // [m/s]
  const double cse129 = tire_vertical_damping_nspm*wheel_height_rate_fr_mps;
  const double cse128 = -cse83 + cse87;
  const double wheel_height_fr_m = cse128;  // [m] front right wheel centre above the road
  const double cse130 = tire_radius_m - wheel_height_fr_m;
  const double cse131 = cse130*tire_vertical_stiffness_npm;
  const double Fz_fr_N = -0.5*cse129 + (0.5)*cse131 + (0.5)*std::sqrt(((-cse129 + cse130*tire_vertical_stiffness_npm)*(-cse129 + cse130*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front right wheel load (lift-off at 0)
  const double cse136 = s_pitch*wheel_height_fr_m;
  const double cse137 = -R_W_front_axle_21*wheel_height_fr_m - cse82;
  const double cse138 = -cse136*v_front_axle_1 + cse137*v_front_axle_0 + v_front_axle_5;
  const double cse139 = -R_W_front_axle_22*wheel_height_fr_m - cse85;
  const double cse140 = cse136*v_front_axle_2 - cse139*v_front_axle_0 + v_front_axle_4;
  const double cse141 = -cse137*v_front_axle_2 + cse139*v_front_axle_1 + v_front_axle_slider_3;
  const double cse142 = R_W_front_axle_11*cse140 + R_W_front_axle_12*cse138 + R_W_front_axle_slider_10*cse141;
  const double tan_steer_fr = cse66/(cse65 + wheelbase_m);
  const double cse132 = (1.0/std::sqrt((tan_steer_fr*tan_steer_fr) + 1.0));
  const double cse133 = cse132*tan_steer_fr;
  const double cse134 = cse132*cse73 + cse133*cse74;
  const double cse135 = cse132*cse67 + cse133*cse69;
  const double heading_norm_fr = std::sqrt((cse134*cse134) + (cse135*cse135));
  const double cse143 = (1.0/heading_norm_fr);
  const double cse144 = cse134*cse143;
  const double cse145 = R_W_front_axle_01*cse140 + R_W_front_axle_02*cse138 + R_W_front_axle_slider_00*cse141;
  const double cse146 = cse135*cse143;
  const double contact_vx_fr_mps = cse142*cse144 + cse145*cse146;  // [m/s] contact point speed along the wheel
  const double cse147 = (contact_vx_fr_mps*contact_vx_fr_mps);
  const double wheel_speed_fr_radps = x[21];
  const double cse148 = (wheel_speed_fr_radps*wheel_speed_fr_radps);
  const double cse149 = cse148*derived14;
  const double slip_speed_fr_mps = std::sqrt((0.5)*cse147 + (0.5)*cse149 + derived15 + (0.5)*std::sqrt(((cse147 - cse149)*(cse147 - cse149)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse151 = contact_vx_fr_mps - tire_rolling_radius_m*wheel_speed_fr_radps;
  const double tire_defl_x_fr_m = x[25];
  const double cse153 = tire_defl_x_fr_m*tire_long_stiffness_npm;
  const double cse150 = (1.0/slip_speed_fr_mps);
  const double slip_x_fr = -cse150*cse151;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fr_mps = cse142*cse146 - cse144*cse145;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fr = -contact_vy_fr_mps*cse150;  // [1] lateral slip (~ -tan alpha)
  const double cse152 = (Fz_fr_N*Fz_fr_N);
  const double friction_factor_fr = (1.0/std::sqrt(1.0 + (cse152*derived16*(slip_x_fr*slip_x_fr) + cse152*derived17*(slip_y_fr*slip_y_fr) + 1.0)/((Fz_fr_N*tire_friction_coefficient + 1.0)*(Fz_fr_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse154 = Fz_fr_N*friction_factor_fr;
  const double cse155 = cse154*tire_slip_stiffness_per_load;
  const double cse156 = tire_standstill_damping_nspm/(derived18*((contact_vy_fr_mps*contact_vy_fr_mps) + cse147) + 1.0);
  const double cse157 = cse156 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fr_mps = (-cse151*cse155 - cse153*slip_speed_fr_mps)/(cse155 + cse157*slip_speed_fr_mps);  // [m/s]
  const double Fx_fr_N = cse153 + cse157*tire_defl_rate_x_fr_mps;  // [N] front right tire force along the wheel heading
  const double tire_defl_y_fr_m = x[29];
  const double cse158 = tire_defl_y_fr_m*tire_lat_stiffness_npm;
  const double cse159 = cse154*tire_cornering_stiffness_per_load;
  const double cse160 = cse156 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fr_mps = (-contact_vy_fr_mps*cse159 - cse158*slip_speed_fr_mps)/(cse159 + cse160*slip_speed_fr_mps);  // [m/s]
  const double Fy_fr_N = cse158 + cse160*tire_defl_rate_y_fr_mps;  // [N] front right tire force to the wheel's left
  const double R_W_rear_axle_slider_21 = cse76;
  const double R_W_rear_axle_slider_22 = cse77;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double derived9 = p[65];
  const double derived10 = p[66];
  const double cse81 = cse56 + derived10;
  const double v_rear_axle_slider_4 = cse81*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[67];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double track_rear_m = p[18];
  const double cse162 = (0.5)*track_rear_m;
  const double cse169 = cse162*v_rear_axle_0;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double derived20 = p[76];
  const double derived3 = p[59];
  const double rear_tire_static_N = derived3;  // [N] static load of one tire
  const double cse164 = derived12*rear_tire_static_N;
  const double cse165 = cse164 - derived20;
  const double cse166 = -cse165;
  const double cse170 = cse166*v_rear_axle_0;
  const double cse171 = R_W_rear_axle_21*(-cse170 + v_rear_axle_4);
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double cse172 = cse162*v_rear_axle_2;
  const double derived8 = p[64];
  const double cse80 = derived8 + rear_axle_heave_m;
  const double v_rear_axle_slider_3 = cse80*wy_B_radps + vx_B_mps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse173 = cse166*v_rear_axle_1;
  const double cse174 = cse173 + v_rear_axle_slider_3;
  const double wheel_height_rate_rl_mps = R_W_rear_axle_22*(cse169 + v_rear_axle_5) + cse171 - s_pitch*(-cse172 + cse174);  // [m/s]
  const double cse175 = tire_vertical_damping_nspm*wheel_height_rate_rl_mps;
  const double cse163 = R_W_rear_axle_21*cse162;
  const double p_W_rear_axle_slider_2 = cse77*cse80 - derived9*s_pitch + z_W_m;
  const double cse167 = R_W_rear_axle_22*cse166 + p_W_rear_axle_slider_2;
  const double cse168 = cse163 + cse167;
  const double wheel_height_rl_m = cse168;  // [m] rear left wheel centre above the road
  const double cse176 = tire_radius_m - wheel_height_rl_m;
  const double cse177 = cse176*tire_vertical_stiffness_npm;
  const double Fz_rl_N = -0.5*cse175 + (0.5)*cse177 + (0.5)*std::sqrt(((-cse175 + cse176*tire_vertical_stiffness_npm)*(-cse175 + cse176*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear left wheel load (lift-off at 0)
  const double R_W_rear_axle_slider_01 = cse69;
  const double R_W_rear_axle_slider_02 = cse72;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse67;
  const double cse180 = s_pitch*wheel_height_rl_m;
  const double cse181 = -R_W_rear_axle_21*wheel_height_rl_m + cse162;
  const double cse182 = -cse180*v_rear_axle_1 + cse181*v_rear_axle_0 + v_rear_axle_5;
  const double cse183 = -R_W_rear_axle_22*wheel_height_rl_m - cse165;
  const double cse184 = cse180*v_rear_axle_2 - cse183*v_rear_axle_0 + v_rear_axle_4;
  const double cse185 = -cse181*v_rear_axle_2 + cse183*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse186 = R_W_rear_axle_01*cse184 + R_W_rear_axle_02*cse182 + R_W_rear_axle_slider_00*cse185;
  const double cse178 = (c_pitch*c_pitch);
  const double cse179 = std::sqrt((c_yaw*c_yaw)*cse178 + cse178*(s_yaw*s_yaw));
  const double heading_norm_rl = cse179;
  const double cse187 = (1.0/heading_norm_rl);
  const double cse188 = cse187*cse67;
  const double R_W_rear_axle_slider_11 = cse74;
  const double R_W_rear_axle_slider_12 = cse75;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_10 = cse73;
  const double cse189 = R_W_rear_axle_11*cse184 + R_W_rear_axle_12*cse182 + R_W_rear_axle_slider_10*cse185;
  const double cse190 = cse187*cse73;
  const double contact_vx_rl_mps = cse186*cse188 + cse189*cse190;  // [m/s] contact point speed along the wheel
  const double cse191 = (contact_vx_rl_mps*contact_vx_rl_mps);
  const double wheel_speed_rl_radps = x[22];
  const double cse192 = (wheel_speed_rl_radps*wheel_speed_rl_radps);
  const double cse193 = cse192*derived14;
  const double slip_speed_rl_mps = std::sqrt((0.5)*cse191 + (0.5)*cse193 + derived15 + (0.5)*std::sqrt(((cse191 - cse193)*(cse191 - cse193)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse195 = contact_vx_rl_mps - tire_rolling_radius_m*wheel_speed_rl_radps;
  const double tire_defl_x_rl_m = x[26];
  const double cse197 = tire_defl_x_rl_m*tire_long_stiffness_npm;
  const double cse194 = (1.0/slip_speed_rl_mps);
  const double slip_x_rl = -cse194*cse195;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rl_mps = -cse186*cse190 + cse188*cse189;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rl = -contact_vy_rl_mps*cse194;  // [1] lateral slip (~ -tan alpha)
  const double cse196 = (Fz_rl_N*Fz_rl_N);
  const double friction_factor_rl = (1.0/std::sqrt(1.0 + (cse196*derived16*(slip_x_rl*slip_x_rl) + cse196*derived17*(slip_y_rl*slip_y_rl) + 1.0)/((Fz_rl_N*tire_friction_coefficient + 1.0)*(Fz_rl_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse198 = Fz_rl_N*friction_factor_rl;
  const double cse199 = cse198*tire_slip_stiffness_per_load;
  const double cse200 = tire_standstill_damping_nspm/(derived18*((contact_vy_rl_mps*contact_vy_rl_mps) + cse191) + 1.0);
  const double cse201 = cse200 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rl_mps = (-cse195*cse199 - cse197*slip_speed_rl_mps)/(cse199 + cse201*slip_speed_rl_mps);  // [m/s]
  const double Fx_rl_N = cse197 + cse201*tire_defl_rate_x_rl_mps;  // [N] rear left tire force along the wheel heading
  const double tire_defl_y_rl_m = x[30];
  const double cse202 = tire_defl_y_rl_m*tire_lat_stiffness_npm;
  const double cse203 = cse198*tire_cornering_stiffness_per_load;
  const double cse204 = cse200 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rl_mps = (-contact_vy_rl_mps*cse203 - cse202*slip_speed_rl_mps)/(cse203 + cse204*slip_speed_rl_mps);  // [m/s]
  const double Fy_rl_N = cse202 + cse204*tire_defl_rate_y_rl_mps;  // [N] rear left tire force to the wheel's left
  const double cse302 = R_W_rear_axle_01*cse162;
  const double p_W_rear_axle_slider_0 = cse67*derived9 + cse72*cse80 + x_W_m;
  const double cse303 = R_W_rear_axle_02*cse166 + p_W_rear_axle_slider_0;
  const double cse304 = R_W_rear_axle_11*cse162;
  const double p_W_rear_axle_slider_1 = cse73*derived9 + cse75*cse80 + y_W_m;
  const double cse305 = R_W_rear_axle_12*cse166 + p_W_rear_axle_slider_1;
  const double cse243 = cse166*s_rear_axle_roll;
  const double cse306 = c_rear_axle_roll*cse162;
  const double cse307 = cse162*s_rear_axle_roll;
  const double cse242 = c_rear_axle_roll*cse166;
  const double cse308 = cse242 + cse80;
  const double wheel_height_rate_rr_mps = R_W_rear_axle_22*(-cse169 + v_rear_axle_5) + cse171 - s_pitch*(cse172 + cse174);  // [m/s]
  const double cse207 = tire_vertical_damping_nspm*wheel_height_rate_rr_mps;
  const double cse206 = -cse163 + cse167;
  const double wheel_height_rr_m = cse206;  // [m] rear right wheel centre above the road
  const double cse208 = tire_radius_m - wheel_height_rr_m;
  const double cse209 = cse208*tire_vertical_stiffness_npm;
  const double Fz_rr_N = -0.5*cse207 + (0.5)*cse209 + (0.5)*std::sqrt(((-cse207 + cse208*tire_vertical_stiffness_npm)*(-cse207 + cse208*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear right wheel load (lift-off at 0)
  const double cse210 = s_pitch*wheel_height_rr_m;
  const double cse211 = -R_W_rear_axle_21*wheel_height_rr_m - cse162;
  const double cse212 = -cse210*v_rear_axle_1 + cse211*v_rear_axle_0 + v_rear_axle_5;
  const double cse213 = -R_W_rear_axle_22*wheel_height_rr_m - cse165;
  const double cse214 = cse210*v_rear_axle_2 - cse213*v_rear_axle_0 + v_rear_axle_4;
  const double cse215 = -cse211*v_rear_axle_2 + cse213*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse216 = R_W_rear_axle_01*cse214 + R_W_rear_axle_02*cse212 + R_W_rear_axle_slider_00*cse215;
  const double heading_norm_rr = cse179;
  const double cse217 = (1.0/heading_norm_rr);
  const double cse218 = cse217*cse67;
  const double cse219 = R_W_rear_axle_11*cse214 + R_W_rear_axle_12*cse212 + R_W_rear_axle_slider_10*cse215;
  const double cse220 = cse217*cse73;
  const double contact_vx_rr_mps = cse216*cse218 + cse219*cse220;  // [m/s] contact point speed along the wheel
  const double cse221 = (contact_vx_rr_mps*contact_vx_rr_mps);
  const double wheel_speed_rr_radps = x[23];
  const double cse222 = (wheel_speed_rr_radps*wheel_speed_rr_radps);
  const double cse223 = cse222*derived14;
  const double slip_speed_rr_mps = std::sqrt((0.5)*cse221 + (0.5)*cse223 + derived15 + (0.5)*std::sqrt(((cse221 - cse223)*(cse221 - cse223)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse225 = contact_vx_rr_mps - tire_rolling_radius_m*wheel_speed_rr_radps;
  const double tire_defl_x_rr_m = x[27];
  const double cse227 = tire_defl_x_rr_m*tire_long_stiffness_npm;
  const double cse224 = (1.0/slip_speed_rr_mps);
  const double slip_x_rr = -cse224*cse225;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rr_mps = -cse216*cse220 + cse218*cse219;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rr = -contact_vy_rr_mps*cse224;  // [1] lateral slip (~ -tan alpha)
  const double cse226 = (Fz_rr_N*Fz_rr_N);
  const double friction_factor_rr = (1.0/std::sqrt(1.0 + (cse226*derived16*(slip_x_rr*slip_x_rr) + cse226*derived17*(slip_y_rr*slip_y_rr) + 1.0)/((Fz_rr_N*tire_friction_coefficient + 1.0)*(Fz_rr_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse228 = Fz_rr_N*friction_factor_rr;
  const double cse229 = cse228*tire_slip_stiffness_per_load;
  const double cse230 = tire_standstill_damping_nspm/(derived18*((contact_vy_rr_mps*contact_vy_rr_mps) + cse221) + 1.0);
  const double cse231 = cse230 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rr_mps = (-cse225*cse229 - cse227*slip_speed_rr_mps)/(cse229 + cse231*slip_speed_rr_mps);  // [m/s]
  const double Fx_rr_N = cse227 + cse231*tire_defl_rate_x_rr_mps;  // [N] rear right tire force along the wheel heading
  const double tire_defl_y_rr_m = x[31];
  const double cse232 = tire_defl_y_rr_m*tire_lat_stiffness_npm;
  const double cse233 = cse228*tire_cornering_stiffness_per_load;
  const double cse234 = cse230 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rr_mps = (-contact_vy_rr_mps*cse233 - cse232*slip_speed_rr_mps)/(cse233 + cse234*slip_speed_rr_mps);  // [m/s]
  const double Fy_rr_N = cse232 + cse234*tire_defl_rate_y_rr_mps;  // [N] rear right tire force to the wheel's left
  const double cse309 = Fz_fl_N + Fz_rl_N;
  const double cse310 = Fz_fr_N + Fz_rr_N + cse309;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double chassis_ixx_kgm2 = p[4];
  const double chassis_iyy_kgm2 = p[5];
  const double chassis_izz_kgm2 = p[6];
  const double front_axle_mass_kg = p[12];
  const double rear_axle_mass_kg = p[13];
  const double derived21 = p[77];
  const double cse236 = cse164 + derived21;
  const double derived24 = p[80];
  const double cse246 = cse84 + derived24;
  const double cse238 = cse236*rear_axle_mass_kg;
  const double cse261 = cse238*v_rear_axle_0;
  const double cse262 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double axle_iyy_kgm2 = p[15];
  const double cse241 = axle_iyy_kgm2 + (cse166*cse166)*rear_axle_mass_kg;
  const double cse263 = cse241*v_rear_axle_1;
  const double cse272 = rear_axle_mass_kg*v_rear_axle_4;
  const double axle_ixx_kgm2 = p[14];
  const double cse237 = axle_ixx_kgm2 + (cse236*cse236)*rear_axle_mass_kg;
  const double cse275 = cse237*v_rear_axle_0;
  const double cse248 = cse246*front_axle_mass_kg;
  const double cse278 = cse248*v_front_axle_0;
  const double cse279 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse251 = axle_iyy_kgm2 + (cse86*cse86)*front_axle_mass_kg;
  const double cse280 = cse251*v_front_axle_1;
  const double cse289 = front_axle_mass_kg*v_front_axle_4;
  const double cse247 = axle_ixx_kgm2 + (cse246*cse246)*front_axle_mass_kg;
  const double cse292 = cse247*v_front_axle_0;
  const double axle_izz_kgm2 = p[16];
  const double cse311 = (0.5)*axle_izz_kgm2;
  const double chassis_mass_kg = p[3];
  const double cse312 = (0.5)*chassis_mass_kg;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse313 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse314 = (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + cse114*cse313 + cse148*cse313 + cse192*cse313 + cse222*cse313 + cse311*(v_front_axle_2*v_front_axle_2) + cse311*(v_rear_axle_2*v_rear_axle_2) + cse312*(vx_B_mps*vx_B_mps) + cse312*(vy_B_mps*vy_B_mps) + cse312*(vz_B_mps*vz_B_mps) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*v_front_axle_0*(cse246*cse289 + cse292) + (0.5)*v_front_axle_1*(cse279*cse86 + cse280) + (0.5)*v_front_axle_4*(cse278 + cse289) + (0.5)*v_front_axle_slider_3*(cse279 + cse93*front_axle_mass_kg) + (0.5)*v_rear_axle_0*(cse236*cse272 + cse275) + (0.5)*v_rear_axle_1*(cse166*cse262 + cse263) + (0.5)*v_rear_axle_4*(cse261 + cse272) + (0.5)*v_rear_axle_slider_3*(cse173*rear_axle_mass_kg + cse262);
  const double brake_bristle_fl_rad = x[32];
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rr_rad = x[35];
  const double derived26 = p[82];
  const double derived27 = p[83];
  const double derived28 = p[84];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double derived19 = p[75];
  const double cse127 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));
  const double brake_torque_fr_Nm = u[6];
  const double cse161 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));
  const double brake_torque_rl_Nm = u[7];
  const double cse205 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));
  const double brake_torque_rr_Nm = u[8];
  const double cse235 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));
  const double cse315 = (0.5)*tire_long_stiffness_npm;
  const double cse316 = (0.5)*tire_lat_stiffness_npm;
  const double cse317 = (0.5)*spring_rate_front_npm;
  const double cse318 = (0.5)*spring_rate_rear_npm;
  const double cse319 = ((1.0/4000000.0))*front_axle_heave_m;
  const double cse320 = -(1.0/4000000.0)*travel_compression_m;
  const double cse321 = ((1.0/8000000.0))*cse1;
  const double cse322 = cse319 + cse321;
  const double cse323 = ((1.0/4000000.0))*rear_axle_heave_m;
  const double cse324 = ((1.0/8000000.0))*cse35;
  const double cse325 = cse323 + cse324;
  const double derived37 = p[93];
  const double cse326 = (cse96*cse96)*derived37;
  const double cse327 = (cse130*cse130)*derived37;
  const double cse328 = (cse176*cse176)*derived37;
  const double cse329 = (cse208*cse208)*derived37;
  const double cse330 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse331 = -cse330;
  const double cse332 = (0.5)*(brake_bristle_fl_rad*brake_bristle_fl_rad)*cse127 + (0.5)*(brake_bristle_fr_rad*brake_bristle_fr_rad)*cse161 + (0.5)*(brake_bristle_rl_rad*brake_bristle_rl_rad)*cse205 + (0.5)*(brake_bristle_rr_rad*brake_bristle_rr_rad)*cse235 + bump_stop_rate_npm2*(((1.0/6.0))*(cse15*cse15*cse15) + ((1.0/6.0))*(cse16*std::sqrt(cse16)) - cse322 - cse330) + bump_stop_rate_npm2*(cse320 + cse322 + ((1.0/6.0))*(cse8*cse8*cse8) + ((1.0/6.0))*(cse9*std::sqrt(cse9))) + bump_stop_rate_npm2*(cse320 + cse325 + ((1.0/6.0))*(cse41*cse41*cse41) + ((1.0/6.0))*(cse42*std::sqrt(cse42))) + bump_stop_rate_npm2*(-cse325 - cse330 + ((1.0/6.0))*(cse46*cse46*cse46) + ((1.0/6.0))*(cse47*std::sqrt(cse47))) + bump_stop_rate_npm2*(((1.0/6.0))*(cse27*cse27*cse27) + ((1.0/6.0))*(cse28*std::sqrt(cse28)) + cse319 + cse320 - cse321) + bump_stop_rate_npm2*(((1.0/6.0))*(cse30*cse30*cse30) + ((1.0/6.0))*(cse31*std::sqrt(cse31)) - cse319 + cse321 + cse331) + bump_stop_rate_npm2*(cse320 + cse323 - cse324 + ((1.0/6.0))*(cse57*cse57*cse57) + ((1.0/6.0))*(cse58*std::sqrt(cse58))) + bump_stop_rate_npm2*(-cse323 + cse324 + cse331 + ((1.0/6.0))*(cse60*cse60*cse60) + ((1.0/6.0))*(cse61*std::sqrt(cse61))) - chassis_mass_kg*(-derived26*x_W_m - derived27*z_W_m + derived28*y_W_m) + cse24*cse317 + cse315*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse315*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse315*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse315*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse316*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse316*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse316*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse316*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cse317*cse5 + cse318*cse39 + cse318*cse54 + derived12*((0.25)*cse326 + (0.25)*cse97*std::sqrt(cse326 + 10000.0) + 2500.0*std::asinh(((1.0/100.0))*cse97)) + derived12*((0.25)*cse131*std::sqrt(cse327 + 10000.0) + (0.25)*cse327 + 2500.0*std::asinh(((1.0/100.0))*cse131)) + derived12*((0.25)*cse177*std::sqrt(cse328 + 10000.0) + (0.25)*cse328 + 2500.0*std::asinh(((1.0/100.0))*cse177)) + derived12*((0.25)*cse209*std::sqrt(cse329 + 10000.0) + (0.25)*cse329 + 2500.0*std::asinh(((1.0/100.0))*cse209)) - front_axle_mass_kg*(-cse296*derived26 + cse298*derived28 - cse87*derived27) - rear_axle_mass_kg*(-cse167*derived27 - cse303*derived26 + cse305*derived28) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse25*std::sqrt(cse25)) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse40*std::sqrt(cse40)) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse55*std::sqrt(cse55)) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse6*std::sqrt(cse6)) + (-1.0/3000000000000.0));
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse67*vx_B_mps + cse69*vy_B_mps + cse72*vz_B_mps;  // chassis_vx_W_mps
  y[7] = cse73*vx_B_mps + cse74*vy_B_mps + cse75*vz_B_mps;  // chassis_vy_W_mps
  y[8] = cse76*vy_B_mps + cse77*vz_B_mps - s_pitch*vx_B_mps;  // chassis_vz_W_mps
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
  y[34] = cse295 + cse296;  // wheel_centre_fl_x_W_m
  y[35] = cse297 + cse298;  // wheel_centre_fl_y_W_m
  y[36] = cse88;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = -cse253 + cse299;  // wheel_centre_fl_y_C_m
  y[39] = cse300 + cse301;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse295 + cse296;  // wheel_centre_fr_x_W_m
  y[48] = -cse297 + cse298;  // wheel_centre_fr_y_W_m
  y[49] = cse128;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse253 - cse299;  // wheel_centre_fr_y_C_m
  y[52] = -cse300 + cse301;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse302 + cse303;  // wheel_centre_rl_x_W_m
  y[61] = cse304 + cse305;  // wheel_centre_rl_y_W_m
  y[62] = cse168;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = -cse243 + cse306;  // wheel_centre_rl_y_C_m
  y[65] = cse307 + cse308;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse302 + cse303;  // wheel_centre_rr_x_W_m
  y[74] = -cse304 + cse305;  // wheel_centre_rr_y_W_m
  y[75] = cse206;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse243 - cse306;  // wheel_centre_rr_y_C_m
  y[78] = -cse307 + cse308;  // wheel_centre_rr_z_C_m
  y[79] = cse310;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse309)/cse310;  // load_transfer_ratio
  y[81] = cse67*slew_bearing_x_m + cse69*slew_bearing_y_m + cse72*slew_bearing_z_m + x_W_m;  // slew_bearing_x_W_m
  y[82] = cse73*slew_bearing_x_m + cse74*slew_bearing_y_m + cse75*slew_bearing_z_m + y_W_m;  // slew_bearing_y_W_m
  y[83] = cse76*slew_bearing_y_m + cse77*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;  // slew_bearing_z_W_m
  y[84] = cse314;  // energy_kinetic_J
  y[85] = cse332;  // energy_potential_J
  y[86] = cse314 + cse332;  // energy_mechanical_J
}

void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  double dx[kNumStates];
  derivatives_raw(t, x, u, p, dx);
  outputs_dx_raw(t, x, u, p, dx, y);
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

void derivatives(const Model& m, States& dX) noexcept {
  derivatives_raw(m.t_s, reinterpret_cast<const double*>(&m.X), reinterpret_cast<const double*>(&m.U),
                  reinterpret_cast<const double*>(&m.P), reinterpret_cast<double*>(&dX));
}

void step(Model& m) noexcept {
  if (m.error_status != nullptr) return;
  const double h = kBakedStep_s;
  const double t = m.t_s;
  double* x = reinterpret_cast<double*>(&m.X);
  const double* u = reinterpret_cast<const double*>(&m.U);
  const double* p = reinterpret_cast<const double*>(&m.P);
  double k[4][kNumStates];
  double xs[kNumStates];
  derivatives_raw(t, x, u, p, k[0]);
  // outputs at t from the first stage's derivatives (no second evaluation)
  outputs_dx_raw(t, x, u, p, k[0], reinterpret_cast<double*>(&m.Y));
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
      kNumParamSlots,
      &update_derived_raw,
      &outputs_dx_raw,
  };
  return kInfo;
}

}  // namespace vmsim::gen::vehicle
