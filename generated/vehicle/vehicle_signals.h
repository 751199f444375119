// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include <string_view>

/// The names of model `vehicle`'s signals as compile-time constants, so that hand-written code
/// naming one fails to compile when the model renames it: state::, in:: (inputs), out:: (outputs)
/// and param:: hold one constant per name, equal to its text (out::chassis_roll_rad is
/// "chassis_roll_rad"). Arrays list families of names that differ only in a member of an index set,
/// in the set's order (index:: lists the sets). Standalone: it needs only <string_view>.
namespace vmsim::gen::vehicle::signals {

/// The model's index sets: the members that families of names differ in, in order.
namespace index {
inline constexpr std::string_view wheel[] = {"fl", "fr", "rl", "rr"};
}  // namespace index

/// The states, in declaration order.
namespace state {
inline constexpr std::string_view x_W_m{"x_W_m"};  ///< [m] chassis centre of gravity, world x
inline constexpr std::string_view y_W_m{"y_W_m"};  ///< [m] chassis centre of gravity, world y
inline constexpr std::string_view z_W_m{"z_W_m"};  ///< [m] chassis centre of gravity, world z (height above the road)
inline constexpr std::string_view yaw_rad{"yaw_rad"};  ///< [rad] chassis yaw (ZYX Euler angle about world z)
inline constexpr std::string_view pitch_rad{"pitch_rad"};  ///< [rad] chassis pitch (ZYX Euler angle, positive nose down)
inline constexpr std::string_view roll_rad{"roll_rad"};  ///< [rad] chassis roll (ZYX Euler angle, positive right side down)
inline constexpr std::string_view wx_B_radps{"wx_B_radps"};  ///< [rad/s] chassis roll rate, body x
inline constexpr std::string_view wy_B_radps{"wy_B_radps"};  ///< [rad/s] chassis pitch rate, body y
inline constexpr std::string_view wz_B_radps{"wz_B_radps"};  ///< [rad/s] chassis yaw rate, body z
inline constexpr std::string_view vx_B_mps{"vx_B_mps"};  ///< [m/s] chassis velocity, body x (forward)
inline constexpr std::string_view vy_B_mps{"vy_B_mps"};  ///< [m/s] chassis velocity, body y (left)
inline constexpr std::string_view vz_B_mps{"vz_B_mps"};  ///< [m/s] chassis velocity, body z (up)
inline constexpr std::string_view front_axle_heave_m{"front_axle_heave_m"};  ///< [m] front axle travel up relative to the chassis from the design position
inline constexpr std::string_view front_axle_roll_rad{"front_axle_roll_rad"};  ///< [rad] front axle roll relative to the chassis (about chassis x)
inline constexpr std::string_view front_axle_heave_rate_mps{"front_axle_heave_rate_mps"};  ///< [m/s] front axle heave rate relative to the chassis
inline constexpr std::string_view front_axle_roll_rate_radps{"front_axle_roll_rate_radps"};  ///< [rad/s] front axle roll rate relative to the chassis
inline constexpr std::string_view rear_axle_heave_m{"rear_axle_heave_m"};  ///< [m] rear axle travel up relative to the chassis from the design position
inline constexpr std::string_view rear_axle_roll_rad{"rear_axle_roll_rad"};  ///< [rad] rear axle roll relative to the chassis (about chassis x)
inline constexpr std::string_view rear_axle_heave_rate_mps{"rear_axle_heave_rate_mps"};  ///< [m/s] rear axle heave rate relative to the chassis
inline constexpr std::string_view rear_axle_roll_rate_radps{"rear_axle_roll_rate_radps"};  ///< [rad/s] rear axle roll rate relative to the chassis
inline constexpr std::string_view wheel_speed_fl_radps{"wheel_speed_fl_radps"};  ///< [rad/s] spin rate of the front left wheel
inline constexpr std::string_view wheel_speed_fr_radps{"wheel_speed_fr_radps"};  ///< [rad/s] spin rate of the front right wheel
inline constexpr std::string_view wheel_speed_rl_radps{"wheel_speed_rl_radps"};  ///< [rad/s] spin rate of the rear left wheel
inline constexpr std::string_view wheel_speed_rr_radps{"wheel_speed_rr_radps"};  ///< [rad/s] spin rate of the rear right wheel
inline constexpr std::string_view tire_defl_x_fl_m{"tire_defl_x_fl_m"};  ///< [m] longitudinal contact-patch deflection, front left tire
inline constexpr std::string_view tire_defl_x_fr_m{"tire_defl_x_fr_m"};  ///< [m] longitudinal contact-patch deflection, front right tire
inline constexpr std::string_view tire_defl_x_rl_m{"tire_defl_x_rl_m"};  ///< [m] longitudinal contact-patch deflection, rear left tire
inline constexpr std::string_view tire_defl_x_rr_m{"tire_defl_x_rr_m"};  ///< [m] longitudinal contact-patch deflection, rear right tire
inline constexpr std::string_view tire_defl_y_fl_m{"tire_defl_y_fl_m"};  ///< [m] lateral contact-patch deflection, front left tire
inline constexpr std::string_view tire_defl_y_fr_m{"tire_defl_y_fr_m"};  ///< [m] lateral contact-patch deflection, front right tire
inline constexpr std::string_view tire_defl_y_rl_m{"tire_defl_y_rl_m"};  ///< [m] lateral contact-patch deflection, rear left tire
inline constexpr std::string_view tire_defl_y_rr_m{"tire_defl_y_rr_m"};  ///< [m] lateral contact-patch deflection, rear right tire
inline constexpr std::string_view brake_bristle_fl_rad{"brake_bristle_fl_rad"};  ///< [rad] brake bristle deflection, front left wheel
inline constexpr std::string_view brake_bristle_fr_rad{"brake_bristle_fr_rad"};  ///< [rad] brake bristle deflection, front right wheel
inline constexpr std::string_view brake_bristle_rl_rad{"brake_bristle_rl_rad"};  ///< [rad] brake bristle deflection, rear left wheel
inline constexpr std::string_view brake_bristle_rr_rad{"brake_bristle_rr_rad"};  ///< [rad] brake bristle deflection, rear right wheel
inline constexpr std::string_view road_wheel_angle_rad{"road_wheel_angle_rad"};  ///< [rad] mean road-wheel angle after the power-steering lag
/// wheel_speed_{wheel}_radps for each wheel
inline constexpr std::string_view wheel_speed_radps[] = {wheel_speed_fl_radps, wheel_speed_fr_radps, wheel_speed_rl_radps, wheel_speed_rr_radps};
/// tire_defl_x_{wheel}_m for each wheel
inline constexpr std::string_view tire_defl_x_m[] = {tire_defl_x_fl_m, tire_defl_x_fr_m, tire_defl_x_rl_m, tire_defl_x_rr_m};
/// tire_defl_y_{wheel}_m for each wheel
inline constexpr std::string_view tire_defl_y_m[] = {tire_defl_y_fl_m, tire_defl_y_fr_m, tire_defl_y_rl_m, tire_defl_y_rr_m};
/// brake_bristle_{wheel}_rad for each wheel
inline constexpr std::string_view brake_bristle_rad[] = {brake_bristle_fl_rad, brake_bristle_fr_rad, brake_bristle_rl_rad, brake_bristle_rr_rad};
}  // namespace state

/// The inputs, in declaration order.
namespace in {
inline constexpr std::string_view steering_wheel_angle_rad{"steering_wheel_angle_rad"};  ///< [rad] steering-wheel angle, positive to the left
inline constexpr std::string_view drive_torque_fl_Nm{"drive_torque_fl_Nm"};  ///< [N m] drive torque on the front left wheel
inline constexpr std::string_view drive_torque_fr_Nm{"drive_torque_fr_Nm"};  ///< [N m] drive torque on the front right wheel
inline constexpr std::string_view drive_torque_rl_Nm{"drive_torque_rl_Nm"};  ///< [N m] drive torque on the rear left wheel
inline constexpr std::string_view drive_torque_rr_Nm{"drive_torque_rr_Nm"};  ///< [N m] drive torque on the rear right wheel
inline constexpr std::string_view brake_torque_fl_Nm{"brake_torque_fl_Nm"};  ///< [N m] brake torque capacity at the front left wheel (>= 0)
inline constexpr std::string_view brake_torque_fr_Nm{"brake_torque_fr_Nm"};  ///< [N m] brake torque capacity at the front right wheel (>= 0)
inline constexpr std::string_view brake_torque_rl_Nm{"brake_torque_rl_Nm"};  ///< [N m] brake torque capacity at the rear left wheel (>= 0)
inline constexpr std::string_view brake_torque_rr_Nm{"brake_torque_rr_Nm"};  ///< [N m] brake torque capacity at the rear right wheel (>= 0)
inline constexpr std::string_view base_force_x_C_N{"base_force_x_C_N"};  ///< [N] force of the manipulator on the chassis at the slew bearing, chassis x
inline constexpr std::string_view base_force_y_C_N{"base_force_y_C_N"};  ///< [N] force of the manipulator on the chassis at the slew bearing, chassis y
inline constexpr std::string_view base_force_z_C_N{"base_force_z_C_N"};  ///< [N] force of the manipulator on the chassis at the slew bearing, chassis z
inline constexpr std::string_view base_moment_x_C_Nm{"base_moment_x_C_Nm"};  ///< [N m] moment of the manipulator on the chassis, chassis x
inline constexpr std::string_view base_moment_y_C_Nm{"base_moment_y_C_Nm"};  ///< [N m] moment of the manipulator on the chassis, chassis y
inline constexpr std::string_view base_moment_z_C_Nm{"base_moment_z_C_Nm"};  ///< [N m] moment of the manipulator on the chassis, chassis z
/// drive_torque_{wheel}_Nm for each wheel
inline constexpr std::string_view drive_torque_Nm[] = {drive_torque_fl_Nm, drive_torque_fr_Nm, drive_torque_rl_Nm, drive_torque_rr_Nm};
/// brake_torque_{wheel}_Nm for each wheel
inline constexpr std::string_view brake_torque_Nm[] = {brake_torque_fl_Nm, brake_torque_fr_Nm, brake_torque_rl_Nm, brake_torque_rr_Nm};
}  // namespace in

/// The outputs, in declaration order.
namespace out {
inline constexpr std::string_view chassis_x_W_m{"chassis_x_W_m"};  ///< [m] chassis centre of gravity, world x
inline constexpr std::string_view chassis_y_W_m{"chassis_y_W_m"};  ///< [m] chassis centre of gravity, world y
inline constexpr std::string_view chassis_z_W_m{"chassis_z_W_m"};  ///< [m] chassis centre of gravity, world z
inline constexpr std::string_view chassis_roll_rad{"chassis_roll_rad"};  ///< [rad] chassis roll angle (positive right side down)
inline constexpr std::string_view chassis_pitch_rad{"chassis_pitch_rad"};  ///< [rad] chassis pitch angle (positive nose down)
inline constexpr std::string_view chassis_yaw_rad{"chassis_yaw_rad"};  ///< [rad] chassis yaw angle
inline constexpr std::string_view chassis_vx_W_mps{"chassis_vx_W_mps"};  ///< [m/s] chassis velocity, world x
inline constexpr std::string_view chassis_vy_W_mps{"chassis_vy_W_mps"};  ///< [m/s] chassis velocity, world y
inline constexpr std::string_view chassis_vz_W_mps{"chassis_vz_W_mps"};  ///< [m/s] chassis velocity, world z
inline constexpr std::string_view chassis_vx_B_mps{"chassis_vx_B_mps"};  ///< [m/s] chassis velocity, body x
inline constexpr std::string_view chassis_vy_B_mps{"chassis_vy_B_mps"};  ///< [m/s] chassis velocity, body y
inline constexpr std::string_view chassis_vz_B_mps{"chassis_vz_B_mps"};  ///< [m/s] chassis velocity, body z
inline constexpr std::string_view chassis_wx_B_radps{"chassis_wx_B_radps"};  ///< [rad/s] chassis angular velocity, body x
inline constexpr std::string_view chassis_wy_B_radps{"chassis_wy_B_radps"};  ///< [rad/s] chassis angular velocity, body y
inline constexpr std::string_view chassis_wz_B_radps{"chassis_wz_B_radps"};  ///< [rad/s] chassis angular velocity, body z
inline constexpr std::string_view yaw_rate_radps{"yaw_rate_radps"};  ///< [rad/s] yaw rate d(yaw)/dt
inline constexpr std::string_view chassis_ax_B_mps2{"chassis_ax_B_mps2"};  ///< [m/s^2] chassis acceleration of the centre of gravity, body x (without gravity)
inline constexpr std::string_view chassis_ay_B_mps2{"chassis_ay_B_mps2"};  ///< [m/s^2] chassis acceleration of the centre of gravity, body y (without gravity)
inline constexpr std::string_view chassis_az_B_mps2{"chassis_az_B_mps2"};  ///< [m/s^2] chassis acceleration of the centre of gravity, body z (without gravity)
inline constexpr std::string_view front_axle_heave_m{"front_axle_heave_m"};  ///< [m] front axle travel up relative to the chassis
inline constexpr std::string_view front_axle_roll_rad{"front_axle_roll_rad"};  ///< [rad] front axle roll relative to the chassis
inline constexpr std::string_view rear_axle_heave_m{"rear_axle_heave_m"};  ///< [m] rear axle travel up relative to the chassis
inline constexpr std::string_view rear_axle_roll_rad{"rear_axle_roll_rad"};  ///< [rad] rear axle roll relative to the chassis
inline constexpr std::string_view spring_force_front_left_N{"spring_force_front_left_N"};  ///< [N] front left suspension force
inline constexpr std::string_view spring_force_front_right_N{"spring_force_front_right_N"};  ///< [N] front right suspension force
inline constexpr std::string_view spring_force_rear_left_N{"spring_force_rear_left_N"};  ///< [N] rear left suspension force
inline constexpr std::string_view spring_force_rear_right_N{"spring_force_rear_right_N"};  ///< [N] rear right suspension force
inline constexpr std::string_view wheel_load_fl_N{"wheel_load_fl_N"};  ///< [N] front left wheel load F_z
inline constexpr std::string_view tire_force_x_fl_N{"tire_force_x_fl_N"};  ///< [N] front left tire force along the wheel heading
inline constexpr std::string_view tire_force_y_fl_N{"tire_force_y_fl_N"};  ///< [N] front left tire force to the wheel's left
inline constexpr std::string_view slip_x_fl{"slip_x_fl"};  ///< [1] front left longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
inline constexpr std::string_view slip_y_fl{"slip_y_fl"};  ///< [1] front left lateral slip -v_y/max(|v|, r_D |w|, v_N)
inline constexpr std::string_view wheel_speed_fl_radps{"wheel_speed_fl_radps"};  ///< [rad/s] front left wheel spin rate
inline constexpr std::string_view road_wheel_angle_fl_rad{"road_wheel_angle_fl_rad"};  ///< [rad] front left road-wheel angle
inline constexpr std::string_view wheel_centre_fl_x_W_m{"wheel_centre_fl_x_W_m"};  ///< [m] front left wheel centre, world x
inline constexpr std::string_view wheel_centre_fl_y_W_m{"wheel_centre_fl_y_W_m"};  ///< [m] front left wheel centre, world y
inline constexpr std::string_view wheel_centre_fl_z_W_m{"wheel_centre_fl_z_W_m"};  ///< [m] front left wheel centre, world z
inline constexpr std::string_view wheel_centre_fl_x_C_m{"wheel_centre_fl_x_C_m"};  ///< [m] front left wheel centre, chassis x (from the centre of gravity)
inline constexpr std::string_view wheel_centre_fl_y_C_m{"wheel_centre_fl_y_C_m"};  ///< [m] front left wheel centre, chassis y (from the centre of gravity)
inline constexpr std::string_view wheel_centre_fl_z_C_m{"wheel_centre_fl_z_C_m"};  ///< [m] front left wheel centre, chassis z (from the centre of gravity)
inline constexpr std::string_view wheel_load_fr_N{"wheel_load_fr_N"};  ///< [N] front right wheel load F_z
inline constexpr std::string_view tire_force_x_fr_N{"tire_force_x_fr_N"};  ///< [N] front right tire force along the wheel heading
inline constexpr std::string_view tire_force_y_fr_N{"tire_force_y_fr_N"};  ///< [N] front right tire force to the wheel's left
inline constexpr std::string_view slip_x_fr{"slip_x_fr"};  ///< [1] front right longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
inline constexpr std::string_view slip_y_fr{"slip_y_fr"};  ///< [1] front right lateral slip -v_y/max(|v|, r_D |w|, v_N)
inline constexpr std::string_view wheel_speed_fr_radps{"wheel_speed_fr_radps"};  ///< [rad/s] front right wheel spin rate
inline constexpr std::string_view road_wheel_angle_fr_rad{"road_wheel_angle_fr_rad"};  ///< [rad] front right road-wheel angle
inline constexpr std::string_view wheel_centre_fr_x_W_m{"wheel_centre_fr_x_W_m"};  ///< [m] front right wheel centre, world x
inline constexpr std::string_view wheel_centre_fr_y_W_m{"wheel_centre_fr_y_W_m"};  ///< [m] front right wheel centre, world y
inline constexpr std::string_view wheel_centre_fr_z_W_m{"wheel_centre_fr_z_W_m"};  ///< [m] front right wheel centre, world z
inline constexpr std::string_view wheel_centre_fr_x_C_m{"wheel_centre_fr_x_C_m"};  ///< [m] front right wheel centre, chassis x (from the centre of gravity)
inline constexpr std::string_view wheel_centre_fr_y_C_m{"wheel_centre_fr_y_C_m"};  ///< [m] front right wheel centre, chassis y (from the centre of gravity)
inline constexpr std::string_view wheel_centre_fr_z_C_m{"wheel_centre_fr_z_C_m"};  ///< [m] front right wheel centre, chassis z (from the centre of gravity)
inline constexpr std::string_view wheel_load_rl_N{"wheel_load_rl_N"};  ///< [N] rear left wheel load F_z
inline constexpr std::string_view tire_force_x_rl_N{"tire_force_x_rl_N"};  ///< [N] rear left tire force along the wheel heading
inline constexpr std::string_view tire_force_y_rl_N{"tire_force_y_rl_N"};  ///< [N] rear left tire force to the wheel's left
inline constexpr std::string_view slip_x_rl{"slip_x_rl"};  ///< [1] rear left longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
inline constexpr std::string_view slip_y_rl{"slip_y_rl"};  ///< [1] rear left lateral slip -v_y/max(|v|, r_D |w|, v_N)
inline constexpr std::string_view wheel_speed_rl_radps{"wheel_speed_rl_radps"};  ///< [rad/s] rear left wheel spin rate
inline constexpr std::string_view road_wheel_angle_rl_rad{"road_wheel_angle_rl_rad"};  ///< [rad] rear left road-wheel angle
inline constexpr std::string_view wheel_centre_rl_x_W_m{"wheel_centre_rl_x_W_m"};  ///< [m] rear left wheel centre, world x
inline constexpr std::string_view wheel_centre_rl_y_W_m{"wheel_centre_rl_y_W_m"};  ///< [m] rear left wheel centre, world y
inline constexpr std::string_view wheel_centre_rl_z_W_m{"wheel_centre_rl_z_W_m"};  ///< [m] rear left wheel centre, world z
inline constexpr std::string_view wheel_centre_rl_x_C_m{"wheel_centre_rl_x_C_m"};  ///< [m] rear left wheel centre, chassis x (from the centre of gravity)
inline constexpr std::string_view wheel_centre_rl_y_C_m{"wheel_centre_rl_y_C_m"};  ///< [m] rear left wheel centre, chassis y (from the centre of gravity)
inline constexpr std::string_view wheel_centre_rl_z_C_m{"wheel_centre_rl_z_C_m"};  ///< [m] rear left wheel centre, chassis z (from the centre of gravity)
inline constexpr std::string_view wheel_load_rr_N{"wheel_load_rr_N"};  ///< [N] rear right wheel load F_z
inline constexpr std::string_view tire_force_x_rr_N{"tire_force_x_rr_N"};  ///< [N] rear right tire force along the wheel heading
inline constexpr std::string_view tire_force_y_rr_N{"tire_force_y_rr_N"};  ///< [N] rear right tire force to the wheel's left
inline constexpr std::string_view slip_x_rr{"slip_x_rr"};  ///< [1] rear right longitudinal slip -(v - w r_D)/max(|v|, r_D |w|, v_N) (paper)
inline constexpr std::string_view slip_y_rr{"slip_y_rr"};  ///< [1] rear right lateral slip -v_y/max(|v|, r_D |w|, v_N)
inline constexpr std::string_view wheel_speed_rr_radps{"wheel_speed_rr_radps"};  ///< [rad/s] rear right wheel spin rate
inline constexpr std::string_view road_wheel_angle_rr_rad{"road_wheel_angle_rr_rad"};  ///< [rad] rear right road-wheel angle
inline constexpr std::string_view wheel_centre_rr_x_W_m{"wheel_centre_rr_x_W_m"};  ///< [m] rear right wheel centre, world x
inline constexpr std::string_view wheel_centre_rr_y_W_m{"wheel_centre_rr_y_W_m"};  ///< [m] rear right wheel centre, world y
inline constexpr std::string_view wheel_centre_rr_z_W_m{"wheel_centre_rr_z_W_m"};  ///< [m] rear right wheel centre, world z
inline constexpr std::string_view wheel_centre_rr_x_C_m{"wheel_centre_rr_x_C_m"};  ///< [m] rear right wheel centre, chassis x (from the centre of gravity)
inline constexpr std::string_view wheel_centre_rr_y_C_m{"wheel_centre_rr_y_C_m"};  ///< [m] rear right wheel centre, chassis y (from the centre of gravity)
inline constexpr std::string_view wheel_centre_rr_z_C_m{"wheel_centre_rr_z_C_m"};  ///< [m] rear right wheel centre, chassis z (from the centre of gravity)
inline constexpr std::string_view wheel_load_total_N{"wheel_load_total_N"};  ///< [N] sum of the four wheel loads
inline constexpr std::string_view load_transfer_ratio{"load_transfer_ratio"};  ///< [1] lateral load transfer (F_left - F_right) / F_total; +-1 = a side lifts off (tipping)
inline constexpr std::string_view slew_bearing_x_W_m{"slew_bearing_x_W_m"};  ///< [m] slew bearing centre, world x
inline constexpr std::string_view slew_bearing_y_W_m{"slew_bearing_y_W_m"};  ///< [m] slew bearing centre, world y
inline constexpr std::string_view slew_bearing_z_W_m{"slew_bearing_z_W_m"};  ///< [m] slew bearing centre, world z
inline constexpr std::string_view energy_kinetic_J{"energy_kinetic_J"};  ///< [J] kinetic energy of all bodies and the wheels' spin
inline constexpr std::string_view energy_potential_J{"energy_potential_J"};  ///< [J] gravity potential (zero at the road) plus the elastic energy of springs, stops, tires and bristles
inline constexpr std::string_view energy_mechanical_J{"energy_mechanical_J"};  ///< [J] kinetic + potential energy
/// wheel_load_{wheel}_N for each wheel
inline constexpr std::string_view wheel_load_N[] = {wheel_load_fl_N, wheel_load_fr_N, wheel_load_rl_N, wheel_load_rr_N};
/// tire_force_x_{wheel}_N for each wheel
inline constexpr std::string_view tire_force_x_N[] = {tire_force_x_fl_N, tire_force_x_fr_N, tire_force_x_rl_N, tire_force_x_rr_N};
/// tire_force_y_{wheel}_N for each wheel
inline constexpr std::string_view tire_force_y_N[] = {tire_force_y_fl_N, tire_force_y_fr_N, tire_force_y_rl_N, tire_force_y_rr_N};
/// slip_x_{wheel} for each wheel
inline constexpr std::string_view slip_x[] = {slip_x_fl, slip_x_fr, slip_x_rl, slip_x_rr};
/// slip_y_{wheel} for each wheel
inline constexpr std::string_view slip_y[] = {slip_y_fl, slip_y_fr, slip_y_rl, slip_y_rr};
/// wheel_speed_{wheel}_radps for each wheel
inline constexpr std::string_view wheel_speed_radps[] = {wheel_speed_fl_radps, wheel_speed_fr_radps, wheel_speed_rl_radps, wheel_speed_rr_radps};
/// road_wheel_angle_{wheel}_rad for each wheel
inline constexpr std::string_view road_wheel_angle_rad[] = {road_wheel_angle_fl_rad, road_wheel_angle_fr_rad, road_wheel_angle_rl_rad, road_wheel_angle_rr_rad};
/// wheel_centre_{wheel}_x_W_m for each wheel
inline constexpr std::string_view wheel_centre_x_W_m[] = {wheel_centre_fl_x_W_m, wheel_centre_fr_x_W_m, wheel_centre_rl_x_W_m, wheel_centre_rr_x_W_m};
/// wheel_centre_{wheel}_y_W_m for each wheel
inline constexpr std::string_view wheel_centre_y_W_m[] = {wheel_centre_fl_y_W_m, wheel_centre_fr_y_W_m, wheel_centre_rl_y_W_m, wheel_centre_rr_y_W_m};
/// wheel_centre_{wheel}_z_W_m for each wheel
inline constexpr std::string_view wheel_centre_z_W_m[] = {wheel_centre_fl_z_W_m, wheel_centre_fr_z_W_m, wheel_centre_rl_z_W_m, wheel_centre_rr_z_W_m};
/// wheel_centre_{wheel}_x_C_m for each wheel
inline constexpr std::string_view wheel_centre_x_C_m[] = {wheel_centre_fl_x_C_m, wheel_centre_fr_x_C_m, wheel_centre_rl_x_C_m, wheel_centre_rr_x_C_m};
/// wheel_centre_{wheel}_y_C_m for each wheel
inline constexpr std::string_view wheel_centre_y_C_m[] = {wheel_centre_fl_y_C_m, wheel_centre_fr_y_C_m, wheel_centre_rl_y_C_m, wheel_centre_rr_y_C_m};
/// wheel_centre_{wheel}_z_C_m for each wheel
inline constexpr std::string_view wheel_centre_z_C_m[] = {wheel_centre_fl_z_C_m, wheel_centre_fr_z_C_m, wheel_centre_rl_z_C_m, wheel_centre_rr_z_C_m};
}  // namespace out

/// The parameters, in declaration order.
namespace param {
inline constexpr std::string_view gravity_mps2{"gravity_mps2"};  ///< [m/s^2] gravitational acceleration
inline constexpr std::string_view road_grade_rad{"road_grade_rad"};  ///< [rad] road inclination about the world y axis, positive uphill along +x (gravity gets a -x part)
inline constexpr std::string_view road_bank_rad{"road_bank_rad"};  ///< [rad] road cross slope about the world x axis, positive when the right (-y) side is higher (gravity gets a +y part)
inline constexpr std::string_view chassis_mass_kg{"chassis_mass_kg"};  ///< [kg] sprung mass of the chassis (cab, frame, body; without axles and arm)
inline constexpr std::string_view chassis_ixx_kgm2{"chassis_ixx_kgm2"};  ///< [kg m^2] chassis roll inertia about its centre of gravity
inline constexpr std::string_view chassis_iyy_kgm2{"chassis_iyy_kgm2"};  ///< [kg m^2] chassis pitch inertia about its centre of gravity
inline constexpr std::string_view chassis_izz_kgm2{"chassis_izz_kgm2"};  ///< [kg m^2] chassis yaw inertia about its centre of gravity
inline constexpr std::string_view wheelbase_m{"wheelbase_m"};  ///< [m] distance from the front to the rear axle
inline constexpr std::string_view cog_to_front_axle_m{"cog_to_front_axle_m"};  ///< [m] longitudinal distance from the chassis centre of gravity back to the front axle
inline constexpr std::string_view cog_height_m{"cog_height_m"};  ///< [m] height of the chassis centre of gravity above the road at the design position
inline constexpr std::string_view roll_centre_height_front_m{"roll_centre_height_front_m"};  ///< [m] height of the front axle's roll centre (its joint to the chassis) above the road
inline constexpr std::string_view roll_centre_height_rear_m{"roll_centre_height_rear_m"};  ///< [m] height of the rear axle's roll centre (its joint to the chassis) above the road
inline constexpr std::string_view front_axle_mass_kg{"front_axle_mass_kg"};  ///< [kg] front axle with knuckles and both wheels
inline constexpr std::string_view rear_axle_mass_kg{"rear_axle_mass_kg"};  ///< [kg] rear axle with both wheels
inline constexpr std::string_view axle_ixx_kgm2{"axle_ixx_kgm2"};  ///< [kg m^2] roll inertia of an axle about its centre (wheels included)
inline constexpr std::string_view axle_iyy_kgm2{"axle_iyy_kgm2"};  ///< [kg m^2] pitch inertia of an axle about its centre, without the wheels' spin inertia
inline constexpr std::string_view axle_izz_kgm2{"axle_izz_kgm2"};  ///< [kg m^2] yaw inertia of an axle about its centre (wheels included)
inline constexpr std::string_view track_front_m{"track_front_m"};  ///< [m] front wheel track (distance between the tire contact centres)
inline constexpr std::string_view track_rear_m{"track_rear_m"};  ///< [m] rear wheel track
inline constexpr std::string_view spring_track_m{"spring_track_m"};  ///< [m] lateral distance between the left and right spring of an axle
inline constexpr std::string_view spring_rate_front_npm{"spring_rate_front_npm"};  ///< [N/m] linear rate of one front spring
inline constexpr std::string_view spring_rate_rear_npm{"spring_rate_rear_npm"};  ///< [N/m] linear rate of one rear spring
inline constexpr std::string_view spring_rate_quadratic_npm2{"spring_rate_quadratic_npm2"};  ///< [N/m^2] progressive (quadratic) spring term k2 in F = k1 d + k2 d |d|, front and rear
inline constexpr std::string_view damper_compression_nspm{"damper_compression_nspm"};  ///< [N s/m] damper coefficient c in compression, F = c v / (1 + kappa |v|)
inline constexpr std::string_view damper_compression_degression_spm{"damper_compression_degression_spm"};  ///< [s/m] damper degression kappa in compression
inline constexpr std::string_view damper_expansion_nspm{"damper_expansion_nspm"};  ///< [N s/m] damper coefficient c in expansion (rebound)
inline constexpr std::string_view damper_expansion_degression_spm{"damper_expansion_degression_spm"};  ///< [s/m] damper degression kappa in expansion
inline constexpr std::string_view bump_stop_rate_npm2{"bump_stop_rate_npm2"};  ///< [N/m^2] quadratic rate of the bump and rebound stops beyond the travel limits
inline constexpr std::string_view travel_compression_m{"travel_compression_m"};  ///< [m] spring compression travel from the design position to the bump stop
inline constexpr std::string_view travel_rebound_m{"travel_rebound_m"};  ///< [m] spring extension travel from the design position to the rebound stop
inline constexpr std::string_view tire_radius_m{"tire_radius_m"};  ///< [m] unloaded tire radius
inline constexpr std::string_view tire_rolling_radius_m{"tire_rolling_radius_m"};  ///< [m] dynamic rolling radius r_D (slip and wheel torque arm)
inline constexpr std::string_view tire_vertical_stiffness_npm{"tire_vertical_stiffness_npm"};  ///< [N/m] tire radial stiffness c_z
inline constexpr std::string_view tire_vertical_damping_nspm{"tire_vertical_damping_nspm"};  ///< [N s/m] tire radial damping d_z
inline constexpr std::string_view tire_long_stiffness_npm{"tire_long_stiffness_npm"};  ///< [N/m] longitudinal stiffness c_x of the contact patch deflection (tire relaxation state)
inline constexpr std::string_view tire_lat_stiffness_npm{"tire_lat_stiffness_npm"};  ///< [N/m] lateral stiffness c_y of the contact patch deflection
inline constexpr std::string_view tire_long_damping_nspm{"tire_long_damping_nspm"};  ///< [N s/m] longitudinal patch damping d_x at speed
inline constexpr std::string_view tire_lat_damping_nspm{"tire_lat_damping_nspm"};  ///< [N s/m] lateral patch damping d_y at speed
inline constexpr std::string_view tire_standstill_damping_nspm{"tire_standstill_damping_nspm"};  ///< [N s/m] extra patch damping at standstill, fading with speed, so the vehicle on its tires does not ring
inline constexpr std::string_view tire_standstill_speed_mps{"tire_standstill_speed_mps"};  ///< [m/s] contact speed at which the standstill damping has fallen to half
inline constexpr std::string_view tire_slip_stiffness_per_load{"tire_slip_stiffness_per_load"};  ///< [1] longitudinal slip stiffness per unit wheel load, dF_x/ds / F_z (linear tire)
inline constexpr std::string_view tire_cornering_stiffness_per_load{"tire_cornering_stiffness_per_load"};  ///< [1/rad] cornering stiffness per unit wheel load, dF_y/ds_y / F_z (linear tire)
inline constexpr std::string_view tire_friction_coefficient{"tire_friction_coefficient"};  ///< [1] road friction coefficient; the linear tire force saturates smoothly at mu F_z
inline constexpr std::string_view tire_rolling_resistance{"tire_rolling_resistance"};  ///< [1] rolling resistance coefficient (torque f F_z r_D against the spin)
inline constexpr std::string_view slip_speed_threshold_mps{"slip_speed_threshold_mps"};  ///< [m/s] numerical threshold v_N in the slip denominator max(|v|, r_D |omega|, v_N) (paper, after Rill)
inline constexpr std::string_view wheel_spin_inertia_kgm2{"wheel_spin_inertia_kgm2"};  ///< [kg m^2] spin inertia of one wheel about its axle
inline constexpr std::string_view brake_presliding_angle_rad{"brake_presliding_angle_rad"};  ///< [rad] wheel rotation at which a held brake reaches its full torque (bristle stiffness = torque / this)
inline constexpr std::string_view brake_damping_time_s{"brake_damping_time_s"};  ///< [s] bristle damping time of the brake (damping = stiffness x this)
inline constexpr std::string_view brake_torque_max_Nm{"brake_torque_max_Nm"};  ///< [N m] brake torque capacity per wheel; larger commands are clamped
inline constexpr std::string_view steering_ratio{"steering_ratio"};  ///< [1] steering-wheel angle per mean road-wheel angle
inline constexpr std::string_view steering_time_constant_s{"steering_time_constant_s"};  ///< [s] first-order lag of the power steering
inline constexpr std::string_view max_road_wheel_angle_rad{"max_road_wheel_angle_rad"};  ///< [rad] limit of the mean road-wheel angle (39 deg)
inline constexpr std::string_view kingpin_track_m{"kingpin_track_m"};  ///< [m] distance between the front steering axes (Ackermann geometry)
inline constexpr std::string_view slew_bearing_x_m{"slew_bearing_x_m"};  ///< [m] slew bearing centre ahead of the chassis centre of gravity (chassis x)
inline constexpr std::string_view slew_bearing_y_m{"slew_bearing_y_m"};  ///< [m] slew bearing centre left of the chassis centre of gravity (chassis y)
inline constexpr std::string_view slew_bearing_z_m{"slew_bearing_z_m"};  ///< [m] slew bearing centre above the chassis centre of gravity (chassis z)
}  // namespace param

}  // namespace vmsim::gen::vehicle::signals
