// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include <cstdint>

#include "vmsim_model.h"

/// Nonlinear 3D truck: chassis, two 2D axle suspensions, four wheels with a linear tire (paper: Das Modell des Fahrzeugs)
namespace vmsim::gen::vehicle {

inline constexpr int kNumStates = 37;
inline constexpr int kNumInputs = 15;
inline constexpr int kNumOutputs = 87;
inline constexpr int kNumParams = 56;
/// Doubles in Params: the parameters, then the derived values update_derived() computes from them.
inline constexpr int kNumParamSlots = 107;
/// Base step: a continuous model; fixed step of the solver baked into step() (ode4), as Embedded Coder bakes one in.
inline constexpr double kBakedStep_s = 0.0005;
inline constexpr const char* kBakedSolver = "ode4";

/// Continuous states (Embedded Coder: X_model_T).
struct States {
  double x_W_m = 0.0;  ///< [m] chassis centre of gravity, world x
  double y_W_m = 0.0;  ///< [m] chassis centre of gravity, world y
  double z_W_m = 0.0;  ///< [m] chassis centre of gravity, world z (height above the road)
  double yaw_rad = 0.0;  ///< [rad] chassis yaw (ZYX Euler angle about world z)
  double pitch_rad = 0.0;  ///< [rad] chassis pitch (ZYX Euler angle, positive nose down)
  double roll_rad = 0.0;  ///< [rad] chassis roll (ZYX Euler angle, positive right side down)
  double wx_B_radps = 0.0;  ///< [rad/s] chassis roll rate, body x
  double wy_B_radps = 0.0;  ///< [rad/s] chassis pitch rate, body y
  double wz_B_radps = 0.0;  ///< [rad/s] chassis yaw rate, body z
  double vx_B_mps = 0.0;  ///< [m/s] chassis velocity, body x (forward)
  double vy_B_mps = 0.0;  ///< [m/s] chassis velocity, body y (left)
  double vz_B_mps = 0.0;  ///< [m/s] chassis velocity, body z (up)
  double front_axle_heave_m = 0.0;  ///< [m] front axle travel up relative to the chassis from the design position
  double front_axle_roll_rad = 0.0;  ///< [rad] front axle roll relative to the chassis (about chassis x)
  double front_axle_heave_rate_mps = 0.0;  ///< [m/s] front axle heave rate relative to the chassis
  double front_axle_roll_rate_radps = 0.0;  ///< [rad/s] front axle roll rate relative to the chassis
  double rear_axle_heave_m = 0.0;  ///< [m] rear axle travel up relative to the chassis from the design position
  double rear_axle_roll_rad = 0.0;  ///< [rad] rear axle roll relative to the chassis (about chassis x)
  double rear_axle_heave_rate_mps = 0.0;  ///< [m/s] rear axle heave rate relative to the chassis
  double rear_axle_roll_rate_radps = 0.0;  ///< [rad/s] rear axle roll rate relative to the chassis
  double wheel_speed_fl_radps = 0.0;  ///< [rad/s] spin rate of the front left wheel
  double wheel_speed_fr_radps = 0.0;  ///< [rad/s] spin rate of the front right wheel
  double wheel_speed_rl_radps = 0.0;  ///< [rad/s] spin rate of the rear left wheel
  double wheel_speed_rr_radps = 0.0;  ///< [rad/s] spin rate of the rear right wheel
  double tire_defl_x_fl_m = 0.0;  ///< [m] longitudinal contact-patch deflection, front left tire
  double tire_defl_x_fr_m = 0.0;  ///< [m] longitudinal contact-patch deflection, front right tire
  double tire_defl_x_rl_m = 0.0;  ///< [m] longitudinal contact-patch deflection, rear left tire
  double tire_defl_x_rr_m = 0.0;  ///< [m] longitudinal contact-patch deflection, rear right tire
  double tire_defl_y_fl_m = 0.0;  ///< [m] lateral contact-patch deflection, front left tire
  double tire_defl_y_fr_m = 0.0;  ///< [m] lateral contact-patch deflection, front right tire
  double tire_defl_y_rl_m = 0.0;  ///< [m] lateral contact-patch deflection, rear left tire
  double tire_defl_y_rr_m = 0.0;  ///< [m] lateral contact-patch deflection, rear right tire
  double brake_bristle_fl_rad = 0.0;  ///< [rad] brake bristle deflection, front left wheel
  double brake_bristle_fr_rad = 0.0;  ///< [rad] brake bristle deflection, front right wheel
  double brake_bristle_rl_rad = 0.0;  ///< [rad] brake bristle deflection, rear left wheel
  double brake_bristle_rr_rad = 0.0;  ///< [rad] brake bristle deflection, rear right wheel
  double road_wheel_angle_rad = 0.0;  ///< [rad] mean road-wheel angle after the power-steering lag
};
static_assert(sizeof(States) == 37 * sizeof(double) || 37 == 0);

/// Root inputs with their defaults (Embedded Coder: ExtU_model_T).
struct Inputs {
  double steering_wheel_angle_rad = 0.0;  ///< [rad] steering-wheel angle, positive to the left
  double drive_torque_fl_Nm = 0.0;  ///< [N m] drive torque on the front left wheel
  double drive_torque_fr_Nm = 0.0;  ///< [N m] drive torque on the front right wheel
  double drive_torque_rl_Nm = 0.0;  ///< [N m] drive torque on the rear left wheel
  double drive_torque_rr_Nm = 0.0;  ///< [N m] drive torque on the rear right wheel
  double brake_torque_fl_Nm = 0.0;  ///< [N m] brake torque capacity at the front left wheel (>= 0)
  double brake_torque_fr_Nm = 0.0;  ///< [N m] brake torque capacity at the front right wheel (>= 0)
  double brake_torque_rl_Nm = 0.0;  ///< [N m] brake torque capacity at the rear left wheel (>= 0)
  double brake_torque_rr_Nm = 0.0;  ///< [N m] brake torque capacity at the rear right wheel (>= 0)
  double base_force_x_C_N = 0.0;  ///< [N] force of the manipulator on the chassis at the slew bearing, chassis x
  double base_force_y_C_N = 0.0;  ///< [N] force of the manipulator on the chassis at the slew bearing, chassis y
  double base_force_z_C_N = 0.0;  ///< [N] force of the manipulator on the chassis at the slew bearing, chassis z
  double base_moment_x_C_Nm = 0.0;  ///< [N m] moment of the manipulator on the chassis, chassis x
  double base_moment_y_C_Nm = 0.0;  ///< [N m] moment of the manipulator on the chassis, chassis y
  double base_moment_z_C_Nm = 0.0;  ///< [N m] moment of the manipulator on the chassis, chassis z
};
static_assert(sizeof(Inputs) == 15 * sizeof(double) || 15 == 0);

/// Root outputs (Embedded Coder: ExtY_model_T).
struct Outputs {
  double chassis_x_W_m = 0.0;  ///< [m] chassis centre of gravity, world x
  double chassis_y_W_m = 0.0;  ///< [m] chassis centre of gravity, world y
  double chassis_z_W_m = 0.0;  ///< [m] chassis centre of gravity, world z
  double chassis_roll_rad = 0.0;  ///< [rad] chassis roll angle (positive right side down)
  double chassis_pitch_rad = 0.0;  ///< [rad] chassis pitch angle (positive nose down)
  double chassis_yaw_rad = 0.0;  ///< [rad] chassis yaw angle
  double chassis_vx_W_mps = 0.0;  ///< [m/s] chassis velocity, world x
  double chassis_vy_W_mps = 0.0;  ///< [m/s] chassis velocity, world y
  double chassis_vz_W_mps = 0.0;  ///< [m/s] chassis velocity, world z
  double chassis_vx_B_mps = 0.0;  ///< [m/s] chassis velocity, body x
  double chassis_vy_B_mps = 0.0;  ///< [m/s] chassis velocity, body y
  double chassis_vz_B_mps = 0.0;  ///< [m/s] chassis velocity, body z
  double chassis_wx_B_radps = 0.0;  ///< [rad/s] chassis angular velocity, body x
  double chassis_wy_B_radps = 0.0;  ///< [rad/s] chassis angular velocity, body y
  double chassis_wz_B_radps = 0.0;  ///< [rad/s] chassis angular velocity, body z
  double yaw_rate_radps = 0.0;  ///< [rad/s] yaw rate d(yaw)/dt
  double chassis_ax_B_mps2 = 0.0;  ///< [m/s^2] chassis acceleration of the centre of gravity, body x (without gravity)
  double chassis_ay_B_mps2 = 0.0;  ///< [m/s^2] chassis acceleration of the centre of gravity, body y (without gravity)
  double chassis_az_B_mps2 = 0.0;  ///< [m/s^2] chassis acceleration of the centre of gravity, body z (without gravity)
  double front_axle_heave_m = 0.0;  ///< [m] front axle travel up relative to the chassis
  double front_axle_roll_rad = 0.0;  ///< [rad] front axle roll relative to the chassis
  double rear_axle_heave_m = 0.0;  ///< [m] rear axle travel up relative to the chassis
  double rear_axle_roll_rad = 0.0;  ///< [rad] rear axle roll relative to the chassis
  double spring_force_front_left_N = 0.0;  ///< [N] front left suspension force
  double spring_force_front_right_N = 0.0;  ///< [N] front right suspension force
  double spring_force_rear_left_N = 0.0;  ///< [N] rear left suspension force
  double spring_force_rear_right_N = 0.0;  ///< [N] rear right suspension force
  double wheel_load_fl_N = 0.0;  ///< [N] front left wheel load F_z
  double tire_force_x_fl_N = 0.0;  ///< [N] front left tire force along the wheel heading
  double tire_force_y_fl_N = 0.0;  ///< [N] front left tire force to the wheel's left
  double slip_x_fl = 0.0;  ///< [1] front left longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
  double slip_y_fl = 0.0;  ///< [1] front left lateral slip -v_y/max(|v|, r_D |w|, v_N)
  double wheel_speed_fl_radps = 0.0;  ///< [rad/s] front left wheel spin rate
  double road_wheel_angle_fl_rad = 0.0;  ///< [rad] front left road-wheel angle
  double wheel_centre_fl_x_W_m = 0.0;  ///< [m] front left wheel centre, world x
  double wheel_centre_fl_y_W_m = 0.0;  ///< [m] front left wheel centre, world y
  double wheel_centre_fl_z_W_m = 0.0;  ///< [m] front left wheel centre, world z
  double wheel_centre_fl_x_C_m = 0.0;  ///< [m] front left wheel centre, chassis x (from the centre of gravity)
  double wheel_centre_fl_y_C_m = 0.0;  ///< [m] front left wheel centre, chassis y (from the centre of gravity)
  double wheel_centre_fl_z_C_m = 0.0;  ///< [m] front left wheel centre, chassis z (from the centre of gravity)
  double wheel_load_fr_N = 0.0;  ///< [N] front right wheel load F_z
  double tire_force_x_fr_N = 0.0;  ///< [N] front right tire force along the wheel heading
  double tire_force_y_fr_N = 0.0;  ///< [N] front right tire force to the wheel's left
  double slip_x_fr = 0.0;  ///< [1] front right longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
  double slip_y_fr = 0.0;  ///< [1] front right lateral slip -v_y/max(|v|, r_D |w|, v_N)
  double wheel_speed_fr_radps = 0.0;  ///< [rad/s] front right wheel spin rate
  double road_wheel_angle_fr_rad = 0.0;  ///< [rad] front right road-wheel angle
  double wheel_centre_fr_x_W_m = 0.0;  ///< [m] front right wheel centre, world x
  double wheel_centre_fr_y_W_m = 0.0;  ///< [m] front right wheel centre, world y
  double wheel_centre_fr_z_W_m = 0.0;  ///< [m] front right wheel centre, world z
  double wheel_centre_fr_x_C_m = 0.0;  ///< [m] front right wheel centre, chassis x (from the centre of gravity)
  double wheel_centre_fr_y_C_m = 0.0;  ///< [m] front right wheel centre, chassis y (from the centre of gravity)
  double wheel_centre_fr_z_C_m = 0.0;  ///< [m] front right wheel centre, chassis z (from the centre of gravity)
  double wheel_load_rl_N = 0.0;  ///< [N] rear left wheel load F_z
  double tire_force_x_rl_N = 0.0;  ///< [N] rear left tire force along the wheel heading
  double tire_force_y_rl_N = 0.0;  ///< [N] rear left tire force to the wheel's left
  double slip_x_rl = 0.0;  ///< [1] rear left longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
  double slip_y_rl = 0.0;  ///< [1] rear left lateral slip -v_y/max(|v|, r_D |w|, v_N)
  double wheel_speed_rl_radps = 0.0;  ///< [rad/s] rear left wheel spin rate
  double road_wheel_angle_rl_rad = 0.0;  ///< [rad] rear left road-wheel angle
  double wheel_centre_rl_x_W_m = 0.0;  ///< [m] rear left wheel centre, world x
  double wheel_centre_rl_y_W_m = 0.0;  ///< [m] rear left wheel centre, world y
  double wheel_centre_rl_z_W_m = 0.0;  ///< [m] rear left wheel centre, world z
  double wheel_centre_rl_x_C_m = 0.0;  ///< [m] rear left wheel centre, chassis x (from the centre of gravity)
  double wheel_centre_rl_y_C_m = 0.0;  ///< [m] rear left wheel centre, chassis y (from the centre of gravity)
  double wheel_centre_rl_z_C_m = 0.0;  ///< [m] rear left wheel centre, chassis z (from the centre of gravity)
  double wheel_load_rr_N = 0.0;  ///< [N] rear right wheel load F_z
  double tire_force_x_rr_N = 0.0;  ///< [N] rear right tire force along the wheel heading
  double tire_force_y_rr_N = 0.0;  ///< [N] rear right tire force to the wheel's left
  double slip_x_rr = 0.0;  ///< [1] rear right longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
  double slip_y_rr = 0.0;  ///< [1] rear right lateral slip -v_y/max(|v|, r_D |w|, v_N)
  double wheel_speed_rr_radps = 0.0;  ///< [rad/s] rear right wheel spin rate
  double road_wheel_angle_rr_rad = 0.0;  ///< [rad] rear right road-wheel angle
  double wheel_centre_rr_x_W_m = 0.0;  ///< [m] rear right wheel centre, world x
  double wheel_centre_rr_y_W_m = 0.0;  ///< [m] rear right wheel centre, world y
  double wheel_centre_rr_z_W_m = 0.0;  ///< [m] rear right wheel centre, world z
  double wheel_centre_rr_x_C_m = 0.0;  ///< [m] rear right wheel centre, chassis x (from the centre of gravity)
  double wheel_centre_rr_y_C_m = 0.0;  ///< [m] rear right wheel centre, chassis y (from the centre of gravity)
  double wheel_centre_rr_z_C_m = 0.0;  ///< [m] rear right wheel centre, chassis z (from the centre of gravity)
  double wheel_load_total_N = 0.0;  ///< [N] sum of the four wheel loads
  double load_transfer_ratio = 0.0;  ///< [1] lateral load transfer (F_left - F_right) / F_total; +-1 = a side lifts off (tipping)
  double slew_bearing_x_W_m = 0.0;  ///< [m] slew bearing centre, world x
  double slew_bearing_y_W_m = 0.0;  ///< [m] slew bearing centre, world y
  double slew_bearing_z_W_m = 0.0;  ///< [m] slew bearing centre, world z
  double energy_kinetic_J = 0.0;  ///< [J] kinetic energy of all bodies and the wheels' spin
  double energy_potential_J = 0.0;  ///< [J] gravity potential (zero at the road) plus the elastic energy of springs, stops, tires and bristles
  double energy_mechanical_J = 0.0;  ///< [J] kinetic + potential energy
};
static_assert(sizeof(Outputs) == 87 * sizeof(double) || 87 == 0);

/// Tunable parameters with the defaults of the parameter file (Embedded Coder: P_model_T).
struct Params {
  double gravity_mps2 = 9.81;  ///< [m/s^2] gravitational acceleration ([K] standard gravity, rounded)
  double road_grade_rad = 0.0;  ///< [rad] road inclination about the world y axis, positive uphill along +x (gravity gets a -x part) ([K] flat road; scenarios set slopes)
  double road_bank_rad = 0.0;  ///< [rad] road cross slope about the world x axis, positive when the right (-y) side is higher (gravity gets a +y part) ([K] flat road; scenarios set slopes)
  double chassis_mass_kg = 10000.0;  ///< [kg] sprung mass of the chassis (cab, frame, body; without axles and arm) ([A] between the MAN 5t (7085 kg) and MAN 10t (10785 kg) chassis [S] of physics.md 1.8; total vehicle 11.8 t)
  double chassis_ixx_kgm2 = 4857.0;  ///< [kg m^2] chassis roll inertia about its centre of gravity ([D] MAN 10t chassis Ixx 5238 kg m^2 [S] scaled by the mass ratio 10000/10785)
  double chassis_iyy_kgm2 = 40205.0;  ///< [kg m^2] chassis pitch inertia about its centre of gravity ([D] MAN 10t chassis Iyy 43361 kg m^2 [S] scaled by the mass ratio 10000/10785)
  double chassis_izz_kgm2 = 41489.0;  ///< [kg m^2] chassis yaw inertia about its centre of gravity ([D] MAN 10t chassis Izz 44746 kg m^2 [S] scaled by the mass ratio 10000/10785)
  double wheelbase_m = 4.5;  ///< [m] distance from the front to the rear axle ([S] MAN 5t wheelbase (physics.md 1.8))
  double cog_to_front_axle_m = 2.0;  ///< [m] longitudinal distance from the chassis centre of gravity back to the front axle ([A] Kraz tractor 2.0 m [S]; MAN 5t 1.748 m, MAN 10t 2.248 m [S])
  double cog_height_m = 1.3;  ///< [m] height of the chassis centre of gravity above the road at the design position ([A] loaded truck chassis)
  double roll_centre_height_front_m = 0.6;  ///< [m] height of the front axle's roll centre (its joint to the chassis) above the road ([A] rigid axle on leaf springs, near the spring seats)
  double roll_centre_height_rear_m = 0.6;  ///< [m] height of the rear axle's roll centre (its joint to the chassis) above the road ([A] rigid axle on leaf springs, near the spring seats)
  double front_axle_mass_kg = 904.0;  ///< [kg] front axle with knuckles and both wheels ([D] MAN 5t front axle tube 405 kg + knuckles 2 x 145.6 kg + tires 2 x 104 kg [S])
  double rear_axle_mass_kg = 917.0;  ///< [kg] rear axle with both wheels ([D] MAN 5t rear axle tube 709 kg + tires 2 x 104 kg [S])
  double axle_ixx_kgm2 = 552.0;  ///< [kg m^2] roll inertia of an axle about its centre (wheels included) ([D] MAN 5t rear axle tube Ixx 329 kg m^2 [S] + 2 x 104 kg tires at 1.035 m)
  double axle_iyy_kgm2 = 16.5;  ///< [kg m^2] pitch inertia of an axle about its centre, without the wheels' spin inertia ([S] MAN 5t rear axle tube Iyy)
  double axle_izz_kgm2 = 553.0;  ///< [kg m^2] yaw inertia of an axle about its centre (wheels included) ([D] MAN 5t rear axle tube Izz 330 kg m^2 [S] + 2 x 104 kg tires at 1.035 m)
  double track_front_m = 2.066;  ///< [m] front wheel track (distance between the tire contact centres) ([S] MAN 5t spindle y = +-1.033 m (physics.md 1.8))
  double track_rear_m = 2.07;  ///< [m] rear wheel track ([S] MAN 5t spindle y = +-1.035 m (physics.md 1.8))
  double spring_track_m = 1.0;  ///< [m] lateral distance between the left and right spring of an axle ([D] physics.md 1.4 roll check (s = 1.0 m); MAN 5t 1.14-1.24 m [S])
  double spring_rate_front_npm = 300000.0;  ///< [N/m] linear rate of one front spring ([D] physics.md 1.4 roll check (k = 300 kN/m per spring))
  double spring_rate_rear_npm = 300000.0;  ///< [N/m] linear rate of one rear spring ([D] physics.md 1.4 roll check (k = 300 kN/m per spring))
  double spring_rate_quadratic_npm2 = 600000.0;  ///< [N/m^2] progressive (quadratic) spring term k2 in F = k1 d + k2 d |d|, front and rear ([A] near the MAN 5t rear spring k2 = 621.6 kN/m^2 [S])
  double damper_compression_nspm = 52500.0;  ///< [N s/m] damper coefficient c in compression, F = c v / (1 + kappa |v|) ([S] MAN 5t damper, compression (physics.md 1.8))
  double damper_compression_degression_spm = 3.0;  ///< [s/m] damper degression kappa in compression ([S] MAN 5t damper, compression (physics.md 1.8))
  double damper_expansion_nspm = 98700.0;  ///< [N s/m] damper coefficient c in expansion (rebound) ([S] MAN 5t damper, expansion (physics.md 1.8))
  double damper_expansion_degression_spm = 4.78;  ///< [s/m] damper degression kappa in expansion ([S] MAN 5t damper, expansion (physics.md 1.8))
  double bump_stop_rate_npm2 = 5000000.0;  ///< [N/m^2] quadratic rate of the bump and rebound stops beyond the travel limits ([D] fits Chrono's truck stop table (12.5 kN at 50 mm beyond the limit) [S] with F = k e^2)
  double travel_compression_m = 0.08;  ///< [m] spring compression travel from the design position to the bump stop ([A] truck leaf suspension)
  double travel_rebound_m = 0.1;  ///< [m] spring extension travel from the design position to the rebound stop ([A] truck leaf suspension)
  double tire_radius_m = 0.538;  ///< [m] unloaded tire radius ([D] TMeasy truck guess for 315/80R22.5 (physics.md 1.8))
  double tire_rolling_radius_m = 0.52;  ///< [m] dynamic rolling radius r_D (slip and wheel torque arm) ([D] r_D = 0.5 r_0 + 0.5 r_static with r_static = 0.503 m (physics.md 1.6, rho = 0.5))
  double tire_vertical_stiffness_npm = 800000.0;  ///< [N/m] tire radial stiffness c_z ([A] between the TMeasy guess 487 kN/m [D] and measured 0.8-1.2 MN/m [A] (physics.md 1.8))
  double tire_vertical_damping_nspm = 2000.0;  ///< [N s/m] tire radial damping d_z ([A] radial damping ratio about 0.05 on the axle mass)
  double tire_long_stiffness_npm = 720000.0;  ///< [N/m] longitudinal stiffness c_x of the contact patch deflection (tire relaxation state) ([D] c_x = 0.9 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6))
  double tire_lat_stiffness_npm = 640000.0;  ///< [N/m] lateral stiffness c_y of the contact patch deflection ([D] c_y = 0.8 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6))
  double tire_long_damping_nspm = 433.0;  ///< [N s/m] longitudinal patch damping d_x at speed ([D] d = 0.05 sqrt(c_x m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6))
  double tire_lat_damping_nspm = 408.0;  ///< [N s/m] lateral patch damping d_y at speed ([D] d = 0.05 sqrt(c_y m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6))
  double tire_standstill_damping_nspm = 100000.0;  ///< [N s/m] extra patch damping at standstill, fading with speed, so the vehicle on its tires does not ring ([A] damps the chassis-on-tire mode (about 15 rad/s), so a truck stopping under brakes rocks back once, not ringing)
  double tire_standstill_speed_mps = 0.5;  ///< [m/s] contact speed at which the standstill damping has fallen to half ([A])
  double tire_slip_stiffness_per_load = 17.7;  ///< [1] longitudinal slip stiffness per unit wheel load, dF_x/ds / F_z (linear tire) ([S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8))
  double tire_cornering_stiffness_per_load = 5.9;  ///< [1/rad] cornering stiffness per unit wheel load, dF_y/ds_y / F_z (linear tire) ([S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8))
  double tire_friction_coefficient = 0.8;  ///< [1] road friction coefficient; the linear tire force saturates smoothly at mu F_z ([S] TMeasy default peak friction (physics.md 1.8))
  double tire_rolling_resistance = 0.015;  ///< [1] rolling resistance coefficient (torque f F_z r_D against the spin) ([S] Chrono TMeasy (physics.md 1.8))
  double slip_speed_threshold_mps = 0.02;  ///< [m/s] numerical threshold v_N in the slip denominator max(|v|, r_D |omega|, v_N) (paper, after Rill) ([A] physics.md 1.6 recommends 0.01-0.1 m/s with tire deflection states; it sets the creep on a slope, v_N F_x / C)
  double wheel_spin_inertia_kgm2 = 31.7;  ///< [kg m^2] spin inertia of one wheel about its axle ([S] MAN 5t 14.00R20 tire Iyy (physics.md 1.8))
  double brake_presliding_angle_rad = 0.01;  ///< [rad] wheel rotation at which a held brake reaches its full torque (bristle stiffness = torque / this) ([A] holding stiffness of the brake at standstill (LuGre-type bristle state))
  double brake_damping_time_s = 0.05;  ///< [s] bristle damping time of the brake (damping = stiffness x this) ([A] damps the wheel-on-brake mode; its pole (torque/angle x this / wheel inertia) stays below 2400 1/s)
  double brake_torque_max_Nm = 15000.0;  ///< [N m] brake torque capacity per wheel; larger commands are clamped ([A] about 0.5 g deceleration of the loaded truck)
  double steering_ratio = 20.0;  ///< [1] steering-wheel angle per mean road-wheel angle ([A] physics.md 1.7 (18-24))
  double steering_time_constant_s = 0.1;  ///< [s] first-order lag of the power steering ([A] physics.md 1.7)
  double max_road_wheel_angle_rad = 0.6807;  ///< [rad] limit of the mean road-wheel angle (39 deg) ([S] Chrono MAN 5t (physics.md 1.7))
  double kingpin_track_m = 1.8;  ///< [m] distance between the front steering axes (Ackermann geometry) ([A] slightly inside the 2.066 m front track)
  double slew_bearing_x_m = 0.5;  ///< [m] slew bearing centre ahead of the chassis centre of gravity (chassis x) ([A] arm mounted behind the cab)
  double slew_bearing_y_m = 0.0;  ///< [m] slew bearing centre left of the chassis centre of gravity (chassis y) ([A] on the centre line)
  double slew_bearing_z_m = 0.3;  ///< [m] slew bearing centre above the chassis centre of gravity (chassis z) ([A] on top of the frame)
  /// Derived from the values above by update_derived() (initialize() calls it): not parameters.
  double derived[51] = {};
};
static_assert(sizeof(Params) == 107 * sizeof(double) || 107 == 0);

/// One model instance (Embedded Coder: RT_MODEL_model_T) with its data and model time.
struct Model {
  Params P;
  States X;
  Inputs U;
  Outputs Y;
  double t_s = 0.0;              ///< [s] model time (tick * kBakedStep_s)
  std::uint64_t tick = 0;        ///< base-rate steps taken by step()
  const char* error_status = nullptr;  ///< non-null after a non-finite state in step()
};

/// Derived values of P (P.derived) from its parameters: call after changing P (initialize() does).
void update_derived(Model& m) noexcept;
/// Derived values, then the states to their initial values (from P), time to 0, outputs at t = 0.
void initialize(Model& m) noexcept;
/// Outputs Y from X, U and P at the current time.
void outputs(Model& m) noexcept;
/// State derivatives at the current X, U, P and time.
void derivatives(const Model& m, States& dX) noexcept;
/// One base step with the baked-in ode4 at kBakedStep_s: outputs at t, then the states
/// advance to t + h with U held. Sets error_status and stops advancing when a state turns non-finite.
/// It is step_raw() on a copy of the states.
void step(Model& m) noexcept;
/// Nothing to release; present for the Embedded Coder life cycle.
void terminate(Model& m) noexcept;

/// Array forms (states, inputs, parameters as double arrays in declaration order), for the runtime.
/// p holds kNumParamSlots values: the parameters, then the derived values update_derived_raw() writes.
void update_derived_raw(double* p) noexcept;
void initial_states_raw(const double* p, double* x) noexcept;
void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept;
void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept;
/// Outputs when the derivatives dx at (t, x, u) are at hand (saves evaluating them again).
void outputs_dx_raw(double t, const double* x, const double* u, const double* p, const double* dx,
                    double* y) noexcept;
/// One base step of kBakedStep_s with the baked-in ode4: y (unless nullptr) the outputs at
/// (t, x) from the first stage's derivatives, then x advanced in place to t + kBakedStep_s with u
/// held. Non-finite states are left in x for the caller to diagnose.
void step_raw(double t, double* x, const double* u, const double* p, double* y) noexcept;
/// The Jacobians of derivatives_raw at (t, x, u) (<model>_jacobian.cpp): jx[r * kNumStates + c] =
/// d dx_r / d x_c, ju[r * kNumInputs + k] = d dx_r / d u_k; unless jyx is null, those of the
/// outputs too: jyx[o * kNumStates + c] = d y_o / d x_c, jyu[o * kNumInputs + k] = d y_o / d u_k.
/// Zero where structurally zero.
void jacobian_raw(double t, const double* x, const double* u, const double* p, double* jx,
                  double* ju, double* jyx, double* jyu) noexcept;
/// The entries jacobian_raw() writes, row by row (<model>_jacobian.cpp).
extern const JacobianPattern kJacobianPattern;

/// Batched forms: four independent instances at once, one per vector lane (AVX2; without it
/// the compiler's scalar code for the same lanes). Each array holds four doubles per element,
/// instance-minor: x4[4 * i + k] is state i of instance k, likewise u4, p4 (kNumParamSlots
/// elements, update_derived_raw() run per instance), dx4 and y4. Each instance's results equal
/// those of the scalar forms above bit for bit: the same operations in the same order.
void derivatives_batch4(double t, const double* x4, const double* u4, const double* p4, double* dx4) noexcept;
void outputs_batch4(double t, const double* x4, const double* u4, const double* p4, double* y4) noexcept;
void outputs_dx_batch4(double t, const double* x4, const double* u4, const double* p4, const double* dx4,
                       double* y4) noexcept;
void step_batch4(double t, double* x4, const double* u4, const double* p4, double* y4) noexcept;

/// Names, units and descriptions of every signal and parameter, and the entry points.
const ModelInfo& info() noexcept;

}  // namespace vmsim::gen::vehicle
