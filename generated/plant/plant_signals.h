// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/plant/model.py, codegen_in/plant/arm.py, codegen_in/plant/hydraulics.py, codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include <string_view>

/// The names of model `plant`'s signals as compile-time constants, so that hand-written code
/// naming one fails to compile when the model renames it: state::, in:: (inputs), out:: (outputs)
/// and param:: hold one constant per name, equal to its text (out::chassis_roll_rad is
/// "chassis_roll_rad"). Arrays list families of names that differ only in a member of an index set,
/// in the set's order (index:: lists the sets). Standalone: it needs only <string_view>.
namespace vmsim::gen::plant::signals {

/// The model's index sets: the members that families of names differ in, in order.
namespace index {
inline constexpr std::string_view joint[] = {"slew", "boom", "arm", "tool"};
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
inline constexpr std::string_view joint_slew_rad{"joint_slew_rad"};  ///< [rad] slew joint angle
inline constexpr std::string_view joint_boom_rad{"joint_boom_rad"};  ///< [rad] boom joint angle
inline constexpr std::string_view joint_arm_rad{"joint_arm_rad"};  ///< [rad] arm joint angle
inline constexpr std::string_view joint_tool_rad{"joint_tool_rad"};  ///< [rad] tool joint angle
inline constexpr std::string_view joint_slew_rate_radps{"joint_slew_rate_radps"};  ///< [rad/s] slew joint rate
inline constexpr std::string_view joint_boom_rate_radps{"joint_boom_rate_radps"};  ///< [rad/s] boom joint rate
inline constexpr std::string_view joint_arm_rate_radps{"joint_arm_rate_radps"};  ///< [rad/s] arm joint rate
inline constexpr std::string_view joint_tool_rate_radps{"joint_tool_rate_radps"};  ///< [rad/s] tool joint rate
inline constexpr std::string_view pump_motor_speed_radps{"pump_motor_speed_radps"};  ///< [rad/s] speed of the electric motor driving the pump
inline constexpr std::string_view p_supply_Pa{"p_supply_Pa"};  ///< [Pa] supply pressure (pump outlet)
inline constexpr std::string_view valve_slew{"valve_slew"};  ///< [1] slew valve spool position, -1..1
inline constexpr std::string_view p_A_slew_Pa{"p_A_slew_Pa"};  ///< [Pa] slew chamber A pressure (piston side / slew left port)
inline constexpr std::string_view p_B_slew_Pa{"p_B_slew_Pa"};  ///< [Pa] slew chamber B pressure (rod side / slew right port)
inline constexpr std::string_view valve_boom{"valve_boom"};  ///< [1] boom valve spool position, -1..1
inline constexpr std::string_view p_A_boom_Pa{"p_A_boom_Pa"};  ///< [Pa] boom chamber A pressure (piston side / slew left port)
inline constexpr std::string_view p_B_boom_Pa{"p_B_boom_Pa"};  ///< [Pa] boom chamber B pressure (rod side / slew right port)
inline constexpr std::string_view valve_arm{"valve_arm"};  ///< [1] arm valve spool position, -1..1
inline constexpr std::string_view p_A_arm_Pa{"p_A_arm_Pa"};  ///< [Pa] arm chamber A pressure (piston side / slew left port)
inline constexpr std::string_view p_B_arm_Pa{"p_B_arm_Pa"};  ///< [Pa] arm chamber B pressure (rod side / slew right port)
inline constexpr std::string_view valve_tool{"valve_tool"};  ///< [1] tool valve spool position, -1..1
inline constexpr std::string_view p_A_tool_Pa{"p_A_tool_Pa"};  ///< [Pa] tool chamber A pressure (piston side / slew left port)
inline constexpr std::string_view p_B_tool_Pa{"p_B_tool_Pa"};  ///< [Pa] tool chamber B pressure (rod side / slew right port)
inline constexpr std::string_view boom_bristle_m{"boom_bristle_m"};  ///< [m] LuGre bristle deflection in the boom cylinder
inline constexpr std::string_view arm_bristle_m{"arm_bristle_m"};  ///< [m] LuGre bristle deflection in the arm cylinder
inline constexpr std::string_view tool_bristle_m{"tool_bristle_m"};  ///< [m] LuGre bristle deflection in the tool cylinder
inline constexpr std::string_view slew_bristle_rad{"slew_bristle_rad"};  ///< [rad] LuGre bristle deflection in the slew drive
/// joint_{joint}_rad for each joint
inline constexpr std::string_view joint_rad[] = {joint_slew_rad, joint_boom_rad, joint_arm_rad, joint_tool_rad};
/// joint_{joint}_rate_radps for each joint
inline constexpr std::string_view joint_rate_radps[] = {joint_slew_rate_radps, joint_boom_rate_radps, joint_arm_rate_radps, joint_tool_rate_radps};
/// valve_{joint} for each joint
inline constexpr std::string_view valve[] = {valve_slew, valve_boom, valve_arm, valve_tool};
/// p_A_{joint}_Pa for each joint
inline constexpr std::string_view p_A_Pa[] = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
/// p_B_{joint}_Pa for each joint
inline constexpr std::string_view p_B_Pa[] = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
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
inline constexpr std::string_view pump_motor_speed_cmd_radps{"pump_motor_speed_cmd_radps"};  ///< [rad/s] speed command of the pump's electric motor
inline constexpr std::string_view valve_cmd_slew{"valve_cmd_slew"};  ///< [1] slew valve command, -1..1 (+ extends the cylinder / slews left)
inline constexpr std::string_view valve_cmd_boom{"valve_cmd_boom"};  ///< [1] boom valve command, -1..1 (+ extends the cylinder / slews left)
inline constexpr std::string_view valve_cmd_arm{"valve_cmd_arm"};  ///< [1] arm valve command, -1..1 (+ extends the cylinder / slews left)
inline constexpr std::string_view valve_cmd_tool{"valve_cmd_tool"};  ///< [1] tool valve command, -1..1 (+ extends the cylinder / slews left)
inline constexpr std::string_view tool_force_x_W_N{"tool_force_x_W_N"};  ///< [N] external force on the tool tip, world x
inline constexpr std::string_view tool_force_y_W_N{"tool_force_y_W_N"};  ///< [N] external force on the tool tip, world y
inline constexpr std::string_view tool_force_z_W_N{"tool_force_z_W_N"};  ///< [N] external force on the tool tip, world z
/// valve_cmd_{joint} for each joint
inline constexpr std::string_view valve_cmd[] = {valve_cmd_slew, valve_cmd_boom, valve_cmd_arm, valve_cmd_tool};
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
inline constexpr std::string_view joint_slew_rad{"joint_slew_rad"};  ///< [rad] slew joint angle
inline constexpr std::string_view joint_boom_rad{"joint_boom_rad"};  ///< [rad] boom joint angle
inline constexpr std::string_view joint_arm_rad{"joint_arm_rad"};  ///< [rad] arm joint angle
inline constexpr std::string_view joint_tool_rad{"joint_tool_rad"};  ///< [rad] tool joint angle
inline constexpr std::string_view joint_slew_rate_radps{"joint_slew_rate_radps"};  ///< [rad/s] slew joint rate
inline constexpr std::string_view joint_boom_rate_radps{"joint_boom_rate_radps"};  ///< [rad/s] boom joint rate
inline constexpr std::string_view joint_arm_rate_radps{"joint_arm_rate_radps"};  ///< [rad/s] arm joint rate
inline constexpr std::string_view joint_tool_rate_radps{"joint_tool_rate_radps"};  ///< [rad/s] tool joint rate
inline constexpr std::string_view joint_slew_accel_radps2{"joint_slew_accel_radps2"};  ///< [rad/s^2] slew joint acceleration
inline constexpr std::string_view joint_boom_accel_radps2{"joint_boom_accel_radps2"};  ///< [rad/s^2] boom joint acceleration
inline constexpr std::string_view joint_arm_accel_radps2{"joint_arm_accel_radps2"};  ///< [rad/s^2] arm joint acceleration
inline constexpr std::string_view joint_tool_accel_radps2{"joint_tool_accel_radps2"};  ///< [rad/s^2] tool joint acceleration
inline constexpr std::string_view boom_cyl_position_m{"boom_cyl_position_m"};  ///< [m] boom piston position from retracted
inline constexpr std::string_view boom_cyl_velocity_mps{"boom_cyl_velocity_mps"};  ///< [m/s] boom piston velocity
inline constexpr std::string_view boom_lever_m{"boom_lever_m"};  ///< [m] boom cylinder lever arm dL/dphi
inline constexpr std::string_view arm_cyl_position_m{"arm_cyl_position_m"};  ///< [m] arm piston position from retracted
inline constexpr std::string_view arm_cyl_velocity_mps{"arm_cyl_velocity_mps"};  ///< [m/s] arm piston velocity
inline constexpr std::string_view arm_lever_m{"arm_lever_m"};  ///< [m] arm cylinder lever arm dL/dphi
inline constexpr std::string_view tool_cyl_position_m{"tool_cyl_position_m"};  ///< [m] tool piston position from retracted
inline constexpr std::string_view tool_cyl_velocity_mps{"tool_cyl_velocity_mps"};  ///< [m/s] tool piston velocity
inline constexpr std::string_view tool_lever_m{"tool_lever_m"};  ///< [m] tool cylinder lever arm dL/dphi
inline constexpr std::string_view p_A_slew_Pa{"p_A_slew_Pa"};  ///< [Pa] slew chamber A pressure
inline constexpr std::string_view p_B_slew_Pa{"p_B_slew_Pa"};  ///< [Pa] slew chamber B pressure
inline constexpr std::string_view Q_A_slew_m3ps{"Q_A_slew_m3ps"};  ///< [m^3/s] slew flow into chamber A
inline constexpr std::string_view Q_B_slew_m3ps{"Q_B_slew_m3ps"};  ///< [m^3/s] slew flow into chamber B
inline constexpr std::string_view valve_slew{"valve_slew"};  ///< [1] slew valve spool position
inline constexpr std::string_view hydraulic_power_slew_W{"hydraulic_power_slew_W"};  ///< [W] hydraulic power into the slew actuator's ports, p_A Q_A + p_B Q_B
inline constexpr std::string_view slew_actuator_force{"slew_actuator_force"};  ///< [N or N m] slew: p_A A_A - p_B A_B (N), slew: motor torque (N m)
inline constexpr std::string_view slew_joint_torque_Nm{"slew_joint_torque_Nm"};  ///< [N m] slew: total joint torque of hydraulics, friction and end stops
inline constexpr std::string_view p_A_boom_Pa{"p_A_boom_Pa"};  ///< [Pa] boom chamber A pressure
inline constexpr std::string_view p_B_boom_Pa{"p_B_boom_Pa"};  ///< [Pa] boom chamber B pressure
inline constexpr std::string_view Q_A_boom_m3ps{"Q_A_boom_m3ps"};  ///< [m^3/s] boom flow into chamber A
inline constexpr std::string_view Q_B_boom_m3ps{"Q_B_boom_m3ps"};  ///< [m^3/s] boom flow into chamber B
inline constexpr std::string_view valve_boom{"valve_boom"};  ///< [1] boom valve spool position
inline constexpr std::string_view hydraulic_power_boom_W{"hydraulic_power_boom_W"};  ///< [W] hydraulic power into the boom actuator's ports, p_A Q_A + p_B Q_B
inline constexpr std::string_view boom_actuator_force{"boom_actuator_force"};  ///< [N or N m] boom: p_A A_A - p_B A_B (N), slew: motor torque (N m)
inline constexpr std::string_view boom_joint_torque_Nm{"boom_joint_torque_Nm"};  ///< [N m] boom: total joint torque of hydraulics, friction and end stops
inline constexpr std::string_view p_A_arm_Pa{"p_A_arm_Pa"};  ///< [Pa] arm chamber A pressure
inline constexpr std::string_view p_B_arm_Pa{"p_B_arm_Pa"};  ///< [Pa] arm chamber B pressure
inline constexpr std::string_view Q_A_arm_m3ps{"Q_A_arm_m3ps"};  ///< [m^3/s] arm flow into chamber A
inline constexpr std::string_view Q_B_arm_m3ps{"Q_B_arm_m3ps"};  ///< [m^3/s] arm flow into chamber B
inline constexpr std::string_view valve_arm{"valve_arm"};  ///< [1] arm valve spool position
inline constexpr std::string_view hydraulic_power_arm_W{"hydraulic_power_arm_W"};  ///< [W] hydraulic power into the arm actuator's ports, p_A Q_A + p_B Q_B
inline constexpr std::string_view arm_actuator_force{"arm_actuator_force"};  ///< [N or N m] arm: p_A A_A - p_B A_B (N), slew: motor torque (N m)
inline constexpr std::string_view arm_joint_torque_Nm{"arm_joint_torque_Nm"};  ///< [N m] arm: total joint torque of hydraulics, friction and end stops
inline constexpr std::string_view p_A_tool_Pa{"p_A_tool_Pa"};  ///< [Pa] tool chamber A pressure
inline constexpr std::string_view p_B_tool_Pa{"p_B_tool_Pa"};  ///< [Pa] tool chamber B pressure
inline constexpr std::string_view Q_A_tool_m3ps{"Q_A_tool_m3ps"};  ///< [m^3/s] tool flow into chamber A
inline constexpr std::string_view Q_B_tool_m3ps{"Q_B_tool_m3ps"};  ///< [m^3/s] tool flow into chamber B
inline constexpr std::string_view valve_tool{"valve_tool"};  ///< [1] tool valve spool position
inline constexpr std::string_view hydraulic_power_tool_W{"hydraulic_power_tool_W"};  ///< [W] hydraulic power into the tool actuator's ports, p_A Q_A + p_B Q_B
inline constexpr std::string_view tool_actuator_force{"tool_actuator_force"};  ///< [N or N m] tool: p_A A_A - p_B A_B (N), slew: motor torque (N m)
inline constexpr std::string_view tool_joint_torque_Nm{"tool_joint_torque_Nm"};  ///< [N m] tool: total joint torque of hydraulics, friction and end stops
inline constexpr std::string_view p_supply_Pa{"p_supply_Pa"};  ///< [Pa] supply pressure
inline constexpr std::string_view pump_flow_m3ps{"pump_flow_m3ps"};  ///< [m^3/s] pump delivery
inline constexpr std::string_view relief_flow_m3ps{"relief_flow_m3ps"};  ///< [m^3/s] relief valve flow
inline constexpr std::string_view pump_motor_speed_radps{"pump_motor_speed_radps"};  ///< [rad/s] speed of the pump's electric motor
inline constexpr std::string_view hydraulic_power_pump_W{"hydraulic_power_pump_W"};  ///< [W] hydraulic power delivered by the pump, p_S Q_pump
inline constexpr std::string_view tool_tip_x_C_m{"tool_tip_x_C_m"};  ///< [m] tool tip, chassis x (from the chassis centre of gravity)
inline constexpr std::string_view tool_tip_y_C_m{"tool_tip_y_C_m"};  ///< [m] tool tip, chassis y (from the chassis centre of gravity)
inline constexpr std::string_view tool_tip_z_C_m{"tool_tip_z_C_m"};  ///< [m] tool tip, chassis z (from the chassis centre of gravity)
inline constexpr std::string_view tool_tip_x_W_m{"tool_tip_x_W_m"};  ///< [m] tool tip, world x
inline constexpr std::string_view tool_tip_y_W_m{"tool_tip_y_W_m"};  ///< [m] tool tip, world y
inline constexpr std::string_view tool_tip_z_W_m{"tool_tip_z_W_m"};  ///< [m] tool tip, world z
inline constexpr std::string_view tool_tip_vx_W_mps{"tool_tip_vx_W_mps"};  ///< [m/s] tool tip velocity, world x
inline constexpr std::string_view tool_tip_vy_W_mps{"tool_tip_vy_W_mps"};  ///< [m/s] tool tip velocity, world y
inline constexpr std::string_view tool_tip_vz_W_mps{"tool_tip_vz_W_mps"};  ///< [m/s] tool tip velocity, world z
inline constexpr std::string_view tool_reach_m{"tool_reach_m"};  ///< [m] tool tip distance from the slew axis in the arm plane
inline constexpr std::string_view tool_height_m{"tool_height_m"};  ///< [m] tool tip height above the slew bearing (slew frame z)
inline constexpr std::string_view tool_pitch_rad{"tool_pitch_rad"};  ///< [rad] tool pitch in the arm plane, boom + arm + tool angles
inline constexpr std::string_view base_force_x_C_N{"base_force_x_C_N"};  ///< [N] force of the arm on the chassis at the slew bearing, chassis x
inline constexpr std::string_view base_force_y_C_N{"base_force_y_C_N"};  ///< [N] force of the arm on the chassis at the slew bearing, chassis y
inline constexpr std::string_view base_force_z_C_N{"base_force_z_C_N"};  ///< [N] force of the arm on the chassis at the slew bearing, chassis z
inline constexpr std::string_view base_moment_x_C_Nm{"base_moment_x_C_Nm"};  ///< [N m] moment of the arm on the chassis about the slew bearing, chassis x
inline constexpr std::string_view base_moment_y_C_Nm{"base_moment_y_C_Nm"};  ///< [N m] moment of the arm on the chassis about the slew bearing, chassis y
inline constexpr std::string_view base_moment_z_C_Nm{"base_moment_z_C_Nm"};  ///< [N m] moment of the arm on the chassis about the slew bearing, chassis z
inline constexpr std::string_view machine_com_x_W_m{"machine_com_x_W_m"};  ///< [m] centre of gravity of the whole machine, world x
inline constexpr std::string_view machine_com_y_W_m{"machine_com_y_W_m"};  ///< [m] centre of gravity of the whole machine, world y
inline constexpr std::string_view machine_com_z_W_m{"machine_com_z_W_m"};  ///< [m] centre of gravity of the whole machine, world z
inline constexpr std::string_view energy_kinetic_J{"energy_kinetic_J"};  ///< [J] kinetic energy of all bodies and the wheels' spin
inline constexpr std::string_view energy_potential_J{"energy_potential_J"};  ///< [J] gravity potential (zero at the road) plus the elastic energy of springs, stops, tires and bristles
inline constexpr std::string_view energy_mechanical_J{"energy_mechanical_J"};  ///< [J] kinetic + potential energy
/// joint_{joint}_rad for each joint
inline constexpr std::string_view joint_rad[] = {joint_slew_rad, joint_boom_rad, joint_arm_rad, joint_tool_rad};
/// joint_{joint}_rate_radps for each joint
inline constexpr std::string_view joint_rate_radps[] = {joint_slew_rate_radps, joint_boom_rate_radps, joint_arm_rate_radps, joint_tool_rate_radps};
/// joint_{joint}_accel_radps2 for each joint
inline constexpr std::string_view joint_accel_radps2[] = {joint_slew_accel_radps2, joint_boom_accel_radps2, joint_arm_accel_radps2, joint_tool_accel_radps2};
/// p_A_{joint}_Pa for each joint
inline constexpr std::string_view p_A_Pa[] = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
/// p_B_{joint}_Pa for each joint
inline constexpr std::string_view p_B_Pa[] = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
/// Q_A_{joint}_m3ps for each joint
inline constexpr std::string_view Q_A_m3ps[] = {Q_A_slew_m3ps, Q_A_boom_m3ps, Q_A_arm_m3ps, Q_A_tool_m3ps};
/// Q_B_{joint}_m3ps for each joint
inline constexpr std::string_view Q_B_m3ps[] = {Q_B_slew_m3ps, Q_B_boom_m3ps, Q_B_arm_m3ps, Q_B_tool_m3ps};
/// valve_{joint} for each joint
inline constexpr std::string_view valve[] = {valve_slew, valve_boom, valve_arm, valve_tool};
/// hydraulic_power_{joint}_W for each joint
inline constexpr std::string_view hydraulic_power_W[] = {hydraulic_power_slew_W, hydraulic_power_boom_W, hydraulic_power_arm_W, hydraulic_power_tool_W};
/// {joint}_actuator_force for each joint
inline constexpr std::string_view actuator_force[] = {slew_actuator_force, boom_actuator_force, arm_actuator_force, tool_actuator_force};
/// {joint}_joint_torque_Nm for each joint
inline constexpr std::string_view joint_torque_Nm[] = {slew_joint_torque_Nm, boom_joint_torque_Nm, arm_joint_torque_Nm, tool_joint_torque_Nm};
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
inline constexpr std::string_view slew_mass_kg{"slew_mass_kg"};  ///< [kg] slew column (turret) mass
inline constexpr std::string_view slew_com_height_m{"slew_com_height_m"};  ///< [m] slew column centre of mass above the slew bearing
inline constexpr std::string_view slew_izz_kgm2{"slew_izz_kgm2"};  ///< [kg m^2] slew column inertia about its vertical axis
inline constexpr std::string_view slew_ixx_kgm2{"slew_ixx_kgm2"};  ///< [kg m^2] slew column inertia about its horizontal axes (at its centre of mass)
inline constexpr std::string_view boom_pivot_radius_m{"boom_pivot_radius_m"};  ///< [m] horizontal distance of the boom pivot from the slew axis
inline constexpr std::string_view boom_pivot_height_m{"boom_pivot_height_m"};  ///< [m] height of the boom pivot above the slew bearing
inline constexpr std::string_view boom_length_m{"boom_length_m"};  ///< [m] boom, pivot to elbow
inline constexpr std::string_view boom_mass_kg{"boom_mass_kg"};  ///< [kg] boom mass (cylinder included)
inline constexpr std::string_view boom_com_m{"boom_com_m"};  ///< [m] boom centre of mass from its pivot, along the boom
inline constexpr std::string_view boom_inertia_kgm2{"boom_inertia_kgm2"};  ///< [kg m^2] boom inertia about its centre of mass, transverse
inline constexpr std::string_view arm_length_m{"arm_length_m"};  ///< [m] arm (stick), elbow to tool joint
inline constexpr std::string_view arm_mass_kg{"arm_mass_kg"};  ///< [kg] arm mass (cylinder included)
inline constexpr std::string_view arm_com_m{"arm_com_m"};  ///< [m] arm centre of mass from the elbow
inline constexpr std::string_view arm_inertia_kgm2{"arm_inertia_kgm2"};  ///< [kg m^2] arm inertia about its centre of mass, transverse
inline constexpr std::string_view tool_length_m{"tool_length_m"};  ///< [m] tool link, tool joint to tool tip (the end effector)
inline constexpr std::string_view tool_mass_kg{"tool_mass_kg"};  ///< [kg] tool link with the mower head
inline constexpr std::string_view tool_com_m{"tool_com_m"};  ///< [m] tool centre of mass from the tool joint
inline constexpr std::string_view tool_inertia_kgm2{"tool_inertia_kgm2"};  ///< [kg m^2] tool inertia about its centre of mass, all axes
inline constexpr std::string_view segment_axial_inertia_kgm2{"segment_axial_inertia_kgm2"};  ///< [kg m^2] inertia of boom, arm and tool about their own long axes
inline constexpr std::string_view slew_min_rad{"slew_min_rad"};  ///< [rad] slew end stop, to the right
inline constexpr std::string_view slew_max_rad{"slew_max_rad"};  ///< [rad] slew end stop, to the left
inline constexpr std::string_view boom_min_rad{"boom_min_rad"};  ///< [rad] boom lowest elevation (cylinder retracted)
inline constexpr std::string_view boom_max_rad{"boom_max_rad"};  ///< [rad] boom highest elevation (cylinder extended)
inline constexpr std::string_view arm_min_rad{"arm_min_rad"};  ///< [rad] arm folded down relative to the boom (cylinder retracted)
inline constexpr std::string_view arm_max_rad{"arm_max_rad"};  ///< [rad] arm over-stretched relative to the boom (cylinder extended)
inline constexpr std::string_view tool_min_rad{"tool_min_rad"};  ///< [rad] tool down relative to the arm (cylinder retracted)
inline constexpr std::string_view tool_max_rad{"tool_max_rad"};  ///< [rad] tool up relative to the arm (cylinder extended)
inline constexpr std::string_view boom_cyl_a_m{"boom_cyl_a_m"};  ///< [m] boom cylinder, joint axis to the base pin
inline constexpr std::string_view boom_cyl_c_m{"boom_cyl_c_m"};  ///< [m] boom cylinder, joint axis to the rod pin
inline constexpr std::string_view boom_cyl_gamma0_rad{"boom_cyl_gamma0_rad"};  ///< [rad] boom cylinder, linkage angle at joint angle 0
inline constexpr std::string_view arm_cyl_a_m{"arm_cyl_a_m"};  ///< [m] arm cylinder, joint axis to the base pin
inline constexpr std::string_view arm_cyl_c_m{"arm_cyl_c_m"};  ///< [m] arm cylinder, joint axis to the rod pin
inline constexpr std::string_view arm_cyl_gamma0_rad{"arm_cyl_gamma0_rad"};  ///< [rad] arm cylinder, linkage angle at joint angle 0
inline constexpr std::string_view tool_cyl_a_m{"tool_cyl_a_m"};  ///< [m] tool cylinder, joint axis to the base pin
inline constexpr std::string_view tool_cyl_c_m{"tool_cyl_c_m"};  ///< [m] tool cylinder, joint axis to the rod pin
inline constexpr std::string_view tool_cyl_gamma0_rad{"tool_cyl_gamma0_rad"};  ///< [rad] tool cylinder, linkage angle at joint angle 0
inline constexpr std::string_view boom_bore_m{"boom_bore_m"};  ///< [m] boom cylinder bore
inline constexpr std::string_view boom_rod_m{"boom_rod_m"};  ///< [m] boom cylinder rod diameter
inline constexpr std::string_view arm_bore_m{"arm_bore_m"};  ///< [m] arm cylinder bore
inline constexpr std::string_view arm_rod_m{"arm_rod_m"};  ///< [m] arm cylinder rod diameter
inline constexpr std::string_view tool_bore_m{"tool_bore_m"};  ///< [m] tool cylinder bore
inline constexpr std::string_view tool_rod_m{"tool_rod_m"};  ///< [m] tool cylinder rod diameter
inline constexpr std::string_view slew_motor_displacement_m3prad{"slew_motor_displacement_m3prad"};  ///< [m^3/rad] slew motor displacement (50 cm^3/rev)
inline constexpr std::string_view slew_gear_ratio{"slew_gear_ratio"};  ///< [1] slew gear ratio, motor to slew ring
inline constexpr std::string_view slew_motor_efficiency{"slew_motor_efficiency"};  ///< [1] hydro-mechanical efficiency of the slew drive
inline constexpr std::string_view cylinder_stop_stiffness_npm{"cylinder_stop_stiffness_npm"};  ///< [N/m] cylinder end stop stiffness beyond the stroke
inline constexpr std::string_view cylinder_stop_damping_nspm{"cylinder_stop_damping_nspm"};  ///< [N s/m] cylinder end stop damping (fades in over the first millimetre)
inline constexpr std::string_view slew_stop_stiffness_Nmprad{"slew_stop_stiffness_Nmprad"};  ///< [N m/rad] slew end stop stiffness
inline constexpr std::string_view slew_stop_damping_Nmsprad{"slew_stop_damping_Nmsprad"};  ///< [N m s/rad] slew end stop damping (fades in over the first milliradian)
inline constexpr std::string_view cyl_coulomb_N{"cyl_coulomb_N"};  ///< [N] Coulomb friction F_c of a cylinder
inline constexpr std::string_view cyl_stiction_N{"cyl_stiction_N"};  ///< [N] static friction F_s of a cylinder
inline constexpr std::string_view cyl_stribeck_speed_mps{"cyl_stribeck_speed_mps"};  ///< [m/s] Stribeck velocity v_s of a cylinder
inline constexpr std::string_view cyl_viscous_nspm{"cyl_viscous_nspm"};  ///< [N s/m] viscous friction sigma_2 of a cylinder
inline constexpr std::string_view cyl_bristle_stiffness_npm{"cyl_bristle_stiffness_npm"};  ///< [N/m] LuGre bristle stiffness sigma_0 of a cylinder
inline constexpr std::string_view cyl_bristle_damping_nspm{"cyl_bristle_damping_nspm"};  ///< [N s/m] LuGre bristle damping sigma_1 of a cylinder
inline constexpr std::string_view slew_coulomb_Nm{"slew_coulomb_Nm"};  ///< [N m] Coulomb friction of the slew drive
inline constexpr std::string_view slew_stiction_Nm{"slew_stiction_Nm"};  ///< [N m] static friction of the slew drive
inline constexpr std::string_view slew_stribeck_speed_radps{"slew_stribeck_speed_radps"};  ///< [rad/s] Stribeck velocity of the slew drive
inline constexpr std::string_view slew_viscous_Nmsprad{"slew_viscous_Nmsprad"};  ///< [N m s/rad] viscous friction of the slew drive
inline constexpr std::string_view slew_bristle_stiffness_Nmprad{"slew_bristle_stiffness_Nmprad"};  ///< [N m/rad] LuGre bristle stiffness of the slew drive
inline constexpr std::string_view slew_bristle_damping_Nmsprad{"slew_bristle_damping_Nmsprad"};  ///< [N m s/rad] LuGre bristle damping of the slew drive
inline constexpr std::string_view initial_slew_rad{"initial_slew_rad"};  ///< [rad] initial slew angle (-pi/2 = arm to the right, over the verge)
inline constexpr std::string_view initial_boom_rad{"initial_boom_rad"};  ///< [rad] initial boom elevation
inline constexpr std::string_view initial_arm_rad{"initial_arm_rad"};  ///< [rad] initial arm angle relative to the boom
inline constexpr std::string_view initial_tool_rad{"initial_tool_rad"};  ///< [rad] initial tool angle relative to the arm
inline constexpr std::string_view initial_rod_pressure_Pa{"initial_rod_pressure_Pa"};  ///< [Pa] initial rod-side (and slew) chamber pressure; the piston side then holds the static load
inline constexpr std::string_view oil_bulk_modulus_Pa{"oil_bulk_modulus_Pa"};  ///< [Pa] effective bulk modulus of oil, hoses and cylinder at high pressure
inline constexpr std::string_view oil_air_pressure_Pa{"oil_air_pressure_Pa"};  ///< [Pa] pressure at which entrained air halves the effective bulk modulus (beta p / (p + this))
inline constexpr std::string_view tank_pressure_Pa{"tank_pressure_Pa"};  ///< [Pa] tank (return) pressure
inline constexpr std::string_view pump_displacement_m3prad{"pump_displacement_m3prad"};  ///< [m^3/rad] pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm
inline constexpr std::string_view pump_volumetric_efficiency{"pump_volumetric_efficiency"};  ///< [1] volumetric efficiency of the pump
inline constexpr std::string_view pump_pressure_setpoint_Pa{"pump_pressure_setpoint_Pa"};  ///< [Pa] setpoint of the pressure-compensated pump (200 bar)
inline constexpr std::string_view pump_regulator_band_Pa{"pump_regulator_band_Pa"};  ///< [Pa] pressure band over which the pump's compensator goes from full to zero displacement
inline constexpr std::string_view supply_volume_m3{"supply_volume_m3"};  ///< [m^3] oil volume of the supply node (pump outlet, lines, valve block)
inline constexpr std::string_view supply_leakage_m3psPa{"supply_leakage_m3psPa"};  ///< [m^3/(s Pa)] external leakage of the supply node
inline constexpr std::string_view relief_pressure_Pa{"relief_pressure_Pa"};  ///< [Pa] cracking pressure of the relief valve (220 bar)
inline constexpr std::string_view relief_conductance_m3psPa{"relief_conductance_m3psPa"};  ///< [m^3/(s Pa)] relief valve flow per pressure above cracking (full pump flow at +15 bar)
inline constexpr std::string_view motor_nominal_speed_radps{"motor_nominal_speed_radps"};  ///< [rad/s] nominal speed of the electric motor driving the pump (1500 rpm)
inline constexpr std::string_view motor_time_constant_s{"motor_time_constant_s"};  ///< [s] first-order lag of the electric motor speed
inline constexpr std::string_view valve_time_constant_s{"valve_time_constant_s"};  ///< [s] first-order spool lag of the proportional valves
inline constexpr std::string_view valve_flow_boom_m3ps{"valve_flow_boom_m3ps"};  ///< [m^3/s] nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min)
inline constexpr std::string_view valve_flow_arm_m3ps{"valve_flow_arm_m3ps"};  ///< [m^3/s] nominal flow of the arm valve (100 L/min at 35 bar)
inline constexpr std::string_view valve_flow_tool_m3ps{"valve_flow_tool_m3ps"};  ///< [m^3/s] nominal flow of the tool valve (40 L/min at 35 bar)
inline constexpr std::string_view valve_flow_slew_m3ps{"valve_flow_slew_m3ps"};  ///< [m^3/s] nominal flow of the slew valve (40 L/min at 35 bar)
inline constexpr std::string_view valve_nominal_pressure_Pa{"valve_nominal_pressure_Pa"};  ///< [Pa] pressure drop per edge at which the nominal flows are given (35 bar)
inline constexpr std::string_view valve_laminar_pressure_Pa{"valve_laminar_pressure_Pa"};  ///< [Pa] transition pressure of the regularised orifice Q = K x dp / (dp^2 + p_tr^2)^(1/4)
inline constexpr std::string_view valve_leak_opening{"valve_leak_opening"};  ///< [1] centre leakage of a closed valve as a fraction of full opening, on every edge
inline constexpr std::string_view valve_overlap{"valve_overlap"};  ///< [1] spool overlap (dead band) as a fraction of the stroke; the edges open beyond it
inline constexpr std::string_view chamber_dead_volume_m3{"chamber_dead_volume_m3"};  ///< [m^3] dead volume of every chamber incl. its hose (V_A0, V_B0; never 0)
inline constexpr std::string_view cylinder_internal_leakage_m3psPa{"cylinder_internal_leakage_m3psPa"};  ///< [m^3/(s Pa)] internal (across piston) leakage coefficient
inline constexpr std::string_view cylinder_external_leakage_m3psPa{"cylinder_external_leakage_m3psPa"};  ///< [m^3/(s Pa)] external (rod seal) leakage coefficient per chamber
/// {joint}_mass_kg for each joint
inline constexpr std::string_view mass_kg[] = {slew_mass_kg, boom_mass_kg, arm_mass_kg, tool_mass_kg};
/// {joint}_min_rad for each joint
inline constexpr std::string_view min_rad[] = {slew_min_rad, boom_min_rad, arm_min_rad, tool_min_rad};
/// {joint}_max_rad for each joint
inline constexpr std::string_view max_rad[] = {slew_max_rad, boom_max_rad, arm_max_rad, tool_max_rad};
/// initial_{joint}_rad for each joint
inline constexpr std::string_view initial_rad[] = {initial_slew_rad, initial_boom_rad, initial_arm_rad, initial_tool_rad};
/// valve_flow_{joint}_m3ps for each joint
inline constexpr std::string_view valve_flow_m3ps[] = {valve_flow_slew_m3ps, valve_flow_boom_m3ps, valve_flow_arm_m3ps, valve_flow_tool_m3ps};
}  // namespace param

}  // namespace vmsim::gen::plant::signals
