// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#include "vehicle/vehicle.h"

#include <algorithm>
#include <cmath>

#include "vmsim_lanes.h"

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
    {"gravity_mps2", "m/s^2", "gravitational acceleration", "[K] standard gravity, rounded", 9.81,
     0.0, kInfinity, false, true},  // [0, inf)
    {"road_grade_rad", "rad", "road inclination about the world y axis, positive uphill along +x (gravity gets a -x part)", "[K] flat road; scenarios set slopes", 0.0,
     -1.57, 1.57, false, false},  // [-1.57, 1.57]
    {"road_bank_rad", "rad", "road cross slope about the world x axis, positive when the right (-y) side is higher (gravity gets a +y part)", "[K] flat road; scenarios set slopes", 0.0,
     -1.57, 1.57, false, false},  // [-1.57, 1.57]
    {"chassis_mass_kg", "kg", "sprung mass of the chassis (cab, frame, body; without axles and arm)", "[A] between the MAN 5t (7085 kg) and MAN 10t (10785 kg) chassis [S] of physics.md 1.8; total vehicle 11.8 t", 10000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"chassis_ixx_kgm2", "kg m^2", "chassis roll inertia about its centre of gravity", "[D] MAN 10t chassis Ixx 5238 kg m^2 [S] scaled by the mass ratio 10000/10785", 4857.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"chassis_iyy_kgm2", "kg m^2", "chassis pitch inertia about its centre of gravity", "[D] MAN 10t chassis Iyy 43361 kg m^2 [S] scaled by the mass ratio 10000/10785", 40205.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"chassis_izz_kgm2", "kg m^2", "chassis yaw inertia about its centre of gravity", "[D] MAN 10t chassis Izz 44746 kg m^2 [S] scaled by the mass ratio 10000/10785", 41489.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"wheelbase_m", "m", "distance from the front to the rear axle", "[S] MAN 5t wheelbase (physics.md 1.8)", 4.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cog_to_front_axle_m", "m", "longitudinal distance from the chassis centre of gravity back to the front axle", "[A] Kraz tractor 2.0 m [S]; MAN 5t 1.748 m, MAN 10t 2.248 m [S]", 2.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cog_height_m", "m", "height of the chassis centre of gravity above the road at the design position", "[A] loaded truck chassis", 1.3,
     0.0, kInfinity, true, true},  // (0, inf)
    {"roll_centre_height_front_m", "m", "height of the front axle's roll centre (its joint to the chassis) above the road", "[A] rigid axle on leaf springs, near the spring seats", 0.6,
     0.0, kInfinity, false, true},  // [0, inf)
    {"roll_centre_height_rear_m", "m", "height of the rear axle's roll centre (its joint to the chassis) above the road", "[A] rigid axle on leaf springs, near the spring seats", 0.6,
     0.0, kInfinity, false, true},  // [0, inf)
    {"front_axle_mass_kg", "kg", "front axle with knuckles and both wheels", "[D] MAN 5t front axle tube 405 kg + knuckles 2 x 145.6 kg + tires 2 x 104 kg [S]", 904.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"rear_axle_mass_kg", "kg", "rear axle with both wheels", "[D] MAN 5t rear axle tube 709 kg + tires 2 x 104 kg [S]", 917.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"axle_ixx_kgm2", "kg m^2", "roll inertia of an axle about its centre (wheels included)", "[D] MAN 5t rear axle tube Ixx 329 kg m^2 [S] + 2 x 104 kg tires at 1.035 m", 552.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"axle_iyy_kgm2", "kg m^2", "pitch inertia of an axle about its centre, without the wheels' spin inertia", "[S] MAN 5t rear axle tube Iyy", 16.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"axle_izz_kgm2", "kg m^2", "yaw inertia of an axle about its centre (wheels included)", "[D] MAN 5t rear axle tube Izz 330 kg m^2 [S] + 2 x 104 kg tires at 1.035 m", 553.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"track_front_m", "m", "front wheel track (distance between the tire contact centres)", "[S] MAN 5t spindle y = +-1.033 m (physics.md 1.8)", 2.066,
     0.0, kInfinity, true, true},  // (0, inf)
    {"track_rear_m", "m", "rear wheel track", "[S] MAN 5t spindle y = +-1.035 m (physics.md 1.8)", 2.07,
     0.0, kInfinity, true, true},  // (0, inf)
    {"spring_track_m", "m", "lateral distance between the left and right spring of an axle", "[D] physics.md 1.4 roll check (s = 1.0 m); MAN 5t 1.14-1.24 m [S]", 1.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"spring_rate_front_npm", "N/m", "linear rate of one front spring", "[D] physics.md 1.4 roll check (k = 300 kN/m per spring)", 300000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"spring_rate_rear_npm", "N/m", "linear rate of one rear spring", "[D] physics.md 1.4 roll check (k = 300 kN/m per spring)", 300000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"spring_rate_quadratic_npm2", "N/m^2", "progressive (quadratic) spring term k2 in F = k1 d + k2 d |d|, front and rear", "[A] near the MAN 5t rear spring k2 = 621.6 kN/m^2 [S]", 600000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"damper_compression_nspm", "N s/m", "damper coefficient c in compression, F = c v / (1 + kappa |v|)", "[S] MAN 5t damper, compression (physics.md 1.8)", 52500.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"damper_compression_degression_spm", "s/m", "damper degression kappa in compression", "[S] MAN 5t damper, compression (physics.md 1.8)", 3.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"damper_expansion_nspm", "N s/m", "damper coefficient c in expansion (rebound)", "[S] MAN 5t damper, expansion (physics.md 1.8)", 98700.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"damper_expansion_degression_spm", "s/m", "damper degression kappa in expansion", "[S] MAN 5t damper, expansion (physics.md 1.8)", 4.78,
     0.0, kInfinity, false, true},  // [0, inf)
    {"bump_stop_rate_npm2", "N/m^2", "quadratic rate of the bump and rebound stops beyond the travel limits", "[D] fits Chrono's truck stop table (12.5 kN at 50 mm beyond the limit) [S] with F = k e^2", 5000000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"travel_compression_m", "m", "spring compression travel from the design position to the bump stop", "[A] truck leaf suspension", 0.08,
     0.0, kInfinity, false, true},  // [0, inf)
    {"travel_rebound_m", "m", "spring extension travel from the design position to the rebound stop", "[A] truck leaf suspension", 0.1,
     0.0, kInfinity, false, true},  // [0, inf)
    {"tire_radius_m", "m", "unloaded tire radius", "[D] TMeasy truck guess for 315/80R22.5 (physics.md 1.8)", 0.538,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_rolling_radius_m", "m", "dynamic rolling radius r_D (slip and wheel torque arm)", "[D] r_D = 0.5 r_0 + 0.5 r_static with r_static = 0.503 m (physics.md 1.6, rho = 0.5)", 0.52,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_vertical_stiffness_npm", "N/m", "tire radial stiffness c_z", "[A] between the TMeasy guess 487 kN/m [D] and measured 0.8-1.2 MN/m [A] (physics.md 1.8)", 800000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_vertical_damping_nspm", "N s/m", "tire radial damping d_z", "[A] radial damping ratio about 0.05 on the axle mass", 2000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"tire_long_stiffness_npm", "N/m", "longitudinal stiffness c_x of the contact patch deflection (tire relaxation state)", "[D] c_x = 0.9 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6)", 720000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_lat_stiffness_npm", "N/m", "lateral stiffness c_y of the contact patch deflection", "[D] c_y = 0.8 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6)", 640000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_long_damping_nspm", "N s/m", "longitudinal patch damping d_x at speed", "[D] d = 0.05 sqrt(c_x m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6)", 433.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_lat_damping_nspm", "N s/m", "lateral patch damping d_y at speed", "[D] d = 0.05 sqrt(c_y m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6)", 408.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_standstill_damping_nspm", "N s/m", "extra patch damping at standstill, fading with speed, so the vehicle on its tires does not ring", "[A] damps the chassis-on-tire mode (about 15 rad/s), so a truck stopping under brakes rocks back once, not ringing", 100000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"tire_standstill_speed_mps", "m/s", "contact speed at which the standstill damping has fallen to half", "[A]", 0.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_slip_stiffness_per_load", "1", "longitudinal slip stiffness per unit wheel load, dF_x/ds / F_z (linear tire)", "[S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8)", 17.7,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_cornering_stiffness_per_load", "1/rad", "cornering stiffness per unit wheel load, dF_y/ds_y / F_z (linear tire)", "[S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8)", 5.9,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_friction_coefficient", "1", "road friction coefficient; the linear tire force saturates smoothly at mu F_z", "[S] TMeasy default peak friction (physics.md 1.8)", 0.8,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tire_rolling_resistance", "1", "rolling resistance coefficient (torque f F_z r_D against the spin)", "[S] Chrono TMeasy (physics.md 1.8)", 0.015,
     0.0, 1.0, false, true},  // [0, 1)
    {"slip_speed_threshold_mps", "m/s", "numerical threshold v_N in the slip denominator max(|v|, r_D |omega|, v_N) (paper, after Rill)", "[A] physics.md 1.6 recommends 0.01-0.1 m/s with tire deflection states; it sets the creep on a slope, v_N F_x / C", 0.02,
     0.0, kInfinity, true, true},  // (0, inf)
    {"wheel_spin_inertia_kgm2", "kg m^2", "spin inertia of one wheel about its axle", "[S] MAN 5t 14.00R20 tire Iyy (physics.md 1.8)", 31.7,
     0.0, kInfinity, true, true},  // (0, inf)
    {"brake_presliding_angle_rad", "rad", "wheel rotation at which a held brake reaches its full torque (bristle stiffness = torque / this)", "[A] holding stiffness of the brake at standstill (LuGre-type bristle state)", 0.01,
     0.0, kInfinity, true, true},  // (0, inf)
    {"brake_damping_time_s", "s", "bristle damping time of the brake (damping = stiffness x this)", "[A] damps the wheel-on-brake mode; its pole (torque/angle x this / wheel inertia) stays below 2400 1/s", 0.05,
     0.0, kInfinity, false, true},  // [0, inf)
    {"brake_torque_max_Nm", "N m", "brake torque capacity per wheel; larger commands are clamped", "[A] about 0.5 g deceleration of the loaded truck", 15000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"steering_ratio", "1", "steering-wheel angle per mean road-wheel angle", "[A] physics.md 1.7 (18-24)", 20.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"steering_time_constant_s", "s", "first-order lag of the power steering", "[A] physics.md 1.7", 0.1,
     0.0, kInfinity, true, true},  // (0, inf)
    {"max_road_wheel_angle_rad", "rad", "limit of the mean road-wheel angle (39 deg)", "[S] Chrono MAN 5t (physics.md 1.7)", 0.6807,
     0.0, 1.57, false, false},  // [0, 1.57]
    {"kingpin_track_m", "m", "distance between the front steering axes (Ackermann geometry)", "[A] slightly inside the 2.066 m front track", 1.8,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_bearing_x_m", "m", "slew bearing centre ahead of the chassis centre of gravity (chassis x)", "[A] arm mounted behind the cab", 0.5,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"slew_bearing_y_m", "m", "slew bearing centre left of the chassis centre of gravity (chassis y)", "[A] on the centre line", 0.0,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"slew_bearing_z_m", "m", "slew bearing centre above the chassis centre of gravity (chassis z)", "[A] on top of the frame", 0.3,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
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
  const double cse5 = cse4*(cse3 + front_axle_mass_kg);
  const double cse6 = cog_to_front_axle_m*cse2;
  const double rear_axle_mass_kg = p[13];
  const double cse7 = cse4*(cse6 + rear_axle_mass_kg);
  const double spring_rate_front_npm = p[20];
  const double cse8 = cse3*gravity_mps2;
  const double spring_rate_quadratic_npm2 = p[22];
  const double cse9 = 2.0*spring_rate_quadratic_npm2;
  const double spring_rate_rear_npm = p[21];
  const double cse10 = cse6*gravity_mps2;
  const double cog_height_m = p[9];
  const double roll_centre_height_front_m = p[10];
  const double cse11 = cog_height_m - roll_centre_height_front_m;
  const double roll_centre_height_rear_m = p[11];
  const double cse12 = cog_height_m - roll_centre_height_rear_m;
  const double tire_radius_m = p[30];
  const double cse13 = -tire_radius_m;
  const double tire_vertical_stiffness_npm = p[32];
  const double cse14 = (1.0/tire_vertical_stiffness_npm);
  const double cse15 = cse13 + cse14*cse5 + roll_centre_height_front_m;
  const double cse16 = -cse15;
  const double cse17 = cse13 + cse14*cse7 + roll_centre_height_rear_m;
  const double cse18 = -cse17;
  const double cse19 = cse18*rear_axle_mass_kg;
  const double axle_ixx_kgm2 = p[14];
  const double cse20 = axle_ixx_kgm2 + (cse17*cse17)*rear_axle_mass_kg;
  const double axle_iyy_kgm2 = p[15];
  const double cse21 = cse0*rear_axle_mass_kg;
  const double cse22 = (cse0*cse0);
  const double cse23 = cse16*front_axle_mass_kg;
  const double cse24 = axle_ixx_kgm2 + (cse15*cse15)*front_axle_mass_kg;
  const double cse25 = cog_to_front_axle_m*front_axle_mass_kg;
  const double cse26 = (cog_to_front_axle_m*cog_to_front_axle_m);
  const double road_grade_rad = p[1];
  const double road_bank_rad = p[2];
  const double cse27 = gravity_mps2*std::cos(road_grade_rad);
  const double tire_rolling_radius_m = p[31];
  const double slip_speed_threshold_mps = p[44];
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_standstill_speed_mps = p[39];
  const double brake_presliding_angle_rad = p[46];
  const double tire_rolling_resistance = p[43];
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse28 = cse21 + cse25;
  const double steering_ratio = p[49];
  const double steering_time_constant_s = p[50];
  p[56] = cse3*cse4;  // derived0
  p[57] = cse5;  // derived1
  p[58] = cse4*cse6;  // derived2
  p[59] = cse7;  // derived3
  p[60] = cse8/(spring_rate_front_npm + std::sqrt(cse8*cse9 + (spring_rate_front_npm*spring_rate_front_npm)));  // derived4
  p[61] = cse10/(spring_rate_rear_npm + std::sqrt(cse10*cse9 + (spring_rate_rear_npm*spring_rate_rear_npm)));  // derived5
  p[62] = -cse11;  // derived6
  p[63] = cse11;  // derived7
  p[64] = -cse12;  // derived8
  p[65] = cse0;  // derived9
  p[66] = cse12;  // derived10
  p[67] = cse1;  // derived11
  p[68] = cse16;  // derived12
  p[69] = cse18;  // derived13
  p[70] = cse19;  // derived14
  p[71] = cse20;  // derived15
  p[72] = axle_iyy_kgm2 + (cse18*cse18)*rear_axle_mass_kg;  // derived16
  p[73] = cse21;  // derived17
  p[74] = cse22;  // derived18
  p[75] = cse20 - cse22*rear_axle_mass_kg;  // derived19
  p[76] = cse23;  // derived20
  p[77] = cse24;  // derived21
  p[78] = axle_iyy_kgm2 + (cse16*cse16)*front_axle_mass_kg;  // derived22
  p[79] = cse25;  // derived23
  p[80] = cse26;  // derived24
  p[81] = cse24 - cse26*front_axle_mass_kg;  // derived25
  p[82] = gravity_mps2*std::sin(road_grade_rad);  // derived26
  p[83] = cse27*std::cos(road_bank_rad);  // derived27
  p[84] = cse27*std::sin(road_bank_rad);  // derived28
  p[85] = cse17*rear_axle_mass_kg;  // derived29
  p[86] = cse15*front_axle_mass_kg;  // derived30
  p[87] = (tire_rolling_radius_m*tire_rolling_radius_m);  // derived31
  p[88] = (slip_speed_threshold_mps*slip_speed_threshold_mps);  // derived32
  p[89] = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);  // derived33
  p[90] = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);  // derived34
  p[91] = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));  // derived35
  p[92] = (1.0/brake_presliding_angle_rad);  // derived36
  p[93] = tire_rolling_radius_m*tire_rolling_resistance;  // derived37
  p[94] = (1.0/wheel_spin_inertia_kgm2);  // derived38
  p[95] = chassis_mass_kg + front_axle_mass_kg + rear_axle_mass_kg;  // derived39
  p[96] = cse28;  // derived40
  p[97] = -cse28;  // derived41
  p[98] = -cse25;  // derived42
  p[99] = cog_to_front_axle_m*cse23;  // derived43
  p[100] = cse1*rear_axle_mass_kg;  // derived44
  p[101] = cse1*cse19;  // derived45
  p[102] = cse0*cse19;  // derived46
  p[103] = (1.0/steering_ratio);  // derived47
  p[104] = (1.0/steering_time_constant_s);  // derived48
  p[105] = (tire_vertical_stiffness_npm*tire_vertical_stiffness_npm);  // derived49
  p[106] = cse14;  // derived50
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
  (void)u;
  (void)p;
  // sines and cosines of the 6 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[13], x[17], x[3], x[4], x[5], x[36], 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double derived25 = p[81];
  const double c_front_axle_roll = trig_cos[0];
  const double derived20 = p[76];
  const double cse35 = c_front_axle_roll*derived20;
  const double h_front_axle_in_parent_2 = cse35;
  const double derived6 = p[62];
  const double front_axle_heave_m = x[12];
  const double cse20 = derived6 + front_axle_heave_m;
  const double derived24 = p[80];
  const double front_axle_mass_kg = p[12];
  const double cse38 = (cse20*cse20);
  const double cse39 = front_axle_mass_kg*(cse38 + derived24);
  const double cse40 = 2.0*cse20*h_front_axle_in_parent_2 + cse39;
  const double Ibar_front_axle_slider_in_parent_00 = cse40 + derived25;
  const double derived19 = p[75];
  const double c_rear_axle_roll = trig_cos[1];
  const double derived14 = p[70];
  const double cse28 = c_rear_axle_roll*derived14;
  const double h_rear_axle_in_parent_2 = cse28;
  const double derived8 = p[64];
  const double rear_axle_heave_m = x[16];
  const double cse22 = derived8 + rear_axle_heave_m;
  const double derived18 = p[74];
  const double rear_axle_mass_kg = p[13];
  const double cse31 = (cse22*cse22);
  const double cse32 = rear_axle_mass_kg*(cse31 + derived18);
  const double cse33 = 2.0*cse22*h_rear_axle_in_parent_2 + cse32;
  const double Ibar_rear_axle_slider_in_parent_00 = cse33 + derived19;
  const double chassis_ixx_kgm2 = p[4];
  const double cog_to_front_axle_m = p[8];
  const double s_front_axle_roll = trig_sin[0];
  const double cse34 = -derived20*s_front_axle_roll;
  const double h_front_axle_in_parent_1 = cse34;
  const double Ibar_front_axle_slider_in_parent_01 = -cog_to_front_axle_m*h_front_axle_in_parent_1;
  const double derived9 = p[65];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse27 = -derived14*s_rear_axle_roll;
  const double h_rear_axle_in_parent_1 = cse27;
  const double Ibar_rear_axle_slider_in_parent_01 = -derived9*h_rear_axle_in_parent_1;
  const double axle_izz_kgm2 = p[16];
  const double derived22 = p[78];
  const double cse36 = (s_front_axle_roll*s_front_axle_roll);
  const double cse37 = (c_front_axle_roll*c_front_axle_roll);
  const double Ibar_front_axle_in_parent_11 = axle_izz_kgm2*cse36 + cse37*derived22;
  const double Ibar_front_axle_slider_in_parent_11 = Ibar_front_axle_in_parent_11 + cse40;
  const double derived16 = p[72];
  const double cse29 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse30 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ibar_rear_axle_in_parent_11 = axle_izz_kgm2*cse29 + cse30*derived16;
  const double Ibar_rear_axle_slider_in_parent_11 = Ibar_rear_axle_in_parent_11 + cse33;
  const double chassis_iyy_kgm2 = p[5];
  const double derived23 = p[79];
  const double Ibar_front_axle_slider_in_parent_02 = -cog_to_front_axle_m*h_front_axle_in_parent_2 - cse20*derived23;
  const double derived17 = p[73];
  const double Ibar_rear_axle_slider_in_parent_02 = -cse22*derived17 - derived9*h_rear_axle_in_parent_2;
  const double Ibar_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived22*s_front_axle_roll;
  const double Ibar_front_axle_slider_in_parent_12 = Ibar_front_axle_in_parent_12 - cse20*h_front_axle_in_parent_1;
  const double Ibar_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived16*s_rear_axle_roll;
  const double Ibar_rear_axle_slider_in_parent_12 = Ibar_rear_axle_in_parent_12 - cse22*h_rear_axle_in_parent_1;
  const double Ibar_front_axle_in_parent_22 = axle_izz_kgm2*cse37 + cse36*derived22;
  const double Ibar_front_axle_slider_in_parent_22 = Ibar_front_axle_in_parent_22 - cse38*front_axle_mass_kg + cse39;
  const double Ibar_rear_axle_in_parent_22 = axle_izz_kgm2*cse30 + cse29*derived16;
  const double Ibar_rear_axle_slider_in_parent_22 = Ibar_rear_axle_in_parent_22 - cse31*rear_axle_mass_kg + cse32;
  const double chassis_izz_kgm2 = p[6];
  const double h_front_axle_slider_in_parent_2 = cse20*front_axle_mass_kg + h_front_axle_in_parent_2;
  const double h_rear_axle_slider_in_parent_2 = cse22*rear_axle_mass_kg + h_rear_axle_in_parent_2;
  const double cse60 = h_front_axle_slider_in_parent_2 + h_rear_axle_slider_in_parent_2;
  const double cse61 = h_front_axle_in_parent_1 + h_rear_axle_in_parent_1;
  const double derived39 = p[95];
  const double derived40 = p[96];
  const double derived41 = p[97];
  const double derived42 = p[98];
  const double derived21 = p[77];
  const double derived7 = p[63];
  const double cse21 = derived7 - front_axle_heave_m;
  const double derived43 = p[99];
  const double derived44 = p[100];
  const double derived15 = p[71];
  const double derived10 = p[66];
  const double cse23 = derived10 - rear_axle_heave_m;
  const double derived45 = p[101];
  const double derived46 = p[102];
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
  const double cse10 = c_roll*s_yaw;
  const double cse11 = c_yaw*s_pitch*s_roll - cse10;
  const double cse12 = s_roll*s_yaw;
  const double cse13 = c_roll*c_yaw;
  const double cse16 = cse12*s_pitch + cse13;
  const double c_pitch = trig_cos[3];
  const double cse18 = c_pitch*s_roll;
  const double cse44 = cse11*derived26 - cse16*derived28 + cse18*derived27;
  const double a_front_axle_slider_4 = cse44 - front_axle_heave_rate_mps*wx_B_radps;
  const double cse14 = cse12 + cse13*s_pitch;
  const double cse17 = -c_yaw*s_roll + cse10*s_pitch;
  const double cse19 = c_pitch*c_roll;
  const double cse45 = cse14*derived26 - cse17*derived28 + cse19*derived27;
  const double a_front_axle_slider_5 = cse45;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse21*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + front_axle_roll_rate_radps*v_front_axle_5;
  const double derived30 = p[86];
  const double R_W_front_axle_slider_01 = cse11;
  const double R_W_front_axle_slider_02 = cse14;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse16;
  const double R_W_front_axle_slider_12 = cse17;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_21 = cse18;
  const double R_W_front_axle_slider_22 = cse19;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double cse9 = c_pitch*c_yaw;
  const double R_W_front_axle_slider_00 = cse9;
  const double cse15 = c_pitch*s_yaw;
  const double R_W_front_axle_slider_10 = cse15;
  const double R_W_rear_axle_slider_01 = cse11;
  const double R_W_rear_axle_slider_02 = cse14;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse16;
  const double R_W_rear_axle_slider_12 = cse17;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_21 = cse18;
  const double R_W_rear_axle_slider_22 = cse19;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse9;
  const double R_W_rear_axle_slider_10 = cse15;
  const double brake_bristle_fl_rad = x[32];
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rr_rad = x[35];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double brake_capacity_fl_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_fr_Nm = u[6];
  const double brake_capacity_fr_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_rl_Nm = u[7];
  const double brake_capacity_rl_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_rr_Nm = u[8];
  const double brake_capacity_rr_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_damping_time_s = p[47];
  const double derived12 = p[68];
  const double derived13 = p[69];
  const double derived31 = p[87];
  const double derived32 = p[88];
  const double derived33 = p[89];
  const double derived34 = p[90];
  const double derived35 = p[91];
  const double derived36 = p[92];
  const double derived37 = p[93];
  const double derived38 = p[94];
  const double drive_torque_fl_Nm = u[1];
  const double drive_torque_fr_Nm = u[2];
  const double drive_torque_rl_Nm = u[3];
  const double drive_torque_rr_Nm = u[4];
  const double z_W_m = x[2];
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse19*cse20 + z_W_m;
  const double p_W_rear_axle_slider_2 = cse19*cse22 - derived9*s_pitch + z_W_m;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double c_road_wheel = trig_cos[5];
  const double s_road_wheel = trig_sin[5];
  const double tan_road_wheel = s_road_wheel/c_road_wheel;
  const double cse7 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse8 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse8/(-cse7 + wheelbase_m);
  const double tan_steer_fr = cse8/(cse7 + wheelbase_m);
  const double cse24 = -s_pitch;
  const double tire_R_W_axle_20_fl = cse24;
  const double tire_R_W_axle_20_fr = cse24;
  const double tire_R_W_axle_20_rl = cse24;
  const double tire_R_W_axle_20_rr = cse24;
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_defl_x_fl_m = x[24];
  const double tire_defl_x_fr_m = x[25];
  const double tire_defl_x_rl_m = x[26];
  const double tire_defl_x_rr_m = x[27];
  const double tire_defl_y_fl_m = x[28];
  const double tire_defl_y_fr_m = x[29];
  const double tire_defl_y_rl_m = x[30];
  const double tire_defl_y_rr_m = x[31];
  const double tire_friction_coefficient = p[42];
  const double tire_lat_damping_nspm = p[37];
  const double tire_lat_stiffness_npm = p[35];
  const double tire_long_damping_nspm = p[36];
  const double tire_long_stiffness_npm = p[34];
  const double tire_radius_m = p[30];
  const double tire_rolling_radius_m = p[31];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_standstill_damping_nspm = p[38];
  const double tire_vertical_damping_nspm = p[33];
  const double tire_vertical_stiffness_npm = p[32];
  const double track_front_m = p[17];
  const double track_rear_m = p[18];
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double vx_B_mps = x[9];
  const double v_front_axle_slider_3 = cse20*wy_B_radps + vx_B_mps;
  const double rear_axle_roll_rate_radps = x[19];
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double v_rear_axle_slider_4 = cse23*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[67];
  const double rear_axle_heave_rate_mps = x[18];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_slider_3 = cse22*wy_B_radps + vx_B_mps;
  const double wheel_speed_fl_radps = x[20];
  const double wheel_speed_fr_radps = x[21];
  const double wheel_speed_rl_radps = x[22];
  const double wheel_speed_rr_radps = x[23];
  // lane group tire: fl, fr, rl, rr computed together (detail::v4d)
  const detail::v4d tire_R_W_axle_00 = {R_W_front_axle_slider_00, R_W_front_axle_slider_00, R_W_rear_axle_slider_00, R_W_rear_axle_slider_00};
  const detail::v4d tire_R_W_axle_01 = {R_W_front_axle_01, R_W_front_axle_01, R_W_rear_axle_01, R_W_rear_axle_01};
  const detail::v4d tire_R_W_axle_02 = {R_W_front_axle_02, R_W_front_axle_02, R_W_rear_axle_02, R_W_rear_axle_02};
  const detail::v4d tire_R_W_axle_10 = {R_W_front_axle_slider_10, R_W_front_axle_slider_10, R_W_rear_axle_slider_10, R_W_rear_axle_slider_10};
  const detail::v4d tire_R_W_axle_11 = {R_W_front_axle_11, R_W_front_axle_11, R_W_rear_axle_11, R_W_rear_axle_11};
  const detail::v4d tire_R_W_axle_12 = {R_W_front_axle_12, R_W_front_axle_12, R_W_rear_axle_12, R_W_rear_axle_12};
  const detail::v4d tire_R_W_axle_20 = {tire_R_W_axle_20_fl, tire_R_W_axle_20_fr, tire_R_W_axle_20_rl, tire_R_W_axle_20_rr};
  const detail::v4d tire_R_W_axle_21 = {R_W_front_axle_21, R_W_front_axle_21, R_W_rear_axle_21, R_W_rear_axle_21};
  const detail::v4d tire_R_W_axle_22 = {R_W_front_axle_22, R_W_front_axle_22, R_W_rear_axle_22, R_W_rear_axle_22};
  const detail::v4d tire_axle_z_W_m = {p_W_front_axle_slider_2, p_W_front_axle_slider_2, p_W_rear_axle_slider_2, p_W_rear_axle_slider_2};
  const detail::v4d tire_axle_w0_radps = {v_front_axle_0, v_front_axle_0, v_rear_axle_0, v_rear_axle_0};
  const detail::v4d tire_axle_w1_radps = {v_front_axle_1, v_front_axle_1, v_rear_axle_1, v_rear_axle_1};
  const detail::v4d tire_axle_w2_radps = {v_front_axle_2, v_front_axle_2, v_rear_axle_2, v_rear_axle_2};
  const detail::v4d tire_axle_v0_mps = {v_front_axle_slider_3, v_front_axle_slider_3, v_rear_axle_slider_3, v_rear_axle_slider_3};
  const detail::v4d tire_axle_v1_mps = {v_front_axle_4, v_front_axle_4, v_rear_axle_4, v_rear_axle_4};
  const detail::v4d tire_axle_v2_mps = {v_front_axle_5, v_front_axle_5, v_rear_axle_5, v_rear_axle_5};
  const detail::v4d tire_centre_y_m = {(0.5)*track_front_m, -0.5*track_front_m, (0.5)*track_rear_m, -0.5*track_rear_m};
  const detail::v4d tire_centre_z_m = {derived12, derived12, derived13, derived13};
  const detail::v4d tire_tan_steer = {tan_steer_fl, tan_steer_fr, 0.0, 0.0};
  const detail::v4d tire_omega_radps = {wheel_speed_fl_radps, wheel_speed_fr_radps, wheel_speed_rl_radps, wheel_speed_rr_radps};
  const detail::v4d tire_defl_x_m = {tire_defl_x_fl_m, tire_defl_x_fr_m, tire_defl_x_rl_m, tire_defl_x_rr_m};
  const detail::v4d tire_defl_y_m = {tire_defl_y_fl_m, tire_defl_y_fr_m, tire_defl_y_rl_m, tire_defl_y_rr_m};
  const detail::v4d tire_bristle_rad = {brake_bristle_fl_rad, brake_bristle_fr_rad, brake_bristle_rl_rad, brake_bristle_rr_rad};
  const detail::v4d tire_brake_Nm = {brake_capacity_fl_Nm, brake_capacity_fr_Nm, brake_capacity_rl_Nm, brake_capacity_rr_Nm};
  const detail::v4d tire_drive_Nm = {drive_torque_fl_Nm, drive_torque_fr_Nm, drive_torque_rl_Nm, drive_torque_rr_Nm};
  const detail::v4d tire_wheel_height_m = tire_R_W_axle_21*tire_centre_y_m + tire_R_W_axle_22*tire_centre_z_m + tire_axle_z_W_m;  // [m] each lane wheel centre above the road
  const detail::v4d tire_wheel_height_rate_mps = tire_R_W_axle_20*(tire_axle_v0_mps + tire_axle_w1_radps*tire_centre_z_m - tire_axle_w2_radps*tire_centre_y_m) + tire_R_W_axle_21*(tire_axle_v1_mps - tire_axle_w0_radps*tire_centre_z_m) + tire_R_W_axle_22*(tire_axle_v2_mps + tire_axle_w0_radps*tire_centre_y_m);  // [m/s]
  const detail::v4d tire_t0 = tire_R_W_axle_20*tire_wheel_height_m;
  const detail::v4d tire_t1 = -tire_R_W_axle_21*tire_wheel_height_m + tire_centre_y_m;
  const detail::v4d tire_t2 = tire_axle_v2_mps + tire_axle_w0_radps*tire_t1 + tire_axle_w1_radps*tire_t0;
  const detail::v4d tire_t3 = -tire_R_W_axle_22*tire_wheel_height_m + tire_centre_z_m;
  const detail::v4d tire_t4 = tire_axle_v1_mps - tire_axle_w0_radps*tire_t3 - tire_axle_w2_radps*tire_t0;
  const detail::v4d tire_t5 = tire_axle_v0_mps + tire_axle_w1_radps*tire_t3 - tire_axle_w2_radps*tire_t1;
  const detail::v4d tire_t6 = tire_R_W_axle_10*tire_t5 + tire_R_W_axle_11*tire_t4 + tire_R_W_axle_12*tire_t2;
  const detail::v4d tire_t7 = (1.0/detail::v4_sqrt((tire_tan_steer*tire_tan_steer) + 1.0));
  const detail::v4d tire_t8 = c_pitch*tire_t7;
  const detail::v4d tire_t9 = tire_t7*tire_tan_steer;
  const detail::v4d tire_t10 = s_yaw*tire_t8 + tire_t9*(c_roll*c_yaw + s_pitch*s_roll*s_yaw);
  const detail::v4d tire_t11 = c_yaw*tire_t8 + tire_t9*(-c_roll*s_yaw + c_yaw*s_pitch*s_roll);
  const detail::v4d tire_t12 = (1.0/detail::v4_sqrt((tire_t10*tire_t10) + (tire_t11*tire_t11)));
  const detail::v4d tire_t13 = tire_t10*tire_t12;
  const detail::v4d tire_t14 = tire_R_W_axle_00*tire_t5 + tire_R_W_axle_01*tire_t4 + tire_R_W_axle_02*tire_t2;
  const detail::v4d tire_t15 = tire_t11*tire_t12;
  const detail::v4d tire_contact_vx_mps = tire_t13*tire_t6 + tire_t14*tire_t15;  // [m/s] contact point speed along the wheel
  const detail::v4d tire_contact_vy_mps = -tire_t13*tire_t14 + tire_t15*tire_t6;  // [m/s] contact point speed to the wheel's left
  const detail::v4d tire_t16 = tire_vertical_damping_nspm*tire_wheel_height_rate_mps;
  const detail::v4d tire_t17 = tire_radius_m - tire_wheel_height_m;
  const detail::v4d tire_Fz_N = -0.5*tire_t16 + (0.5)*tire_t17*tire_vertical_stiffness_npm + (0.5)*detail::v4_sqrt(((-tire_t16 + tire_t17*tire_vertical_stiffness_npm)*(-tire_t16 + tire_t17*tire_vertical_stiffness_npm)) + 10000.0);  // [N] each lane wheel load (lift-off at 0)
  const detail::v4d tire_t18 = (tire_contact_vx_mps*tire_contact_vx_mps);
  const detail::v4d tire_t19 = (tire_omega_radps*tire_omega_radps);
  const detail::v4d tire_t20 = derived31*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived32 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived33*(tire_slip_y*tire_slip_y)*tire_t23 + derived34*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived35*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
  const detail::v4d tire_t28 = tire_long_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_x_mps = (-tire_slip_speed_mps*tire_t24 - tire_t22*tire_t26)/(tire_slip_speed_mps*tire_t28 + tire_t26);  // [m/s]
  const detail::v4d tire_t29 = tire_defl_y_m*tire_lat_stiffness_npm;
  const detail::v4d tire_t30 = tire_cornering_stiffness_per_load*tire_t25;
  const detail::v4d tire_t31 = tire_lat_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_y_mps = (-tire_contact_vy_mps*tire_t30 - tire_slip_speed_mps*tire_t29)/(tire_slip_speed_mps*tire_t31 + tire_t30);  // [m/s]
  const detail::v4d tire_Fx_N = tire_defl_rate_x_mps*tire_t28 + tire_t24;  // [N] each lane tire force along the wheel heading
  const detail::v4d tire_Fy_N = tire_defl_rate_y_mps*tire_t31 + tire_t29;  // [N] each lane tire force to the wheel's left
  const detail::v4d tire_brake_bristle_rate_radps = -derived36*tire_bristle_rad*detail::v4_sqrt(tire_t19 + (1.0/10000000000.0)) + tire_omega_radps;  // [rad/s]
  const detail::v4d tire_brake_acting_torque_Nm = derived36*tire_brake_Nm*(brake_damping_time_s*tire_brake_bristle_rate_radps + tire_bristle_rad);  // [N m] each lane brake torque (against positive spin)
  const detail::v4d tire_wheel_accel_radps2 = derived38*(-derived37*tire_Fz_N*tire_omega_radps/detail::v4_sqrt(tire_t19 + (1.0/100.0)) - tire_Fx_N*tire_rolling_radius_m - tire_brake_acting_torque_Nm + tire_drive_Nm);  // [rad/s^2]
  const detail::v4d tire_t32 = tire_Fx_N*tire_t13 + tire_Fy_N*tire_t15;
  const detail::v4d tire_t33 = tire_Fx_N*tire_t15 - tire_Fy_N*tire_t13;
  const detail::v4d tire_t34 = tire_Fz_N*tire_R_W_axle_20 + tire_R_W_axle_00*tire_t33 + tire_R_W_axle_10*tire_t32;
  const detail::v4d tire_force_x_A_N = tire_t34;  // [N]
  const detail::v4d tire_t35 = tire_Fz_N*tire_R_W_axle_21 + tire_R_W_axle_01*tire_t33 + tire_R_W_axle_11*tire_t32;
  const detail::v4d tire_force_y_A_N = tire_t35;  // [N]
  const detail::v4d tire_t36 = tire_Fz_N*tire_R_W_axle_22 + tire_R_W_axle_02*tire_t33 + tire_R_W_axle_12*tire_t32;
  const detail::v4d tire_force_z_A_N = tire_t36;  // [N]
  const detail::v4d tire_moment_x_A_Nm = tire_t1*tire_t36 - tire_t3*tire_t35;  // [N m]
  const detail::v4d tire_moment_y_A_Nm = tire_t0*tire_t36 + tire_t3*tire_t34;  // [N m]
  const detail::v4d tire_moment_z_A_Nm = -tire_t0*tire_t35 - tire_t1*tire_t34;  // [N m]
  const double tire_moment_x_A_fl_Nm = tire_moment_x_A_Nm[0];  // [N m]
  const double tire_moment_x_A_fr_Nm = tire_moment_x_A_Nm[1];  // [N m]
  const double cse53 = v_front_axle_1*v_front_axle_2;
  const double cse54 = derived30*v_front_axle_0;
  const double cse55 = -a_front_axle_4*derived30 - axle_izz_kgm2*cse53 + cse53*derived22 + cse54*v_front_axle_5 + derived20*v_front_axle_2*v_front_axle_slider_3 + tire_moment_x_A_fl_Nm + tire_moment_x_A_fr_Nm;
  const double f_front_axle_0 = -cse55;
  const double tire_force_y_A_fl_N = tire_force_y_A_N[0];  // [N]
  const double tire_force_y_A_fr_N = tire_force_y_A_N[1];  // [N]
  const double cse58 = front_axle_mass_kg*v_front_axle_slider_3;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg + cse53*derived20 + cse58*v_front_axle_2 - front_axle_mass_kg*v_front_axle_0*v_front_axle_5 - tire_force_y_A_fl_N - tire_force_y_A_fr_N;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - front_axle_roll_rate_radps*v_front_axle_4;
  const double tire_force_z_A_fl_N = tire_force_z_A_N[0];  // [N]
  const double tire_force_z_A_fr_N = tire_force_z_A_N[1];  // [N]
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg - cse58*v_front_axle_1 - derived20*(v_front_axle_1*v_front_axle_1) + derived30*(v_front_axle_0*v_front_axle_0) + front_axle_mass_kg*v_front_axle_0*v_front_axle_4 - tire_force_z_A_fl_N - tire_force_z_A_fr_N;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double a_rear_axle_slider_4 = cse44 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_5 = cse45;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + rear_axle_roll_rate_radps*v_rear_axle_5;
  const double derived29 = p[85];
  const double tire_moment_x_A_rl_Nm = tire_moment_x_A_Nm[2];  // [N m]
  const double tire_moment_x_A_rr_Nm = tire_moment_x_A_Nm[3];  // [N m]
  const double cse46 = v_rear_axle_1*v_rear_axle_2;
  const double cse47 = derived29*v_rear_axle_0;
  const double cse48 = -a_rear_axle_4*derived29 - axle_izz_kgm2*cse46 + cse46*derived16 + cse47*v_rear_axle_5 + derived14*v_rear_axle_2*v_rear_axle_slider_3 + tire_moment_x_A_rl_Nm + tire_moment_x_A_rr_Nm;
  const double f_rear_axle_0 = -cse48;
  const double tire_force_y_A_rl_N = tire_force_y_A_N[2];  // [N]
  const double tire_force_y_A_rr_N = tire_force_y_A_N[3];  // [N]
  const double cse51 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse46*derived14 + cse51*v_rear_axle_2 - rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_5 - tire_force_y_A_rl_N - tire_force_y_A_rr_N;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - rear_axle_roll_rate_radps*v_rear_axle_4;
  const double tire_force_z_A_rl_N = tire_force_z_A_N[2];  // [N]
  const double tire_force_z_A_rr_N = tire_force_z_A_N[3];  // [N]
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg - cse51*v_rear_axle_1 - derived14*(v_rear_axle_1*v_rear_axle_1) + derived29*(v_rear_axle_0*v_rear_axle_0) + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4 - tire_force_z_A_rl_N - tire_force_z_A_rr_N;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double base_force_x_C_N = u[9];
  const double base_moment_y_C_Nm = u[13];
  const double a_front_axle_1 = front_axle_roll_rate_radps*v_front_axle_2;
  const double cse41 = derived27*s_pitch;
  const double cse42 = cse15*derived28;
  const double cse43 = -cse41 - cse42 + cse9*derived26;
  const double a_front_axle_slider_3 = cse43 + front_axle_heave_rate_mps*wy_B_radps;
  const double tire_force_x_A_fl_N = tire_force_x_A_N[0];  // [N]
  const double tire_force_x_A_fr_N = tire_force_x_A_N[1];  // [N]
  const double cse57 = front_axle_mass_kg*v_front_axle_4;
  const double f_front_axle_3 = a_front_axle_1*derived20 + a_front_axle_slider_3*front_axle_mass_kg - cse54*v_front_axle_2 - cse57*v_front_axle_2 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5 - tire_force_x_A_fl_N - tire_force_x_A_fr_N;
  const double tire_moment_y_A_fl_Nm = tire_moment_y_A_Nm[0];  // [N m]
  const double tire_moment_y_A_fr_Nm = tire_moment_y_A_Nm[1];  // [N m]
  const double cse56 = v_front_axle_0*v_front_axle_2;
  const double f_front_axle_1 = a_front_axle_1*derived22 + a_front_axle_slider_3*derived20 - axle_izz_kgm2*cse56 + cse56*derived21 + derived20*v_front_axle_1*v_front_axle_5 + derived30*v_front_axle_2*v_front_axle_4 - tire_moment_y_A_fl_Nm - tire_moment_y_A_fr_Nm;
  const double a_front_axle_2 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double tire_moment_z_A_fl_Nm = tire_moment_z_A_Nm[0];  // [N m]
  const double tire_moment_z_A_fr_Nm = tire_moment_z_A_Nm[1];  // [N m]
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 - tire_moment_z_A_fl_Nm - tire_moment_z_A_fr_Nm + v_front_axle_0*(-derived21*v_front_axle_1 + derived30*v_front_axle_slider_3) + v_front_axle_1*(-derived20*v_front_axle_4 + derived22*v_front_axle_0) + v_front_axle_4*(-derived30*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse57 + derived20*v_front_axle_0);
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse59 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse59;
  const double a_rear_axle_1 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_slider_3 = cse43 + rear_axle_heave_rate_mps*wy_B_radps;
  const double tire_force_x_A_rl_N = tire_force_x_A_N[2];  // [N]
  const double tire_force_x_A_rr_N = tire_force_x_A_N[3];  // [N]
  const double cse50 = rear_axle_mass_kg*v_rear_axle_4;
  const double f_rear_axle_3 = a_rear_axle_1*derived14 + a_rear_axle_slider_3*rear_axle_mass_kg - cse47*v_rear_axle_2 - cse50*v_rear_axle_2 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5 - tire_force_x_A_rl_N - tire_force_x_A_rr_N;
  const double tire_moment_y_A_rl_Nm = tire_moment_y_A_Nm[2];  // [N m]
  const double tire_moment_y_A_rr_Nm = tire_moment_y_A_Nm[3];  // [N m]
  const double cse49 = v_rear_axle_0*v_rear_axle_2;
  const double f_rear_axle_1 = a_rear_axle_1*derived16 + a_rear_axle_slider_3*derived14 - axle_izz_kgm2*cse49 + cse49*derived15 + derived14*v_rear_axle_1*v_rear_axle_5 + derived29*v_rear_axle_2*v_rear_axle_4 - tire_moment_y_A_rl_Nm - tire_moment_y_A_rr_Nm;
  const double a_rear_axle_2 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double tire_moment_z_A_rl_Nm = tire_moment_z_A_Nm[2];  // [N m]
  const double tire_moment_z_A_rr_Nm = tire_moment_z_A_Nm[3];  // [N m]
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 - tire_moment_z_A_rl_Nm - tire_moment_z_A_rr_Nm + v_rear_axle_0*(-derived15*v_rear_axle_1 + derived29*v_rear_axle_slider_3) + v_rear_axle_1*(-derived14*v_rear_axle_4 + derived16*v_rear_axle_0) + v_rear_axle_4*(-derived29*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse50 + derived14*v_rear_axle_0);
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse52 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse52;
  const double slew_bearing_x_m = p[53];
  const double base_moment_z_C_Nm = u[14];
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double chassis_mass_kg = p[3];
  const double bump_stop_rate_npm2 = p[27];
  const double damper_compression_degression_spm = p[24];
  const double damper_compression_nspm = p[23];
  const double damper_expansion_degression_spm = p[26];
  const double damper_expansion_nspm = p[25];
  const double derived4 = p[60];
  const double derived5 = p[61];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_quadratic_npm2 = p[22];
  const double spring_rate_rear_npm = p[21];
  const double spring_track_m = p[19];
  const double cse0 = (0.5)*spring_track_m;
  const double cse1 = cse0*s_front_axle_roll;
  const double strut_travel_m_front_left = cse1 + front_axle_heave_m;
  const double strut_travel_m_front_right = -cse1 + front_axle_heave_m;
  const double cse2 = cse0*s_rear_axle_roll;
  const double strut_travel_m_rear_left = cse2 + rear_axle_heave_m;
  const double strut_travel_m_rear_right = -cse2 + rear_axle_heave_m;
  const double cse3 = c_front_axle_roll*cse0;
  const double cse4 = cse3*front_axle_roll_rate_radps;
  const double strut_travel_rate_mps_front_left = cse4 + front_axle_heave_rate_mps;
  const double strut_travel_rate_mps_front_right = -cse4 + front_axle_heave_rate_mps;
  const double cse5 = c_rear_axle_roll*cse0;
  const double cse6 = cse5*rear_axle_roll_rate_radps;
  const double strut_travel_rate_mps_rear_left = cse6 + rear_axle_heave_rate_mps;
  const double strut_travel_rate_mps_rear_right = -cse6 + rear_axle_heave_rate_mps;
  const double travel_compression_m = p[28];
  const double travel_rebound_m = p[29];
  // lane group strut: front_left, front_right, rear_left, rear_right computed together (detail::v4d)
  const detail::v4d strut_rate_npm = {spring_rate_front_npm, spring_rate_front_npm, spring_rate_rear_npm, spring_rate_rear_npm};
  const detail::v4d strut_preload_m = {derived4, derived4, derived5, derived5};
  const detail::v4d strut_travel_m = {strut_travel_m_front_left, strut_travel_m_front_right, strut_travel_m_rear_left, strut_travel_m_rear_right};
  const detail::v4d strut_travel_rate_mps = {strut_travel_rate_mps_front_left, strut_travel_rate_mps_front_right, strut_travel_rate_mps_rear_left, strut_travel_rate_mps_rear_right};
  const detail::v4d strut_t0 = strut_preload_m + strut_travel_m;
  const detail::v4d strut_t1 = (0.5)*strut_travel_m;
  const detail::v4d strut_t2 = detail::v4_sqrt((strut_travel_rate_mps*strut_travel_rate_mps) + (1.0/1000000.0));
  const detail::v4d strut_t3 = (0.5)*strut_travel_rate_mps/strut_t2;
  const detail::v4d strut_spring_N = -bump_stop_rate_npm2*((-strut_t1 - 0.5*travel_rebound_m + (0.5)*detail::v4_sqrt(((-strut_travel_m - travel_rebound_m)*(-strut_travel_m - travel_rebound_m)) + (1.0/1000000.0)))*(-strut_t1 - 0.5*travel_rebound_m + (0.5)*detail::v4_sqrt(((-strut_travel_m - travel_rebound_m)*(-strut_travel_m - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((strut_t1 - 0.5*travel_compression_m + (0.5)*detail::v4_sqrt(((strut_travel_m - travel_compression_m)*(strut_travel_m - travel_compression_m)) + (1.0/1000000.0)))*(strut_t1 - 0.5*travel_compression_m + (0.5)*detail::v4_sqrt(((strut_travel_m - travel_compression_m)*(strut_travel_m - travel_compression_m)) + (1.0/1000000.0)))) + spring_rate_quadratic_npm2*strut_t0*detail::v4_sqrt((strut_t0*strut_t0) + (1.0/100000000.0)) + strut_rate_npm*strut_t0 + strut_travel_rate_mps*(damper_compression_nspm*(strut_t3 + 0.5)/(damper_compression_degression_spm*strut_t2 + 1.0) + damper_expansion_nspm*(0.5 - strut_t3)/(damper_expansion_degression_spm*strut_t2 + 1.0));  // [N] each lane suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_front_left_N = strut_spring_N[0];  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_front_right_N = strut_spring_N[1];  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rear_left_N = strut_spring_N[2];  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rear_right_N = strut_spring_N[3];  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse62 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
  const double wheel_accel_fl_radps2 = tire_wheel_accel_radps2[0];  // [rad/s^2]
  const double wheel_accel_fr_radps2 = tire_wheel_accel_radps2[1];  // [rad/s^2]
  const double wheel_accel_rl_radps2 = tire_wheel_accel_radps2[2];  // [rad/s^2]
  const double wheel_accel_rr_radps2 = tire_wheel_accel_radps2[3];  // [rad/s^2]
  const double tire_defl_rate_x_fl_mps = tire_defl_rate_x_mps[0];  // [m/s]
  const double tire_defl_rate_x_fr_mps = tire_defl_rate_x_mps[1];  // [m/s]
  const double tire_defl_rate_x_rl_mps = tire_defl_rate_x_mps[2];  // [m/s]
  const double tire_defl_rate_x_rr_mps = tire_defl_rate_x_mps[3];  // [m/s]
  const double tire_defl_rate_y_fl_mps = tire_defl_rate_y_mps[0];  // [m/s]
  const double tire_defl_rate_y_fr_mps = tire_defl_rate_y_mps[1];  // [m/s]
  const double tire_defl_rate_y_rl_mps = tire_defl_rate_y_mps[2];  // [m/s]
  const double tire_defl_rate_y_rr_mps = tire_defl_rate_y_mps[3];  // [m/s]
  const double brake_bristle_rate_fl_radps = tire_brake_bristle_rate_radps[0];  // [rad/s]
  const double brake_bristle_rate_fr_radps = tire_brake_bristle_rate_radps[1];  // [rad/s]
  const double brake_bristle_rate_rl_radps = tire_brake_bristle_rate_radps[2];  // [rad/s]
  const double brake_bristle_rate_rr_radps = tire_brake_bristle_rate_radps[3];  // [rad/s]
  const double derived47 = p[103];
  const double derived48 = p[104];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  // LDL^T solve of the 10 x 10 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ibar_front_axle_slider_in_parent_00 + Ibar_rear_axle_slider_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ibar_front_axle_slider_in_parent_01 + Ibar_rear_axle_slider_in_parent_01;
  double mm1_1 = Ibar_front_axle_slider_in_parent_11 + Ibar_rear_axle_slider_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ibar_front_axle_slider_in_parent_02 + Ibar_rear_axle_slider_in_parent_02;
  double mm2_1 = Ibar_front_axle_slider_in_parent_12 + Ibar_rear_axle_slider_in_parent_12;
  double mm2_2 = Ibar_front_axle_slider_in_parent_22 + Ibar_rear_axle_slider_in_parent_22 + chassis_izz_kgm2;
  double mm3_1 = cse60;
  double mm3_2 = -cse61;
  double mm3_3 = derived39;
  double mm4_0 = -cse60;
  double mm4_2 = derived40;
  double mm4_4 = derived39;
  double mm5_0 = cse61;
  double mm5_1 = derived41;
  double mm5_5 = derived39;
  double mm6_0 = h_front_axle_in_parent_1;
  double mm6_1 = derived42;
  double mm6_5 = front_axle_mass_kg;
  double mm6_6 = front_axle_mass_kg;
  double mm7_0 = -cse21*cse35 + derived21;
  double mm7_1 = derived43*s_front_axle_roll;
  double mm7_2 = -c_front_axle_roll*derived43;
  double mm7_4 = -cse35;
  double mm7_5 = cse34;
  double mm7_6 = cse34;
  double mm7_7 = derived21;
  double mm8_0 = h_rear_axle_in_parent_1;
  double mm8_1 = derived44;
  double mm8_5 = rear_axle_mass_kg;
  double mm8_8 = rear_axle_mass_kg;
  double mm9_0 = -cse23*cse28 + derived15;
  double mm9_1 = -derived45*s_rear_axle_roll;
  double mm9_2 = -c_rear_axle_roll*derived46;
  double mm9_4 = -cse28;
  double mm9_5 = cse27;
  double mm9_8 = cse27;
  double mm9_9 = derived15;
  double acc0 = -base_force_y_C_N*slew_bearing_z_m + base_force_z_C_N*slew_bearing_y_m + base_moment_x_C_Nm + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse21*f_front_axle_slider_4 - cse23*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0;
  double acc1 = base_force_x_C_N*slew_bearing_z_m - base_force_z_C_N*slew_bearing_x_m + base_moment_y_C_Nm - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse20*f_front_axle_3 - cse22*f_rear_axle_3 - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1;
  double acc2 = -base_force_x_C_N*slew_bearing_y_m + base_force_y_C_N*slew_bearing_x_m + base_moment_z_C_Nm + chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2;
  double acc3 = base_force_x_C_N + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*vz_B_mps*wy_B_radps - chassis_mass_kg*(c_pitch*c_yaw*derived26 - cse41 - cse42) - f_front_axle_3 - f_rear_axle_3;
  double acc4 = base_force_y_C_N - chassis_mass_kg*cse44 - chassis_mass_kg*vx_B_mps*wz_B_radps + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4;
  double acc5 = base_force_z_C_N - chassis_mass_kg*cse45 + chassis_mass_kg*vx_B_mps*wy_B_radps - chassis_mass_kg*vy_B_mps*wx_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5;
  double acc6 = -cse59 - spring_front_left_N - spring_front_right_N;
  double acc7 = -cse3*spring_front_left_N + cse3*spring_front_right_N + cse55;
  double acc8 = -cse52 - spring_rear_left_N - spring_rear_right_N;
  double acc9 = cse48 - cse5*spring_rear_left_N + cse5*spring_rear_right_N;
  const double inv_d9 = 1.0 / mm9_9;
  const double l8_9 = mm9_8 * inv_d9;
  const double l5_9 = mm9_5 * inv_d9;
  const double l4_9 = mm9_4 * inv_d9;
  const double l2_9 = mm9_2 * inv_d9;
  const double l1_9 = mm9_1 * inv_d9;
  const double l0_9 = mm9_0 * inv_d9;
  mm8_8 -= (mm9_8 * mm9_8) * inv_d9;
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
  mm5_5 -= (mm8_5 * mm8_5) * inv_d8;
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
  mm6_6 -= (mm7_6 * mm7_6) * inv_d7;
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
  mm5_5 -= (mm6_5 * mm6_5) * inv_d6;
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
  mm4_4 -= (mm5_4 * mm5_4) * inv_d5;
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
  mm2_2 -= (mm4_2 * mm4_2) * inv_d4;
  mm2_1 -= l1_4 * mm4_2;
  mm1_1 -= l1_4 * mm4_1;
  mm2_0 -= l0_4 * mm4_2;
  mm1_0 -= l0_4 * mm4_1;
  mm0_0 -= l0_4 * mm4_0;
  const double inv_d3 = 1.0 / mm3_3;
  const double l2_3 = mm3_2 * inv_d3;
  const double l1_3 = mm3_1 * inv_d3;
  mm2_2 -= (mm3_2 * mm3_2) * inv_d3;
  mm2_1 -= l1_3 * mm3_2;
  mm1_1 -= l1_3 * mm3_1;
  const double inv_d2 = 1.0 / mm2_2;
  const double l1_2 = mm2_1 * inv_d2;
  const double l0_2 = mm2_0 * inv_d2;
  mm1_1 -= (mm2_1 * mm2_1) * inv_d2;
  mm1_0 -= l0_2 * mm2_1;
  mm0_0 -= l0_2 * mm2_0;
  const double inv_d1 = 1.0 / mm1_1;
  const double l0_1 = mm1_0 * inv_d1;
  mm0_0 -= (mm1_0 * mm1_0) * inv_d1;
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
  acc2 -= l0_2 * acc0;
  acc2 -= l1_2 * acc1;
  acc3 -= l1_3 * acc1;
  acc3 -= l2_3 * acc2;
  acc4 -= l0_4 * acc0;
  acc4 -= l1_4 * acc1;
  acc4 -= l2_4 * acc2;
  acc5 -= l0_5 * acc0;
  acc5 -= l1_5 * acc1;
  acc5 -= l2_5 * acc2;
  acc5 -= l4_5 * acc4;
  acc6 -= l0_6 * acc0;
  acc6 -= l1_6 * acc1;
  acc6 -= l2_6 * acc2;
  acc6 -= l4_6 * acc4;
  acc6 -= l5_6 * acc5;
  acc7 -= l0_7 * acc0;
  acc7 -= l1_7 * acc1;
  acc7 -= l2_7 * acc2;
  acc7 -= l4_7 * acc4;
  acc7 -= l5_7 * acc5;
  acc7 -= l6_7 * acc6;
  acc8 -= l0_8 * acc0;
  acc8 -= l1_8 * acc1;
  acc8 -= l2_8 * acc2;
  acc8 -= l4_8 * acc4;
  acc8 -= l5_8 * acc5;
  acc9 -= l0_9 * acc0;
  acc9 -= l1_9 * acc1;
  acc9 -= l2_9 * acc2;
  acc9 -= l4_9 * acc4;
  acc9 -= l5_9 * acc5;
  acc9 -= l8_9 * acc8;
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
  dx[0] = cse11*vy_B_mps + cse14*vz_B_mps + cse9*vx_B_mps;  // d/dt x_W_m
  dx[1] = cse15*vx_B_mps + cse16*vy_B_mps + cse17*vz_B_mps;  // d/dt y_W_m
  dx[2] = cse18*vy_B_mps + cse19*vz_B_mps - s_pitch*vx_B_mps;  // d/dt z_W_m
  dx[3] = cse62;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse62*s_pitch + wx_B_radps;  // d/dt roll_rad
  dx[12] = front_axle_heave_rate_mps;  // d/dt front_axle_heave_m
  dx[13] = front_axle_roll_rate_radps;  // d/dt front_axle_roll_rad
  dx[16] = rear_axle_heave_rate_mps;  // d/dt rear_axle_heave_m
  dx[17] = rear_axle_roll_rate_radps;  // d/dt rear_axle_roll_rad
  dx[20] = wheel_accel_fl_radps2;  // d/dt wheel_speed_fl_radps
  dx[21] = wheel_accel_fr_radps2;  // d/dt wheel_speed_fr_radps
  dx[22] = wheel_accel_rl_radps2;  // d/dt wheel_speed_rl_radps
  dx[23] = wheel_accel_rr_radps2;  // d/dt wheel_speed_rr_radps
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
  dx[36] = derived48*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived47*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
}

void outputs_dx_raw(double t, const double* x, const double* u, const double* p, const double* dx,
                    double* y) noexcept {
  (void)t;
  (void)x;
  (void)u;
  (void)p;
  (void)dx;
  // sines and cosines of the 6 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[4], x[3], x[5], x[13], x[17], x[36], 0.0, 0.0};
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
  const double cse7 = c_pitch*c_yaw;
  const double s_pitch = trig_sin[0];
  const double s_roll = trig_sin[2];
  const double c_roll = trig_cos[2];
  const double s_yaw = trig_sin[1];
  const double cse8 = c_roll*s_yaw;
  const double cse9 = c_yaw*s_pitch*s_roll - cse8;
  const double cse10 = s_roll*s_yaw;
  const double cse11 = c_roll*c_yaw;
  const double cse12 = cse10 + cse11*s_pitch;
  const double cse13 = c_pitch*s_yaw;
  const double cse14 = cse10*s_pitch + cse11;
  const double cse15 = -c_yaw*s_roll + cse8*s_pitch;
  const double cse16 = c_pitch*s_roll;
  const double cse17 = c_pitch*c_roll;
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
  const double derived4 = p[60];
  const double derived5 = p[61];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_quadratic_npm2 = p[22];
  const double spring_rate_rear_npm = p[21];
  const double s_front_axle_roll = trig_sin[3];
  const double spring_track_m = p[19];
  const double cse0 = (0.5)*spring_track_m;
  const double cse1 = cse0*s_front_axle_roll;
  const double strut_travel_m_front_left = cse1 + front_axle_heave_m;
  const double strut_travel_m_front_right = -cse1 + front_axle_heave_m;
  const double s_rear_axle_roll = trig_sin[4];
  const double cse2 = cse0*s_rear_axle_roll;
  const double strut_travel_m_rear_left = cse2 + rear_axle_heave_m;
  const double strut_travel_m_rear_right = -cse2 + rear_axle_heave_m;
  const double front_axle_heave_rate_mps = x[14];
  const double c_front_axle_roll = trig_cos[3];
  const double front_axle_roll_rate_radps = x[15];
  const double cse3 = c_front_axle_roll*cse0*front_axle_roll_rate_radps;
  const double strut_travel_rate_mps_front_left = cse3 + front_axle_heave_rate_mps;
  const double strut_travel_rate_mps_front_right = -cse3 + front_axle_heave_rate_mps;
  const double rear_axle_heave_rate_mps = x[18];
  const double c_rear_axle_roll = trig_cos[4];
  const double rear_axle_roll_rate_radps = x[19];
  const double cse4 = c_rear_axle_roll*cse0*rear_axle_roll_rate_radps;
  const double strut_travel_rate_mps_rear_left = cse4 + rear_axle_heave_rate_mps;
  const double strut_travel_rate_mps_rear_right = -cse4 + rear_axle_heave_rate_mps;
  const double travel_compression_m = p[28];
  const double travel_rebound_m = p[29];
  // lane group strut: front_left, front_right, rear_left, rear_right computed together (detail::v4d)
  const detail::v4d strut_rate_npm = {spring_rate_front_npm, spring_rate_front_npm, spring_rate_rear_npm, spring_rate_rear_npm};
  const detail::v4d strut_preload_m = {derived4, derived4, derived5, derived5};
  const detail::v4d strut_travel_m = {strut_travel_m_front_left, strut_travel_m_front_right, strut_travel_m_rear_left, strut_travel_m_rear_right};
  const detail::v4d strut_travel_rate_mps = {strut_travel_rate_mps_front_left, strut_travel_rate_mps_front_right, strut_travel_rate_mps_rear_left, strut_travel_rate_mps_rear_right};
  const detail::v4d strut_t0 = strut_preload_m + strut_travel_m;
  const detail::v4d strut_t1 = (0.5)*strut_travel_m;
  const detail::v4d strut_t2 = detail::v4_sqrt((strut_travel_rate_mps*strut_travel_rate_mps) + (1.0/1000000.0));
  const detail::v4d strut_t3 = (0.5)*strut_travel_rate_mps/strut_t2;
  const detail::v4d strut_spring_N = -bump_stop_rate_npm2*((-strut_t1 - 0.5*travel_rebound_m + (0.5)*detail::v4_sqrt(((-strut_travel_m - travel_rebound_m)*(-strut_travel_m - travel_rebound_m)) + (1.0/1000000.0)))*(-strut_t1 - 0.5*travel_rebound_m + (0.5)*detail::v4_sqrt(((-strut_travel_m - travel_rebound_m)*(-strut_travel_m - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((strut_t1 - 0.5*travel_compression_m + (0.5)*detail::v4_sqrt(((strut_travel_m - travel_compression_m)*(strut_travel_m - travel_compression_m)) + (1.0/1000000.0)))*(strut_t1 - 0.5*travel_compression_m + (0.5)*detail::v4_sqrt(((strut_travel_m - travel_compression_m)*(strut_travel_m - travel_compression_m)) + (1.0/1000000.0)))) + spring_rate_quadratic_npm2*strut_t0*detail::v4_sqrt((strut_t0*strut_t0) + (1.0/100000000.0)) + strut_rate_npm*strut_t0 + strut_travel_rate_mps*(damper_compression_nspm*(strut_t3 + 0.5)/(damper_compression_degression_spm*strut_t2 + 1.0) + damper_expansion_nspm*(0.5 - strut_t3)/(damper_expansion_degression_spm*strut_t2 + 1.0));  // [N] each lane suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_front_left_N = strut_spring_N[0];  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_front_right_N = strut_spring_N[1];  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rear_left_N = strut_spring_N[2];  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rear_right_N = strut_spring_N[3];  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double R_W_front_axle_slider_01 = cse9;
  const double R_W_front_axle_slider_02 = cse12;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse14;
  const double R_W_front_axle_slider_12 = cse15;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_21 = cse16;
  const double R_W_front_axle_slider_22 = cse17;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse7;
  const double R_W_front_axle_slider_10 = cse13;
  const double R_W_rear_axle_slider_01 = cse9;
  const double R_W_rear_axle_slider_02 = cse12;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse14;
  const double R_W_rear_axle_slider_12 = cse15;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_21 = cse16;
  const double R_W_rear_axle_slider_22 = cse17;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse7;
  const double R_W_rear_axle_slider_10 = cse13;
  const double derived12 = p[68];
  const double derived13 = p[69];
  const double derived31 = p[87];
  const double derived32 = p[88];
  const double derived33 = p[89];
  const double derived34 = p[90];
  const double derived35 = p[91];
  const double cog_to_front_axle_m = p[8];
  const double derived6 = p[62];
  const double cse18 = derived6 + front_axle_heave_m;
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse17*cse18 + z_W_m;
  const double derived9 = p[65];
  const double derived8 = p[64];
  const double cse19 = derived8 + rear_axle_heave_m;
  const double p_W_rear_axle_slider_2 = cse17*cse19 - derived9*s_pitch + z_W_m;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double c_road_wheel = trig_cos[5];
  const double s_road_wheel = trig_sin[5];
  const double tan_road_wheel = s_road_wheel/c_road_wheel;
  const double cse5 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse6 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse6/(-cse5 + wheelbase_m);
  const double tan_steer_fr = cse6/(cse5 + wheelbase_m);
  const double cse20 = -s_pitch;
  const double tire_R_W_axle_20_fl = cse20;
  const double tire_R_W_axle_20_fr = cse20;
  const double tire_R_W_axle_20_rl = cse20;
  const double tire_R_W_axle_20_rr = cse20;
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_defl_x_fl_m = x[24];
  const double tire_defl_x_fr_m = x[25];
  const double tire_defl_x_rl_m = x[26];
  const double tire_defl_x_rr_m = x[27];
  const double tire_defl_y_fl_m = x[28];
  const double tire_defl_y_fr_m = x[29];
  const double tire_defl_y_rl_m = x[30];
  const double tire_defl_y_rr_m = x[31];
  const double tire_friction_coefficient = p[42];
  const double tire_lat_damping_nspm = p[37];
  const double tire_lat_stiffness_npm = p[35];
  const double tire_long_damping_nspm = p[36];
  const double tire_long_stiffness_npm = p[34];
  const double tire_radius_m = p[30];
  const double tire_rolling_radius_m = p[31];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_standstill_damping_nspm = p[38];
  const double tire_vertical_damping_nspm = p[33];
  const double tire_vertical_stiffness_npm = p[32];
  const double track_front_m = p[17];
  const double track_rear_m = p[18];
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double derived7 = p[63];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + vy_B_mps + wx_B_radps*(derived7 - front_axle_heave_m);
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double v_front_axle_slider_3 = cse18*wy_B_radps + vx_B_mps;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double derived10 = p[66];
  const double v_rear_axle_slider_4 = derived9*wz_B_radps + vy_B_mps + wx_B_radps*(derived10 - rear_axle_heave_m);
  const double derived11 = p[67];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_slider_3 = cse19*wy_B_radps + vx_B_mps;
  const double wheel_speed_fl_radps = x[20];
  const double wheel_speed_fr_radps = x[21];
  const double wheel_speed_rl_radps = x[22];
  const double wheel_speed_rr_radps = x[23];
  // lane group tire: fl, fr, rl, rr computed together (detail::v4d)
  const detail::v4d tire_R_W_axle_00 = {R_W_front_axle_slider_00, R_W_front_axle_slider_00, R_W_rear_axle_slider_00, R_W_rear_axle_slider_00};
  const detail::v4d tire_R_W_axle_01 = {R_W_front_axle_01, R_W_front_axle_01, R_W_rear_axle_01, R_W_rear_axle_01};
  const detail::v4d tire_R_W_axle_02 = {R_W_front_axle_02, R_W_front_axle_02, R_W_rear_axle_02, R_W_rear_axle_02};
  const detail::v4d tire_R_W_axle_10 = {R_W_front_axle_slider_10, R_W_front_axle_slider_10, R_W_rear_axle_slider_10, R_W_rear_axle_slider_10};
  const detail::v4d tire_R_W_axle_11 = {R_W_front_axle_11, R_W_front_axle_11, R_W_rear_axle_11, R_W_rear_axle_11};
  const detail::v4d tire_R_W_axle_12 = {R_W_front_axle_12, R_W_front_axle_12, R_W_rear_axle_12, R_W_rear_axle_12};
  const detail::v4d tire_R_W_axle_20 = {tire_R_W_axle_20_fl, tire_R_W_axle_20_fr, tire_R_W_axle_20_rl, tire_R_W_axle_20_rr};
  const detail::v4d tire_R_W_axle_21 = {R_W_front_axle_21, R_W_front_axle_21, R_W_rear_axle_21, R_W_rear_axle_21};
  const detail::v4d tire_R_W_axle_22 = {R_W_front_axle_22, R_W_front_axle_22, R_W_rear_axle_22, R_W_rear_axle_22};
  const detail::v4d tire_axle_z_W_m = {p_W_front_axle_slider_2, p_W_front_axle_slider_2, p_W_rear_axle_slider_2, p_W_rear_axle_slider_2};
  const detail::v4d tire_axle_w0_radps = {v_front_axle_0, v_front_axle_0, v_rear_axle_0, v_rear_axle_0};
  const detail::v4d tire_axle_w1_radps = {v_front_axle_1, v_front_axle_1, v_rear_axle_1, v_rear_axle_1};
  const detail::v4d tire_axle_w2_radps = {v_front_axle_2, v_front_axle_2, v_rear_axle_2, v_rear_axle_2};
  const detail::v4d tire_axle_v0_mps = {v_front_axle_slider_3, v_front_axle_slider_3, v_rear_axle_slider_3, v_rear_axle_slider_3};
  const detail::v4d tire_axle_v1_mps = {v_front_axle_4, v_front_axle_4, v_rear_axle_4, v_rear_axle_4};
  const detail::v4d tire_axle_v2_mps = {v_front_axle_5, v_front_axle_5, v_rear_axle_5, v_rear_axle_5};
  const detail::v4d tire_centre_y_m = {(0.5)*track_front_m, -0.5*track_front_m, (0.5)*track_rear_m, -0.5*track_rear_m};
  const detail::v4d tire_centre_z_m = {derived12, derived12, derived13, derived13};
  const detail::v4d tire_tan_steer = {tan_steer_fl, tan_steer_fr, 0.0, 0.0};
  const detail::v4d tire_omega_radps = {wheel_speed_fl_radps, wheel_speed_fr_radps, wheel_speed_rl_radps, wheel_speed_rr_radps};
  const detail::v4d tire_defl_x_m = {tire_defl_x_fl_m, tire_defl_x_fr_m, tire_defl_x_rl_m, tire_defl_x_rr_m};
  const detail::v4d tire_defl_y_m = {tire_defl_y_fl_m, tire_defl_y_fr_m, tire_defl_y_rl_m, tire_defl_y_rr_m};
  const detail::v4d tire_wheel_height_m = tire_R_W_axle_21*tire_centre_y_m + tire_R_W_axle_22*tire_centre_z_m + tire_axle_z_W_m;  // [m] each lane wheel centre above the road
  const detail::v4d tire_wheel_height_rate_mps = tire_R_W_axle_20*(tire_axle_v0_mps + tire_axle_w1_radps*tire_centre_z_m - tire_axle_w2_radps*tire_centre_y_m) + tire_R_W_axle_21*(tire_axle_v1_mps - tire_axle_w0_radps*tire_centre_z_m) + tire_R_W_axle_22*(tire_axle_v2_mps + tire_axle_w0_radps*tire_centre_y_m);  // [m/s]
  const detail::v4d tire_t0 = tire_R_W_axle_20*tire_wheel_height_m;
  const detail::v4d tire_t1 = -tire_R_W_axle_21*tire_wheel_height_m + tire_centre_y_m;
  const detail::v4d tire_t2 = tire_axle_v2_mps + tire_axle_w0_radps*tire_t1 + tire_axle_w1_radps*tire_t0;
  const detail::v4d tire_t3 = -tire_R_W_axle_22*tire_wheel_height_m + tire_centre_z_m;
  const detail::v4d tire_t4 = tire_axle_v1_mps - tire_axle_w0_radps*tire_t3 - tire_axle_w2_radps*tire_t0;
  const detail::v4d tire_t5 = tire_axle_v0_mps + tire_axle_w1_radps*tire_t3 - tire_axle_w2_radps*tire_t1;
  const detail::v4d tire_t6 = tire_R_W_axle_10*tire_t5 + tire_R_W_axle_11*tire_t4 + tire_R_W_axle_12*tire_t2;
  const detail::v4d tire_t7 = (1.0/detail::v4_sqrt((tire_tan_steer*tire_tan_steer) + 1.0));
  const detail::v4d tire_t8 = c_pitch*tire_t7;
  const detail::v4d tire_t9 = tire_t7*tire_tan_steer;
  const detail::v4d tire_t10 = s_yaw*tire_t8 + tire_t9*(c_roll*c_yaw + s_pitch*s_roll*s_yaw);
  const detail::v4d tire_t11 = c_yaw*tire_t8 + tire_t9*(-c_roll*s_yaw + c_yaw*s_pitch*s_roll);
  const detail::v4d tire_t12 = (1.0/detail::v4_sqrt((tire_t10*tire_t10) + (tire_t11*tire_t11)));
  const detail::v4d tire_t13 = tire_t10*tire_t12;
  const detail::v4d tire_t14 = tire_R_W_axle_00*tire_t5 + tire_R_W_axle_01*tire_t4 + tire_R_W_axle_02*tire_t2;
  const detail::v4d tire_t15 = tire_t11*tire_t12;
  const detail::v4d tire_contact_vx_mps = tire_t13*tire_t6 + tire_t14*tire_t15;  // [m/s] contact point speed along the wheel
  const detail::v4d tire_contact_vy_mps = -tire_t13*tire_t14 + tire_t15*tire_t6;  // [m/s] contact point speed to the wheel's left
  const detail::v4d tire_t16 = tire_vertical_damping_nspm*tire_wheel_height_rate_mps;
  const detail::v4d tire_t17 = tire_radius_m - tire_wheel_height_m;
  const detail::v4d tire_Fz_N = -0.5*tire_t16 + (0.5)*tire_t17*tire_vertical_stiffness_npm + (0.5)*detail::v4_sqrt(((-tire_t16 + tire_t17*tire_vertical_stiffness_npm)*(-tire_t16 + tire_t17*tire_vertical_stiffness_npm)) + 10000.0);  // [N] each lane wheel load (lift-off at 0)
  const detail::v4d tire_t18 = (tire_contact_vx_mps*tire_contact_vx_mps);
  const detail::v4d tire_t19 = (tire_omega_radps*tire_omega_radps);
  const detail::v4d tire_t20 = derived31*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived32 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived33*(tire_slip_y*tire_slip_y)*tire_t23 + derived34*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived35*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
  const detail::v4d tire_t28 = tire_long_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_x_mps = (-tire_slip_speed_mps*tire_t24 - tire_t22*tire_t26)/(tire_slip_speed_mps*tire_t28 + tire_t26);  // [m/s]
  const detail::v4d tire_t29 = tire_defl_y_m*tire_lat_stiffness_npm;
  const detail::v4d tire_t30 = tire_cornering_stiffness_per_load*tire_t25;
  const detail::v4d tire_t31 = tire_lat_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_y_mps = (-tire_contact_vy_mps*tire_t30 - tire_slip_speed_mps*tire_t29)/(tire_slip_speed_mps*tire_t31 + tire_t30);  // [m/s]
  const detail::v4d tire_Fx_N = tire_defl_rate_x_mps*tire_t28 + tire_t24;  // [N] each lane tire force along the wheel heading
  const detail::v4d tire_Fy_N = tire_defl_rate_y_mps*tire_t31 + tire_t29;  // [N] each lane tire force to the wheel's left
  const double Fz_fl_N = tire_Fz_N[0];  // [N] front left wheel load (lift-off at 0)
  const double Fx_fl_N = tire_Fx_N[0];  // [N] front left tire force along the wheel heading
  const double Fy_fl_N = tire_Fy_N[0];  // [N] front left tire force to the wheel's left
  const double slip_x_fl = tire_slip_x[0];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_fl = tire_slip_y[0];  // [1] lateral slip (~ -tan alpha)
  const double cse21 = (0.5)*track_front_m;
  const double cse52 = R_W_front_axle_01*cse21;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse7 + cse12*cse18 + x_W_m;
  const double cse53 = R_W_front_axle_02*derived12 + p_W_front_axle_slider_0;
  const double cse54 = R_W_front_axle_11*cse21;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse13 + cse15*cse18 + y_W_m;
  const double cse55 = R_W_front_axle_12*derived12 + p_W_front_axle_slider_1;
  const double cse56 = R_W_front_axle_21*cse21;
  const double cse57 = R_W_front_axle_22*derived12 + p_W_front_axle_slider_2;
  const double cse58 = c_front_axle_roll*cse21;
  const double cse59 = derived12*s_front_axle_roll;
  const double cse60 = cse21*s_front_axle_roll;
  const double cse61 = c_front_axle_roll*derived12 + cse18;
  const double Fz_fr_N = tire_Fz_N[1];  // [N] front right wheel load (lift-off at 0)
  const double Fx_fr_N = tire_Fx_N[1];  // [N] front right tire force along the wheel heading
  const double Fy_fr_N = tire_Fy_N[1];  // [N] front right tire force to the wheel's left
  const double slip_x_fr = tire_slip_x[1];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_fr = tire_slip_y[1];  // [1] lateral slip (~ -tan alpha)
  const double Fz_rl_N = tire_Fz_N[2];  // [N] rear left wheel load (lift-off at 0)
  const double Fx_rl_N = tire_Fx_N[2];  // [N] rear left tire force along the wheel heading
  const double Fy_rl_N = tire_Fy_N[2];  // [N] rear left tire force to the wheel's left
  const double slip_x_rl = tire_slip_x[2];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rl = tire_slip_y[2];  // [1] lateral slip (~ -tan alpha)
  const double cse22 = (0.5)*track_rear_m;
  const double cse62 = R_W_rear_axle_01*cse22;
  const double p_W_rear_axle_slider_0 = cse12*cse19 + cse7*derived9 + x_W_m;
  const double cse63 = R_W_rear_axle_02*derived13 + p_W_rear_axle_slider_0;
  const double cse64 = R_W_rear_axle_11*cse22;
  const double p_W_rear_axle_slider_1 = cse13*derived9 + cse15*cse19 + y_W_m;
  const double cse65 = R_W_rear_axle_12*derived13 + p_W_rear_axle_slider_1;
  const double cse66 = R_W_rear_axle_21*cse22;
  const double cse67 = R_W_rear_axle_22*derived13 + p_W_rear_axle_slider_2;
  const double cse68 = c_rear_axle_roll*cse22;
  const double cse69 = derived13*s_rear_axle_roll;
  const double cse70 = cse22*s_rear_axle_roll;
  const double cse71 = c_rear_axle_roll*derived13 + cse19;
  const double Fz_rr_N = tire_Fz_N[3];  // [N] rear right wheel load (lift-off at 0)
  const double Fx_rr_N = tire_Fx_N[3];  // [N] rear right tire force along the wheel heading
  const double Fy_rr_N = tire_Fy_N[3];  // [N] rear right tire force to the wheel's left
  const double slip_x_rr = tire_slip_x[3];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rr = tire_slip_y[3];  // [1] lateral slip (~ -tan alpha)
  const double cse72 = Fz_fl_N + Fz_rl_N;
  const double cse73 = Fz_fr_N + Fz_rr_N + cse72;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double chassis_ixx_kgm2 = p[4];
  const double chassis_iyy_kgm2 = p[5];
  const double chassis_izz_kgm2 = p[6];
  const double front_axle_mass_kg = p[12];
  const double rear_axle_mass_kg = p[13];
  const double derived14 = p[70];
  const double cse36 = derived14*v_rear_axle_slider_3;
  const double derived16 = p[72];
  const double cse37 = derived16*v_rear_axle_1;
  const double derived29 = p[85];
  const double cse38 = derived29*v_rear_axle_0;
  const double cse39 = derived14*v_rear_axle_1;
  const double derived15 = p[71];
  const double cse40 = derived15*v_rear_axle_0;
  const double cse41 = derived29*v_rear_axle_4;
  const double cse42 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse43 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double derived20 = p[76];
  const double cse44 = derived20*v_front_axle_slider_3;
  const double derived22 = p[78];
  const double cse45 = derived22*v_front_axle_1;
  const double derived30 = p[86];
  const double cse46 = derived30*v_front_axle_0;
  const double cse47 = derived20*v_front_axle_1;
  const double derived21 = p[77];
  const double cse48 = derived21*v_front_axle_0;
  const double cse49 = derived30*v_front_axle_4;
  const double cse50 = front_axle_mass_kg*v_front_axle_4;
  const double cse51 = front_axle_mass_kg*v_front_axle_slider_3;
  const double axle_izz_kgm2 = p[16];
  const double cse74 = (0.5)*axle_izz_kgm2;
  const double chassis_mass_kg = p[3];
  const double cse75 = (0.5)*chassis_mass_kg;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse76 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse77 = (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + cse74*(v_front_axle_2*v_front_axle_2) + cse74*(v_rear_axle_2*v_rear_axle_2) + cse75*(vx_B_mps*vx_B_mps) + cse75*(vy_B_mps*vy_B_mps) + cse75*(vz_B_mps*vz_B_mps) + cse76*(wheel_speed_fl_radps*wheel_speed_fl_radps) + cse76*(wheel_speed_fr_radps*wheel_speed_fr_radps) + cse76*(wheel_speed_rl_radps*wheel_speed_rl_radps) + cse76*(wheel_speed_rr_radps*wheel_speed_rr_radps) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*v_front_axle_0*(cse48 + cse49) + (0.5)*v_front_axle_1*(cse44 + cse45) + (0.5)*v_front_axle_4*(cse46 + cse50) + (0.5)*v_front_axle_slider_3*(cse47 + cse51) + (0.5)*v_rear_axle_0*(cse40 + cse41) + (0.5)*v_rear_axle_1*(cse36 + cse37) + (0.5)*v_rear_axle_4*(cse38 + cse42) + (0.5)*v_rear_axle_slider_3*(cse39 + cse43);
  const double brake_bristle_fl_rad = x[32];
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rr_rad = x[35];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double brake_capacity_fl_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_fr_Nm = u[6];
  const double brake_capacity_fr_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_rl_Nm = u[7];
  const double brake_capacity_rl_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_rr_Nm = u[8];
  const double brake_capacity_rr_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double derived26 = p[82];
  const double derived27 = p[83];
  const double derived28 = p[84];
  const double derived50 = p[106];
  const double cse78 = (0.5)*tire_long_stiffness_npm;
  const double cse79 = (0.5)*tire_lat_stiffness_npm;
  const double derived36 = p[92];
  const double cse80 = (0.5)*derived36;
  const double cse81 = ((derived4 + strut_travel_m_front_left)*(derived4 + strut_travel_m_front_left));
  const double cse82 = (0.5)*spring_rate_front_npm;
  const double cse83 = ((derived4 + strut_travel_m_front_right)*(derived4 + strut_travel_m_front_right));
  const double cse84 = ((derived5 + strut_travel_m_rear_left)*(derived5 + strut_travel_m_rear_left));
  const double cse85 = (0.5)*spring_rate_rear_npm;
  const double cse86 = ((derived5 + strut_travel_m_rear_right)*(derived5 + strut_travel_m_rear_right));
  const double cse87 = ((1.0/4000000.0))*strut_travel_m_front_left;
  const double cse88 = -(1.0/4000000.0)*travel_compression_m;
  const double cse89 = -travel_compression_m;
  const double cse90 = cse89 + strut_travel_m_front_left;
  const double cse91 = ((1.0/4000000.0))*strut_travel_m_front_right;
  const double cse92 = cse89 + strut_travel_m_front_right;
  const double cse93 = ((1.0/4000000.0))*strut_travel_m_rear_left;
  const double cse94 = cse89 + strut_travel_m_rear_left;
  const double cse95 = ((1.0/4000000.0))*strut_travel_m_rear_right;
  const double cse96 = cse89 + strut_travel_m_rear_right;
  const double cse97 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse98 = -strut_travel_m_front_left - travel_rebound_m;
  const double cse99 = -strut_travel_m_front_right - travel_rebound_m;
  const double cse100 = -strut_travel_m_rear_left - travel_rebound_m;
  const double cse101 = -strut_travel_m_rear_right - travel_rebound_m;
  const double wheel_height_fl_m = tire_wheel_height_m[0];  // [m] front left wheel centre above the road
  const double cse102 = tire_radius_m - wheel_height_fl_m;
  const double derived49 = p[105];
  const double cse103 = (cse102*cse102)*derived49;
  const double cse104 = ((1.0/100.0))*tire_vertical_stiffness_npm;
  const double cse105 = (0.25)*tire_vertical_stiffness_npm;
  const double wheel_height_fr_m = tire_wheel_height_m[1];  // [m] front right wheel centre above the road
  const double cse106 = tire_radius_m - wheel_height_fr_m;
  const double cse107 = (cse106*cse106)*derived49;
  const double wheel_height_rl_m = tire_wheel_height_m[2];  // [m] rear left wheel centre above the road
  const double cse108 = tire_radius_m - wheel_height_rl_m;
  const double cse109 = (cse108*cse108)*derived49;
  const double wheel_height_rr_m = tire_wheel_height_m[3];  // [m] rear right wheel centre above the road
  const double cse110 = tire_radius_m - wheel_height_rr_m;
  const double cse111 = (cse110*cse110)*derived49;
  const double cse112 = (brake_bristle_fl_rad*brake_bristle_fl_rad)*brake_capacity_fl_Nm*cse80 + (brake_bristle_fr_rad*brake_bristle_fr_rad)*brake_capacity_fr_Nm*cse80 + (brake_bristle_rl_rad*brake_bristle_rl_rad)*brake_capacity_rl_Nm*cse80 + (brake_bristle_rr_rad*brake_bristle_rr_rad)*brake_capacity_rr_Nm*cse80 + bump_stop_rate_npm2*(((1.0/6.0))*(cse100*cse100*cse100) - cse93 - cse97 + ((1.0/6.0))*(((cse100*cse100) + (1.0/1000000.0))*std::sqrt((cse100*cse100) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(((1.0/6.0))*(cse101*cse101*cse101) - cse95 - cse97 + ((1.0/6.0))*(((cse101*cse101) + (1.0/1000000.0))*std::sqrt((cse101*cse101) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse87 - cse97 + ((1.0/6.0))*(cse98*cse98*cse98) + ((1.0/6.0))*(((cse98*cse98) + (1.0/1000000.0))*std::sqrt((cse98*cse98) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse87 + cse88 + ((1.0/6.0))*(cse90*cse90*cse90) + ((1.0/6.0))*(((cse90*cse90) + (1.0/1000000.0))*std::sqrt((cse90*cse90) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse88 + cse91 + ((1.0/6.0))*(cse92*cse92*cse92) + ((1.0/6.0))*(((cse92*cse92) + (1.0/1000000.0))*std::sqrt((cse92*cse92) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse88 + cse93 + ((1.0/6.0))*(cse94*cse94*cse94) + ((1.0/6.0))*(((cse94*cse94) + (1.0/1000000.0))*std::sqrt((cse94*cse94) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse88 + cse95 + ((1.0/6.0))*(cse96*cse96*cse96) + ((1.0/6.0))*(((cse96*cse96) + (1.0/1000000.0))*std::sqrt((cse96*cse96) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse91 - cse97 + ((1.0/6.0))*(cse99*cse99*cse99) + ((1.0/6.0))*(((cse99*cse99) + (1.0/1000000.0))*std::sqrt((cse99*cse99) + (1.0/1000000.0)))) - chassis_mass_kg*(-derived26*x_W_m - derived27*z_W_m + derived28*y_W_m) + cse78*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse78*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse78*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse78*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse79*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse79*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse79*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse79*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cse81*cse82 + cse82*cse83 + cse84*cse85 + cse85*cse86 + derived50*(cse102*cse105*std::sqrt(cse103 + 10000.0) + (0.25)*cse103 + 2500.0*std::asinh(cse102*cse104)) + derived50*(cse105*cse106*std::sqrt(cse107 + 10000.0) + (0.25)*cse107 + 2500.0*std::asinh(cse104*cse106)) + derived50*(cse105*cse108*std::sqrt(cse109 + 10000.0) + (0.25)*cse109 + 2500.0*std::asinh(cse104*cse108)) + derived50*(cse105*cse110*std::sqrt(cse111 + 10000.0) + (0.25)*cse111 + 2500.0*std::asinh(cse104*cse110)) - front_axle_mass_kg*(-cse53*derived26 + cse55*derived28 - cse57*derived27) - rear_axle_mass_kg*(-cse63*derived26 + cse65*derived28 - cse67*derived27) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse81 + (1.0/100000000.0))*std::sqrt(cse81 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse83 + (1.0/100000000.0))*std::sqrt(cse83 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse84 + (1.0/100000000.0))*std::sqrt(cse84 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse86 + (1.0/100000000.0))*std::sqrt(cse86 + (1.0/100000000.0))) + (-1.0/3000000000000.0));
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse12*vz_B_mps + cse7*vx_B_mps + cse9*vy_B_mps;  // chassis_vx_W_mps
  y[7] = cse13*vx_B_mps + cse14*vy_B_mps + cse15*vz_B_mps;  // chassis_vy_W_mps
  y[8] = cse16*vy_B_mps + cse17*vz_B_mps - s_pitch*vx_B_mps;  // chassis_vz_W_mps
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
  y[23] = spring_front_left_N;  // spring_force_front_left_N
  y[24] = spring_front_right_N;  // spring_force_front_right_N
  y[25] = spring_rear_left_N;  // spring_force_rear_left_N
  y[26] = spring_rear_right_N;  // spring_force_rear_right_N
  y[27] = Fz_fl_N;  // wheel_load_fl_N
  y[28] = Fx_fl_N;  // tire_force_x_fl_N
  y[29] = Fy_fl_N;  // tire_force_y_fl_N
  y[30] = slip_x_fl;  // slip_x_fl
  y[31] = slip_y_fl;  // slip_y_fl
  y[32] = wheel_speed_fl_radps;  // wheel_speed_fl_radps
  y[33] = std::atan(tan_steer_fl);  // road_wheel_angle_fl_rad
  y[34] = cse52 + cse53;  // wheel_centre_fl_x_W_m
  y[35] = cse54 + cse55;  // wheel_centre_fl_y_W_m
  y[36] = cse56 + cse57;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = cse58 - cse59;  // wheel_centre_fl_y_C_m
  y[39] = cse60 + cse61;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse52 + cse53;  // wheel_centre_fr_x_W_m
  y[48] = -cse54 + cse55;  // wheel_centre_fr_y_W_m
  y[49] = -cse56 + cse57;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse58 - cse59;  // wheel_centre_fr_y_C_m
  y[52] = -cse60 + cse61;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse62 + cse63;  // wheel_centre_rl_x_W_m
  y[61] = cse64 + cse65;  // wheel_centre_rl_y_W_m
  y[62] = cse66 + cse67;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = cse68 - cse69;  // wheel_centre_rl_y_C_m
  y[65] = cse70 + cse71;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse62 + cse63;  // wheel_centre_rr_x_W_m
  y[74] = -cse64 + cse65;  // wheel_centre_rr_y_W_m
  y[75] = -cse66 + cse67;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse68 - cse69;  // wheel_centre_rr_y_C_m
  y[78] = -cse70 + cse71;  // wheel_centre_rr_z_C_m
  y[79] = cse73;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse72)/cse73;  // load_transfer_ratio
  y[81] = cse12*slew_bearing_z_m + cse7*slew_bearing_x_m + cse9*slew_bearing_y_m + x_W_m;  // slew_bearing_x_W_m
  y[82] = cse13*slew_bearing_x_m + cse14*slew_bearing_y_m + cse15*slew_bearing_z_m + y_W_m;  // slew_bearing_y_W_m
  y[83] = cse16*slew_bearing_y_m + cse17*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;  // slew_bearing_z_W_m
  y[84] = cse77;  // energy_kinetic_J
  y[85] = cse112;  // energy_potential_J
  y[86] = cse112 + cse77;  // energy_mechanical_J
}

void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  (void)t;
  (void)u;
  (void)p;
  // the derivatives, then the outputs that read them, in one block of shared subexpressions
  double dx[kNumStates];
  // sines and cosines of the 6 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[13], x[17], x[3], x[4], x[5], x[36], 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double derived25 = p[81];
  const double front_axle_roll_rad = x[13];
  const double c_front_axle_roll = trig_cos[0];
  const double derived20 = p[76];
  const double cse35 = c_front_axle_roll*derived20;
  const double h_front_axle_in_parent_2 = cse35;
  const double derived6 = p[62];
  const double front_axle_heave_m = x[12];
  const double cse20 = derived6 + front_axle_heave_m;
  const double derived24 = p[80];
  const double front_axle_mass_kg = p[12];
  const double cse38 = (cse20*cse20);
  const double cse39 = front_axle_mass_kg*(cse38 + derived24);
  const double cse40 = 2.0*cse20*h_front_axle_in_parent_2 + cse39;
  const double Ibar_front_axle_slider_in_parent_00 = cse40 + derived25;
  const double derived19 = p[75];
  const double rear_axle_roll_rad = x[17];
  const double c_rear_axle_roll = trig_cos[1];
  const double derived14 = p[70];
  const double cse28 = c_rear_axle_roll*derived14;
  const double h_rear_axle_in_parent_2 = cse28;
  const double derived8 = p[64];
  const double rear_axle_heave_m = x[16];
  const double cse22 = derived8 + rear_axle_heave_m;
  const double derived18 = p[74];
  const double rear_axle_mass_kg = p[13];
  const double cse31 = (cse22*cse22);
  const double cse32 = rear_axle_mass_kg*(cse31 + derived18);
  const double cse33 = 2.0*cse22*h_rear_axle_in_parent_2 + cse32;
  const double Ibar_rear_axle_slider_in_parent_00 = cse33 + derived19;
  const double chassis_ixx_kgm2 = p[4];
  const double cog_to_front_axle_m = p[8];
  const double s_front_axle_roll = trig_sin[0];
  const double cse34 = -derived20*s_front_axle_roll;
  const double h_front_axle_in_parent_1 = cse34;
  const double Ibar_front_axle_slider_in_parent_01 = -cog_to_front_axle_m*h_front_axle_in_parent_1;
  const double derived9 = p[65];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse27 = -derived14*s_rear_axle_roll;
  const double h_rear_axle_in_parent_1 = cse27;
  const double Ibar_rear_axle_slider_in_parent_01 = -derived9*h_rear_axle_in_parent_1;
  const double axle_izz_kgm2 = p[16];
  const double derived22 = p[78];
  const double cse36 = (s_front_axle_roll*s_front_axle_roll);
  const double cse37 = (c_front_axle_roll*c_front_axle_roll);
  const double Ibar_front_axle_in_parent_11 = axle_izz_kgm2*cse36 + cse37*derived22;
  const double Ibar_front_axle_slider_in_parent_11 = Ibar_front_axle_in_parent_11 + cse40;
  const double derived16 = p[72];
  const double cse29 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse30 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ibar_rear_axle_in_parent_11 = axle_izz_kgm2*cse29 + cse30*derived16;
  const double Ibar_rear_axle_slider_in_parent_11 = Ibar_rear_axle_in_parent_11 + cse33;
  const double chassis_iyy_kgm2 = p[5];
  const double derived23 = p[79];
  const double Ibar_front_axle_slider_in_parent_02 = -cog_to_front_axle_m*h_front_axle_in_parent_2 - cse20*derived23;
  const double derived17 = p[73];
  const double Ibar_rear_axle_slider_in_parent_02 = -cse22*derived17 - derived9*h_rear_axle_in_parent_2;
  const double Ibar_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived22*s_front_axle_roll;
  const double Ibar_front_axle_slider_in_parent_12 = Ibar_front_axle_in_parent_12 - cse20*h_front_axle_in_parent_1;
  const double Ibar_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived16*s_rear_axle_roll;
  const double Ibar_rear_axle_slider_in_parent_12 = Ibar_rear_axle_in_parent_12 - cse22*h_rear_axle_in_parent_1;
  const double Ibar_front_axle_in_parent_22 = axle_izz_kgm2*cse37 + cse36*derived22;
  const double Ibar_front_axle_slider_in_parent_22 = Ibar_front_axle_in_parent_22 - cse38*front_axle_mass_kg + cse39;
  const double Ibar_rear_axle_in_parent_22 = axle_izz_kgm2*cse30 + cse29*derived16;
  const double Ibar_rear_axle_slider_in_parent_22 = Ibar_rear_axle_in_parent_22 - cse31*rear_axle_mass_kg + cse32;
  const double chassis_izz_kgm2 = p[6];
  const double h_front_axle_slider_in_parent_2 = cse20*front_axle_mass_kg + h_front_axle_in_parent_2;
  const double h_rear_axle_slider_in_parent_2 = cse22*rear_axle_mass_kg + h_rear_axle_in_parent_2;
  const double cse68 = h_front_axle_slider_in_parent_2 + h_rear_axle_slider_in_parent_2;
  const double cse69 = h_front_axle_in_parent_1 + h_rear_axle_in_parent_1;
  const double derived39 = p[95];
  const double derived40 = p[96];
  const double derived41 = p[97];
  const double derived42 = p[98];
  const double derived21 = p[77];
  const double derived7 = p[63];
  const double cse21 = derived7 - front_axle_heave_m;
  const double derived43 = p[99];
  const double derived44 = p[100];
  const double derived15 = p[71];
  const double derived10 = p[66];
  const double cse23 = derived10 - rear_axle_heave_m;
  const double derived45 = p[101];
  const double derived46 = p[102];
  const double base_force_y_C_N = u[10];
  const double base_force_z_C_N = u[11];
  const double base_moment_x_C_Nm = u[12];
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived26 = p[82];
  const double derived27 = p[83];
  const double derived28 = p[84];
  const double yaw_rad = x[3];
  const double c_yaw = trig_cos[2];
  const double pitch_rad = x[4];
  const double s_pitch = trig_sin[3];
  const double roll_rad = x[5];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double s_yaw = trig_sin[2];
  const double cse10 = c_roll*s_yaw;
  const double cse11 = c_yaw*s_pitch*s_roll - cse10;
  const double cse12 = s_roll*s_yaw;
  const double cse13 = c_roll*c_yaw;
  const double cse16 = cse12*s_pitch + cse13;
  const double c_pitch = trig_cos[3];
  const double cse18 = c_pitch*s_roll;
  const double cse44 = cse11*derived26 - cse16*derived28 + cse18*derived27;
  const double a_front_axle_slider_4 = cse44 - front_axle_heave_rate_mps*wx_B_radps;
  const double cse14 = cse12 + cse13*s_pitch;
  const double cse17 = -c_yaw*s_roll + cse10*s_pitch;
  const double cse19 = c_pitch*c_roll;
  const double cse45 = cse14*derived26 - cse17*derived28 + cse19*derived27;
  const double a_front_axle_slider_5 = cse45;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse21*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + front_axle_roll_rate_radps*v_front_axle_5;
  const double derived30 = p[86];
  const double R_W_front_axle_slider_01 = cse11;
  const double R_W_front_axle_slider_02 = cse14;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse16;
  const double R_W_front_axle_slider_12 = cse17;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_21 = cse18;
  const double R_W_front_axle_slider_22 = cse19;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double cse9 = c_pitch*c_yaw;
  const double R_W_front_axle_slider_00 = cse9;
  const double cse15 = c_pitch*s_yaw;
  const double R_W_front_axle_slider_10 = cse15;
  const double R_W_rear_axle_slider_01 = cse11;
  const double R_W_rear_axle_slider_02 = cse14;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse16;
  const double R_W_rear_axle_slider_12 = cse17;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_21 = cse18;
  const double R_W_rear_axle_slider_22 = cse19;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse9;
  const double R_W_rear_axle_slider_10 = cse15;
  const double brake_bristle_fl_rad = x[32];
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rr_rad = x[35];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double brake_capacity_fl_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_fr_Nm = u[6];
  const double brake_capacity_fr_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_rl_Nm = u[7];
  const double brake_capacity_rl_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_torque_rr_Nm = u[8];
  const double brake_capacity_rr_Nm = std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));  // [N m] commanded brake torque within [0, brake_torque_max_Nm]
  const double brake_damping_time_s = p[47];
  const double derived12 = p[68];
  const double derived13 = p[69];
  const double derived31 = p[87];
  const double derived32 = p[88];
  const double derived33 = p[89];
  const double derived34 = p[90];
  const double derived35 = p[91];
  const double derived36 = p[92];
  const double derived37 = p[93];
  const double derived38 = p[94];
  const double drive_torque_fl_Nm = u[1];
  const double drive_torque_fr_Nm = u[2];
  const double drive_torque_rl_Nm = u[3];
  const double drive_torque_rr_Nm = u[4];
  const double z_W_m = x[2];
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse19*cse20 + z_W_m;
  const double p_W_rear_axle_slider_2 = cse19*cse22 - derived9*s_pitch + z_W_m;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double c_road_wheel = trig_cos[5];
  const double s_road_wheel = trig_sin[5];
  const double tan_road_wheel = s_road_wheel/c_road_wheel;
  const double cse7 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse8 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse8/(-cse7 + wheelbase_m);
  const double tan_steer_fr = cse8/(cse7 + wheelbase_m);
  const double cse24 = -s_pitch;
  const double tire_R_W_axle_20_fl = cse24;
  const double tire_R_W_axle_20_fr = cse24;
  const double tire_R_W_axle_20_rl = cse24;
  const double tire_R_W_axle_20_rr = cse24;
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_defl_x_fl_m = x[24];
  const double tire_defl_x_fr_m = x[25];
  const double tire_defl_x_rl_m = x[26];
  const double tire_defl_x_rr_m = x[27];
  const double tire_defl_y_fl_m = x[28];
  const double tire_defl_y_fr_m = x[29];
  const double tire_defl_y_rl_m = x[30];
  const double tire_defl_y_rr_m = x[31];
  const double tire_friction_coefficient = p[42];
  const double tire_lat_damping_nspm = p[37];
  const double tire_lat_stiffness_npm = p[35];
  const double tire_long_damping_nspm = p[36];
  const double tire_long_stiffness_npm = p[34];
  const double tire_radius_m = p[30];
  const double tire_rolling_radius_m = p[31];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_standstill_damping_nspm = p[38];
  const double tire_vertical_damping_nspm = p[33];
  const double tire_vertical_stiffness_npm = p[32];
  const double track_front_m = p[17];
  const double track_rear_m = p[18];
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double vx_B_mps = x[9];
  const double v_front_axle_slider_3 = cse20*wy_B_radps + vx_B_mps;
  const double rear_axle_roll_rate_radps = x[19];
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double v_rear_axle_slider_4 = cse23*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[67];
  const double rear_axle_heave_rate_mps = x[18];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_slider_3 = cse22*wy_B_radps + vx_B_mps;
  const double wheel_speed_fl_radps = x[20];
  const double wheel_speed_fr_radps = x[21];
  const double wheel_speed_rl_radps = x[22];
  const double wheel_speed_rr_radps = x[23];
  // lane group tire: fl, fr, rl, rr computed together (detail::v4d)
  const detail::v4d tire_R_W_axle_00 = {R_W_front_axle_slider_00, R_W_front_axle_slider_00, R_W_rear_axle_slider_00, R_W_rear_axle_slider_00};
  const detail::v4d tire_R_W_axle_01 = {R_W_front_axle_01, R_W_front_axle_01, R_W_rear_axle_01, R_W_rear_axle_01};
  const detail::v4d tire_R_W_axle_02 = {R_W_front_axle_02, R_W_front_axle_02, R_W_rear_axle_02, R_W_rear_axle_02};
  const detail::v4d tire_R_W_axle_10 = {R_W_front_axle_slider_10, R_W_front_axle_slider_10, R_W_rear_axle_slider_10, R_W_rear_axle_slider_10};
  const detail::v4d tire_R_W_axle_11 = {R_W_front_axle_11, R_W_front_axle_11, R_W_rear_axle_11, R_W_rear_axle_11};
  const detail::v4d tire_R_W_axle_12 = {R_W_front_axle_12, R_W_front_axle_12, R_W_rear_axle_12, R_W_rear_axle_12};
  const detail::v4d tire_R_W_axle_20 = {tire_R_W_axle_20_fl, tire_R_W_axle_20_fr, tire_R_W_axle_20_rl, tire_R_W_axle_20_rr};
  const detail::v4d tire_R_W_axle_21 = {R_W_front_axle_21, R_W_front_axle_21, R_W_rear_axle_21, R_W_rear_axle_21};
  const detail::v4d tire_R_W_axle_22 = {R_W_front_axle_22, R_W_front_axle_22, R_W_rear_axle_22, R_W_rear_axle_22};
  const detail::v4d tire_axle_z_W_m = {p_W_front_axle_slider_2, p_W_front_axle_slider_2, p_W_rear_axle_slider_2, p_W_rear_axle_slider_2};
  const detail::v4d tire_axle_w0_radps = {v_front_axle_0, v_front_axle_0, v_rear_axle_0, v_rear_axle_0};
  const detail::v4d tire_axle_w1_radps = {v_front_axle_1, v_front_axle_1, v_rear_axle_1, v_rear_axle_1};
  const detail::v4d tire_axle_w2_radps = {v_front_axle_2, v_front_axle_2, v_rear_axle_2, v_rear_axle_2};
  const detail::v4d tire_axle_v0_mps = {v_front_axle_slider_3, v_front_axle_slider_3, v_rear_axle_slider_3, v_rear_axle_slider_3};
  const detail::v4d tire_axle_v1_mps = {v_front_axle_4, v_front_axle_4, v_rear_axle_4, v_rear_axle_4};
  const detail::v4d tire_axle_v2_mps = {v_front_axle_5, v_front_axle_5, v_rear_axle_5, v_rear_axle_5};
  const detail::v4d tire_centre_y_m = {(0.5)*track_front_m, -0.5*track_front_m, (0.5)*track_rear_m, -0.5*track_rear_m};
  const detail::v4d tire_centre_z_m = {derived12, derived12, derived13, derived13};
  const detail::v4d tire_tan_steer = {tan_steer_fl, tan_steer_fr, 0.0, 0.0};
  const detail::v4d tire_omega_radps = {wheel_speed_fl_radps, wheel_speed_fr_radps, wheel_speed_rl_radps, wheel_speed_rr_radps};
  const detail::v4d tire_defl_x_m = {tire_defl_x_fl_m, tire_defl_x_fr_m, tire_defl_x_rl_m, tire_defl_x_rr_m};
  const detail::v4d tire_defl_y_m = {tire_defl_y_fl_m, tire_defl_y_fr_m, tire_defl_y_rl_m, tire_defl_y_rr_m};
  const detail::v4d tire_bristle_rad = {brake_bristle_fl_rad, brake_bristle_fr_rad, brake_bristle_rl_rad, brake_bristle_rr_rad};
  const detail::v4d tire_brake_Nm = {brake_capacity_fl_Nm, brake_capacity_fr_Nm, brake_capacity_rl_Nm, brake_capacity_rr_Nm};
  const detail::v4d tire_drive_Nm = {drive_torque_fl_Nm, drive_torque_fr_Nm, drive_torque_rl_Nm, drive_torque_rr_Nm};
  const detail::v4d tire_wheel_height_m = tire_R_W_axle_21*tire_centre_y_m + tire_R_W_axle_22*tire_centre_z_m + tire_axle_z_W_m;  // [m] each lane wheel centre above the road
  const detail::v4d tire_wheel_height_rate_mps = tire_R_W_axle_20*(tire_axle_v0_mps + tire_axle_w1_radps*tire_centre_z_m - tire_axle_w2_radps*tire_centre_y_m) + tire_R_W_axle_21*(tire_axle_v1_mps - tire_axle_w0_radps*tire_centre_z_m) + tire_R_W_axle_22*(tire_axle_v2_mps + tire_axle_w0_radps*tire_centre_y_m);  // [m/s]
  const detail::v4d tire_t0 = tire_R_W_axle_20*tire_wheel_height_m;
  const detail::v4d tire_t1 = -tire_R_W_axle_21*tire_wheel_height_m + tire_centre_y_m;
  const detail::v4d tire_t2 = tire_axle_v2_mps + tire_axle_w0_radps*tire_t1 + tire_axle_w1_radps*tire_t0;
  const detail::v4d tire_t3 = -tire_R_W_axle_22*tire_wheel_height_m + tire_centre_z_m;
  const detail::v4d tire_t4 = tire_axle_v1_mps - tire_axle_w0_radps*tire_t3 - tire_axle_w2_radps*tire_t0;
  const detail::v4d tire_t5 = tire_axle_v0_mps + tire_axle_w1_radps*tire_t3 - tire_axle_w2_radps*tire_t1;
  const detail::v4d tire_t6 = tire_R_W_axle_10*tire_t5 + tire_R_W_axle_11*tire_t4 + tire_R_W_axle_12*tire_t2;
  const detail::v4d tire_t7 = (1.0/detail::v4_sqrt((tire_tan_steer*tire_tan_steer) + 1.0));
  const detail::v4d tire_t8 = c_pitch*tire_t7;
  const detail::v4d tire_t9 = tire_t7*tire_tan_steer;
  const detail::v4d tire_t10 = s_yaw*tire_t8 + tire_t9*(c_roll*c_yaw + s_pitch*s_roll*s_yaw);
  const detail::v4d tire_t11 = c_yaw*tire_t8 + tire_t9*(-c_roll*s_yaw + c_yaw*s_pitch*s_roll);
  const detail::v4d tire_t12 = (1.0/detail::v4_sqrt((tire_t10*tire_t10) + (tire_t11*tire_t11)));
  const detail::v4d tire_t13 = tire_t10*tire_t12;
  const detail::v4d tire_t14 = tire_R_W_axle_00*tire_t5 + tire_R_W_axle_01*tire_t4 + tire_R_W_axle_02*tire_t2;
  const detail::v4d tire_t15 = tire_t11*tire_t12;
  const detail::v4d tire_contact_vx_mps = tire_t13*tire_t6 + tire_t14*tire_t15;  // [m/s] contact point speed along the wheel
  const detail::v4d tire_contact_vy_mps = -tire_t13*tire_t14 + tire_t15*tire_t6;  // [m/s] contact point speed to the wheel's left
  const detail::v4d tire_t16 = tire_vertical_damping_nspm*tire_wheel_height_rate_mps;
  const detail::v4d tire_t17 = tire_radius_m - tire_wheel_height_m;
  const detail::v4d tire_Fz_N = -0.5*tire_t16 + (0.5)*tire_t17*tire_vertical_stiffness_npm + (0.5)*detail::v4_sqrt(((-tire_t16 + tire_t17*tire_vertical_stiffness_npm)*(-tire_t16 + tire_t17*tire_vertical_stiffness_npm)) + 10000.0);  // [N] each lane wheel load (lift-off at 0)
  const detail::v4d tire_t18 = (tire_contact_vx_mps*tire_contact_vx_mps);
  const detail::v4d tire_t19 = (tire_omega_radps*tire_omega_radps);
  const detail::v4d tire_t20 = derived31*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived32 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived33*(tire_slip_y*tire_slip_y)*tire_t23 + derived34*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived35*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
  const detail::v4d tire_t28 = tire_long_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_x_mps = (-tire_slip_speed_mps*tire_t24 - tire_t22*tire_t26)/(tire_slip_speed_mps*tire_t28 + tire_t26);  // [m/s]
  const detail::v4d tire_t29 = tire_defl_y_m*tire_lat_stiffness_npm;
  const detail::v4d tire_t30 = tire_cornering_stiffness_per_load*tire_t25;
  const detail::v4d tire_t31 = tire_lat_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_y_mps = (-tire_contact_vy_mps*tire_t30 - tire_slip_speed_mps*tire_t29)/(tire_slip_speed_mps*tire_t31 + tire_t30);  // [m/s]
  const detail::v4d tire_Fx_N = tire_defl_rate_x_mps*tire_t28 + tire_t24;  // [N] each lane tire force along the wheel heading
  const detail::v4d tire_Fy_N = tire_defl_rate_y_mps*tire_t31 + tire_t29;  // [N] each lane tire force to the wheel's left
  const detail::v4d tire_brake_bristle_rate_radps = -derived36*tire_bristle_rad*detail::v4_sqrt(tire_t19 + (1.0/10000000000.0)) + tire_omega_radps;  // [rad/s]
  const detail::v4d tire_brake_acting_torque_Nm = derived36*tire_brake_Nm*(brake_damping_time_s*tire_brake_bristle_rate_radps + tire_bristle_rad);  // [N m] each lane brake torque (against positive spin)
  const detail::v4d tire_wheel_accel_radps2 = derived38*(-derived37*tire_Fz_N*tire_omega_radps/detail::v4_sqrt(tire_t19 + (1.0/100.0)) - tire_Fx_N*tire_rolling_radius_m - tire_brake_acting_torque_Nm + tire_drive_Nm);  // [rad/s^2]
  const detail::v4d tire_t32 = tire_Fx_N*tire_t13 + tire_Fy_N*tire_t15;
  const detail::v4d tire_t33 = tire_Fx_N*tire_t15 - tire_Fy_N*tire_t13;
  const detail::v4d tire_t34 = tire_Fz_N*tire_R_W_axle_20 + tire_R_W_axle_00*tire_t33 + tire_R_W_axle_10*tire_t32;
  const detail::v4d tire_force_x_A_N = tire_t34;  // [N]
  const detail::v4d tire_t35 = tire_Fz_N*tire_R_W_axle_21 + tire_R_W_axle_01*tire_t33 + tire_R_W_axle_11*tire_t32;
  const detail::v4d tire_force_y_A_N = tire_t35;  // [N]
  const detail::v4d tire_t36 = tire_Fz_N*tire_R_W_axle_22 + tire_R_W_axle_02*tire_t33 + tire_R_W_axle_12*tire_t32;
  const detail::v4d tire_force_z_A_N = tire_t36;  // [N]
  const detail::v4d tire_moment_x_A_Nm = tire_t1*tire_t36 - tire_t3*tire_t35;  // [N m]
  const detail::v4d tire_moment_y_A_Nm = tire_t0*tire_t36 + tire_t3*tire_t34;  // [N m]
  const detail::v4d tire_moment_z_A_Nm = -tire_t0*tire_t35 - tire_t1*tire_t34;  // [N m]
  const double tire_moment_x_A_fl_Nm = tire_moment_x_A_Nm[0];  // [N m]
  const double tire_moment_x_A_fr_Nm = tire_moment_x_A_Nm[1];  // [N m]
  const double cse57 = derived20*v_front_axle_slider_3;
  const double cse58 = derived22*v_front_axle_1;
  const double cse59 = derived30*v_front_axle_0;
  const double cse60 = axle_izz_kgm2*v_front_axle_2;
  const double cse61 = -a_front_axle_4*derived30 + cse57*v_front_axle_2 + cse58*v_front_axle_2 + cse59*v_front_axle_5 - cse60*v_front_axle_1 + tire_moment_x_A_fl_Nm + tire_moment_x_A_fr_Nm;
  const double f_front_axle_0 = -cse61;
  const double tire_force_y_A_fl_N = tire_force_y_A_N[0];  // [N]
  const double tire_force_y_A_fr_N = tire_force_y_A_N[1];  // [N]
  const double cse62 = derived20*v_front_axle_1;
  const double cse66 = front_axle_mass_kg*v_front_axle_slider_3;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg + cse62*v_front_axle_2 + cse66*v_front_axle_2 - front_axle_mass_kg*v_front_axle_0*v_front_axle_5 - tire_force_y_A_fl_N - tire_force_y_A_fr_N;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - front_axle_roll_rate_radps*v_front_axle_4;
  const double tire_force_z_A_fl_N = tire_force_z_A_N[0];  // [N]
  const double tire_force_z_A_fr_N = tire_force_z_A_N[1];  // [N]
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg - cse66*v_front_axle_1 - derived20*(v_front_axle_1*v_front_axle_1) + derived30*(v_front_axle_0*v_front_axle_0) + front_axle_mass_kg*v_front_axle_0*v_front_axle_4 - tire_force_z_A_fl_N - tire_force_z_A_fr_N;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double a_rear_axle_slider_4 = cse44 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_5 = cse45;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + rear_axle_roll_rate_radps*v_rear_axle_5;
  const double derived29 = p[85];
  const double tire_moment_x_A_rl_Nm = tire_moment_x_A_Nm[2];  // [N m]
  const double tire_moment_x_A_rr_Nm = tire_moment_x_A_Nm[3];  // [N m]
  const double cse46 = derived14*v_rear_axle_slider_3;
  const double cse47 = derived16*v_rear_axle_1;
  const double cse48 = derived29*v_rear_axle_0;
  const double cse49 = axle_izz_kgm2*v_rear_axle_2;
  const double cse50 = -a_rear_axle_4*derived29 + cse46*v_rear_axle_2 + cse47*v_rear_axle_2 + cse48*v_rear_axle_5 - cse49*v_rear_axle_1 + tire_moment_x_A_rl_Nm + tire_moment_x_A_rr_Nm;
  const double f_rear_axle_0 = -cse50;
  const double tire_force_y_A_rl_N = tire_force_y_A_N[2];  // [N]
  const double tire_force_y_A_rr_N = tire_force_y_A_N[3];  // [N]
  const double cse51 = derived14*v_rear_axle_1;
  const double cse55 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse51*v_rear_axle_2 + cse55*v_rear_axle_2 - rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_5 - tire_force_y_A_rl_N - tire_force_y_A_rr_N;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - rear_axle_roll_rate_radps*v_rear_axle_4;
  const double tire_force_z_A_rl_N = tire_force_z_A_N[2];  // [N]
  const double tire_force_z_A_rr_N = tire_force_z_A_N[3];  // [N]
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg - cse55*v_rear_axle_1 - derived14*(v_rear_axle_1*v_rear_axle_1) + derived29*(v_rear_axle_0*v_rear_axle_0) + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4 - tire_force_z_A_rl_N - tire_force_z_A_rr_N;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double base_force_x_C_N = u[9];
  const double base_moment_y_C_Nm = u[13];
  const double a_front_axle_1 = front_axle_roll_rate_radps*v_front_axle_2;
  const double cse41 = derived27*s_pitch;
  const double cse42 = cse15*derived28;
  const double cse43 = -cse41 - cse42 + cse9*derived26;
  const double a_front_axle_slider_3 = cse43 + front_axle_heave_rate_mps*wy_B_radps;
  const double tire_force_x_A_fl_N = tire_force_x_A_N[0];  // [N]
  const double tire_force_x_A_fr_N = tire_force_x_A_N[1];  // [N]
  const double cse65 = front_axle_mass_kg*v_front_axle_4;
  const double f_front_axle_3 = a_front_axle_1*derived20 + a_front_axle_slider_3*front_axle_mass_kg - cse59*v_front_axle_2 - cse65*v_front_axle_2 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5 - tire_force_x_A_fl_N - tire_force_x_A_fr_N;
  const double tire_moment_y_A_fl_Nm = tire_moment_y_A_Nm[0];  // [N m]
  const double tire_moment_y_A_fr_Nm = tire_moment_y_A_Nm[1];  // [N m]
  const double cse63 = derived21*v_front_axle_0;
  const double cse64 = derived30*v_front_axle_4;
  const double f_front_axle_1 = a_front_axle_1*derived22 + a_front_axle_slider_3*derived20 - cse60*v_front_axle_0 + cse62*v_front_axle_5 + cse63*v_front_axle_2 + cse64*v_front_axle_2 - tire_moment_y_A_fl_Nm - tire_moment_y_A_fr_Nm;
  const double a_front_axle_2 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double tire_moment_z_A_fl_Nm = tire_moment_z_A_Nm[0];  // [N m]
  const double tire_moment_z_A_fr_Nm = tire_moment_z_A_Nm[1];  // [N m]
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 - tire_moment_z_A_fl_Nm - tire_moment_z_A_fr_Nm + v_front_axle_0*(-derived21*v_front_axle_1 + derived30*v_front_axle_slider_3) + v_front_axle_1*(-derived20*v_front_axle_4 + derived22*v_front_axle_0) + v_front_axle_4*(-derived30*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse65 + derived20*v_front_axle_0);
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse67 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse67;
  const double a_rear_axle_1 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_slider_3 = cse43 + rear_axle_heave_rate_mps*wy_B_radps;
  const double tire_force_x_A_rl_N = tire_force_x_A_N[2];  // [N]
  const double tire_force_x_A_rr_N = tire_force_x_A_N[3];  // [N]
  const double cse54 = rear_axle_mass_kg*v_rear_axle_4;
  const double f_rear_axle_3 = a_rear_axle_1*derived14 + a_rear_axle_slider_3*rear_axle_mass_kg - cse48*v_rear_axle_2 - cse54*v_rear_axle_2 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5 - tire_force_x_A_rl_N - tire_force_x_A_rr_N;
  const double tire_moment_y_A_rl_Nm = tire_moment_y_A_Nm[2];  // [N m]
  const double tire_moment_y_A_rr_Nm = tire_moment_y_A_Nm[3];  // [N m]
  const double cse52 = derived15*v_rear_axle_0;
  const double cse53 = derived29*v_rear_axle_4;
  const double f_rear_axle_1 = a_rear_axle_1*derived16 + a_rear_axle_slider_3*derived14 - cse49*v_rear_axle_0 + cse51*v_rear_axle_5 + cse52*v_rear_axle_2 + cse53*v_rear_axle_2 - tire_moment_y_A_rl_Nm - tire_moment_y_A_rr_Nm;
  const double a_rear_axle_2 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double tire_moment_z_A_rl_Nm = tire_moment_z_A_Nm[2];  // [N m]
  const double tire_moment_z_A_rr_Nm = tire_moment_z_A_Nm[3];  // [N m]
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 - tire_moment_z_A_rl_Nm - tire_moment_z_A_rr_Nm + v_rear_axle_0*(-derived15*v_rear_axle_1 + derived29*v_rear_axle_slider_3) + v_rear_axle_1*(-derived14*v_rear_axle_4 + derived16*v_rear_axle_0) + v_rear_axle_4*(-derived29*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse54 + derived14*v_rear_axle_0);
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse56 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse56;
  const double slew_bearing_x_m = p[53];
  const double base_moment_z_C_Nm = u[14];
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double chassis_mass_kg = p[3];
  const double cse70 = vz_B_mps*wy_B_radps;
  const double cse71 = vx_B_mps*wz_B_radps;
  const double cse72 = vy_B_mps*wx_B_radps;
  const double bump_stop_rate_npm2 = p[27];
  const double damper_compression_degression_spm = p[24];
  const double damper_compression_nspm = p[23];
  const double damper_expansion_degression_spm = p[26];
  const double damper_expansion_nspm = p[25];
  const double derived4 = p[60];
  const double derived5 = p[61];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_quadratic_npm2 = p[22];
  const double spring_rate_rear_npm = p[21];
  const double spring_track_m = p[19];
  const double cse0 = (0.5)*spring_track_m;
  const double cse1 = cse0*s_front_axle_roll;
  const double strut_travel_m_front_left = cse1 + front_axle_heave_m;
  const double strut_travel_m_front_right = -cse1 + front_axle_heave_m;
  const double cse2 = cse0*s_rear_axle_roll;
  const double strut_travel_m_rear_left = cse2 + rear_axle_heave_m;
  const double strut_travel_m_rear_right = -cse2 + rear_axle_heave_m;
  const double cse3 = c_front_axle_roll*cse0;
  const double cse4 = cse3*front_axle_roll_rate_radps;
  const double strut_travel_rate_mps_front_left = cse4 + front_axle_heave_rate_mps;
  const double strut_travel_rate_mps_front_right = -cse4 + front_axle_heave_rate_mps;
  const double cse5 = c_rear_axle_roll*cse0;
  const double cse6 = cse5*rear_axle_roll_rate_radps;
  const double strut_travel_rate_mps_rear_left = cse6 + rear_axle_heave_rate_mps;
  const double strut_travel_rate_mps_rear_right = -cse6 + rear_axle_heave_rate_mps;
  const double travel_compression_m = p[28];
  const double travel_rebound_m = p[29];
  // lane group strut: front_left, front_right, rear_left, rear_right computed together (detail::v4d)
  const detail::v4d strut_rate_npm = {spring_rate_front_npm, spring_rate_front_npm, spring_rate_rear_npm, spring_rate_rear_npm};
  const detail::v4d strut_preload_m = {derived4, derived4, derived5, derived5};
  const detail::v4d strut_travel_m = {strut_travel_m_front_left, strut_travel_m_front_right, strut_travel_m_rear_left, strut_travel_m_rear_right};
  const detail::v4d strut_travel_rate_mps = {strut_travel_rate_mps_front_left, strut_travel_rate_mps_front_right, strut_travel_rate_mps_rear_left, strut_travel_rate_mps_rear_right};
  const detail::v4d strut_t0 = strut_preload_m + strut_travel_m;
  const detail::v4d strut_t1 = (0.5)*strut_travel_m;
  const detail::v4d strut_t2 = detail::v4_sqrt((strut_travel_rate_mps*strut_travel_rate_mps) + (1.0/1000000.0));
  const detail::v4d strut_t3 = (0.5)*strut_travel_rate_mps/strut_t2;
  const detail::v4d strut_spring_N = -bump_stop_rate_npm2*((-strut_t1 - 0.5*travel_rebound_m + (0.5)*detail::v4_sqrt(((-strut_travel_m - travel_rebound_m)*(-strut_travel_m - travel_rebound_m)) + (1.0/1000000.0)))*(-strut_t1 - 0.5*travel_rebound_m + (0.5)*detail::v4_sqrt(((-strut_travel_m - travel_rebound_m)*(-strut_travel_m - travel_rebound_m)) + (1.0/1000000.0)))) + bump_stop_rate_npm2*((strut_t1 - 0.5*travel_compression_m + (0.5)*detail::v4_sqrt(((strut_travel_m - travel_compression_m)*(strut_travel_m - travel_compression_m)) + (1.0/1000000.0)))*(strut_t1 - 0.5*travel_compression_m + (0.5)*detail::v4_sqrt(((strut_travel_m - travel_compression_m)*(strut_travel_m - travel_compression_m)) + (1.0/1000000.0)))) + spring_rate_quadratic_npm2*strut_t0*detail::v4_sqrt((strut_t0*strut_t0) + (1.0/100000000.0)) + strut_rate_npm*strut_t0 + strut_travel_rate_mps*(damper_compression_nspm*(strut_t3 + 0.5)/(damper_compression_degression_spm*strut_t2 + 1.0) + damper_expansion_nspm*(0.5 - strut_t3)/(damper_expansion_degression_spm*strut_t2 + 1.0));  // [N] each lane suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_front_left_N = strut_spring_N[0];  // [N] front left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_front_right_N = strut_spring_N[1];  // [N] front right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rear_left_N = strut_spring_N[2];  // [N] rear left suspension force (spring, stops, damper), pushing chassis and axle apart
  const double spring_rear_right_N = strut_spring_N[3];  // [N] rear right suspension force (spring, stops, damper), pushing chassis and axle apart
  const double cse73 = cse11*vy_B_mps + cse14*vz_B_mps + cse9*vx_B_mps;
  const double cse74 = cse15*vx_B_mps + cse16*vy_B_mps + cse17*vz_B_mps;
  const double cse75 = cse18*vy_B_mps + cse19*vz_B_mps - s_pitch*vx_B_mps;
  const double cse76 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
  const double wheel_accel_fl_radps2 = tire_wheel_accel_radps2[0];  // [rad/s^2]
  const double wheel_accel_fr_radps2 = tire_wheel_accel_radps2[1];  // [rad/s^2]
  const double wheel_accel_rl_radps2 = tire_wheel_accel_radps2[2];  // [rad/s^2]
  const double wheel_accel_rr_radps2 = tire_wheel_accel_radps2[3];  // [rad/s^2]
  const double tire_defl_rate_x_fl_mps = tire_defl_rate_x_mps[0];  // [m/s]
  const double tire_defl_rate_x_fr_mps = tire_defl_rate_x_mps[1];  // [m/s]
  const double tire_defl_rate_x_rl_mps = tire_defl_rate_x_mps[2];  // [m/s]
  const double tire_defl_rate_x_rr_mps = tire_defl_rate_x_mps[3];  // [m/s]
  const double tire_defl_rate_y_fl_mps = tire_defl_rate_y_mps[0];  // [m/s]
  const double tire_defl_rate_y_fr_mps = tire_defl_rate_y_mps[1];  // [m/s]
  const double tire_defl_rate_y_rl_mps = tire_defl_rate_y_mps[2];  // [m/s]
  const double tire_defl_rate_y_rr_mps = tire_defl_rate_y_mps[3];  // [m/s]
  const double brake_bristle_rate_fl_radps = tire_brake_bristle_rate_radps[0];  // [rad/s]
  const double brake_bristle_rate_fr_radps = tire_brake_bristle_rate_radps[1];  // [rad/s]
  const double brake_bristle_rate_rl_radps = tire_brake_bristle_rate_radps[2];  // [rad/s]
  const double brake_bristle_rate_rr_radps = tire_brake_bristle_rate_radps[3];  // [rad/s]
  const double derived47 = p[103];
  const double derived48 = p[104];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  // LDL^T solve of the 10 x 10 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ibar_front_axle_slider_in_parent_00 + Ibar_rear_axle_slider_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ibar_front_axle_slider_in_parent_01 + Ibar_rear_axle_slider_in_parent_01;
  double mm1_1 = Ibar_front_axle_slider_in_parent_11 + Ibar_rear_axle_slider_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ibar_front_axle_slider_in_parent_02 + Ibar_rear_axle_slider_in_parent_02;
  double mm2_1 = Ibar_front_axle_slider_in_parent_12 + Ibar_rear_axle_slider_in_parent_12;
  double mm2_2 = Ibar_front_axle_slider_in_parent_22 + Ibar_rear_axle_slider_in_parent_22 + chassis_izz_kgm2;
  double mm3_1 = cse68;
  double mm3_2 = -cse69;
  double mm3_3 = derived39;
  double mm4_0 = -cse68;
  double mm4_2 = derived40;
  double mm4_4 = derived39;
  double mm5_0 = cse69;
  double mm5_1 = derived41;
  double mm5_5 = derived39;
  double mm6_0 = h_front_axle_in_parent_1;
  double mm6_1 = derived42;
  double mm6_5 = front_axle_mass_kg;
  double mm6_6 = front_axle_mass_kg;
  double mm7_0 = -cse21*cse35 + derived21;
  double mm7_1 = derived43*s_front_axle_roll;
  double mm7_2 = -c_front_axle_roll*derived43;
  double mm7_4 = -cse35;
  double mm7_5 = cse34;
  double mm7_6 = cse34;
  double mm7_7 = derived21;
  double mm8_0 = h_rear_axle_in_parent_1;
  double mm8_1 = derived44;
  double mm8_5 = rear_axle_mass_kg;
  double mm8_8 = rear_axle_mass_kg;
  double mm9_0 = -cse23*cse28 + derived15;
  double mm9_1 = -derived45*s_rear_axle_roll;
  double mm9_2 = -c_rear_axle_roll*derived46;
  double mm9_4 = -cse28;
  double mm9_5 = cse27;
  double mm9_8 = cse27;
  double mm9_9 = derived15;
  double acc0 = -base_force_y_C_N*slew_bearing_z_m + base_force_z_C_N*slew_bearing_y_m + base_moment_x_C_Nm + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse21*f_front_axle_slider_4 - cse23*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0;
  double acc1 = base_force_x_C_N*slew_bearing_z_m - base_force_z_C_N*slew_bearing_x_m + base_moment_y_C_Nm - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse20*f_front_axle_3 - cse22*f_rear_axle_3 - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1;
  double acc2 = -base_force_x_C_N*slew_bearing_y_m + base_force_y_C_N*slew_bearing_x_m + base_moment_z_C_Nm + chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2;
  double acc3 = base_force_x_C_N - chassis_mass_kg*cse70 + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*(c_pitch*c_yaw*derived26 - cse41 - cse42) - f_front_axle_3 - f_rear_axle_3;
  double acc4 = base_force_y_C_N - chassis_mass_kg*cse44 - chassis_mass_kg*cse71 + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4;
  double acc5 = base_force_z_C_N - chassis_mass_kg*cse45 - chassis_mass_kg*cse72 + chassis_mass_kg*vx_B_mps*wy_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5;
  double acc6 = -cse67 - spring_front_left_N - spring_front_right_N;
  double acc7 = -cse3*spring_front_left_N + cse3*spring_front_right_N + cse61;
  double acc8 = -cse56 - spring_rear_left_N - spring_rear_right_N;
  double acc9 = -cse5*spring_rear_left_N + cse5*spring_rear_right_N + cse50;
  const double inv_d9 = 1.0 / mm9_9;
  const double l8_9 = mm9_8 * inv_d9;
  const double l5_9 = mm9_5 * inv_d9;
  const double l4_9 = mm9_4 * inv_d9;
  const double l2_9 = mm9_2 * inv_d9;
  const double l1_9 = mm9_1 * inv_d9;
  const double l0_9 = mm9_0 * inv_d9;
  mm8_8 -= (mm9_8 * mm9_8) * inv_d9;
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
  mm5_5 -= (mm8_5 * mm8_5) * inv_d8;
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
  mm6_6 -= (mm7_6 * mm7_6) * inv_d7;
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
  mm5_5 -= (mm6_5 * mm6_5) * inv_d6;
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
  mm4_4 -= (mm5_4 * mm5_4) * inv_d5;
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
  mm2_2 -= (mm4_2 * mm4_2) * inv_d4;
  mm2_1 -= l1_4 * mm4_2;
  mm1_1 -= l1_4 * mm4_1;
  mm2_0 -= l0_4 * mm4_2;
  mm1_0 -= l0_4 * mm4_1;
  mm0_0 -= l0_4 * mm4_0;
  const double inv_d3 = 1.0 / mm3_3;
  const double l2_3 = mm3_2 * inv_d3;
  const double l1_3 = mm3_1 * inv_d3;
  mm2_2 -= (mm3_2 * mm3_2) * inv_d3;
  mm2_1 -= l1_3 * mm3_2;
  mm1_1 -= l1_3 * mm3_1;
  const double inv_d2 = 1.0 / mm2_2;
  const double l1_2 = mm2_1 * inv_d2;
  const double l0_2 = mm2_0 * inv_d2;
  mm1_1 -= (mm2_1 * mm2_1) * inv_d2;
  mm1_0 -= l0_2 * mm2_1;
  mm0_0 -= l0_2 * mm2_0;
  const double inv_d1 = 1.0 / mm1_1;
  const double l0_1 = mm1_0 * inv_d1;
  mm0_0 -= (mm1_0 * mm1_0) * inv_d1;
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
  acc2 -= l0_2 * acc0;
  acc2 -= l1_2 * acc1;
  acc3 -= l1_3 * acc1;
  acc3 -= l2_3 * acc2;
  acc4 -= l0_4 * acc0;
  acc4 -= l1_4 * acc1;
  acc4 -= l2_4 * acc2;
  acc5 -= l0_5 * acc0;
  acc5 -= l1_5 * acc1;
  acc5 -= l2_5 * acc2;
  acc5 -= l4_5 * acc4;
  acc6 -= l0_6 * acc0;
  acc6 -= l1_6 * acc1;
  acc6 -= l2_6 * acc2;
  acc6 -= l4_6 * acc4;
  acc6 -= l5_6 * acc5;
  acc7 -= l0_7 * acc0;
  acc7 -= l1_7 * acc1;
  acc7 -= l2_7 * acc2;
  acc7 -= l4_7 * acc4;
  acc7 -= l5_7 * acc5;
  acc7 -= l6_7 * acc6;
  acc8 -= l0_8 * acc0;
  acc8 -= l1_8 * acc1;
  acc8 -= l2_8 * acc2;
  acc8 -= l4_8 * acc4;
  acc8 -= l5_8 * acc5;
  acc9 -= l0_9 * acc0;
  acc9 -= l1_9 * acc1;
  acc9 -= l2_9 * acc2;
  acc9 -= l4_9 * acc4;
  acc9 -= l5_9 * acc5;
  acc9 -= l8_9 * acc8;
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
  dx[0] = cse73;  // d/dt x_W_m
  dx[1] = cse74;  // d/dt y_W_m
  dx[2] = cse75;  // d/dt z_W_m
  dx[3] = cse76;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse76*s_pitch + wx_B_radps;  // d/dt roll_rad
  dx[12] = front_axle_heave_rate_mps;  // d/dt front_axle_heave_m
  dx[13] = front_axle_roll_rate_radps;  // d/dt front_axle_roll_rad
  dx[16] = rear_axle_heave_rate_mps;  // d/dt rear_axle_heave_m
  dx[17] = rear_axle_roll_rate_radps;  // d/dt rear_axle_roll_rad
  dx[20] = wheel_accel_fl_radps2;  // d/dt wheel_speed_fl_radps
  dx[21] = wheel_accel_fr_radps2;  // d/dt wheel_speed_fr_radps
  dx[22] = wheel_accel_rl_radps2;  // d/dt wheel_speed_rl_radps
  dx[23] = wheel_accel_rr_radps2;  // d/dt wheel_speed_rr_radps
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
  dx[36] = derived48*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived47*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
  const double x_W_m = x[0];
  const double y_W_m = x[1];
  const double d_vx_B_mps = dx[9];
  const double d_vy_B_mps = dx[10];
  const double d_vz_B_mps = dx[11];
  const double Fz_fl_N = tire_Fz_N[0];  // [N] front left wheel load (lift-off at 0)
  const double Fx_fl_N = tire_Fx_N[0];  // [N] front left tire force along the wheel heading
  const double Fy_fl_N = tire_Fy_N[0];  // [N] front left tire force to the wheel's left
  const double slip_x_fl = tire_slip_x[0];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_fl = tire_slip_y[0];  // [1] lateral slip (~ -tan alpha)
  const double cse25 = (0.5)*track_front_m;
  const double cse77 = R_W_front_axle_01*cse25;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse9 + cse14*cse20 + x_W_m;
  const double cse78 = R_W_front_axle_02*derived12 + p_W_front_axle_slider_0;
  const double cse79 = R_W_front_axle_11*cse25;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse15 + cse17*cse20 + y_W_m;
  const double cse80 = R_W_front_axle_12*derived12 + p_W_front_axle_slider_1;
  const double cse81 = R_W_front_axle_21*cse25;
  const double cse82 = R_W_front_axle_22*derived12 + p_W_front_axle_slider_2;
  const double cse83 = c_front_axle_roll*cse25;
  const double cse84 = derived12*s_front_axle_roll;
  const double cse85 = cse25*s_front_axle_roll;
  const double cse86 = c_front_axle_roll*derived12 + cse20;
  const double Fz_fr_N = tire_Fz_N[1];  // [N] front right wheel load (lift-off at 0)
  const double Fx_fr_N = tire_Fx_N[1];  // [N] front right tire force along the wheel heading
  const double Fy_fr_N = tire_Fy_N[1];  // [N] front right tire force to the wheel's left
  const double slip_x_fr = tire_slip_x[1];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_fr = tire_slip_y[1];  // [1] lateral slip (~ -tan alpha)
  const double Fz_rl_N = tire_Fz_N[2];  // [N] rear left wheel load (lift-off at 0)
  const double Fx_rl_N = tire_Fx_N[2];  // [N] rear left tire force along the wheel heading
  const double Fy_rl_N = tire_Fy_N[2];  // [N] rear left tire force to the wheel's left
  const double slip_x_rl = tire_slip_x[2];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rl = tire_slip_y[2];  // [1] lateral slip (~ -tan alpha)
  const double cse26 = (0.5)*track_rear_m;
  const double cse87 = R_W_rear_axle_01*cse26;
  const double p_W_rear_axle_slider_0 = cse14*cse22 + cse9*derived9 + x_W_m;
  const double cse88 = R_W_rear_axle_02*derived13 + p_W_rear_axle_slider_0;
  const double cse89 = R_W_rear_axle_11*cse26;
  const double p_W_rear_axle_slider_1 = cse15*derived9 + cse17*cse22 + y_W_m;
  const double cse90 = R_W_rear_axle_12*derived13 + p_W_rear_axle_slider_1;
  const double cse91 = R_W_rear_axle_21*cse26;
  const double cse92 = R_W_rear_axle_22*derived13 + p_W_rear_axle_slider_2;
  const double cse93 = c_rear_axle_roll*cse26;
  const double cse94 = derived13*s_rear_axle_roll;
  const double cse95 = cse26*s_rear_axle_roll;
  const double cse96 = c_rear_axle_roll*derived13 + cse22;
  const double Fz_rr_N = tire_Fz_N[3];  // [N] rear right wheel load (lift-off at 0)
  const double Fx_rr_N = tire_Fx_N[3];  // [N] rear right tire force along the wheel heading
  const double Fy_rr_N = tire_Fy_N[3];  // [N] rear right tire force to the wheel's left
  const double slip_x_rr = tire_slip_x[3];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rr = tire_slip_y[3];  // [1] lateral slip (~ -tan alpha)
  const double cse97 = Fz_fl_N + Fz_rl_N;
  const double cse98 = Fz_fr_N + Fz_rr_N + cse97;
  const double cse99 = (0.5)*axle_izz_kgm2;
  const double cse100 = (0.5)*chassis_mass_kg;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse101 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse102 = (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + cse100*(vx_B_mps*vx_B_mps) + cse100*(vy_B_mps*vy_B_mps) + cse100*(vz_B_mps*vz_B_mps) + cse101*(wheel_speed_fl_radps*wheel_speed_fl_radps) + cse101*(wheel_speed_fr_radps*wheel_speed_fr_radps) + cse101*(wheel_speed_rl_radps*wheel_speed_rl_radps) + cse101*(wheel_speed_rr_radps*wheel_speed_rr_radps) + cse99*(v_front_axle_2*v_front_axle_2) + cse99*(v_rear_axle_2*v_rear_axle_2) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*v_front_axle_0*(cse63 + cse64) + (0.5)*v_front_axle_1*(cse57 + cse58) + (0.5)*v_front_axle_4*(cse59 + cse65) + (0.5)*v_front_axle_slider_3*(cse62 + cse66) + (0.5)*v_rear_axle_0*(cse52 + cse53) + (0.5)*v_rear_axle_1*(cse46 + cse47) + (0.5)*v_rear_axle_4*(cse48 + cse54) + (0.5)*v_rear_axle_slider_3*(cse51 + cse55);
  const double derived50 = p[106];
  const double cse103 = (0.5)*tire_long_stiffness_npm;
  const double cse104 = (0.5)*tire_lat_stiffness_npm;
  const double cse105 = (0.5)*derived36;
  const double cse106 = ((derived4 + strut_travel_m_front_left)*(derived4 + strut_travel_m_front_left));
  const double cse107 = (0.5)*spring_rate_front_npm;
  const double cse108 = ((derived4 + strut_travel_m_front_right)*(derived4 + strut_travel_m_front_right));
  const double cse109 = ((derived5 + strut_travel_m_rear_left)*(derived5 + strut_travel_m_rear_left));
  const double cse110 = (0.5)*spring_rate_rear_npm;
  const double cse111 = ((derived5 + strut_travel_m_rear_right)*(derived5 + strut_travel_m_rear_right));
  const double cse112 = ((1.0/4000000.0))*strut_travel_m_front_left;
  const double cse113 = -(1.0/4000000.0)*travel_compression_m;
  const double cse114 = -travel_compression_m;
  const double cse115 = cse114 + strut_travel_m_front_left;
  const double cse116 = ((1.0/4000000.0))*strut_travel_m_front_right;
  const double cse117 = cse114 + strut_travel_m_front_right;
  const double cse118 = ((1.0/4000000.0))*strut_travel_m_rear_left;
  const double cse119 = cse114 + strut_travel_m_rear_left;
  const double cse120 = ((1.0/4000000.0))*strut_travel_m_rear_right;
  const double cse121 = cse114 + strut_travel_m_rear_right;
  const double cse122 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse123 = -strut_travel_m_front_left - travel_rebound_m;
  const double cse124 = -strut_travel_m_front_right - travel_rebound_m;
  const double cse125 = -strut_travel_m_rear_left - travel_rebound_m;
  const double cse126 = -strut_travel_m_rear_right - travel_rebound_m;
  const double wheel_height_fl_m = tire_wheel_height_m[0];  // [m] front left wheel centre above the road
  const double cse127 = tire_radius_m - wheel_height_fl_m;
  const double derived49 = p[105];
  const double cse128 = (cse127*cse127)*derived49;
  const double cse129 = ((1.0/100.0))*tire_vertical_stiffness_npm;
  const double cse130 = (0.25)*tire_vertical_stiffness_npm;
  const double wheel_height_fr_m = tire_wheel_height_m[1];  // [m] front right wheel centre above the road
  const double cse131 = tire_radius_m - wheel_height_fr_m;
  const double cse132 = (cse131*cse131)*derived49;
  const double wheel_height_rl_m = tire_wheel_height_m[2];  // [m] rear left wheel centre above the road
  const double cse133 = tire_radius_m - wheel_height_rl_m;
  const double cse134 = (cse133*cse133)*derived49;
  const double wheel_height_rr_m = tire_wheel_height_m[3];  // [m] rear right wheel centre above the road
  const double cse135 = tire_radius_m - wheel_height_rr_m;
  const double cse136 = (cse135*cse135)*derived49;
  const double cse137 = (brake_bristle_fl_rad*brake_bristle_fl_rad)*brake_capacity_fl_Nm*cse105 + (brake_bristle_fr_rad*brake_bristle_fr_rad)*brake_capacity_fr_Nm*cse105 + (brake_bristle_rl_rad*brake_bristle_rl_rad)*brake_capacity_rl_Nm*cse105 + (brake_bristle_rr_rad*brake_bristle_rr_rad)*brake_capacity_rr_Nm*cse105 + bump_stop_rate_npm2*(-cse112 - cse122 + ((1.0/6.0))*(cse123*cse123*cse123) + ((1.0/6.0))*(((cse123*cse123) + (1.0/1000000.0))*std::sqrt((cse123*cse123) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse112 + cse113 + ((1.0/6.0))*(cse115*cse115*cse115) + ((1.0/6.0))*(((cse115*cse115) + (1.0/1000000.0))*std::sqrt((cse115*cse115) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse113 + cse116 + ((1.0/6.0))*(cse117*cse117*cse117) + ((1.0/6.0))*(((cse117*cse117) + (1.0/1000000.0))*std::sqrt((cse117*cse117) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse113 + cse118 + ((1.0/6.0))*(cse119*cse119*cse119) + ((1.0/6.0))*(((cse119*cse119) + (1.0/1000000.0))*std::sqrt((cse119*cse119) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse113 + cse120 + ((1.0/6.0))*(cse121*cse121*cse121) + ((1.0/6.0))*(((cse121*cse121) + (1.0/1000000.0))*std::sqrt((cse121*cse121) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse116 - cse122 + ((1.0/6.0))*(cse124*cse124*cse124) + ((1.0/6.0))*(((cse124*cse124) + (1.0/1000000.0))*std::sqrt((cse124*cse124) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse118 - cse122 + ((1.0/6.0))*(cse125*cse125*cse125) + ((1.0/6.0))*(((cse125*cse125) + (1.0/1000000.0))*std::sqrt((cse125*cse125) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse120 - cse122 + ((1.0/6.0))*(cse126*cse126*cse126) + ((1.0/6.0))*(((cse126*cse126) + (1.0/1000000.0))*std::sqrt((cse126*cse126) + (1.0/1000000.0)))) - chassis_mass_kg*(-derived26*x_W_m - derived27*z_W_m + derived28*y_W_m) + cse103*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse103*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse103*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse103*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse104*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse104*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse104*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse104*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cse106*cse107 + cse107*cse108 + cse109*cse110 + cse110*cse111 + derived50*(cse127*cse130*std::sqrt(cse128 + 10000.0) + (0.25)*cse128 + 2500.0*std::asinh(cse127*cse129)) + derived50*(cse130*cse131*std::sqrt(cse132 + 10000.0) + (0.25)*cse132 + 2500.0*std::asinh(cse129*cse131)) + derived50*(cse130*cse133*std::sqrt(cse134 + 10000.0) + (0.25)*cse134 + 2500.0*std::asinh(cse129*cse133)) + derived50*(cse130*cse135*std::sqrt(cse136 + 10000.0) + (0.25)*cse136 + 2500.0*std::asinh(cse129*cse135)) - front_axle_mass_kg*(-cse78*derived26 + cse80*derived28 - cse82*derived27) - rear_axle_mass_kg*(-cse88*derived26 + cse90*derived28 - cse92*derived27) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse106 + (1.0/100000000.0))*std::sqrt(cse106 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse108 + (1.0/100000000.0))*std::sqrt(cse108 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse109 + (1.0/100000000.0))*std::sqrt(cse109 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse111 + (1.0/100000000.0))*std::sqrt(cse111 + (1.0/100000000.0))) + (-1.0/3000000000000.0));
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse73;  // chassis_vx_W_mps
  y[7] = cse74;  // chassis_vy_W_mps
  y[8] = cse75;  // chassis_vz_W_mps
  y[9] = vx_B_mps;  // chassis_vx_B_mps
  y[10] = vy_B_mps;  // chassis_vy_B_mps
  y[11] = vz_B_mps;  // chassis_vz_B_mps
  y[12] = wx_B_radps;  // chassis_wx_B_radps
  y[13] = wy_B_radps;  // chassis_wy_B_radps
  y[14] = wz_B_radps;  // chassis_wz_B_radps
  y[15] = cse76;  // yaw_rate_radps
  y[16] = cse70 + d_vx_B_mps - vy_B_mps*wz_B_radps;  // chassis_ax_B_mps2
  y[17] = cse71 + d_vy_B_mps - vz_B_mps*wx_B_radps;  // chassis_ay_B_mps2
  y[18] = cse72 + d_vz_B_mps - vx_B_mps*wy_B_radps;  // chassis_az_B_mps2
  y[19] = front_axle_heave_m;  // front_axle_heave_m
  y[20] = front_axle_roll_rad;  // front_axle_roll_rad
  y[21] = rear_axle_heave_m;  // rear_axle_heave_m
  y[22] = rear_axle_roll_rad;  // rear_axle_roll_rad
  y[23] = spring_front_left_N;  // spring_force_front_left_N
  y[24] = spring_front_right_N;  // spring_force_front_right_N
  y[25] = spring_rear_left_N;  // spring_force_rear_left_N
  y[26] = spring_rear_right_N;  // spring_force_rear_right_N
  y[27] = Fz_fl_N;  // wheel_load_fl_N
  y[28] = Fx_fl_N;  // tire_force_x_fl_N
  y[29] = Fy_fl_N;  // tire_force_y_fl_N
  y[30] = slip_x_fl;  // slip_x_fl
  y[31] = slip_y_fl;  // slip_y_fl
  y[32] = wheel_speed_fl_radps;  // wheel_speed_fl_radps
  y[33] = std::atan(tan_steer_fl);  // road_wheel_angle_fl_rad
  y[34] = cse77 + cse78;  // wheel_centre_fl_x_W_m
  y[35] = cse79 + cse80;  // wheel_centre_fl_y_W_m
  y[36] = cse81 + cse82;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = cse83 - cse84;  // wheel_centre_fl_y_C_m
  y[39] = cse85 + cse86;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse77 + cse78;  // wheel_centre_fr_x_W_m
  y[48] = -cse79 + cse80;  // wheel_centre_fr_y_W_m
  y[49] = -cse81 + cse82;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse83 - cse84;  // wheel_centre_fr_y_C_m
  y[52] = -cse85 + cse86;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse87 + cse88;  // wheel_centre_rl_x_W_m
  y[61] = cse89 + cse90;  // wheel_centre_rl_y_W_m
  y[62] = cse91 + cse92;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = cse93 - cse94;  // wheel_centre_rl_y_C_m
  y[65] = cse95 + cse96;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse87 + cse88;  // wheel_centre_rr_x_W_m
  y[74] = -cse89 + cse90;  // wheel_centre_rr_y_W_m
  y[75] = -cse91 + cse92;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse93 - cse94;  // wheel_centre_rr_y_C_m
  y[78] = -cse95 + cse96;  // wheel_centre_rr_z_C_m
  y[79] = cse98;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse97)/cse98;  // load_transfer_ratio
  y[81] = cse11*slew_bearing_y_m + cse14*slew_bearing_z_m + cse9*slew_bearing_x_m + x_W_m;  // slew_bearing_x_W_m
  y[82] = cse15*slew_bearing_x_m + cse16*slew_bearing_y_m + cse17*slew_bearing_z_m + y_W_m;  // slew_bearing_y_W_m
  y[83] = cse18*slew_bearing_y_m + cse19*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;  // slew_bearing_z_W_m
  y[84] = cse102;  // energy_kinetic_J
  y[85] = cse137;  // energy_potential_J
  y[86] = cse102 + cse137;  // energy_mechanical_J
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

void step_raw(double t, double* x, const double* u, const double* p, double* y) noexcept {
  const double h = kBakedStep_s;
  double k[4][kNumStates];
  double xs[kNumStates];
  derivatives_raw(t, x, u, p, k[0]);
  // outputs at t from the first stage's derivatives (no second evaluation)
  if (y != nullptr) outputs_dx_raw(t, x, u, p, k[0], y);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * (0.5 * k[0][i]);
  derivatives_raw(t + 0.5 * h, xs, u, p, k[1]);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * (0.5 * k[1][i]);
  derivatives_raw(t + 0.5 * h, xs, u, p, k[2]);
  for (int i = 0; i < kNumStates; ++i) xs[i] = x[i] + h * (1.0 * k[2][i]);
  derivatives_raw(t + 1.0 * h, xs, u, p, k[3]);
  for (int i = 0; i < kNumStates; ++i) x[i] = x[i] + h * ((1.0/6.0) * k[0][i] + (1.0/3.0) * k[1][i] + (1.0/3.0) * k[2][i] + (1.0/6.0) * k[3][i]);
}

void step(Model& m) noexcept {
  if (m.error_status != nullptr) return;
  double x[kNumStates];
  const double* x0 = reinterpret_cast<const double*>(&m.X);
  for (int i = 0; i < kNumStates; ++i) x[i] = x0[i];
  step_raw(m.t_s, x, reinterpret_cast<const double*>(&m.U), reinterpret_cast<const double*>(&m.P),
           reinterpret_cast<double*>(&m.Y));
  for (int i = 0; i < kNumStates; ++i) {
    if (!std::isfinite(x[i])) {
      m.error_status = "non-finite state";
      return;
    }
  }
  double* xm = reinterpret_cast<double*>(&m.X);
  for (int i = 0; i < kNumStates; ++i) xm[i] = x[i];
  ++m.tick;
  m.t_s = static_cast<double>(m.tick) * kBakedStep_s;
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
      &step_raw,
      &derivatives_batch4,
      &outputs_batch4,
      &outputs_dx_batch4,
      &step_batch4,
      &jacobian_raw,
      &kJacobianPattern,
  };
  return kInfo;
}

}  // namespace vmsim::gen::vehicle
