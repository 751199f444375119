// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/plant/model.py, codegen_in/plant/arm.py, codegen_in/plant/hydraulics.py, codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include <cstdint>

#include "vmsim_model.h"

/// Coupled plant: nonlinear truck, 4-joint hydraulic manipulator and its hydraulics in one state vector (paper: Das Modell des Fahrzeugs, Das Modell des hydraulischen Manipulators)
namespace vmsim::gen::plant {

inline constexpr int kNumStates = 63;
inline constexpr int kNumInputs = 17;
inline constexpr int kNumOutputs = 166;
inline constexpr int kNumParams = 147;
/// Doubles in Params: the parameters, then the derived values update_derived() computes from them.
inline constexpr int kNumParamSlots = 288;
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
  double joint_slew_rad = 0.0;  ///< [rad] slew joint angle
  double joint_boom_rad = 0.0;  ///< [rad] boom joint angle
  double joint_arm_rad = 0.0;  ///< [rad] arm joint angle
  double joint_tool_rad = 0.0;  ///< [rad] tool joint angle
  double joint_slew_rate_radps = 0.0;  ///< [rad/s] slew joint rate
  double joint_boom_rate_radps = 0.0;  ///< [rad/s] boom joint rate
  double joint_arm_rate_radps = 0.0;  ///< [rad/s] arm joint rate
  double joint_tool_rate_radps = 0.0;  ///< [rad/s] tool joint rate
  double pump_motor_speed_radps = 0.0;  ///< [rad/s] speed of the electric motor driving the pump
  double p_supply_Pa = 0.0;  ///< [Pa] supply pressure (pump outlet)
  double valve_slew = 0.0;  ///< [1] slew valve spool position, -1..1
  double p_A_slew_Pa = 0.0;  ///< [Pa] slew chamber A pressure (piston side / slew left port)
  double p_B_slew_Pa = 0.0;  ///< [Pa] slew chamber B pressure (rod side / slew right port)
  double valve_boom = 0.0;  ///< [1] boom valve spool position, -1..1
  double p_A_boom_Pa = 0.0;  ///< [Pa] boom chamber A pressure (piston side / slew left port)
  double p_B_boom_Pa = 0.0;  ///< [Pa] boom chamber B pressure (rod side / slew right port)
  double valve_arm = 0.0;  ///< [1] arm valve spool position, -1..1
  double p_A_arm_Pa = 0.0;  ///< [Pa] arm chamber A pressure (piston side / slew left port)
  double p_B_arm_Pa = 0.0;  ///< [Pa] arm chamber B pressure (rod side / slew right port)
  double valve_tool = 0.0;  ///< [1] tool valve spool position, -1..1
  double p_A_tool_Pa = 0.0;  ///< [Pa] tool chamber A pressure (piston side / slew left port)
  double p_B_tool_Pa = 0.0;  ///< [Pa] tool chamber B pressure (rod side / slew right port)
  double boom_bristle_m = 0.0;  ///< [m] LuGre bristle deflection in the boom cylinder
  double arm_bristle_m = 0.0;  ///< [m] LuGre bristle deflection in the arm cylinder
  double tool_bristle_m = 0.0;  ///< [m] LuGre bristle deflection in the tool cylinder
  double slew_bristle_rad = 0.0;  ///< [rad] LuGre bristle deflection in the slew drive
};
static_assert(sizeof(States) == 63 * sizeof(double) || 63 == 0);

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
  double pump_motor_speed_cmd_radps = 157.0;  ///< [rad/s] speed command of the pump's electric motor
  double valve_cmd_slew = 0.0;  ///< [1] slew valve command, -1..1 (+ extends the cylinder / slews left)
  double valve_cmd_boom = 0.0;  ///< [1] boom valve command, -1..1 (+ extends the cylinder / slews left)
  double valve_cmd_arm = 0.0;  ///< [1] arm valve command, -1..1 (+ extends the cylinder / slews left)
  double valve_cmd_tool = 0.0;  ///< [1] tool valve command, -1..1 (+ extends the cylinder / slews left)
  double tool_force_x_W_N = 0.0;  ///< [N] external force on the tool tip, world x
  double tool_force_y_W_N = 0.0;  ///< [N] external force on the tool tip, world y
  double tool_force_z_W_N = 0.0;  ///< [N] external force on the tool tip, world z
};
static_assert(sizeof(Inputs) == 17 * sizeof(double) || 17 == 0);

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
  double joint_slew_rad = 0.0;  ///< [rad] slew joint angle
  double joint_boom_rad = 0.0;  ///< [rad] boom joint angle
  double joint_arm_rad = 0.0;  ///< [rad] arm joint angle
  double joint_tool_rad = 0.0;  ///< [rad] tool joint angle
  double joint_slew_rate_radps = 0.0;  ///< [rad/s] slew joint rate
  double joint_boom_rate_radps = 0.0;  ///< [rad/s] boom joint rate
  double joint_arm_rate_radps = 0.0;  ///< [rad/s] arm joint rate
  double joint_tool_rate_radps = 0.0;  ///< [rad/s] tool joint rate
  double joint_slew_accel_radps2 = 0.0;  ///< [rad/s^2] slew joint acceleration
  double joint_boom_accel_radps2 = 0.0;  ///< [rad/s^2] boom joint acceleration
  double joint_arm_accel_radps2 = 0.0;  ///< [rad/s^2] arm joint acceleration
  double joint_tool_accel_radps2 = 0.0;  ///< [rad/s^2] tool joint acceleration
  double boom_cyl_position_m = 0.0;  ///< [m] boom piston position from retracted
  double boom_cyl_velocity_mps = 0.0;  ///< [m/s] boom piston velocity
  double boom_lever_m = 0.0;  ///< [m] boom cylinder lever arm dL/dphi
  double arm_cyl_position_m = 0.0;  ///< [m] arm piston position from retracted
  double arm_cyl_velocity_mps = 0.0;  ///< [m/s] arm piston velocity
  double arm_lever_m = 0.0;  ///< [m] arm cylinder lever arm dL/dphi
  double tool_cyl_position_m = 0.0;  ///< [m] tool piston position from retracted
  double tool_cyl_velocity_mps = 0.0;  ///< [m/s] tool piston velocity
  double tool_lever_m = 0.0;  ///< [m] tool cylinder lever arm dL/dphi
  double p_A_slew_Pa = 0.0;  ///< [Pa] slew chamber A pressure
  double p_B_slew_Pa = 0.0;  ///< [Pa] slew chamber B pressure
  double Q_A_slew_m3ps = 0.0;  ///< [m^3/s] slew flow into chamber A
  double Q_B_slew_m3ps = 0.0;  ///< [m^3/s] slew flow into chamber B
  double valve_slew = 0.0;  ///< [1] slew valve spool position
  double hydraulic_power_slew_W = 0.0;  ///< [W] hydraulic power into the slew actuator's ports, p_A Q_A + p_B Q_B
  double slew_actuator_force = 0.0;  ///< [N or N m] slew: p_A A_A - p_B A_B (N), slew: motor torque (N m)
  double slew_joint_torque_Nm = 0.0;  ///< [N m] slew: total joint torque of hydraulics, friction and end stops
  double p_A_boom_Pa = 0.0;  ///< [Pa] boom chamber A pressure
  double p_B_boom_Pa = 0.0;  ///< [Pa] boom chamber B pressure
  double Q_A_boom_m3ps = 0.0;  ///< [m^3/s] boom flow into chamber A
  double Q_B_boom_m3ps = 0.0;  ///< [m^3/s] boom flow into chamber B
  double valve_boom = 0.0;  ///< [1] boom valve spool position
  double hydraulic_power_boom_W = 0.0;  ///< [W] hydraulic power into the boom actuator's ports, p_A Q_A + p_B Q_B
  double boom_actuator_force = 0.0;  ///< [N or N m] boom: p_A A_A - p_B A_B (N), slew: motor torque (N m)
  double boom_joint_torque_Nm = 0.0;  ///< [N m] boom: total joint torque of hydraulics, friction and end stops
  double p_A_arm_Pa = 0.0;  ///< [Pa] arm chamber A pressure
  double p_B_arm_Pa = 0.0;  ///< [Pa] arm chamber B pressure
  double Q_A_arm_m3ps = 0.0;  ///< [m^3/s] arm flow into chamber A
  double Q_B_arm_m3ps = 0.0;  ///< [m^3/s] arm flow into chamber B
  double valve_arm = 0.0;  ///< [1] arm valve spool position
  double hydraulic_power_arm_W = 0.0;  ///< [W] hydraulic power into the arm actuator's ports, p_A Q_A + p_B Q_B
  double arm_actuator_force = 0.0;  ///< [N or N m] arm: p_A A_A - p_B A_B (N), slew: motor torque (N m)
  double arm_joint_torque_Nm = 0.0;  ///< [N m] arm: total joint torque of hydraulics, friction and end stops
  double p_A_tool_Pa = 0.0;  ///< [Pa] tool chamber A pressure
  double p_B_tool_Pa = 0.0;  ///< [Pa] tool chamber B pressure
  double Q_A_tool_m3ps = 0.0;  ///< [m^3/s] tool flow into chamber A
  double Q_B_tool_m3ps = 0.0;  ///< [m^3/s] tool flow into chamber B
  double valve_tool = 0.0;  ///< [1] tool valve spool position
  double hydraulic_power_tool_W = 0.0;  ///< [W] hydraulic power into the tool actuator's ports, p_A Q_A + p_B Q_B
  double tool_actuator_force = 0.0;  ///< [N or N m] tool: p_A A_A - p_B A_B (N), slew: motor torque (N m)
  double tool_joint_torque_Nm = 0.0;  ///< [N m] tool: total joint torque of hydraulics, friction and end stops
  double p_supply_Pa = 0.0;  ///< [Pa] supply pressure
  double pump_flow_m3ps = 0.0;  ///< [m^3/s] pump delivery
  double relief_flow_m3ps = 0.0;  ///< [m^3/s] relief valve flow
  double pump_motor_speed_radps = 0.0;  ///< [rad/s] speed of the pump's electric motor
  double hydraulic_power_pump_W = 0.0;  ///< [W] hydraulic power delivered by the pump, p_S Q_pump
  double tool_tip_x_C_m = 0.0;  ///< [m] tool tip, chassis x (from the chassis centre of gravity)
  double tool_tip_y_C_m = 0.0;  ///< [m] tool tip, chassis y (from the chassis centre of gravity)
  double tool_tip_z_C_m = 0.0;  ///< [m] tool tip, chassis z (from the chassis centre of gravity)
  double tool_tip_x_W_m = 0.0;  ///< [m] tool tip, world x
  double tool_tip_y_W_m = 0.0;  ///< [m] tool tip, world y
  double tool_tip_z_W_m = 0.0;  ///< [m] tool tip, world z
  double tool_tip_vx_W_mps = 0.0;  ///< [m/s] tool tip velocity, world x
  double tool_tip_vy_W_mps = 0.0;  ///< [m/s] tool tip velocity, world y
  double tool_tip_vz_W_mps = 0.0;  ///< [m/s] tool tip velocity, world z
  double tool_reach_m = 0.0;  ///< [m] tool tip distance from the slew axis in the arm plane
  double tool_height_m = 0.0;  ///< [m] tool tip height above the slew bearing (slew frame z)
  double tool_pitch_rad = 0.0;  ///< [rad] tool pitch in the arm plane, boom + arm + tool angles
  double base_force_x_C_N = 0.0;  ///< [N] force of the arm on the chassis at the slew bearing, chassis x
  double base_force_y_C_N = 0.0;  ///< [N] force of the arm on the chassis at the slew bearing, chassis y
  double base_force_z_C_N = 0.0;  ///< [N] force of the arm on the chassis at the slew bearing, chassis z
  double base_moment_x_C_Nm = 0.0;  ///< [N m] moment of the arm on the chassis about the slew bearing, chassis x
  double base_moment_y_C_Nm = 0.0;  ///< [N m] moment of the arm on the chassis about the slew bearing, chassis y
  double base_moment_z_C_Nm = 0.0;  ///< [N m] moment of the arm on the chassis about the slew bearing, chassis z
  double machine_com_x_W_m = 0.0;  ///< [m] centre of gravity of the whole machine, world x
  double machine_com_y_W_m = 0.0;  ///< [m] centre of gravity of the whole machine, world y
  double machine_com_z_W_m = 0.0;  ///< [m] centre of gravity of the whole machine, world z
  double energy_kinetic_J = 0.0;  ///< [J] kinetic energy of all bodies and the wheels' spin
  double energy_potential_J = 0.0;  ///< [J] gravity potential (zero at the road) plus the elastic energy of springs, stops, tires and bristles
  double energy_mechanical_J = 0.0;  ///< [J] kinetic + potential energy
};
static_assert(sizeof(Outputs) == 166 * sizeof(double) || 166 == 0);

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
  double slew_mass_kg = 400.0;  ///< [kg] slew column (turret) mass ([A] physics.md 3.3 proposed arm)
  double slew_com_height_m = 0.5;  ///< [m] slew column centre of mass above the slew bearing ([A])
  double slew_izz_kgm2 = 60.0;  ///< [kg m^2] slew column inertia about its vertical axis ([A] about 0.5 m r^2 for r = 0.55 m)
  double slew_ixx_kgm2 = 50.0;  ///< [kg m^2] slew column inertia about its horizontal axes (at its centre of mass) ([A])
  double boom_pivot_radius_m = 1.0;  ///< [m] horizontal distance of the boom pivot from the slew axis ([A] physics.md 3.3 (pivot about 1 m off-centre))
  double boom_pivot_height_m = 1.0;  ///< [m] height of the boom pivot above the slew bearing ([A])
  double boom_length_m = 3.5;  ///< [m] boom, pivot to elbow ([A] physics.md 3.3)
  double boom_mass_kg = 600.0;  ///< [kg] boom mass (cylinder included) ([A] physics.md 3.3)
  double boom_com_m = 1.6;  ///< [m] boom centre of mass from its pivot, along the boom ([D] physics.md 3.3 cylinder sizing (600 kg at 1.6 m))
  double boom_inertia_kgm2 = 612.0;  ///< [kg m^2] boom inertia about its centre of mass, transverse ([D] slender rod m L^2 / 12)
  double arm_length_m = 3.0;  ///< [m] arm (stick), elbow to tool joint ([A] physics.md 3.3)
  double arm_mass_kg = 350.0;  ///< [kg] arm mass (cylinder included) ([A] physics.md 3.3)
  double arm_com_m = 1.5;  ///< [m] arm centre of mass from the elbow ([A] mid-length)
  double arm_inertia_kgm2 = 262.5;  ///< [kg m^2] arm inertia about its centre of mass, transverse ([D] slender rod m L^2 / 12)
  double tool_length_m = 1.0;  ///< [m] tool link, tool joint to tool tip (the end effector) ([A] physics.md 3.3)
  double tool_mass_kg = 500.0;  ///< [kg] tool link with the mower head ([A] physics.md 3.3)
  double tool_com_m = 0.7;  ///< [m] tool centre of mass from the tool joint ([A] head-heavy)
  double tool_inertia_kgm2 = 60.0;  ///< [kg m^2] tool inertia about its centre of mass, all axes ([A])
  double segment_axial_inertia_kgm2 = 5.0;  ///< [kg m^2] inertia of boom, arm and tool about their own long axes ([A] small)
  double slew_min_rad = -2.8;  ///< [rad] slew end stop, to the right ([A] hose-limited slew ring)
  double slew_max_rad = 2.8;  ///< [rad] slew end stop, to the left ([A])
  double boom_min_rad = -0.6;  ///< [rad] boom lowest elevation (cylinder retracted) ([A])
  double boom_max_rad = 1.2;  ///< [rad] boom highest elevation (cylinder extended) ([A])
  double arm_min_rad = -2.2;  ///< [rad] arm folded down relative to the boom (cylinder retracted) ([A])
  double arm_max_rad = 0.25;  ///< [rad] arm over-stretched relative to the boom (cylinder extended) ([A])
  double tool_min_rad = -1.2;  ///< [rad] tool down relative to the arm (cylinder retracted) ([A])
  double tool_max_rad = 1.2;  ///< [rad] tool up relative to the arm (cylinder extended) ([A])
  double boom_cyl_a_m = 0.45;  ///< [m] boom cylinder, joint axis to the base pin ([A] lever arm 0.26-0.45 m over the range (physics.md 2.9, 3.3: r about 0.35 m))
  double boom_cyl_c_m = 1.6;  ///< [m] boom cylinder, joint axis to the rod pin ([A])
  double boom_cyl_gamma0_rad = 1.15;  ///< [rad] boom cylinder, linkage angle at joint angle 0 ([A])
  double arm_cyl_a_m = 0.4;  ///< [m] arm cylinder, joint axis to the base pin ([A] lever arm 0.18 m stretched, 0.33 m folded)
  double arm_cyl_c_m = 1.3;  ///< [m] arm cylinder, joint axis to the rod pin ([A])
  double arm_cyl_gamma0_rad = 2.55;  ///< [rad] arm cylinder, linkage angle at joint angle 0 ([A])
  double tool_cyl_a_m = 0.2;  ///< [m] tool cylinder, joint axis to the base pin ([A] lever arm 0.05-0.19 m)
  double tool_cyl_c_m = 0.7;  ///< [m] tool cylinder, joint axis to the rod pin ([A])
  double tool_cyl_gamma0_rad = 1.6;  ///< [rad] tool cylinder, linkage angle at joint angle 0 ([A])
  double boom_bore_m = 0.125;  ///< [m] boom cylinder bore ([D] physics.md 3.3 sizing: 110-125 mm for 61 kN m at 200 bar)
  double boom_rod_m = 0.07;  ///< [m] boom cylinder rod diameter ([A])
  double arm_bore_m = 0.125;  ///< [m] arm cylinder bore ([A] holds the stretched arm (23 kN m at r = 0.18 m) below 120 bar)
  double arm_rod_m = 0.07;  ///< [m] arm cylinder rod diameter ([A])
  double tool_bore_m = 0.08;  ///< [m] tool cylinder bore ([A])
  double tool_rod_m = 0.045;  ///< [m] tool cylinder rod diameter ([A])
  double slew_motor_displacement_m3prad = 7.96e-06;  ///< [m^3/rad] slew motor displacement (50 cm^3/rev) ([A] physics.md 2.6)
  double slew_gear_ratio = 100.0;  ///< [1] slew gear ratio, motor to slew ring ([A] physics.md 2.6)
  double slew_motor_efficiency = 0.9;  ///< [1] hydro-mechanical efficiency of the slew drive ([A])
  double cylinder_stop_stiffness_npm = 10000000.0;  ///< [N/m] cylinder end stop stiffness beyond the stroke ([S] Chrono hydraulic actuator end damper (physics.md 2.7))
  double cylinder_stop_damping_nspm = 50000.0;  ///< [N s/m] cylinder end stop damping (fades in over the first millimetre) ([A] Chrono uses 5e3 N s/m [S] on a lighter load)
  double slew_stop_stiffness_Nmprad = 10000000.0;  ///< [N m/rad] slew end stop stiffness ([A])
  double slew_stop_damping_Nmsprad = 200000.0;  ///< [N m s/rad] slew end stop damping (fades in over the first milliradian) ([A])
  double cyl_coulomb_N = 1500.0;  ///< [N] Coulomb friction F_c of a cylinder ([A] physics.md 2.8: 0.5-2 % of the maximum force)
  double cyl_stiction_N = 2200.0;  ///< [N] static friction F_s of a cylinder ([A] physics.md 2.8: 1.3-1.6 F_c)
  double cyl_stribeck_speed_mps = 0.01;  ///< [m/s] Stribeck velocity v_s of a cylinder ([A] physics.md 2.8: 5-20 mm/s)
  double cyl_viscous_nspm = 5000.0;  ///< [N s/m] viscous friction sigma_2 of a cylinder ([A] physics.md 2.8: 2e3-2e4 N s/m)
  double cyl_bristle_stiffness_npm = 2000000.0;  ///< [N/m] LuGre bristle stiffness sigma_0 of a cylinder ([A] below physics.md 2.8's 1e7-1e8 N/m: the bristle pole -sigma_0 |v| / g must stay inside RK4's region at 2 kHz up to |v| of about 1 m/s (pre-sliding F_c / sigma_0 = 0.75 mm))
  double cyl_bristle_damping_nspm = 100000.0;  ///< [N s/m] LuGre bristle damping sigma_1 of a cylinder ([A] well below the micro-damping rule's 2 sqrt(sigma_0 m) on these heavy loads)
  double slew_coulomb_Nm = 400.0;  ///< [N m] Coulomb friction of the slew drive ([A])
  double slew_stiction_Nm = 600.0;  ///< [N m] static friction of the slew drive ([A])
  double slew_stribeck_speed_radps = 0.01;  ///< [rad/s] Stribeck velocity of the slew drive ([A])
  double slew_viscous_Nmsprad = 2000.0;  ///< [N m s/rad] viscous friction of the slew drive ([A])
  double slew_bristle_stiffness_Nmprad = 200000.0;  ///< [N m/rad] LuGre bristle stiffness of the slew drive ([A] bristle pole -sigma_0 |w| / g inside RK4's region at 2 kHz up to |w| of about 2 rad/s)
  double slew_bristle_damping_Nmsprad = 20000.0;  ///< [N m s/rad] LuGre bristle damping of the slew drive ([A])
  double initial_slew_rad = -1.5708;  ///< [rad] initial slew angle (-pi/2 = arm to the right, over the verge) ([A] working pose of a verge mower)
  double initial_boom_rad = 0.5;  ///< [rad] initial boom elevation ([A])
  double initial_arm_rad = -1.5;  ///< [rad] initial arm angle relative to the boom ([A])
  double initial_tool_rad = -0.4;  ///< [rad] initial tool angle relative to the arm ([A])
  double initial_rod_pressure_Pa = 2000000.0;  ///< [Pa] initial rod-side (and slew) chamber pressure; the piston side then holds the static load ([A] 20 bar back pressure)
  double oil_bulk_modulus_Pa = 1200000000.0;  ///< [Pa] effective bulk modulus of oil, hoses and cylinder at high pressure ([S] forwarder loader model 1.2 GPa (physics.md 2.10); mobile machines 0.7-1.2 GPa [A])
  double oil_air_pressure_Pa = 500000.0;  ///< [Pa] pressure at which entrained air halves the effective bulk modulus (beta p / (p + this)) ([A] a simple stand-in for the entrained-air law (physics.md 2.4); keeps pressures above zero)
  double tank_pressure_Pa = 100000.0;  ///< [Pa] tank (return) pressure ([S] Chrono 0.1 MPa (physics.md 2.6))
  double pump_displacement_m3prad = 1.59e-05;  ///< [m^3/rad] pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm ([A] physics.md 2.6 (60-120 L/min per function))
  double pump_volumetric_efficiency = 0.95;  ///< [1] volumetric efficiency of the pump ([A])
  double pump_pressure_setpoint_Pa = 20000000.0;  ///< [Pa] setpoint of the pressure-compensated pump (200 bar) ([A] physics.md 2.10: 200-250 bar)
  double pump_regulator_band_Pa = 1000000.0;  ///< [Pa] pressure band over which the pump's compensator goes from full to zero displacement ([A])
  double supply_volume_m3 = 0.002;  ///< [m^3] oil volume of the supply node (pump outlet, lines, valve block) ([A] physics.md 2.6: 1-5 L)
  double supply_leakage_m3psPa = 1e-13;  ///< [m^3/(s Pa)] external leakage of the supply node ([A])
  double relief_pressure_Pa = 22000000.0;  ///< [Pa] cracking pressure of the relief valve (220 bar) ([A] physics.md 2.6 (forwarder 215 bar [S]))
  double relief_conductance_m3psPa = 1.67e-09;  ///< [m^3/(s Pa)] relief valve flow per pressure above cracking (full pump flow at +15 bar) ([D] 2.5e-3 m^3/s / 1.5e6 Pa)
  double motor_nominal_speed_radps = 157.0;  ///< [rad/s] nominal speed of the electric motor driving the pump (1500 rpm) ([A])
  double motor_time_constant_s = 0.15;  ///< [s] first-order lag of the electric motor speed ([A] physics.md 2.6: 50-200 ms)
  double valve_time_constant_s = 0.03;  ///< [s] first-order spool lag of the proportional valves ([A] physics.md 2.2: mobile proportional valves, 5-20 Hz)
  double valve_flow_boom_m3ps = 0.001667;  ///< [m^3/s] nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min) ([A] physics.md 2.3: 60-200 L/min per function)
  double valve_flow_arm_m3ps = 0.001667;  ///< [m^3/s] nominal flow of the arm valve (100 L/min at 35 bar) ([A])
  double valve_flow_tool_m3ps = 0.000667;  ///< [m^3/s] nominal flow of the tool valve (40 L/min at 35 bar) ([A])
  double valve_flow_slew_m3ps = 0.000667;  ///< [m^3/s] nominal flow of the slew valve (40 L/min at 35 bar) ([A])
  double valve_nominal_pressure_Pa = 3500000.0;  ///< [Pa] pressure drop per edge at which the nominal flows are given (35 bar) ([S] Chrono and PATU data sheets (physics.md 2.3))
  double valve_laminar_pressure_Pa = 200000.0;  ///< [Pa] transition pressure of the regularised orifice Q = K x dp / (dp^2 + p_tr^2)^(1/4) ([S] Chrono 2 bar (physics.md 2.3); sets the stiffest pressure pole (physics.md 4.2))
  double valve_leak_opening = 1e-06;  ///< [1] centre leakage of a closed valve as a fraction of full opening, on every edge ([A] physics.md 2.5; a closed-centre spool with load-holding valves leaks little)
  double valve_overlap = 0.05;  ///< [1] spool overlap (dead band) as a fraction of the stroke; the edges open beyond it ([A] closed-centre proportional valves have a few per cent overlap)
  double chamber_dead_volume_m3 = 0.001;  ///< [m^3] dead volume of every chamber incl. its hose (V_A0, V_B0; never 0) ([A] physics.md 2.10: 0.2-0.3 L dead + hoses; physics.md 4.2 keep V_min >= 1 L)
  double cylinder_internal_leakage_m3psPa = 1e-14;  ///< [m^3/(s Pa)] internal (across piston) leakage coefficient ([A] below physics.md 2.5's 1e-13-1e-12 (new seals); 1e-13 lets the stretched boom sink about 10 mrad per minute)
  double cylinder_external_leakage_m3psPa = 1e-15;  ///< [m^3/(s Pa)] external (rod seal) leakage coefficient per chamber ([A])
  /// Derived from the values above by update_derived() (initialize() calls it): not parameters.
  double derived[141] = {};
};
static_assert(sizeof(Params) == 288 * sizeof(double) || 288 == 0);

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

/// The 14 x 14 mass matrix M(q) (row-major) of the rigid-body tree, generalised velocities
/// in state order of the mechanics (floating base: body-frame twist [omega; v]).
void mass_matrix_raw(double t, const double* x, const double* u, const double* p, double* M) noexcept;
/// Rigid-body bias C(q, u): gravity and velocity products, no applied forces (M u_dot = tau - C).
void rigid_bias_raw(double t, const double* x, const double* u, const double* p, double* c) noexcept;
inline constexpr int kNumDof = 14;
/// Wrench [moment; force] the parent exerts on body 'slew' through its joint, in the body's
/// coordinates at its origin, for generalised accelerations ud (gravity and inertia; applied
/// forces of the subtree included).
void slew_wrench_raw(double t, const double* x, const double* u, const double* p, const double* ud,
                      double* w) noexcept;

/// Names, units and descriptions of every signal and parameter, and the entry points.
const ModelInfo& info() noexcept;

}  // namespace vmsim::gen::plant
