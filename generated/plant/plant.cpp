// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/plant/model.py, codegen_in/plant/arm.py, codegen_in/plant/hydraulics.py, codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#include "plant/plant.h"

#include <algorithm>
#include <cmath>

#include "vmsim_lanes.h"

namespace vmsim::gen::plant {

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
    {"joint_slew_rad", "rad", "slew joint angle"},
    {"joint_boom_rad", "rad", "boom joint angle"},
    {"joint_arm_rad", "rad", "arm joint angle"},
    {"joint_tool_rad", "rad", "tool joint angle"},
    {"joint_slew_rate_radps", "rad/s", "slew joint rate"},
    {"joint_boom_rate_radps", "rad/s", "boom joint rate"},
    {"joint_arm_rate_radps", "rad/s", "arm joint rate"},
    {"joint_tool_rate_radps", "rad/s", "tool joint rate"},
    {"pump_motor_speed_radps", "rad/s", "speed of the electric motor driving the pump"},
    {"p_supply_Pa", "Pa", "supply pressure (pump outlet)"},
    {"valve_slew", "1", "slew valve spool position, -1..1"},
    {"p_A_slew_Pa", "Pa", "slew chamber A pressure (piston side / slew left port)"},
    {"p_B_slew_Pa", "Pa", "slew chamber B pressure (rod side / slew right port)"},
    {"valve_boom", "1", "boom valve spool position, -1..1"},
    {"p_A_boom_Pa", "Pa", "boom chamber A pressure (piston side / slew left port)"},
    {"p_B_boom_Pa", "Pa", "boom chamber B pressure (rod side / slew right port)"},
    {"valve_arm", "1", "arm valve spool position, -1..1"},
    {"p_A_arm_Pa", "Pa", "arm chamber A pressure (piston side / slew left port)"},
    {"p_B_arm_Pa", "Pa", "arm chamber B pressure (rod side / slew right port)"},
    {"valve_tool", "1", "tool valve spool position, -1..1"},
    {"p_A_tool_Pa", "Pa", "tool chamber A pressure (piston side / slew left port)"},
    {"p_B_tool_Pa", "Pa", "tool chamber B pressure (rod side / slew right port)"},
    {"boom_bristle_m", "m", "LuGre bristle deflection in the boom cylinder"},
    {"arm_bristle_m", "m", "LuGre bristle deflection in the arm cylinder"},
    {"tool_bristle_m", "m", "LuGre bristle deflection in the tool cylinder"},
    {"slew_bristle_rad", "rad", "LuGre bristle deflection in the slew drive"},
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
    {"pump_motor_speed_cmd_radps", "rad/s", "speed command of the pump's electric motor"},
    {"valve_cmd_slew", "1", "slew valve command, -1..1 (+ extends the cylinder / slews left)"},
    {"valve_cmd_boom", "1", "boom valve command, -1..1 (+ extends the cylinder / slews left)"},
    {"valve_cmd_arm", "1", "arm valve command, -1..1 (+ extends the cylinder / slews left)"},
    {"valve_cmd_tool", "1", "tool valve command, -1..1 (+ extends the cylinder / slews left)"},
    {"tool_force_x_W_N", "N", "external force on the tool tip, world x"},
    {"tool_force_y_W_N", "N", "external force on the tool tip, world y"},
    {"tool_force_z_W_N", "N", "external force on the tool tip, world z"},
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
    {"joint_slew_rad", "rad", "slew joint angle"},
    {"joint_boom_rad", "rad", "boom joint angle"},
    {"joint_arm_rad", "rad", "arm joint angle"},
    {"joint_tool_rad", "rad", "tool joint angle"},
    {"joint_slew_rate_radps", "rad/s", "slew joint rate"},
    {"joint_boom_rate_radps", "rad/s", "boom joint rate"},
    {"joint_arm_rate_radps", "rad/s", "arm joint rate"},
    {"joint_tool_rate_radps", "rad/s", "tool joint rate"},
    {"joint_slew_accel_radps2", "rad/s^2", "slew joint acceleration"},
    {"joint_boom_accel_radps2", "rad/s^2", "boom joint acceleration"},
    {"joint_arm_accel_radps2", "rad/s^2", "arm joint acceleration"},
    {"joint_tool_accel_radps2", "rad/s^2", "tool joint acceleration"},
    {"boom_cyl_position_m", "m", "boom piston position from retracted"},
    {"boom_cyl_velocity_mps", "m/s", "boom piston velocity"},
    {"boom_lever_m", "m", "boom cylinder lever arm dL/dphi"},
    {"arm_cyl_position_m", "m", "arm piston position from retracted"},
    {"arm_cyl_velocity_mps", "m/s", "arm piston velocity"},
    {"arm_lever_m", "m", "arm cylinder lever arm dL/dphi"},
    {"tool_cyl_position_m", "m", "tool piston position from retracted"},
    {"tool_cyl_velocity_mps", "m/s", "tool piston velocity"},
    {"tool_lever_m", "m", "tool cylinder lever arm dL/dphi"},
    {"p_A_slew_Pa", "Pa", "slew chamber A pressure"},
    {"p_B_slew_Pa", "Pa", "slew chamber B pressure"},
    {"Q_A_slew_m3ps", "m^3/s", "slew flow into chamber A"},
    {"Q_B_slew_m3ps", "m^3/s", "slew flow into chamber B"},
    {"valve_slew", "1", "slew valve spool position"},
    {"hydraulic_power_slew_W", "W", "hydraulic power into the slew actuator's ports, p_A Q_A + p_B Q_B"},
    {"slew_actuator_force", "N or N m", "slew: p_A A_A - p_B A_B (N), slew: motor torque (N m)"},
    {"slew_joint_torque_Nm", "N m", "slew: total joint torque of hydraulics, friction and end stops"},
    {"p_A_boom_Pa", "Pa", "boom chamber A pressure"},
    {"p_B_boom_Pa", "Pa", "boom chamber B pressure"},
    {"Q_A_boom_m3ps", "m^3/s", "boom flow into chamber A"},
    {"Q_B_boom_m3ps", "m^3/s", "boom flow into chamber B"},
    {"valve_boom", "1", "boom valve spool position"},
    {"hydraulic_power_boom_W", "W", "hydraulic power into the boom actuator's ports, p_A Q_A + p_B Q_B"},
    {"boom_actuator_force", "N or N m", "boom: p_A A_A - p_B A_B (N), slew: motor torque (N m)"},
    {"boom_joint_torque_Nm", "N m", "boom: total joint torque of hydraulics, friction and end stops"},
    {"p_A_arm_Pa", "Pa", "arm chamber A pressure"},
    {"p_B_arm_Pa", "Pa", "arm chamber B pressure"},
    {"Q_A_arm_m3ps", "m^3/s", "arm flow into chamber A"},
    {"Q_B_arm_m3ps", "m^3/s", "arm flow into chamber B"},
    {"valve_arm", "1", "arm valve spool position"},
    {"hydraulic_power_arm_W", "W", "hydraulic power into the arm actuator's ports, p_A Q_A + p_B Q_B"},
    {"arm_actuator_force", "N or N m", "arm: p_A A_A - p_B A_B (N), slew: motor torque (N m)"},
    {"arm_joint_torque_Nm", "N m", "arm: total joint torque of hydraulics, friction and end stops"},
    {"p_A_tool_Pa", "Pa", "tool chamber A pressure"},
    {"p_B_tool_Pa", "Pa", "tool chamber B pressure"},
    {"Q_A_tool_m3ps", "m^3/s", "tool flow into chamber A"},
    {"Q_B_tool_m3ps", "m^3/s", "tool flow into chamber B"},
    {"valve_tool", "1", "tool valve spool position"},
    {"hydraulic_power_tool_W", "W", "hydraulic power into the tool actuator's ports, p_A Q_A + p_B Q_B"},
    {"tool_actuator_force", "N or N m", "tool: p_A A_A - p_B A_B (N), slew: motor torque (N m)"},
    {"tool_joint_torque_Nm", "N m", "tool: total joint torque of hydraulics, friction and end stops"},
    {"p_supply_Pa", "Pa", "supply pressure"},
    {"pump_flow_m3ps", "m^3/s", "pump delivery"},
    {"relief_flow_m3ps", "m^3/s", "relief valve flow"},
    {"pump_motor_speed_radps", "rad/s", "speed of the pump's electric motor"},
    {"hydraulic_power_pump_W", "W", "hydraulic power delivered by the pump, p_S Q_pump"},
    {"tool_tip_x_C_m", "m", "tool tip, chassis x (from the chassis centre of gravity)"},
    {"tool_tip_y_C_m", "m", "tool tip, chassis y (from the chassis centre of gravity)"},
    {"tool_tip_z_C_m", "m", "tool tip, chassis z (from the chassis centre of gravity)"},
    {"tool_tip_x_W_m", "m", "tool tip, world x"},
    {"tool_tip_y_W_m", "m", "tool tip, world y"},
    {"tool_tip_z_W_m", "m", "tool tip, world z"},
    {"tool_tip_vx_W_mps", "m/s", "tool tip velocity, world x"},
    {"tool_tip_vy_W_mps", "m/s", "tool tip velocity, world y"},
    {"tool_tip_vz_W_mps", "m/s", "tool tip velocity, world z"},
    {"tool_reach_m", "m", "tool tip distance from the slew axis in the arm plane"},
    {"tool_height_m", "m", "tool tip height above the slew bearing (slew frame z)"},
    {"tool_pitch_rad", "rad", "tool pitch in the arm plane, boom + arm + tool angles"},
    {"base_force_x_C_N", "N", "force of the arm on the chassis at the slew bearing, chassis x"},
    {"base_force_y_C_N", "N", "force of the arm on the chassis at the slew bearing, chassis y"},
    {"base_force_z_C_N", "N", "force of the arm on the chassis at the slew bearing, chassis z"},
    {"base_moment_x_C_Nm", "N m", "moment of the arm on the chassis about the slew bearing, chassis x"},
    {"base_moment_y_C_Nm", "N m", "moment of the arm on the chassis about the slew bearing, chassis y"},
    {"base_moment_z_C_Nm", "N m", "moment of the arm on the chassis about the slew bearing, chassis z"},
    {"machine_com_x_W_m", "m", "centre of gravity of the whole machine, world x"},
    {"machine_com_y_W_m", "m", "centre of gravity of the whole machine, world y"},
    {"machine_com_z_W_m", "m", "centre of gravity of the whole machine, world z"},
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
    {"slew_mass_kg", "kg", "slew column (turret) mass", "[A] physics.md 3.3 proposed arm", 400.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_com_height_m", "m", "slew column centre of mass above the slew bearing", "[A]", 0.5,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"slew_izz_kgm2", "kg m^2", "slew column inertia about its vertical axis", "[A] about 0.5 m r^2 for r = 0.55 m", 60.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_ixx_kgm2", "kg m^2", "slew column inertia about its horizontal axes (at its centre of mass)", "[A]", 50.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_pivot_radius_m", "m", "horizontal distance of the boom pivot from the slew axis", "[A] physics.md 3.3 (pivot about 1 m off-centre)", 1.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"boom_pivot_height_m", "m", "height of the boom pivot above the slew bearing", "[A]", 1.0,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"boom_length_m", "m", "boom, pivot to elbow", "[A] physics.md 3.3", 3.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_mass_kg", "kg", "boom mass (cylinder included)", "[A] physics.md 3.3", 600.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"boom_com_m", "m", "boom centre of mass from its pivot, along the boom", "[D] physics.md 3.3 cylinder sizing (600 kg at 1.6 m)", 1.6,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"boom_inertia_kgm2", "kg m^2", "boom inertia about its centre of mass, transverse", "[D] slender rod m L^2 / 12", 612.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_length_m", "m", "arm (stick), elbow to tool joint", "[A] physics.md 3.3", 3.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_mass_kg", "kg", "arm mass (cylinder included)", "[A] physics.md 3.3", 350.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"arm_com_m", "m", "arm centre of mass from the elbow", "[A] mid-length", 1.5,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"arm_inertia_kgm2", "kg m^2", "arm inertia about its centre of mass, transverse", "[D] slender rod m L^2 / 12", 262.5,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_length_m", "m", "tool link, tool joint to tool tip (the end effector)", "[A] physics.md 3.3", 1.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_mass_kg", "kg", "tool link with the mower head", "[A] physics.md 3.3", 500.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"tool_com_m", "m", "tool centre of mass from the tool joint", "[A] head-heavy", 0.7,
     -kInfinity, kInfinity, true, true},  // (-inf, inf)
    {"tool_inertia_kgm2", "kg m^2", "tool inertia about its centre of mass, all axes", "[A]", 60.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"segment_axial_inertia_kgm2", "kg m^2", "inertia of boom, arm and tool about their own long axes", "[A] small", 5.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_min_rad", "rad", "slew end stop, to the right", "[A] hose-limited slew ring", -2.8,
     -6.2832, 6.2832, false, false},  // [-6.2832, 6.2832]
    {"slew_max_rad", "rad", "slew end stop, to the left", "[A]", 2.8,
     -6.2832, 6.2832, false, false},  // [-6.2832, 6.2832]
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
    {"slew_motor_efficiency", "1", "hydro-mechanical efficiency of the slew drive", "[A]", 0.9,
     0.0, 1.0, true, false},  // (0, 1]
    {"cylinder_stop_stiffness_npm", "N/m", "cylinder end stop stiffness beyond the stroke", "[S] Chrono hydraulic actuator end damper (physics.md 2.7)", 10000000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cylinder_stop_damping_nspm", "N s/m", "cylinder end stop damping (fades in over the first millimetre)", "[A] Chrono uses 5e3 N s/m [S] on a lighter load", 50000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_stop_stiffness_Nmprad", "N m/rad", "slew end stop stiffness", "[A]", 10000000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_stop_damping_Nmsprad", "N m s/rad", "slew end stop damping (fades in over the first milliradian)", "[A]", 200000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"cyl_coulomb_N", "N", "Coulomb friction F_c of a cylinder", "[A] physics.md 2.8: 0.5-2 % of the maximum force", 1500.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cyl_stiction_N", "N", "static friction F_s of a cylinder", "[A] physics.md 2.8: 1.3-1.6 F_c", 2200.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cyl_stribeck_speed_mps", "m/s", "Stribeck velocity v_s of a cylinder", "[A] physics.md 2.8: 5-20 mm/s", 0.01,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cyl_viscous_nspm", "N s/m", "viscous friction sigma_2 of a cylinder", "[A] physics.md 2.8: 2e3-2e4 N s/m", 5000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"cyl_bristle_stiffness_npm", "N/m", "LuGre bristle stiffness sigma_0 of a cylinder", "[A] below physics.md 2.8's 1e7-1e8 N/m: the bristle pole -sigma_0 |v| / g must stay inside RK4's region at 2 kHz up to |v| of about 1 m/s (pre-sliding F_c / sigma_0 = 0.75 mm)", 2000000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"cyl_bristle_damping_nspm", "N s/m", "LuGre bristle damping sigma_1 of a cylinder", "[A] well below the micro-damping rule's 2 sqrt(sigma_0 m) on these heavy loads", 100000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_coulomb_Nm", "N m", "Coulomb friction of the slew drive", "[A]", 400.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_stiction_Nm", "N m", "static friction of the slew drive", "[A]", 600.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_stribeck_speed_radps", "rad/s", "Stribeck velocity of the slew drive", "[A]", 0.01,
     0.0, kInfinity, true, true},  // (0, inf)
    {"slew_viscous_Nmsprad", "N m s/rad", "viscous friction of the slew drive", "[A]", 2000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_bristle_stiffness_Nmprad", "N m/rad", "LuGre bristle stiffness of the slew drive", "[A] bristle pole -sigma_0 |w| / g inside RK4's region at 2 kHz up to |w| of about 2 rad/s", 200000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"slew_bristle_damping_Nmsprad", "N m s/rad", "LuGre bristle damping of the slew drive", "[A]", 20000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"initial_slew_rad", "rad", "initial slew angle (-pi/2 = arm to the right, over the verge)", "[A] working pose of a verge mower", -1.5708,
     -6.2832, 6.2832, false, false},  // [-6.2832, 6.2832]
    {"initial_boom_rad", "rad", "initial boom elevation", "[A]", 0.5,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"initial_arm_rad", "rad", "initial arm angle relative to the boom", "[A]", -1.5,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"initial_tool_rad", "rad", "initial tool angle relative to the arm", "[A]", -0.4,
     -3.1416, 3.1416, false, false},  // [-3.1416, 3.1416]
    {"initial_rod_pressure_Pa", "Pa", "initial rod-side (and slew) chamber pressure; the piston side then holds the static load", "[A] 20 bar back pressure", 2000000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"oil_bulk_modulus_Pa", "Pa", "effective bulk modulus of oil, hoses and cylinder at high pressure", "[S] forwarder loader model 1.2 GPa (physics.md 2.10); mobile machines 0.7-1.2 GPa [A]", 1200000000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"oil_air_pressure_Pa", "Pa", "pressure at which entrained air halves the effective bulk modulus (beta p / (p + this))", "[A] a simple stand-in for the entrained-air law (physics.md 2.4); keeps pressures above zero", 500000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"tank_pressure_Pa", "Pa", "tank (return) pressure", "[S] Chrono 0.1 MPa (physics.md 2.6)", 100000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"pump_displacement_m3prad", "m^3/rad", "pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm", "[A] physics.md 2.6 (60-120 L/min per function)", 1.59e-05,
     0.0, kInfinity, true, true},  // (0, inf)
    {"pump_volumetric_efficiency", "1", "volumetric efficiency of the pump", "[A]", 0.95,
     0.0, 1.0, true, false},  // (0, 1]
    {"pump_pressure_setpoint_Pa", "Pa", "setpoint of the pressure-compensated pump (200 bar)", "[A] physics.md 2.10: 200-250 bar", 20000000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"pump_regulator_band_Pa", "Pa", "pressure band over which the pump's compensator goes from full to zero displacement", "[A]", 1000000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"supply_volume_m3", "m^3", "oil volume of the supply node (pump outlet, lines, valve block)", "[A] physics.md 2.6: 1-5 L", 0.002,
     0.0, kInfinity, true, true},  // (0, inf)
    {"supply_leakage_m3psPa", "m^3/(s Pa)", "external leakage of the supply node", "[A]", 1e-13,
     0.0, kInfinity, false, true},  // [0, inf)
    {"relief_pressure_Pa", "Pa", "cracking pressure of the relief valve (220 bar)", "[A] physics.md 2.6 (forwarder 215 bar [S])", 22000000.0,
     0.0, kInfinity, false, true},  // [0, inf)
    {"relief_conductance_m3psPa", "m^3/(s Pa)", "relief valve flow per pressure above cracking (full pump flow at +15 bar)", "[D] 2.5e-3 m^3/s / 1.5e6 Pa", 1.67e-09,
     0.0, kInfinity, false, true},  // [0, inf)
    {"motor_nominal_speed_radps", "rad/s", "nominal speed of the electric motor driving the pump (1500 rpm)", "[A]", 157.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"motor_time_constant_s", "s", "first-order lag of the electric motor speed", "[A] physics.md 2.6: 50-200 ms", 0.15,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_time_constant_s", "s", "first-order spool lag of the proportional valves", "[A] physics.md 2.2: mobile proportional valves, 5-20 Hz", 0.03,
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
    {"valve_laminar_pressure_Pa", "Pa", "transition pressure of the regularised orifice Q = K x dp / (dp^2 + p_tr^2)^(1/4)", "[S] Chrono 2 bar (physics.md 2.3); sets the stiffest pressure pole (physics.md 4.2)", 200000.0,
     0.0, kInfinity, true, true},  // (0, inf)
    {"valve_leak_opening", "1", "centre leakage of a closed valve as a fraction of full opening, on every edge", "[A] physics.md 2.5; a closed-centre spool with load-holding valves leaks little", 1e-06,
     0.0, 1.0, false, false},  // [0, 1]
    {"valve_overlap", "1", "spool overlap (dead band) as a fraction of the stroke; the edges open beyond it", "[A] closed-centre proportional valves have a few per cent overlap", 0.05,
     0.0, 1.0, false, true},  // [0, 1)
    {"chamber_dead_volume_m3", "m^3", "dead volume of every chamber incl. its hose (V_A0, V_B0; never 0)", "[A] physics.md 2.10: 0.2-0.3 L dead + hoses; physics.md 4.2 keep V_min >= 1 L", 0.001,
     0.0, kInfinity, true, true},  // (0, inf)
    {"cylinder_internal_leakage_m3psPa", "m^3/(s Pa)", "internal (across piston) leakage coefficient", "[A] below physics.md 2.5's 1e-13-1e-12 (new seals); 1e-13 lets the stretched boom sink about 10 mrad per minute", 1e-14,
     0.0, kInfinity, false, true},  // [0, inf)
    {"cylinder_external_leakage_m3psPa", "m^3/(s Pa)", "external (rod seal) leakage coefficient per chamber", "[A]", 1e-15,
     0.0, kInfinity, false, true},  // [0, inf)
};

constexpr double kDefaultInputs[] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 157.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

}  // namespace

void update_derived_raw(double* p) noexcept {
  (void)p;
  const double cog_to_front_axle_m = p[8];
  const double slew_bearing_x_m = p[53];
  const double wheelbase_m = p[7];
  const double cse0 = cog_to_front_axle_m - wheelbase_m;
  const double cse1 = -cse0;
  const double chassis_mass_kg = p[3];
  const double cse2 = (1.0/wheelbase_m);
  const double cse3 = chassis_mass_kg*cse2;
  const double slew_mass_kg = p[56];
  const double boom_mass_kg = p[63];
  const double arm_mass_kg = p[67];
  const double tool_mass_kg = p[71];
  const double cse4 = arm_mass_kg + tool_mass_kg;
  const double cse5 = boom_mass_kg + cse4;
  const double cse6 = cse5 + slew_mass_kg;
  const double cse7 = cse2*cse6;
  const double cse8 = cse1*cse3 + cse7*(-cog_to_front_axle_m + slew_bearing_x_m + wheelbase_m);
  const double gravity_mps2 = p[0];
  const double cse9 = (0.5)*gravity_mps2;
  const double front_axle_mass_kg = p[12];
  const double cse10 = cse9*(cse8 + front_axle_mass_kg);
  const double cse11 = cog_to_front_axle_m*cse3 + cse7*(cog_to_front_axle_m - slew_bearing_x_m);
  const double rear_axle_mass_kg = p[13];
  const double cse12 = cse9*(cse11 + rear_axle_mass_kg);
  const double spring_rate_front_npm = p[20];
  const double cse13 = cse8*gravity_mps2;
  const double spring_rate_quadratic_npm2 = p[22];
  const double cse14 = 2.0*spring_rate_quadratic_npm2;
  const double spring_rate_rear_npm = p[21];
  const double cse15 = cse11*gravity_mps2;
  const double cog_height_m = p[9];
  const double roll_centre_height_front_m = p[10];
  const double cse16 = cog_height_m - roll_centre_height_front_m;
  const double roll_centre_height_rear_m = p[11];
  const double cse17 = cog_height_m - roll_centre_height_rear_m;
  const double tire_radius_m = p[30];
  const double cse18 = -tire_radius_m;
  const double tire_vertical_stiffness_npm = p[32];
  const double cse19 = (1.0/tire_vertical_stiffness_npm);
  const double cse20 = cse10*cse19 + cse18 + roll_centre_height_front_m;
  const double cse21 = -cse20;
  const double cse22 = cse12*cse19 + cse18 + roll_centre_height_rear_m;
  const double cse23 = -cse22;
  const double boom_min_rad = p[77];
  const double boom_cyl_gamma0_rad = p[85];
  const double cse24 = std::sin(boom_cyl_gamma0_rad);
  const double cse25 = std::cos(boom_cyl_gamma0_rad);
  const double boom_cyl_a_m = p[83];
  const double boom_cyl_c_m = p[84];
  const double cse26 = boom_cyl_a_m*boom_cyl_c_m;
  const double cse27 = 2.0*cse26;
  const double cse28 = (boom_cyl_a_m*boom_cyl_a_m) + (boom_cyl_c_m*boom_cyl_c_m);
  const double cse29 = std::sqrt(-cse27*(-cse24*std::sin(boom_min_rad) + cse25*std::cos(boom_min_rad)) + cse28);
  const double boom_max_rad = p[78];
  const double cse30 = std::sqrt(-cse27*(-cse24*std::sin(boom_max_rad) + cse25*std::cos(boom_max_rad)) + cse28);
  const double cse31 = -cse29;
  const double cse32 = cse30 + cse31;
  const double boom_bore_m = p[92];
  const double cse33 = (boom_bore_m*boom_bore_m);
  const double cse34 = M_PI_4;
  const double boom_rod_m = p[93];
  const double cse35 = -(boom_rod_m*boom_rod_m) + cse33;
  const double arm_min_rad = p[79];
  const double arm_cyl_gamma0_rad = p[88];
  const double cse36 = std::sin(arm_cyl_gamma0_rad);
  const double cse37 = std::cos(arm_cyl_gamma0_rad);
  const double arm_cyl_a_m = p[86];
  const double arm_cyl_c_m = p[87];
  const double cse38 = arm_cyl_a_m*arm_cyl_c_m;
  const double cse39 = 2.0*cse38;
  const double cse40 = (arm_cyl_a_m*arm_cyl_a_m) + (arm_cyl_c_m*arm_cyl_c_m);
  const double cse41 = std::sqrt(-cse39*(-cse36*std::sin(arm_min_rad) + cse37*std::cos(arm_min_rad)) + cse40);
  const double arm_max_rad = p[80];
  const double cse42 = std::sqrt(-cse39*(-cse36*std::sin(arm_max_rad) + cse37*std::cos(arm_max_rad)) + cse40);
  const double cse43 = -cse41;
  const double cse44 = cse42 + cse43;
  const double arm_bore_m = p[94];
  const double cse45 = (arm_bore_m*arm_bore_m);
  const double arm_rod_m = p[95];
  const double cse46 = -(arm_rod_m*arm_rod_m) + cse45;
  const double tool_min_rad = p[81];
  const double tool_cyl_gamma0_rad = p[91];
  const double cse47 = std::sin(tool_cyl_gamma0_rad);
  const double cse48 = std::cos(tool_cyl_gamma0_rad);
  const double tool_cyl_a_m = p[89];
  const double tool_cyl_c_m = p[90];
  const double cse49 = tool_cyl_a_m*tool_cyl_c_m;
  const double cse50 = 2.0*cse49;
  const double cse51 = (tool_cyl_a_m*tool_cyl_a_m) + (tool_cyl_c_m*tool_cyl_c_m);
  const double cse52 = std::sqrt(-cse50*(-cse47*std::sin(tool_min_rad) + cse48*std::cos(tool_min_rad)) + cse51);
  const double tool_max_rad = p[82];
  const double cse53 = std::sqrt(-cse50*(-cse47*std::sin(tool_max_rad) + cse48*std::cos(tool_max_rad)) + cse51);
  const double cse54 = -cse52;
  const double cse55 = cse53 + cse54;
  const double tool_bore_m = p[96];
  const double cse56 = (tool_bore_m*tool_bore_m);
  const double tool_rod_m = p[97];
  const double cse57 = cse56 - (tool_rod_m*tool_rod_m);
  const double valve_flow_slew_m3ps = p[139];
  const double valve_nominal_pressure_Pa = p[140];
  const double cse58 = (1.0/std::sqrt(valve_nominal_pressure_Pa));
  const double valve_flow_boom_m3ps = p[136];
  const double valve_flow_arm_m3ps = p[137];
  const double valve_flow_tool_m3ps = p[138];
  const double slew_gear_ratio = p[99];
  const double slew_motor_displacement_m3prad = p[98];
  const double cse59 = slew_gear_ratio*slew_motor_displacement_m3prad;
  const double pump_pressure_setpoint_Pa = p[127];
  const double pump_regulator_band_Pa = p[128];
  const double pump_displacement_m3prad = p[125];
  const double pump_volumetric_efficiency = p[126];
  const double slew_motor_efficiency = p[100];
  const double tool_com_m = p[72];
  const double cse60 = tool_com_m*tool_mass_kg;
  const double arm_length_m = p[66];
  const double tool_inertia_kgm2 = p[73];
  const double cse61 = (tool_com_m*tool_com_m)*tool_mass_kg + tool_inertia_kgm2;
  const double cse62 = (arm_length_m*arm_length_m)*tool_mass_kg;
  const double arm_com_m = p[68];
  const double boom_length_m = p[62];
  const double arm_inertia_kgm2 = p[69];
  const double cse63 = (arm_com_m*arm_com_m)*arm_mass_kg + arm_inertia_kgm2;
  const double cse64 = (boom_length_m*boom_length_m)*cse4;
  const double boom_com_m = p[64];
  const double boom_pivot_radius_m = p[60];
  const double cse65 = boom_pivot_radius_m*cse5;
  const double boom_pivot_height_m = p[61];
  const double boom_inertia_kgm2 = p[65];
  const double cse66 = (boom_com_m*boom_com_m)*boom_mass_kg + boom_inertia_kgm2;
  const double cse67 = (boom_pivot_radius_m*boom_pivot_radius_m);
  const double cse68 = (boom_pivot_height_m*boom_pivot_height_m);
  const double cse69 = cse67 + cse68;
  const double cse70 = -cse5*cse69;
  const double cse71 = cse6*slew_bearing_x_m;
  const double slew_bearing_y_m = p[54];
  const double cse72 = cse6*slew_bearing_y_m;
  const double slew_bearing_z_m = p[55];
  const double slew_com_height_m = p[57];
  const double cse73 = slew_com_height_m*slew_mass_kg;
  const double slew_ixx_kgm2 = p[59];
  const double cse74 = (slew_bearing_x_m*slew_bearing_x_m);
  const double cse75 = (slew_bearing_y_m*slew_bearing_y_m);
  const double cse76 = (slew_bearing_z_m*slew_bearing_z_m);
  const double cse77 = cse74 + cse75 + cse76;
  const double cse78 = -cse6*cse77;
  const double slew_izz_kgm2 = p[58];
  const double cse79 = cse23*rear_axle_mass_kg;
  const double axle_ixx_kgm2 = p[14];
  const double cse80 = axle_ixx_kgm2 + (cse22*cse22)*rear_axle_mass_kg;
  const double axle_iyy_kgm2 = p[15];
  const double cse81 = cse0*rear_axle_mass_kg;
  const double cse82 = (cse0*cse0);
  const double cse83 = cse21*front_axle_mass_kg;
  const double cse84 = axle_ixx_kgm2 + (cse20*cse20)*front_axle_mass_kg;
  const double cse85 = cog_to_front_axle_m*front_axle_mass_kg;
  const double cse86 = (cog_to_front_axle_m*cog_to_front_axle_m);
  const double road_grade_rad = p[1];
  const double road_bank_rad = p[2];
  const double cse87 = gravity_mps2*std::cos(road_grade_rad);
  const double tire_rolling_radius_m = p[31];
  const double slip_speed_threshold_mps = p[44];
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_standstill_speed_mps = p[39];
  const double brake_presliding_angle_rad = p[46];
  const double tire_rolling_resistance = p[43];
  const double wheel_spin_inertia_kgm2 = p[45];
  const double valve_laminar_pressure_Pa = p[141];
  const double valve_leak_opening = p[142];
  const double valve_overlap = p[143];
  const double cse88 = chassis_mass_kg + cse6 + front_axle_mass_kg + rear_axle_mass_kg;
  const double cse89 = cse81 + cse85;
  const double steering_ratio = p[49];
  const double steering_time_constant_s = p[50];
  const double motor_time_constant_s = p[134];
  const double oil_bulk_modulus_Pa = p[122];
  const double supply_volume_m3 = p[129];
  const double valve_time_constant_s = p[135];
  p[147] = cse8*cse9;  // derived0
  p[148] = cse10;  // derived1
  p[149] = cse11*cse9;  // derived2
  p[150] = cse12;  // derived3
  p[151] = cse13/(spring_rate_front_npm + std::sqrt(cse13*cse14 + (spring_rate_front_npm*spring_rate_front_npm)));  // derived4
  p[152] = cse15/(spring_rate_rear_npm + std::sqrt(cse14*cse15 + (spring_rate_rear_npm*spring_rate_rear_npm)));  // derived5
  p[153] = -cse16;  // derived6
  p[154] = cse16;  // derived7
  p[155] = -cse17;  // derived8
  p[156] = cse0;  // derived9
  p[157] = cse17;  // derived10
  p[158] = cse1;  // derived11
  p[159] = cse21;  // derived12
  p[160] = cse23;  // derived13
  p[161] = cse29;  // derived14
  p[162] = cse32;  // derived15
  p[163] = cse25;  // derived16
  p[164] = cse24;  // derived17
  p[165] = cse26;  // derived18
  p[166] = cse28;  // derived19
  p[167] = cse31;  // derived20
  p[168] = cse33*cse34;  // derived21
  p[169] = cse34*cse35;  // derived22
  p[170] = cse41;  // derived23
  p[171] = cse44;  // derived24
  p[172] = cse37;  // derived25
  p[173] = cse36;  // derived26
  p[174] = cse38;  // derived27
  p[175] = cse40;  // derived28
  p[176] = cse43;  // derived29
  p[177] = cse34*cse45;  // derived30
  p[178] = cse34*cse46;  // derived31
  p[179] = cse52;  // derived32
  p[180] = cse55;  // derived33
  p[181] = cse48;  // derived34
  p[182] = cse47;  // derived35
  p[183] = cse49;  // derived36
  p[184] = cse51;  // derived37
  p[185] = cse54;  // derived38
  p[186] = cse34*cse56;  // derived39
  p[187] = cse34*cse57;  // derived40
  p[188] = cse58*valve_flow_slew_m3ps;  // derived41
  p[189] = cse58*valve_flow_boom_m3ps;  // derived42
  p[190] = cse58*valve_flow_arm_m3ps;  // derived43
  p[191] = cse58*valve_flow_tool_m3ps;  // derived44
  p[192] = cse33;  // derived45
  p[193] = cse45;  // derived46
  p[194] = cse56;  // derived47
  p[195] = cse35;  // derived48
  p[196] = cse46;  // derived49
  p[197] = cse57;  // derived50
  p[198] = cse59;  // derived51
  p[199] = pump_pressure_setpoint_Pa + pump_regulator_band_Pa;  // derived52
  p[200] = (1.0/(pump_regulator_band_Pa*pump_regulator_band_Pa));  // derived53
  p[201] = (1.0/pump_regulator_band_Pa);  // derived54
  p[202] = pump_displacement_m3prad*pump_volumetric_efficiency;  // derived55
  p[203] = cse59*slew_motor_efficiency;  // derived56
  p[204] = cse60;  // derived57
  p[205] = arm_length_m*tool_mass_kg;  // derived58
  p[206] = cse61;  // derived59
  p[207] = arm_length_m*cse60;  // derived60
  p[208] = cse61 + cse62;  // derived61
  p[209] = cse62;  // derived62
  p[210] = arm_com_m*arm_mass_kg;  // derived63
  p[211] = boom_length_m*cse4;  // derived64
  p[212] = cse63;  // derived65
  p[213] = cse63 + cse64;  // derived66
  p[214] = cse64;  // derived67
  p[215] = boom_com_m*boom_mass_kg;  // derived68
  p[216] = cse65;  // derived69
  p[217] = boom_pivot_height_m*cse5;  // derived70
  p[218] = cse66;  // derived71
  p[219] = -cse5*cse67 - cse70;  // derived72
  p[220] = -boom_pivot_height_m*cse65;  // derived73
  p[221] = cse5*cse69 + cse66;  // derived74
  p[222] = -cse5*cse68 - cse70;  // derived75
  p[223] = cse71;  // derived76
  p[224] = cse72;  // derived77
  p[225] = cse6*slew_bearing_z_m + cse73;  // derived78
  p[226] = (slew_com_height_m*slew_com_height_m)*slew_mass_kg + slew_ixx_kgm2;  // derived79
  p[227] = cse73;  // derived80
  p[228] = -cse6*cse74 - cse78;  // derived81
  p[229] = -cse71*slew_bearing_y_m;  // derived82
  p[230] = -cse71*slew_bearing_z_m;  // derived83
  p[231] = -cse6*cse75 - cse78;  // derived84
  p[232] = -cse72*slew_bearing_z_m;  // derived85
  p[233] = -cse6*cse76 + cse6*cse77 + slew_izz_kgm2;  // derived86
  p[234] = cse79;  // derived87
  p[235] = cse80;  // derived88
  p[236] = axle_iyy_kgm2 + (cse23*cse23)*rear_axle_mass_kg;  // derived89
  p[237] = cse81;  // derived90
  p[238] = cse82;  // derived91
  p[239] = cse80 - cse82*rear_axle_mass_kg;  // derived92
  p[240] = cse83;  // derived93
  p[241] = cse84;  // derived94
  p[242] = axle_iyy_kgm2 + (cse21*cse21)*front_axle_mass_kg;  // derived95
  p[243] = cse85;  // derived96
  p[244] = cse86;  // derived97
  p[245] = cse84 - cse86*front_axle_mass_kg;  // derived98
  p[246] = gravity_mps2*std::sin(road_grade_rad);  // derived99
  p[247] = cse87*std::cos(road_bank_rad);  // derived100
  p[248] = cse87*std::sin(road_bank_rad);  // derived101
  p[249] = cse22*rear_axle_mass_kg;  // derived102
  p[250] = cse20*front_axle_mass_kg;  // derived103
  p[251] = (tire_rolling_radius_m*tire_rolling_radius_m);  // derived104
  p[252] = (slip_speed_threshold_mps*slip_speed_threshold_mps);  // derived105
  p[253] = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);  // derived106
  p[254] = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);  // derived107
  p[255] = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));  // derived108
  p[256] = (1.0/brake_presliding_angle_rad);  // derived109
  p[257] = tire_rolling_radius_m*tire_rolling_resistance;  // derived110
  p[258] = (1.0/wheel_spin_inertia_kgm2);  // derived111
  p[259] = (valve_laminar_pressure_Pa*valve_laminar_pressure_Pa);  // derived112
  p[260] = valve_leak_opening - 0.5*valve_overlap;  // derived113
  p[261] = cse88;  // derived114
  p[262] = cse89;  // derived115
  p[263] = -cse89;  // derived116
  p[264] = -cse85;  // derived117
  p[265] = cog_to_front_axle_m*cse83;  // derived118
  p[266] = cse1*rear_axle_mass_kg;  // derived119
  p[267] = cse1*cse79;  // derived120
  p[268] = cse0*cse79;  // derived121
  p[269] = -cse66;  // derived122
  p[270] = -cse63;  // derived123
  p[271] = boom_length_m*cse60;  // derived124
  p[272] = -cse61;  // derived125
  p[273] = (1.0/steering_ratio);  // derived126
  p[274] = (1.0/steering_time_constant_s);  // derived127
  p[275] = (1.0/motor_time_constant_s);  // derived128
  p[276] = oil_bulk_modulus_Pa/supply_volume_m3;  // derived129
  p[277] = (1.0/valve_time_constant_s);  // derived130
  p[278] = boom_pivot_height_m + slew_bearing_z_m;  // derived131
  p[279] = (1.0/cse88);  // derived132
  p[280] = -cse44;  // derived133
  p[281] = 1000.0*cse41 - 1000.0*cse42;  // derived134
  p[282] = -cse32;  // derived135
  p[283] = 1000.0*cse29 - 1000.0*cse30;  // derived136
  p[284] = -cse55;  // derived137
  p[285] = 1000.0*cse52 - 1000.0*cse53;  // derived138
  p[286] = (tire_vertical_stiffness_npm*tire_vertical_stiffness_npm);  // derived139
  p[287] = cse19;  // derived140
}

void initial_states_raw(const double* p, double* x) noexcept {
  (void)p;
  (void)x;
  const double cog_height_m = p[9];
  const double initial_slew_rad = p[117];
  const double initial_boom_rad = p[118];
  const double initial_arm_rad = p[119];
  const double initial_tool_rad = p[120];
  const double motor_nominal_speed_radps = p[133];
  const double pump_pressure_setpoint_Pa = p[127];
  const double initial_rod_pressure_Pa = p[121];
  const double arm_mass_kg = p[67];
  const double boom_com_m = p[64];
  const double boom_cyl_a_m = p[83];
  const double boom_cyl_c_m = p[84];
  const double boom_mass_kg = p[63];
  const double boom_rod_m = p[93];
  const double gravity_mps2 = p[0];
  const double tool_mass_kg = p[71];
  const double boom_bore_m = p[92];
  const double cse0 = (boom_bore_m*boom_bore_m);
  const double cse1 = (0.25)*M_PI*initial_rod_pressure_Pa;
  const double boom_cyl_gamma0_rad = p[85];
  const double cse2 = std::sin(boom_cyl_gamma0_rad);
  const double cse3 = std::cos(initial_boom_rad);
  const double cse4 = std::sin(initial_boom_rad);
  const double cse5 = std::cos(boom_cyl_gamma0_rad);
  const double boom_length_m = p[62];
  const double cse6 = boom_length_m*cse3;
  const double arm_com_m = p[68];
  const double cse7 = initial_arm_rad + initial_boom_rad;
  const double cse8 = std::cos(cse7);
  const double cse9 = arm_com_m*cse8;
  const double arm_length_m = p[66];
  const double tool_com_m = p[72];
  const double cse10 = tool_com_m*std::cos(cse7 + initial_tool_rad);
  const double cse11 = arm_length_m*cse8 + cse10;
  const double cse12 = 4.0/M_PI;
  const double arm_cyl_a_m = p[86];
  const double arm_cyl_c_m = p[87];
  const double arm_rod_m = p[95];
  const double arm_bore_m = p[94];
  const double cse13 = (arm_bore_m*arm_bore_m);
  const double arm_cyl_gamma0_rad = p[88];
  const double cse14 = std::sin(arm_cyl_gamma0_rad);
  const double cse15 = std::cos(initial_arm_rad);
  const double cse16 = std::sin(initial_arm_rad);
  const double cse17 = std::cos(arm_cyl_gamma0_rad);
  const double tool_cyl_a_m = p[89];
  const double tool_cyl_c_m = p[90];
  const double tool_rod_m = p[97];
  const double tool_bore_m = p[96];
  const double cse18 = (tool_bore_m*tool_bore_m);
  const double cse19 = std::sin(initial_tool_rad);
  const double tool_cyl_gamma0_rad = p[91];
  const double cse20 = std::cos(tool_cyl_gamma0_rad);
  const double cse21 = std::sin(tool_cyl_gamma0_rad);
  const double cse22 = std::cos(initial_tool_rad);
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
  x[37] = initial_slew_rad;  // joint_slew_rad
  x[38] = initial_boom_rad;  // joint_boom_rad
  x[39] = initial_arm_rad;  // joint_arm_rad
  x[40] = initial_tool_rad;  // joint_tool_rad
  x[41] = 0.0;  // joint_slew_rate_radps
  x[42] = 0.0;  // joint_boom_rate_radps
  x[43] = 0.0;  // joint_arm_rate_radps
  x[44] = 0.0;  // joint_tool_rate_radps
  x[45] = motor_nominal_speed_radps;  // pump_motor_speed_radps
  x[46] = pump_pressure_setpoint_Pa;  // p_supply_Pa
  x[47] = 0.0;  // valve_slew
  x[48] = initial_rod_pressure_Pa;  // p_A_slew_Pa
  x[49] = initial_rod_pressure_Pa;  // p_B_slew_Pa
  x[50] = 0.0;  // valve_boom
  x[51] = cse12*(cse1*(-(boom_rod_m*boom_rod_m) + cse0) + gravity_mps2*std::sqrt((boom_cyl_a_m*boom_cyl_a_m) - 2.0*boom_cyl_a_m*boom_cyl_c_m*(-cse2*cse4 + cse3*cse5) + (boom_cyl_c_m*boom_cyl_c_m))*(arm_mass_kg*(cse6 + cse9) + boom_com_m*boom_mass_kg*cse3 + tool_mass_kg*(cse11 + cse6))/(boom_cyl_a_m*boom_cyl_c_m*(cse2*cse3 + cse4*cse5)))/cse0;  // p_A_boom_Pa
  x[52] = initial_rod_pressure_Pa;  // p_B_boom_Pa
  x[53] = 0.0;  // valve_arm
  x[54] = cse12*(cse1*(-(arm_rod_m*arm_rod_m) + cse13) + gravity_mps2*(arm_mass_kg*cse9 + cse11*tool_mass_kg)*std::sqrt((arm_cyl_a_m*arm_cyl_a_m) - 2.0*arm_cyl_a_m*arm_cyl_c_m*(-cse14*cse16 + cse15*cse17) + (arm_cyl_c_m*arm_cyl_c_m))/(arm_cyl_a_m*arm_cyl_c_m*(cse14*cse15 + cse16*cse17)))/cse13;  // p_A_arm_Pa
  x[55] = initial_rod_pressure_Pa;  // p_B_arm_Pa
  x[56] = 0.0;  // valve_tool
  x[57] = cse12*(cse1*(cse18 - (tool_rod_m*tool_rod_m)) + cse10*gravity_mps2*tool_mass_kg*std::sqrt((tool_cyl_a_m*tool_cyl_a_m) - 2.0*tool_cyl_a_m*tool_cyl_c_m*(-cse19*cse21 + cse20*cse22) + (tool_cyl_c_m*tool_cyl_c_m))/(tool_cyl_a_m*tool_cyl_c_m*(cse19*cse20 + cse21*cse22)))/cse18;  // p_A_tool_Pa
  x[58] = initial_rod_pressure_Pa;  // p_B_tool_Pa
  x[59] = 0.0;  // boom_bristle_m
  x[60] = 0.0;  // arm_bristle_m
  x[61] = 0.0;  // tool_bristle_m
  x[62] = 0.0;  // slew_bristle_rad
}

void derivatives_raw(double t, const double* x, const double* u, const double* p, double* dx) noexcept {
  (void)t;
  (void)u;
  (void)p;
  // sines and cosines of the 10 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[13], x[17], x[37], x[38], x[39], x[40], x[3], x[4], x[5], x[36], 0.0, 0.0};
  alignas(32) double trig_sin[12];
  alignas(32) double trig_cos[12];
  detail::sin_cos<12>(trig_arg, trig_sin, trig_cos);
  const double derived98 = p[245];
  const double c_front_axle_roll = trig_cos[0];
  const double derived93 = p[240];
  const double cse100 = c_front_axle_roll*derived93;
  const double h_front_axle_in_parent_2 = cse100;
  const double derived6 = p[153];
  const double front_axle_heave_m = x[12];
  const double cse20 = derived6 + front_axle_heave_m;
  const double derived97 = p[244];
  const double front_axle_mass_kg = p[12];
  const double cse103 = (cse20*cse20);
  const double cse104 = front_axle_mass_kg*(cse103 + derived97);
  const double cse105 = cse104 + 2.0*cse20*h_front_axle_in_parent_2;
  const double Ibar_front_axle_slider_in_parent_00 = cse105 + derived98;
  const double derived92 = p[239];
  const double c_rear_axle_roll = trig_cos[1];
  const double derived87 = p[234];
  const double cse93 = c_rear_axle_roll*derived87;
  const double h_rear_axle_in_parent_2 = cse93;
  const double derived8 = p[155];
  const double rear_axle_heave_m = x[16];
  const double cse22 = derived8 + rear_axle_heave_m;
  const double derived91 = p[238];
  const double rear_axle_mass_kg = p[13];
  const double cse96 = (cse22*cse22);
  const double cse97 = rear_axle_mass_kg*(cse96 + derived91);
  const double cse98 = 2.0*cse22*h_rear_axle_in_parent_2 + cse97;
  const double Ibar_rear_axle_slider_in_parent_00 = cse98 + derived92;
  const double derived81 = p[228];
  const double joint_slew_rad = x[37];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double cse44 = s_slew*slew_bearing_y_m;
  const double derived69 = p[216];
  const double c_boom = trig_cos[3];
  const double c_arm = trig_cos[4];
  const double derived57 = p[204];
  const double s_tool = trig_sin[5];
  const double cse51 = derived57*s_tool;
  const double h_tool_in_parent_2 = cse51;
  const double s_arm = trig_sin[4];
  const double derived63 = p[210];
  const double derived58 = p[205];
  const double c_tool = trig_cos[5];
  const double cse50 = c_tool*derived57;
  const double h_tool_in_parent_0 = cse50 + derived58;
  const double cse57 = derived63 + h_tool_in_parent_0;
  const double cse60 = c_arm*h_tool_in_parent_2 + cse57*s_arm;
  const double h_arm_in_parent_2 = cse60;
  const double s_boom = trig_sin[3];
  const double derived68 = p[215];
  const double derived64 = p[211];
  const double cse56 = h_tool_in_parent_2*s_arm;
  const double cse58 = c_arm*cse57;
  const double cse59 = -cse56 + cse58;
  const double h_arm_in_parent_0 = cse59 + derived64;
  const double cse68 = derived68 + h_arm_in_parent_0;
  const double cse69 = c_boom*cse68 - h_arm_in_parent_2*s_boom;
  const double h_boom_in_parent_0 = cse69 + derived69;
  const double cse81 = 2.0*h_boom_in_parent_0;
  const double cse82 = cse44*cse81;
  const double slew_bearing_z_m = p[55];
  const double derived80 = p[227];
  const double derived70 = p[217];
  const double cse70 = c_boom*h_arm_in_parent_2 + cse68*s_boom;
  const double h_boom_in_parent_2 = cse70 + derived70;
  const double cse83 = derived80 + h_boom_in_parent_2;
  const double cse84 = 2.0*cse83*slew_bearing_z_m;
  const double c_slew = trig_cos[2];
  const double cse85 = (c_slew*c_slew);
  const double derived72 = p[219];
  const double boom_pivot_height_m = p[61];
  const double cse71 = 2.0*boom_pivot_height_m*cse70;
  const double boom_length_m = p[62];
  const double derived59 = p[206];
  const double derived60 = p[207];
  const double tool_inertia_kgm2 = p[73];
  const double Ibar_tool_in_parent_02 = -c_tool*derived59*s_tool + c_tool*s_tool*tool_inertia_kgm2 - derived60*s_tool;
  const double cse61 = Ibar_tool_in_parent_02*s_arm;
  const double cse52 = (c_tool*c_tool);
  const double cse53 = (s_tool*s_tool);
  const double Ibar_tool_in_parent_00 = cse52*tool_inertia_kgm2 + cse53*derived59;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse62 = Ibar_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse63 = c_arm*cse62 - cse61;
  const double cse64 = Ibar_tool_in_parent_02*c_arm;
  const double derived62 = p[209];
  const double cse54 = c_tool*derived60;
  const double cse55 = 2.0*cse54;
  const double Ibar_tool_in_parent_22 = cse52*derived59 + cse53*tool_inertia_kgm2 + cse55 + derived62;
  const double derived65 = p[212];
  const double cse65 = Ibar_tool_in_parent_22 + derived65;
  const double cse66 = cse64 - cse65*s_arm;
  const double Ibar_arm_in_parent_02 = -boom_length_m*cse60 + c_arm*cse66 + cse63*s_arm;
  const double cse72 = Ibar_arm_in_parent_02*s_boom;
  const double Ibar_arm_in_parent_00 = c_arm*cse63 - cse66*s_arm;
  const double cse73 = Ibar_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse74 = c_boom*cse73 - cse72;
  const double cse75 = Ibar_arm_in_parent_02*c_boom;
  const double derived67 = p[214];
  const double cse67 = 2.0*boom_length_m*cse59;
  const double Ibar_arm_in_parent_22 = c_arm*(c_arm*cse65 + cse61) + cse67 + derived67 + s_arm*(cse62*s_arm + cse64);
  const double derived71 = p[218];
  const double cse76 = Ibar_arm_in_parent_22 + derived71;
  const double cse77 = cse75 - cse76*s_boom;
  const double Ibar_boom_in_parent_00 = c_boom*cse74 + cse71 - cse77*s_boom + derived72;
  const double derived79 = p[226];
  const double cse86 = Ibar_boom_in_parent_00 + derived79;
  const double cse87 = (s_slew*s_slew);
  const double derived61 = p[208];
  const double Ibar_tool_in_parent_11 = cse55 + derived61;
  const double derived66 = p[213];
  const double Ibar_arm_in_parent_11 = Ibar_tool_in_parent_11 + cse67 + derived66;
  const double derived74 = p[221];
  const double boom_pivot_radius_m = p[60];
  const double cse78 = 2.0*boom_pivot_radius_m*cse69;
  const double Ibar_boom_in_parent_11 = Ibar_arm_in_parent_11 + cse71 + cse78 + derived74;
  const double cse88 = Ibar_boom_in_parent_11 + derived79;
  const double Ibar_slew_in_parent_00 = cse82 + cse84 + cse85*cse86 + cse87*cse88 + derived81;
  const double chassis_ixx_kgm2 = p[4];
  const double cog_to_front_axle_m = p[8];
  const double s_front_axle_roll = trig_sin[0];
  const double cse99 = -derived93*s_front_axle_roll;
  const double h_front_axle_in_parent_1 = cse99;
  const double Ibar_front_axle_slider_in_parent_01 = -cog_to_front_axle_m*h_front_axle_in_parent_1;
  const double derived9 = p[156];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse92 = -derived87*s_rear_axle_roll;
  const double h_rear_axle_in_parent_1 = cse92;
  const double Ibar_rear_axle_slider_in_parent_01 = -derived9*h_rear_axle_in_parent_1;
  const double derived82 = p[229];
  const double slew_bearing_x_m = p[53];
  const double cse41 = c_slew*slew_bearing_y_m;
  const double Ibar_slew_in_parent_01 = c_slew*cse86*s_slew - c_slew*cse88*s_slew - cse41*h_boom_in_parent_0 + derived82 - h_boom_in_parent_0*s_slew*slew_bearing_x_m;
  const double axle_izz_kgm2 = p[16];
  const double derived95 = p[242];
  const double cse101 = (s_front_axle_roll*s_front_axle_roll);
  const double cse102 = (c_front_axle_roll*c_front_axle_roll);
  const double Ibar_front_axle_in_parent_11 = axle_izz_kgm2*cse101 + cse102*derived95;
  const double Ibar_front_axle_slider_in_parent_11 = Ibar_front_axle_in_parent_11 + cse105;
  const double derived89 = p[236];
  const double cse94 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse95 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ibar_rear_axle_in_parent_11 = axle_izz_kgm2*cse94 + cse95*derived89;
  const double Ibar_rear_axle_slider_in_parent_11 = Ibar_rear_axle_in_parent_11 + cse98;
  const double derived84 = p[231];
  const double cse43 = c_slew*slew_bearing_x_m;
  const double cse90 = cse43*cse81;
  const double Ibar_slew_in_parent_11 = cse84 + cse85*cse88 + cse86*cse87 + cse90 + derived84;
  const double chassis_iyy_kgm2 = p[5];
  const double derived96 = p[243];
  const double Ibar_front_axle_slider_in_parent_02 = -cog_to_front_axle_m*h_front_axle_in_parent_2 - cse20*derived96;
  const double derived90 = p[237];
  const double Ibar_rear_axle_slider_in_parent_02 = -cse22*derived90 - derived9*h_rear_axle_in_parent_2;
  const double derived83 = p[230];
  const double derived73 = p[220];
  const double Ibar_boom_in_parent_02 = -boom_pivot_height_m*cse69 - boom_pivot_radius_m*cse70 + c_boom*cse77 + cse74*s_boom + derived73;
  const double cse79 = c_slew*h_boom_in_parent_0;
  const double cse89 = Ibar_boom_in_parent_02*c_slew - cse79*slew_bearing_z_m;
  const double Ibar_slew_in_parent_02 = -cse83*slew_bearing_x_m + cse89 + derived83;
  const double Ibar_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived95*s_front_axle_roll;
  const double Ibar_front_axle_slider_in_parent_12 = Ibar_front_axle_in_parent_12 - cse20*h_front_axle_in_parent_1;
  const double Ibar_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived89*s_rear_axle_roll;
  const double Ibar_rear_axle_slider_in_parent_12 = Ibar_rear_axle_in_parent_12 - cse22*h_rear_axle_in_parent_1;
  const double derived85 = p[232];
  const double cse80 = h_boom_in_parent_0*s_slew;
  const double cse91 = Ibar_boom_in_parent_02*s_slew - cse80*slew_bearing_z_m;
  const double Ibar_slew_in_parent_12 = -cse83*slew_bearing_y_m + cse91 + derived85;
  const double Ibar_front_axle_in_parent_22 = axle_izz_kgm2*cse102 + cse101*derived95;
  const double Ibar_front_axle_slider_in_parent_22 = Ibar_front_axle_in_parent_22 - cse103*front_axle_mass_kg + cse104;
  const double Ibar_rear_axle_in_parent_22 = axle_izz_kgm2*cse95 + cse94*derived89;
  const double Ibar_rear_axle_slider_in_parent_22 = Ibar_rear_axle_in_parent_22 - cse96*rear_axle_mass_kg + cse97;
  const double derived75 = p[222];
  const double Ibar_boom_in_parent_22 = c_boom*(c_boom*cse76 + cse72) + cse78 + derived75 + s_boom*(cse73*s_boom + cse75);
  const double derived86 = p[233];
  const double Ibar_slew_in_parent_22 = Ibar_boom_in_parent_22 + cse82 + cse90 + derived86;
  const double chassis_izz_kgm2 = p[6];
  const double h_front_axle_slider_in_parent_2 = cse20*front_axle_mass_kg + h_front_axle_in_parent_2;
  const double h_rear_axle_slider_in_parent_2 = cse22*rear_axle_mass_kg + h_rear_axle_in_parent_2;
  const double derived78 = p[225];
  const double h_slew_in_parent_2 = derived78 + h_boom_in_parent_2;
  const double cse248 = h_front_axle_slider_in_parent_2 + h_rear_axle_slider_in_parent_2 + h_slew_in_parent_2;
  const double derived77 = p[224];
  const double h_slew_in_parent_1 = cse80 + derived77;
  const double cse249 = h_front_axle_in_parent_1 + h_rear_axle_in_parent_1 + h_slew_in_parent_1;
  const double derived114 = p[261];
  const double derived115 = p[262];
  const double derived76 = p[223];
  const double h_slew_in_parent_0 = cse79 + derived76;
  const double derived116 = p[263];
  const double derived117 = p[264];
  const double derived94 = p[241];
  const double derived7 = p[154];
  const double cse21 = derived7 - front_axle_heave_m;
  const double derived118 = p[265];
  const double derived119 = p[266];
  const double derived88 = p[235];
  const double derived10 = p[157];
  const double cse23 = derived10 - rear_axle_heave_m;
  const double derived120 = p[267];
  const double derived121 = p[268];
  const double cse45 = cse43 + cse44;
  const double slew_izz_kgm2 = p[58];
  const double cse250 = Ibar_boom_in_parent_22 + slew_izz_kgm2;
  const double cse251 = -cse70;
  const double cse252 = cse251*s_slew;
  const double derived122 = p[269];
  const double cse46 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double cse47 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse253 = -Ibar_arm_in_parent_11 - cse46*h_arm_in_parent_2 + cse47*cse68 + derived122;
  const double cse254 = c_slew*cse251;
  const double cse42 = -cse41 + s_slew*slew_bearing_x_m;
  const double cse255 = -cse60;
  const double cse256 = c_boom*cse59 + cse255*s_boom;
  const double cse257 = c_boom*cse255 - cse59*s_boom;
  const double cse258 = cse257*s_slew;
  const double derived123 = p[270];
  const double cse259 = boom_length_m*cse56;
  const double cse260 = boom_length_m*cse58;
  const double cse261 = -Ibar_tool_in_parent_11 + cse255*cse46 + cse259 - cse260 + cse47*cse59 + derived123;
  const double cse262 = c_slew*cse257;
  const double cse263 = Ibar_tool_in_parent_11 + derived65;
  const double cse264 = c_arm*cse50 - cse51*s_arm;
  const double cse265 = -c_arm*cse51 - cse50*s_arm;
  const double cse266 = c_boom*cse264 + cse265*s_boom;
  const double cse267 = c_boom*cse265 - cse264*s_boom;
  const double cse268 = cse267*s_slew;
  const double derived125 = p[272];
  const double derived124 = p[271];
  const double cse269 = derived124*s_arm*s_tool;
  const double cse270 = c_arm*c_tool*derived124;
  const double cse271 = cse264*cse47 + cse265*cse46 + cse269 - cse270 - cse54 + derived125;
  const double cse272 = c_slew*cse267;
  const double cse273 = cse54 + derived59;
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived100 = p[247];
  const double derived101 = p[248];
  const double derived99 = p[246];
  const double c_yaw = trig_cos[6];
  const double s_pitch = trig_sin[7];
  const double s_roll = trig_sin[8];
  const double c_roll = trig_cos[8];
  const double s_yaw = trig_sin[6];
  const double cse10 = c_roll*s_yaw;
  const double cse11 = c_yaw*s_pitch*s_roll - cse10;
  const double cse12 = s_roll*s_yaw;
  const double cse13 = c_roll*c_yaw;
  const double cse16 = cse12*s_pitch + cse13;
  const double c_pitch = trig_cos[7];
  const double cse18 = c_pitch*s_roll;
  const double cse110 = cse11*derived99 - cse16*derived101 + cse18*derived100;
  const double cse111 = cse110 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_4 = cse111;
  const double cse14 = cse12 + cse13*s_pitch;
  const double cse17 = -c_yaw*s_roll + cse10*s_pitch;
  const double cse19 = c_pitch*c_roll;
  const double cse112 = cse14*derived99 - cse17*derived101 + cse19*derived100;
  const double a_front_axle_slider_5 = cse112;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse21*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double cse115 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + cse115;
  const double derived103 = p[250];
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
  const double derived104 = p[251];
  const double derived105 = p[252];
  const double derived106 = p[253];
  const double derived107 = p[254];
  const double derived108 = p[255];
  const double derived109 = p[256];
  const double derived110 = p[257];
  const double derived111 = p[258];
  const double derived12 = p[159];
  const double derived13 = p[160];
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
  const double c_road_wheel = trig_cos[9];
  const double s_road_wheel = trig_sin[9];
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
  const double derived11 = p[158];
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
  const detail::v4d tire_t20 = derived104*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived105 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived106*(tire_slip_y*tire_slip_y)*tire_t23 + derived107*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived108*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
  const detail::v4d tire_t28 = tire_long_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_x_mps = (-tire_slip_speed_mps*tire_t24 - tire_t22*tire_t26)/(tire_slip_speed_mps*tire_t28 + tire_t26);  // [m/s]
  const detail::v4d tire_t29 = tire_defl_y_m*tire_lat_stiffness_npm;
  const detail::v4d tire_t30 = tire_cornering_stiffness_per_load*tire_t25;
  const detail::v4d tire_t31 = tire_lat_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_y_mps = (-tire_contact_vy_mps*tire_t30 - tire_slip_speed_mps*tire_t29)/(tire_slip_speed_mps*tire_t31 + tire_t30);  // [m/s]
  const detail::v4d tire_Fx_N = tire_defl_rate_x_mps*tire_t28 + tire_t24;  // [N] each lane tire force along the wheel heading
  const detail::v4d tire_Fy_N = tire_defl_rate_y_mps*tire_t31 + tire_t29;  // [N] each lane tire force to the wheel's left
  const detail::v4d tire_brake_bristle_rate_radps = -derived109*tire_bristle_rad*detail::v4_sqrt(tire_t19 + (1.0/10000000000.0)) + tire_omega_radps;  // [rad/s]
  const detail::v4d tire_brake_acting_torque_Nm = derived109*tire_brake_Nm*(brake_damping_time_s*tire_brake_bristle_rate_radps + tire_bristle_rad);  // [N m] each lane brake torque (against positive spin)
  const detail::v4d tire_wheel_accel_radps2 = derived111*(-derived110*tire_Fz_N*tire_omega_radps/detail::v4_sqrt(tire_t19 + (1.0/100.0)) - tire_Fx_N*tire_rolling_radius_m - tire_brake_acting_torque_Nm + tire_drive_Nm);  // [rad/s^2]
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
  const double cse225 = derived103*v_front_axle_0;
  const double cse226 = v_front_axle_1*v_front_axle_2;
  const double cse227 = -axle_izz_kgm2*cse226 + cse225*v_front_axle_5 + cse226*derived95 + derived93*v_front_axle_2*v_front_axle_slider_3;
  const double cse228 = -a_front_axle_4*derived103 + cse227 + tire_moment_x_A_fl_Nm + tire_moment_x_A_fr_Nm;
  const double f_front_axle_0 = -cse228;
  const double tire_force_y_A_fl_N = tire_force_y_A_N[0];  // [N]
  const double tire_force_y_A_fr_N = tire_force_y_A_N[1];  // [N]
  const double cse236 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse237 = cse226*derived93 + cse236*v_front_axle_2 - front_axle_mass_kg*v_front_axle_0*v_front_axle_5;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg + cse237 - tire_force_y_A_fl_N - tire_force_y_A_fr_N;
  const double cse116 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - cse116;
  const double tire_force_z_A_fl_N = tire_force_z_A_N[0];  // [N]
  const double tire_force_z_A_fr_N = tire_force_z_A_N[1];  // [N]
  const double cse238 = cse236*v_front_axle_1;
  const double cse239 = derived93*(v_front_axle_1*v_front_axle_1);
  const double cse240 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg - cse238 - cse239 + cse240*derived103 + front_axle_mass_kg*v_front_axle_0*v_front_axle_4 - tire_force_z_A_fl_N - tire_force_z_A_fr_N;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double cse118 = cse110 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_4 = cse118;
  const double a_rear_axle_slider_5 = cse112;
  const double cse121 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + cse121;
  const double derived102 = p[249];
  const double tire_moment_x_A_rl_Nm = tire_moment_x_A_Nm[2];  // [N m]
  const double tire_moment_x_A_rr_Nm = tire_moment_x_A_Nm[3];  // [N m]
  const double cse208 = derived102*v_rear_axle_0;
  const double cse209 = v_rear_axle_1*v_rear_axle_2;
  const double cse210 = -axle_izz_kgm2*cse209 + cse208*v_rear_axle_5 + cse209*derived89 + derived87*v_rear_axle_2*v_rear_axle_slider_3;
  const double cse211 = -a_rear_axle_4*derived102 + cse210 + tire_moment_x_A_rl_Nm + tire_moment_x_A_rr_Nm;
  const double f_rear_axle_0 = -cse211;
  const double tire_force_y_A_rl_N = tire_force_y_A_N[2];  // [N]
  const double tire_force_y_A_rr_N = tire_force_y_A_N[3];  // [N]
  const double cse219 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse220 = cse209*derived87 + cse219*v_rear_axle_2 - rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_5;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse220 - tire_force_y_A_rl_N - tire_force_y_A_rr_N;
  const double cse122 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - cse122;
  const double tire_force_z_A_rl_N = tire_force_z_A_N[2];  // [N]
  const double tire_force_z_A_rr_N = tire_force_z_A_N[3];  // [N]
  const double cse221 = cse219*v_rear_axle_1;
  const double cse222 = derived87*(v_rear_axle_1*v_rear_axle_1);
  const double cse223 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg - cse221 - cse222 + cse223*derived102 + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4 - tire_force_z_A_rl_N - tire_force_z_A_rr_N;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double joint_slew_rate_radps = x[41];
  const double cse39 = c_slew*wy_B_radps;
  const double cse40 = s_slew*wx_B_radps;
  const double v_slew_1 = cse39 - cse40;
  const double cse123 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_0 = cse123;
  const double v_slew_3 = c_slew*vx_B_mps + cse39*slew_bearing_z_m - cse40*slew_bearing_z_m + cse42*wz_B_radps + s_slew*vy_B_mps;
  const double cse106 = derived100*s_pitch;
  const double cse107 = cse15*derived101;
  const double cse125 = c_pitch*c_yaw*derived99 - cse106 - cse107;
  const double cse127 = c_slew*cse110 - cse125*s_slew - joint_slew_rate_radps*v_slew_3;
  const double a_slew_4 = cse127;
  const double joint_boom_rate_radps = x[42];
  const double cse37 = c_slew*wx_B_radps;
  const double cse38 = s_slew*wy_B_radps;
  const double v_slew_0 = cse37 + cse38;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse128 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_0 = a_slew_0*c_boom + cse128;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse129 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_2 = -a_slew_0*s_boom - cse129;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse132 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_0 = a_boom_0*c_arm + a_boom_2*s_arm + cse132;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse133 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_2 = -a_boom_0*s_arm + a_boom_2*c_arm - cse133;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse137 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_0 = a_arm_0*c_tool + a_arm_2*s_tool + cse137;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double arm_length_m = p[66];
  const double v_slew_4 = c_slew*vy_B_mps - cse37*slew_bearing_z_m - cse38*slew_bearing_z_m + cse45*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double v_boom_3 = c_boom*v_slew_3 + cse46*v_slew_1 + s_boom*v_slew_5;
  const double v_boom_5 = c_boom*v_slew_5 + cse47*v_slew_1 - s_boom*v_slew_3;
  const double cse48 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse48*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse48 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse49 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse49 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse142 = derived57*v_tool_4;
  const double cse143 = derived59*v_tool_2;
  const double cse144 = derived57*v_tool_5;
  const double cse145 = derived57*v_tool_1;
  const double tool_mass_kg = p[71];
  const double cse146 = tool_mass_kg*v_tool_5;
  const double cse147 = derived57*v_tool_2;
  const double cse148 = tool_mass_kg*v_tool_4;
  const double cse149 = v_tool_1*(-cse142 - cse143) + v_tool_2*(-cse144 + derived59*v_tool_1) + v_tool_4*(cse145 - cse146) + v_tool_5*(cse147 + cse148);
  const double f_tool_0 = a_tool_0*tool_inertia_kgm2 + cse149;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse138 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_2 = -a_arm_0*s_tool + a_arm_2*c_tool - cse138;
  const double a_boom_4 = -a_slew_0*boom_pivot_height_m + a_slew_4;
  const double a_arm_4 = a_boom_2*boom_length_m + a_boom_4;
  const double a_tool_4 = a_arm_2*arm_length_m + a_arm_4;
  const double tool_length_m = p[70];
  const double R_W_slew_01 = c_slew*cse11 - cse9*s_slew;
  const double R_W_slew_11 = c_slew*cse16 - cse15*s_slew;
  const double R_W_slew_21 = c_slew*cse18 + s_pitch*s_slew;
  const double tool_force_x_W_N = u[14];
  const double tool_force_y_W_N = u[15];
  const double tool_force_z_W_N = u[16];
  const double cse154 = R_W_slew_01*tool_force_x_W_N + R_W_slew_11*tool_force_y_W_N + R_W_slew_21*tool_force_z_W_N;
  const double v_tool_3 = c_tool*v_arm_3 - cse49*s_tool + s_tool*v_arm_5;
  const double cse151 = tool_inertia_kgm2*v_tool_0;
  const double cse155 = -cse144*v_tool_0 + cse147*v_tool_3 - cse151*v_tool_1 + derived59*v_tool_0*v_tool_1;
  const double f_tool_2 = a_tool_2*derived59 + a_tool_4*derived57 - cse154*tool_length_m + cse155;
  const double cse160 = derived63*v_arm_4;
  const double cse161 = derived65*v_arm_2;
  const double cse162 = derived63*v_arm_5;
  const double arm_mass_kg = p[67];
  const double cse163 = arm_mass_kg*v_arm_5;
  const double cse164 = arm_mass_kg*v_arm_4;
  const double cse165 = derived63*v_arm_2;
  const double cse166 = v_arm_1*(-cse160 - cse161) + v_arm_2*(-cse162 + derived65*v_arm_1) + v_arm_4*(-cse163 + derived63*v_arm_1) + v_arm_5*(cse164 + cse165);
  const double f_arm_0 = a_arm_0*segment_axial_inertia_kgm2 + c_tool*f_tool_0 + cse166 - f_tool_2*s_tool;
  const double cse157 = cse146*v_tool_0;
  const double f_tool_4 = a_tool_2*derived57 + a_tool_4*tool_mass_kg - cse154 - cse157 + derived57*v_tool_0*v_tool_1 + tool_mass_kg*v_tool_2*v_tool_3;
  const double cse171 = -cse162*v_arm_0 + cse165*v_arm_3 + derived65*v_arm_0*v_arm_1 - segment_axial_inertia_kgm2*v_arm_0*v_arm_1;
  const double f_arm_2 = a_arm_2*derived65 + a_arm_4*derived63 + arm_length_m*f_tool_4 + c_tool*f_tool_2 + cse171 + f_tool_0*s_tool;
  const double cse176 = derived68*v_boom_4;
  const double cse177 = derived71*v_boom_2;
  const double cse178 = derived68*v_boom_5;
  const double boom_mass_kg = p[63];
  const double cse179 = boom_mass_kg*v_boom_5;
  const double cse180 = boom_mass_kg*v_boom_4;
  const double cse181 = derived68*v_boom_2;
  const double cse182 = v_boom_1*(-cse176 - cse177) + v_boom_2*(-cse178 + derived71*v_boom_1) + v_boom_4*(-cse179 + derived68*v_boom_1) + v_boom_5*(cse180 + cse181);
  const double f_boom_0 = a_boom_0*segment_axial_inertia_kgm2 + c_arm*f_arm_0 + cse182 - f_arm_2*s_arm;
  const double cse173 = arm_mass_kg*v_arm_3;
  const double cse174 = -cse163*v_arm_0 + cse173*v_arm_2 + derived63*v_arm_0*v_arm_1;
  const double f_arm_4 = a_arm_2*derived63 + a_arm_4*arm_mass_kg + cse174 + f_tool_4;
  const double cse187 = -cse178*v_boom_0 + cse181*v_boom_3 + derived71*v_boom_0*v_boom_1 - segment_axial_inertia_kgm2*v_boom_0*v_boom_1;
  const double f_boom_2 = a_boom_2*derived71 + a_boom_4*derived68 + boom_length_m*f_arm_4 + c_arm*f_arm_2 + cse187 + f_arm_0*s_arm;
  const double cse189 = boom_mass_kg*v_boom_3;
  const double cse190 = -cse179*v_boom_0 + cse189*v_boom_2 + derived68*v_boom_0*v_boom_1;
  const double f_boom_4 = a_boom_2*derived68 + a_boom_4*boom_mass_kg + cse190 + f_arm_4;
  const double cse192 = derived79*v_slew_1;
  const double cse193 = derived80*v_slew_3;
  const double cse194 = cse192*v_slew_2 + cse193*v_slew_2 - derived80*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_0 = a_slew_0*derived79 - a_slew_4*derived80 - boom_pivot_height_m*f_boom_4 + c_boom*f_boom_0 - cse194 - f_boom_2*s_boom;
  const double cse124 = -joint_slew_rate_radps*v_slew_0;
  const double a_slew_1 = cse124;
  const double cse126 = c_slew*cse125 + cse110*s_slew + joint_slew_rate_radps*v_slew_4;
  const double a_slew_3 = cse126;
  const double a_slew_5 = cse112;
  const double cse131 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_5 = a_slew_1*cse47 - a_slew_3*s_boom + a_slew_5*c_boom + cse131;
  const double cse130 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_3 = a_slew_1*cse46 + a_slew_3*c_boom + a_slew_5*s_boom + cse130;
  const double cse135 = a_slew_1*boom_length_m;
  const double cse136 = joint_arm_rate_radps*v_arm_3;
  const double a_arm_5 = -a_boom_3*s_arm + a_boom_5*c_arm - c_arm*cse135 - cse136;
  const double cse134 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_3 = a_boom_3*c_arm + a_boom_5*s_arm + cse134 - cse135*s_arm;
  const double cse140 = a_slew_1*arm_length_m;
  const double cse141 = joint_tool_rate_radps*v_tool_3;
  const double a_tool_5 = -a_arm_3*s_tool + a_arm_5*c_tool - c_tool*cse140 - cse141;
  const double R_W_slew_00 = c_slew*cse9 + cse11*s_slew;
  const double R_W_slew_02 = cse14;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double R_W_slew_10 = c_slew*cse15 + cse16*s_slew;
  const double R_W_slew_12 = cse17;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_20 = -c_slew*s_pitch + cse18*s_slew;
  const double R_W_slew_22 = cse19;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double cse150 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse152 = -cse142*v_tool_0 - cse143*v_tool_0 + cse145*v_tool_3 + cse151*v_tool_2;
  const double cse153 = a_slew_1*derived59 - a_tool_5*derived57 + cse150*tool_length_m + cse152;
  const double f_tool_1 = cse153;
  const double cse158 = tool_mass_kg*v_tool_3;
  const double cse159 = cse158*v_tool_1;
  const double f_tool_5 = -a_slew_1*derived57 + a_tool_5*tool_mass_kg - cse150 - cse159 + derived57*v_tool_0*v_tool_2 + tool_mass_kg*v_tool_0*v_tool_4;
  const double cse167 = c_tool*f_tool_5;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double cse139 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_3 = a_arm_3*c_tool + a_arm_5*s_tool + cse139 - cse140*s_tool;
  const double cse156 = cse148*v_tool_2 + derived57*(v_tool_1*v_tool_1) + derived57*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double f_tool_3 = -R_W_tool_00*tool_force_x_W_N - R_W_tool_10*tool_force_y_W_N - R_W_tool_20*tool_force_z_W_N + a_tool_3*tool_mass_kg - cse156;
  const double cse168 = f_tool_3*s_tool;
  const double cse169 = cse160*v_arm_0 + cse161*v_arm_0 - derived63*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse170 = a_arm_5*derived63 - a_slew_1*derived65 + arm_length_m*cse167 + arm_length_m*cse168 + cse169 - f_tool_1;
  const double f_arm_1 = -cse170;
  const double cse175 = cse164*v_arm_0 + cse165*v_arm_0 - cse173*v_arm_1;
  const double f_arm_5 = a_arm_5*arm_mass_kg - a_slew_1*derived63 + cse167 + cse168 + cse175;
  const double cse183 = c_arm*f_arm_5;
  const double cse172 = -arm_mass_kg*v_arm_1*v_arm_5 + cse164*v_arm_2 + derived63*(v_arm_1*v_arm_1) + derived63*(v_arm_2*v_arm_2);
  const double f_arm_3 = a_arm_3*arm_mass_kg + c_tool*f_tool_3 - cse172 - f_tool_5*s_tool;
  const double cse184 = f_arm_3*s_arm;
  const double cse185 = cse176*v_boom_0 + cse177*v_boom_0 - derived68*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse186 = a_boom_5*derived68 - a_slew_1*derived71 + boom_length_m*cse183 + boom_length_m*cse184 + cse185 - f_arm_1;
  const double f_boom_1 = -cse186;
  const double cse188 = -boom_mass_kg*v_boom_1*v_boom_5 + cse180*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double f_boom_3 = a_boom_3*boom_mass_kg + c_arm*f_arm_3 - cse188 - f_arm_5*s_arm;
  const double cse191 = cse180*v_boom_0 + cse181*v_boom_0 - cse189*v_boom_1;
  const double f_boom_5 = a_boom_5*boom_mass_kg - a_slew_1*derived68 + cse183 + cse184 + cse191;
  const double cse195 = derived79*v_slew_0;
  const double cse196 = derived80*v_slew_1;
  const double cse197 = derived80*v_slew_4;
  const double cse198 = cse195*v_slew_2 + cse196*v_slew_5 - cse197*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_1 = a_slew_1*derived79 + a_slew_3*derived80 + cse198 + cse46*f_boom_3 + cse47*f_boom_5 + f_boom_1;
  const double slew_mass_kg = p[56];
  const double cse199 = derived80*v_slew_0;
  const double cse200 = slew_mass_kg*v_slew_4;
  const double cse204 = slew_mass_kg*v_slew_5;
  const double cse205 = cse199*v_slew_2 - cse200*v_slew_2 + cse204*v_slew_1;
  const double f_slew_3 = a_slew_1*derived80 + a_slew_3*slew_mass_kg + c_boom*f_boom_3 + cse205 - f_boom_5*s_boom;
  const double cse201 = slew_mass_kg*v_slew_3;
  const double cse206 = cse196*v_slew_2 + cse201*v_slew_2 - cse204*v_slew_0;
  const double f_slew_4 = -a_slew_0*derived80 + a_slew_4*slew_mass_kg + cse206 + f_boom_4;
  const double cse207 = cse200*v_slew_0 - cse201*v_slew_1 - derived80*(v_slew_0*v_slew_0) - derived80*(v_slew_1*v_slew_1);
  const double f_slew_5 = a_slew_5*slew_mass_kg + c_boom*f_boom_5 + cse207 + f_boom_3*s_boom;
  const double cse113 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_1 = cse113;
  const double cse108 = -cse106 - cse107 + cse9*derived99;
  const double cse109 = cse108 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_3 = cse109;
  const double tire_force_x_A_fl_N = tire_force_x_A_N[0];  // [N]
  const double tire_force_x_A_fr_N = tire_force_x_A_N[1];  // [N]
  const double cse234 = cse225*v_front_axle_2;
  const double cse232 = front_axle_mass_kg*v_front_axle_4;
  const double cse235 = cse232*v_front_axle_2;
  const double f_front_axle_3 = a_front_axle_1*derived93 + a_front_axle_slider_3*front_axle_mass_kg - cse234 - cse235 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5 - tire_force_x_A_fl_N - tire_force_x_A_fr_N;
  const double tire_moment_y_A_fl_Nm = tire_moment_y_A_Nm[0];  // [N m]
  const double tire_moment_y_A_fr_Nm = tire_moment_y_A_Nm[1];  // [N m]
  const double cse229 = v_front_axle_1*v_front_axle_5;
  const double cse230 = v_front_axle_0*v_front_axle_2;
  const double cse231 = -axle_izz_kgm2*cse230 + cse229*derived93 + cse230*derived94 + derived103*v_front_axle_2*v_front_axle_4;
  const double f_front_axle_1 = a_front_axle_1*derived95 + a_front_axle_slider_3*derived93 + cse231 - tire_moment_y_A_fl_Nm - tire_moment_y_A_fr_Nm;
  const double cse114 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_2 = cse114;
  const double tire_moment_z_A_fl_Nm = tire_moment_z_A_Nm[0];  // [N m]
  const double tire_moment_z_A_fr_Nm = tire_moment_z_A_Nm[1];  // [N m]
  const double cse233 = v_front_axle_0*(derived103*v_front_axle_slider_3 - derived94*v_front_axle_1) + v_front_axle_1*(-derived93*v_front_axle_4 + derived95*v_front_axle_0) + v_front_axle_4*(-derived103*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse232 + derived93*v_front_axle_0);
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 + cse233 - tire_moment_z_A_fl_Nm - tire_moment_z_A_fr_Nm;
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse241 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse241;
  const double cse119 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_1 = cse119;
  const double cse117 = cse108 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_3 = cse117;
  const double tire_force_x_A_rl_N = tire_force_x_A_N[2];  // [N]
  const double tire_force_x_A_rr_N = tire_force_x_A_N[3];  // [N]
  const double cse217 = cse208*v_rear_axle_2;
  const double cse215 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse218 = cse215*v_rear_axle_2;
  const double f_rear_axle_3 = a_rear_axle_1*derived87 + a_rear_axle_slider_3*rear_axle_mass_kg - cse217 - cse218 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5 - tire_force_x_A_rl_N - tire_force_x_A_rr_N;
  const double tire_moment_y_A_rl_Nm = tire_moment_y_A_Nm[2];  // [N m]
  const double tire_moment_y_A_rr_Nm = tire_moment_y_A_Nm[3];  // [N m]
  const double cse212 = v_rear_axle_1*v_rear_axle_5;
  const double cse213 = v_rear_axle_0*v_rear_axle_2;
  const double cse214 = -axle_izz_kgm2*cse213 + cse212*derived87 + cse213*derived88 + derived102*v_rear_axle_2*v_rear_axle_4;
  const double f_rear_axle_1 = a_rear_axle_1*derived89 + a_rear_axle_slider_3*derived87 + cse214 - tire_moment_y_A_rl_Nm - tire_moment_y_A_rr_Nm;
  const double cse120 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_2 = cse120;
  const double tire_moment_z_A_rl_Nm = tire_moment_z_A_Nm[2];  // [N m]
  const double tire_moment_z_A_rr_Nm = tire_moment_z_A_Nm[3];  // [N m]
  const double cse216 = v_rear_axle_0*(derived102*v_rear_axle_slider_3 - derived88*v_rear_axle_1) + v_rear_axle_1*(-derived87*v_rear_axle_4 + derived89*v_rear_axle_0) + v_rear_axle_4*(-derived102*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse215 + derived87*v_rear_axle_0);
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 + cse216 - tire_moment_z_A_rl_Nm - tire_moment_z_A_rr_Nm;
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse224 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse224;
  const double cse274 = c_slew*f_slew_3;
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double cse202 = v_slew_0*(-cse192 - cse193) + v_slew_1*(cse195 - cse197) + v_slew_3*(cse199 - cse200) + v_slew_4*(cse196 + cse201);
  const double cse203 = boom_pivot_radius_m*f_boom_4 + c_boom*f_boom_2 + cse202 + f_boom_0*s_boom;
  const double f_slew_2 = cse203;
  const double chassis_mass_kg = p[3];
  const double bump_stop_rate_npm2 = p[27];
  const double damper_compression_degression_spm = p[24];
  const double damper_compression_nspm = p[23];
  const double damper_expansion_degression_spm = p[26];
  const double damper_expansion_nspm = p[25];
  const double derived4 = p[151];
  const double derived5 = p[152];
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
  const double arm_bristle_m = x[60];
  const double derived25 = p[172];
  const double derived26 = p[173];
  const double derived27 = p[174];
  const double derived28 = p[175];
  const double arm_cyl_length_m = std::sqrt(-2.0*derived27*(c_arm*derived25 - derived26*s_arm) + derived28);  // [m] pin-to-pin length
  const double derived29 = p[176];
  const double arm_cyl_position_m = arm_cyl_length_m + derived29;  // [m] piston position from fully retracted
  const double arm_lever_m = derived27*(c_arm*derived26 + derived25*s_arm)/arm_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double arm_cyl_velocity_mps = arm_lever_m*joint_arm_rate_radps;  // [m/s] piston velocity
  const double boom_bristle_m = x[59];
  const double derived16 = p[163];
  const double derived17 = p[164];
  const double derived18 = p[165];
  const double derived19 = p[166];
  const double boom_cyl_length_m = std::sqrt(-2.0*derived18*(c_boom*derived16 - derived17*s_boom) + derived19);  // [m] pin-to-pin length
  const double derived20 = p[167];
  const double boom_cyl_position_m = boom_cyl_length_m + derived20;  // [m] piston position from fully retracted
  const double boom_lever_m = derived18*(c_boom*derived17 + derived16*s_boom)/boom_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double boom_cyl_velocity_mps = boom_lever_m*joint_boom_rate_radps;  // [m/s] piston velocity
  const double cyl_bristle_damping_nspm = p[110];
  const double cyl_bristle_stiffness_npm = p[109];
  const double cyl_coulomb_N = p[105];
  const double cyl_stiction_N = p[106];
  const double cyl_stribeck_speed_mps = p[107];
  const double cyl_viscous_nspm = p[108];
  const double cylinder_stop_damping_nspm = p[102];
  const double cylinder_stop_stiffness_npm = p[101];
  const double derived15 = p[162];
  const double derived21 = p[168];
  const double derived22 = p[169];
  const double derived24 = p[171];
  const double derived30 = p[177];
  const double derived31 = p[178];
  const double derived33 = p[180];
  const double derived39 = p[186];
  const double derived40 = p[187];
  const double derived56 = p[203];
  const double p_A_arm_Pa = x[54];
  const double p_A_boom_Pa = x[51];
  const double p_A_slew_Pa = x[48];
  const double p_A_tool_Pa = x[57];
  const double p_B_arm_Pa = x[55];
  const double p_B_boom_Pa = x[52];
  const double p_B_slew_Pa = x[49];
  const double p_B_tool_Pa = x[58];
  const double slew_bristle_damping_Nmsprad = p[116];
  const double slew_bristle_rad = x[62];
  const double slew_bristle_stiffness_Nmprad = p[115];
  const double slew_coulomb_Nm = p[111];
  const double slew_max_rad = p[76];
  const double slew_min_rad = p[75];
  const double slew_stiction_Nm = p[112];
  const double slew_stop_damping_Nmsprad = p[104];
  const double slew_stop_stiffness_Nmprad = p[103];
  const double slew_stribeck_speed_radps = p[113];
  const double slew_viscous_Nmsprad = p[114];
  const double tool_bristle_m = x[61];
  const double derived38 = p[185];
  const double derived34 = p[181];
  const double derived35 = p[182];
  const double derived36 = p[183];
  const double derived37 = p[184];
  const double tool_cyl_length_m = std::sqrt(-2.0*derived36*(c_tool*derived34 - derived35*s_tool) + derived37);  // [m] pin-to-pin length
  const double tool_cyl_position_m = derived38 + tool_cyl_length_m;  // [m] piston position from fully retracted
  const double tool_lever_m = derived36*(c_tool*derived35 + derived34*s_tool)/tool_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double tool_cyl_velocity_mps = joint_tool_rate_radps*tool_lever_m;  // [m/s] piston velocity
  // lane group joint: slew, boom, arm, tool computed together (detail::v4d)
  const detail::v4d joint_position = {joint_slew_rad, boom_cyl_position_m, arm_cyl_position_m, tool_cyl_position_m};
  const detail::v4d joint_velocity = {joint_slew_rate_radps, boom_cyl_velocity_mps, arm_cyl_velocity_mps, tool_cyl_velocity_mps};
  const detail::v4d joint_stop_low = {slew_min_rad, 0.0, 0.0, 0.0};
  const detail::v4d joint_stop_high = {slew_max_rad, derived15, derived24, derived33};
  const detail::v4d joint_p_A_Pa = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
  const detail::v4d joint_p_B_Pa = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
  const detail::v4d joint_area_A = {derived56, derived21, derived30, derived39};
  const detail::v4d joint_area_B = {derived56, derived22, derived31, derived40};
  const detail::v4d joint_lever = {1.0, boom_lever_m, arm_lever_m, tool_lever_m};
  const detail::v4d joint_bristle = {slew_bristle_rad, boom_bristle_m, arm_bristle_m, tool_bristle_m};
  const detail::v4d joint_friction_0 = {slew_coulomb_Nm, cyl_coulomb_N, cyl_coulomb_N, cyl_coulomb_N};
  const detail::v4d joint_friction_1 = {slew_stiction_Nm, cyl_stiction_N, cyl_stiction_N, cyl_stiction_N};
  const detail::v4d joint_friction_2 = {slew_stribeck_speed_radps, cyl_stribeck_speed_mps, cyl_stribeck_speed_mps, cyl_stribeck_speed_mps};
  const detail::v4d joint_friction_3 = {slew_bristle_stiffness_Nmprad, cyl_bristle_stiffness_npm, cyl_bristle_stiffness_npm, cyl_bristle_stiffness_npm};
  const detail::v4d joint_friction_4 = {slew_bristle_damping_Nmsprad, cyl_bristle_damping_nspm, cyl_bristle_damping_nspm, cyl_bristle_damping_nspm};
  const detail::v4d joint_friction_5 = {slew_viscous_Nmsprad, cyl_viscous_nspm, cyl_viscous_nspm, cyl_viscous_nspm};
  const detail::v4d joint_stop_stiffness = {slew_stop_stiffness_Nmprad, cylinder_stop_stiffness_npm, cylinder_stop_stiffness_npm, cylinder_stop_stiffness_npm};
  const detail::v4d joint_stop_damping = {slew_stop_damping_Nmsprad, cylinder_stop_damping_nspm, cylinder_stop_damping_nspm, cylinder_stop_damping_nspm};
  const detail::v4d joint_actuator_force = joint_area_A*joint_p_A_Pa - joint_area_B*joint_p_B_Pa;  // [N or N m] *: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const detail::v4d joint_t0 = (joint_velocity*joint_velocity);
  const detail::v4d joint_t1 = detail::v4_sqrt(joint_t0 + (1.0/100000000.0));
  const detail::v4d joint_t2 = (-joint_friction_0 + joint_friction_1)*detail::v4_exp(-joint_t0/(joint_friction_2*joint_friction_2));
  const detail::v4d joint_t3 = joint_friction_0 + joint_t2;
  const detail::v4d joint_t4 = joint_bristle*joint_friction_3;
  const detail::v4d joint_bristle_rate = -joint_t1*joint_t4/joint_t3 + joint_velocity;
  const detail::v4d joint_friction = 4.0*joint_bristle_rate*joint_friction_4*joint_t3/(4.0*joint_friction_0 + joint_friction_4*joint_t1 + 4.0*joint_t2) + joint_friction_5*joint_velocity + joint_t4;
  const detail::v4d joint_t5 = -joint_position + joint_stop_low;
  const detail::v4d joint_t6 = detail::v4_sqrt((joint_t5*joint_t5) + (1.0/1000000.0));
  const detail::v4d joint_t7 = joint_position - joint_stop_high;
  const detail::v4d joint_t8 = detail::v4_sqrt((joint_t7*joint_t7) + (1.0/1000000.0));
  const detail::v4d joint_torque_Nm = joint_lever*(joint_actuator_force - joint_friction - joint_stop_damping*joint_velocity*((0.5)*joint_t5/joint_t6 + (0.5)*joint_t7/joint_t8 + 1.0) + joint_stop_stiffness*(-joint_position + (0.5)*joint_stop_high + (0.5)*joint_stop_low + (0.5)*joint_t6 - 0.5*joint_t8));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double slew_joint_torque_Nm = joint_torque_Nm[0];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double boom_joint_torque_Nm = joint_torque_Nm[1];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double arm_joint_torque_Nm = joint_torque_Nm[2];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double tool_joint_torque_Nm = joint_torque_Nm[3];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double cse275 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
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
  const double derived126 = p[273];
  const double derived127 = p[274];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  const double derived128 = p[275];
  const double pump_motor_speed_cmd_radps = u[9];
  const double pump_motor_speed_radps = x[45];
  const double derived129 = p[276];
  const double oil_air_pressure_Pa = p[123];
  const double p_supply_Pa = x[46];
  const double derived53 = p[200];
  const double derived54 = p[201];
  const double derived55 = p[202];
  const double derived52 = p[199];
  const double cse35 = derived52 - p_supply_Pa;
  const double pump_flow_m3ps = derived55*pump_motor_speed_radps*((0.5)*std::sqrt((cse35*cse35)*derived53 + (1.0/10000.0)) - 0.5*std::sqrt(((cse35*derived54 - 1.0)*(cse35*derived54 - 1.0)) + (1.0/10000.0)) + 0.5);  // [m^3/s] pump delivery
  const double relief_conductance_m3psPa = p[132];
  const double relief_pressure_Pa = p[131];
  const double cse36 = (0.5)*p_supply_Pa;
  const double relief_flow_m3ps = relief_conductance_m3psPa*(cse36 - 0.5*relief_pressure_Pa + (0.5)*std::sqrt(((p_supply_Pa - relief_pressure_Pa)*(p_supply_Pa - relief_pressure_Pa)) + 1000000.0));  // [m^3/s] relief valve flow
  const double chamber_dead_volume_m3 = p[144];
  const double cylinder_external_leakage_m3psPa = p[146];
  const double cylinder_internal_leakage_m3psPa = p[145];
  const double derived112 = p[259];
  const double derived113 = p[260];
  const double derived41 = p[188];
  const double derived42 = p[189];
  const double derived43 = p[190];
  const double derived44 = p[191];
  const double oil_bulk_modulus_Pa = p[122];
  const double tank_pressure_Pa = p[124];
  const double derived46 = p[193];
  const double cse27 = M_PI_4;
  const double cse29 = cse27*derived46;
  const double valve_V_A_m3_arm = arm_cyl_position_m*cse29 + chamber_dead_volume_m3;
  const double derived45 = p[192];
  const double cse28 = cse27*derived45;
  const double valve_V_A_m3_boom = boom_cyl_position_m*cse28 + chamber_dead_volume_m3;
  const double derived47 = p[194];
  const double cse30 = cse27*derived47;
  const double valve_V_A_m3_tool = chamber_dead_volume_m3 + cse30*tool_cyl_position_m;
  const double derived49 = p[196];
  const double cse32 = cse27*derived49;
  const double valve_V_B_m3_arm = chamber_dead_volume_m3 + cse32*(-arm_cyl_position_m + derived24);
  const double derived48 = p[195];
  const double cse31 = cse27*derived48;
  const double valve_V_B_m3_boom = chamber_dead_volume_m3 + cse31*(-boom_cyl_position_m + derived15);
  const double derived50 = p[197];
  const double cse33 = cse27*derived50;
  const double valve_V_B_m3_tool = chamber_dead_volume_m3 + cse33*(derived33 - tool_cyl_position_m);
  const double valve_arm = x[53];
  const double valve_boom = x[50];
  const double valve_disp_A_m3ps_arm = arm_cyl_velocity_mps*cse29;
  const double valve_disp_A_m3ps_boom = boom_cyl_velocity_mps*cse28;
  const double derived51 = p[198];
  const double cse34 = derived51*joint_slew_rate_radps;
  const double valve_disp_A_m3ps_slew = cse34;
  const double valve_disp_A_m3ps_tool = cse30*tool_cyl_velocity_mps;
  const double valve_disp_B_m3ps_arm = -arm_cyl_velocity_mps*cse32;
  const double valve_disp_B_m3ps_boom = -boom_cyl_velocity_mps*cse31;
  const double valve_disp_B_m3ps_slew = -cse34;
  const double valve_disp_B_m3ps_tool = -cse33*tool_cyl_velocity_mps;
  const double valve_overlap = p[143];
  const double valve_slew = x[47];
  const double valve_tool = x[56];
  // lane group valve: slew, boom, arm, tool computed together (detail::v4d)
  const detail::v4d valve_spool = {valve_slew, valve_boom, valve_arm, valve_tool};
  const detail::v4d valve_p_A_Pa = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
  const detail::v4d valve_p_B_Pa = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
  const detail::v4d valve_K = {derived41, derived42, derived43, derived44};
  const detail::v4d valve_V_A_m3 = {chamber_dead_volume_m3, valve_V_A_m3_boom, valve_V_A_m3_arm, valve_V_A_m3_tool};
  const detail::v4d valve_V_B_m3 = {chamber_dead_volume_m3, valve_V_B_m3_boom, valve_V_B_m3_arm, valve_V_B_m3_tool};
  const detail::v4d valve_disp_A_m3ps = {valve_disp_A_m3ps_slew, valve_disp_A_m3ps_boom, valve_disp_A_m3ps_arm, valve_disp_A_m3ps_tool};
  const detail::v4d valve_disp_B_m3ps = {valve_disp_B_m3ps_slew, valve_disp_B_m3ps_boom, valve_disp_B_m3ps_arm, valve_disp_B_m3ps_tool};
  const detail::v4d valve_t0 = -valve_p_A_Pa;
  const detail::v4d valve_t1 = p_supply_Pa + valve_t0;
  const detail::v4d valve_t2 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t1*valve_t1))));
  const detail::v4d valve_t3 = (0.5)*valve_spool;
  const detail::v4d valve_t4 = derived113 + valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap + valve_spool)*(-valve_overlap + valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t5 = -tank_pressure_Pa - valve_t0;
  const detail::v4d valve_t6 = derived113 - valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap - valve_spool)*(-valve_overlap - valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t7 = valve_K*valve_t6;
  const detail::v4d valve_Q_A_m3ps = valve_K*valve_t1*valve_t2*valve_t4 - valve_t5*valve_t7/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t5*valve_t5)));  // [m^3/s] *: flow into chamber A
  const detail::v4d valve_t8 = -valve_p_B_Pa;
  const detail::v4d valve_t9 = -tank_pressure_Pa - valve_t8;
  const detail::v4d valve_t10 = valve_K*valve_t4;
  const detail::v4d valve_t11 = p_supply_Pa + valve_t8;
  const detail::v4d valve_t12 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t11*valve_t11))));
  const detail::v4d valve_Q_B_m3ps = valve_K*valve_t11*valve_t12*valve_t6 - valve_t10*valve_t9/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t9*valve_t9)));  // [m^3/s] *: flow into chamber B
  const detail::v4d valve_supply_flow_m3ps = valve_t1*valve_t10*valve_t2 + valve_t11*valve_t12*valve_t7;  // [m^3/s] *: flow from the supply
  const detail::v4d valve_t13 = (0.5)*valve_p_A_Pa + (0.5)*detail::v4_sqrt((valve_p_A_Pa*valve_p_A_Pa) + 1000000.0);
  const detail::v4d valve_t14 = cylinder_internal_leakage_m3psPa*(valve_p_A_Pa + valve_t8);
  const detail::v4d valve_p_A_rate_Paps = oil_bulk_modulus_Pa*valve_t13*(-cylinder_external_leakage_m3psPa*valve_p_A_Pa + valve_Q_A_m3ps - valve_disp_A_m3ps - valve_t14)/(valve_V_A_m3*(oil_air_pressure_Pa + valve_t13));  // [Pa/s]
  const detail::v4d valve_t15 = (0.5)*valve_p_B_Pa + (0.5)*detail::v4_sqrt((valve_p_B_Pa*valve_p_B_Pa) + 1000000.0);
  const detail::v4d valve_p_B_rate_Paps = oil_bulk_modulus_Pa*valve_t15*(-cylinder_external_leakage_m3psPa*valve_p_B_Pa + valve_Q_B_m3ps - valve_disp_B_m3ps + valve_t14)/(valve_V_B_m3*(oil_air_pressure_Pa + valve_t15));  // [Pa/s]
  const double supply_flow_arm_m3ps = valve_supply_flow_m3ps[2];  // [m^3/s] arm: flow from the supply
  const double supply_flow_boom_m3ps = valve_supply_flow_m3ps[1];  // [m^3/s] boom: flow from the supply
  const double supply_flow_slew_m3ps = valve_supply_flow_m3ps[0];  // [m^3/s] slew: flow from the supply
  const double supply_flow_tool_m3ps = valve_supply_flow_m3ps[3];  // [m^3/s] tool: flow from the supply
  const double supply_draw_m3ps = supply_flow_arm_m3ps + supply_flow_boom_m3ps + supply_flow_slew_m3ps + supply_flow_tool_m3ps;  // [m^3/s] flow into the valves from the supply
  const double supply_leakage_m3psPa = p[130];
  const double cse276 = cse36 + (0.5)*std::sqrt((p_supply_Pa*p_supply_Pa) + 1000000.0);
  const double derived130 = p[277];
  const double valve_cmd_slew = u[10];
  const double p_A_rate_slew_Paps = valve_p_A_rate_Paps[0];  // [Pa/s]
  const double p_B_rate_slew_Paps = valve_p_B_rate_Paps[0];  // [Pa/s]
  const double valve_cmd_boom = u[11];
  const double p_A_rate_boom_Paps = valve_p_A_rate_Paps[1];  // [Pa/s]
  const double p_B_rate_boom_Paps = valve_p_B_rate_Paps[1];  // [Pa/s]
  const double valve_cmd_arm = u[12];
  const double p_A_rate_arm_Paps = valve_p_A_rate_Paps[2];  // [Pa/s]
  const double p_B_rate_arm_Paps = valve_p_B_rate_Paps[2];  // [Pa/s]
  const double valve_cmd_tool = u[13];
  const double p_A_rate_tool_Paps = valve_p_A_rate_Paps[3];  // [Pa/s]
  const double p_B_rate_tool_Paps = valve_p_B_rate_Paps[3];  // [Pa/s]
  const double boom_bristle_rate = joint_bristle_rate[1];
  const double arm_bristle_rate = joint_bristle_rate[2];
  const double tool_bristle_rate = joint_bristle_rate[3];
  const double slew_bristle_rate = joint_bristle_rate[0];
  // LDL^T solve of the 14 x 14 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ibar_front_axle_slider_in_parent_00 + Ibar_rear_axle_slider_in_parent_00 + Ibar_slew_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ibar_front_axle_slider_in_parent_01 + Ibar_rear_axle_slider_in_parent_01 + Ibar_slew_in_parent_01;
  double mm1_1 = Ibar_front_axle_slider_in_parent_11 + Ibar_rear_axle_slider_in_parent_11 + Ibar_slew_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ibar_front_axle_slider_in_parent_02 + Ibar_rear_axle_slider_in_parent_02 + Ibar_slew_in_parent_02;
  double mm2_1 = Ibar_front_axle_slider_in_parent_12 + Ibar_rear_axle_slider_in_parent_12 + Ibar_slew_in_parent_12;
  double mm2_2 = Ibar_front_axle_slider_in_parent_22 + Ibar_rear_axle_slider_in_parent_22 + Ibar_slew_in_parent_22 + chassis_izz_kgm2;
  double mm3_1 = cse248;
  double mm3_2 = -cse249;
  double mm3_3 = derived114;
  double mm4_0 = -cse248;
  double mm4_2 = derived115 + h_slew_in_parent_0;
  double mm4_4 = derived114;
  double mm5_0 = cse249;
  double mm5_1 = derived116 - h_slew_in_parent_0;
  double mm5_5 = derived114;
  double mm6_0 = h_front_axle_in_parent_1;
  double mm6_1 = derived117;
  double mm6_5 = front_axle_mass_kg;
  double mm6_6 = front_axle_mass_kg;
  double mm7_0 = -cse100*cse21 + derived94;
  double mm7_1 = derived118*s_front_axle_roll;
  double mm7_2 = -c_front_axle_roll*derived118;
  double mm7_4 = -cse100;
  double mm7_5 = cse99;
  double mm7_6 = cse99;
  double mm7_7 = derived94;
  double mm8_0 = h_rear_axle_in_parent_1;
  double mm8_1 = derived119;
  double mm8_5 = rear_axle_mass_kg;
  double mm8_8 = rear_axle_mass_kg;
  double mm9_0 = -cse23*cse93 + derived88;
  double mm9_1 = -derived120*s_rear_axle_roll;
  double mm9_2 = -c_rear_axle_roll*derived121;
  double mm9_4 = -cse93;
  double mm9_5 = cse92;
  double mm9_8 = cse92;
  double mm9_9 = derived88;
  double mm10_0 = cse89;
  double mm10_1 = cse91;
  double mm10_2 = cse250 + cse45*h_boom_in_parent_0;
  double mm10_3 = -cse80;
  double mm10_4 = cse79;
  double mm10_10 = cse250;
  double mm11_0 = -cse252*slew_bearing_z_m - cse253*s_slew + cse69*slew_bearing_y_m;
  double mm11_1 = c_slew*cse253 + cse254*slew_bearing_z_m - cse69*slew_bearing_x_m;
  double mm11_2 = cse251*cse42;
  double mm11_3 = cse254;
  double mm11_4 = cse252;
  double mm11_5 = cse69;
  double mm11_11 = Ibar_arm_in_parent_11 + derived71;
  double mm12_0 = cse256*slew_bearing_y_m - cse258*slew_bearing_z_m - cse261*s_slew;
  double mm12_1 = c_slew*cse261 - cse256*slew_bearing_x_m + cse262*slew_bearing_z_m;
  double mm12_2 = cse257*cse42;
  double mm12_3 = cse262;
  double mm12_4 = cse258;
  double mm12_5 = cse256;
  double mm12_11 = -cse259 + cse260 + cse263;
  double mm12_12 = cse263;
  double mm13_0 = cse266*slew_bearing_y_m - cse268*slew_bearing_z_m - cse271*s_slew;
  double mm13_1 = c_slew*cse271 - cse266*slew_bearing_x_m + cse272*slew_bearing_z_m;
  double mm13_2 = cse267*cse42;
  double mm13_3 = cse272;
  double mm13_4 = cse268;
  double mm13_5 = cse266;
  double mm13_11 = -cse269 + cse270 + cse273;
  double mm13_12 = cse273;
  double mm13_13 = derived59;
  double acc0 = -c_slew*f_slew_0 + c_slew*f_slew_4*slew_bearing_z_m + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse21*f_front_axle_slider_4 - cse23*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0 + f_slew_1*s_slew + f_slew_3*s_slew*slew_bearing_z_m - f_slew_5*slew_bearing_y_m;
  double acc1 = -c_slew*f_slew_1 - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse20*f_front_axle_3 - cse22*f_rear_axle_3 - cse274*slew_bearing_z_m - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1 - f_slew_0*s_slew + f_slew_4*s_slew*slew_bearing_z_m + f_slew_5*slew_bearing_x_m;
  double acc2 = chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - cse42*f_slew_3 - cse45*f_slew_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2 - f_slew_2;
  double acc3 = -chassis_mass_kg*cse125 + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*vz_B_mps*wy_B_radps - cse274 - f_front_axle_3 - f_rear_axle_3 + f_slew_4*s_slew;
  double acc4 = -c_slew*f_slew_4 - chassis_mass_kg*cse110 - chassis_mass_kg*vx_B_mps*wz_B_radps + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4 - f_slew_3*s_slew;
  double acc5 = -chassis_mass_kg*cse112 + chassis_mass_kg*vx_B_mps*wy_B_radps - chassis_mass_kg*vy_B_mps*wx_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5 - f_slew_5;
  double acc6 = -cse241 - spring_front_left_N - spring_front_right_N;
  double acc7 = cse228 - cse3*spring_front_left_N + cse3*spring_front_right_N;
  double acc8 = -cse224 - spring_rear_left_N - spring_rear_right_N;
  double acc9 = cse211 - cse5*spring_rear_left_N + cse5*spring_rear_right_N;
  double acc10 = -cse203 + slew_joint_torque_Nm;
  double acc11 = boom_joint_torque_Nm - cse186;
  double acc12 = arm_joint_torque_Nm - cse170;
  double acc13 = cse153 + tool_joint_torque_Nm;
  const double inv_d13 = 1.0 / mm13_13;
  const double l12_13 = mm13_12 * inv_d13;
  const double l11_13 = mm13_11 * inv_d13;
  const double l5_13 = mm13_5 * inv_d13;
  const double l4_13 = mm13_4 * inv_d13;
  const double l3_13 = mm13_3 * inv_d13;
  const double l2_13 = mm13_2 * inv_d13;
  const double l1_13 = mm13_1 * inv_d13;
  const double l0_13 = mm13_0 * inv_d13;
  mm12_12 -= (mm13_12 * mm13_12) * inv_d13;
  mm12_11 -= l11_13 * mm13_12;
  mm11_11 -= l11_13 * mm13_11;
  mm12_5 -= l5_13 * mm13_12;
  mm11_5 -= l5_13 * mm13_11;
  mm5_5 -= l5_13 * mm13_5;
  mm12_4 -= l4_13 * mm13_12;
  mm11_4 -= l4_13 * mm13_11;
  double mm5_4 = -(l4_13 * mm13_5);  // fill-in
  mm4_4 -= l4_13 * mm13_4;
  mm12_3 -= l3_13 * mm13_12;
  mm11_3 -= l3_13 * mm13_11;
  double mm5_3 = -(l3_13 * mm13_5);  // fill-in
  double mm4_3 = -(l3_13 * mm13_4);  // fill-in
  mm3_3 -= l3_13 * mm13_3;
  mm12_2 -= l2_13 * mm13_12;
  mm11_2 -= l2_13 * mm13_11;
  double mm5_2 = -(l2_13 * mm13_5);  // fill-in
  mm4_2 -= l2_13 * mm13_4;
  mm3_2 -= l2_13 * mm13_3;
  mm2_2 -= l2_13 * mm13_2;
  mm12_1 -= l1_13 * mm13_12;
  mm11_1 -= l1_13 * mm13_11;
  mm5_1 -= l1_13 * mm13_5;
  double mm4_1 = -(l1_13 * mm13_4);  // fill-in
  mm3_1 -= l1_13 * mm13_3;
  mm2_1 -= l1_13 * mm13_2;
  mm1_1 -= l1_13 * mm13_1;
  mm12_0 -= l0_13 * mm13_12;
  mm11_0 -= l0_13 * mm13_11;
  mm5_0 -= l0_13 * mm13_5;
  mm4_0 -= l0_13 * mm13_4;
  double mm3_0 = -(l0_13 * mm13_3);  // fill-in
  mm2_0 -= l0_13 * mm13_2;
  mm1_0 -= l0_13 * mm13_1;
  mm0_0 -= l0_13 * mm13_0;
  const double inv_d12 = 1.0 / mm12_12;
  const double l11_12 = mm12_11 * inv_d12;
  const double l5_12 = mm12_5 * inv_d12;
  const double l4_12 = mm12_4 * inv_d12;
  const double l3_12 = mm12_3 * inv_d12;
  const double l2_12 = mm12_2 * inv_d12;
  const double l1_12 = mm12_1 * inv_d12;
  const double l0_12 = mm12_0 * inv_d12;
  mm11_11 -= (mm12_11 * mm12_11) * inv_d12;
  mm11_5 -= l5_12 * mm12_11;
  mm5_5 -= l5_12 * mm12_5;
  mm11_4 -= l4_12 * mm12_11;
  mm5_4 -= l4_12 * mm12_5;
  mm4_4 -= l4_12 * mm12_4;
  mm11_3 -= l3_12 * mm12_11;
  mm5_3 -= l3_12 * mm12_5;
  mm4_3 -= l3_12 * mm12_4;
  mm3_3 -= l3_12 * mm12_3;
  mm11_2 -= l2_12 * mm12_11;
  mm5_2 -= l2_12 * mm12_5;
  mm4_2 -= l2_12 * mm12_4;
  mm3_2 -= l2_12 * mm12_3;
  mm2_2 -= l2_12 * mm12_2;
  mm11_1 -= l1_12 * mm12_11;
  mm5_1 -= l1_12 * mm12_5;
  mm4_1 -= l1_12 * mm12_4;
  mm3_1 -= l1_12 * mm12_3;
  mm2_1 -= l1_12 * mm12_2;
  mm1_1 -= l1_12 * mm12_1;
  mm11_0 -= l0_12 * mm12_11;
  mm5_0 -= l0_12 * mm12_5;
  mm4_0 -= l0_12 * mm12_4;
  mm3_0 -= l0_12 * mm12_3;
  mm2_0 -= l0_12 * mm12_2;
  mm1_0 -= l0_12 * mm12_1;
  mm0_0 -= l0_12 * mm12_0;
  const double inv_d11 = 1.0 / mm11_11;
  const double l5_11 = mm11_5 * inv_d11;
  const double l4_11 = mm11_4 * inv_d11;
  const double l3_11 = mm11_3 * inv_d11;
  const double l2_11 = mm11_2 * inv_d11;
  const double l1_11 = mm11_1 * inv_d11;
  const double l0_11 = mm11_0 * inv_d11;
  mm5_5 -= (mm11_5 * mm11_5) * inv_d11;
  mm5_4 -= l4_11 * mm11_5;
  mm4_4 -= l4_11 * mm11_4;
  mm5_3 -= l3_11 * mm11_5;
  mm4_3 -= l3_11 * mm11_4;
  mm3_3 -= l3_11 * mm11_3;
  mm5_2 -= l2_11 * mm11_5;
  mm4_2 -= l2_11 * mm11_4;
  mm3_2 -= l2_11 * mm11_3;
  mm2_2 -= l2_11 * mm11_2;
  mm5_1 -= l1_11 * mm11_5;
  mm4_1 -= l1_11 * mm11_4;
  mm3_1 -= l1_11 * mm11_3;
  mm2_1 -= l1_11 * mm11_2;
  mm1_1 -= l1_11 * mm11_1;
  mm5_0 -= l0_11 * mm11_5;
  mm4_0 -= l0_11 * mm11_4;
  mm3_0 -= l0_11 * mm11_3;
  mm2_0 -= l0_11 * mm11_2;
  mm1_0 -= l0_11 * mm11_1;
  mm0_0 -= l0_11 * mm11_0;
  const double inv_d10 = 1.0 / mm10_10;
  const double l4_10 = mm10_4 * inv_d10;
  const double l3_10 = mm10_3 * inv_d10;
  const double l2_10 = mm10_2 * inv_d10;
  const double l1_10 = mm10_1 * inv_d10;
  const double l0_10 = mm10_0 * inv_d10;
  mm4_4 -= (mm10_4 * mm10_4) * inv_d10;
  mm4_3 -= l3_10 * mm10_4;
  mm3_3 -= l3_10 * mm10_3;
  mm4_2 -= l2_10 * mm10_4;
  mm3_2 -= l2_10 * mm10_3;
  mm2_2 -= l2_10 * mm10_2;
  mm4_1 -= l1_10 * mm10_4;
  mm3_1 -= l1_10 * mm10_3;
  mm2_1 -= l1_10 * mm10_2;
  mm1_1 -= l1_10 * mm10_1;
  mm4_0 -= l0_10 * mm10_4;
  mm3_0 -= l0_10 * mm10_3;
  mm2_0 -= l0_10 * mm10_2;
  mm1_0 -= l0_10 * mm10_1;
  mm0_0 -= l0_10 * mm10_0;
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
  mm5_4 -= l4_9 * mm9_5;
  mm4_4 -= l4_9 * mm9_4;
  double mm8_2 = -(l2_9 * mm9_8);  // fill-in
  mm5_2 -= l2_9 * mm9_5;
  mm4_2 -= l2_9 * mm9_4;
  mm2_2 -= l2_9 * mm9_2;
  mm8_1 -= l1_9 * mm9_8;
  mm5_1 -= l1_9 * mm9_5;
  mm4_1 -= l1_9 * mm9_4;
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
  const double l3_5 = mm5_3 * inv_d5;
  const double l2_5 = mm5_2 * inv_d5;
  const double l1_5 = mm5_1 * inv_d5;
  const double l0_5 = mm5_0 * inv_d5;
  mm4_4 -= (mm5_4 * mm5_4) * inv_d5;
  mm4_3 -= l3_5 * mm5_4;
  mm3_3 -= l3_5 * mm5_3;
  mm4_2 -= l2_5 * mm5_4;
  mm3_2 -= l2_5 * mm5_3;
  mm2_2 -= l2_5 * mm5_2;
  mm4_1 -= l1_5 * mm5_4;
  mm3_1 -= l1_5 * mm5_3;
  mm2_1 -= l1_5 * mm5_2;
  mm1_1 -= l1_5 * mm5_1;
  mm4_0 -= l0_5 * mm5_4;
  mm3_0 -= l0_5 * mm5_3;
  mm2_0 -= l0_5 * mm5_2;
  mm1_0 -= l0_5 * mm5_1;
  mm0_0 -= l0_5 * mm5_0;
  const double inv_d4 = 1.0 / mm4_4;
  const double l3_4 = mm4_3 * inv_d4;
  const double l2_4 = mm4_2 * inv_d4;
  const double l1_4 = mm4_1 * inv_d4;
  const double l0_4 = mm4_0 * inv_d4;
  mm3_3 -= (mm4_3 * mm4_3) * inv_d4;
  mm3_2 -= l2_4 * mm4_3;
  mm2_2 -= l2_4 * mm4_2;
  mm3_1 -= l1_4 * mm4_3;
  mm2_1 -= l1_4 * mm4_2;
  mm1_1 -= l1_4 * mm4_1;
  mm3_0 -= l0_4 * mm4_3;
  mm2_0 -= l0_4 * mm4_2;
  mm1_0 -= l0_4 * mm4_1;
  mm0_0 -= l0_4 * mm4_0;
  const double inv_d3 = 1.0 / mm3_3;
  const double l2_3 = mm3_2 * inv_d3;
  const double l1_3 = mm3_1 * inv_d3;
  const double l0_3 = mm3_0 * inv_d3;
  mm2_2 -= (mm3_2 * mm3_2) * inv_d3;
  mm2_1 -= l1_3 * mm3_2;
  mm1_1 -= l1_3 * mm3_1;
  mm2_0 -= l0_3 * mm3_2;
  mm1_0 -= l0_3 * mm3_1;
  mm0_0 -= l0_3 * mm3_0;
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
  acc12 -= l12_13 * acc13;
  acc11 -= l11_13 * acc13;
  acc5 -= l5_13 * acc13;
  acc4 -= l4_13 * acc13;
  acc3 -= l3_13 * acc13;
  acc2 -= l2_13 * acc13;
  acc1 -= l1_13 * acc13;
  acc0 -= l0_13 * acc13;
  acc11 -= l11_12 * acc12;
  acc5 -= l5_12 * acc12;
  acc4 -= l4_12 * acc12;
  acc3 -= l3_12 * acc12;
  acc2 -= l2_12 * acc12;
  acc1 -= l1_12 * acc12;
  acc0 -= l0_12 * acc12;
  acc5 -= l5_11 * acc11;
  acc4 -= l4_11 * acc11;
  acc3 -= l3_11 * acc11;
  acc2 -= l2_11 * acc11;
  acc1 -= l1_11 * acc11;
  acc0 -= l0_11 * acc11;
  acc4 -= l4_10 * acc10;
  acc3 -= l3_10 * acc10;
  acc2 -= l2_10 * acc10;
  acc1 -= l1_10 * acc10;
  acc0 -= l0_10 * acc10;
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
  acc3 -= l3_5 * acc5;
  acc2 -= l2_5 * acc5;
  acc1 -= l1_5 * acc5;
  acc0 -= l0_5 * acc5;
  acc3 -= l3_4 * acc4;
  acc2 -= l2_4 * acc4;
  acc1 -= l1_4 * acc4;
  acc0 -= l0_4 * acc4;
  acc2 -= l2_3 * acc3;
  acc1 -= l1_3 * acc3;
  acc0 -= l0_3 * acc3;
  acc1 -= l1_2 * acc2;
  acc0 -= l0_2 * acc2;
  acc0 -= l0_1 * acc1;
  acc13 *= inv_d13;
  acc12 *= inv_d12;
  acc11 *= inv_d11;
  acc10 *= inv_d10;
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
  acc3 -= l0_3 * acc0;
  acc3 -= l1_3 * acc1;
  acc3 -= l2_3 * acc2;
  acc4 -= l0_4 * acc0;
  acc4 -= l1_4 * acc1;
  acc4 -= l2_4 * acc2;
  acc4 -= l3_4 * acc3;
  acc5 -= l0_5 * acc0;
  acc5 -= l1_5 * acc1;
  acc5 -= l2_5 * acc2;
  acc5 -= l3_5 * acc3;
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
  acc10 -= l0_10 * acc0;
  acc10 -= l1_10 * acc1;
  acc10 -= l2_10 * acc2;
  acc10 -= l3_10 * acc3;
  acc10 -= l4_10 * acc4;
  acc11 -= l0_11 * acc0;
  acc11 -= l1_11 * acc1;
  acc11 -= l2_11 * acc2;
  acc11 -= l3_11 * acc3;
  acc11 -= l4_11 * acc4;
  acc11 -= l5_11 * acc5;
  acc12 -= l0_12 * acc0;
  acc12 -= l1_12 * acc1;
  acc12 -= l2_12 * acc2;
  acc12 -= l3_12 * acc3;
  acc12 -= l4_12 * acc4;
  acc12 -= l5_12 * acc5;
  acc12 -= l11_12 * acc11;
  acc13 -= l0_13 * acc0;
  acc13 -= l1_13 * acc1;
  acc13 -= l2_13 * acc2;
  acc13 -= l3_13 * acc3;
  acc13 -= l4_13 * acc4;
  acc13 -= l5_13 * acc5;
  acc13 -= l11_13 * acc11;
  acc13 -= l12_13 * acc12;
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
  dx[41] = acc10;  // d/dt joint_slew_rate_radps
  dx[42] = acc11;  // d/dt joint_boom_rate_radps
  dx[43] = acc12;  // d/dt joint_arm_rate_radps
  dx[44] = acc13;  // d/dt joint_tool_rate_radps
  dx[0] = cse11*vy_B_mps + cse14*vz_B_mps + cse9*vx_B_mps;  // d/dt x_W_m
  dx[1] = cse15*vx_B_mps + cse16*vy_B_mps + cse17*vz_B_mps;  // d/dt y_W_m
  dx[2] = cse18*vy_B_mps + cse19*vz_B_mps - s_pitch*vx_B_mps;  // d/dt z_W_m
  dx[3] = cse275;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse275*s_pitch + wx_B_radps;  // d/dt roll_rad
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
  dx[36] = derived127*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived126*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
  dx[37] = joint_slew_rate_radps;  // d/dt joint_slew_rad
  dx[38] = joint_boom_rate_radps;  // d/dt joint_boom_rad
  dx[39] = joint_arm_rate_radps;  // d/dt joint_arm_rad
  dx[40] = joint_tool_rate_radps;  // d/dt joint_tool_rad
  dx[45] = derived128*(pump_motor_speed_cmd_radps - pump_motor_speed_radps);  // d/dt pump_motor_speed_radps
  dx[46] = cse276*derived129*(-p_supply_Pa*supply_leakage_m3psPa + pump_flow_m3ps - relief_flow_m3ps - supply_draw_m3ps)/(cse276 + oil_air_pressure_Pa);  // d/dt p_supply_Pa
  dx[47] = derived130*(-valve_slew + std::max(-1.0, std::min(1.0, valve_cmd_slew)));  // d/dt valve_slew
  dx[48] = p_A_rate_slew_Paps;  // d/dt p_A_slew_Pa
  dx[49] = p_B_rate_slew_Paps;  // d/dt p_B_slew_Pa
  dx[50] = derived130*(-valve_boom + std::max(-1.0, std::min(1.0, valve_cmd_boom)));  // d/dt valve_boom
  dx[51] = p_A_rate_boom_Paps;  // d/dt p_A_boom_Pa
  dx[52] = p_B_rate_boom_Paps;  // d/dt p_B_boom_Pa
  dx[53] = derived130*(-valve_arm + std::max(-1.0, std::min(1.0, valve_cmd_arm)));  // d/dt valve_arm
  dx[54] = p_A_rate_arm_Paps;  // d/dt p_A_arm_Pa
  dx[55] = p_B_rate_arm_Paps;  // d/dt p_B_arm_Pa
  dx[56] = derived130*(-valve_tool + std::max(-1.0, std::min(1.0, valve_cmd_tool)));  // d/dt valve_tool
  dx[57] = p_A_rate_tool_Paps;  // d/dt p_A_tool_Pa
  dx[58] = p_B_rate_tool_Paps;  // d/dt p_B_tool_Pa
  dx[59] = boom_bristle_rate;  // d/dt boom_bristle_m
  dx[60] = arm_bristle_rate;  // d/dt arm_bristle_m
  dx[61] = tool_bristle_rate;  // d/dt tool_bristle_m
  dx[62] = slew_bristle_rate;  // d/dt slew_bristle_rad
}

void outputs_dx_raw(double t, const double* x, const double* u, const double* p, const double* dx,
                    double* y) noexcept {
  (void)t;
  (void)x;
  (void)u;
  (void)p;
  (void)dx;
  // sines and cosines of the 10 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[4], x[3], x[5], x[13], x[17], x[36], x[38], x[39], x[40], x[37], 0.0, 0.0};
  alignas(32) double trig_sin[12];
  alignas(32) double trig_cos[12];
  detail::sin_cos<12>(trig_arg, trig_sin, trig_cos);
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
  const double cse9 = -c_yaw*s_pitch*s_roll + cse8;
  const double cse10 = -cse9;
  const double cse11 = s_roll*s_yaw;
  const double cse12 = c_roll*c_yaw;
  const double cse13 = cse11 + cse12*s_pitch;
  const double cse14 = c_pitch*s_yaw;
  const double cse15 = cse11*s_pitch + cse12;
  const double cse16 = -c_yaw*s_roll + cse8*s_pitch;
  const double cse17 = c_pitch*s_roll;
  const double cse18 = c_pitch*c_roll;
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
  const double derived4 = p[151];
  const double derived5 = p[152];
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
  const double R_W_front_axle_slider_01 = cse10;
  const double R_W_front_axle_slider_02 = cse13;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse15;
  const double R_W_front_axle_slider_12 = cse16;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_21 = cse17;
  const double R_W_front_axle_slider_22 = cse18;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse7;
  const double R_W_front_axle_slider_10 = cse14;
  const double R_W_rear_axle_slider_01 = cse10;
  const double R_W_rear_axle_slider_02 = cse13;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse15;
  const double R_W_rear_axle_slider_12 = cse16;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_21 = cse17;
  const double R_W_rear_axle_slider_22 = cse18;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse7;
  const double R_W_rear_axle_slider_10 = cse14;
  const double derived104 = p[251];
  const double derived105 = p[252];
  const double derived106 = p[253];
  const double derived107 = p[254];
  const double derived108 = p[255];
  const double derived12 = p[159];
  const double derived13 = p[160];
  const double cog_to_front_axle_m = p[8];
  const double derived6 = p[153];
  const double cse19 = derived6 + front_axle_heave_m;
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse18*cse19 + z_W_m;
  const double derived9 = p[156];
  const double derived8 = p[155];
  const double cse20 = derived8 + rear_axle_heave_m;
  const double p_W_rear_axle_slider_2 = cse18*cse20 - derived9*s_pitch + z_W_m;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double c_road_wheel = trig_cos[5];
  const double s_road_wheel = trig_sin[5];
  const double tan_road_wheel = s_road_wheel/c_road_wheel;
  const double cse5 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse6 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse6/(-cse5 + wheelbase_m);
  const double tan_steer_fr = cse6/(cse5 + wheelbase_m);
  const double cse21 = -s_pitch;
  const double tire_R_W_axle_20_fl = cse21;
  const double tire_R_W_axle_20_fr = cse21;
  const double tire_R_W_axle_20_rl = cse21;
  const double tire_R_W_axle_20_rr = cse21;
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
  const double derived7 = p[154];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + vy_B_mps + wx_B_radps*(derived7 - front_axle_heave_m);
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double v_front_axle_slider_3 = cse19*wy_B_radps + vx_B_mps;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double derived10 = p[157];
  const double v_rear_axle_slider_4 = derived9*wz_B_radps + vy_B_mps + wx_B_radps*(derived10 - rear_axle_heave_m);
  const double derived11 = p[158];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_slider_3 = cse20*wy_B_radps + vx_B_mps;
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
  const detail::v4d tire_t20 = derived104*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived105 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived106*(tire_slip_y*tire_slip_y)*tire_t23 + derived107*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived108*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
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
  const double cse22 = (0.5)*track_front_m;
  const double cse275 = R_W_front_axle_01*cse22;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse7 + cse13*cse19 + x_W_m;
  const double cse276 = R_W_front_axle_02*derived12 + p_W_front_axle_slider_0;
  const double cse277 = R_W_front_axle_11*cse22;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse14 + cse16*cse19 + y_W_m;
  const double cse278 = R_W_front_axle_12*derived12 + p_W_front_axle_slider_1;
  const double cse279 = R_W_front_axle_21*cse22;
  const double cse280 = R_W_front_axle_22*derived12 + p_W_front_axle_slider_2;
  const double cse281 = c_front_axle_roll*cse22;
  const double cse282 = derived12*s_front_axle_roll;
  const double cse283 = cse22*s_front_axle_roll;
  const double cse284 = c_front_axle_roll*derived12 + cse19;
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
  const double cse23 = (0.5)*track_rear_m;
  const double cse285 = R_W_rear_axle_01*cse23;
  const double p_W_rear_axle_slider_0 = cse13*cse20 + cse7*derived9 + x_W_m;
  const double cse286 = R_W_rear_axle_02*derived13 + p_W_rear_axle_slider_0;
  const double cse287 = R_W_rear_axle_11*cse23;
  const double p_W_rear_axle_slider_1 = cse14*derived9 + cse16*cse20 + y_W_m;
  const double cse288 = R_W_rear_axle_12*derived13 + p_W_rear_axle_slider_1;
  const double cse289 = R_W_rear_axle_21*cse23;
  const double cse290 = R_W_rear_axle_22*derived13 + p_W_rear_axle_slider_2;
  const double cse291 = c_rear_axle_roll*cse23;
  const double cse292 = derived13*s_rear_axle_roll;
  const double cse293 = cse23*s_rear_axle_roll;
  const double cse294 = c_rear_axle_roll*derived13 + cse20;
  const double Fz_rr_N = tire_Fz_N[3];  // [N] rear right wheel load (lift-off at 0)
  const double Fx_rr_N = tire_Fx_N[3];  // [N] rear right tire force along the wheel heading
  const double Fy_rr_N = tire_Fy_N[3];  // [N] rear right tire force to the wheel's left
  const double slip_x_rr = tire_slip_x[3];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rr = tire_slip_y[3];  // [1] lateral slip (~ -tan alpha)
  const double cse295 = Fz_fl_N + Fz_rl_N;
  const double cse296 = Fz_fr_N + Fz_rr_N + cse295;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double cse36 = cse10*slew_bearing_y_m + cse13*slew_bearing_z_m + cse7*slew_bearing_x_m + x_W_m;
  const double cse37 = cse14*slew_bearing_x_m + cse15*slew_bearing_y_m + cse16*slew_bearing_z_m + y_W_m;
  const double cse38 = cse17*slew_bearing_y_m + cse18*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;
  const double joint_slew_rad = x[37];
  const double joint_boom_rad = x[38];
  const double joint_arm_rad = x[39];
  const double joint_tool_rad = x[40];
  const double joint_slew_rate_radps = x[41];
  const double joint_boom_rate_radps = x[42];
  const double joint_arm_rate_radps = x[43];
  const double joint_tool_rate_radps = x[44];
  const double d_joint_slew_rate_radps = dx[41];
  const double d_joint_boom_rate_radps = dx[42];
  const double d_joint_arm_rate_radps = dx[43];
  const double d_joint_tool_rate_radps = dx[44];
  const double c_boom = trig_cos[6];
  const double derived16 = p[163];
  const double derived17 = p[164];
  const double derived18 = p[165];
  const double derived19 = p[166];
  const double s_boom = trig_sin[6];
  const double boom_cyl_length_m = std::sqrt(-2.0*derived18*(c_boom*derived16 - derived17*s_boom) + derived19);  // [m] pin-to-pin length
  const double derived20 = p[167];
  const double boom_cyl_position_m = boom_cyl_length_m + derived20;  // [m] piston position from fully retracted
  const double boom_lever_m = derived18*(c_boom*derived17 + derived16*s_boom)/boom_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double boom_cyl_velocity_mps = boom_lever_m*joint_boom_rate_radps;  // [m/s] piston velocity
  const double c_arm = trig_cos[7];
  const double derived25 = p[172];
  const double derived26 = p[173];
  const double derived27 = p[174];
  const double derived28 = p[175];
  const double s_arm = trig_sin[7];
  const double arm_cyl_length_m = std::sqrt(-2.0*derived27*(c_arm*derived25 - derived26*s_arm) + derived28);  // [m] pin-to-pin length
  const double derived29 = p[176];
  const double arm_cyl_position_m = arm_cyl_length_m + derived29;  // [m] piston position from fully retracted
  const double arm_lever_m = derived27*(c_arm*derived26 + derived25*s_arm)/arm_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double arm_cyl_velocity_mps = arm_lever_m*joint_arm_rate_radps;  // [m/s] piston velocity
  const double derived38 = p[185];
  const double c_tool = trig_cos[8];
  const double derived34 = p[181];
  const double derived35 = p[182];
  const double derived36 = p[183];
  const double derived37 = p[184];
  const double s_tool = trig_sin[8];
  const double tool_cyl_length_m = std::sqrt(-2.0*derived36*(c_tool*derived34 - derived35*s_tool) + derived37);  // [m] pin-to-pin length
  const double tool_cyl_position_m = derived38 + tool_cyl_length_m;  // [m] piston position from fully retracted
  const double tool_lever_m = derived36*(c_tool*derived35 + derived34*s_tool)/tool_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double tool_cyl_velocity_mps = joint_tool_rate_radps*tool_lever_m;  // [m/s] piston velocity
  const double p_A_slew_Pa = x[48];
  const double p_B_slew_Pa = x[49];
  const double derived112 = p[259];
  const double derived113 = p[260];
  const double derived41 = p[188];
  const double derived42 = p[189];
  const double derived43 = p[190];
  const double derived44 = p[191];
  const double p_A_arm_Pa = x[54];
  const double p_A_boom_Pa = x[51];
  const double p_A_tool_Pa = x[57];
  const double p_B_arm_Pa = x[55];
  const double p_B_boom_Pa = x[52];
  const double p_B_tool_Pa = x[58];
  const double p_supply_Pa = x[46];
  const double tank_pressure_Pa = p[124];
  const double valve_arm = x[53];
  const double valve_boom = x[50];
  const double valve_overlap = p[143];
  const double valve_slew = x[47];
  const double valve_tool = x[56];
  // lane group valve: slew, boom, arm, tool computed together (detail::v4d)
  const detail::v4d valve_spool = {valve_slew, valve_boom, valve_arm, valve_tool};
  const detail::v4d valve_p_A_Pa = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
  const detail::v4d valve_p_B_Pa = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
  const detail::v4d valve_K = {derived41, derived42, derived43, derived44};
  const detail::v4d valve_t0 = -valve_p_A_Pa;
  const detail::v4d valve_t1 = p_supply_Pa + valve_t0;
  const detail::v4d valve_t2 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t1*valve_t1))));
  const detail::v4d valve_t3 = (0.5)*valve_spool;
  const detail::v4d valve_t4 = derived113 + valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap + valve_spool)*(-valve_overlap + valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t5 = -tank_pressure_Pa - valve_t0;
  const detail::v4d valve_t6 = derived113 - valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap - valve_spool)*(-valve_overlap - valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t7 = valve_K*valve_t6;
  const detail::v4d valve_Q_A_m3ps = valve_K*valve_t1*valve_t2*valve_t4 - valve_t5*valve_t7/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t5*valve_t5)));  // [m^3/s] *: flow into chamber A
  const detail::v4d valve_t8 = -valve_p_B_Pa;
  const detail::v4d valve_t9 = -tank_pressure_Pa - valve_t8;
  const detail::v4d valve_t10 = valve_K*valve_t4;
  const detail::v4d valve_t11 = p_supply_Pa + valve_t8;
  const detail::v4d valve_t12 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t11*valve_t11))));
  const detail::v4d valve_Q_B_m3ps = valve_K*valve_t11*valve_t12*valve_t6 - valve_t10*valve_t9/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t9*valve_t9)));  // [m^3/s] *: flow into chamber B
  const double Q_A_slew_m3ps = valve_Q_A_m3ps[0];  // [m^3/s] slew: flow into chamber A
  const double Q_B_slew_m3ps = valve_Q_B_m3ps[0];  // [m^3/s] slew: flow into chamber B
  const double arm_bristle_m = x[60];
  const double boom_bristle_m = x[59];
  const double cyl_bristle_damping_nspm = p[110];
  const double cyl_bristle_stiffness_npm = p[109];
  const double cyl_coulomb_N = p[105];
  const double cyl_stiction_N = p[106];
  const double cyl_stribeck_speed_mps = p[107];
  const double cyl_viscous_nspm = p[108];
  const double cylinder_stop_damping_nspm = p[102];
  const double cylinder_stop_stiffness_npm = p[101];
  const double derived15 = p[162];
  const double derived21 = p[168];
  const double derived22 = p[169];
  const double derived24 = p[171];
  const double derived30 = p[177];
  const double derived31 = p[178];
  const double derived33 = p[180];
  const double derived39 = p[186];
  const double derived40 = p[187];
  const double derived56 = p[203];
  const double slew_bristle_damping_Nmsprad = p[116];
  const double slew_bristle_rad = x[62];
  const double slew_bristle_stiffness_Nmprad = p[115];
  const double slew_coulomb_Nm = p[111];
  const double slew_max_rad = p[76];
  const double slew_min_rad = p[75];
  const double slew_stiction_Nm = p[112];
  const double slew_stop_damping_Nmsprad = p[104];
  const double slew_stop_stiffness_Nmprad = p[103];
  const double slew_stribeck_speed_radps = p[113];
  const double slew_viscous_Nmsprad = p[114];
  const double tool_bristle_m = x[61];
  // lane group joint: slew, boom, arm, tool computed together (detail::v4d)
  const detail::v4d joint_position = {joint_slew_rad, boom_cyl_position_m, arm_cyl_position_m, tool_cyl_position_m};
  const detail::v4d joint_velocity = {joint_slew_rate_radps, boom_cyl_velocity_mps, arm_cyl_velocity_mps, tool_cyl_velocity_mps};
  const detail::v4d joint_stop_low = {slew_min_rad, 0.0, 0.0, 0.0};
  const detail::v4d joint_stop_high = {slew_max_rad, derived15, derived24, derived33};
  const detail::v4d joint_p_A_Pa = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
  const detail::v4d joint_p_B_Pa = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
  const detail::v4d joint_area_A = {derived56, derived21, derived30, derived39};
  const detail::v4d joint_area_B = {derived56, derived22, derived31, derived40};
  const detail::v4d joint_lever = {1.0, boom_lever_m, arm_lever_m, tool_lever_m};
  const detail::v4d joint_bristle = {slew_bristle_rad, boom_bristle_m, arm_bristle_m, tool_bristle_m};
  const detail::v4d joint_friction_0 = {slew_coulomb_Nm, cyl_coulomb_N, cyl_coulomb_N, cyl_coulomb_N};
  const detail::v4d joint_friction_1 = {slew_stiction_Nm, cyl_stiction_N, cyl_stiction_N, cyl_stiction_N};
  const detail::v4d joint_friction_2 = {slew_stribeck_speed_radps, cyl_stribeck_speed_mps, cyl_stribeck_speed_mps, cyl_stribeck_speed_mps};
  const detail::v4d joint_friction_3 = {slew_bristle_stiffness_Nmprad, cyl_bristle_stiffness_npm, cyl_bristle_stiffness_npm, cyl_bristle_stiffness_npm};
  const detail::v4d joint_friction_4 = {slew_bristle_damping_Nmsprad, cyl_bristle_damping_nspm, cyl_bristle_damping_nspm, cyl_bristle_damping_nspm};
  const detail::v4d joint_friction_5 = {slew_viscous_Nmsprad, cyl_viscous_nspm, cyl_viscous_nspm, cyl_viscous_nspm};
  const detail::v4d joint_stop_stiffness = {slew_stop_stiffness_Nmprad, cylinder_stop_stiffness_npm, cylinder_stop_stiffness_npm, cylinder_stop_stiffness_npm};
  const detail::v4d joint_stop_damping = {slew_stop_damping_Nmsprad, cylinder_stop_damping_nspm, cylinder_stop_damping_nspm, cylinder_stop_damping_nspm};
  const detail::v4d joint_actuator_force = joint_area_A*joint_p_A_Pa - joint_area_B*joint_p_B_Pa;  // [N or N m] *: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const detail::v4d joint_t0 = (joint_velocity*joint_velocity);
  const detail::v4d joint_t1 = detail::v4_sqrt(joint_t0 + (1.0/100000000.0));
  const detail::v4d joint_t2 = (-joint_friction_0 + joint_friction_1)*detail::v4_exp(-joint_t0/(joint_friction_2*joint_friction_2));
  const detail::v4d joint_t3 = joint_friction_0 + joint_t2;
  const detail::v4d joint_t4 = joint_bristle*joint_friction_3;
  const detail::v4d joint_bristle_rate = -joint_t1*joint_t4/joint_t3 + joint_velocity;
  const detail::v4d joint_friction = 4.0*joint_bristle_rate*joint_friction_4*joint_t3/(4.0*joint_friction_0 + joint_friction_4*joint_t1 + 4.0*joint_t2) + joint_friction_5*joint_velocity + joint_t4;
  const detail::v4d joint_t5 = -joint_position + joint_stop_low;
  const detail::v4d joint_t6 = detail::v4_sqrt((joint_t5*joint_t5) + (1.0/1000000.0));
  const detail::v4d joint_t7 = joint_position - joint_stop_high;
  const detail::v4d joint_t8 = detail::v4_sqrt((joint_t7*joint_t7) + (1.0/1000000.0));
  const detail::v4d joint_torque_Nm = joint_lever*(joint_actuator_force - joint_friction - joint_stop_damping*joint_velocity*((0.5)*joint_t5/joint_t6 + (0.5)*joint_t7/joint_t8 + 1.0) + joint_stop_stiffness*(-joint_position + (0.5)*joint_stop_high + (0.5)*joint_stop_low + (0.5)*joint_t6 - 0.5*joint_t8));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double slew_actuator_force = joint_actuator_force[0];  // [N or N m] slew: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double slew_joint_torque_Nm = joint_torque_Nm[0];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double Q_A_boom_m3ps = valve_Q_A_m3ps[1];  // [m^3/s] boom: flow into chamber A
  const double Q_B_boom_m3ps = valve_Q_B_m3ps[1];  // [m^3/s] boom: flow into chamber B
  const double boom_actuator_force = joint_actuator_force[1];  // [N or N m] boom: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double boom_joint_torque_Nm = joint_torque_Nm[1];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double Q_A_arm_m3ps = valve_Q_A_m3ps[2];  // [m^3/s] arm: flow into chamber A
  const double Q_B_arm_m3ps = valve_Q_B_m3ps[2];  // [m^3/s] arm: flow into chamber B
  const double arm_actuator_force = joint_actuator_force[2];  // [N or N m] arm: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double arm_joint_torque_Nm = joint_torque_Nm[2];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double Q_A_tool_m3ps = valve_Q_A_m3ps[3];  // [m^3/s] tool: flow into chamber A
  const double Q_B_tool_m3ps = valve_Q_B_m3ps[3];  // [m^3/s] tool: flow into chamber B
  const double tool_actuator_force = joint_actuator_force[3];  // [N or N m] tool: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double tool_joint_torque_Nm = joint_torque_Nm[3];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double derived53 = p[200];
  const double derived54 = p[201];
  const double derived55 = p[202];
  const double pump_motor_speed_radps = x[45];
  const double derived52 = p[199];
  const double cse35 = derived52 - p_supply_Pa;
  const double pump_flow_m3ps = derived55*pump_motor_speed_radps*((0.5)*std::sqrt((cse35*cse35)*derived53 + (1.0/10000.0)) - 0.5*std::sqrt(((cse35*derived54 - 1.0)*(cse35*derived54 - 1.0)) + (1.0/10000.0)) + 0.5);  // [m^3/s] pump delivery
  const double relief_conductance_m3psPa = p[132];
  const double relief_pressure_Pa = p[131];
  const double relief_flow_m3ps = relief_conductance_m3psPa*((0.5)*p_supply_Pa - 0.5*relief_pressure_Pa + (0.5)*std::sqrt(((p_supply_Pa - relief_pressure_Pa)*(p_supply_Pa - relief_pressure_Pa)) + 1000000.0));  // [m^3/s] relief valve flow
  const double c_slew = trig_cos[9];
  const double boom_pivot_radius_m = p[60];
  const double tool_length_m = p[70];
  const double cse297 = s_tool*tool_length_m;
  const double arm_length_m = p[66];
  const double cse298 = arm_length_m + c_tool*tool_length_m;
  const double cse299 = c_arm*cse297 + cse298*s_arm;
  const double boom_length_m = p[62];
  const double cse300 = boom_length_m + c_arm*cse298 - cse297*s_arm;
  const double cse301 = boom_pivot_radius_m + c_boom*cse300 - cse299*s_boom;
  const double s_slew = trig_sin[9];
  const double derived131 = p[278];
  const double cse302 = c_boom*cse299 + cse300*s_boom;
  const double R_W_slew_00 = c_slew*cse7 + cse10*s_slew;
  const double R_W_slew_02 = cse13;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double boom_pivot_height_m = p[61];
  const double p_W_slew_0 = cse36;
  const double p_W_boom_0 = R_W_slew_00*boom_pivot_radius_m + R_W_slew_02*boom_pivot_height_m + p_W_slew_0;
  const double p_W_arm_0 = R_W_boom_00*boom_length_m + p_W_boom_0;
  const double p_W_tool_0 = R_W_arm_00*arm_length_m + p_W_arm_0;
  const double R_W_slew_10 = c_slew*cse14 + cse15*s_slew;
  const double R_W_slew_12 = cse16;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double p_W_slew_1 = cse37;
  const double p_W_boom_1 = R_W_slew_10*boom_pivot_radius_m + R_W_slew_12*boom_pivot_height_m + p_W_slew_1;
  const double p_W_arm_1 = R_W_boom_10*boom_length_m + p_W_boom_1;
  const double p_W_tool_1 = R_W_arm_10*arm_length_m + p_W_arm_1;
  const double R_W_slew_20 = -c_slew*s_pitch + cse17*s_slew;
  const double R_W_slew_22 = cse18;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double p_W_slew_2 = cse38;
  const double p_W_boom_2 = R_W_slew_20*boom_pivot_radius_m + R_W_slew_22*boom_pivot_height_m + p_W_slew_2;
  const double p_W_arm_2 = R_W_boom_20*boom_length_m + p_W_boom_2;
  const double p_W_tool_2 = R_W_arm_20*arm_length_m + p_W_arm_2;
  const double R_W_slew_01 = c_slew*cse10 - cse7*s_slew;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double cse41 = c_slew*wy_B_radps;
  const double cse42 = s_slew*wx_B_radps;
  const double v_slew_1 = cse41 - cse42;
  const double cse43 = c_slew*slew_bearing_y_m;
  const double cse44 = -cse43 + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse41*slew_bearing_z_m - cse42*slew_bearing_z_m + cse44*wz_B_radps + s_slew*vy_B_mps;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse48 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse48*v_slew_1 + s_boom*v_slew_5;
  const double cse49 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse49*v_slew_1 - s_boom*v_slew_3;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double cse50 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse50*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse50 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double cse51 = arm_length_m*v_arm_1;
  const double v_tool_3 = c_tool*v_arm_3 - cse51*s_tool + s_tool*v_arm_5;
  const double cse39 = c_slew*wx_B_radps;
  const double cse40 = s_slew*wy_B_radps;
  const double v_slew_0 = cse39 + cse40;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse45 = c_slew*slew_bearing_x_m;
  const double cse46 = s_slew*slew_bearing_y_m;
  const double cse47 = cse45 + cse46;
  const double v_slew_4 = c_slew*vy_B_mps - cse39*slew_bearing_z_m - cse40*slew_bearing_z_m + cse47*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double cse303 = tool_length_m*v_tool_2 + v_tool_4;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double v_tool_5 = -c_tool*cse51 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse304 = -tool_length_m*v_tool_1 + v_tool_5;
  const double R_W_slew_11 = c_slew*cse15 - cse14*s_slew;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_21 = c_slew*cse17 + s_pitch*s_slew;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double derived80 = p[227];
  const double slew_mass_kg = p[56];
  const double cse217 = derived80*v_slew_1;
  const double cse225 = slew_mass_kg*v_slew_3;
  const double cse228 = slew_mass_kg*v_slew_5;
  const double cse230 = cse217*v_slew_2 + cse225*v_slew_2 - cse228*v_slew_0;
  const double d_wz_B_radps = dx[8];
  const double cse122 = joint_slew_rate_radps*v_slew_3;
  const double d_wx_B_radps = dx[6];
  const double cse305 = c_slew*d_wx_B_radps;
  const double cse306 = cse305*slew_bearing_z_m;
  const double d_wy_B_radps = dx[7];
  const double cse307 = d_wy_B_radps*s_slew;
  const double cse308 = cse307*slew_bearing_z_m;
  const double derived99 = p[246];
  const double derived100 = p[247];
  const double cse97 = derived100*s_pitch;
  const double derived101 = p[248];
  const double cse98 = cse14*derived101;
  const double cse99 = cse7*derived99 - cse97 - cse98;
  const double cse309 = cse99 + d_vx_B_mps;
  const double cse310 = cse309*s_slew;
  const double cse101 = cse17*derived100;
  const double cse311 = cse101 - cse15*derived101 - cse9*derived99 + d_vy_B_mps;
  const double cse312 = -c_slew*cse311 + cse122 + cse306 + cse308 + cse310 - cse47*d_wz_B_radps;
  const double cse313 = -cse312;
  const double cse116 = joint_slew_rate_radps*v_slew_1;
  const double cse314 = cse116 + cse305 + cse307;
  const double boom_mass_kg = p[63];
  const double derived68 = p[215];
  const double cse195 = boom_mass_kg*v_boom_5;
  const double cse209 = boom_mass_kg*v_boom_3;
  const double cse210 = derived68*v_boom_1;
  const double cse211 = -cse195*v_boom_0 + cse209*v_boom_2 + cse210*v_boom_0;
  const double cse315 = boom_pivot_height_m*cse314;
  const double cse316 = d_joint_slew_rate_radps + d_wz_B_radps;
  const double cse317 = -boom_pivot_radius_m*cse316 + cse312 + cse315;
  const double cse318 = -cse317;
  const double cse125 = joint_boom_rate_radps*v_boom_0;
  const double cse319 = c_boom*cse316 - cse125 - cse314*s_boom;
  const double arm_mass_kg = p[67];
  const double derived57 = p[204];
  const double derived63 = p[210];
  const double tool_mass_kg = p[71];
  const double tool_force_x_W_N = u[14];
  const double cse154 = R_W_slew_01*tool_force_x_W_N;
  const double tool_force_y_W_N = u[15];
  const double cse155 = R_W_slew_11*tool_force_y_W_N;
  const double tool_force_z_W_N = u[16];
  const double cse156 = R_W_slew_21*tool_force_z_W_N;
  const double cse172 = arm_mass_kg*v_arm_5;
  const double cse186 = arm_mass_kg*v_arm_3;
  const double cse187 = derived63*v_arm_1;
  const double cse188 = -cse172*v_arm_0 + cse186*v_arm_2 + cse187*v_arm_0;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse143 = derived57*v_tool_1;
  const double cse144 = tool_mass_kg*v_tool_5;
  const double cse162 = cse144*v_tool_0;
  const double cse164 = tool_mass_kg*v_tool_3;
  const double cse270 = cse143*v_tool_0 - cse162 + cse164*v_tool_2;
  const double cse320 = boom_length_m*cse319 - cse317;
  const double cse129 = joint_arm_rate_radps*v_arm_0;
  const double cse124 = joint_boom_rate_radps*v_boom_2;
  const double cse321 = c_boom*cse314 + cse124 + cse316*s_boom;
  const double cse323 = c_arm*cse319 - cse129 - cse321*s_arm;
  const double cse134 = joint_tool_rate_radps*v_tool_0;
  const double cse128 = joint_arm_rate_radps*v_arm_2;
  const double cse322 = c_arm*cse321 + cse128 + cse319*s_arm;
  const double cse324 = c_tool*cse323 - cse134 - cse322*s_tool;
  const double cse325 = arm_length_m*cse323 + boom_length_m*cse319 + boom_pivot_radius_m*cse316 + c_slew*cse311 - cse122 - cse306 - cse308 - cse310 - cse315 + cse47*d_wz_B_radps;
  const double cse326 = arm_mass_kg*cse320 - cse154 - cse155 - cse156 + cse188 + cse270 + cse323*derived63 + cse324*derived57 + cse325*tool_mass_kg;
  const double cse327 = boom_mass_kg*cse318 + cse211 + cse319*derived68 + cse326;
  const double cse328 = cse230 + cse313*slew_mass_kg - cse314*derived80 + cse327;
  const double cse222 = derived80*v_slew_0;
  const double cse223 = slew_mass_kg*v_slew_4;
  const double cse229 = cse222*v_slew_2 - cse223*v_slew_2 + cse228*v_slew_1;
  const double cse117 = joint_slew_rate_radps*v_slew_0;
  const double cse329 = d_wx_B_radps*s_slew;
  const double cse330 = -c_slew*d_wy_B_radps + cse117 + cse329;
  const double cse334 = -cse330;
  const double cse119 = joint_slew_rate_radps*v_slew_4;
  const double cse336 = c_slew*cse309 + c_slew*d_wy_B_radps*slew_bearing_z_m + cse119 + cse311*s_slew - cse329*slew_bearing_z_m + cse44*d_wz_B_radps;
  const double cse197 = boom_mass_kg*v_boom_4;
  const double cse208 = -boom_mass_kg*v_boom_1*v_boom_5 + cse197*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double cse126 = joint_boom_rate_radps*v_boom_5;
  const double cse104 = cse18*derived100;
  const double cse335 = cse104 + cse13*derived99 - cse16*derived101 + d_vz_B_mps + d_wx_B_radps*slew_bearing_y_m - d_wy_B_radps*slew_bearing_x_m;
  const double cse337 = c_boom*cse336 + cse126 + cse334*cse48 + cse335*s_boom;
  const double cse174 = arm_mass_kg*v_arm_4;
  const double cse175 = derived63*v_arm_2;
  const double cse189 = cse174*v_arm_0 + cse175*v_arm_0 - cse186*v_arm_1;
  const double cse132 = joint_arm_rate_radps*v_arm_3;
  const double cse331 = cse330 + d_joint_boom_rate_radps;
  const double cse332 = -cse331;
  const double cse333 = boom_length_m*cse332;
  const double cse127 = -joint_boom_rate_radps*v_boom_3;
  const double cse338 = c_boom*cse335 + cse127 + cse334*cse49 - cse336*s_boom;
  const double cse339 = -c_arm*cse333 + c_arm*cse338 - cse132 - cse337*s_arm;
  const double cse340 = cse331 + d_joint_arm_rate_radps;
  const double cse342 = -cse340;
  const double cse150 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse165 = cse164*v_tool_1;
  const double cse166 = cse150 + cse165 - derived57*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double cse341 = -cse340 - d_joint_tool_rate_radps;
  const double cse137 = joint_tool_rate_radps*v_tool_3;
  const double cse343 = arm_length_m*cse342;
  const double cse130 = joint_arm_rate_radps*v_arm_5;
  const double cse344 = c_arm*cse337 + cse130 - cse333*s_arm + cse338*s_arm;
  const double cse345 = c_tool*cse339 - c_tool*cse343 - cse137 - cse344*s_tool;
  const double cse346 = -cse166 - cse341*derived57 + cse345*tool_mass_kg;
  const double cse347 = c_tool*cse346;
  const double cse135 = joint_tool_rate_radps*v_tool_5;
  const double cse147 = tool_mass_kg*v_tool_4;
  const double cse160 = cse147*v_tool_2 + derived57*(v_tool_1*v_tool_1) + derived57*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse161 = R_W_tool_00*tool_force_x_W_N + R_W_tool_10*tool_force_y_W_N + R_W_tool_20*tool_force_z_W_N + cse160;
  const double cse348 = -cse161 + tool_mass_kg*(c_tool*cse344 + cse135 + cse339*s_tool - cse343*s_tool);
  const double cse349 = cse348*s_tool;
  const double cse350 = arm_mass_kg*cse339 + cse189 - cse342*derived63 + cse347 + cse349;
  const double cse185 = -arm_mass_kg*v_arm_1*v_arm_5 + cse174*v_arm_2 + derived63*(v_arm_1*v_arm_1) + derived63*(v_arm_2*v_arm_2);
  const double cse351 = arm_mass_kg*cse344 + c_tool*cse348 - cse185 - cse346*s_tool;
  const double cse352 = boom_mass_kg*cse337 + c_arm*cse351 - cse208 - cse350*s_arm;
  const double cse198 = derived68*v_boom_2;
  const double cse212 = cse197*v_boom_0 + cse198*v_boom_0 - cse209*v_boom_1;
  const double cse353 = c_arm*cse350;
  const double cse354 = cse351*s_arm;
  const double cse355 = boom_mass_kg*cse338 + cse212 - cse332*derived68 + cse353 + cse354;
  const double cse356 = c_boom*cse352 + cse229 + cse334*derived80 + cse336*slew_mass_kg - cse355*s_boom;
  const double cse231 = cse223*v_slew_0 - cse225*v_slew_1 - derived80*(v_slew_0*v_slew_0) - derived80*(v_slew_1*v_slew_1);
  const double derived79 = p[226];
  const double slew_izz_kgm2 = p[58];
  const double cse213 = derived79*v_slew_1;
  const double cse214 = derived80*v_slew_3;
  const double cse215 = cse213*v_slew_2 + cse214*v_slew_2 - derived80*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double derived71 = p[218];
  const double cse193 = derived68*v_boom_5;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse206 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse207 = -cse193*v_boom_0 + cse198*v_boom_3 - cse206*v_boom_1 + derived71*v_boom_0*v_boom_1;
  const double derived65 = p[212];
  const double cse157 = cse154 + cse155 + cse156;
  const double cse163 = cse157 + cse162 - derived57*v_tool_0*v_tool_1 - tool_mass_kg*v_tool_2*v_tool_3;
  const double cse170 = derived63*v_arm_5;
  const double cse183 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse184 = -cse170*v_arm_0 + cse175*v_arm_3 - cse183*v_arm_1 + derived65*v_arm_0*v_arm_1;
  const double derived59 = p[206];
  const double cse141 = derived57*v_tool_5;
  const double cse146 = derived57*v_tool_2;
  const double tool_inertia_kgm2 = p[73];
  const double cse151 = tool_inertia_kgm2*v_tool_0;
  const double cse158 = -cse141*v_tool_0 + cse146*v_tool_3 - cse151*v_tool_1 + derived59*v_tool_0*v_tool_1;
  const double cse159 = -cse157*tool_length_m + cse158;
  const double cse357 = cse159 + cse324*derived59 + cse325*derived57;
  const double cse133 = joint_tool_rate_radps*v_tool_2;
  const double cse138 = derived57*v_tool_4;
  const double cse139 = derived59*v_tool_2;
  const double cse140 = cse138 + cse139;
  const double cse142 = -cse141 + derived59*v_tool_1;
  const double cse145 = cse143 - cse144;
  const double cse148 = cse146 + cse147;
  const double cse149 = -cse140*v_tool_1 + cse142*v_tool_2 + cse145*v_tool_4 + cse148*v_tool_5;
  const double cse358 = cse149 + tool_inertia_kgm2*(c_tool*cse322 + cse133 + cse323*s_tool);
  const double cse359 = arm_length_m*(-cse163 + cse324*derived57 + cse325*tool_mass_kg) + c_tool*cse357 + cse184 + cse320*derived63 + cse323*derived65 + cse358*s_tool;
  const double cse167 = derived63*v_arm_4;
  const double cse168 = derived65*v_arm_2;
  const double cse169 = cse167 + cse168;
  const double cse171 = -cse170 + derived65*v_arm_1;
  const double cse173 = cse172 - derived63*v_arm_1;
  const double cse176 = cse174 + cse175;
  const double cse177 = -cse169*v_arm_1 + cse171*v_arm_2 - cse173*v_arm_4 + cse176*v_arm_5;
  const double cse360 = c_tool*cse358 + cse177 + cse322*segment_axial_inertia_kgm2 - cse357*s_tool;
  const double cse361 = boom_length_m*cse326 + c_arm*cse359 + cse207 + cse318*derived68 + cse319*derived71 + cse360*s_arm;
  const double cse190 = derived68*v_boom_4;
  const double cse191 = derived71*v_boom_2;
  const double cse192 = cse190 + cse191;
  const double cse194 = -cse193 + derived71*v_boom_1;
  const double cse196 = cse195 - derived68*v_boom_1;
  const double cse199 = cse197 + cse198;
  const double cse200 = -cse192*v_boom_1 + cse194*v_boom_2 - cse196*v_boom_4 + cse199*v_boom_5;
  const double cse362 = c_arm*cse360 + cse200 + cse321*segment_axial_inertia_kgm2 - cse359*s_arm;
  const double cse363 = -boom_pivot_height_m*cse327 + c_boom*cse362 - cse215 - cse313*derived80 + cse314*derived79 - cse361*s_boom;
  const double cse152 = -cse138*v_tool_0 - cse139*v_tool_0 + cse143*v_tool_3 + cse151*v_tool_2;
  const double cse153 = cse150*tool_length_m + cse152;
  const double cse180 = cse167*v_arm_0;
  const double cse181 = cse168*v_arm_0;
  const double cse203 = cse190*v_boom_0;
  const double cse204 = cse191*v_boom_0;
  const double cse216 = derived79*v_slew_0;
  const double cse218 = derived80*v_slew_4;
  const double cse219 = cse216*v_slew_2 + cse217*v_slew_5 - cse218*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double cse364 = -arm_length_m*cse347 - arm_length_m*cse349 - boom_length_m*cse353 - boom_length_m*cse354 + cse153 - cse180 - cse181 + cse183*v_arm_2 + cse187*v_arm_3 - cse203 - cse204 + cse206*v_boom_2 + cse210*v_boom_3 + cse219 + cse332*derived71 + cse334*derived79 + cse336*derived80 - cse338*derived68 - cse339*derived63 + cse341*derived59 + cse342*derived65 - cse345*derived57 + cse352*cse48 + cse355*cse49;
  const double cse220 = cse213 + cse214;
  const double cse221 = cse216 - cse218;
  const double cse224 = cse222 - cse223;
  const double cse226 = cse217 + cse225;
  const double cse227 = -cse220*v_slew_0 + cse221*v_slew_1 + cse224*v_slew_3 + cse226*v_slew_4;
  const double chassis_mass_kg = p[3];
  const double derived132 = p[279];
  const double front_axle_mass_kg = p[12];
  const double rear_axle_mass_kg = p[13];
  const double arm_com_m = p[68];
  const double cse365 = R_W_arm_00*arm_com_m + p_W_arm_0;
  const double boom_com_m = p[64];
  const double cse366 = R_W_boom_00*boom_com_m + p_W_boom_0;
  const double slew_com_height_m = p[57];
  const double cse367 = R_W_slew_02*slew_com_height_m + p_W_slew_0;
  const double tool_com_m = p[72];
  const double cse368 = R_W_tool_00*tool_com_m + p_W_tool_0;
  const double cse369 = R_W_arm_10*arm_com_m + p_W_arm_1;
  const double cse370 = R_W_boom_10*boom_com_m + p_W_boom_1;
  const double cse371 = R_W_slew_12*slew_com_height_m + p_W_slew_1;
  const double cse372 = R_W_tool_10*tool_com_m + p_W_tool_1;
  const double cse373 = R_W_arm_20*arm_com_m + p_W_arm_2;
  const double cse374 = R_W_boom_20*boom_com_m + p_W_boom_2;
  const double cse375 = R_W_slew_22*slew_com_height_m + p_W_slew_2;
  const double cse376 = R_W_tool_20*tool_com_m + p_W_tool_2;
  const double chassis_ixx_kgm2 = p[4];
  const double chassis_iyy_kgm2 = p[5];
  const double chassis_izz_kgm2 = p[6];
  const double derived102 = p[249];
  const double cse232 = derived102*v_rear_axle_0;
  const double derived87 = p[234];
  const double cse233 = derived87*v_rear_axle_slider_3;
  const double derived89 = p[236];
  const double cse234 = derived89*v_rear_axle_1;
  const double cse236 = derived102*v_rear_axle_4;
  const double cse237 = derived87*v_rear_axle_1;
  const double derived88 = p[235];
  const double cse238 = derived88*v_rear_axle_0;
  const double cse240 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse244 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double derived103 = p[250];
  const double cse250 = derived103*v_front_axle_0;
  const double derived93 = p[240];
  const double cse251 = derived93*v_front_axle_slider_3;
  const double derived95 = p[242];
  const double cse252 = derived95*v_front_axle_1;
  const double cse254 = derived103*v_front_axle_4;
  const double cse255 = derived93*v_front_axle_1;
  const double derived94 = p[241];
  const double cse256 = derived94*v_front_axle_0;
  const double cse258 = front_axle_mass_kg*v_front_axle_4;
  const double cse262 = front_axle_mass_kg*v_front_axle_slider_3;
  const double axle_izz_kgm2 = p[16];
  const double cse377 = (0.5)*axle_izz_kgm2;
  const double cse378 = (0.5)*chassis_mass_kg;
  const double cse379 = (0.5)*segment_axial_inertia_kgm2;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse380 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse381 = (0.5)*arm_mass_kg*(v_arm_3*v_arm_3) + (0.5)*boom_mass_kg*(v_boom_3*v_boom_3) + (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + (0.5)*cse140*v_tool_2 + (0.5)*cse142*v_tool_1 - 0.5*cse145*v_tool_5 + (0.5)*cse148*v_tool_4 + (0.5)*cse169*v_arm_2 + (0.5)*cse171*v_arm_1 + (0.5)*cse173*v_arm_5 + (0.5)*cse176*v_arm_4 + (0.5)*cse192*v_boom_2 + (0.5)*cse194*v_boom_1 + (0.5)*cse196*v_boom_5 + (0.5)*cse199*v_boom_4 + (0.5)*cse220*v_slew_1 + (0.5)*cse221*v_slew_0 - 0.5*cse224*v_slew_4 + (0.5)*cse226*v_slew_3 + cse377*(v_front_axle_2*v_front_axle_2) + cse377*(v_rear_axle_2*v_rear_axle_2) + cse378*(vx_B_mps*vx_B_mps) + cse378*(vy_B_mps*vy_B_mps) + cse378*(vz_B_mps*vz_B_mps) + cse379*(v_arm_0*v_arm_0) + cse379*(v_boom_0*v_boom_0) + cse380*(wheel_speed_fl_radps*wheel_speed_fl_radps) + cse380*(wheel_speed_fr_radps*wheel_speed_fr_radps) + cse380*(wheel_speed_rl_radps*wheel_speed_rl_radps) + cse380*(wheel_speed_rr_radps*wheel_speed_rr_radps) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*slew_izz_kgm2*(v_slew_2*v_slew_2) + (0.5)*slew_mass_kg*(v_slew_5*v_slew_5) + (0.5)*tool_inertia_kgm2*(v_tool_0*v_tool_0) + (0.5)*tool_mass_kg*(v_tool_3*v_tool_3) + (0.5)*v_front_axle_0*(cse254 + cse256) + (0.5)*v_front_axle_1*(cse251 + cse252) + (0.5)*v_front_axle_4*(cse250 + cse258) + (0.5)*v_front_axle_slider_3*(cse255 + cse262) + (0.5)*v_rear_axle_0*(cse236 + cse238) + (0.5)*v_rear_axle_1*(cse233 + cse234) + (0.5)*v_rear_axle_4*(cse232 + cse240) + (0.5)*v_rear_axle_slider_3*(cse237 + cse244);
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
  const double derived134 = p[281];
  const double derived136 = p[283];
  const double derived138 = p[285];
  const double derived140 = p[287];
  const double cse24 = (0.25)*boom_cyl_position_m;
  const double cse26 = (0.25)*arm_cyl_position_m;
  const double cse28 = (0.25)*tool_cyl_position_m;
  const double cse382 = (0.5)*cyl_bristle_stiffness_npm;
  const double cse383 = (0.5)*tire_long_stiffness_npm;
  const double cse384 = (0.5)*tire_lat_stiffness_npm;
  const double derived109 = p[256];
  const double cse385 = (0.5)*derived109;
  const double cse386 = ((derived4 + strut_travel_m_front_left)*(derived4 + strut_travel_m_front_left));
  const double cse387 = (0.5)*spring_rate_front_npm;
  const double cse388 = ((derived4 + strut_travel_m_front_right)*(derived4 + strut_travel_m_front_right));
  const double cse389 = ((derived5 + strut_travel_m_rear_left)*(derived5 + strut_travel_m_rear_left));
  const double cse390 = (0.5)*spring_rate_rear_npm;
  const double cse391 = ((derived5 + strut_travel_m_rear_right)*(derived5 + strut_travel_m_rear_right));
  const double cse392 = ((1.0/4000000.0))*strut_travel_m_front_left;
  const double cse393 = -(1.0/4000000.0)*travel_compression_m;
  const double cse394 = -travel_compression_m;
  const double cse395 = cse394 + strut_travel_m_front_left;
  const double cse396 = ((1.0/4000000.0))*strut_travel_m_front_right;
  const double cse397 = cse394 + strut_travel_m_front_right;
  const double cse398 = ((1.0/4000000.0))*strut_travel_m_rear_left;
  const double cse399 = cse394 + strut_travel_m_rear_left;
  const double cse400 = ((1.0/4000000.0))*strut_travel_m_rear_right;
  const double cse401 = cse394 + strut_travel_m_rear_right;
  const double cse402 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse403 = -strut_travel_m_front_left - travel_rebound_m;
  const double cse404 = -strut_travel_m_front_right - travel_rebound_m;
  const double cse405 = -strut_travel_m_rear_left - travel_rebound_m;
  const double cse406 = -strut_travel_m_rear_right - travel_rebound_m;
  const double wheel_height_fl_m = tire_wheel_height_m[0];  // [m] front left wheel centre above the road
  const double cse407 = tire_radius_m - wheel_height_fl_m;
  const double derived139 = p[286];
  const double cse408 = (cse407*cse407)*derived139;
  const double cse409 = ((1.0/100.0))*tire_vertical_stiffness_npm;
  const double cse410 = (0.25)*tire_vertical_stiffness_npm;
  const double wheel_height_fr_m = tire_wheel_height_m[1];  // [m] front right wheel centre above the road
  const double cse411 = tire_radius_m - wheel_height_fr_m;
  const double cse412 = (cse411*cse411)*derived139;
  const double wheel_height_rl_m = tire_wheel_height_m[2];  // [m] rear left wheel centre above the road
  const double cse413 = tire_radius_m - wheel_height_rl_m;
  const double cse414 = (cse413*cse413)*derived139;
  const double wheel_height_rr_m = tire_wheel_height_m[3];  // [m] rear right wheel centre above the road
  const double cse415 = tire_radius_m - wheel_height_rr_m;
  const double cse416 = (cse415*cse415)*derived139;
  const double cse417 = (arm_cyl_position_m*arm_cyl_position_m);
  const double cse418 = 1000.0*arm_cyl_position_m;
  const double derived133 = p[280];
  const double cse419 = arm_cyl_position_m + derived133;
  const double cse420 = (cse419*cse419);
  const double cse421 = (boom_cyl_position_m*boom_cyl_position_m);
  const double cse422 = 1000.0*boom_cyl_position_m;
  const double derived135 = p[282];
  const double cse423 = boom_cyl_position_m + derived135;
  const double cse424 = (cse423*cse423);
  const double cse425 = (tool_cyl_position_m*tool_cyl_position_m);
  const double cse426 = 1000.0*tool_cyl_position_m;
  const double derived137 = p[284];
  const double cse427 = derived137 + tool_cyl_position_m;
  const double cse428 = (cse427*cse427);
  const double cse429 = -joint_slew_rad + slew_min_rad;
  const double cse430 = (cse429*cse429);
  const double cse431 = joint_slew_rad - slew_max_rad;
  const double cse432 = (cse431*cse431);
  const double cse433 = 1000.0*joint_slew_rad;
  const double cse434 = (arm_bristle_m*arm_bristle_m)*cse382 - arm_mass_kg*(-cse365*derived99 + cse369*derived101 - cse373*derived100) + (boom_bristle_m*boom_bristle_m)*cse382 - boom_mass_kg*(-cse366*derived99 + cse370*derived101 - cse374*derived100) + (brake_bristle_fl_rad*brake_bristle_fl_rad)*brake_capacity_fl_Nm*cse385 + (brake_bristle_fr_rad*brake_bristle_fr_rad)*brake_capacity_fr_Nm*cse385 + (brake_bristle_rl_rad*brake_bristle_rl_rad)*brake_capacity_rl_Nm*cse385 + (brake_bristle_rr_rad*brake_bristle_rr_rad)*brake_capacity_rr_Nm*cse385 + bump_stop_rate_npm2*(-cse392 - cse402 + ((1.0/6.0))*(cse403*cse403*cse403) + ((1.0/6.0))*(((cse403*cse403) + (1.0/1000000.0))*std::sqrt((cse403*cse403) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse392 + cse393 + ((1.0/6.0))*(cse395*cse395*cse395) + ((1.0/6.0))*(((cse395*cse395) + (1.0/1000000.0))*std::sqrt((cse395*cse395) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse393 + cse396 + ((1.0/6.0))*(cse397*cse397*cse397) + ((1.0/6.0))*(((cse397*cse397) + (1.0/1000000.0))*std::sqrt((cse397*cse397) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse393 + cse398 + ((1.0/6.0))*(cse399*cse399*cse399) + ((1.0/6.0))*(((cse399*cse399) + (1.0/1000000.0))*std::sqrt((cse399*cse399) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse393 + cse400 + ((1.0/6.0))*(cse401*cse401*cse401) + ((1.0/6.0))*(((cse401*cse401) + (1.0/1000000.0))*std::sqrt((cse401*cse401) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse396 - cse402 + ((1.0/6.0))*(cse404*cse404*cse404) + ((1.0/6.0))*(((cse404*cse404) + (1.0/1000000.0))*std::sqrt((cse404*cse404) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse398 - cse402 + ((1.0/6.0))*(cse405*cse405*cse405) + ((1.0/6.0))*(((cse405*cse405) + (1.0/1000000.0))*std::sqrt((cse405*cse405) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse400 - cse402 + ((1.0/6.0))*(cse406*cse406*cse406) + ((1.0/6.0))*(((cse406*cse406) + (1.0/1000000.0))*std::sqrt((cse406*cse406) + (1.0/1000000.0)))) - chassis_mass_kg*(-derived100*z_W_m + derived101*y_W_m - derived99*x_W_m) + cse382*(tool_bristle_m*tool_bristle_m) + cse383*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse383*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse383*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse383*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse384*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse384*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse384*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse384*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cse386*cse387 + cse387*cse388 + cse389*cse390 + cse390*cse391 + cylinder_stop_stiffness_npm*(-cse24*std::sqrt(cse421 + (1.0/1000000.0)) + (0.25)*cse421 + (0.25)*cse423*std::sqrt(cse424 + (1.0/1000000.0)) + (0.25)*cse424 - (1.0/4000000.0)*std::asinh(cse422) + ((1.0/4000000.0))*std::asinh(cse422 + derived136)) + cylinder_stop_stiffness_npm*(-cse26*std::sqrt(cse417 + (1.0/1000000.0)) + (0.25)*cse417 + (0.25)*cse419*std::sqrt(cse420 + (1.0/1000000.0)) + (0.25)*cse420 - (1.0/4000000.0)*std::asinh(cse418) + ((1.0/4000000.0))*std::asinh(cse418 + derived134)) + cylinder_stop_stiffness_npm*(-cse28*std::sqrt(cse425 + (1.0/1000000.0)) + (0.25)*cse425 + (0.25)*cse427*std::sqrt(cse428 + (1.0/1000000.0)) + (0.25)*cse428 - (1.0/4000000.0)*std::asinh(cse426) + ((1.0/4000000.0))*std::asinh(cse426 + derived138)) + derived140*(cse407*cse410*std::sqrt(cse408 + 10000.0) + (0.25)*cse408 + 2500.0*std::asinh(cse407*cse409)) + derived140*(cse410*cse411*std::sqrt(cse412 + 10000.0) + (0.25)*cse412 + 2500.0*std::asinh(cse409*cse411)) + derived140*(cse410*cse413*std::sqrt(cse414 + 10000.0) + (0.25)*cse414 + 2500.0*std::asinh(cse409*cse413)) + derived140*(cse410*cse415*std::sqrt(cse416 + 10000.0) + (0.25)*cse416 + 2500.0*std::asinh(cse409*cse415)) - front_axle_mass_kg*(-cse276*derived99 + cse278*derived101 - cse280*derived100) - rear_axle_mass_kg*(-cse286*derived99 + cse288*derived101 - cse290*derived100) + (0.5)*(slew_bristle_rad*slew_bristle_rad)*slew_bristle_stiffness_Nmprad - slew_mass_kg*(-cse367*derived99 + cse371*derived101 - cse375*derived100) + slew_stop_stiffness_Nmprad*((0.25)*cse429*std::sqrt(cse430 + (1.0/1000000.0)) + (0.25)*cse430 + (0.25)*cse431*std::sqrt(cse432 + (1.0/1000000.0)) + (0.25)*cse432 + ((1.0/4000000.0))*std::asinh(cse433 - 1000.0*slew_max_rad) - (1.0/4000000.0)*std::asinh(cse433 - 1000.0*slew_min_rad)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse386 + (1.0/100000000.0))*std::sqrt(cse386 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse388 + (1.0/100000000.0))*std::sqrt(cse388 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse389 + (1.0/100000000.0))*std::sqrt(cse389 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse391 + (1.0/100000000.0))*std::sqrt(cse391 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) - tool_mass_kg*(-cse368*derived99 + cse372*derived101 - cse376*derived100);
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse10*vy_B_mps + cse13*vz_B_mps + cse7*vx_B_mps;  // chassis_vx_W_mps
  y[7] = cse14*vx_B_mps + cse15*vy_B_mps + cse16*vz_B_mps;  // chassis_vy_W_mps
  y[8] = cse17*vy_B_mps + cse18*vz_B_mps - s_pitch*vx_B_mps;  // chassis_vz_W_mps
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
  y[34] = cse275 + cse276;  // wheel_centre_fl_x_W_m
  y[35] = cse277 + cse278;  // wheel_centre_fl_y_W_m
  y[36] = cse279 + cse280;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = cse281 - cse282;  // wheel_centre_fl_y_C_m
  y[39] = cse283 + cse284;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse275 + cse276;  // wheel_centre_fr_x_W_m
  y[48] = -cse277 + cse278;  // wheel_centre_fr_y_W_m
  y[49] = -cse279 + cse280;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse281 - cse282;  // wheel_centre_fr_y_C_m
  y[52] = -cse283 + cse284;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse285 + cse286;  // wheel_centre_rl_x_W_m
  y[61] = cse287 + cse288;  // wheel_centre_rl_y_W_m
  y[62] = cse289 + cse290;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = cse291 - cse292;  // wheel_centre_rl_y_C_m
  y[65] = cse293 + cse294;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse285 + cse286;  // wheel_centre_rr_x_W_m
  y[74] = -cse287 + cse288;  // wheel_centre_rr_y_W_m
  y[75] = -cse289 + cse290;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse291 - cse292;  // wheel_centre_rr_y_C_m
  y[78] = -cse293 + cse294;  // wheel_centre_rr_z_C_m
  y[79] = cse296;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse295)/cse296;  // load_transfer_ratio
  y[81] = cse36;  // slew_bearing_x_W_m
  y[82] = cse37;  // slew_bearing_y_W_m
  y[83] = cse38;  // slew_bearing_z_W_m
  y[84] = joint_slew_rad;  // joint_slew_rad
  y[85] = joint_boom_rad;  // joint_boom_rad
  y[86] = joint_arm_rad;  // joint_arm_rad
  y[87] = joint_tool_rad;  // joint_tool_rad
  y[88] = joint_slew_rate_radps;  // joint_slew_rate_radps
  y[89] = joint_boom_rate_radps;  // joint_boom_rate_radps
  y[90] = joint_arm_rate_radps;  // joint_arm_rate_radps
  y[91] = joint_tool_rate_radps;  // joint_tool_rate_radps
  y[92] = d_joint_slew_rate_radps;  // joint_slew_accel_radps2
  y[93] = d_joint_boom_rate_radps;  // joint_boom_accel_radps2
  y[94] = d_joint_arm_rate_radps;  // joint_arm_accel_radps2
  y[95] = d_joint_tool_rate_radps;  // joint_tool_accel_radps2
  y[96] = boom_cyl_position_m;  // boom_cyl_position_m
  y[97] = boom_cyl_velocity_mps;  // boom_cyl_velocity_mps
  y[98] = boom_lever_m;  // boom_lever_m
  y[99] = arm_cyl_position_m;  // arm_cyl_position_m
  y[100] = arm_cyl_velocity_mps;  // arm_cyl_velocity_mps
  y[101] = arm_lever_m;  // arm_lever_m
  y[102] = tool_cyl_position_m;  // tool_cyl_position_m
  y[103] = tool_cyl_velocity_mps;  // tool_cyl_velocity_mps
  y[104] = tool_lever_m;  // tool_lever_m
  y[105] = p_A_slew_Pa;  // p_A_slew_Pa
  y[106] = p_B_slew_Pa;  // p_B_slew_Pa
  y[107] = Q_A_slew_m3ps;  // Q_A_slew_m3ps
  y[108] = Q_B_slew_m3ps;  // Q_B_slew_m3ps
  y[109] = valve_slew;  // valve_slew
  y[110] = Q_A_slew_m3ps*p_A_slew_Pa + Q_B_slew_m3ps*p_B_slew_Pa;  // hydraulic_power_slew_W
  y[111] = slew_actuator_force;  // slew_actuator_force
  y[112] = slew_joint_torque_Nm;  // slew_joint_torque_Nm
  y[113] = p_A_boom_Pa;  // p_A_boom_Pa
  y[114] = p_B_boom_Pa;  // p_B_boom_Pa
  y[115] = Q_A_boom_m3ps;  // Q_A_boom_m3ps
  y[116] = Q_B_boom_m3ps;  // Q_B_boom_m3ps
  y[117] = valve_boom;  // valve_boom
  y[118] = Q_A_boom_m3ps*p_A_boom_Pa + Q_B_boom_m3ps*p_B_boom_Pa;  // hydraulic_power_boom_W
  y[119] = boom_actuator_force;  // boom_actuator_force
  y[120] = boom_joint_torque_Nm;  // boom_joint_torque_Nm
  y[121] = p_A_arm_Pa;  // p_A_arm_Pa
  y[122] = p_B_arm_Pa;  // p_B_arm_Pa
  y[123] = Q_A_arm_m3ps;  // Q_A_arm_m3ps
  y[124] = Q_B_arm_m3ps;  // Q_B_arm_m3ps
  y[125] = valve_arm;  // valve_arm
  y[126] = Q_A_arm_m3ps*p_A_arm_Pa + Q_B_arm_m3ps*p_B_arm_Pa;  // hydraulic_power_arm_W
  y[127] = arm_actuator_force;  // arm_actuator_force
  y[128] = arm_joint_torque_Nm;  // arm_joint_torque_Nm
  y[129] = p_A_tool_Pa;  // p_A_tool_Pa
  y[130] = p_B_tool_Pa;  // p_B_tool_Pa
  y[131] = Q_A_tool_m3ps;  // Q_A_tool_m3ps
  y[132] = Q_B_tool_m3ps;  // Q_B_tool_m3ps
  y[133] = valve_tool;  // valve_tool
  y[134] = Q_A_tool_m3ps*p_A_tool_Pa + Q_B_tool_m3ps*p_B_tool_Pa;  // hydraulic_power_tool_W
  y[135] = tool_actuator_force;  // tool_actuator_force
  y[136] = tool_joint_torque_Nm;  // tool_joint_torque_Nm
  y[137] = p_supply_Pa;  // p_supply_Pa
  y[138] = pump_flow_m3ps;  // pump_flow_m3ps
  y[139] = relief_flow_m3ps;  // relief_flow_m3ps
  y[140] = pump_motor_speed_radps;  // pump_motor_speed_radps
  y[141] = p_supply_Pa*pump_flow_m3ps;  // hydraulic_power_pump_W
  y[142] = c_slew*cse301 + slew_bearing_x_m;  // tool_tip_x_C_m
  y[143] = cse301*s_slew + slew_bearing_y_m;  // tool_tip_y_C_m
  y[144] = cse302 + derived131;  // tool_tip_z_C_m
  y[145] = R_W_tool_00*tool_length_m + p_W_tool_0;  // tool_tip_x_W_m
  y[146] = R_W_tool_10*tool_length_m + p_W_tool_1;  // tool_tip_y_W_m
  y[147] = R_W_tool_20*tool_length_m + p_W_tool_2;  // tool_tip_z_W_m
  y[148] = R_W_slew_01*cse303 + R_W_tool_00*v_tool_3 + R_W_tool_02*cse304;  // tool_tip_vx_W_mps
  y[149] = R_W_slew_11*cse303 + R_W_tool_10*v_tool_3 + R_W_tool_12*cse304;  // tool_tip_vy_W_mps
  y[150] = R_W_slew_21*cse303 + R_W_tool_20*v_tool_3 + R_W_tool_22*cse304;  // tool_tip_vz_W_mps
  y[151] = cse301;  // tool_reach_m
  y[152] = boom_pivot_height_m + cse302;  // tool_height_m
  y[153] = joint_arm_rad + joint_boom_rad + joint_tool_rad;  // tool_pitch_rad
  y[154] = -c_slew*cse356 + cse328*s_slew;  // base_force_x_C_N
  y[155] = -c_slew*cse328 - cse356*s_slew;  // base_force_y_C_N
  y[156] = -c_boom*cse355 - cse231 - cse335*slew_mass_kg - cse352*s_boom;  // base_force_z_C_N
  y[157] = -c_slew*cse363 + cse364*s_slew;  // base_moment_x_C_Nm
  y[158] = -c_slew*cse364 - cse363*s_slew;  // base_moment_y_C_Nm
  y[159] = -boom_pivot_radius_m*cse327 - c_boom*cse361 - cse227 - cse316*slew_izz_kgm2 - cse362*s_boom;  // base_moment_z_C_Nm
  y[160] = derived132*(arm_mass_kg*cse365 + boom_mass_kg*cse366 + chassis_mass_kg*x_W_m + cse276*front_axle_mass_kg + cse286*rear_axle_mass_kg + cse367*slew_mass_kg + cse368*tool_mass_kg);  // machine_com_x_W_m
  y[161] = derived132*(arm_mass_kg*cse369 + boom_mass_kg*cse370 + chassis_mass_kg*y_W_m + cse278*front_axle_mass_kg + cse288*rear_axle_mass_kg + cse371*slew_mass_kg + cse372*tool_mass_kg);  // machine_com_y_W_m
  y[162] = derived132*(arm_mass_kg*cse373 + boom_mass_kg*cse374 + chassis_mass_kg*z_W_m + cse280*front_axle_mass_kg + cse290*rear_axle_mass_kg + cse375*slew_mass_kg + cse376*tool_mass_kg);  // machine_com_z_W_m
  y[163] = cse381;  // energy_kinetic_J
  y[164] = cse434;  // energy_potential_J
  y[165] = cse381 + cse434;  // energy_mechanical_J
}

void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  (void)t;
  (void)u;
  (void)p;
  // the derivatives, then the outputs that read them, in one block of shared subexpressions
  double dx[kNumStates];
  // sines and cosines of the 10 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[13], x[17], x[37], x[38], x[39], x[40], x[3], x[4], x[5], x[36], 0.0, 0.0};
  alignas(32) double trig_sin[12];
  alignas(32) double trig_cos[12];
  detail::sin_cos<12>(trig_arg, trig_sin, trig_cos);
  const double derived98 = p[245];
  const double front_axle_roll_rad = x[13];
  const double c_front_axle_roll = trig_cos[0];
  const double derived93 = p[240];
  const double cse107 = c_front_axle_roll*derived93;
  const double h_front_axle_in_parent_2 = cse107;
  const double derived6 = p[153];
  const double front_axle_heave_m = x[12];
  const double cse21 = derived6 + front_axle_heave_m;
  const double derived97 = p[244];
  const double front_axle_mass_kg = p[12];
  const double cse110 = (cse21*cse21);
  const double cse111 = front_axle_mass_kg*(cse110 + derived97);
  const double cse112 = cse111 + 2.0*cse21*h_front_axle_in_parent_2;
  const double Ibar_front_axle_slider_in_parent_00 = cse112 + derived98;
  const double derived92 = p[239];
  const double rear_axle_roll_rad = x[17];
  const double c_rear_axle_roll = trig_cos[1];
  const double derived87 = p[234];
  const double cse100 = c_rear_axle_roll*derived87;
  const double h_rear_axle_in_parent_2 = cse100;
  const double derived8 = p[155];
  const double rear_axle_heave_m = x[16];
  const double cse23 = derived8 + rear_axle_heave_m;
  const double derived91 = p[238];
  const double rear_axle_mass_kg = p[13];
  const double cse103 = (cse23*cse23);
  const double cse104 = rear_axle_mass_kg*(cse103 + derived91);
  const double cse105 = cse104 + 2.0*cse23*h_rear_axle_in_parent_2;
  const double Ibar_rear_axle_slider_in_parent_00 = cse105 + derived92;
  const double derived81 = p[228];
  const double joint_slew_rad = x[37];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double cse51 = s_slew*slew_bearing_y_m;
  const double derived69 = p[216];
  const double joint_boom_rad = x[38];
  const double c_boom = trig_cos[3];
  const double joint_arm_rad = x[39];
  const double c_arm = trig_cos[4];
  const double derived57 = p[204];
  const double joint_tool_rad = x[40];
  const double s_tool = trig_sin[5];
  const double cse58 = derived57*s_tool;
  const double h_tool_in_parent_2 = cse58;
  const double s_arm = trig_sin[4];
  const double derived63 = p[210];
  const double derived58 = p[205];
  const double c_tool = trig_cos[5];
  const double cse57 = c_tool*derived57;
  const double h_tool_in_parent_0 = cse57 + derived58;
  const double cse64 = derived63 + h_tool_in_parent_0;
  const double cse67 = c_arm*h_tool_in_parent_2 + cse64*s_arm;
  const double h_arm_in_parent_2 = cse67;
  const double s_boom = trig_sin[3];
  const double derived68 = p[215];
  const double derived64 = p[211];
  const double cse63 = h_tool_in_parent_2*s_arm;
  const double cse65 = c_arm*cse64;
  const double cse66 = -cse63 + cse65;
  const double h_arm_in_parent_0 = cse66 + derived64;
  const double cse75 = derived68 + h_arm_in_parent_0;
  const double cse76 = c_boom*cse75 - h_arm_in_parent_2*s_boom;
  const double h_boom_in_parent_0 = cse76 + derived69;
  const double cse88 = 2.0*h_boom_in_parent_0;
  const double cse89 = cse51*cse88;
  const double slew_bearing_z_m = p[55];
  const double derived80 = p[227];
  const double derived70 = p[217];
  const double cse77 = c_boom*h_arm_in_parent_2 + cse75*s_boom;
  const double h_boom_in_parent_2 = cse77 + derived70;
  const double cse90 = derived80 + h_boom_in_parent_2;
  const double cse91 = 2.0*cse90*slew_bearing_z_m;
  const double c_slew = trig_cos[2];
  const double cse92 = (c_slew*c_slew);
  const double derived72 = p[219];
  const double boom_pivot_height_m = p[61];
  const double cse78 = 2.0*boom_pivot_height_m*cse77;
  const double boom_length_m = p[62];
  const double derived59 = p[206];
  const double derived60 = p[207];
  const double tool_inertia_kgm2 = p[73];
  const double Ibar_tool_in_parent_02 = -c_tool*derived59*s_tool + c_tool*s_tool*tool_inertia_kgm2 - derived60*s_tool;
  const double cse68 = Ibar_tool_in_parent_02*s_arm;
  const double cse59 = (c_tool*c_tool);
  const double cse60 = (s_tool*s_tool);
  const double Ibar_tool_in_parent_00 = cse59*tool_inertia_kgm2 + cse60*derived59;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse69 = Ibar_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse70 = c_arm*cse69 - cse68;
  const double cse71 = Ibar_tool_in_parent_02*c_arm;
  const double derived62 = p[209];
  const double cse61 = c_tool*derived60;
  const double cse62 = 2.0*cse61;
  const double Ibar_tool_in_parent_22 = cse59*derived59 + cse60*tool_inertia_kgm2 + cse62 + derived62;
  const double derived65 = p[212];
  const double cse72 = Ibar_tool_in_parent_22 + derived65;
  const double cse73 = cse71 - cse72*s_arm;
  const double Ibar_arm_in_parent_02 = -boom_length_m*cse67 + c_arm*cse73 + cse70*s_arm;
  const double cse79 = Ibar_arm_in_parent_02*s_boom;
  const double Ibar_arm_in_parent_00 = c_arm*cse70 - cse73*s_arm;
  const double cse80 = Ibar_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse81 = c_boom*cse80 - cse79;
  const double cse82 = Ibar_arm_in_parent_02*c_boom;
  const double derived67 = p[214];
  const double cse74 = 2.0*boom_length_m*cse66;
  const double Ibar_arm_in_parent_22 = c_arm*(c_arm*cse72 + cse68) + cse74 + derived67 + s_arm*(cse69*s_arm + cse71);
  const double derived71 = p[218];
  const double cse83 = Ibar_arm_in_parent_22 + derived71;
  const double cse84 = cse82 - cse83*s_boom;
  const double Ibar_boom_in_parent_00 = c_boom*cse81 + cse78 - cse84*s_boom + derived72;
  const double derived79 = p[226];
  const double cse93 = Ibar_boom_in_parent_00 + derived79;
  const double cse94 = (s_slew*s_slew);
  const double derived61 = p[208];
  const double Ibar_tool_in_parent_11 = cse62 + derived61;
  const double derived66 = p[213];
  const double Ibar_arm_in_parent_11 = Ibar_tool_in_parent_11 + cse74 + derived66;
  const double derived74 = p[221];
  const double boom_pivot_radius_m = p[60];
  const double cse85 = 2.0*boom_pivot_radius_m*cse76;
  const double Ibar_boom_in_parent_11 = Ibar_arm_in_parent_11 + cse78 + cse85 + derived74;
  const double cse95 = Ibar_boom_in_parent_11 + derived79;
  const double Ibar_slew_in_parent_00 = cse89 + cse91 + cse92*cse93 + cse94*cse95 + derived81;
  const double chassis_ixx_kgm2 = p[4];
  const double cog_to_front_axle_m = p[8];
  const double s_front_axle_roll = trig_sin[0];
  const double cse106 = -derived93*s_front_axle_roll;
  const double h_front_axle_in_parent_1 = cse106;
  const double Ibar_front_axle_slider_in_parent_01 = -cog_to_front_axle_m*h_front_axle_in_parent_1;
  const double derived9 = p[156];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse99 = -derived87*s_rear_axle_roll;
  const double h_rear_axle_in_parent_1 = cse99;
  const double Ibar_rear_axle_slider_in_parent_01 = -derived9*h_rear_axle_in_parent_1;
  const double derived82 = p[229];
  const double slew_bearing_x_m = p[53];
  const double cse48 = c_slew*slew_bearing_y_m;
  const double Ibar_slew_in_parent_01 = c_slew*cse93*s_slew - c_slew*cse95*s_slew - cse48*h_boom_in_parent_0 + derived82 - h_boom_in_parent_0*s_slew*slew_bearing_x_m;
  const double axle_izz_kgm2 = p[16];
  const double derived95 = p[242];
  const double cse108 = (s_front_axle_roll*s_front_axle_roll);
  const double cse109 = (c_front_axle_roll*c_front_axle_roll);
  const double Ibar_front_axle_in_parent_11 = axle_izz_kgm2*cse108 + cse109*derived95;
  const double Ibar_front_axle_slider_in_parent_11 = Ibar_front_axle_in_parent_11 + cse112;
  const double derived89 = p[236];
  const double cse101 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse102 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ibar_rear_axle_in_parent_11 = axle_izz_kgm2*cse101 + cse102*derived89;
  const double Ibar_rear_axle_slider_in_parent_11 = Ibar_rear_axle_in_parent_11 + cse105;
  const double derived84 = p[231];
  const double cse50 = c_slew*slew_bearing_x_m;
  const double cse97 = cse50*cse88;
  const double Ibar_slew_in_parent_11 = cse91 + cse92*cse95 + cse93*cse94 + cse97 + derived84;
  const double chassis_iyy_kgm2 = p[5];
  const double derived96 = p[243];
  const double Ibar_front_axle_slider_in_parent_02 = -cog_to_front_axle_m*h_front_axle_in_parent_2 - cse21*derived96;
  const double derived90 = p[237];
  const double Ibar_rear_axle_slider_in_parent_02 = -cse23*derived90 - derived9*h_rear_axle_in_parent_2;
  const double derived83 = p[230];
  const double derived73 = p[220];
  const double Ibar_boom_in_parent_02 = -boom_pivot_height_m*cse76 - boom_pivot_radius_m*cse77 + c_boom*cse84 + cse81*s_boom + derived73;
  const double cse86 = c_slew*h_boom_in_parent_0;
  const double cse96 = Ibar_boom_in_parent_02*c_slew - cse86*slew_bearing_z_m;
  const double Ibar_slew_in_parent_02 = -cse90*slew_bearing_x_m + cse96 + derived83;
  const double Ibar_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived95*s_front_axle_roll;
  const double Ibar_front_axle_slider_in_parent_12 = Ibar_front_axle_in_parent_12 - cse21*h_front_axle_in_parent_1;
  const double Ibar_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived89*s_rear_axle_roll;
  const double Ibar_rear_axle_slider_in_parent_12 = Ibar_rear_axle_in_parent_12 - cse23*h_rear_axle_in_parent_1;
  const double derived85 = p[232];
  const double cse87 = h_boom_in_parent_0*s_slew;
  const double cse98 = Ibar_boom_in_parent_02*s_slew - cse87*slew_bearing_z_m;
  const double Ibar_slew_in_parent_12 = -cse90*slew_bearing_y_m + cse98 + derived85;
  const double Ibar_front_axle_in_parent_22 = axle_izz_kgm2*cse109 + cse108*derived95;
  const double Ibar_front_axle_slider_in_parent_22 = Ibar_front_axle_in_parent_22 - cse110*front_axle_mass_kg + cse111;
  const double Ibar_rear_axle_in_parent_22 = axle_izz_kgm2*cse102 + cse101*derived89;
  const double Ibar_rear_axle_slider_in_parent_22 = Ibar_rear_axle_in_parent_22 - cse103*rear_axle_mass_kg + cse104;
  const double derived75 = p[222];
  const double Ibar_boom_in_parent_22 = c_boom*(c_boom*cse83 + cse79) + cse85 + derived75 + s_boom*(cse80*s_boom + cse82);
  const double derived86 = p[233];
  const double Ibar_slew_in_parent_22 = Ibar_boom_in_parent_22 + cse89 + cse97 + derived86;
  const double chassis_izz_kgm2 = p[6];
  const double h_front_axle_slider_in_parent_2 = cse21*front_axle_mass_kg + h_front_axle_in_parent_2;
  const double h_rear_axle_slider_in_parent_2 = cse23*rear_axle_mass_kg + h_rear_axle_in_parent_2;
  const double derived78 = p[225];
  const double h_slew_in_parent_2 = derived78 + h_boom_in_parent_2;
  const double cse301 = h_front_axle_slider_in_parent_2 + h_rear_axle_slider_in_parent_2 + h_slew_in_parent_2;
  const double derived77 = p[224];
  const double h_slew_in_parent_1 = cse87 + derived77;
  const double cse302 = h_front_axle_in_parent_1 + h_rear_axle_in_parent_1 + h_slew_in_parent_1;
  const double derived114 = p[261];
  const double derived115 = p[262];
  const double derived76 = p[223];
  const double h_slew_in_parent_0 = cse86 + derived76;
  const double derived116 = p[263];
  const double derived117 = p[264];
  const double derived94 = p[241];
  const double derived7 = p[154];
  const double cse22 = derived7 - front_axle_heave_m;
  const double derived118 = p[265];
  const double derived119 = p[266];
  const double derived88 = p[235];
  const double derived10 = p[157];
  const double cse24 = derived10 - rear_axle_heave_m;
  const double derived120 = p[267];
  const double derived121 = p[268];
  const double cse52 = cse50 + cse51;
  const double slew_izz_kgm2 = p[58];
  const double cse303 = Ibar_boom_in_parent_22 + slew_izz_kgm2;
  const double cse304 = -cse77;
  const double cse305 = cse304*s_slew;
  const double derived122 = p[269];
  const double cse53 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double cse54 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse306 = -Ibar_arm_in_parent_11 - cse53*h_arm_in_parent_2 + cse54*cse75 + derived122;
  const double cse307 = c_slew*cse304;
  const double cse49 = -cse48 + s_slew*slew_bearing_x_m;
  const double cse308 = -cse67;
  const double cse309 = c_boom*cse66 + cse308*s_boom;
  const double cse310 = c_boom*cse308 - cse66*s_boom;
  const double cse311 = cse310*s_slew;
  const double derived123 = p[270];
  const double cse312 = boom_length_m*cse63;
  const double cse313 = boom_length_m*cse65;
  const double cse314 = -Ibar_tool_in_parent_11 + cse308*cse53 + cse312 - cse313 + cse54*cse66 + derived123;
  const double cse315 = c_slew*cse310;
  const double cse316 = Ibar_tool_in_parent_11 + derived65;
  const double cse317 = c_arm*cse57 - cse58*s_arm;
  const double cse318 = -c_arm*cse58 - cse57*s_arm;
  const double cse319 = c_boom*cse317 + cse318*s_boom;
  const double cse320 = c_boom*cse318 - cse317*s_boom;
  const double cse321 = cse320*s_slew;
  const double derived125 = p[272];
  const double derived124 = p[271];
  const double cse322 = s_arm*s_tool;
  const double cse323 = cse322*derived124;
  const double cse324 = c_arm*c_tool*derived124;
  const double cse325 = cse317*cse54 + cse318*cse53 + cse323 - cse324 - cse61 + derived125;
  const double cse326 = c_slew*cse320;
  const double cse327 = cse61 + derived59;
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived101 = p[248];
  const double derived99 = p[246];
  const double yaw_rad = x[3];
  const double c_yaw = trig_cos[6];
  const double pitch_rad = x[4];
  const double s_pitch = trig_sin[7];
  const double roll_rad = x[5];
  const double s_roll = trig_sin[8];
  const double c_roll = trig_cos[8];
  const double s_yaw = trig_sin[6];
  const double cse10 = c_roll*s_yaw;
  const double cse11 = -c_yaw*s_pitch*s_roll + cse10;
  const double cse12 = -cse11;
  const double cse13 = s_roll*s_yaw;
  const double cse14 = c_roll*c_yaw;
  const double cse17 = cse13*s_pitch + cse14;
  const double derived100 = p[247];
  const double c_pitch = trig_cos[7];
  const double cse19 = c_pitch*s_roll;
  const double cse117 = cse19*derived100;
  const double cse118 = cse117 + cse12*derived99 - cse17*derived101;
  const double cse119 = cse118 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_4 = cse119;
  const double cse15 = cse13 + cse14*s_pitch;
  const double cse18 = -c_yaw*s_roll + cse10*s_pitch;
  const double cse20 = c_pitch*c_roll;
  const double cse120 = cse20*derived100;
  const double cse121 = cse120 + cse15*derived99 - cse18*derived101;
  const double a_front_axle_slider_5 = cse121;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse22*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double cse124 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + cse124;
  const double derived103 = p[250];
  const double R_W_front_axle_slider_01 = cse12;
  const double R_W_front_axle_slider_02 = cse15;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_11 = cse17;
  const double R_W_front_axle_slider_12 = cse18;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_21 = cse19;
  const double R_W_front_axle_slider_22 = cse20;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double cse9 = c_pitch*c_yaw;
  const double R_W_front_axle_slider_00 = cse9;
  const double cse16 = c_pitch*s_yaw;
  const double R_W_front_axle_slider_10 = cse16;
  const double R_W_rear_axle_slider_01 = cse12;
  const double R_W_rear_axle_slider_02 = cse15;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_11 = cse17;
  const double R_W_rear_axle_slider_12 = cse18;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_21 = cse19;
  const double R_W_rear_axle_slider_22 = cse20;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse9;
  const double R_W_rear_axle_slider_10 = cse16;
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
  const double derived104 = p[251];
  const double derived105 = p[252];
  const double derived106 = p[253];
  const double derived107 = p[254];
  const double derived108 = p[255];
  const double derived109 = p[256];
  const double derived110 = p[257];
  const double derived111 = p[258];
  const double derived12 = p[159];
  const double derived13 = p[160];
  const double drive_torque_fl_Nm = u[1];
  const double drive_torque_fr_Nm = u[2];
  const double drive_torque_rl_Nm = u[3];
  const double drive_torque_rr_Nm = u[4];
  const double z_W_m = x[2];
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse20*cse21 + z_W_m;
  const double p_W_rear_axle_slider_2 = cse20*cse23 - derived9*s_pitch + z_W_m;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double c_road_wheel = trig_cos[9];
  const double s_road_wheel = trig_sin[9];
  const double tan_road_wheel = s_road_wheel/c_road_wheel;
  const double cse7 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse8 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse8/(-cse7 + wheelbase_m);
  const double tan_steer_fr = cse8/(cse7 + wheelbase_m);
  const double cse25 = -s_pitch;
  const double tire_R_W_axle_20_fl = cse25;
  const double tire_R_W_axle_20_fr = cse25;
  const double tire_R_W_axle_20_rl = cse25;
  const double tire_R_W_axle_20_rr = cse25;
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
  const double v_front_axle_slider_3 = cse21*wy_B_radps + vx_B_mps;
  const double rear_axle_roll_rate_radps = x[19];
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double v_rear_axle_slider_4 = cse24*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[158];
  const double rear_axle_heave_rate_mps = x[18];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_slider_3 = cse23*wy_B_radps + vx_B_mps;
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
  const detail::v4d tire_t20 = derived104*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived105 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived106*(tire_slip_y*tire_slip_y)*tire_t23 + derived107*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived108*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
  const detail::v4d tire_t28 = tire_long_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_x_mps = (-tire_slip_speed_mps*tire_t24 - tire_t22*tire_t26)/(tire_slip_speed_mps*tire_t28 + tire_t26);  // [m/s]
  const detail::v4d tire_t29 = tire_defl_y_m*tire_lat_stiffness_npm;
  const detail::v4d tire_t30 = tire_cornering_stiffness_per_load*tire_t25;
  const detail::v4d tire_t31 = tire_lat_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_y_mps = (-tire_contact_vy_mps*tire_t30 - tire_slip_speed_mps*tire_t29)/(tire_slip_speed_mps*tire_t31 + tire_t30);  // [m/s]
  const detail::v4d tire_Fx_N = tire_defl_rate_x_mps*tire_t28 + tire_t24;  // [N] each lane tire force along the wheel heading
  const detail::v4d tire_Fy_N = tire_defl_rate_y_mps*tire_t31 + tire_t29;  // [N] each lane tire force to the wheel's left
  const detail::v4d tire_brake_bristle_rate_radps = -derived109*tire_bristle_rad*detail::v4_sqrt(tire_t19 + (1.0/10000000000.0)) + tire_omega_radps;  // [rad/s]
  const detail::v4d tire_brake_acting_torque_Nm = derived109*tire_brake_Nm*(brake_damping_time_s*tire_brake_bristle_rate_radps + tire_bristle_rad);  // [N m] each lane brake torque (against positive spin)
  const detail::v4d tire_wheel_accel_radps2 = derived111*(-derived110*tire_Fz_N*tire_omega_radps/detail::v4_sqrt(tire_t19 + (1.0/100.0)) - tire_Fx_N*tire_rolling_radius_m - tire_brake_acting_torque_Nm + tire_drive_Nm);  // [rad/s^2]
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
  const double cse273 = derived103*v_front_axle_0;
  const double cse274 = derived93*v_front_axle_slider_3;
  const double cse275 = derived95*v_front_axle_1;
  const double cse276 = axle_izz_kgm2*v_front_axle_2;
  const double cse277 = cse273*v_front_axle_5 + cse274*v_front_axle_2 + cse275*v_front_axle_2 - cse276*v_front_axle_1;
  const double cse278 = -a_front_axle_4*derived103 + cse277 + tire_moment_x_A_fl_Nm + tire_moment_x_A_fr_Nm;
  const double f_front_axle_0 = -cse278;
  const double tire_force_y_A_fl_N = tire_force_y_A_N[0];  // [N]
  const double tire_force_y_A_fr_N = tire_force_y_A_N[1];  // [N]
  const double cse280 = derived93*v_front_axle_1;
  const double cse287 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse288 = front_axle_mass_kg*v_front_axle_5;
  const double cse289 = cse280*v_front_axle_2 + cse287*v_front_axle_2 - cse288*v_front_axle_0;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg + cse289 - tire_force_y_A_fl_N - tire_force_y_A_fr_N;
  const double cse125 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - cse125;
  const double tire_force_z_A_fl_N = tire_force_z_A_N[0];  // [N]
  const double tire_force_z_A_fr_N = tire_force_z_A_N[1];  // [N]
  const double cse290 = cse287*v_front_axle_1;
  const double cse291 = derived93*(v_front_axle_1*v_front_axle_1);
  const double cse292 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg - cse290 - cse291 + cse292*derived103 + front_axle_mass_kg*v_front_axle_0*v_front_axle_4 - tire_force_z_A_fl_N - tire_force_z_A_fr_N;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double cse127 = cse118 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_4 = cse127;
  const double a_rear_axle_slider_5 = cse121;
  const double cse130 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + cse130;
  const double derived102 = p[249];
  const double tire_moment_x_A_rl_Nm = tire_moment_x_A_Nm[2];  // [N m]
  const double tire_moment_x_A_rr_Nm = tire_moment_x_A_Nm[3];  // [N m]
  const double cse252 = derived102*v_rear_axle_0;
  const double cse253 = derived87*v_rear_axle_slider_3;
  const double cse254 = derived89*v_rear_axle_1;
  const double cse255 = axle_izz_kgm2*v_rear_axle_2;
  const double cse256 = cse252*v_rear_axle_5 + cse253*v_rear_axle_2 + cse254*v_rear_axle_2 - cse255*v_rear_axle_1;
  const double cse257 = -a_rear_axle_4*derived102 + cse256 + tire_moment_x_A_rl_Nm + tire_moment_x_A_rr_Nm;
  const double f_rear_axle_0 = -cse257;
  const double tire_force_y_A_rl_N = tire_force_y_A_N[2];  // [N]
  const double tire_force_y_A_rr_N = tire_force_y_A_N[3];  // [N]
  const double cse259 = derived87*v_rear_axle_1;
  const double cse266 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse267 = rear_axle_mass_kg*v_rear_axle_5;
  const double cse268 = cse259*v_rear_axle_2 + cse266*v_rear_axle_2 - cse267*v_rear_axle_0;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse268 - tire_force_y_A_rl_N - tire_force_y_A_rr_N;
  const double cse131 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - cse131;
  const double tire_force_z_A_rl_N = tire_force_z_A_N[2];  // [N]
  const double tire_force_z_A_rr_N = tire_force_z_A_N[3];  // [N]
  const double cse269 = cse266*v_rear_axle_1;
  const double cse270 = derived87*(v_rear_axle_1*v_rear_axle_1);
  const double cse271 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg - cse269 - cse270 + cse271*derived102 + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4 - tire_force_z_A_rl_N - tire_force_z_A_rr_N;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double joint_slew_rate_radps = x[41];
  const double cse46 = c_slew*wy_B_radps;
  const double cse47 = s_slew*wx_B_radps;
  const double v_slew_1 = cse46 - cse47;
  const double cse132 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_0 = cse132;
  const double cse113 = derived100*s_pitch;
  const double cse114 = cse16*derived101;
  const double cse136 = c_pitch*c_yaw*derived99 - cse113 - cse114;
  const double v_slew_3 = c_slew*vx_B_mps + cse46*slew_bearing_z_m - cse47*slew_bearing_z_m + cse49*wz_B_radps + s_slew*vy_B_mps;
  const double cse138 = joint_slew_rate_radps*v_slew_3;
  const double cse139 = c_slew*cse118 - cse136*s_slew - cse138;
  const double a_slew_4 = cse139;
  const double joint_boom_rate_radps = x[42];
  const double cse44 = c_slew*wx_B_radps;
  const double cse45 = s_slew*wy_B_radps;
  const double v_slew_0 = cse44 + cse45;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse140 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_0 = a_slew_0*c_boom + cse140;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse141 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_2 = -a_slew_0*s_boom - cse141;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse144 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_0 = a_boom_0*c_arm + a_boom_2*s_arm + cse144;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse145 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_2 = -a_boom_0*s_arm + a_boom_2*c_arm - cse145;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse149 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_0 = a_arm_0*c_tool + a_arm_2*s_tool + cse149;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double arm_length_m = p[66];
  const double v_slew_4 = c_slew*vy_B_mps - cse44*slew_bearing_z_m - cse45*slew_bearing_z_m + cse52*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double v_boom_3 = c_boom*v_slew_3 + cse53*v_slew_1 + s_boom*v_slew_5;
  const double v_boom_5 = c_boom*v_slew_5 + cse54*v_slew_1 - s_boom*v_slew_3;
  const double cse55 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse55*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse55 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse56 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse56 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse154 = derived57*v_tool_4;
  const double cse155 = derived59*v_tool_2;
  const double cse156 = cse154 + cse155;
  const double cse157 = derived57*v_tool_5;
  const double cse158 = -cse157 + derived59*v_tool_1;
  const double cse159 = derived57*v_tool_1;
  const double tool_mass_kg = p[71];
  const double cse160 = tool_mass_kg*v_tool_5;
  const double cse161 = cse159 - cse160;
  const double cse162 = derived57*v_tool_2;
  const double cse163 = tool_mass_kg*v_tool_4;
  const double cse164 = cse162 + cse163;
  const double cse165 = -cse156*v_tool_1 + cse158*v_tool_2 + cse161*v_tool_4 + cse164*v_tool_5;
  const double f_tool_0 = a_tool_0*tool_inertia_kgm2 + cse165;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse150 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_2 = -a_arm_0*s_tool + a_arm_2*c_tool - cse150;
  const double a_boom_4 = -a_slew_0*boom_pivot_height_m + a_slew_4;
  const double a_arm_4 = a_boom_2*boom_length_m + a_boom_4;
  const double a_tool_4 = a_arm_2*arm_length_m + a_arm_4;
  const double tool_length_m = p[70];
  const double R_W_slew_01 = c_slew*cse12 - cse9*s_slew;
  const double tool_force_x_W_N = u[14];
  const double cse171 = R_W_slew_01*tool_force_x_W_N;
  const double R_W_slew_11 = c_slew*cse17 - cse16*s_slew;
  const double tool_force_y_W_N = u[15];
  const double cse172 = R_W_slew_11*tool_force_y_W_N;
  const double R_W_slew_21 = c_slew*cse19 + s_pitch*s_slew;
  const double tool_force_z_W_N = u[16];
  const double cse173 = R_W_slew_21*tool_force_z_W_N;
  const double cse174 = cse171 + cse172 + cse173;
  const double v_tool_3 = c_tool*v_arm_3 - cse56*s_tool + s_tool*v_arm_5;
  const double cse167 = tool_inertia_kgm2*v_tool_0;
  const double cse175 = -cse157*v_tool_0 + cse162*v_tool_3 - cse167*v_tool_1 + derived59*v_tool_0*v_tool_1;
  const double cse176 = -cse174*tool_length_m + cse175;
  const double f_tool_2 = a_tool_2*derived59 + a_tool_4*derived57 + cse176;
  const double cse184 = derived63*v_arm_4;
  const double cse185 = derived65*v_arm_2;
  const double cse186 = cse184 + cse185;
  const double cse187 = derived63*v_arm_5;
  const double cse188 = -cse187 + derived65*v_arm_1;
  const double arm_mass_kg = p[67];
  const double cse189 = arm_mass_kg*v_arm_5;
  const double cse190 = cse189 - derived63*v_arm_1;
  const double cse191 = arm_mass_kg*v_arm_4;
  const double cse192 = derived63*v_arm_2;
  const double cse193 = cse191 + cse192;
  const double cse194 = -cse186*v_arm_1 + cse188*v_arm_2 - cse190*v_arm_4 + cse193*v_arm_5;
  const double f_arm_0 = a_arm_0*segment_axial_inertia_kgm2 + c_tool*f_tool_0 + cse194 - f_tool_2*s_tool;
  const double cse179 = cse160*v_tool_0;
  const double cse180 = cse174 + cse179 - derived57*v_tool_0*v_tool_1 - tool_mass_kg*v_tool_2*v_tool_3;
  const double f_tool_4 = a_tool_2*derived57 + a_tool_4*tool_mass_kg - cse180;
  const double cse201 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse202 = -cse187*v_arm_0 + cse192*v_arm_3 - cse201*v_arm_1 + derived65*v_arm_0*v_arm_1;
  const double f_arm_2 = a_arm_2*derived65 + a_arm_4*derived63 + arm_length_m*f_tool_4 + c_tool*f_tool_2 + cse202 + f_tool_0*s_tool;
  const double cse208 = derived68*v_boom_4;
  const double cse209 = derived71*v_boom_2;
  const double cse210 = cse208 + cse209;
  const double cse211 = derived68*v_boom_5;
  const double cse212 = -cse211 + derived71*v_boom_1;
  const double boom_mass_kg = p[63];
  const double cse213 = boom_mass_kg*v_boom_5;
  const double cse214 = cse213 - derived68*v_boom_1;
  const double cse215 = boom_mass_kg*v_boom_4;
  const double cse216 = derived68*v_boom_2;
  const double cse217 = cse215 + cse216;
  const double cse218 = -cse210*v_boom_1 + cse212*v_boom_2 - cse214*v_boom_4 + cse217*v_boom_5;
  const double f_boom_0 = a_boom_0*segment_axial_inertia_kgm2 + c_arm*f_arm_0 + cse218 - f_arm_2*s_arm;
  const double cse204 = arm_mass_kg*v_arm_3;
  const double cse205 = derived63*v_arm_1;
  const double cse206 = -cse189*v_arm_0 + cse204*v_arm_2 + cse205*v_arm_0;
  const double f_arm_4 = a_arm_2*derived63 + a_arm_4*arm_mass_kg + cse206 + f_tool_4;
  const double cse225 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse226 = -cse211*v_boom_0 + cse216*v_boom_3 - cse225*v_boom_1 + derived71*v_boom_0*v_boom_1;
  const double f_boom_2 = a_boom_2*derived71 + a_boom_4*derived68 + boom_length_m*f_arm_4 + c_arm*f_arm_2 + cse226 + f_arm_0*s_arm;
  const double cse228 = boom_mass_kg*v_boom_3;
  const double cse229 = derived68*v_boom_1;
  const double cse230 = -cse213*v_boom_0 + cse228*v_boom_2 + cse229*v_boom_0;
  const double f_boom_4 = a_boom_2*derived68 + a_boom_4*boom_mass_kg + cse230 + f_arm_4;
  const double cse232 = derived79*v_slew_1;
  const double cse233 = derived80*v_slew_3;
  const double cse234 = cse232*v_slew_2 + cse233*v_slew_2 - derived80*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_0 = a_slew_0*derived79 - a_slew_4*derived80 - boom_pivot_height_m*f_boom_4 + c_boom*f_boom_0 - cse234 - f_boom_2*s_boom;
  const double cse133 = joint_slew_rate_radps*v_slew_0;
  const double cse134 = -cse133;
  const double a_slew_1 = cse134;
  const double cse135 = joint_slew_rate_radps*v_slew_4;
  const double cse137 = c_slew*cse136 + cse118*s_slew + cse135;
  const double a_slew_3 = cse137;
  const double a_slew_5 = cse121;
  const double cse143 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_5 = a_slew_1*cse54 - a_slew_3*s_boom + a_slew_5*c_boom + cse143;
  const double cse142 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_3 = a_slew_1*cse53 + a_slew_3*c_boom + a_slew_5*s_boom + cse142;
  const double cse147 = a_slew_1*boom_length_m;
  const double cse148 = joint_arm_rate_radps*v_arm_3;
  const double a_arm_5 = -a_boom_3*s_arm + a_boom_5*c_arm - c_arm*cse147 - cse148;
  const double cse146 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_3 = a_boom_3*c_arm + a_boom_5*s_arm + cse146 - cse147*s_arm;
  const double cse152 = a_slew_1*arm_length_m;
  const double cse153 = joint_tool_rate_radps*v_tool_3;
  const double a_tool_5 = -a_arm_3*s_tool + a_arm_5*c_tool - c_tool*cse152 - cse153;
  const double R_W_slew_00 = c_slew*cse9 + cse12*s_slew;
  const double R_W_slew_02 = cse15;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double R_W_slew_10 = c_slew*cse16 + cse17*s_slew;
  const double R_W_slew_12 = cse18;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_20 = -c_slew*s_pitch + cse19*s_slew;
  const double R_W_slew_22 = cse20;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double cse166 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse168 = -cse154*v_tool_0 - cse155*v_tool_0 + cse159*v_tool_3 + cse167*v_tool_2;
  const double cse169 = cse166*tool_length_m + cse168;
  const double cse170 = a_slew_1*derived59 - a_tool_5*derived57 + cse169;
  const double f_tool_1 = cse170;
  const double cse181 = tool_mass_kg*v_tool_3;
  const double cse182 = cse181*v_tool_1;
  const double cse183 = cse166 + cse182 - derived57*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double f_tool_5 = -a_slew_1*derived57 + a_tool_5*tool_mass_kg - cse183;
  const double cse195 = c_tool*f_tool_5;
  const double cse151 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_3 = a_arm_3*c_tool + a_arm_5*s_tool + cse151 - cse152*s_tool;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double cse177 = cse163*v_tool_2 + derived57*(v_tool_1*v_tool_1) + derived57*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse178 = R_W_tool_00*tool_force_x_W_N + R_W_tool_10*tool_force_y_W_N + R_W_tool_20*tool_force_z_W_N + cse177;
  const double f_tool_3 = a_tool_3*tool_mass_kg - cse178;
  const double cse196 = f_tool_3*s_tool;
  const double cse197 = cse184*v_arm_0;
  const double cse198 = cse185*v_arm_0;
  const double cse199 = cse197 + cse198 - derived63*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse200 = a_arm_5*derived63 - a_slew_1*derived65 + arm_length_m*cse195 + arm_length_m*cse196 + cse199 - f_tool_1;
  const double f_arm_1 = -cse200;
  const double cse207 = cse191*v_arm_0 + cse192*v_arm_0 - cse204*v_arm_1;
  const double f_arm_5 = a_arm_5*arm_mass_kg - a_slew_1*derived63 + cse195 + cse196 + cse207;
  const double cse219 = c_arm*f_arm_5;
  const double cse203 = -arm_mass_kg*v_arm_1*v_arm_5 + cse191*v_arm_2 + derived63*(v_arm_1*v_arm_1) + derived63*(v_arm_2*v_arm_2);
  const double f_arm_3 = a_arm_3*arm_mass_kg + c_tool*f_tool_3 - cse203 - f_tool_5*s_tool;
  const double cse220 = f_arm_3*s_arm;
  const double cse221 = cse208*v_boom_0;
  const double cse222 = cse209*v_boom_0;
  const double cse223 = cse221 + cse222 - derived68*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse224 = a_boom_5*derived68 - a_slew_1*derived71 + boom_length_m*cse219 + boom_length_m*cse220 + cse223 - f_arm_1;
  const double f_boom_1 = -cse224;
  const double cse227 = -boom_mass_kg*v_boom_1*v_boom_5 + cse215*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double f_boom_3 = a_boom_3*boom_mass_kg + c_arm*f_arm_3 - cse227 - f_arm_5*s_arm;
  const double cse231 = cse215*v_boom_0 + cse216*v_boom_0 - cse228*v_boom_1;
  const double f_boom_5 = a_boom_5*boom_mass_kg - a_slew_1*derived68 + cse219 + cse220 + cse231;
  const double cse235 = derived79*v_slew_0;
  const double cse236 = derived80*v_slew_1;
  const double cse237 = derived80*v_slew_4;
  const double cse238 = cse235*v_slew_2 + cse236*v_slew_5 - cse237*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_1 = a_slew_1*derived79 + a_slew_3*derived80 + cse238 + cse53*f_boom_3 + cse54*f_boom_5 + f_boom_1;
  const double slew_mass_kg = p[56];
  const double cse241 = derived80*v_slew_0;
  const double cse242 = slew_mass_kg*v_slew_4;
  const double cse248 = slew_mass_kg*v_slew_5;
  const double cse249 = cse241*v_slew_2 - cse242*v_slew_2 + cse248*v_slew_1;
  const double f_slew_3 = a_slew_1*derived80 + a_slew_3*slew_mass_kg + c_boom*f_boom_3 + cse249 - f_boom_5*s_boom;
  const double cse244 = slew_mass_kg*v_slew_3;
  const double cse250 = cse236*v_slew_2 + cse244*v_slew_2 - cse248*v_slew_0;
  const double f_slew_4 = -a_slew_0*derived80 + a_slew_4*slew_mass_kg + cse250 + f_boom_4;
  const double cse251 = cse242*v_slew_0 - cse244*v_slew_1 - derived80*(v_slew_0*v_slew_0) - derived80*(v_slew_1*v_slew_1);
  const double f_slew_5 = a_slew_5*slew_mass_kg + c_boom*f_boom_5 + cse251 + f_boom_3*s_boom;
  const double cse122 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_1 = cse122;
  const double cse115 = -cse113 - cse114 + cse9*derived99;
  const double cse116 = cse115 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_3 = cse116;
  const double tire_force_x_A_fl_N = tire_force_x_A_N[0];  // [N]
  const double tire_force_x_A_fr_N = tire_force_x_A_N[1];  // [N]
  const double cse285 = cse273*v_front_axle_2;
  const double cse283 = front_axle_mass_kg*v_front_axle_4;
  const double cse286 = cse283*v_front_axle_2;
  const double f_front_axle_3 = a_front_axle_1*derived93 + a_front_axle_slider_3*front_axle_mass_kg - cse285 - cse286 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5 - tire_force_x_A_fl_N - tire_force_x_A_fr_N;
  const double tire_moment_y_A_fl_Nm = tire_moment_y_A_Nm[0];  // [N m]
  const double tire_moment_y_A_fr_Nm = tire_moment_y_A_Nm[1];  // [N m]
  const double cse279 = derived103*v_front_axle_4;
  const double cse281 = derived94*v_front_axle_0;
  const double cse282 = -cse276*v_front_axle_0 + cse279*v_front_axle_2 + cse280*v_front_axle_5 + cse281*v_front_axle_2;
  const double f_front_axle_1 = a_front_axle_1*derived95 + a_front_axle_slider_3*derived93 + cse282 - tire_moment_y_A_fl_Nm - tire_moment_y_A_fr_Nm;
  const double cse123 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_2 = cse123;
  const double tire_moment_z_A_fl_Nm = tire_moment_z_A_Nm[0];  // [N m]
  const double tire_moment_z_A_fr_Nm = tire_moment_z_A_Nm[1];  // [N m]
  const double cse284 = v_front_axle_0*(derived103*v_front_axle_slider_3 - derived94*v_front_axle_1) + v_front_axle_1*(-derived93*v_front_axle_4 + derived95*v_front_axle_0) + v_front_axle_4*(-derived103*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse283 + derived93*v_front_axle_0);
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 + cse284 - tire_moment_z_A_fl_Nm - tire_moment_z_A_fr_Nm;
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse293 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse293;
  const double cse128 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_1 = cse128;
  const double cse126 = cse115 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_3 = cse126;
  const double tire_force_x_A_rl_N = tire_force_x_A_N[2];  // [N]
  const double tire_force_x_A_rr_N = tire_force_x_A_N[3];  // [N]
  const double cse264 = cse252*v_rear_axle_2;
  const double cse262 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse265 = cse262*v_rear_axle_2;
  const double f_rear_axle_3 = a_rear_axle_1*derived87 + a_rear_axle_slider_3*rear_axle_mass_kg - cse264 - cse265 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5 - tire_force_x_A_rl_N - tire_force_x_A_rr_N;
  const double tire_moment_y_A_rl_Nm = tire_moment_y_A_Nm[2];  // [N m]
  const double tire_moment_y_A_rr_Nm = tire_moment_y_A_Nm[3];  // [N m]
  const double cse258 = derived102*v_rear_axle_4;
  const double cse260 = derived88*v_rear_axle_0;
  const double cse261 = -cse255*v_rear_axle_0 + cse258*v_rear_axle_2 + cse259*v_rear_axle_5 + cse260*v_rear_axle_2;
  const double f_rear_axle_1 = a_rear_axle_1*derived89 + a_rear_axle_slider_3*derived87 + cse261 - tire_moment_y_A_rl_Nm - tire_moment_y_A_rr_Nm;
  const double cse129 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_2 = cse129;
  const double tire_moment_z_A_rl_Nm = tire_moment_z_A_Nm[2];  // [N m]
  const double tire_moment_z_A_rr_Nm = tire_moment_z_A_Nm[3];  // [N m]
  const double cse263 = v_rear_axle_0*(derived102*v_rear_axle_slider_3 - derived88*v_rear_axle_1) + v_rear_axle_1*(-derived87*v_rear_axle_4 + derived89*v_rear_axle_0) + v_rear_axle_4*(-derived102*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse262 + derived87*v_rear_axle_0);
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 + cse263 - tire_moment_z_A_rl_Nm - tire_moment_z_A_rr_Nm;
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse272 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse272;
  const double cse328 = c_slew*f_slew_3;
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double cse239 = cse232 + cse233;
  const double cse240 = cse235 - cse237;
  const double cse243 = cse241 - cse242;
  const double cse245 = cse236 + cse244;
  const double cse246 = -cse239*v_slew_0 + cse240*v_slew_1 + cse243*v_slew_3 + cse245*v_slew_4;
  const double cse247 = boom_pivot_radius_m*f_boom_4 + c_boom*f_boom_2 + cse246 + f_boom_0*s_boom;
  const double f_slew_2 = cse247;
  const double chassis_mass_kg = p[3];
  const double cse329 = vz_B_mps*wy_B_radps;
  const double cse330 = vx_B_mps*wz_B_radps;
  const double cse331 = vy_B_mps*wx_B_radps;
  const double bump_stop_rate_npm2 = p[27];
  const double damper_compression_degression_spm = p[24];
  const double damper_compression_nspm = p[23];
  const double damper_expansion_degression_spm = p[26];
  const double damper_expansion_nspm = p[25];
  const double derived4 = p[151];
  const double derived5 = p[152];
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
  const double arm_bristle_m = x[60];
  const double derived25 = p[172];
  const double derived26 = p[173];
  const double derived27 = p[174];
  const double derived28 = p[175];
  const double arm_cyl_length_m = std::sqrt(-2.0*derived27*(c_arm*derived25 - derived26*s_arm) + derived28);  // [m] pin-to-pin length
  const double derived29 = p[176];
  const double arm_cyl_position_m = arm_cyl_length_m + derived29;  // [m] piston position from fully retracted
  const double arm_lever_m = derived27*(c_arm*derived26 + derived25*s_arm)/arm_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double arm_cyl_velocity_mps = arm_lever_m*joint_arm_rate_radps;  // [m/s] piston velocity
  const double boom_bristle_m = x[59];
  const double derived16 = p[163];
  const double derived17 = p[164];
  const double derived18 = p[165];
  const double derived19 = p[166];
  const double boom_cyl_length_m = std::sqrt(-2.0*derived18*(c_boom*derived16 - derived17*s_boom) + derived19);  // [m] pin-to-pin length
  const double derived20 = p[167];
  const double boom_cyl_position_m = boom_cyl_length_m + derived20;  // [m] piston position from fully retracted
  const double boom_lever_m = derived18*(c_boom*derived17 + derived16*s_boom)/boom_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double boom_cyl_velocity_mps = boom_lever_m*joint_boom_rate_radps;  // [m/s] piston velocity
  const double cyl_bristle_damping_nspm = p[110];
  const double cyl_bristle_stiffness_npm = p[109];
  const double cyl_coulomb_N = p[105];
  const double cyl_stiction_N = p[106];
  const double cyl_stribeck_speed_mps = p[107];
  const double cyl_viscous_nspm = p[108];
  const double cylinder_stop_damping_nspm = p[102];
  const double cylinder_stop_stiffness_npm = p[101];
  const double derived15 = p[162];
  const double derived21 = p[168];
  const double derived22 = p[169];
  const double derived24 = p[171];
  const double derived30 = p[177];
  const double derived31 = p[178];
  const double derived33 = p[180];
  const double derived39 = p[186];
  const double derived40 = p[187];
  const double derived56 = p[203];
  const double p_A_arm_Pa = x[54];
  const double p_A_boom_Pa = x[51];
  const double p_A_slew_Pa = x[48];
  const double p_A_tool_Pa = x[57];
  const double p_B_arm_Pa = x[55];
  const double p_B_boom_Pa = x[52];
  const double p_B_slew_Pa = x[49];
  const double p_B_tool_Pa = x[58];
  const double slew_bristle_damping_Nmsprad = p[116];
  const double slew_bristle_rad = x[62];
  const double slew_bristle_stiffness_Nmprad = p[115];
  const double slew_coulomb_Nm = p[111];
  const double slew_max_rad = p[76];
  const double slew_min_rad = p[75];
  const double slew_stiction_Nm = p[112];
  const double slew_stop_damping_Nmsprad = p[104];
  const double slew_stop_stiffness_Nmprad = p[103];
  const double slew_stribeck_speed_radps = p[113];
  const double slew_viscous_Nmsprad = p[114];
  const double tool_bristle_m = x[61];
  const double derived38 = p[185];
  const double derived34 = p[181];
  const double derived35 = p[182];
  const double derived36 = p[183];
  const double derived37 = p[184];
  const double tool_cyl_length_m = std::sqrt(-2.0*derived36*(c_tool*derived34 - derived35*s_tool) + derived37);  // [m] pin-to-pin length
  const double tool_cyl_position_m = derived38 + tool_cyl_length_m;  // [m] piston position from fully retracted
  const double tool_lever_m = derived36*(c_tool*derived35 + derived34*s_tool)/tool_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double tool_cyl_velocity_mps = joint_tool_rate_radps*tool_lever_m;  // [m/s] piston velocity
  // lane group joint: slew, boom, arm, tool computed together (detail::v4d)
  const detail::v4d joint_position = {joint_slew_rad, boom_cyl_position_m, arm_cyl_position_m, tool_cyl_position_m};
  const detail::v4d joint_velocity = {joint_slew_rate_radps, boom_cyl_velocity_mps, arm_cyl_velocity_mps, tool_cyl_velocity_mps};
  const detail::v4d joint_stop_low = {slew_min_rad, 0.0, 0.0, 0.0};
  const detail::v4d joint_stop_high = {slew_max_rad, derived15, derived24, derived33};
  const detail::v4d joint_p_A_Pa = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
  const detail::v4d joint_p_B_Pa = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
  const detail::v4d joint_area_A = {derived56, derived21, derived30, derived39};
  const detail::v4d joint_area_B = {derived56, derived22, derived31, derived40};
  const detail::v4d joint_lever = {1.0, boom_lever_m, arm_lever_m, tool_lever_m};
  const detail::v4d joint_bristle = {slew_bristle_rad, boom_bristle_m, arm_bristle_m, tool_bristle_m};
  const detail::v4d joint_friction_0 = {slew_coulomb_Nm, cyl_coulomb_N, cyl_coulomb_N, cyl_coulomb_N};
  const detail::v4d joint_friction_1 = {slew_stiction_Nm, cyl_stiction_N, cyl_stiction_N, cyl_stiction_N};
  const detail::v4d joint_friction_2 = {slew_stribeck_speed_radps, cyl_stribeck_speed_mps, cyl_stribeck_speed_mps, cyl_stribeck_speed_mps};
  const detail::v4d joint_friction_3 = {slew_bristle_stiffness_Nmprad, cyl_bristle_stiffness_npm, cyl_bristle_stiffness_npm, cyl_bristle_stiffness_npm};
  const detail::v4d joint_friction_4 = {slew_bristle_damping_Nmsprad, cyl_bristle_damping_nspm, cyl_bristle_damping_nspm, cyl_bristle_damping_nspm};
  const detail::v4d joint_friction_5 = {slew_viscous_Nmsprad, cyl_viscous_nspm, cyl_viscous_nspm, cyl_viscous_nspm};
  const detail::v4d joint_stop_stiffness = {slew_stop_stiffness_Nmprad, cylinder_stop_stiffness_npm, cylinder_stop_stiffness_npm, cylinder_stop_stiffness_npm};
  const detail::v4d joint_stop_damping = {slew_stop_damping_Nmsprad, cylinder_stop_damping_nspm, cylinder_stop_damping_nspm, cylinder_stop_damping_nspm};
  const detail::v4d joint_actuator_force = joint_area_A*joint_p_A_Pa - joint_area_B*joint_p_B_Pa;  // [N or N m] *: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const detail::v4d joint_t0 = (joint_velocity*joint_velocity);
  const detail::v4d joint_t1 = detail::v4_sqrt(joint_t0 + (1.0/100000000.0));
  const detail::v4d joint_t2 = (-joint_friction_0 + joint_friction_1)*detail::v4_exp(-joint_t0/(joint_friction_2*joint_friction_2));
  const detail::v4d joint_t3 = joint_friction_0 + joint_t2;
  const detail::v4d joint_t4 = joint_bristle*joint_friction_3;
  const detail::v4d joint_bristle_rate = -joint_t1*joint_t4/joint_t3 + joint_velocity;
  const detail::v4d joint_friction = 4.0*joint_bristle_rate*joint_friction_4*joint_t3/(4.0*joint_friction_0 + joint_friction_4*joint_t1 + 4.0*joint_t2) + joint_friction_5*joint_velocity + joint_t4;
  const detail::v4d joint_t5 = -joint_position + joint_stop_low;
  const detail::v4d joint_t6 = detail::v4_sqrt((joint_t5*joint_t5) + (1.0/1000000.0));
  const detail::v4d joint_t7 = joint_position - joint_stop_high;
  const detail::v4d joint_t8 = detail::v4_sqrt((joint_t7*joint_t7) + (1.0/1000000.0));
  const detail::v4d joint_torque_Nm = joint_lever*(joint_actuator_force - joint_friction - joint_stop_damping*joint_velocity*((0.5)*joint_t5/joint_t6 + (0.5)*joint_t7/joint_t8 + 1.0) + joint_stop_stiffness*(-joint_position + (0.5)*joint_stop_high + (0.5)*joint_stop_low + (0.5)*joint_t6 - 0.5*joint_t8));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double slew_joint_torque_Nm = joint_torque_Nm[0];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double boom_joint_torque_Nm = joint_torque_Nm[1];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double arm_joint_torque_Nm = joint_torque_Nm[2];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double tool_joint_torque_Nm = joint_torque_Nm[3];  // [N m] hydraulic, friction and end-stop torque on the joint
  const double cse332 = cse12*vy_B_mps + cse15*vz_B_mps + cse9*vx_B_mps;
  const double cse333 = cse16*vx_B_mps + cse17*vy_B_mps + cse18*vz_B_mps;
  const double cse334 = cse19*vy_B_mps + cse20*vz_B_mps - s_pitch*vx_B_mps;
  const double cse335 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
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
  const double derived126 = p[273];
  const double derived127 = p[274];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  const double derived128 = p[275];
  const double pump_motor_speed_cmd_radps = u[9];
  const double pump_motor_speed_radps = x[45];
  const double derived129 = p[276];
  const double oil_air_pressure_Pa = p[123];
  const double p_supply_Pa = x[46];
  const double derived53 = p[200];
  const double derived54 = p[201];
  const double derived55 = p[202];
  const double derived52 = p[199];
  const double cse39 = derived52 - p_supply_Pa;
  const double pump_flow_m3ps = derived55*pump_motor_speed_radps*((0.5)*std::sqrt((cse39*cse39)*derived53 + (1.0/10000.0)) - 0.5*std::sqrt(((cse39*derived54 - 1.0)*(cse39*derived54 - 1.0)) + (1.0/10000.0)) + 0.5);  // [m^3/s] pump delivery
  const double relief_conductance_m3psPa = p[132];
  const double relief_pressure_Pa = p[131];
  const double cse40 = (0.5)*p_supply_Pa;
  const double relief_flow_m3ps = relief_conductance_m3psPa*(cse40 - 0.5*relief_pressure_Pa + (0.5)*std::sqrt(((p_supply_Pa - relief_pressure_Pa)*(p_supply_Pa - relief_pressure_Pa)) + 1000000.0));  // [m^3/s] relief valve flow
  const double chamber_dead_volume_m3 = p[144];
  const double cylinder_external_leakage_m3psPa = p[146];
  const double cylinder_internal_leakage_m3psPa = p[145];
  const double derived112 = p[259];
  const double derived113 = p[260];
  const double derived41 = p[188];
  const double derived42 = p[189];
  const double derived43 = p[190];
  const double derived44 = p[191];
  const double oil_bulk_modulus_Pa = p[122];
  const double tank_pressure_Pa = p[124];
  const double cse30 = (0.25)*arm_cyl_position_m;
  const double derived46 = p[193];
  const double cse31 = M_PI*derived46;
  const double valve_V_A_m3_arm = chamber_dead_volume_m3 + cse30*cse31;
  const double cse28 = (0.25)*boom_cyl_position_m;
  const double derived45 = p[192];
  const double cse29 = M_PI*derived45;
  const double valve_V_A_m3_boom = chamber_dead_volume_m3 + cse28*cse29;
  const double cse32 = (0.25)*tool_cyl_position_m;
  const double derived47 = p[194];
  const double cse33 = M_PI*derived47;
  const double valve_V_A_m3_tool = chamber_dead_volume_m3 + cse32*cse33;
  const double derived49 = p[196];
  const double cse34 = M_PI_4;
  const double cse36 = cse34*derived49;
  const double valve_V_B_m3_arm = chamber_dead_volume_m3 + cse36*(-arm_cyl_position_m + derived24);
  const double derived48 = p[195];
  const double cse35 = cse34*derived48;
  const double valve_V_B_m3_boom = chamber_dead_volume_m3 + cse35*(-boom_cyl_position_m + derived15);
  const double derived50 = p[197];
  const double cse37 = cse34*derived50;
  const double valve_V_B_m3_tool = chamber_dead_volume_m3 + cse37*(derived33 - tool_cyl_position_m);
  const double valve_arm = x[53];
  const double valve_boom = x[50];
  const double valve_disp_A_m3ps_arm = (0.25)*arm_cyl_velocity_mps*cse31;
  const double valve_disp_A_m3ps_boom = (0.25)*boom_cyl_velocity_mps*cse29;
  const double derived51 = p[198];
  const double cse38 = derived51*joint_slew_rate_radps;
  const double valve_disp_A_m3ps_slew = cse38;
  const double valve_disp_A_m3ps_tool = (0.25)*cse33*tool_cyl_velocity_mps;
  const double valve_disp_B_m3ps_arm = -arm_cyl_velocity_mps*cse36;
  const double valve_disp_B_m3ps_boom = -boom_cyl_velocity_mps*cse35;
  const double valve_disp_B_m3ps_slew = -cse38;
  const double valve_disp_B_m3ps_tool = -cse37*tool_cyl_velocity_mps;
  const double valve_overlap = p[143];
  const double valve_slew = x[47];
  const double valve_tool = x[56];
  // lane group valve: slew, boom, arm, tool computed together (detail::v4d)
  const detail::v4d valve_spool = {valve_slew, valve_boom, valve_arm, valve_tool};
  const detail::v4d valve_p_A_Pa = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
  const detail::v4d valve_p_B_Pa = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
  const detail::v4d valve_K = {derived41, derived42, derived43, derived44};
  const detail::v4d valve_V_A_m3 = {chamber_dead_volume_m3, valve_V_A_m3_boom, valve_V_A_m3_arm, valve_V_A_m3_tool};
  const detail::v4d valve_V_B_m3 = {chamber_dead_volume_m3, valve_V_B_m3_boom, valve_V_B_m3_arm, valve_V_B_m3_tool};
  const detail::v4d valve_disp_A_m3ps = {valve_disp_A_m3ps_slew, valve_disp_A_m3ps_boom, valve_disp_A_m3ps_arm, valve_disp_A_m3ps_tool};
  const detail::v4d valve_disp_B_m3ps = {valve_disp_B_m3ps_slew, valve_disp_B_m3ps_boom, valve_disp_B_m3ps_arm, valve_disp_B_m3ps_tool};
  const detail::v4d valve_t0 = -valve_p_A_Pa;
  const detail::v4d valve_t1 = p_supply_Pa + valve_t0;
  const detail::v4d valve_t2 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t1*valve_t1))));
  const detail::v4d valve_t3 = (0.5)*valve_spool;
  const detail::v4d valve_t4 = derived113 + valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap + valve_spool)*(-valve_overlap + valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t5 = -tank_pressure_Pa - valve_t0;
  const detail::v4d valve_t6 = derived113 - valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap - valve_spool)*(-valve_overlap - valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t7 = valve_K*valve_t6;
  const detail::v4d valve_Q_A_m3ps = valve_K*valve_t1*valve_t2*valve_t4 - valve_t5*valve_t7/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t5*valve_t5)));  // [m^3/s] *: flow into chamber A
  const detail::v4d valve_t8 = -valve_p_B_Pa;
  const detail::v4d valve_t9 = -tank_pressure_Pa - valve_t8;
  const detail::v4d valve_t10 = valve_K*valve_t4;
  const detail::v4d valve_t11 = p_supply_Pa + valve_t8;
  const detail::v4d valve_t12 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t11*valve_t11))));
  const detail::v4d valve_Q_B_m3ps = valve_K*valve_t11*valve_t12*valve_t6 - valve_t10*valve_t9/detail::v4_sqrt(detail::v4_sqrt(derived112 + (valve_t9*valve_t9)));  // [m^3/s] *: flow into chamber B
  const detail::v4d valve_supply_flow_m3ps = valve_t1*valve_t10*valve_t2 + valve_t11*valve_t12*valve_t7;  // [m^3/s] *: flow from the supply
  const detail::v4d valve_t13 = (0.5)*valve_p_A_Pa + (0.5)*detail::v4_sqrt((valve_p_A_Pa*valve_p_A_Pa) + 1000000.0);
  const detail::v4d valve_t14 = cylinder_internal_leakage_m3psPa*(valve_p_A_Pa + valve_t8);
  const detail::v4d valve_p_A_rate_Paps = oil_bulk_modulus_Pa*valve_t13*(-cylinder_external_leakage_m3psPa*valve_p_A_Pa + valve_Q_A_m3ps - valve_disp_A_m3ps - valve_t14)/(valve_V_A_m3*(oil_air_pressure_Pa + valve_t13));  // [Pa/s]
  const detail::v4d valve_t15 = (0.5)*valve_p_B_Pa + (0.5)*detail::v4_sqrt((valve_p_B_Pa*valve_p_B_Pa) + 1000000.0);
  const detail::v4d valve_p_B_rate_Paps = oil_bulk_modulus_Pa*valve_t15*(-cylinder_external_leakage_m3psPa*valve_p_B_Pa + valve_Q_B_m3ps - valve_disp_B_m3ps + valve_t14)/(valve_V_B_m3*(oil_air_pressure_Pa + valve_t15));  // [Pa/s]
  const double supply_flow_arm_m3ps = valve_supply_flow_m3ps[2];  // [m^3/s] arm: flow from the supply
  const double supply_flow_boom_m3ps = valve_supply_flow_m3ps[1];  // [m^3/s] boom: flow from the supply
  const double supply_flow_slew_m3ps = valve_supply_flow_m3ps[0];  // [m^3/s] slew: flow from the supply
  const double supply_flow_tool_m3ps = valve_supply_flow_m3ps[3];  // [m^3/s] tool: flow from the supply
  const double supply_draw_m3ps = supply_flow_arm_m3ps + supply_flow_boom_m3ps + supply_flow_slew_m3ps + supply_flow_tool_m3ps;  // [m^3/s] flow into the valves from the supply
  const double supply_leakage_m3psPa = p[130];
  const double cse336 = cse40 + (0.5)*std::sqrt((p_supply_Pa*p_supply_Pa) + 1000000.0);
  const double derived130 = p[277];
  const double valve_cmd_slew = u[10];
  const double p_A_rate_slew_Paps = valve_p_A_rate_Paps[0];  // [Pa/s]
  const double p_B_rate_slew_Paps = valve_p_B_rate_Paps[0];  // [Pa/s]
  const double valve_cmd_boom = u[11];
  const double p_A_rate_boom_Paps = valve_p_A_rate_Paps[1];  // [Pa/s]
  const double p_B_rate_boom_Paps = valve_p_B_rate_Paps[1];  // [Pa/s]
  const double valve_cmd_arm = u[12];
  const double p_A_rate_arm_Paps = valve_p_A_rate_Paps[2];  // [Pa/s]
  const double p_B_rate_arm_Paps = valve_p_B_rate_Paps[2];  // [Pa/s]
  const double valve_cmd_tool = u[13];
  const double p_A_rate_tool_Paps = valve_p_A_rate_Paps[3];  // [Pa/s]
  const double p_B_rate_tool_Paps = valve_p_B_rate_Paps[3];  // [Pa/s]
  const double boom_bristle_rate = joint_bristle_rate[1];
  const double arm_bristle_rate = joint_bristle_rate[2];
  const double tool_bristle_rate = joint_bristle_rate[3];
  const double slew_bristle_rate = joint_bristle_rate[0];
  // LDL^T solve of the 14 x 14 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ibar_front_axle_slider_in_parent_00 + Ibar_rear_axle_slider_in_parent_00 + Ibar_slew_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ibar_front_axle_slider_in_parent_01 + Ibar_rear_axle_slider_in_parent_01 + Ibar_slew_in_parent_01;
  double mm1_1 = Ibar_front_axle_slider_in_parent_11 + Ibar_rear_axle_slider_in_parent_11 + Ibar_slew_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ibar_front_axle_slider_in_parent_02 + Ibar_rear_axle_slider_in_parent_02 + Ibar_slew_in_parent_02;
  double mm2_1 = Ibar_front_axle_slider_in_parent_12 + Ibar_rear_axle_slider_in_parent_12 + Ibar_slew_in_parent_12;
  double mm2_2 = Ibar_front_axle_slider_in_parent_22 + Ibar_rear_axle_slider_in_parent_22 + Ibar_slew_in_parent_22 + chassis_izz_kgm2;
  double mm3_1 = cse301;
  double mm3_2 = -cse302;
  double mm3_3 = derived114;
  double mm4_0 = -cse301;
  double mm4_2 = derived115 + h_slew_in_parent_0;
  double mm4_4 = derived114;
  double mm5_0 = cse302;
  double mm5_1 = derived116 - h_slew_in_parent_0;
  double mm5_5 = derived114;
  double mm6_0 = h_front_axle_in_parent_1;
  double mm6_1 = derived117;
  double mm6_5 = front_axle_mass_kg;
  double mm6_6 = front_axle_mass_kg;
  double mm7_0 = -cse107*cse22 + derived94;
  double mm7_1 = derived118*s_front_axle_roll;
  double mm7_2 = -c_front_axle_roll*derived118;
  double mm7_4 = -cse107;
  double mm7_5 = cse106;
  double mm7_6 = cse106;
  double mm7_7 = derived94;
  double mm8_0 = h_rear_axle_in_parent_1;
  double mm8_1 = derived119;
  double mm8_5 = rear_axle_mass_kg;
  double mm8_8 = rear_axle_mass_kg;
  double mm9_0 = -cse100*cse24 + derived88;
  double mm9_1 = -derived120*s_rear_axle_roll;
  double mm9_2 = -c_rear_axle_roll*derived121;
  double mm9_4 = -cse100;
  double mm9_5 = cse99;
  double mm9_8 = cse99;
  double mm9_9 = derived88;
  double mm10_0 = cse96;
  double mm10_1 = cse98;
  double mm10_2 = cse303 + cse52*h_boom_in_parent_0;
  double mm10_3 = -cse87;
  double mm10_4 = cse86;
  double mm10_10 = cse303;
  double mm11_0 = -cse305*slew_bearing_z_m - cse306*s_slew + cse76*slew_bearing_y_m;
  double mm11_1 = c_slew*cse306 + cse307*slew_bearing_z_m - cse76*slew_bearing_x_m;
  double mm11_2 = cse304*cse49;
  double mm11_3 = cse307;
  double mm11_4 = cse305;
  double mm11_5 = cse76;
  double mm11_11 = Ibar_arm_in_parent_11 + derived71;
  double mm12_0 = cse309*slew_bearing_y_m - cse311*slew_bearing_z_m - cse314*s_slew;
  double mm12_1 = c_slew*cse314 - cse309*slew_bearing_x_m + cse315*slew_bearing_z_m;
  double mm12_2 = cse310*cse49;
  double mm12_3 = cse315;
  double mm12_4 = cse311;
  double mm12_5 = cse309;
  double mm12_11 = -cse312 + cse313 + cse316;
  double mm12_12 = cse316;
  double mm13_0 = cse319*slew_bearing_y_m - cse321*slew_bearing_z_m - cse325*s_slew;
  double mm13_1 = c_slew*cse325 - cse319*slew_bearing_x_m + cse326*slew_bearing_z_m;
  double mm13_2 = cse320*cse49;
  double mm13_3 = cse326;
  double mm13_4 = cse321;
  double mm13_5 = cse319;
  double mm13_11 = -cse323 + cse324 + cse327;
  double mm13_12 = cse327;
  double mm13_13 = derived59;
  double acc0 = -c_slew*f_slew_0 + c_slew*f_slew_4*slew_bearing_z_m + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse22*f_front_axle_slider_4 - cse24*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0 + f_slew_1*s_slew + f_slew_3*s_slew*slew_bearing_z_m - f_slew_5*slew_bearing_y_m;
  double acc1 = -c_slew*f_slew_1 - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse21*f_front_axle_3 - cse23*f_rear_axle_3 - cse328*slew_bearing_z_m - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1 - f_slew_0*s_slew + f_slew_4*s_slew*slew_bearing_z_m + f_slew_5*slew_bearing_x_m;
  double acc2 = chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - cse49*f_slew_3 - cse52*f_slew_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2 - f_slew_2;
  double acc3 = -chassis_mass_kg*cse136 - chassis_mass_kg*cse329 + chassis_mass_kg*vy_B_mps*wz_B_radps - cse328 - f_front_axle_3 - f_rear_axle_3 + f_slew_4*s_slew;
  double acc4 = -c_slew*f_slew_4 - chassis_mass_kg*cse118 - chassis_mass_kg*cse330 + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4 - f_slew_3*s_slew;
  double acc5 = -chassis_mass_kg*cse121 - chassis_mass_kg*cse331 + chassis_mass_kg*vx_B_mps*wy_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5 - f_slew_5;
  double acc6 = -cse293 - spring_front_left_N - spring_front_right_N;
  double acc7 = cse278 - cse3*spring_front_left_N + cse3*spring_front_right_N;
  double acc8 = -cse272 - spring_rear_left_N - spring_rear_right_N;
  double acc9 = cse257 - cse5*spring_rear_left_N + cse5*spring_rear_right_N;
  double acc10 = -cse247 + slew_joint_torque_Nm;
  double acc11 = boom_joint_torque_Nm - cse224;
  double acc12 = arm_joint_torque_Nm - cse200;
  double acc13 = cse170 + tool_joint_torque_Nm;
  const double inv_d13 = 1.0 / mm13_13;
  const double l12_13 = mm13_12 * inv_d13;
  const double l11_13 = mm13_11 * inv_d13;
  const double l5_13 = mm13_5 * inv_d13;
  const double l4_13 = mm13_4 * inv_d13;
  const double l3_13 = mm13_3 * inv_d13;
  const double l2_13 = mm13_2 * inv_d13;
  const double l1_13 = mm13_1 * inv_d13;
  const double l0_13 = mm13_0 * inv_d13;
  mm12_12 -= (mm13_12 * mm13_12) * inv_d13;
  mm12_11 -= l11_13 * mm13_12;
  mm11_11 -= l11_13 * mm13_11;
  mm12_5 -= l5_13 * mm13_12;
  mm11_5 -= l5_13 * mm13_11;
  mm5_5 -= l5_13 * mm13_5;
  mm12_4 -= l4_13 * mm13_12;
  mm11_4 -= l4_13 * mm13_11;
  double mm5_4 = -(l4_13 * mm13_5);  // fill-in
  mm4_4 -= l4_13 * mm13_4;
  mm12_3 -= l3_13 * mm13_12;
  mm11_3 -= l3_13 * mm13_11;
  double mm5_3 = -(l3_13 * mm13_5);  // fill-in
  double mm4_3 = -(l3_13 * mm13_4);  // fill-in
  mm3_3 -= l3_13 * mm13_3;
  mm12_2 -= l2_13 * mm13_12;
  mm11_2 -= l2_13 * mm13_11;
  double mm5_2 = -(l2_13 * mm13_5);  // fill-in
  mm4_2 -= l2_13 * mm13_4;
  mm3_2 -= l2_13 * mm13_3;
  mm2_2 -= l2_13 * mm13_2;
  mm12_1 -= l1_13 * mm13_12;
  mm11_1 -= l1_13 * mm13_11;
  mm5_1 -= l1_13 * mm13_5;
  double mm4_1 = -(l1_13 * mm13_4);  // fill-in
  mm3_1 -= l1_13 * mm13_3;
  mm2_1 -= l1_13 * mm13_2;
  mm1_1 -= l1_13 * mm13_1;
  mm12_0 -= l0_13 * mm13_12;
  mm11_0 -= l0_13 * mm13_11;
  mm5_0 -= l0_13 * mm13_5;
  mm4_0 -= l0_13 * mm13_4;
  double mm3_0 = -(l0_13 * mm13_3);  // fill-in
  mm2_0 -= l0_13 * mm13_2;
  mm1_0 -= l0_13 * mm13_1;
  mm0_0 -= l0_13 * mm13_0;
  const double inv_d12 = 1.0 / mm12_12;
  const double l11_12 = mm12_11 * inv_d12;
  const double l5_12 = mm12_5 * inv_d12;
  const double l4_12 = mm12_4 * inv_d12;
  const double l3_12 = mm12_3 * inv_d12;
  const double l2_12 = mm12_2 * inv_d12;
  const double l1_12 = mm12_1 * inv_d12;
  const double l0_12 = mm12_0 * inv_d12;
  mm11_11 -= (mm12_11 * mm12_11) * inv_d12;
  mm11_5 -= l5_12 * mm12_11;
  mm5_5 -= l5_12 * mm12_5;
  mm11_4 -= l4_12 * mm12_11;
  mm5_4 -= l4_12 * mm12_5;
  mm4_4 -= l4_12 * mm12_4;
  mm11_3 -= l3_12 * mm12_11;
  mm5_3 -= l3_12 * mm12_5;
  mm4_3 -= l3_12 * mm12_4;
  mm3_3 -= l3_12 * mm12_3;
  mm11_2 -= l2_12 * mm12_11;
  mm5_2 -= l2_12 * mm12_5;
  mm4_2 -= l2_12 * mm12_4;
  mm3_2 -= l2_12 * mm12_3;
  mm2_2 -= l2_12 * mm12_2;
  mm11_1 -= l1_12 * mm12_11;
  mm5_1 -= l1_12 * mm12_5;
  mm4_1 -= l1_12 * mm12_4;
  mm3_1 -= l1_12 * mm12_3;
  mm2_1 -= l1_12 * mm12_2;
  mm1_1 -= l1_12 * mm12_1;
  mm11_0 -= l0_12 * mm12_11;
  mm5_0 -= l0_12 * mm12_5;
  mm4_0 -= l0_12 * mm12_4;
  mm3_0 -= l0_12 * mm12_3;
  mm2_0 -= l0_12 * mm12_2;
  mm1_0 -= l0_12 * mm12_1;
  mm0_0 -= l0_12 * mm12_0;
  const double inv_d11 = 1.0 / mm11_11;
  const double l5_11 = mm11_5 * inv_d11;
  const double l4_11 = mm11_4 * inv_d11;
  const double l3_11 = mm11_3 * inv_d11;
  const double l2_11 = mm11_2 * inv_d11;
  const double l1_11 = mm11_1 * inv_d11;
  const double l0_11 = mm11_0 * inv_d11;
  mm5_5 -= (mm11_5 * mm11_5) * inv_d11;
  mm5_4 -= l4_11 * mm11_5;
  mm4_4 -= l4_11 * mm11_4;
  mm5_3 -= l3_11 * mm11_5;
  mm4_3 -= l3_11 * mm11_4;
  mm3_3 -= l3_11 * mm11_3;
  mm5_2 -= l2_11 * mm11_5;
  mm4_2 -= l2_11 * mm11_4;
  mm3_2 -= l2_11 * mm11_3;
  mm2_2 -= l2_11 * mm11_2;
  mm5_1 -= l1_11 * mm11_5;
  mm4_1 -= l1_11 * mm11_4;
  mm3_1 -= l1_11 * mm11_3;
  mm2_1 -= l1_11 * mm11_2;
  mm1_1 -= l1_11 * mm11_1;
  mm5_0 -= l0_11 * mm11_5;
  mm4_0 -= l0_11 * mm11_4;
  mm3_0 -= l0_11 * mm11_3;
  mm2_0 -= l0_11 * mm11_2;
  mm1_0 -= l0_11 * mm11_1;
  mm0_0 -= l0_11 * mm11_0;
  const double inv_d10 = 1.0 / mm10_10;
  const double l4_10 = mm10_4 * inv_d10;
  const double l3_10 = mm10_3 * inv_d10;
  const double l2_10 = mm10_2 * inv_d10;
  const double l1_10 = mm10_1 * inv_d10;
  const double l0_10 = mm10_0 * inv_d10;
  mm4_4 -= (mm10_4 * mm10_4) * inv_d10;
  mm4_3 -= l3_10 * mm10_4;
  mm3_3 -= l3_10 * mm10_3;
  mm4_2 -= l2_10 * mm10_4;
  mm3_2 -= l2_10 * mm10_3;
  mm2_2 -= l2_10 * mm10_2;
  mm4_1 -= l1_10 * mm10_4;
  mm3_1 -= l1_10 * mm10_3;
  mm2_1 -= l1_10 * mm10_2;
  mm1_1 -= l1_10 * mm10_1;
  mm4_0 -= l0_10 * mm10_4;
  mm3_0 -= l0_10 * mm10_3;
  mm2_0 -= l0_10 * mm10_2;
  mm1_0 -= l0_10 * mm10_1;
  mm0_0 -= l0_10 * mm10_0;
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
  mm5_4 -= l4_9 * mm9_5;
  mm4_4 -= l4_9 * mm9_4;
  double mm8_2 = -(l2_9 * mm9_8);  // fill-in
  mm5_2 -= l2_9 * mm9_5;
  mm4_2 -= l2_9 * mm9_4;
  mm2_2 -= l2_9 * mm9_2;
  mm8_1 -= l1_9 * mm9_8;
  mm5_1 -= l1_9 * mm9_5;
  mm4_1 -= l1_9 * mm9_4;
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
  const double l3_5 = mm5_3 * inv_d5;
  const double l2_5 = mm5_2 * inv_d5;
  const double l1_5 = mm5_1 * inv_d5;
  const double l0_5 = mm5_0 * inv_d5;
  mm4_4 -= (mm5_4 * mm5_4) * inv_d5;
  mm4_3 -= l3_5 * mm5_4;
  mm3_3 -= l3_5 * mm5_3;
  mm4_2 -= l2_5 * mm5_4;
  mm3_2 -= l2_5 * mm5_3;
  mm2_2 -= l2_5 * mm5_2;
  mm4_1 -= l1_5 * mm5_4;
  mm3_1 -= l1_5 * mm5_3;
  mm2_1 -= l1_5 * mm5_2;
  mm1_1 -= l1_5 * mm5_1;
  mm4_0 -= l0_5 * mm5_4;
  mm3_0 -= l0_5 * mm5_3;
  mm2_0 -= l0_5 * mm5_2;
  mm1_0 -= l0_5 * mm5_1;
  mm0_0 -= l0_5 * mm5_0;
  const double inv_d4 = 1.0 / mm4_4;
  const double l3_4 = mm4_3 * inv_d4;
  const double l2_4 = mm4_2 * inv_d4;
  const double l1_4 = mm4_1 * inv_d4;
  const double l0_4 = mm4_0 * inv_d4;
  mm3_3 -= (mm4_3 * mm4_3) * inv_d4;
  mm3_2 -= l2_4 * mm4_3;
  mm2_2 -= l2_4 * mm4_2;
  mm3_1 -= l1_4 * mm4_3;
  mm2_1 -= l1_4 * mm4_2;
  mm1_1 -= l1_4 * mm4_1;
  mm3_0 -= l0_4 * mm4_3;
  mm2_0 -= l0_4 * mm4_2;
  mm1_0 -= l0_4 * mm4_1;
  mm0_0 -= l0_4 * mm4_0;
  const double inv_d3 = 1.0 / mm3_3;
  const double l2_3 = mm3_2 * inv_d3;
  const double l1_3 = mm3_1 * inv_d3;
  const double l0_3 = mm3_0 * inv_d3;
  mm2_2 -= (mm3_2 * mm3_2) * inv_d3;
  mm2_1 -= l1_3 * mm3_2;
  mm1_1 -= l1_3 * mm3_1;
  mm2_0 -= l0_3 * mm3_2;
  mm1_0 -= l0_3 * mm3_1;
  mm0_0 -= l0_3 * mm3_0;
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
  acc12 -= l12_13 * acc13;
  acc11 -= l11_13 * acc13;
  acc5 -= l5_13 * acc13;
  acc4 -= l4_13 * acc13;
  acc3 -= l3_13 * acc13;
  acc2 -= l2_13 * acc13;
  acc1 -= l1_13 * acc13;
  acc0 -= l0_13 * acc13;
  acc11 -= l11_12 * acc12;
  acc5 -= l5_12 * acc12;
  acc4 -= l4_12 * acc12;
  acc3 -= l3_12 * acc12;
  acc2 -= l2_12 * acc12;
  acc1 -= l1_12 * acc12;
  acc0 -= l0_12 * acc12;
  acc5 -= l5_11 * acc11;
  acc4 -= l4_11 * acc11;
  acc3 -= l3_11 * acc11;
  acc2 -= l2_11 * acc11;
  acc1 -= l1_11 * acc11;
  acc0 -= l0_11 * acc11;
  acc4 -= l4_10 * acc10;
  acc3 -= l3_10 * acc10;
  acc2 -= l2_10 * acc10;
  acc1 -= l1_10 * acc10;
  acc0 -= l0_10 * acc10;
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
  acc3 -= l3_5 * acc5;
  acc2 -= l2_5 * acc5;
  acc1 -= l1_5 * acc5;
  acc0 -= l0_5 * acc5;
  acc3 -= l3_4 * acc4;
  acc2 -= l2_4 * acc4;
  acc1 -= l1_4 * acc4;
  acc0 -= l0_4 * acc4;
  acc2 -= l2_3 * acc3;
  acc1 -= l1_3 * acc3;
  acc0 -= l0_3 * acc3;
  acc1 -= l1_2 * acc2;
  acc0 -= l0_2 * acc2;
  acc0 -= l0_1 * acc1;
  acc13 *= inv_d13;
  acc12 *= inv_d12;
  acc11 *= inv_d11;
  acc10 *= inv_d10;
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
  acc3 -= l0_3 * acc0;
  acc3 -= l1_3 * acc1;
  acc3 -= l2_3 * acc2;
  acc4 -= l0_4 * acc0;
  acc4 -= l1_4 * acc1;
  acc4 -= l2_4 * acc2;
  acc4 -= l3_4 * acc3;
  acc5 -= l0_5 * acc0;
  acc5 -= l1_5 * acc1;
  acc5 -= l2_5 * acc2;
  acc5 -= l3_5 * acc3;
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
  acc10 -= l0_10 * acc0;
  acc10 -= l1_10 * acc1;
  acc10 -= l2_10 * acc2;
  acc10 -= l3_10 * acc3;
  acc10 -= l4_10 * acc4;
  acc11 -= l0_11 * acc0;
  acc11 -= l1_11 * acc1;
  acc11 -= l2_11 * acc2;
  acc11 -= l3_11 * acc3;
  acc11 -= l4_11 * acc4;
  acc11 -= l5_11 * acc5;
  acc12 -= l0_12 * acc0;
  acc12 -= l1_12 * acc1;
  acc12 -= l2_12 * acc2;
  acc12 -= l3_12 * acc3;
  acc12 -= l4_12 * acc4;
  acc12 -= l5_12 * acc5;
  acc12 -= l11_12 * acc11;
  acc13 -= l0_13 * acc0;
  acc13 -= l1_13 * acc1;
  acc13 -= l2_13 * acc2;
  acc13 -= l3_13 * acc3;
  acc13 -= l4_13 * acc4;
  acc13 -= l5_13 * acc5;
  acc13 -= l11_13 * acc11;
  acc13 -= l12_13 * acc12;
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
  dx[41] = acc10;  // d/dt joint_slew_rate_radps
  dx[42] = acc11;  // d/dt joint_boom_rate_radps
  dx[43] = acc12;  // d/dt joint_arm_rate_radps
  dx[44] = acc13;  // d/dt joint_tool_rate_radps
  dx[0] = cse332;  // d/dt x_W_m
  dx[1] = cse333;  // d/dt y_W_m
  dx[2] = cse334;  // d/dt z_W_m
  dx[3] = cse335;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse335*s_pitch + wx_B_radps;  // d/dt roll_rad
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
  dx[36] = derived127*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived126*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
  dx[37] = joint_slew_rate_radps;  // d/dt joint_slew_rad
  dx[38] = joint_boom_rate_radps;  // d/dt joint_boom_rad
  dx[39] = joint_arm_rate_radps;  // d/dt joint_arm_rad
  dx[40] = joint_tool_rate_radps;  // d/dt joint_tool_rad
  dx[45] = derived128*(pump_motor_speed_cmd_radps - pump_motor_speed_radps);  // d/dt pump_motor_speed_radps
  dx[46] = cse336*derived129*(-p_supply_Pa*supply_leakage_m3psPa + pump_flow_m3ps - relief_flow_m3ps - supply_draw_m3ps)/(cse336 + oil_air_pressure_Pa);  // d/dt p_supply_Pa
  dx[47] = derived130*(-valve_slew + std::max(-1.0, std::min(1.0, valve_cmd_slew)));  // d/dt valve_slew
  dx[48] = p_A_rate_slew_Paps;  // d/dt p_A_slew_Pa
  dx[49] = p_B_rate_slew_Paps;  // d/dt p_B_slew_Pa
  dx[50] = derived130*(-valve_boom + std::max(-1.0, std::min(1.0, valve_cmd_boom)));  // d/dt valve_boom
  dx[51] = p_A_rate_boom_Paps;  // d/dt p_A_boom_Pa
  dx[52] = p_B_rate_boom_Paps;  // d/dt p_B_boom_Pa
  dx[53] = derived130*(-valve_arm + std::max(-1.0, std::min(1.0, valve_cmd_arm)));  // d/dt valve_arm
  dx[54] = p_A_rate_arm_Paps;  // d/dt p_A_arm_Pa
  dx[55] = p_B_rate_arm_Paps;  // d/dt p_B_arm_Pa
  dx[56] = derived130*(-valve_tool + std::max(-1.0, std::min(1.0, valve_cmd_tool)));  // d/dt valve_tool
  dx[57] = p_A_rate_tool_Paps;  // d/dt p_A_tool_Pa
  dx[58] = p_B_rate_tool_Paps;  // d/dt p_B_tool_Pa
  dx[59] = boom_bristle_rate;  // d/dt boom_bristle_m
  dx[60] = arm_bristle_rate;  // d/dt arm_bristle_m
  dx[61] = tool_bristle_rate;  // d/dt tool_bristle_m
  dx[62] = slew_bristle_rate;  // d/dt slew_bristle_rad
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
  const double cse26 = (0.5)*track_front_m;
  const double cse337 = R_W_front_axle_01*cse26;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse9 + cse15*cse21 + x_W_m;
  const double cse338 = R_W_front_axle_02*derived12 + p_W_front_axle_slider_0;
  const double cse339 = R_W_front_axle_11*cse26;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse16 + cse18*cse21 + y_W_m;
  const double cse340 = R_W_front_axle_12*derived12 + p_W_front_axle_slider_1;
  const double cse341 = R_W_front_axle_21*cse26;
  const double cse342 = R_W_front_axle_22*derived12 + p_W_front_axle_slider_2;
  const double cse343 = c_front_axle_roll*cse26;
  const double cse344 = derived12*s_front_axle_roll;
  const double cse345 = cse26*s_front_axle_roll;
  const double cse346 = c_front_axle_roll*derived12 + cse21;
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
  const double cse27 = (0.5)*track_rear_m;
  const double cse347 = R_W_rear_axle_01*cse27;
  const double p_W_rear_axle_slider_0 = cse15*cse23 + cse9*derived9 + x_W_m;
  const double cse348 = R_W_rear_axle_02*derived13 + p_W_rear_axle_slider_0;
  const double cse349 = R_W_rear_axle_11*cse27;
  const double p_W_rear_axle_slider_1 = cse16*derived9 + cse18*cse23 + y_W_m;
  const double cse350 = R_W_rear_axle_12*derived13 + p_W_rear_axle_slider_1;
  const double cse351 = R_W_rear_axle_21*cse27;
  const double cse352 = R_W_rear_axle_22*derived13 + p_W_rear_axle_slider_2;
  const double cse353 = c_rear_axle_roll*cse27;
  const double cse354 = derived13*s_rear_axle_roll;
  const double cse355 = cse27*s_rear_axle_roll;
  const double cse356 = c_rear_axle_roll*derived13 + cse23;
  const double Fz_rr_N = tire_Fz_N[3];  // [N] rear right wheel load (lift-off at 0)
  const double Fx_rr_N = tire_Fx_N[3];  // [N] rear right tire force along the wheel heading
  const double Fy_rr_N = tire_Fy_N[3];  // [N] rear right tire force to the wheel's left
  const double slip_x_rr = tire_slip_x[3];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rr = tire_slip_y[3];  // [1] lateral slip (~ -tan alpha)
  const double cse357 = Fz_fl_N + Fz_rl_N;
  const double cse358 = Fz_fr_N + Fz_rr_N + cse357;
  const double cse41 = cse12*slew_bearing_y_m + cse15*slew_bearing_z_m + cse9*slew_bearing_x_m + x_W_m;
  const double cse42 = cse16*slew_bearing_x_m + cse17*slew_bearing_y_m + cse18*slew_bearing_z_m + y_W_m;
  const double cse43 = cse19*slew_bearing_y_m + cse20*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;
  const double d_joint_slew_rate_radps = dx[41];
  const double d_joint_boom_rate_radps = dx[42];
  const double d_joint_arm_rate_radps = dx[43];
  const double d_joint_tool_rate_radps = dx[44];
  const double Q_A_slew_m3ps = valve_Q_A_m3ps[0];  // [m^3/s] slew: flow into chamber A
  const double Q_B_slew_m3ps = valve_Q_B_m3ps[0];  // [m^3/s] slew: flow into chamber B
  const double slew_actuator_force = joint_actuator_force[0];  // [N or N m] slew: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double Q_A_boom_m3ps = valve_Q_A_m3ps[1];  // [m^3/s] boom: flow into chamber A
  const double Q_B_boom_m3ps = valve_Q_B_m3ps[1];  // [m^3/s] boom: flow into chamber B
  const double boom_actuator_force = joint_actuator_force[1];  // [N or N m] boom: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double Q_A_arm_m3ps = valve_Q_A_m3ps[2];  // [m^3/s] arm: flow into chamber A
  const double Q_B_arm_m3ps = valve_Q_B_m3ps[2];  // [m^3/s] arm: flow into chamber B
  const double arm_actuator_force = joint_actuator_force[2];  // [N or N m] arm: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double Q_A_tool_m3ps = valve_Q_A_m3ps[3];  // [m^3/s] tool: flow into chamber A
  const double Q_B_tool_m3ps = valve_Q_B_m3ps[3];  // [m^3/s] tool: flow into chamber B
  const double tool_actuator_force = joint_actuator_force[3];  // [N or N m] tool: p_A A_A - p_B A_B (N), slew: motor torque through the gear (N m)
  const double cse359 = arm_length_m + c_tool*tool_length_m;
  const double cse360 = c_arm*s_tool*tool_length_m + cse359*s_arm;
  const double cse361 = boom_length_m + c_arm*cse359 - cse322*tool_length_m;
  const double cse362 = boom_pivot_radius_m + c_boom*cse361 - cse360*s_boom;
  const double derived131 = p[278];
  const double cse363 = c_boom*cse360 + cse361*s_boom;
  const double p_W_slew_0 = cse41;
  const double p_W_boom_0 = R_W_slew_00*boom_pivot_radius_m + R_W_slew_02*boom_pivot_height_m + p_W_slew_0;
  const double p_W_arm_0 = R_W_boom_00*boom_length_m + p_W_boom_0;
  const double p_W_tool_0 = R_W_arm_00*arm_length_m + p_W_arm_0;
  const double p_W_slew_1 = cse42;
  const double p_W_boom_1 = R_W_slew_10*boom_pivot_radius_m + R_W_slew_12*boom_pivot_height_m + p_W_slew_1;
  const double p_W_arm_1 = R_W_boom_10*boom_length_m + p_W_boom_1;
  const double p_W_tool_1 = R_W_arm_10*arm_length_m + p_W_arm_1;
  const double p_W_slew_2 = cse43;
  const double p_W_boom_2 = R_W_slew_20*boom_pivot_radius_m + R_W_slew_22*boom_pivot_height_m + p_W_slew_2;
  const double p_W_arm_2 = R_W_boom_20*boom_length_m + p_W_boom_2;
  const double p_W_tool_2 = R_W_arm_20*arm_length_m + p_W_arm_2;
  const double cse364 = tool_length_m*v_tool_2 + v_tool_4;
  const double cse365 = -tool_length_m*v_tool_1 + v_tool_5;
  const double d_wz_B_radps = dx[8];
  const double d_wx_B_radps = dx[6];
  const double cse366 = c_slew*d_wx_B_radps;
  const double cse367 = cse366*slew_bearing_z_m;
  const double d_wy_B_radps = dx[7];
  const double cse368 = d_wy_B_radps*s_slew;
  const double cse369 = cse368*slew_bearing_z_m;
  const double cse370 = cse115 + d_vx_B_mps;
  const double cse371 = cse370*s_slew;
  const double cse372 = -cse11*derived99 + cse117 - cse17*derived101 + d_vy_B_mps;
  const double cse373 = -c_slew*cse372 + cse138 + cse367 + cse369 + cse371 - cse52*d_wz_B_radps;
  const double cse374 = -cse373;
  const double cse375 = cse132 + cse366 + cse368;
  const double cse376 = boom_pivot_height_m*cse375;
  const double cse377 = d_joint_slew_rate_radps + d_wz_B_radps;
  const double cse378 = -boom_pivot_radius_m*cse377 + cse373 + cse376;
  const double cse379 = -cse378;
  const double cse380 = c_boom*cse377 - cse141 - cse375*s_boom;
  const double cse296 = cse159*v_tool_0 - cse179 + cse181*v_tool_2;
  const double cse381 = boom_length_m*cse380 - cse378;
  const double cse382 = c_boom*cse375 + cse140 + cse377*s_boom;
  const double cse384 = c_arm*cse380 - cse145 - cse382*s_arm;
  const double cse383 = c_arm*cse382 + cse144 + cse380*s_arm;
  const double cse385 = c_tool*cse384 - cse150 - cse383*s_tool;
  const double cse386 = arm_length_m*cse384 + boom_length_m*cse380 + boom_pivot_radius_m*cse377 + c_slew*cse372 - cse138 - cse367 - cse369 - cse371 - cse376 + cse52*d_wz_B_radps;
  const double cse387 = arm_mass_kg*cse381 - cse171 - cse172 - cse173 + cse206 + cse296 + cse384*derived63 + cse385*derived57 + cse386*tool_mass_kg;
  const double cse388 = boom_mass_kg*cse379 + cse230 + cse380*derived68 + cse387;
  const double cse389 = cse250 + cse374*slew_mass_kg - cse375*derived80 + cse388;
  const double cse390 = d_wx_B_radps*s_slew;
  const double cse391 = -c_slew*d_wy_B_radps + cse133 + cse390;
  const double cse395 = -cse391;
  const double cse397 = c_slew*cse370 + c_slew*d_wy_B_radps*slew_bearing_z_m + cse135 + cse372*s_slew - cse390*slew_bearing_z_m + cse49*d_wz_B_radps;
  const double cse396 = cse120 + cse15*derived99 - cse18*derived101 + d_vz_B_mps + d_wx_B_radps*slew_bearing_y_m - d_wy_B_radps*slew_bearing_x_m;
  const double cse398 = c_boom*cse397 + cse142 + cse395*cse53 + cse396*s_boom;
  const double cse392 = cse391 + d_joint_boom_rate_radps;
  const double cse393 = -cse392;
  const double cse394 = boom_length_m*cse393;
  const double cse399 = c_boom*cse396 + cse143 + cse395*cse54 - cse397*s_boom;
  const double cse400 = -c_arm*cse394 + c_arm*cse399 - cse148 - cse398*s_arm;
  const double cse401 = cse392 + d_joint_arm_rate_radps;
  const double cse403 = -cse401;
  const double cse402 = -cse401 - d_joint_tool_rate_radps;
  const double cse404 = arm_length_m*cse403;
  const double cse405 = c_arm*cse398 + cse146 - cse394*s_arm + cse399*s_arm;
  const double cse406 = c_tool*cse400 - c_tool*cse404 - cse153 - cse405*s_tool;
  const double cse407 = -cse183 - cse402*derived57 + cse406*tool_mass_kg;
  const double cse408 = c_tool*cse407;
  const double cse409 = -cse178 + tool_mass_kg*(c_tool*cse405 + cse151 + cse400*s_tool - cse404*s_tool);
  const double cse410 = cse409*s_tool;
  const double cse411 = arm_mass_kg*cse400 + cse207 - cse403*derived63 + cse408 + cse410;
  const double cse412 = arm_mass_kg*cse405 + c_tool*cse409 - cse203 - cse407*s_tool;
  const double cse413 = boom_mass_kg*cse398 + c_arm*cse412 - cse227 - cse411*s_arm;
  const double cse414 = c_arm*cse411;
  const double cse415 = cse412*s_arm;
  const double cse416 = boom_mass_kg*cse399 + cse231 - cse393*derived68 + cse414 + cse415;
  const double cse417 = c_boom*cse413 + cse249 + cse395*derived80 + cse397*slew_mass_kg - cse416*s_boom;
  const double cse418 = cse176 + cse385*derived59 + cse386*derived57;
  const double cse419 = cse165 + tool_inertia_kgm2*(c_tool*cse383 + cse149 + cse384*s_tool);
  const double cse420 = arm_length_m*(-cse180 + cse385*derived57 + cse386*tool_mass_kg) + c_tool*cse418 + cse202 + cse381*derived63 + cse384*derived65 + cse419*s_tool;
  const double cse421 = c_tool*cse419 + cse194 + cse383*segment_axial_inertia_kgm2 - cse418*s_tool;
  const double cse422 = boom_length_m*cse387 + c_arm*cse420 + cse226 + cse379*derived68 + cse380*derived71 + cse421*s_arm;
  const double cse423 = c_arm*cse421 + cse218 + cse382*segment_axial_inertia_kgm2 - cse420*s_arm;
  const double cse424 = -boom_pivot_height_m*cse388 + c_boom*cse423 - cse234 - cse374*derived80 + cse375*derived79 - cse422*s_boom;
  const double cse425 = -arm_length_m*cse408 - arm_length_m*cse410 - boom_length_m*cse414 - boom_length_m*cse415 + cse169 - cse197 - cse198 + cse201*v_arm_2 + cse205*v_arm_3 - cse221 - cse222 + cse225*v_boom_2 + cse229*v_boom_3 + cse238 + cse393*derived71 + cse395*derived79 + cse397*derived80 - cse399*derived68 - cse400*derived63 + cse402*derived59 + cse403*derived65 - cse406*derived57 + cse413*cse53 + cse416*cse54;
  const double derived132 = p[279];
  const double arm_com_m = p[68];
  const double cse426 = R_W_arm_00*arm_com_m + p_W_arm_0;
  const double boom_com_m = p[64];
  const double cse427 = R_W_boom_00*boom_com_m + p_W_boom_0;
  const double slew_com_height_m = p[57];
  const double cse428 = R_W_slew_02*slew_com_height_m + p_W_slew_0;
  const double tool_com_m = p[72];
  const double cse429 = R_W_tool_00*tool_com_m + p_W_tool_0;
  const double cse430 = R_W_arm_10*arm_com_m + p_W_arm_1;
  const double cse431 = R_W_boom_10*boom_com_m + p_W_boom_1;
  const double cse432 = R_W_slew_12*slew_com_height_m + p_W_slew_1;
  const double cse433 = R_W_tool_10*tool_com_m + p_W_tool_1;
  const double cse434 = R_W_arm_20*arm_com_m + p_W_arm_2;
  const double cse435 = R_W_boom_20*boom_com_m + p_W_boom_2;
  const double cse436 = R_W_slew_22*slew_com_height_m + p_W_slew_2;
  const double cse437 = R_W_tool_20*tool_com_m + p_W_tool_2;
  const double cse438 = (0.5)*axle_izz_kgm2;
  const double cse439 = (0.5)*chassis_mass_kg;
  const double cse440 = (0.5)*segment_axial_inertia_kgm2;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse441 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse442 = (0.5)*arm_mass_kg*(v_arm_3*v_arm_3) + (0.5)*boom_mass_kg*(v_boom_3*v_boom_3) + (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + (0.5)*cse156*v_tool_2 + (0.5)*cse158*v_tool_1 - 0.5*cse161*v_tool_5 + (0.5)*cse164*v_tool_4 + (0.5)*cse186*v_arm_2 + (0.5)*cse188*v_arm_1 + (0.5)*cse190*v_arm_5 + (0.5)*cse193*v_arm_4 + (0.5)*cse210*v_boom_2 + (0.5)*cse212*v_boom_1 + (0.5)*cse214*v_boom_5 + (0.5)*cse217*v_boom_4 + (0.5)*cse239*v_slew_1 + (0.5)*cse240*v_slew_0 - 0.5*cse243*v_slew_4 + (0.5)*cse245*v_slew_3 + cse438*(v_front_axle_2*v_front_axle_2) + cse438*(v_rear_axle_2*v_rear_axle_2) + cse439*(vx_B_mps*vx_B_mps) + cse439*(vy_B_mps*vy_B_mps) + cse439*(vz_B_mps*vz_B_mps) + cse440*(v_arm_0*v_arm_0) + cse440*(v_boom_0*v_boom_0) + cse441*(wheel_speed_fl_radps*wheel_speed_fl_radps) + cse441*(wheel_speed_fr_radps*wheel_speed_fr_radps) + cse441*(wheel_speed_rl_radps*wheel_speed_rl_radps) + cse441*(wheel_speed_rr_radps*wheel_speed_rr_radps) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*slew_izz_kgm2*(v_slew_2*v_slew_2) + (0.5)*slew_mass_kg*(v_slew_5*v_slew_5) + (0.5)*tool_inertia_kgm2*(v_tool_0*v_tool_0) + (0.5)*tool_mass_kg*(v_tool_3*v_tool_3) + (0.5)*v_front_axle_0*(cse279 + cse281) + (0.5)*v_front_axle_1*(cse274 + cse275) + (0.5)*v_front_axle_4*(cse273 + cse283) + (0.5)*v_front_axle_slider_3*(cse280 + cse287) + (0.5)*v_rear_axle_0*(cse258 + cse260) + (0.5)*v_rear_axle_1*(cse253 + cse254) + (0.5)*v_rear_axle_4*(cse252 + cse262) + (0.5)*v_rear_axle_slider_3*(cse259 + cse266);
  const double derived134 = p[281];
  const double derived136 = p[283];
  const double derived138 = p[285];
  const double derived140 = p[287];
  const double cse443 = (0.5)*cyl_bristle_stiffness_npm;
  const double cse444 = (0.5)*tire_long_stiffness_npm;
  const double cse445 = (0.5)*tire_lat_stiffness_npm;
  const double cse446 = (0.5)*derived109;
  const double cse447 = ((derived4 + strut_travel_m_front_left)*(derived4 + strut_travel_m_front_left));
  const double cse448 = (0.5)*spring_rate_front_npm;
  const double cse449 = ((derived4 + strut_travel_m_front_right)*(derived4 + strut_travel_m_front_right));
  const double cse450 = ((derived5 + strut_travel_m_rear_left)*(derived5 + strut_travel_m_rear_left));
  const double cse451 = (0.5)*spring_rate_rear_npm;
  const double cse452 = ((derived5 + strut_travel_m_rear_right)*(derived5 + strut_travel_m_rear_right));
  const double cse453 = ((1.0/4000000.0))*strut_travel_m_front_left;
  const double cse454 = -(1.0/4000000.0)*travel_compression_m;
  const double cse455 = -travel_compression_m;
  const double cse456 = cse455 + strut_travel_m_front_left;
  const double cse457 = ((1.0/4000000.0))*strut_travel_m_front_right;
  const double cse458 = cse455 + strut_travel_m_front_right;
  const double cse459 = ((1.0/4000000.0))*strut_travel_m_rear_left;
  const double cse460 = cse455 + strut_travel_m_rear_left;
  const double cse461 = ((1.0/4000000.0))*strut_travel_m_rear_right;
  const double cse462 = cse455 + strut_travel_m_rear_right;
  const double cse463 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse464 = -strut_travel_m_front_left - travel_rebound_m;
  const double cse465 = -strut_travel_m_front_right - travel_rebound_m;
  const double cse466 = -strut_travel_m_rear_left - travel_rebound_m;
  const double cse467 = -strut_travel_m_rear_right - travel_rebound_m;
  const double wheel_height_fl_m = tire_wheel_height_m[0];  // [m] front left wheel centre above the road
  const double cse468 = tire_radius_m - wheel_height_fl_m;
  const double derived139 = p[286];
  const double cse469 = (cse468*cse468)*derived139;
  const double cse470 = ((1.0/100.0))*tire_vertical_stiffness_npm;
  const double cse471 = (0.25)*tire_vertical_stiffness_npm;
  const double wheel_height_fr_m = tire_wheel_height_m[1];  // [m] front right wheel centre above the road
  const double cse472 = tire_radius_m - wheel_height_fr_m;
  const double cse473 = (cse472*cse472)*derived139;
  const double wheel_height_rl_m = tire_wheel_height_m[2];  // [m] rear left wheel centre above the road
  const double cse474 = tire_radius_m - wheel_height_rl_m;
  const double cse475 = (cse474*cse474)*derived139;
  const double wheel_height_rr_m = tire_wheel_height_m[3];  // [m] rear right wheel centre above the road
  const double cse476 = tire_radius_m - wheel_height_rr_m;
  const double cse477 = (cse476*cse476)*derived139;
  const double cse478 = (arm_cyl_position_m*arm_cyl_position_m);
  const double cse479 = 1000.0*arm_cyl_position_m;
  const double derived133 = p[280];
  const double cse480 = arm_cyl_position_m + derived133;
  const double cse481 = (cse480*cse480);
  const double cse482 = (boom_cyl_position_m*boom_cyl_position_m);
  const double cse483 = 1000.0*boom_cyl_position_m;
  const double derived135 = p[282];
  const double cse484 = boom_cyl_position_m + derived135;
  const double cse485 = (cse484*cse484);
  const double cse486 = (tool_cyl_position_m*tool_cyl_position_m);
  const double cse487 = 1000.0*tool_cyl_position_m;
  const double derived137 = p[284];
  const double cse488 = derived137 + tool_cyl_position_m;
  const double cse489 = (cse488*cse488);
  const double cse490 = -joint_slew_rad + slew_min_rad;
  const double cse491 = (cse490*cse490);
  const double cse492 = joint_slew_rad - slew_max_rad;
  const double cse493 = (cse492*cse492);
  const double cse494 = 1000.0*joint_slew_rad;
  const double cse495 = (arm_bristle_m*arm_bristle_m)*cse443 - arm_mass_kg*(-cse426*derived99 + cse430*derived101 - cse434*derived100) + (boom_bristle_m*boom_bristle_m)*cse443 - boom_mass_kg*(-cse427*derived99 + cse431*derived101 - cse435*derived100) + (brake_bristle_fl_rad*brake_bristle_fl_rad)*brake_capacity_fl_Nm*cse446 + (brake_bristle_fr_rad*brake_bristle_fr_rad)*brake_capacity_fr_Nm*cse446 + (brake_bristle_rl_rad*brake_bristle_rl_rad)*brake_capacity_rl_Nm*cse446 + (brake_bristle_rr_rad*brake_bristle_rr_rad)*brake_capacity_rr_Nm*cse446 + bump_stop_rate_npm2*(-cse453 - cse463 + ((1.0/6.0))*(cse464*cse464*cse464) + ((1.0/6.0))*(((cse464*cse464) + (1.0/1000000.0))*std::sqrt((cse464*cse464) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse453 + cse454 + ((1.0/6.0))*(cse456*cse456*cse456) + ((1.0/6.0))*(((cse456*cse456) + (1.0/1000000.0))*std::sqrt((cse456*cse456) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse454 + cse457 + ((1.0/6.0))*(cse458*cse458*cse458) + ((1.0/6.0))*(((cse458*cse458) + (1.0/1000000.0))*std::sqrt((cse458*cse458) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse454 + cse459 + ((1.0/6.0))*(cse460*cse460*cse460) + ((1.0/6.0))*(((cse460*cse460) + (1.0/1000000.0))*std::sqrt((cse460*cse460) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse454 + cse461 + ((1.0/6.0))*(cse462*cse462*cse462) + ((1.0/6.0))*(((cse462*cse462) + (1.0/1000000.0))*std::sqrt((cse462*cse462) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse457 - cse463 + ((1.0/6.0))*(cse465*cse465*cse465) + ((1.0/6.0))*(((cse465*cse465) + (1.0/1000000.0))*std::sqrt((cse465*cse465) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse459 - cse463 + ((1.0/6.0))*(cse466*cse466*cse466) + ((1.0/6.0))*(((cse466*cse466) + (1.0/1000000.0))*std::sqrt((cse466*cse466) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse461 - cse463 + ((1.0/6.0))*(cse467*cse467*cse467) + ((1.0/6.0))*(((cse467*cse467) + (1.0/1000000.0))*std::sqrt((cse467*cse467) + (1.0/1000000.0)))) - chassis_mass_kg*(-derived100*z_W_m + derived101*y_W_m - derived99*x_W_m) + cse443*(tool_bristle_m*tool_bristle_m) + cse444*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse444*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse444*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse444*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse445*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse445*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse445*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse445*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cse447*cse448 + cse448*cse449 + cse450*cse451 + cse451*cse452 + cylinder_stop_stiffness_npm*(-cse28*std::sqrt(cse482 + (1.0/1000000.0)) + (0.25)*cse482 + (0.25)*cse484*std::sqrt(cse485 + (1.0/1000000.0)) + (0.25)*cse485 - (1.0/4000000.0)*std::asinh(cse483) + ((1.0/4000000.0))*std::asinh(cse483 + derived136)) + cylinder_stop_stiffness_npm*(-cse30*std::sqrt(cse478 + (1.0/1000000.0)) + (0.25)*cse478 + (0.25)*cse480*std::sqrt(cse481 + (1.0/1000000.0)) + (0.25)*cse481 - (1.0/4000000.0)*std::asinh(cse479) + ((1.0/4000000.0))*std::asinh(cse479 + derived134)) + cylinder_stop_stiffness_npm*(-cse32*std::sqrt(cse486 + (1.0/1000000.0)) + (0.25)*cse486 + (0.25)*cse488*std::sqrt(cse489 + (1.0/1000000.0)) + (0.25)*cse489 - (1.0/4000000.0)*std::asinh(cse487) + ((1.0/4000000.0))*std::asinh(cse487 + derived138)) + derived140*(cse468*cse471*std::sqrt(cse469 + 10000.0) + (0.25)*cse469 + 2500.0*std::asinh(cse468*cse470)) + derived140*(cse471*cse472*std::sqrt(cse473 + 10000.0) + (0.25)*cse473 + 2500.0*std::asinh(cse470*cse472)) + derived140*(cse471*cse474*std::sqrt(cse475 + 10000.0) + (0.25)*cse475 + 2500.0*std::asinh(cse470*cse474)) + derived140*(cse471*cse476*std::sqrt(cse477 + 10000.0) + (0.25)*cse477 + 2500.0*std::asinh(cse470*cse476)) - front_axle_mass_kg*(-cse338*derived99 + cse340*derived101 - cse342*derived100) - rear_axle_mass_kg*(-cse348*derived99 + cse350*derived101 - cse352*derived100) + (0.5)*(slew_bristle_rad*slew_bristle_rad)*slew_bristle_stiffness_Nmprad - slew_mass_kg*(-cse428*derived99 + cse432*derived101 - cse436*derived100) + slew_stop_stiffness_Nmprad*((0.25)*cse490*std::sqrt(cse491 + (1.0/1000000.0)) + (0.25)*cse491 + (0.25)*cse492*std::sqrt(cse493 + (1.0/1000000.0)) + (0.25)*cse493 + ((1.0/4000000.0))*std::asinh(cse494 - 1000.0*slew_max_rad) - (1.0/4000000.0)*std::asinh(cse494 - 1000.0*slew_min_rad)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse447 + (1.0/100000000.0))*std::sqrt(cse447 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse449 + (1.0/100000000.0))*std::sqrt(cse449 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse450 + (1.0/100000000.0))*std::sqrt(cse450 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse452 + (1.0/100000000.0))*std::sqrt(cse452 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) - tool_mass_kg*(-cse429*derived99 + cse433*derived101 - cse437*derived100);
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse332;  // chassis_vx_W_mps
  y[7] = cse333;  // chassis_vy_W_mps
  y[8] = cse334;  // chassis_vz_W_mps
  y[9] = vx_B_mps;  // chassis_vx_B_mps
  y[10] = vy_B_mps;  // chassis_vy_B_mps
  y[11] = vz_B_mps;  // chassis_vz_B_mps
  y[12] = wx_B_radps;  // chassis_wx_B_radps
  y[13] = wy_B_radps;  // chassis_wy_B_radps
  y[14] = wz_B_radps;  // chassis_wz_B_radps
  y[15] = cse335;  // yaw_rate_radps
  y[16] = cse329 + d_vx_B_mps - vy_B_mps*wz_B_radps;  // chassis_ax_B_mps2
  y[17] = cse330 + d_vy_B_mps - vz_B_mps*wx_B_radps;  // chassis_ay_B_mps2
  y[18] = cse331 + d_vz_B_mps - vx_B_mps*wy_B_radps;  // chassis_az_B_mps2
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
  y[34] = cse337 + cse338;  // wheel_centre_fl_x_W_m
  y[35] = cse339 + cse340;  // wheel_centre_fl_y_W_m
  y[36] = cse341 + cse342;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = cse343 - cse344;  // wheel_centre_fl_y_C_m
  y[39] = cse345 + cse346;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse337 + cse338;  // wheel_centre_fr_x_W_m
  y[48] = -cse339 + cse340;  // wheel_centre_fr_y_W_m
  y[49] = -cse341 + cse342;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse343 - cse344;  // wheel_centre_fr_y_C_m
  y[52] = -cse345 + cse346;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse347 + cse348;  // wheel_centre_rl_x_W_m
  y[61] = cse349 + cse350;  // wheel_centre_rl_y_W_m
  y[62] = cse351 + cse352;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = cse353 - cse354;  // wheel_centre_rl_y_C_m
  y[65] = cse355 + cse356;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse347 + cse348;  // wheel_centre_rr_x_W_m
  y[74] = -cse349 + cse350;  // wheel_centre_rr_y_W_m
  y[75] = -cse351 + cse352;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse353 - cse354;  // wheel_centre_rr_y_C_m
  y[78] = -cse355 + cse356;  // wheel_centre_rr_z_C_m
  y[79] = cse358;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse357)/cse358;  // load_transfer_ratio
  y[81] = cse41;  // slew_bearing_x_W_m
  y[82] = cse42;  // slew_bearing_y_W_m
  y[83] = cse43;  // slew_bearing_z_W_m
  y[84] = joint_slew_rad;  // joint_slew_rad
  y[85] = joint_boom_rad;  // joint_boom_rad
  y[86] = joint_arm_rad;  // joint_arm_rad
  y[87] = joint_tool_rad;  // joint_tool_rad
  y[88] = joint_slew_rate_radps;  // joint_slew_rate_radps
  y[89] = joint_boom_rate_radps;  // joint_boom_rate_radps
  y[90] = joint_arm_rate_radps;  // joint_arm_rate_radps
  y[91] = joint_tool_rate_radps;  // joint_tool_rate_radps
  y[92] = d_joint_slew_rate_radps;  // joint_slew_accel_radps2
  y[93] = d_joint_boom_rate_radps;  // joint_boom_accel_radps2
  y[94] = d_joint_arm_rate_radps;  // joint_arm_accel_radps2
  y[95] = d_joint_tool_rate_radps;  // joint_tool_accel_radps2
  y[96] = boom_cyl_position_m;  // boom_cyl_position_m
  y[97] = boom_cyl_velocity_mps;  // boom_cyl_velocity_mps
  y[98] = boom_lever_m;  // boom_lever_m
  y[99] = arm_cyl_position_m;  // arm_cyl_position_m
  y[100] = arm_cyl_velocity_mps;  // arm_cyl_velocity_mps
  y[101] = arm_lever_m;  // arm_lever_m
  y[102] = tool_cyl_position_m;  // tool_cyl_position_m
  y[103] = tool_cyl_velocity_mps;  // tool_cyl_velocity_mps
  y[104] = tool_lever_m;  // tool_lever_m
  y[105] = p_A_slew_Pa;  // p_A_slew_Pa
  y[106] = p_B_slew_Pa;  // p_B_slew_Pa
  y[107] = Q_A_slew_m3ps;  // Q_A_slew_m3ps
  y[108] = Q_B_slew_m3ps;  // Q_B_slew_m3ps
  y[109] = valve_slew;  // valve_slew
  y[110] = Q_A_slew_m3ps*p_A_slew_Pa + Q_B_slew_m3ps*p_B_slew_Pa;  // hydraulic_power_slew_W
  y[111] = slew_actuator_force;  // slew_actuator_force
  y[112] = slew_joint_torque_Nm;  // slew_joint_torque_Nm
  y[113] = p_A_boom_Pa;  // p_A_boom_Pa
  y[114] = p_B_boom_Pa;  // p_B_boom_Pa
  y[115] = Q_A_boom_m3ps;  // Q_A_boom_m3ps
  y[116] = Q_B_boom_m3ps;  // Q_B_boom_m3ps
  y[117] = valve_boom;  // valve_boom
  y[118] = Q_A_boom_m3ps*p_A_boom_Pa + Q_B_boom_m3ps*p_B_boom_Pa;  // hydraulic_power_boom_W
  y[119] = boom_actuator_force;  // boom_actuator_force
  y[120] = boom_joint_torque_Nm;  // boom_joint_torque_Nm
  y[121] = p_A_arm_Pa;  // p_A_arm_Pa
  y[122] = p_B_arm_Pa;  // p_B_arm_Pa
  y[123] = Q_A_arm_m3ps;  // Q_A_arm_m3ps
  y[124] = Q_B_arm_m3ps;  // Q_B_arm_m3ps
  y[125] = valve_arm;  // valve_arm
  y[126] = Q_A_arm_m3ps*p_A_arm_Pa + Q_B_arm_m3ps*p_B_arm_Pa;  // hydraulic_power_arm_W
  y[127] = arm_actuator_force;  // arm_actuator_force
  y[128] = arm_joint_torque_Nm;  // arm_joint_torque_Nm
  y[129] = p_A_tool_Pa;  // p_A_tool_Pa
  y[130] = p_B_tool_Pa;  // p_B_tool_Pa
  y[131] = Q_A_tool_m3ps;  // Q_A_tool_m3ps
  y[132] = Q_B_tool_m3ps;  // Q_B_tool_m3ps
  y[133] = valve_tool;  // valve_tool
  y[134] = Q_A_tool_m3ps*p_A_tool_Pa + Q_B_tool_m3ps*p_B_tool_Pa;  // hydraulic_power_tool_W
  y[135] = tool_actuator_force;  // tool_actuator_force
  y[136] = tool_joint_torque_Nm;  // tool_joint_torque_Nm
  y[137] = p_supply_Pa;  // p_supply_Pa
  y[138] = pump_flow_m3ps;  // pump_flow_m3ps
  y[139] = relief_flow_m3ps;  // relief_flow_m3ps
  y[140] = pump_motor_speed_radps;  // pump_motor_speed_radps
  y[141] = p_supply_Pa*pump_flow_m3ps;  // hydraulic_power_pump_W
  y[142] = c_slew*cse362 + slew_bearing_x_m;  // tool_tip_x_C_m
  y[143] = cse362*s_slew + slew_bearing_y_m;  // tool_tip_y_C_m
  y[144] = cse363 + derived131;  // tool_tip_z_C_m
  y[145] = R_W_tool_00*tool_length_m + p_W_tool_0;  // tool_tip_x_W_m
  y[146] = R_W_tool_10*tool_length_m + p_W_tool_1;  // tool_tip_y_W_m
  y[147] = R_W_tool_20*tool_length_m + p_W_tool_2;  // tool_tip_z_W_m
  y[148] = R_W_slew_01*cse364 + R_W_tool_00*v_tool_3 + R_W_tool_02*cse365;  // tool_tip_vx_W_mps
  y[149] = R_W_slew_11*cse364 + R_W_tool_10*v_tool_3 + R_W_tool_12*cse365;  // tool_tip_vy_W_mps
  y[150] = R_W_slew_21*cse364 + R_W_tool_20*v_tool_3 + R_W_tool_22*cse365;  // tool_tip_vz_W_mps
  y[151] = cse362;  // tool_reach_m
  y[152] = boom_pivot_height_m + cse363;  // tool_height_m
  y[153] = joint_arm_rad + joint_boom_rad + joint_tool_rad;  // tool_pitch_rad
  y[154] = -c_slew*cse417 + cse389*s_slew;  // base_force_x_C_N
  y[155] = -c_slew*cse389 - cse417*s_slew;  // base_force_y_C_N
  y[156] = -c_boom*cse416 - cse251 - cse396*slew_mass_kg - cse413*s_boom;  // base_force_z_C_N
  y[157] = -c_slew*cse424 + cse425*s_slew;  // base_moment_x_C_Nm
  y[158] = -c_slew*cse425 - cse424*s_slew;  // base_moment_y_C_Nm
  y[159] = -boom_pivot_radius_m*cse388 - c_boom*cse422 - cse246 - cse377*slew_izz_kgm2 - cse423*s_boom;  // base_moment_z_C_Nm
  y[160] = derived132*(arm_mass_kg*cse426 + boom_mass_kg*cse427 + chassis_mass_kg*x_W_m + cse338*front_axle_mass_kg + cse348*rear_axle_mass_kg + cse428*slew_mass_kg + cse429*tool_mass_kg);  // machine_com_x_W_m
  y[161] = derived132*(arm_mass_kg*cse430 + boom_mass_kg*cse431 + chassis_mass_kg*y_W_m + cse340*front_axle_mass_kg + cse350*rear_axle_mass_kg + cse432*slew_mass_kg + cse433*tool_mass_kg);  // machine_com_y_W_m
  y[162] = derived132*(arm_mass_kg*cse434 + boom_mass_kg*cse435 + chassis_mass_kg*z_W_m + cse342*front_axle_mass_kg + cse352*rear_axle_mass_kg + cse436*slew_mass_kg + cse437*tool_mass_kg);  // machine_com_z_W_m
  y[163] = cse442;  // energy_kinetic_J
  y[164] = cse495;  // energy_potential_J
  y[165] = cse442 + cse495;  // energy_mechanical_J
}

void slew_wrench_raw(double t, const double* x, const double* u, const double* p, const double* ud,
                      double* w) noexcept {
  (void)t;
  (void)u;
  (void)ud;
  // sines and cosines of the 7 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[38], x[37], x[4], x[3], x[5], x[39], x[40], 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double boom_pivot_height_m = p[61];
  const double c_boom = trig_cos[0];
  const double derived79 = p[226];
  const double derived80 = p[227];
  const double s_boom = trig_sin[0];
  const double slew_izz_kgm2 = p[58];
  const double c_slew = trig_cos[1];
  const double wx_B_radps = x[6];
  const double cse33 = c_slew*wx_B_radps;
  const double s_slew = trig_sin[1];
  const double wy_B_radps = x[7];
  const double cse34 = s_slew*wy_B_radps;
  const double v_slew_0 = cse33 + cse34;
  const double cse35 = c_slew*wy_B_radps;
  const double cse36 = s_slew*wx_B_radps;
  const double v_slew_1 = cse35 - cse36;
  const double joint_slew_rate_radps = x[41];
  const double wz_B_radps = x[8];
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double vz_B_mps = x[11];
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse195 = derived79*v_slew_1;
  const double slew_bearing_z_m = p[55];
  const double vx_B_mps = x[9];
  const double vy_B_mps = x[10];
  const double cse37 = c_slew*slew_bearing_y_m;
  const double cse38 = -cse37 + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse35*slew_bearing_z_m - cse36*slew_bearing_z_m + cse38*wz_B_radps + s_slew*vy_B_mps;
  const double cse196 = derived80*v_slew_3;
  const double cse197 = cse195*v_slew_2 + cse196*v_slew_2 - derived80*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double cse110 = joint_slew_rate_radps*v_slew_1;
  const double ud0 = ud[0];
  const double cse247 = c_slew*ud0;
  const double ud1 = ud[1];
  const double cse248 = s_slew*ud1;
  const double cse249 = cse110 + cse247 + cse248;
  const double boom_mass_kg = p[63];
  const double derived68 = p[215];
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double boom_pivot_radius_m = p[60];
  const double cse43 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse43*v_slew_1 - s_boom*v_slew_3;
  const double cse179 = boom_mass_kg*v_boom_5;
  const double cse42 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse42*v_slew_1 + s_boom*v_slew_5;
  const double cse191 = boom_mass_kg*v_boom_3;
  const double joint_boom_rate_radps = x[42];
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double cse192 = derived68*v_boom_1;
  const double cse193 = -cse179*v_boom_0 + cse191*v_boom_2 + cse192*v_boom_0;
  const double cse250 = boom_pivot_height_m*cse249;
  const double ud10 = ud[10];
  const double ud2 = ud[2];
  const double cse251 = ud10 + ud2;
  const double cse39 = c_slew*slew_bearing_x_m;
  const double cse40 = s_slew*slew_bearing_y_m;
  const double cse41 = cse39 + cse40;
  const double cse116 = joint_slew_rate_radps*v_slew_3;
  const double cse252 = cse247*slew_bearing_z_m;
  const double cse253 = cse248*slew_bearing_z_m;
  const double ud3 = ud[3];
  const double derived99 = p[246];
  const double c_pitch = trig_cos[2];
  const double c_yaw = trig_cos[3];
  const double cse7 = c_pitch*c_yaw;
  const double derived100 = p[247];
  const double s_pitch = trig_sin[2];
  const double cse91 = derived100*s_pitch;
  const double derived101 = p[248];
  const double s_yaw = trig_sin[3];
  const double cse14 = c_pitch*s_yaw;
  const double cse92 = cse14*derived101;
  const double cse93 = cse7*derived99 - cse91 - cse92;
  const double cse254 = cse93 + ud3;
  const double cse255 = cse254*s_slew;
  const double ud4 = ud[4];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double cse8 = c_roll*s_yaw;
  const double cse9 = -c_yaw*s_pitch*s_roll + cse8;
  const double cse11 = s_roll*s_yaw;
  const double cse12 = c_roll*c_yaw;
  const double cse15 = cse11*s_pitch + cse12;
  const double cse17 = c_pitch*s_roll;
  const double cse95 = cse17*derived100;
  const double cse256 = -cse15*derived101 - cse9*derived99 + cse95 + ud4;
  const double cse257 = -c_slew*cse256 + cse116 + cse252 + cse253 + cse255 - cse41*ud2;
  const double cse258 = -boom_pivot_radius_m*cse251 + cse250 + cse257;
  const double cse259 = -cse258;
  const double cse119 = joint_boom_rate_radps*v_boom_0;
  const double cse260 = c_boom*cse251 - cse119 - cse249*s_boom;
  const double arm_mass_kg = p[67];
  const double derived57 = p[204];
  const double derived63 = p[210];
  const double tool_mass_kg = p[71];
  const double cse10 = -cse9;
  const double R_W_slew_01 = c_slew*cse10 - cse7*s_slew;
  const double tool_force_x_W_N = u[14];
  const double cse144 = R_W_slew_01*tool_force_x_W_N;
  const double R_W_slew_11 = c_slew*cse15 - cse14*s_slew;
  const double tool_force_y_W_N = u[15];
  const double cse145 = R_W_slew_11*tool_force_y_W_N;
  const double R_W_slew_21 = c_slew*cse17 + s_pitch*s_slew;
  const double tool_force_z_W_N = u[16];
  const double cse146 = R_W_slew_21*tool_force_z_W_N;
  const double c_arm = trig_cos[5];
  const double s_arm = trig_sin[5];
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double boom_length_m = p[62];
  const double cse44 = boom_length_m*v_boom_1;
  const double v_arm_5 = -c_arm*cse44 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse160 = arm_mass_kg*v_arm_5;
  const double v_arm_3 = c_arm*v_boom_3 - cse44*s_arm + s_arm*v_boom_5;
  const double cse172 = arm_mass_kg*v_arm_3;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double cse173 = derived63*v_arm_1;
  const double cse174 = -cse160*v_arm_0 + cse172*v_arm_2 + cse173*v_arm_0;
  const double c_tool = trig_cos[6];
  const double s_tool = trig_sin[6];
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double cse135 = derived57*v_tool_1;
  const double arm_length_m = p[66];
  const double cse45 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse45 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse136 = tool_mass_kg*v_tool_5;
  const double cse152 = cse136*v_tool_0;
  const double v_tool_3 = c_tool*v_arm_3 - cse45*s_tool + s_tool*v_arm_5;
  const double cse154 = tool_mass_kg*v_tool_3;
  const double cse242 = cse135*v_tool_0 - cse152 + cse154*v_tool_2;
  const double cse261 = boom_length_m*cse260 - cse258;
  const double cse123 = joint_arm_rate_radps*v_arm_0;
  const double cse118 = joint_boom_rate_radps*v_boom_2;
  const double cse262 = c_boom*cse249 + cse118 + cse251*s_boom;
  const double cse264 = c_arm*cse260 - cse123 - cse262*s_arm;
  const double cse128 = joint_tool_rate_radps*v_tool_0;
  const double cse122 = joint_arm_rate_radps*v_arm_2;
  const double cse263 = c_arm*cse262 + cse122 + cse260*s_arm;
  const double cse265 = c_tool*cse264 - cse128 - cse263*s_tool;
  const double cse266 = arm_length_m*cse264 + boom_length_m*cse260 + boom_pivot_radius_m*cse251 + c_slew*cse256 - cse116 - cse250 - cse252 - cse253 - cse255 + cse41*ud2;
  const double cse267 = arm_mass_kg*cse261 - cse144 - cse145 - cse146 + cse174 + cse242 + cse264*derived63 + cse265*derived57 + cse266*tool_mass_kg;
  const double cse268 = boom_mass_kg*cse259 + cse193 + cse260*derived68 + cse267;
  const double cse269 = -cse257;
  const double derived71 = p[218];
  const double cse178 = derived68*v_boom_5;
  const double cse181 = derived68*v_boom_2;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse188 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse189 = -cse178*v_boom_0 + cse181*v_boom_3 - cse188*v_boom_1 + derived71*v_boom_0*v_boom_1;
  const double derived65 = p[212];
  const double cse147 = cse144 + cse145 + cse146;
  const double cse153 = cse147 + cse152 - derived57*v_tool_0*v_tool_1 - tool_mass_kg*v_tool_2*v_tool_3;
  const double cse159 = derived63*v_arm_5;
  const double cse162 = derived63*v_arm_2;
  const double cse169 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse170 = -cse159*v_arm_0 + cse162*v_arm_3 - cse169*v_arm_1 + derived65*v_arm_0*v_arm_1;
  const double derived59 = p[206];
  const double tool_length_m = p[70];
  const double cse134 = derived57*v_tool_5;
  const double cse137 = derived57*v_tool_2;
  const double tool_inertia_kgm2 = p[73];
  const double cse141 = tool_inertia_kgm2*v_tool_0;
  const double cse148 = -cse134*v_tool_0 + cse137*v_tool_3 - cse141*v_tool_1 + derived59*v_tool_0*v_tool_1;
  const double cse149 = -cse147*tool_length_m + cse148;
  const double cse270 = cse149 + cse265*derived59 + cse266*derived57;
  const double cse127 = joint_tool_rate_radps*v_tool_2;
  const double v_slew_4 = c_slew*vy_B_mps - cse33*slew_bearing_z_m - cse34*slew_bearing_z_m + cse41*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double cse132 = derived57*v_tool_4;
  const double cse133 = derived59*v_tool_2;
  const double cse138 = tool_mass_kg*v_tool_4;
  const double cse139 = v_tool_1*(-cse132 - cse133) + v_tool_2*(-cse134 + derived59*v_tool_1) + v_tool_4*(cse135 - cse136) + v_tool_5*(cse137 + cse138);
  const double cse271 = cse139 + tool_inertia_kgm2*(c_tool*cse263 + cse127 + cse264*s_tool);
  const double cse272 = arm_length_m*(-cse153 + cse265*derived57 + cse266*tool_mass_kg) + c_tool*cse270 + cse170 + cse261*derived63 + cse264*derived65 + cse271*s_tool;
  const double cse157 = derived63*v_arm_4;
  const double cse158 = derived65*v_arm_2;
  const double cse161 = arm_mass_kg*v_arm_4;
  const double cse163 = v_arm_1*(-cse157 - cse158) + v_arm_2*(-cse159 + derived65*v_arm_1) + v_arm_4*(-cse160 + derived63*v_arm_1) + v_arm_5*(cse161 + cse162);
  const double cse273 = c_tool*cse271 + cse163 + cse263*segment_axial_inertia_kgm2 - cse270*s_tool;
  const double cse274 = boom_length_m*cse267 + c_arm*cse272 + cse189 + cse259*derived68 + cse260*derived71 + cse273*s_arm;
  const double cse176 = derived68*v_boom_4;
  const double cse177 = derived71*v_boom_2;
  const double cse180 = boom_mass_kg*v_boom_4;
  const double cse182 = v_boom_1*(-cse176 - cse177) + v_boom_2*(-cse178 + derived71*v_boom_1) + v_boom_4*(-cse179 + derived68*v_boom_1) + v_boom_5*(cse180 + cse181);
  const double cse275 = c_arm*cse273 + cse182 + cse262*segment_axial_inertia_kgm2 - cse272*s_arm;
  const double R_W_slew_00 = c_slew*cse7 + cse10*s_slew;
  const double cse13 = cse11 + cse12*s_pitch;
  const double R_W_slew_02 = cse13;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double R_W_slew_10 = c_slew*cse14 + cse15*s_slew;
  const double cse16 = -c_yaw*s_roll + cse8*s_pitch;
  const double R_W_slew_12 = cse16;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_20 = -c_slew*s_pitch + cse17*s_slew;
  const double cse18 = c_pitch*c_roll;
  const double R_W_slew_22 = cse18;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double cse140 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse142 = -cse132*v_tool_0 - cse133*v_tool_0 + cse135*v_tool_3 + cse141*v_tool_2;
  const double cse143 = cse140*tool_length_m + cse142;
  const double cse166 = cse157*v_arm_0;
  const double cse167 = cse158*v_arm_0;
  const double cse185 = cse176*v_boom_0;
  const double cse186 = cse177*v_boom_0;
  const double cse198 = derived79*v_slew_0;
  const double cse199 = derived80*v_slew_1;
  const double cse200 = derived80*v_slew_4;
  const double cse201 = cse198*v_slew_2 + cse199*v_slew_5 - cse200*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double ud13 = ud[13];
  const double ud12 = ud[12];
  const double ud11 = ud[11];
  const double cse111 = joint_slew_rate_radps*v_slew_0;
  const double cse276 = s_slew*ud0;
  const double cse277 = -c_slew*ud1 + cse111 + cse276;
  const double cse278 = cse277 + ud11;
  const double cse279 = cse278 + ud12;
  const double cse280 = -cse279 - ud13;
  const double cse281 = -cse279;
  const double cse282 = -cse278;
  const double cse283 = -cse277;
  const double cse113 = joint_slew_rate_radps*v_slew_4;
  const double cse284 = c_slew*cse254 + c_slew*slew_bearing_z_m*ud1 + cse113 + cse256*s_slew - cse276*slew_bearing_z_m + cse38*ud2;
  const double cse121 = -joint_boom_rate_radps*v_boom_3;
  const double ud5 = ud[5];
  const double cse98 = cse18*derived100;
  const double cse286 = cse13*derived99 - cse16*derived101 + cse98 - slew_bearing_x_m*ud1 + slew_bearing_y_m*ud0 + ud5;
  const double cse288 = c_boom*cse286 + cse121 + cse283*cse43 - cse284*s_boom;
  const double cse126 = joint_arm_rate_radps*v_arm_3;
  const double cse285 = boom_length_m*cse282;
  const double cse120 = joint_boom_rate_radps*v_boom_5;
  const double cse287 = c_boom*cse284 + cse120 + cse283*cse42 + cse286*s_boom;
  const double cse289 = -c_arm*cse285 + c_arm*cse288 - cse126 - cse287*s_arm;
  const double cse131 = joint_tool_rate_radps*v_tool_3;
  const double cse290 = arm_length_m*cse281;
  const double cse124 = joint_arm_rate_radps*v_arm_5;
  const double cse291 = c_arm*cse287 + cse124 - cse285*s_arm + cse288*s_arm;
  const double cse292 = c_tool*cse289 - c_tool*cse290 - cse131 - cse291*s_tool;
  const double cse155 = cse154*v_tool_1;
  const double cse156 = cse140 + cse155 - derived57*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double cse293 = -cse156 - cse280*derived57 + cse292*tool_mass_kg;
  const double cse294 = c_tool*cse293;
  const double cse129 = joint_tool_rate_radps*v_tool_5;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double cse150 = cse138*v_tool_2 + derived57*(v_tool_1*v_tool_1) + derived57*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse151 = R_W_tool_00*tool_force_x_W_N + R_W_tool_10*tool_force_y_W_N + R_W_tool_20*tool_force_z_W_N + cse150;
  const double cse295 = -cse151 + tool_mass_kg*(c_tool*cse291 + cse129 + cse289*s_tool - cse290*s_tool);
  const double cse296 = cse295*s_tool;
  const double cse190 = -boom_mass_kg*v_boom_1*v_boom_5 + cse180*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double cse175 = cse161*v_arm_0 + cse162*v_arm_0 - cse172*v_arm_1;
  const double cse297 = arm_mass_kg*cse289 + cse175 - cse281*derived63 + cse294 + cse296;
  const double cse171 = -arm_mass_kg*v_arm_1*v_arm_5 + cse161*v_arm_2 + derived63*(v_arm_1*v_arm_1) + derived63*(v_arm_2*v_arm_2);
  const double cse298 = arm_mass_kg*cse291 + c_tool*cse295 - cse171 - cse293*s_tool;
  const double cse299 = boom_mass_kg*cse287 + c_arm*cse298 - cse190 - cse297*s_arm;
  const double cse300 = c_arm*cse297;
  const double cse301 = cse298*s_arm;
  const double cse194 = cse180*v_boom_0 + cse181*v_boom_0 - cse191*v_boom_1;
  const double cse302 = boom_mass_kg*cse288 + cse194 - cse282*derived68 + cse300 + cse301;
  const double cse202 = derived80*v_slew_0;
  const double slew_mass_kg = p[56];
  const double cse203 = slew_mass_kg*v_slew_4;
  const double cse204 = slew_mass_kg*v_slew_3;
  const double cse205 = v_slew_0*(-cse195 - cse196) + v_slew_1*(cse198 - cse200) + v_slew_3*(cse202 - cse203) + v_slew_4*(cse199 + cse204);
  const double cse206 = slew_mass_kg*v_slew_5;
  const double cse207 = cse202*v_slew_2 - cse203*v_slew_2 + cse206*v_slew_1;
  const double cse208 = cse199*v_slew_2 + cse204*v_slew_2 - cse206*v_slew_0;
  const double cse209 = cse203*v_slew_0 - cse204*v_slew_1 - derived80*(v_slew_0*v_slew_0) - derived80*(v_slew_1*v_slew_1);
  w[0] = -boom_pivot_height_m*cse268 + c_boom*cse275 - cse197 + cse249*derived79 - cse269*derived80 - cse274*s_boom;
  w[1] = -arm_length_m*cse294 - arm_length_m*cse296 - boom_length_m*cse300 - boom_length_m*cse301 + cse143 - cse166 - cse167 + cse169*v_arm_2 + cse173*v_arm_3 - cse185 - cse186 + cse188*v_boom_2 + cse192*v_boom_3 + cse201 + cse280*derived59 + cse281*derived65 + cse282*derived71 + cse283*derived79 + cse284*derived80 - cse288*derived68 - cse289*derived63 - cse292*derived57 + cse299*cse42 + cse302*cse43;
  w[2] = boom_pivot_radius_m*cse268 + c_boom*cse274 + cse205 + cse251*slew_izz_kgm2 + cse275*s_boom;
  w[3] = c_boom*cse299 + cse207 + cse283*derived80 + cse284*slew_mass_kg - cse302*s_boom;
  w[4] = cse208 - cse249*derived80 + cse268 + cse269*slew_mass_kg;
  w[5] = c_boom*cse302 + cse209 + cse286*slew_mass_kg + cse299*s_boom;
}

void mass_matrix_raw(double t, const double* x, const double* u, const double* p, double* M) noexcept {
  (void)t;
  (void)u;
  // sines and cosines of the 6 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[13], x[17], x[37], x[38], x[39], x[40], 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double derived98 = p[245];
  const double c_front_axle_roll = trig_cos[0];
  const double derived93 = p[240];
  const double cse97 = c_front_axle_roll*derived93;
  const double h_front_axle_in_parent_2 = cse97;
  const double derived6 = p[153];
  const double front_axle_heave_m = x[12];
  const double cse18 = derived6 + front_axle_heave_m;
  const double derived97 = p[244];
  const double front_axle_mass_kg = p[12];
  const double cse100 = (cse18*cse18);
  const double cse101 = front_axle_mass_kg*(cse100 + derived97);
  const double cse102 = cse101 + 2.0*cse18*h_front_axle_in_parent_2;
  const double Ibar_front_axle_slider_in_parent_00 = cse102 + derived98;
  const double derived92 = p[239];
  const double c_rear_axle_roll = trig_cos[1];
  const double derived87 = p[234];
  const double cse90 = c_rear_axle_roll*derived87;
  const double h_rear_axle_in_parent_2 = cse90;
  const double derived8 = p[155];
  const double rear_axle_heave_m = x[16];
  const double cse20 = derived8 + rear_axle_heave_m;
  const double derived91 = p[238];
  const double rear_axle_mass_kg = p[13];
  const double cse93 = (cse20*cse20);
  const double cse94 = rear_axle_mass_kg*(cse93 + derived91);
  const double cse95 = 2.0*cse20*h_rear_axle_in_parent_2 + cse94;
  const double Ibar_rear_axle_slider_in_parent_00 = cse95 + derived92;
  const double derived81 = p[228];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double cse41 = s_slew*slew_bearing_y_m;
  const double derived69 = p[216];
  const double c_boom = trig_cos[3];
  const double c_arm = trig_cos[4];
  const double derived57 = p[204];
  const double s_tool = trig_sin[5];
  const double cse48 = derived57*s_tool;
  const double h_tool_in_parent_2 = cse48;
  const double s_arm = trig_sin[4];
  const double derived63 = p[210];
  const double derived58 = p[205];
  const double c_tool = trig_cos[5];
  const double cse47 = c_tool*derived57;
  const double h_tool_in_parent_0 = cse47 + derived58;
  const double cse54 = derived63 + h_tool_in_parent_0;
  const double cse57 = c_arm*h_tool_in_parent_2 + cse54*s_arm;
  const double h_arm_in_parent_2 = cse57;
  const double s_boom = trig_sin[3];
  const double derived68 = p[215];
  const double derived64 = p[211];
  const double cse53 = h_tool_in_parent_2*s_arm;
  const double cse55 = c_arm*cse54;
  const double cse56 = -cse53 + cse55;
  const double h_arm_in_parent_0 = cse56 + derived64;
  const double cse65 = derived68 + h_arm_in_parent_0;
  const double cse66 = c_boom*cse65 - h_arm_in_parent_2*s_boom;
  const double h_boom_in_parent_0 = cse66 + derived69;
  const double cse78 = 2.0*h_boom_in_parent_0;
  const double cse79 = cse41*cse78;
  const double slew_bearing_z_m = p[55];
  const double derived80 = p[227];
  const double derived70 = p[217];
  const double cse67 = c_boom*h_arm_in_parent_2 + cse65*s_boom;
  const double h_boom_in_parent_2 = cse67 + derived70;
  const double cse80 = derived80 + h_boom_in_parent_2;
  const double cse81 = 2.0*cse80*slew_bearing_z_m;
  const double c_slew = trig_cos[2];
  const double cse82 = (c_slew*c_slew);
  const double derived72 = p[219];
  const double boom_pivot_height_m = p[61];
  const double cse68 = 2.0*boom_pivot_height_m*cse67;
  const double boom_length_m = p[62];
  const double derived59 = p[206];
  const double derived60 = p[207];
  const double tool_inertia_kgm2 = p[73];
  const double Ibar_tool_in_parent_02 = -c_tool*derived59*s_tool + c_tool*s_tool*tool_inertia_kgm2 - derived60*s_tool;
  const double cse58 = Ibar_tool_in_parent_02*s_arm;
  const double cse49 = (c_tool*c_tool);
  const double cse50 = (s_tool*s_tool);
  const double Ibar_tool_in_parent_00 = cse49*tool_inertia_kgm2 + cse50*derived59;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse59 = Ibar_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse60 = c_arm*cse59 - cse58;
  const double cse61 = Ibar_tool_in_parent_02*c_arm;
  const double derived62 = p[209];
  const double cse51 = c_tool*derived60;
  const double cse52 = 2.0*cse51;
  const double Ibar_tool_in_parent_22 = cse49*derived59 + cse50*tool_inertia_kgm2 + cse52 + derived62;
  const double derived65 = p[212];
  const double cse62 = Ibar_tool_in_parent_22 + derived65;
  const double cse63 = cse61 - cse62*s_arm;
  const double Ibar_arm_in_parent_02 = -boom_length_m*cse57 + c_arm*cse63 + cse60*s_arm;
  const double cse69 = Ibar_arm_in_parent_02*s_boom;
  const double Ibar_arm_in_parent_00 = c_arm*cse60 - cse63*s_arm;
  const double cse70 = Ibar_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse71 = c_boom*cse70 - cse69;
  const double cse72 = Ibar_arm_in_parent_02*c_boom;
  const double derived67 = p[214];
  const double cse64 = 2.0*boom_length_m*cse56;
  const double Ibar_arm_in_parent_22 = c_arm*(c_arm*cse62 + cse58) + cse64 + derived67 + s_arm*(cse59*s_arm + cse61);
  const double derived71 = p[218];
  const double cse73 = Ibar_arm_in_parent_22 + derived71;
  const double cse74 = cse72 - cse73*s_boom;
  const double Ibar_boom_in_parent_00 = c_boom*cse71 + cse68 - cse74*s_boom + derived72;
  const double derived79 = p[226];
  const double cse83 = Ibar_boom_in_parent_00 + derived79;
  const double cse84 = (s_slew*s_slew);
  const double derived61 = p[208];
  const double Ibar_tool_in_parent_11 = cse52 + derived61;
  const double derived66 = p[213];
  const double Ibar_arm_in_parent_11 = Ibar_tool_in_parent_11 + cse64 + derived66;
  const double derived74 = p[221];
  const double boom_pivot_radius_m = p[60];
  const double cse75 = 2.0*boom_pivot_radius_m*cse66;
  const double Ibar_boom_in_parent_11 = Ibar_arm_in_parent_11 + cse68 + cse75 + derived74;
  const double cse85 = Ibar_boom_in_parent_11 + derived79;
  const double Ibar_slew_in_parent_00 = cse79 + cse81 + cse82*cse83 + cse84*cse85 + derived81;
  const double chassis_ixx_kgm2 = p[4];
  const double cog_to_front_axle_m = p[8];
  const double s_front_axle_roll = trig_sin[0];
  const double cse96 = -derived93*s_front_axle_roll;
  const double h_front_axle_in_parent_1 = cse96;
  const double Ibar_front_axle_slider_in_parent_01 = -cog_to_front_axle_m*h_front_axle_in_parent_1;
  const double derived9 = p[156];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse89 = -derived87*s_rear_axle_roll;
  const double h_rear_axle_in_parent_1 = cse89;
  const double Ibar_rear_axle_slider_in_parent_01 = -derived9*h_rear_axle_in_parent_1;
  const double derived82 = p[229];
  const double slew_bearing_x_m = p[53];
  const double cse38 = c_slew*slew_bearing_y_m;
  const double Ibar_slew_in_parent_01 = c_slew*cse83*s_slew - c_slew*cse85*s_slew - cse38*h_boom_in_parent_0 + derived82 - h_boom_in_parent_0*s_slew*slew_bearing_x_m;
  const double cse237 = Ibar_front_axle_slider_in_parent_01 + Ibar_rear_axle_slider_in_parent_01 + Ibar_slew_in_parent_01;
  const double derived96 = p[243];
  const double Ibar_front_axle_slider_in_parent_02 = -cog_to_front_axle_m*h_front_axle_in_parent_2 - cse18*derived96;
  const double derived90 = p[237];
  const double Ibar_rear_axle_slider_in_parent_02 = -cse20*derived90 - derived9*h_rear_axle_in_parent_2;
  const double derived83 = p[230];
  const double derived73 = p[220];
  const double Ibar_boom_in_parent_02 = -boom_pivot_height_m*cse66 - boom_pivot_radius_m*cse67 + c_boom*cse74 + cse71*s_boom + derived73;
  const double cse76 = c_slew*h_boom_in_parent_0;
  const double cse86 = Ibar_boom_in_parent_02*c_slew - cse76*slew_bearing_z_m;
  const double Ibar_slew_in_parent_02 = -cse80*slew_bearing_x_m + cse86 + derived83;
  const double cse238 = Ibar_front_axle_slider_in_parent_02 + Ibar_rear_axle_slider_in_parent_02 + Ibar_slew_in_parent_02;
  const double h_front_axle_slider_in_parent_2 = cse18*front_axle_mass_kg + h_front_axle_in_parent_2;
  const double h_rear_axle_slider_in_parent_2 = cse20*rear_axle_mass_kg + h_rear_axle_in_parent_2;
  const double derived78 = p[225];
  const double h_slew_in_parent_2 = derived78 + h_boom_in_parent_2;
  const double cse239 = h_front_axle_slider_in_parent_2 + h_rear_axle_slider_in_parent_2 + h_slew_in_parent_2;
  const double cse240 = -cse239;
  const double derived77 = p[224];
  const double cse77 = h_boom_in_parent_0*s_slew;
  const double h_slew_in_parent_1 = cse77 + derived77;
  const double cse241 = h_front_axle_in_parent_1 + h_rear_axle_in_parent_1 + h_slew_in_parent_1;
  const double derived94 = p[241];
  const double derived7 = p[154];
  const double cse19 = derived7 - front_axle_heave_m;
  const double cse242 = -cse19*cse97 + derived94;
  const double derived88 = p[235];
  const double derived10 = p[157];
  const double cse21 = derived10 - rear_axle_heave_m;
  const double cse243 = -cse21*cse90 + derived88;
  const double cse244 = -cse67;
  const double cse245 = cse244*s_slew;
  const double derived122 = p[269];
  const double cse43 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double cse44 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse246 = -Ibar_arm_in_parent_11 - cse43*h_arm_in_parent_2 + cse44*cse65 + derived122;
  const double cse247 = -cse245*slew_bearing_z_m - cse246*s_slew + cse66*slew_bearing_y_m;
  const double cse248 = -cse57;
  const double cse249 = c_boom*cse56 + cse248*s_boom;
  const double cse250 = c_boom*cse248 - cse56*s_boom;
  const double cse251 = cse250*s_slew;
  const double derived123 = p[270];
  const double cse252 = boom_length_m*cse53;
  const double cse253 = boom_length_m*cse55;
  const double cse254 = -Ibar_tool_in_parent_11 + cse248*cse43 + cse252 - cse253 + cse44*cse56 + derived123;
  const double cse255 = cse249*slew_bearing_y_m - cse251*slew_bearing_z_m - cse254*s_slew;
  const double cse256 = c_arm*cse47 - cse48*s_arm;
  const double cse257 = -c_arm*cse48 - cse47*s_arm;
  const double cse258 = c_boom*cse256 + cse257*s_boom;
  const double cse259 = c_boom*cse257 - cse256*s_boom;
  const double cse260 = cse259*s_slew;
  const double derived125 = p[272];
  const double derived124 = p[271];
  const double cse261 = derived124*s_arm*s_tool;
  const double cse262 = c_arm*c_tool*derived124;
  const double cse263 = cse256*cse44 + cse257*cse43 + cse261 - cse262 - cse51 + derived125;
  const double cse264 = cse258*slew_bearing_y_m - cse260*slew_bearing_z_m - cse263*s_slew;
  const double axle_izz_kgm2 = p[16];
  const double derived95 = p[242];
  const double cse98 = (s_front_axle_roll*s_front_axle_roll);
  const double cse99 = (c_front_axle_roll*c_front_axle_roll);
  const double Ibar_front_axle_in_parent_11 = axle_izz_kgm2*cse98 + cse99*derived95;
  const double Ibar_front_axle_slider_in_parent_11 = Ibar_front_axle_in_parent_11 + cse102;
  const double derived89 = p[236];
  const double cse91 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse92 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ibar_rear_axle_in_parent_11 = axle_izz_kgm2*cse91 + cse92*derived89;
  const double Ibar_rear_axle_slider_in_parent_11 = Ibar_rear_axle_in_parent_11 + cse95;
  const double derived84 = p[231];
  const double cse40 = c_slew*slew_bearing_x_m;
  const double cse87 = cse40*cse78;
  const double Ibar_slew_in_parent_11 = cse81 + cse82*cse85 + cse83*cse84 + cse87 + derived84;
  const double chassis_iyy_kgm2 = p[5];
  const double Ibar_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived95*s_front_axle_roll;
  const double Ibar_front_axle_slider_in_parent_12 = Ibar_front_axle_in_parent_12 - cse18*h_front_axle_in_parent_1;
  const double Ibar_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived89*s_rear_axle_roll;
  const double Ibar_rear_axle_slider_in_parent_12 = Ibar_rear_axle_in_parent_12 - cse20*h_rear_axle_in_parent_1;
  const double derived85 = p[232];
  const double cse88 = Ibar_boom_in_parent_02*s_slew - cse77*slew_bearing_z_m;
  const double Ibar_slew_in_parent_12 = -cse80*slew_bearing_y_m + cse88 + derived85;
  const double cse265 = Ibar_front_axle_slider_in_parent_12 + Ibar_rear_axle_slider_in_parent_12 + Ibar_slew_in_parent_12;
  const double derived116 = p[263];
  const double derived76 = p[223];
  const double h_slew_in_parent_0 = cse76 + derived76;
  const double cse266 = derived116 - h_slew_in_parent_0;
  const double derived117 = p[264];
  const double derived118 = p[265];
  const double cse267 = derived118*s_front_axle_roll;
  const double derived119 = p[266];
  const double derived120 = p[267];
  const double cse268 = -derived120*s_rear_axle_roll;
  const double cse269 = c_slew*cse244;
  const double cse270 = c_slew*cse246 + cse269*slew_bearing_z_m - cse66*slew_bearing_x_m;
  const double cse271 = c_slew*cse250;
  const double cse272 = c_slew*cse254 - cse249*slew_bearing_x_m + cse271*slew_bearing_z_m;
  const double cse273 = c_slew*cse259;
  const double cse274 = c_slew*cse263 - cse258*slew_bearing_x_m + cse273*slew_bearing_z_m;
  const double Ibar_front_axle_in_parent_22 = axle_izz_kgm2*cse99 + cse98*derived95;
  const double Ibar_front_axle_slider_in_parent_22 = Ibar_front_axle_in_parent_22 - cse100*front_axle_mass_kg + cse101;
  const double Ibar_rear_axle_in_parent_22 = axle_izz_kgm2*cse92 + cse91*derived89;
  const double Ibar_rear_axle_slider_in_parent_22 = Ibar_rear_axle_in_parent_22 - cse93*rear_axle_mass_kg + cse94;
  const double derived75 = p[222];
  const double Ibar_boom_in_parent_22 = c_boom*(c_boom*cse73 + cse69) + cse75 + derived75 + s_boom*(cse70*s_boom + cse72);
  const double derived86 = p[233];
  const double Ibar_slew_in_parent_22 = Ibar_boom_in_parent_22 + cse79 + cse87 + derived86;
  const double chassis_izz_kgm2 = p[6];
  const double cse275 = -cse241;
  const double derived115 = p[262];
  const double cse276 = derived115 + h_slew_in_parent_0;
  const double cse277 = -c_front_axle_roll*derived118;
  const double derived121 = p[268];
  const double cse278 = -c_rear_axle_roll*derived121;
  const double cse42 = cse40 + cse41;
  const double slew_izz_kgm2 = p[58];
  const double cse279 = Ibar_boom_in_parent_22 + slew_izz_kgm2;
  const double cse280 = cse279 + cse42*h_boom_in_parent_0;
  const double cse39 = -cse38 + s_slew*slew_bearing_x_m;
  const double cse281 = cse244*cse39;
  const double cse282 = cse250*cse39;
  const double cse283 = cse259*cse39;
  const double derived114 = p[261];
  const double cse284 = -cse77;
  const double cse285 = -cse97;
  const double cse286 = -cse90;
  const double cse287 = Ibar_tool_in_parent_11 + derived65;
  const double cse288 = -cse252 + cse253 + cse287;
  const double cse289 = cse51 + derived59;
  const double cse290 = -cse261 + cse262 + cse289;
  M[0] = Ibar_front_axle_slider_in_parent_00 + Ibar_rear_axle_slider_in_parent_00 + Ibar_slew_in_parent_00 + chassis_ixx_kgm2;
  M[1] = cse237;
  M[2] = cse238;
  M[3] = 0.0;
  M[4] = cse240;
  M[5] = cse241;
  M[6] = h_front_axle_in_parent_1;
  M[7] = cse242;
  M[8] = h_rear_axle_in_parent_1;
  M[9] = cse243;
  M[10] = cse86;
  M[11] = cse247;
  M[12] = cse255;
  M[13] = cse264;
  M[14] = cse237;
  M[15] = Ibar_front_axle_slider_in_parent_11 + Ibar_rear_axle_slider_in_parent_11 + Ibar_slew_in_parent_11 + chassis_iyy_kgm2;
  M[16] = cse265;
  M[17] = cse239;
  M[18] = 0.0;
  M[19] = cse266;
  M[20] = derived117;
  M[21] = cse267;
  M[22] = derived119;
  M[23] = cse268;
  M[24] = cse88;
  M[25] = cse270;
  M[26] = cse272;
  M[27] = cse274;
  M[28] = cse238;
  M[29] = cse265;
  M[30] = Ibar_front_axle_slider_in_parent_22 + Ibar_rear_axle_slider_in_parent_22 + Ibar_slew_in_parent_22 + chassis_izz_kgm2;
  M[31] = cse275;
  M[32] = cse276;
  M[33] = 0.0;
  M[34] = 0.0;
  M[35] = cse277;
  M[36] = 0.0;
  M[37] = cse278;
  M[38] = cse280;
  M[39] = cse281;
  M[40] = cse282;
  M[41] = cse283;
  M[42] = 0.0;
  M[43] = cse239;
  M[44] = cse275;
  M[45] = derived114;
  M[46] = 0.0;
  M[47] = 0.0;
  M[48] = 0.0;
  M[49] = 0.0;
  M[50] = 0.0;
  M[51] = 0.0;
  M[52] = cse284;
  M[53] = cse269;
  M[54] = cse271;
  M[55] = cse273;
  M[56] = cse240;
  M[57] = 0.0;
  M[58] = cse276;
  M[59] = 0.0;
  M[60] = derived114;
  M[61] = 0.0;
  M[62] = 0.0;
  M[63] = cse285;
  M[64] = 0.0;
  M[65] = cse286;
  M[66] = cse76;
  M[67] = cse245;
  M[68] = cse251;
  M[69] = cse260;
  M[70] = cse241;
  M[71] = cse266;
  M[72] = 0.0;
  M[73] = 0.0;
  M[74] = 0.0;
  M[75] = derived114;
  M[76] = front_axle_mass_kg;
  M[77] = cse96;
  M[78] = rear_axle_mass_kg;
  M[79] = cse89;
  M[80] = 0.0;
  M[81] = cse66;
  M[82] = cse249;
  M[83] = cse258;
  M[84] = h_front_axle_in_parent_1;
  M[85] = derived117;
  M[86] = 0.0;
  M[87] = 0.0;
  M[88] = 0.0;
  M[89] = front_axle_mass_kg;
  M[90] = front_axle_mass_kg;
  M[91] = cse96;
  M[92] = 0.0;
  M[93] = 0.0;
  M[94] = 0.0;
  M[95] = 0.0;
  M[96] = 0.0;
  M[97] = 0.0;
  M[98] = cse242;
  M[99] = cse267;
  M[100] = cse277;
  M[101] = 0.0;
  M[102] = cse285;
  M[103] = cse96;
  M[104] = cse96;
  M[105] = derived94;
  M[106] = 0.0;
  M[107] = 0.0;
  M[108] = 0.0;
  M[109] = 0.0;
  M[110] = 0.0;
  M[111] = 0.0;
  M[112] = h_rear_axle_in_parent_1;
  M[113] = derived119;
  M[114] = 0.0;
  M[115] = 0.0;
  M[116] = 0.0;
  M[117] = rear_axle_mass_kg;
  M[118] = 0.0;
  M[119] = 0.0;
  M[120] = rear_axle_mass_kg;
  M[121] = cse89;
  M[122] = 0.0;
  M[123] = 0.0;
  M[124] = 0.0;
  M[125] = 0.0;
  M[126] = cse243;
  M[127] = cse268;
  M[128] = cse278;
  M[129] = 0.0;
  M[130] = cse286;
  M[131] = cse89;
  M[132] = 0.0;
  M[133] = 0.0;
  M[134] = cse89;
  M[135] = derived88;
  M[136] = 0.0;
  M[137] = 0.0;
  M[138] = 0.0;
  M[139] = 0.0;
  M[140] = cse86;
  M[141] = cse88;
  M[142] = cse280;
  M[143] = cse284;
  M[144] = cse76;
  M[145] = 0.0;
  M[146] = 0.0;
  M[147] = 0.0;
  M[148] = 0.0;
  M[149] = 0.0;
  M[150] = cse279;
  M[151] = 0.0;
  M[152] = 0.0;
  M[153] = 0.0;
  M[154] = cse247;
  M[155] = cse270;
  M[156] = cse281;
  M[157] = cse269;
  M[158] = cse245;
  M[159] = cse66;
  M[160] = 0.0;
  M[161] = 0.0;
  M[162] = 0.0;
  M[163] = 0.0;
  M[164] = 0.0;
  M[165] = Ibar_arm_in_parent_11 + derived71;
  M[166] = cse288;
  M[167] = cse290;
  M[168] = cse255;
  M[169] = cse272;
  M[170] = cse282;
  M[171] = cse271;
  M[172] = cse251;
  M[173] = cse249;
  M[174] = 0.0;
  M[175] = 0.0;
  M[176] = 0.0;
  M[177] = 0.0;
  M[178] = 0.0;
  M[179] = cse288;
  M[180] = cse287;
  M[181] = cse289;
  M[182] = cse264;
  M[183] = cse274;
  M[184] = cse283;
  M[185] = cse273;
  M[186] = cse260;
  M[187] = cse258;
  M[188] = 0.0;
  M[189] = 0.0;
  M[190] = 0.0;
  M[191] = 0.0;
  M[192] = 0.0;
  M[193] = cse290;
  M[194] = cse289;
  M[195] = derived59;
}

void rigid_bias_raw(double t, const double* x, const double* u, const double* p, double* c) noexcept {
  (void)t;
  (void)u;
  // sines and cosines of the 9 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[37], x[13], x[3], x[4], x[5], x[17], x[38], x[39], x[40], 0.0, 0.0, 0.0};
  alignas(32) double trig_sin[12];
  alignas(32) double trig_cos[12];
  detail::sin_cos<12>(trig_arg, trig_sin, trig_cos);
  const double c_slew = trig_cos[0];
  const double chassis_iyy_kgm2 = p[5];
  const double chassis_izz_kgm2 = p[6];
  const double c_front_axle_roll = trig_cos[1];
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived100 = p[247];
  const double derived101 = p[248];
  const double derived99 = p[246];
  const double c_yaw = trig_cos[2];
  const double s_pitch = trig_sin[3];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double s_yaw = trig_sin[2];
  const double cse8 = c_roll*s_yaw;
  const double cse9 = c_yaw*s_pitch*s_roll - cse8;
  const double cse10 = s_roll*s_yaw;
  const double cse11 = c_roll*c_yaw;
  const double cse14 = cse10*s_pitch + cse11;
  const double c_pitch = trig_cos[3];
  const double cse16 = c_pitch*s_roll;
  const double cse96 = -cse14*derived101 + cse16*derived100 + cse9*derived99;
  const double cse97 = cse96 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_v2_4 = cse97;
  const double cse12 = cse10 + cse11*s_pitch;
  const double cse15 = -c_yaw*s_roll + cse8*s_pitch;
  const double cse17 = c_pitch*c_roll;
  const double cse98 = cse12*derived99 - cse15*derived101 + cse17*derived100;
  const double a_front_axle_slider_v2_5 = cse98;
  const double s_front_axle_roll = trig_sin[1];
  const double front_axle_roll_rate_radps = x[15];
  const double cog_to_front_axle_m = p[8];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double derived7 = p[154];
  const double front_axle_heave_m = x[12];
  const double cse19 = derived7 - front_axle_heave_m;
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse19*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double cse101 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_v2_4 = a_front_axle_slider_v2_4*c_front_axle_roll + a_front_axle_slider_v2_5*s_front_axle_roll + cse101;
  const double front_axle_mass_kg = p[12];
  const double derived93 = p[240];
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse206 = v_front_axle_1*v_front_axle_2;
  const double vx_B_mps = x[9];
  const double derived6 = p[153];
  const double cse18 = derived6 + front_axle_heave_m;
  const double v_front_axle_slider_3 = cse18*wy_B_radps + vx_B_mps;
  const double cse215 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse216 = cse206*derived93 + cse215*v_front_axle_2 - front_axle_mass_kg*v_front_axle_0*v_front_axle_5;
  const double f_front_axle_v2_4 = a_front_axle_v2_4*front_axle_mass_kg + cse216;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double cse102 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_v2_5 = -a_front_axle_slider_v2_4*s_front_axle_roll + a_front_axle_slider_v2_5*c_front_axle_roll - cse102;
  const double derived103 = p[250];
  const double cse211 = front_axle_mass_kg*v_front_axle_4;
  const double cse217 = cse215*v_front_axle_1;
  const double cse218 = derived93*(v_front_axle_1*v_front_axle_1);
  const double cse219 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_v2_5 = a_front_axle_v2_5*front_axle_mass_kg + cse211*v_front_axle_0 - cse217 - cse218 + cse219*derived103;
  const double f_front_axle_slider_v2_4 = c_front_axle_roll*f_front_axle_v2_4 - f_front_axle_v2_5*s_front_axle_roll;
  const double axle_izz_kgm2 = p[16];
  const double derived95 = p[242];
  const double cse205 = derived103*v_front_axle_0;
  const double cse207 = -axle_izz_kgm2*v_front_axle_1*v_front_axle_2 + cse205*v_front_axle_5 + cse206*derived95 + derived93*v_front_axle_2*v_front_axle_slider_3;
  const double cse232 = a_front_axle_v2_4*derived103 - cse207;
  const double f_front_axle_v2_0 = cse232;
  const double c_rear_axle_roll = trig_cos[5];
  const double rear_axle_heave_rate_mps = x[18];
  const double cse104 = cse96 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_v2_4 = cse104;
  const double a_rear_axle_slider_v2_5 = cse98;
  const double s_rear_axle_roll = trig_sin[5];
  const double rear_axle_roll_rate_radps = x[19];
  const double derived9 = p[156];
  const double derived10 = p[157];
  const double rear_axle_heave_m = x[16];
  const double cse21 = derived10 - rear_axle_heave_m;
  const double v_rear_axle_slider_4 = cse21*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[158];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double cse107 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_v2_4 = a_rear_axle_slider_v2_4*c_rear_axle_roll + a_rear_axle_slider_v2_5*s_rear_axle_roll + cse107;
  const double rear_axle_mass_kg = p[13];
  const double derived87 = p[234];
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse191 = v_rear_axle_1*v_rear_axle_2;
  const double derived8 = p[155];
  const double cse20 = derived8 + rear_axle_heave_m;
  const double v_rear_axle_slider_3 = cse20*wy_B_radps + vx_B_mps;
  const double cse200 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse201 = cse191*derived87 + cse200*v_rear_axle_2 - rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_5;
  const double f_rear_axle_v2_4 = a_rear_axle_v2_4*rear_axle_mass_kg + cse201;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double cse108 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_v2_5 = -a_rear_axle_slider_v2_4*s_rear_axle_roll + a_rear_axle_slider_v2_5*c_rear_axle_roll - cse108;
  const double derived102 = p[249];
  const double cse196 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse202 = cse200*v_rear_axle_1;
  const double cse203 = derived87*(v_rear_axle_1*v_rear_axle_1);
  const double cse204 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_v2_5 = a_rear_axle_v2_5*rear_axle_mass_kg + cse196*v_rear_axle_0 - cse202 - cse203 + cse204*derived102;
  const double f_rear_axle_slider_v2_4 = c_rear_axle_roll*f_rear_axle_v2_4 - f_rear_axle_v2_5*s_rear_axle_roll;
  const double derived89 = p[236];
  const double cse190 = derived102*v_rear_axle_0;
  const double cse192 = -axle_izz_kgm2*v_rear_axle_1*v_rear_axle_2 + cse190*v_rear_axle_5 + cse191*derived89 + derived87*v_rear_axle_2*v_rear_axle_slider_3;
  const double cse230 = a_rear_axle_v2_4*derived102 - cse192;
  const double f_rear_axle_v2_0 = cse230;
  const double joint_slew_rate_radps = x[41];
  const double cse36 = c_slew*wy_B_radps;
  const double s_slew = trig_sin[0];
  const double cse37 = s_slew*wx_B_radps;
  const double v_slew_1 = cse36 - cse37;
  const double cse109 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_v2_0 = cse109;
  const double slew_bearing_z_m = p[55];
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double cse38 = c_slew*slew_bearing_y_m;
  const double cse39 = -cse38 + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse36*slew_bearing_z_m - cse37*slew_bearing_z_m + cse39*wz_B_radps + s_slew*vy_B_mps;
  const double cse92 = derived100*s_pitch;
  const double cse13 = c_pitch*s_yaw;
  const double cse93 = cse13*derived101;
  const double cse111 = c_pitch*c_yaw*derived99 - cse92 - cse93;
  const double cse113 = c_slew*cse96 - cse111*s_slew - joint_slew_rate_radps*v_slew_3;
  const double a_slew_v2_4 = cse113;
  const double boom_pivot_height_m = p[61];
  const double c_boom = trig_cos[6];
  const double derived79 = p[226];
  const double derived80 = p[227];
  const double joint_boom_rate_radps = x[42];
  const double s_boom = trig_sin[6];
  const double cse34 = c_slew*wx_B_radps;
  const double cse35 = s_slew*wy_B_radps;
  const double v_slew_0 = cse34 + cse35;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse114 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_v2_0 = a_slew_v2_0*c_boom + cse114;
  const double c_arm = trig_cos[7];
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse115 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_v2_2 = -a_slew_v2_0*s_boom - cse115;
  const double s_arm = trig_sin[7];
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse118 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_v2_0 = a_boom_v2_0*c_arm + a_boom_v2_2*s_arm + cse118;
  const double c_tool = trig_cos[8];
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse119 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_v2_2 = -a_boom_v2_0*s_arm + a_boom_v2_2*c_arm - cse119;
  const double s_tool = trig_sin[8];
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse123 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_v2_0 = a_arm_v2_0*c_tool + a_arm_v2_2*s_tool + cse123;
  const double tool_inertia_kgm2 = p[73];
  const double derived59 = p[206];
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double arm_length_m = p[66];
  const double boom_length_m = p[62];
  const double boom_pivot_radius_m = p[60];
  const double cse40 = c_slew*slew_bearing_x_m;
  const double cse41 = s_slew*slew_bearing_y_m;
  const double cse42 = cse40 + cse41;
  const double v_slew_4 = c_slew*vy_B_mps - cse34*slew_bearing_z_m - cse35*slew_bearing_z_m + cse42*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse43 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse43*v_slew_1 + s_boom*v_slew_5;
  const double cse44 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse44*v_slew_1 - s_boom*v_slew_3;
  const double cse45 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse45*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse45 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse46 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse46 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double derived57 = p[204];
  const double cse128 = derived57*v_tool_4;
  const double cse129 = derived59*v_tool_2;
  const double cse130 = derived57*v_tool_5;
  const double cse131 = derived57*v_tool_1;
  const double tool_mass_kg = p[71];
  const double cse132 = tool_mass_kg*v_tool_5;
  const double cse133 = derived57*v_tool_2;
  const double cse134 = tool_mass_kg*v_tool_4;
  const double cse135 = v_tool_1*(-cse128 - cse129) + v_tool_2*(-cse130 + derived59*v_tool_1) + v_tool_4*(cse131 - cse132) + v_tool_5*(cse133 + cse134);
  const double f_tool_v2_0 = a_tool_v2_0*tool_inertia_kgm2 + cse135;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse124 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_v2_2 = -a_arm_v2_0*s_tool + a_arm_v2_2*c_tool - cse124;
  const double a_boom_v2_4 = -a_slew_v2_0*boom_pivot_height_m + a_slew_v2_4;
  const double a_arm_v2_4 = a_boom_v2_2*boom_length_m + a_boom_v2_4;
  const double a_tool_v2_4 = a_arm_v2_2*arm_length_m + a_arm_v2_4;
  const double v_tool_3 = c_tool*v_arm_3 - cse46*s_tool + s_tool*v_arm_5;
  const double cse137 = tool_inertia_kgm2*v_tool_0;
  const double cse140 = -cse130*v_tool_0 + cse133*v_tool_3 - cse137*v_tool_1 + derived59*v_tool_0*v_tool_1;
  const double f_tool_v2_2 = a_tool_v2_2*derived59 + a_tool_v2_4*derived57 + cse140;
  const double segment_axial_inertia_kgm2 = p[74];
  const double derived63 = p[210];
  const double derived65 = p[212];
  const double cse145 = derived63*v_arm_4;
  const double cse146 = derived65*v_arm_2;
  const double cse147 = derived63*v_arm_5;
  const double arm_mass_kg = p[67];
  const double cse148 = arm_mass_kg*v_arm_5;
  const double cse149 = arm_mass_kg*v_arm_4;
  const double cse150 = derived63*v_arm_2;
  const double cse151 = v_arm_1*(-cse145 - cse146) + v_arm_2*(-cse147 + derived65*v_arm_1) + v_arm_4*(-cse148 + derived63*v_arm_1) + v_arm_5*(cse149 + cse150);
  const double f_arm_v2_0 = a_arm_v2_0*segment_axial_inertia_kgm2 + c_tool*f_tool_v2_0 + cse151 - f_tool_v2_2*s_tool;
  const double cse142 = cse132*v_tool_0;
  const double cse143 = tool_mass_kg*v_tool_3;
  const double f_tool_v2_4 = a_tool_v2_2*derived57 + a_tool_v2_4*tool_mass_kg + cse131*v_tool_0 - cse142 + cse143*v_tool_2;
  const double cse155 = -cse147*v_arm_0 + cse150*v_arm_3 + derived65*v_arm_0*v_arm_1 - segment_axial_inertia_kgm2*v_arm_0*v_arm_1;
  const double f_arm_v2_2 = a_arm_v2_2*derived65 + a_arm_v2_4*derived63 + arm_length_m*f_tool_v2_4 + c_tool*f_tool_v2_2 + cse155 + f_tool_v2_0*s_tool;
  const double derived68 = p[215];
  const double derived71 = p[218];
  const double cse160 = derived68*v_boom_4;
  const double cse161 = derived71*v_boom_2;
  const double cse162 = derived68*v_boom_5;
  const double boom_mass_kg = p[63];
  const double cse163 = boom_mass_kg*v_boom_5;
  const double cse164 = boom_mass_kg*v_boom_4;
  const double cse165 = derived68*v_boom_2;
  const double cse166 = v_boom_1*(-cse160 - cse161) + v_boom_2*(-cse162 + derived71*v_boom_1) + v_boom_4*(-cse163 + derived68*v_boom_1) + v_boom_5*(cse164 + cse165);
  const double f_boom_v2_0 = a_boom_v2_0*segment_axial_inertia_kgm2 + c_arm*f_arm_v2_0 + cse166 - f_arm_v2_2*s_arm;
  const double cse157 = arm_mass_kg*v_arm_3;
  const double cse158 = -cse148*v_arm_0 + cse157*v_arm_2 + derived63*v_arm_0*v_arm_1;
  const double f_arm_v2_4 = a_arm_v2_2*derived63 + a_arm_v2_4*arm_mass_kg + cse158 + f_tool_v2_4;
  const double cse170 = -cse162*v_boom_0 + cse165*v_boom_3 + derived71*v_boom_0*v_boom_1 - segment_axial_inertia_kgm2*v_boom_0*v_boom_1;
  const double f_boom_v2_2 = a_boom_v2_2*derived71 + a_boom_v2_4*derived68 + boom_length_m*f_arm_v2_4 + c_arm*f_arm_v2_2 + cse170 + f_arm_v2_0*s_arm;
  const double cse172 = boom_mass_kg*v_boom_3;
  const double cse173 = -cse163*v_boom_0 + cse172*v_boom_2 + derived68*v_boom_0*v_boom_1;
  const double f_boom_v2_4 = a_boom_v2_2*derived68 + a_boom_v2_4*boom_mass_kg + cse173 + f_arm_v2_4;
  const double slew_izz_kgm2 = p[58];
  const double cse175 = derived79*v_slew_1;
  const double cse176 = derived80*v_slew_3;
  const double cse177 = cse175*v_slew_2 + cse176*v_slew_2 - derived80*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_v2_0 = a_slew_v2_0*derived79 - a_slew_v2_4*derived80 - boom_pivot_height_m*f_boom_v2_4 + c_boom*f_boom_v2_0 - cse177 - f_boom_v2_2*s_boom;
  const double cse110 = -joint_slew_rate_radps*v_slew_0;
  const double a_slew_v2_1 = cse110;
  const double cse112 = c_slew*cse111 + cse96*s_slew + joint_slew_rate_radps*v_slew_4;
  const double a_slew_v2_3 = cse112;
  const double a_slew_v2_5 = cse98;
  const double cse117 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_v2_5 = a_slew_v2_1*cse44 - a_slew_v2_3*s_boom + a_slew_v2_5*c_boom + cse117;
  const double cse116 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_v2_3 = a_slew_v2_1*cse43 + a_slew_v2_3*c_boom + a_slew_v2_5*s_boom + cse116;
  const double cse122 = joint_arm_rate_radps*v_arm_3;
  const double cse220 = a_slew_v2_1*boom_length_m;
  const double a_arm_v2_5 = -a_boom_v2_3*s_arm + a_boom_v2_5*c_arm - c_arm*cse220 - cse122;
  const double cse120 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_v2_3 = a_boom_v2_3*c_arm + a_boom_v2_5*s_arm + cse120 - cse220*s_arm;
  const double cse127 = joint_tool_rate_radps*v_tool_3;
  const double cse221 = a_slew_v2_1*arm_length_m;
  const double a_tool_v2_5 = -a_arm_v2_3*s_tool + a_arm_v2_5*c_tool - c_tool*cse221 - cse127;
  const double cse138 = -cse128*v_tool_0 - cse129*v_tool_0 + cse131*v_tool_3 + cse137*v_tool_2;
  const double cse222 = a_slew_v2_1*derived59 - a_tool_v2_5*derived57 + cse138;
  const double f_tool_v2_1 = cse222;
  const double cse154 = cse145*v_arm_0 + cse146*v_arm_0 - derived63*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse144 = cse143*v_tool_1;
  const double f_tool_v2_5 = -a_slew_v2_1*derived57 + a_tool_v2_5*tool_mass_kg + cse133*v_tool_0 + cse134*v_tool_0 - cse144;
  const double cse223 = c_tool*f_tool_v2_5;
  const double cse125 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_v2_3 = a_arm_v2_3*c_tool + a_arm_v2_5*s_tool + cse125 - cse221*s_tool;
  const double cse141 = cse134*v_tool_2 + derived57*(v_tool_1*v_tool_1) + derived57*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double f_tool_v2_3 = a_tool_v2_3*tool_mass_kg - cse141;
  const double cse224 = f_tool_v2_3*s_tool;
  const double cse225 = a_arm_v2_5*derived63 - a_slew_v2_1*derived65 + arm_length_m*cse223 + arm_length_m*cse224 + cse154 - f_tool_v2_1;
  const double f_arm_v2_1 = -cse225;
  const double cse169 = cse160*v_boom_0 + cse161*v_boom_0 - derived68*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse159 = cse149*v_arm_0 + cse150*v_arm_0 - cse157*v_arm_1;
  const double f_arm_v2_5 = a_arm_v2_5*arm_mass_kg - a_slew_v2_1*derived63 + cse159 + cse223 + cse224;
  const double cse226 = c_arm*f_arm_v2_5;
  const double cse156 = -arm_mass_kg*v_arm_1*v_arm_5 + cse149*v_arm_2 + derived63*(v_arm_1*v_arm_1) + derived63*(v_arm_2*v_arm_2);
  const double f_arm_v2_3 = a_arm_v2_3*arm_mass_kg + c_tool*f_tool_v2_3 - cse156 - f_tool_v2_5*s_tool;
  const double cse227 = f_arm_v2_3*s_arm;
  const double cse228 = a_boom_v2_5*derived68 - a_slew_v2_1*derived71 + boom_length_m*cse226 + boom_length_m*cse227 + cse169 - f_arm_v2_1;
  const double f_boom_v2_1 = -cse228;
  const double cse171 = -boom_mass_kg*v_boom_1*v_boom_5 + cse164*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double f_boom_v2_3 = a_boom_v2_3*boom_mass_kg + c_arm*f_arm_v2_3 - cse171 - f_arm_v2_5*s_arm;
  const double cse174 = cse164*v_boom_0 + cse165*v_boom_0 - cse172*v_boom_1;
  const double f_boom_v2_5 = a_boom_v2_5*boom_mass_kg - a_slew_v2_1*derived68 + cse174 + cse226 + cse227;
  const double cse178 = derived79*v_slew_0;
  const double cse179 = derived80*v_slew_1;
  const double cse180 = derived80*v_slew_4;
  const double cse181 = cse178*v_slew_2 + cse179*v_slew_5 - cse180*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_v2_1 = a_slew_v2_1*derived79 + a_slew_v2_3*derived80 + cse181 + cse43*f_boom_v2_3 + cse44*f_boom_v2_5 + f_boom_v2_1;
  const double slew_mass_kg = p[56];
  const double cse183 = slew_mass_kg*v_slew_4;
  const double cse184 = slew_mass_kg*v_slew_3;
  const double cse189 = cse183*v_slew_0 - cse184*v_slew_1 - derived80*(v_slew_0*v_slew_0) - derived80*(v_slew_1*v_slew_1);
  const double f_slew_v2_5 = a_slew_v2_5*slew_mass_kg + c_boom*f_boom_v2_5 + cse189 + f_boom_v2_3*s_boom;
  const double cse234 = wy_B_radps*wz_B_radps;
  const double cse186 = slew_mass_kg*v_slew_5;
  const double cse188 = cse179*v_slew_2 + cse184*v_slew_2 - cse186*v_slew_0;
  const double f_slew_v2_4 = -a_slew_v2_0*derived80 + a_slew_v2_4*slew_mass_kg + cse188 + f_boom_v2_4;
  const double cse235 = c_slew*f_slew_v2_4;
  const double cse182 = derived80*v_slew_0;
  const double cse187 = cse182*v_slew_2 - cse183*v_slew_2 + cse186*v_slew_1;
  const double f_slew_v2_3 = a_slew_v2_1*derived80 + a_slew_v2_3*slew_mass_kg + c_boom*f_boom_v2_3 + cse187 - f_boom_v2_5*s_boom;
  const double cse236 = f_slew_v2_3*s_slew;
  const double chassis_ixx_kgm2 = p[4];
  const double cse7 = c_pitch*c_yaw;
  const double cse94 = cse7*derived99 - cse92 - cse93;
  const double cse95 = cse94 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_v2_3 = cse95;
  const double cse99 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_v2_1 = cse99;
  const double derived94 = p[241];
  const double cse208 = v_front_axle_1*v_front_axle_5;
  const double cse209 = v_front_axle_0*v_front_axle_2;
  const double cse210 = -axle_izz_kgm2*cse209 + cse208*derived93 + cse209*derived94 + derived103*v_front_axle_2*v_front_axle_4;
  const double f_front_axle_v2_1 = a_front_axle_slider_v2_3*derived93 + a_front_axle_v2_1*derived95 + cse210;
  const double cse100 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_v2_2 = cse100;
  const double cse212 = v_front_axle_0*(derived103*v_front_axle_slider_3 - derived94*v_front_axle_1) + v_front_axle_1*(-derived93*v_front_axle_4 + derived95*v_front_axle_0) + v_front_axle_4*(-derived103*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse211 + derived93*v_front_axle_0);
  const double f_front_axle_v2_2 = a_front_axle_v2_2*axle_izz_kgm2 + cse212;
  const double f_front_axle_slider_v2_1 = c_front_axle_roll*f_front_axle_v2_1 - f_front_axle_v2_2*s_front_axle_roll;
  const double cse233 = c_front_axle_roll*f_front_axle_v2_5 + f_front_axle_v2_4*s_front_axle_roll;
  const double f_front_axle_slider_v2_5 = cse233;
  const double cse213 = cse205*v_front_axle_2;
  const double cse214 = cse211*v_front_axle_2;
  const double f_front_axle_v2_3 = a_front_axle_slider_v2_3*front_axle_mass_kg + a_front_axle_v2_1*derived93 + cse208*front_axle_mass_kg - cse213 - cse214;
  const double cse103 = cse94 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_v2_3 = cse103;
  const double cse105 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_v2_1 = cse105;
  const double derived88 = p[235];
  const double cse193 = v_rear_axle_1*v_rear_axle_5;
  const double cse194 = v_rear_axle_0*v_rear_axle_2;
  const double cse195 = -axle_izz_kgm2*cse194 + cse193*derived87 + cse194*derived88 + derived102*v_rear_axle_2*v_rear_axle_4;
  const double f_rear_axle_v2_1 = a_rear_axle_slider_v2_3*derived87 + a_rear_axle_v2_1*derived89 + cse195;
  const double cse106 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_v2_2 = cse106;
  const double cse197 = v_rear_axle_0*(derived102*v_rear_axle_slider_3 - derived88*v_rear_axle_1) + v_rear_axle_1*(-derived87*v_rear_axle_4 + derived89*v_rear_axle_0) + v_rear_axle_4*(-derived102*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse196 + derived87*v_rear_axle_0);
  const double f_rear_axle_v2_2 = a_rear_axle_v2_2*axle_izz_kgm2 + cse197;
  const double f_rear_axle_slider_v2_1 = c_rear_axle_roll*f_rear_axle_v2_1 - f_rear_axle_v2_2*s_rear_axle_roll;
  const double cse231 = c_rear_axle_roll*f_rear_axle_v2_5 + f_rear_axle_v2_4*s_rear_axle_roll;
  const double f_rear_axle_slider_v2_5 = cse231;
  const double cse198 = cse190*v_rear_axle_2;
  const double cse199 = cse196*v_rear_axle_2;
  const double f_rear_axle_v2_3 = a_rear_axle_slider_v2_3*rear_axle_mass_kg + a_rear_axle_v2_1*derived87 + cse193*rear_axle_mass_kg - cse198 - cse199;
  const double cse237 = c_slew*f_slew_v2_3;
  const double cse238 = wx_B_radps*wz_B_radps;
  const double cse239 = f_slew_v2_4*s_slew;
  const double f_front_axle_slider_v2_2 = c_front_axle_roll*f_front_axle_v2_2 + f_front_axle_v2_1*s_front_axle_roll;
  const double f_rear_axle_slider_v2_2 = c_rear_axle_roll*f_rear_axle_v2_2 + f_rear_axle_v2_1*s_rear_axle_roll;
  const double cse185 = v_slew_0*(-cse175 - cse176) + v_slew_1*(cse178 - cse180) + v_slew_3*(cse182 - cse183) + v_slew_4*(cse179 + cse184);
  const double cse229 = boom_pivot_radius_m*f_boom_v2_4 + c_boom*f_boom_v2_2 + cse185 + f_boom_v2_0*s_boom;
  const double f_slew_v2_2 = cse229;
  const double cse240 = wx_B_radps*wy_B_radps;
  const double chassis_mass_kg = p[3];
  const double cse241 = chassis_mass_kg*vz_B_mps;
  const double cse242 = chassis_mass_kg*wz_B_radps;
  c[0] = c_slew*f_slew_v2_0 - chassis_iyy_kgm2*cse234 + chassis_izz_kgm2*cse234 + cse19*f_front_axle_slider_v2_4 + cse21*f_rear_axle_slider_v2_4 - cse235*slew_bearing_z_m - cse236*slew_bearing_z_m + f_front_axle_v2_0 + f_rear_axle_v2_0 - f_slew_v2_1*s_slew + f_slew_v2_5*slew_bearing_y_m;
  c[1] = c_slew*f_slew_v2_1 + chassis_ixx_kgm2*cse238 - chassis_izz_kgm2*cse238 - cog_to_front_axle_m*f_front_axle_slider_v2_5 + cse18*f_front_axle_v2_3 + cse20*f_rear_axle_v2_3 + cse237*slew_bearing_z_m - cse239*slew_bearing_z_m + derived11*f_rear_axle_slider_v2_5 + f_front_axle_slider_v2_1 + f_rear_axle_slider_v2_1 + f_slew_v2_0*s_slew - f_slew_v2_5*slew_bearing_x_m;
  c[2] = -chassis_ixx_kgm2*cse240 + chassis_iyy_kgm2*cse240 + cog_to_front_axle_m*f_front_axle_slider_v2_4 + cse39*f_slew_v2_3 + cse42*f_slew_v2_4 + derived9*f_rear_axle_slider_v2_4 + f_front_axle_slider_v2_2 + f_rear_axle_slider_v2_2 + f_slew_v2_2;
  c[3] = chassis_mass_kg*cse111 + cse237 - cse239 + cse241*wy_B_radps - cse242*vy_B_mps + f_front_axle_v2_3 + f_rear_axle_v2_3;
  c[4] = chassis_mass_kg*cse96 + cse235 + cse236 - cse241*wx_B_radps + cse242*vx_B_mps + f_front_axle_slider_v2_4 + f_rear_axle_slider_v2_4;
  c[5] = chassis_mass_kg*cse98 - chassis_mass_kg*vx_B_mps*wy_B_radps + chassis_mass_kg*vy_B_mps*wx_B_radps + f_front_axle_slider_v2_5 + f_rear_axle_slider_v2_5 + f_slew_v2_5;
  c[6] = cse233;
  c[7] = cse232;
  c[8] = cse231;
  c[9] = cse230;
  c[10] = cse229;
  c[11] = cse228;
  c[12] = cse225;
  c[13] = -cse222;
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
      "plant",
      "Coupled plant: nonlinear truck, 4-joint hydraulic manipulator and its hydraulics in one state vector (paper: Das Modell des Fahrzeugs, Das Modell des hydraulischen Manipulators)",
      "codegen_in/plant/model.py, codegen_in/plant/arm.py, codegen_in/plant/hydraulics.py, codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml",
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

}  // namespace vmsim::gen::plant
