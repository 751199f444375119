// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/plant/model.py, codegen_in/plant/arm.py, codegen_in/plant/hydraulics.py, codegen_in/vehicle/model.py, codegen_in/vehicle/truck_12t.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#include "plant/plant.h"

#include <algorithm>
#include <cmath>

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
    {"slew_mass_kg", "kg", "slew column (turret) mass", "[A] physics.md 3.3 proposed arm", 400.0},
    {"slew_com_height_m", "m", "slew column centre of mass above the slew bearing", "[A]", 0.5},
    {"slew_izz_kgm2", "kg m^2", "slew column inertia about its vertical axis", "[A] about 0.5 m r^2 for r = 0.55 m", 60.0},
    {"slew_ixx_kgm2", "kg m^2", "slew column inertia about its horizontal axes (at its centre of mass)", "[A]", 50.0},
    {"boom_pivot_radius_m", "m", "horizontal distance of the boom pivot from the slew axis", "[A] physics.md 3.3 (pivot about 1 m off-centre)", 1.0},
    {"boom_pivot_height_m", "m", "height of the boom pivot above the slew bearing", "[A]", 1.0},
    {"boom_length_m", "m", "boom, pivot to elbow", "[A] physics.md 3.3", 3.5},
    {"boom_mass_kg", "kg", "boom mass (cylinder included)", "[A] physics.md 3.3", 600.0},
    {"boom_com_m", "m", "boom centre of mass from its pivot, along the boom", "[D] physics.md 3.3 cylinder sizing (600 kg at 1.6 m)", 1.6},
    {"boom_inertia_kgm2", "kg m^2", "boom inertia about its centre of mass, transverse", "[D] slender rod m L^2 / 12", 612.0},
    {"arm_length_m", "m", "arm (stick), elbow to tool joint", "[A] physics.md 3.3", 3.0},
    {"arm_mass_kg", "kg", "arm mass (cylinder included)", "[A] physics.md 3.3", 350.0},
    {"arm_com_m", "m", "arm centre of mass from the elbow", "[A] mid-length", 1.5},
    {"arm_inertia_kgm2", "kg m^2", "arm inertia about its centre of mass, transverse", "[D] slender rod m L^2 / 12", 262.5},
    {"tool_length_m", "m", "tool link, tool joint to tool tip (the end effector)", "[A] physics.md 3.3", 1.0},
    {"tool_mass_kg", "kg", "tool link with the mower head", "[A] physics.md 3.3", 500.0},
    {"tool_com_m", "m", "tool centre of mass from the tool joint", "[A] head-heavy", 0.7},
    {"tool_inertia_kgm2", "kg m^2", "tool inertia about its centre of mass, all axes", "[A]", 60.0},
    {"segment_axial_inertia_kgm2", "kg m^2", "inertia of boom, arm and tool about their own long axes", "[A] small", 5.0},
    {"slew_min_rad", "rad", "slew end stop, to the right", "[A] hose-limited slew ring", -2.8},
    {"slew_max_rad", "rad", "slew end stop, to the left", "[A]", 2.8},
    {"boom_min_rad", "rad", "boom lowest elevation (cylinder retracted)", "[A]", -0.6},
    {"boom_max_rad", "rad", "boom highest elevation (cylinder extended)", "[A]", 1.2},
    {"arm_min_rad", "rad", "arm folded down relative to the boom (cylinder retracted)", "[A]", -2.2},
    {"arm_max_rad", "rad", "arm over-stretched relative to the boom (cylinder extended)", "[A]", 0.25},
    {"tool_min_rad", "rad", "tool down relative to the arm (cylinder retracted)", "[A]", -1.2},
    {"tool_max_rad", "rad", "tool up relative to the arm (cylinder extended)", "[A]", 1.2},
    {"boom_cyl_a_m", "m", "boom cylinder, joint axis to the base pin", "[A] lever arm 0.26-0.45 m over the range (physics.md 2.9, 3.3: r about 0.35 m)", 0.45},
    {"boom_cyl_c_m", "m", "boom cylinder, joint axis to the rod pin", "[A]", 1.6},
    {"boom_cyl_gamma0_rad", "rad", "boom cylinder, linkage angle at joint angle 0", "[A]", 1.15},
    {"arm_cyl_a_m", "m", "arm cylinder, joint axis to the base pin", "[A] lever arm 0.18 m stretched, 0.33 m folded", 0.4},
    {"arm_cyl_c_m", "m", "arm cylinder, joint axis to the rod pin", "[A]", 1.3},
    {"arm_cyl_gamma0_rad", "rad", "arm cylinder, linkage angle at joint angle 0", "[A]", 2.55},
    {"tool_cyl_a_m", "m", "tool cylinder, joint axis to the base pin", "[A] lever arm 0.05-0.19 m", 0.2},
    {"tool_cyl_c_m", "m", "tool cylinder, joint axis to the rod pin", "[A]", 0.7},
    {"tool_cyl_gamma0_rad", "rad", "tool cylinder, linkage angle at joint angle 0", "[A]", 1.6},
    {"boom_bore_m", "m", "boom cylinder bore", "[D] physics.md 3.3 sizing: 110-125 mm for 61 kN m at 200 bar", 0.125},
    {"boom_rod_m", "m", "boom cylinder rod diameter", "[A]", 0.07},
    {"arm_bore_m", "m", "arm cylinder bore", "[A] holds the stretched arm (23 kN m at r = 0.18 m) below 120 bar", 0.125},
    {"arm_rod_m", "m", "arm cylinder rod diameter", "[A]", 0.07},
    {"tool_bore_m", "m", "tool cylinder bore", "[A]", 0.08},
    {"tool_rod_m", "m", "tool cylinder rod diameter", "[A]", 0.045},
    {"slew_motor_displacement_m3prad", "m^3/rad", "slew motor displacement (50 cm^3/rev)", "[A] physics.md 2.6", 7.96e-06},
    {"slew_gear_ratio", "1", "slew gear ratio, motor to slew ring", "[A] physics.md 2.6", 100.0},
    {"slew_motor_efficiency", "1", "hydro-mechanical efficiency of the slew drive", "[A]", 0.9},
    {"cylinder_stop_stiffness_npm", "N/m", "cylinder end stop stiffness beyond the stroke", "[S] Chrono hydraulic actuator end damper (physics.md 2.7)", 10000000.0},
    {"cylinder_stop_damping_nspm", "N s/m", "cylinder end stop damping (fades in over the first millimetre)", "[A] Chrono uses 5e3 N s/m [S] on a lighter load", 50000.0},
    {"slew_stop_stiffness_Nmprad", "N m/rad", "slew end stop stiffness", "[A]", 10000000.0},
    {"slew_stop_damping_Nmsprad", "N m s/rad", "slew end stop damping (fades in over the first milliradian)", "[A]", 200000.0},
    {"cyl_coulomb_N", "N", "Coulomb friction F_c of a cylinder", "[A] physics.md 2.8: 0.5-2 % of the maximum force", 1500.0},
    {"cyl_stiction_N", "N", "static friction F_s of a cylinder", "[A] physics.md 2.8: 1.3-1.6 F_c", 2200.0},
    {"cyl_stribeck_speed_mps", "m/s", "Stribeck velocity v_s of a cylinder", "[A] physics.md 2.8: 5-20 mm/s", 0.01},
    {"cyl_viscous_nspm", "N s/m", "viscous friction sigma_2 of a cylinder", "[A] physics.md 2.8: 2e3-2e4 N s/m", 5000.0},
    {"cyl_bristle_stiffness_npm", "N/m", "LuGre bristle stiffness sigma_0 of a cylinder", "[A] below physics.md 2.8's 1e7-1e8 N/m: the bristle pole -sigma_0 |v| / g must stay inside RK4's region at 2 kHz up to |v| of about 1 m/s (pre-sliding F_c / sigma_0 = 0.75 mm)", 2000000.0},
    {"cyl_bristle_damping_nspm", "N s/m", "LuGre bristle damping sigma_1 of a cylinder", "[A] well below the micro-damping rule's 2 sqrt(sigma_0 m) on these heavy loads", 100000.0},
    {"slew_coulomb_Nm", "N m", "Coulomb friction of the slew drive", "[A]", 400.0},
    {"slew_stiction_Nm", "N m", "static friction of the slew drive", "[A]", 600.0},
    {"slew_stribeck_speed_radps", "rad/s", "Stribeck velocity of the slew drive", "[A]", 0.01},
    {"slew_viscous_Nmsprad", "N m s/rad", "viscous friction of the slew drive", "[A]", 2000.0},
    {"slew_bristle_stiffness_Nmprad", "N m/rad", "LuGre bristle stiffness of the slew drive", "[A] bristle pole -sigma_0 |w| / g inside RK4's region at 2 kHz up to |w| of about 2 rad/s", 200000.0},
    {"slew_bristle_damping_Nmsprad", "N m s/rad", "LuGre bristle damping of the slew drive", "[A]", 20000.0},
    {"initial_slew_rad", "rad", "initial slew angle (-pi/2 = arm to the right, over the verge)", "[A] working pose of a verge mower", -1.5708},
    {"initial_boom_rad", "rad", "initial boom elevation", "[A]", 0.5},
    {"initial_arm_rad", "rad", "initial arm angle relative to the boom", "[A]", -1.5},
    {"initial_tool_rad", "rad", "initial tool angle relative to the arm", "[A]", -0.4},
    {"initial_rod_pressure_Pa", "Pa", "initial rod-side (and slew) chamber pressure; the piston side then holds the static load", "[A] 20 bar back pressure", 2000000.0},
    {"oil_bulk_modulus_Pa", "Pa", "effective bulk modulus of oil, hoses and cylinder at high pressure", "[S] forwarder loader model 1.2 GPa (physics.md 2.10); mobile machines 0.7-1.2 GPa [A]", 1200000000.0},
    {"oil_air_pressure_Pa", "Pa", "pressure at which entrained air halves the effective bulk modulus (beta p / (p + this))", "[A] a simple stand-in for the entrained-air law (physics.md 2.4); keeps pressures above zero", 500000.0},
    {"tank_pressure_Pa", "Pa", "tank (return) pressure", "[S] Chrono 0.1 MPa (physics.md 2.6)", 100000.0},
    {"pump_displacement_m3prad", "m^3/rad", "pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm", "[A] physics.md 2.6 (60-120 L/min per function)", 1.59e-05},
    {"pump_volumetric_efficiency", "1", "volumetric efficiency of the pump", "[A]", 0.95},
    {"pump_pressure_setpoint_Pa", "Pa", "setpoint of the pressure-compensated pump (200 bar)", "[A] physics.md 2.10: 200-250 bar", 20000000.0},
    {"pump_regulator_band_Pa", "Pa", "pressure band over which the pump's compensator goes from full to zero displacement", "[A]", 1000000.0},
    {"supply_volume_m3", "m^3", "oil volume of the supply node (pump outlet, lines, valve block)", "[A] physics.md 2.6: 1-5 L", 0.002},
    {"supply_leakage_m3psPa", "m^3/(s Pa)", "external leakage of the supply node", "[A]", 1e-13},
    {"relief_pressure_Pa", "Pa", "cracking pressure of the relief valve (220 bar)", "[A] physics.md 2.6 (forwarder 215 bar [S])", 22000000.0},
    {"relief_conductance_m3psPa", "m^3/(s Pa)", "relief valve flow per pressure above cracking (full pump flow at +15 bar)", "[D] 2.5e-3 m^3/s / 1.5e6 Pa", 1.67e-09},
    {"motor_nominal_speed_radps", "rad/s", "nominal speed of the electric motor driving the pump (1500 rpm)", "[A]", 157.0},
    {"motor_time_constant_s", "s", "first-order lag of the electric motor speed", "[A] physics.md 2.6: 50-200 ms", 0.15},
    {"valve_time_constant_s", "s", "first-order spool lag of the proportional valves", "[A] physics.md 2.2: mobile proportional valves, 5-20 Hz", 0.03},
    {"valve_flow_boom_m3ps", "m^3/s", "nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min)", "[A] physics.md 2.3: 60-200 L/min per function", 0.001667},
    {"valve_flow_arm_m3ps", "m^3/s", "nominal flow of the arm valve (100 L/min at 35 bar)", "[A]", 0.001667},
    {"valve_flow_tool_m3ps", "m^3/s", "nominal flow of the tool valve (40 L/min at 35 bar)", "[A]", 0.000667},
    {"valve_flow_slew_m3ps", "m^3/s", "nominal flow of the slew valve (40 L/min at 35 bar)", "[A]", 0.000667},
    {"valve_nominal_pressure_Pa", "Pa", "pressure drop per edge at which the nominal flows are given (35 bar)", "[S] Chrono and PATU data sheets (physics.md 2.3)", 3500000.0},
    {"valve_laminar_pressure_Pa", "Pa", "transition pressure of the regularised orifice Q = K x dp / (dp^2 + p_tr^2)^(1/4)", "[S] Chrono 2 bar (physics.md 2.3); sets the stiffest pressure pole (physics.md 4.2)", 200000.0},
    {"valve_leak_opening", "1", "centre leakage of a closed valve as a fraction of full opening, on every edge", "[A] physics.md 2.5; a closed-centre spool with load-holding valves leaks little", 1e-06},
    {"valve_overlap", "1", "spool overlap (dead band) as a fraction of the stroke; the edges open beyond it", "[A] closed-centre proportional valves have a few per cent overlap", 0.05},
    {"chamber_dead_volume_m3", "m^3", "dead volume of every chamber incl. its hose (V_A0, V_B0; never 0)", "[A] physics.md 2.10: 0.2-0.3 L dead + hoses; physics.md 4.2 keep V_min >= 1 L", 0.001},
    {"cylinder_internal_leakage_m3psPa", "m^3/(s Pa)", "internal (across piston) leakage coefficient", "[A] below physics.md 2.5's 1e-13-1e-12 (new seals); 1e-13 lets the stretched boom sink about 10 mrad per minute", 1e-14},
    {"cylinder_external_leakage_m3psPa", "m^3/(s Pa)", "external (rod seal) leakage coefficient per chamber", "[A]", 1e-15},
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
  const double boom_mass_kg = p[63];
  const double slew_mass_kg = p[56];
  const double arm_mass_kg = p[67];
  const double tool_mass_kg = p[71];
  const double cse4 = arm_mass_kg + tool_mass_kg;
  const double cse5 = boom_mass_kg + cse4 + slew_mass_kg;
  const double cse6 = cse2*cse5;
  const double cse7 = cse1*cse3 + cse6*(-cog_to_front_axle_m + slew_bearing_x_m + wheelbase_m);
  const double gravity_mps2 = p[0];
  const double cse8 = (0.5)*gravity_mps2;
  const double front_axle_mass_kg = p[12];
  const double cse9 = cog_to_front_axle_m*cse3 + cse6*(cog_to_front_axle_m - slew_bearing_x_m);
  const double rear_axle_mass_kg = p[13];
  const double spring_rate_front_npm = p[20];
  const double spring_rate_rear_npm = p[21];
  const double cog_height_m = p[9];
  const double roll_centre_height_front_m = p[10];
  const double cse10 = cog_height_m - roll_centre_height_front_m;
  const double roll_centre_height_rear_m = p[11];
  const double cse11 = cog_height_m - roll_centre_height_rear_m;
  const double tire_vertical_stiffness_npm = p[32];
  const double tire_radius_m = p[30];
  const double cse12 = -tire_radius_m;
  const double cse13 = cse12 + roll_centre_height_front_m;
  const double tire_rolling_radius_m = p[31];
  const double slip_speed_threshold_mps = p[44];
  const double tire_slip_stiffness_per_load = p[40];
  const double tire_cornering_stiffness_per_load = p[41];
  const double tire_standstill_speed_mps = p[39];
  const double brake_presliding_angle_rad = p[46];
  const double cse14 = cse12 + roll_centre_height_rear_m;
  const double boom_min_rad = p[77];
  const double boom_cyl_gamma0_rad = p[85];
  const double cse15 = std::sin(boom_cyl_gamma0_rad);
  const double cse16 = std::cos(boom_cyl_gamma0_rad);
  const double boom_cyl_a_m = p[83];
  const double boom_cyl_c_m = p[84];
  const double cse17 = boom_cyl_a_m*boom_cyl_c_m;
  const double cse18 = 2.0*cse17;
  const double cse19 = (boom_cyl_a_m*boom_cyl_a_m) + (boom_cyl_c_m*boom_cyl_c_m);
  const double boom_max_rad = p[78];
  const double boom_bore_m = p[92];
  const double cse20 = (boom_bore_m*boom_bore_m);
  const double cse21 = M_PI_4;
  const double boom_rod_m = p[93];
  const double arm_min_rad = p[79];
  const double arm_cyl_gamma0_rad = p[88];
  const double cse22 = std::sin(arm_cyl_gamma0_rad);
  const double cse23 = std::cos(arm_cyl_gamma0_rad);
  const double arm_cyl_a_m = p[86];
  const double arm_cyl_c_m = p[87];
  const double cse24 = arm_cyl_a_m*arm_cyl_c_m;
  const double cse25 = 2.0*cse24;
  const double cse26 = (arm_cyl_a_m*arm_cyl_a_m) + (arm_cyl_c_m*arm_cyl_c_m);
  const double arm_max_rad = p[80];
  const double arm_bore_m = p[94];
  const double cse27 = (arm_bore_m*arm_bore_m);
  const double arm_rod_m = p[95];
  const double tool_min_rad = p[81];
  const double tool_cyl_gamma0_rad = p[91];
  const double cse28 = std::sin(tool_cyl_gamma0_rad);
  const double cse29 = std::cos(tool_cyl_gamma0_rad);
  const double tool_cyl_a_m = p[89];
  const double tool_cyl_c_m = p[90];
  const double cse30 = tool_cyl_a_m*tool_cyl_c_m;
  const double cse31 = 2.0*cse30;
  const double cse32 = (tool_cyl_a_m*tool_cyl_a_m) + (tool_cyl_c_m*tool_cyl_c_m);
  const double tool_max_rad = p[82];
  const double tool_bore_m = p[96];
  const double cse33 = (tool_bore_m*tool_bore_m);
  const double tool_rod_m = p[97];
  const double valve_laminar_pressure_Pa = p[141];
  const double valve_leak_opening = p[142];
  const double valve_overlap = p[143];
  const double valve_flow_slew_m3ps = p[139];
  const double valve_nominal_pressure_Pa = p[140];
  const double cse34 = (1.0/std::sqrt(valve_nominal_pressure_Pa));
  const double valve_flow_boom_m3ps = p[136];
  const double valve_flow_arm_m3ps = p[137];
  const double valve_flow_tool_m3ps = p[138];
  const double pump_pressure_setpoint_Pa = p[127];
  const double pump_regulator_band_Pa = p[128];
  const double pump_displacement_m3prad = p[125];
  const double pump_volumetric_efficiency = p[126];
  const double cyl_stribeck_speed_mps = p[107];
  const double cyl_coulomb_N = p[105];
  const double cyl_stiction_N = p[106];
  const double slew_stribeck_speed_radps = p[113];
  const double slew_coulomb_Nm = p[111];
  const double slew_stiction_Nm = p[112];
  const double slew_motor_efficiency = p[100];
  const double slew_gear_ratio = p[99];
  const double slew_motor_displacement_m3prad = p[98];
  const double cse35 = slew_gear_ratio*slew_motor_displacement_m3prad;
  const double slew_max_rad = p[76];
  const double slew_min_rad = p[75];
  const double tool_com_m = p[72];
  const double tool_inertia_kgm2 = p[73];
  const double cse36 = (tool_com_m*tool_com_m)*tool_mass_kg + tool_inertia_kgm2;
  const double arm_length_m = p[66];
  const double cse37 = tool_com_m*tool_mass_kg;
  const double arm_com_m = p[68];
  const double arm_inertia_kgm2 = p[69];
  const double cse38 = (arm_com_m*arm_com_m)*arm_mass_kg + arm_inertia_kgm2;
  const double cse39 = arm_com_m*arm_mass_kg;
  const double boom_length_m = p[62];
  const double boom_com_m = p[64];
  const double cse40 = boom_com_m*boom_mass_kg;
  const double boom_inertia_kgm2 = p[65];
  const double cse41 = (boom_com_m*boom_com_m)*boom_mass_kg + boom_inertia_kgm2;
  const double slew_com_height_m = p[57];
  const double slew_ixx_kgm2 = p[59];
  const double cse42 = slew_com_height_m*slew_mass_kg;
  const double road_grade_rad = p[1];
  const double road_bank_rad = p[2];
  const double cse43 = gravity_mps2*std::cos(road_grade_rad);
  const double cse44 = chassis_mass_kg + front_axle_mass_kg + rear_axle_mass_kg;
  const double tire_rolling_resistance = p[43];
  const double wheel_spin_inertia_kgm2 = p[45];
  const double steering_ratio = p[49];
  const double steering_time_constant_s = p[50];
  const double motor_time_constant_s = p[134];
  const double oil_bulk_modulus_Pa = p[122];
  const double supply_volume_m3 = p[129];
  const double valve_time_constant_s = p[135];
  const double chamber_dead_volume_m3 = p[144];
  const double boom_pivot_height_m = p[61];
  const double slew_bearing_z_m = p[55];
  p[147] = cse7*cse8;  // derived0
  p[148] = cse8*(cse7 + front_axle_mass_kg);  // derived1
  p[149] = cse8*cse9;  // derived2
  p[150] = cse8*(cse9 + rear_axle_mass_kg);  // derived3
  p[151] = (spring_rate_front_npm*spring_rate_front_npm);  // derived4
  p[152] = (spring_rate_rear_npm*spring_rate_rear_npm);  // derived5
  p[153] = -cse10;  // derived6
  p[154] = cse10;  // derived7
  p[155] = -cse11;  // derived8
  p[156] = cse0;  // derived9
  p[157] = cse11;  // derived10
  p[158] = cse1;  // derived11
  p[159] = (1.0/tire_vertical_stiffness_npm);  // derived12
  p[160] = -cse13;  // derived13
  p[161] = (tire_rolling_radius_m*tire_rolling_radius_m);  // derived14
  p[162] = (slip_speed_threshold_mps*slip_speed_threshold_mps);  // derived15
  p[163] = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);  // derived16
  p[164] = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);  // derived17
  p[165] = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));  // derived18
  p[166] = (1.0/brake_presliding_angle_rad);  // derived19
  p[167] = -cse14;  // derived20
  p[168] = std::sqrt(-cse18*(-cse15*std::sin(boom_min_rad) + cse16*std::cos(boom_min_rad)) + cse19);  // derived21
  p[169] = std::sqrt(-cse18*(-cse15*std::sin(boom_max_rad) + cse16*std::cos(boom_max_rad)) + cse19);  // derived22
  p[170] = cse16;  // derived23
  p[171] = cse15;  // derived24
  p[172] = cse17;  // derived25
  p[173] = cse19;  // derived26
  p[174] = cse20*cse21;  // derived27
  p[175] = cse21*(-(boom_rod_m*boom_rod_m) + cse20);  // derived28
  p[176] = std::sqrt(-cse25*(-cse22*std::sin(arm_min_rad) + cse23*std::cos(arm_min_rad)) + cse26);  // derived29
  p[177] = std::sqrt(-cse25*(-cse22*std::sin(arm_max_rad) + cse23*std::cos(arm_max_rad)) + cse26);  // derived30
  p[178] = cse23;  // derived31
  p[179] = cse22;  // derived32
  p[180] = cse24;  // derived33
  p[181] = cse26;  // derived34
  p[182] = cse21*cse27;  // derived35
  p[183] = cse21*(-(arm_rod_m*arm_rod_m) + cse27);  // derived36
  p[184] = std::sqrt(-cse31*(-cse28*std::sin(tool_min_rad) + cse29*std::cos(tool_min_rad)) + cse32);  // derived37
  p[185] = std::sqrt(-cse31*(-cse28*std::sin(tool_max_rad) + cse29*std::cos(tool_max_rad)) + cse32);  // derived38
  p[186] = cse29;  // derived39
  p[187] = cse28;  // derived40
  p[188] = cse30;  // derived41
  p[189] = cse32;  // derived42
  p[190] = cse21*cse33;  // derived43
  p[191] = cse21*(cse33 - (tool_rod_m*tool_rod_m));  // derived44
  p[192] = (valve_laminar_pressure_Pa*valve_laminar_pressure_Pa);  // derived45
  p[193] = valve_leak_opening - 0.5*valve_overlap;  // derived46
  p[194] = cse34*valve_flow_slew_m3ps;  // derived47
  p[195] = cse34*valve_flow_boom_m3ps;  // derived48
  p[196] = cse34*valve_flow_arm_m3ps;  // derived49
  p[197] = cse34*valve_flow_tool_m3ps;  // derived50
  p[198] = pump_pressure_setpoint_Pa + pump_regulator_band_Pa;  // derived51
  p[199] = (1.0/(pump_regulator_band_Pa*pump_regulator_band_Pa));  // derived52
  p[200] = (1.0/pump_regulator_band_Pa);  // derived53
  p[201] = pump_displacement_m3prad*pump_volumetric_efficiency;  // derived54
  p[202] = (1.0/(cyl_stribeck_speed_mps*cyl_stribeck_speed_mps));  // derived55
  p[203] = -cyl_coulomb_N + cyl_stiction_N;  // derived56
  p[204] = (1.0/(slew_stribeck_speed_radps*slew_stribeck_speed_radps));  // derived57
  p[205] = -slew_coulomb_Nm + slew_stiction_Nm;  // derived58
  p[206] = cse35*slew_motor_efficiency;  // derived59
  p[207] = (0.5)*slew_max_rad + (0.5)*slew_min_rad;  // derived60
  p[208] = cse36;  // derived61
  p[209] = arm_length_m*cse37;  // derived62
  p[210] = cse37;  // derived63
  p[211] = (arm_length_m*arm_length_m)*tool_mass_kg;  // derived64
  p[212] = arm_length_m*tool_mass_kg;  // derived65
  p[213] = -cse37;  // derived66
  p[214] = cse38;  // derived67
  p[215] = cse39;  // derived68
  p[216] = -cse39;  // derived69
  p[217] = boom_length_m*cse4;  // derived70
  p[218] = cse4;  // derived71
  p[219] = cse40;  // derived72
  p[220] = cse41;  // derived73
  p[221] = -cse40;  // derived74
  p[222] = (slew_com_height_m*slew_com_height_m)*slew_mass_kg + slew_ixx_kgm2;  // derived75
  p[223] = -cse42;  // derived76
  p[224] = cse42;  // derived77
  p[225] = cse14;  // derived78
  p[226] = (cse1*cse1);  // derived79
  p[227] = (cse0*cse0);  // derived80
  p[228] = cse13;  // derived81
  p[229] = (cog_to_front_axle_m*cog_to_front_axle_m);  // derived82
  p[230] = gravity_mps2*std::sin(road_grade_rad);  // derived83
  p[231] = cse43*std::cos(road_bank_rad);  // derived84
  p[232] = cse43*std::sin(road_bank_rad);  // derived85
  p[233] = cse44;  // derived86
  p[234] = cog_to_front_axle_m*front_axle_mass_kg;  // derived87
  p[235] = cse1*rear_axle_mass_kg;  // derived88
  p[236] = cse0*rear_axle_mass_kg;  // derived89
  p[237] = -cse41;  // derived90
  p[238] = -cse38;  // derived91
  p[239] = boom_length_m*cse37;  // derived92
  p[240] = -cse36;  // derived93
  p[241] = tire_rolling_radius_m*tire_rolling_resistance;  // derived94
  p[242] = (1.0/wheel_spin_inertia_kgm2);  // derived95
  p[243] = (1.0/steering_ratio);  // derived96
  p[244] = (1.0/steering_time_constant_s);  // derived97
  p[245] = (1.0/motor_time_constant_s);  // derived98
  p[246] = oil_bulk_modulus_Pa/supply_volume_m3;  // derived99
  p[247] = (1.0/valve_time_constant_s);  // derived100
  p[248] = cse35;  // derived101
  p[249] = oil_bulk_modulus_Pa/chamber_dead_volume_m3;  // derived102
  p[250] = boom_pivot_height_m + slew_bearing_z_m;  // derived103
  p[251] = (1.0/(cse44 + cse5));  // derived104
  p[252] = (tire_vertical_stiffness_npm*tire_vertical_stiffness_npm);  // derived105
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
  // (b)^(-1/4) of the 16 valve edges' orifice laws, four at a time (vmsim_model.h)
  alignas(32) const double root4_arg[16] = {p[192] + ((x[46] - x[48])*(x[46] - x[48])), p[192] + ((-p[124] + x[48])*(-p[124] + x[48])), p[192] + ((x[46] - x[49])*(x[46] - x[49])), p[192] + ((-p[124] + x[49])*(-p[124] + x[49])), p[192] + ((x[46] - x[51])*(x[46] - x[51])), p[192] + ((-p[124] + x[51])*(-p[124] + x[51])), p[192] + ((x[46] - x[52])*(x[46] - x[52])), p[192] + ((-p[124] + x[52])*(-p[124] + x[52])), p[192] + ((x[46] - x[54])*(x[46] - x[54])), p[192] + ((-p[124] + x[54])*(-p[124] + x[54])), p[192] + ((x[46] - x[55])*(x[46] - x[55])), p[192] + ((-p[124] + x[55])*(-p[124] + x[55])), p[192] + ((x[46] - x[57])*(x[46] - x[57])), p[192] + ((-p[124] + x[57])*(-p[124] + x[57])), p[192] + ((x[46] - x[58])*(x[46] - x[58])), p[192] + ((-p[124] + x[58])*(-p[124] + x[58]))};
  alignas(32) double root4_inv[16];
  detail::inv_root4<16>(root4_arg, root4_inv);
  // sines and cosines of the 9 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[13], x[17], x[37], x[38], x[39], x[40], x[3], x[4], x[5], 0.0, 0.0, 0.0};
  alignas(32) double trig_sin[12];
  alignas(32) double trig_cos[12];
  detail::sin_cos<12>(trig_arg, trig_sin, trig_cos);
  const double axle_ixx_kgm2 = p[14];
  const double front_axle_mass_kg = p[12];
  const double derived81 = p[228];
  const double derived12 = p[159];
  const double derived1 = p[148];
  const double front_tire_static_N = derived1;  // [N] static load of one tire
  const double cse62 = derived12*front_tire_static_N;
  const double cse367 = cse62 + derived81;
  const double cse368 = axle_ixx_kgm2 + (cse367*cse367)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_00 = cse368;
  const double c_front_axle_roll = trig_cos[0];
  const double cse369 = cse367*front_axle_mass_kg;
  const double cse370 = c_front_axle_roll*cse369;
  const double Ic_front_axle_in_parent_04 = cse370;
  const double derived7 = p[154];
  const double front_axle_heave_m = x[12];
  const double cse19 = -front_axle_heave_m;
  const double cse57 = cse19 + derived7;
  const double s_front_axle_roll = trig_sin[0];
  const double cse372 = (s_front_axle_roll*s_front_axle_roll);
  const double cse373 = (c_front_axle_roll*c_front_axle_roll);
  const double Ic_front_axle_in_parent_44 = cse372*front_axle_mass_kg + cse373*front_axle_mass_kg;
  const double cse376 = Ic_front_axle_in_parent_04 + Ic_front_axle_in_parent_44*cse57;
  const double Ic_front_axle_slider_in_parent_00 = Ic_front_axle_in_parent_00 + Ic_front_axle_in_parent_04*cse57 + cse376*cse57;
  const double rear_axle_mass_kg = p[13];
  const double derived78 = p[225];
  const double derived3 = p[150];
  const double rear_tire_static_N = derived3;  // [N] static load of one tire
  const double cse136 = derived12*rear_tire_static_N;
  const double cse355 = cse136 + derived78;
  const double cse356 = axle_ixx_kgm2 + (cse355*cse355)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_00 = cse356;
  const double c_rear_axle_roll = trig_cos[1];
  const double cse357 = cse355*rear_axle_mass_kg;
  const double cse358 = c_rear_axle_roll*cse357;
  const double Ic_rear_axle_in_parent_04 = cse358;
  const double derived10 = p[157];
  const double rear_axle_heave_m = x[16];
  const double cse38 = -rear_axle_heave_m;
  const double cse59 = cse38 + derived10;
  const double s_rear_axle_roll = trig_sin[1];
  const double cse360 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse361 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ic_rear_axle_in_parent_44 = cse360*rear_axle_mass_kg + cse361*rear_axle_mass_kg;
  const double cse364 = Ic_rear_axle_in_parent_04 + Ic_rear_axle_in_parent_44*cse59;
  const double Ic_rear_axle_slider_in_parent_00 = Ic_rear_axle_in_parent_00 + Ic_rear_axle_in_parent_04*cse59 + cse364*cse59;
  const double joint_slew_rad = x[37];
  const double c_slew = trig_cos[2];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double c_boom = trig_cos[3];
  const double s_boom = trig_sin[3];
  const double c_arm = trig_cos[4];
  const double s_arm = trig_sin[4];
  const double derived65 = p[212];
  const double s_tool = trig_sin[5];
  const double cse275 = (s_tool*s_tool);
  const double c_tool = trig_cos[5];
  const double derived66 = p[213];
  const double cse278 = c_tool*derived65;
  const double cse279 = -cse278 + derived66;
  const double cse280 = c_tool*cse279;
  const double Ic_tool_in_parent_15 = -cse275*derived65 + cse280;
  const double derived69 = p[216];
  const double cse293 = Ic_tool_in_parent_15 + derived69;
  const double boom_length_m = p[62];
  const double cse294 = boom_length_m*c_arm;
  const double tool_mass_kg = p[71];
  const double cse274 = (c_tool*c_tool);
  const double Ic_tool_in_parent_33 = cse274*tool_mass_kg + cse275*tool_mass_kg;
  const double arm_mass_kg = p[67];
  const double cse295 = Ic_tool_in_parent_33 + arm_mass_kg;
  const double cse296 = cse293 - cse294*cse295;
  const double Ic_tool_in_parent_13 = -cse278*s_tool - cse279*s_tool;
  const double cse298 = boom_length_m*s_arm;
  const double cse299 = Ic_tool_in_parent_13 - cse295*cse298;
  const double Ic_arm_in_parent_13 = c_arm*cse299 - cse296*s_arm;
  const double boom_pivot_height_m = p[61];
  const double boom_pivot_radius_m = p[60];
  const double cse270 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double Ic_arm_in_parent_33 = (c_arm*c_arm)*cse295 + cse295*(s_arm*s_arm);
  const double boom_mass_kg = p[63];
  const double cse314 = Ic_arm_in_parent_33 + boom_mass_kg;
  const double cse315 = Ic_arm_in_parent_13 + cse270*cse314;
  const double cse271 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse297 = c_arm*cse296;
  const double cse300 = cse299*s_arm;
  const double Ic_arm_in_parent_15 = cse297 + cse300;
  const double derived74 = p[221];
  const double cse316 = Ic_arm_in_parent_15 + derived74;
  const double cse317 = cse271*cse314 + cse316;
  const double Ic_boom_in_parent_15 = c_boom*cse317 + cse315*s_boom;
  const double Ic_boom_in_parent_33 = (c_boom*c_boom)*cse314 + cse314*(s_boom*s_boom);
  const double slew_mass_kg = p[56];
  const double cse320 = Ic_boom_in_parent_33 + slew_mass_kg;
  const double cse321 = -Ic_boom_in_parent_15*s_slew + cse320*slew_bearing_y_m;
  const double derived63 = p[210];
  const double cse277 = derived63*s_tool;
  const double Ic_tool_in_parent_04 = -cse277;
  const double cse283 = c_tool*derived63;
  const double cse284 = cse283 + derived65;
  const double Ic_tool_in_parent_24 = cse284;
  const double derived68 = p[215];
  const double cse291 = Ic_tool_in_parent_24 + derived68;
  const double cse292 = Ic_tool_in_parent_04*c_arm - cse291*s_arm;
  const double Ic_arm_in_parent_04 = cse292;
  const double derived62 = p[209];
  const double tool_inertia_kgm2 = p[73];
  const double derived61 = p[208];
  const double cse276 = c_tool*derived61;
  const double Ic_tool_in_parent_02 = c_tool*s_tool*tool_inertia_kgm2 - cse276*s_tool - derived62*s_tool;
  const double cse285 = Ic_tool_in_parent_02*s_arm;
  const double Ic_tool_in_parent_00 = cse274*tool_inertia_kgm2 + cse275*derived61;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse286 = Ic_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse287 = c_arm*cse286 - cse285;
  const double cse288 = Ic_tool_in_parent_02*c_arm;
  const double arm_length_m = p[66];
  const double Ic_tool_in_parent_22 = arm_length_m*cse284 + c_tool*(cse276 + derived62) + cse275*tool_inertia_kgm2;
  const double derived67 = p[214];
  const double cse289 = Ic_tool_in_parent_22 + derived67;
  const double cse290 = cse288 - cse289*s_arm;
  const double Ic_arm_in_parent_02 = boom_length_m*cse292 + c_arm*cse290 + cse287*s_arm;
  const double cse305 = Ic_arm_in_parent_02*s_boom;
  const double Ic_arm_in_parent_00 = c_arm*cse287 - cse290*s_arm;
  const double cse306 = Ic_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse307 = -Ic_arm_in_parent_04*boom_pivot_height_m + c_boom*cse306 - cse305;
  const double derived71 = p[218];
  const double Ic_arm_in_parent_44 = derived71;
  const double cse308 = Ic_arm_in_parent_44 + boom_mass_kg;
  const double derived70 = p[217];
  const double cse304 = Ic_tool_in_parent_04*s_arm + c_arm*cse291 + derived70;
  const double Ic_arm_in_parent_24 = cse304;
  const double derived72 = p[219];
  const double cse309 = Ic_arm_in_parent_24 + derived72;
  const double cse310 = Ic_arm_in_parent_04*c_boom - boom_pivot_height_m*cse308 - cse309*s_boom;
  const double Ic_arm_in_parent_22 = boom_length_m*cse304 + c_arm*(boom_length_m*cse291 + c_arm*cse289 + cse285) + s_arm*(Ic_tool_in_parent_04*boom_length_m + cse286*s_arm + cse288);
  const double derived73 = p[220];
  const double cse311 = Ic_arm_in_parent_22 + derived73;
  const double cse312 = Ic_arm_in_parent_02*c_boom - boom_pivot_height_m*cse309 - cse311*s_boom;
  const double Ic_boom_in_parent_00 = -boom_pivot_height_m*cse310 + c_boom*cse307 - cse312*s_boom;
  const double derived75 = p[222];
  const double cse322 = Ic_boom_in_parent_00 + derived75;
  const double Ic_boom_in_parent_04 = cse310;
  const double derived76 = p[223];
  const double cse323 = Ic_boom_in_parent_04 + derived76;
  const double cse324 = c_slew*cse322 - c_slew*cse323*slew_bearing_z_m;
  const double Ic_boom_in_parent_44 = cse308;
  const double cse325 = Ic_boom_in_parent_44 + slew_mass_kg;
  const double cse326 = c_slew*slew_bearing_z_m;
  const double cse327 = c_slew*cse323 - cse325*cse326;
  const double cse328 = c_slew*cse327;
  const double Ic_boom_in_parent_13 = c_boom*cse315 - cse317*s_boom;
  const double derived77 = p[224];
  const double cse329 = Ic_boom_in_parent_13 + derived77;
  const double cse330 = cse329*s_slew;
  const double cse331 = s_slew*slew_bearing_z_m;
  const double cse332 = -cse320*cse331 - cse330;
  const double cse333 = cse332*s_slew;
  const double cse313 = Ic_arm_in_parent_13*cse270;
  const double derived64 = p[211];
  const double cse281 = c_tool*derived62;
  const double cse282 = cse281 + derived61;
  const double Ic_tool_in_parent_11 = -arm_length_m*cse280 + cse275*derived64 + cse282;
  const double cse301 = Ic_tool_in_parent_13*s_arm;
  const double cse302 = boom_length_m*cse301;
  const double cse303 = -Ic_tool_in_parent_11 + cse302;
  const double Ic_arm_in_parent_11 = -boom_length_m*cse297 - boom_length_m*cse300 - cse293*cse294 - cse303 + derived67;
  const double cse318 = Ic_arm_in_parent_11 + derived73;
  const double Ic_boom_in_parent_11 = cse270*cse315 + cse271*cse316 + cse271*cse317 + cse313 + cse318;
  const double cse334 = Ic_boom_in_parent_11 + derived75;
  const double cse335 = Ic_boom_in_parent_15*slew_bearing_y_m - cse330*slew_bearing_z_m - cse334*s_slew;
  const double Ic_slew_in_parent_00 = c_slew*cse324 + cse321*slew_bearing_y_m - cse328*slew_bearing_z_m - cse333*slew_bearing_z_m - cse335*s_slew;
  const double chassis_ixx_kgm2 = p[4];
  const double cse371 = cse369*s_front_axle_roll;
  const double Ic_front_axle_in_parent_05 = cse371;
  const double cog_to_front_axle_m = p[8];
  const double Ic_front_axle_slider_in_parent_01 = -Ic_front_axle_in_parent_05*cog_to_front_axle_m;
  const double cse359 = cse357*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_05 = cse359;
  const double derived11 = p[158];
  const double Ic_rear_axle_slider_in_parent_01 = Ic_rear_axle_in_parent_05*derived11;
  const double slew_bearing_x_m = p[53];
  const double cse336 = c_slew*cse332;
  const double cse337 = cse327*s_slew;
  const double Ic_slew_in_parent_01 = c_slew*cse335 - cse321*slew_bearing_x_m + cse324*s_slew + cse336*slew_bearing_z_m - cse337*slew_bearing_z_m;
  const double axle_izz_kgm2 = p[16];
  const double axle_iyy_kgm2 = p[15];
  const double derived13 = p[160];
  const double cse63 = cse62 - derived13;
  const double cse64 = -cse63;
  const double cse374 = axle_iyy_kgm2 + (cse64*cse64)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_11 = axle_izz_kgm2*cse372 + cse373*cse374;
  const double cse375 = cse64*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_13 = c_front_axle_roll*cse375;
  const double derived6 = p[153];
  const double cse56 = derived6 + front_axle_heave_m;
  const double derived82 = p[229];
  const double cse377 = Ic_front_axle_in_parent_44*derived82;
  const double cse378 = Ic_front_axle_in_parent_13 + cse56*front_axle_mass_kg;
  const double Ic_front_axle_slider_in_parent_11 = Ic_front_axle_in_parent_11 + Ic_front_axle_in_parent_13*cse56 + cse377 + cse378*cse56;
  const double derived20 = p[167];
  const double cse137 = cse136 - derived20;
  const double cse138 = -cse137;
  const double cse362 = axle_iyy_kgm2 + (cse138*cse138)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_11 = axle_izz_kgm2*cse360 + cse361*cse362;
  const double cse363 = cse138*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_13 = c_rear_axle_roll*cse363;
  const double derived79 = p[226];
  const double derived8 = p[155];
  const double cse58 = derived8 + rear_axle_heave_m;
  const double cse365 = Ic_rear_axle_in_parent_13 + cse58*rear_axle_mass_kg;
  const double Ic_rear_axle_slider_in_parent_11 = Ic_rear_axle_in_parent_11 + Ic_rear_axle_in_parent_13*cse58 + Ic_rear_axle_in_parent_44*derived79 + cse365*cse58;
  const double cse340 = Ic_boom_in_parent_15*c_slew - cse320*slew_bearing_x_m;
  const double cse341 = c_slew*cse329;
  const double cse342 = cse320*cse326 + cse341;
  const double cse343 = c_slew*cse342;
  const double cse344 = cse323*s_slew - cse325*cse331;
  const double cse345 = cse344*s_slew;
  const double Ic_slew_in_parent_11 = c_slew*(-Ic_boom_in_parent_15*slew_bearing_x_m + c_slew*cse334 + cse341*slew_bearing_z_m) - cse340*slew_bearing_x_m + cse343*slew_bearing_z_m - cse345*slew_bearing_z_m + s_slew*(cse322*s_slew - cse323*s_slew*slew_bearing_z_m);
  const double chassis_iyy_kgm2 = p[5];
  const double Ic_front_axle_slider_in_parent_02 = cog_to_front_axle_m*cse376;
  const double derived9 = p[156];
  const double Ic_rear_axle_slider_in_parent_02 = cse364*derived9;
  const double cse268 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double cse269 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double Ic_boom_in_parent_02 = boom_pivot_radius_m*cse310 + c_boom*cse312 + cse307*s_boom;
  const double cse319 = Ic_arm_in_parent_04*s_boom + boom_pivot_radius_m*cse308 + c_boom*cse309;
  const double Ic_boom_in_parent_24 = cse319;
  const double cse338 = Ic_boom_in_parent_24*c_slew;
  const double cse339 = Ic_boom_in_parent_02*c_slew - cse338*slew_bearing_z_m;
  const double Ic_slew_in_parent_02 = cse268*cse332 + cse269*cse327 + cse339;
  const double Ic_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*cse374*s_front_axle_roll;
  const double Ic_front_axle_in_parent_23 = cse375*s_front_axle_roll;
  const double Ic_front_axle_slider_in_parent_12 = Ic_front_axle_in_parent_12 + Ic_front_axle_in_parent_23*cse56;
  const double Ic_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*cse362*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_23 = cse363*s_rear_axle_roll;
  const double Ic_rear_axle_slider_in_parent_12 = Ic_rear_axle_in_parent_12 + Ic_rear_axle_in_parent_23*cse58;
  const double cse346 = Ic_boom_in_parent_24*s_slew;
  const double cse347 = Ic_boom_in_parent_02*s_slew - cse346*slew_bearing_z_m;
  const double Ic_slew_in_parent_12 = cse268*cse342 + cse269*cse344 + cse347;
  const double Ic_front_axle_in_parent_22 = axle_izz_kgm2*cse373 + cse372*cse374;
  const double Ic_front_axle_slider_in_parent_22 = Ic_front_axle_in_parent_22 + cse377;
  const double Ic_rear_axle_in_parent_22 = axle_izz_kgm2*cse361 + cse360*cse362;
  const double derived80 = p[227];
  const double Ic_rear_axle_slider_in_parent_22 = Ic_rear_axle_in_parent_22 + Ic_rear_axle_in_parent_44*derived80;
  const double cse348 = Ic_boom_in_parent_24 + cse269*cse325;
  const double Ic_boom_in_parent_22 = boom_pivot_radius_m*cse319 + c_boom*(boom_pivot_radius_m*cse309 + c_boom*cse311 + cse305) + s_boom*(Ic_arm_in_parent_02*c_boom + Ic_arm_in_parent_04*boom_pivot_radius_m + cse306*s_boom);
  const double slew_izz_kgm2 = p[58];
  const double cse349 = Ic_boom_in_parent_22 + slew_izz_kgm2;
  const double cse350 = Ic_boom_in_parent_24*cse269 + cse349;
  const double Ic_slew_in_parent_22 = (cse268*cse268)*cse320 + cse269*cse348 + cse350;
  const double chassis_izz_kgm2 = p[6];
  const double Ic_slew_in_parent_03 = cse336 - cse337;
  const double Ic_front_axle_slider_in_parent_13 = cse378;
  const double Ic_rear_axle_slider_in_parent_13 = cse365;
  const double Ic_slew_in_parent_13 = cse343 - cse345;
  const double cse351 = cse268*cse320;
  const double Ic_slew_in_parent_23 = c_slew*cse351 - cse348*s_slew;
  const double cse352 = (c_slew*c_slew);
  const double cse353 = (s_slew*s_slew);
  const double Ic_slew_in_parent_33 = cse320*cse352 + cse325*cse353;
  const double derived86 = p[233];
  const double Ic_front_axle_slider_in_parent_04 = cse376;
  const double Ic_rear_axle_slider_in_parent_04 = cse364;
  const double Ic_slew_in_parent_04 = cse328 + cse333;
  const double Ic_slew_in_parent_14 = c_slew*cse344 + cse342*s_slew;
  const double cse379 = Ic_front_axle_in_parent_44*cog_to_front_axle_m;
  const double Ic_front_axle_slider_in_parent_24 = cse379;
  const double Ic_rear_axle_slider_in_parent_24 = Ic_rear_axle_in_parent_44*derived9;
  const double Ic_slew_in_parent_24 = c_slew*cse348 + cse351*s_slew;
  const double cse354 = c_slew*s_slew;
  const double Ic_slew_in_parent_34 = cse320*cse354 - cse325*cse354;
  const double Ic_slew_in_parent_44 = cse320*cse353 + cse325*cse352;
  const double chassis_mass_kg = p[3];
  const double cse545 = Ic_front_axle_in_parent_44 + Ic_rear_axle_in_parent_44 + chassis_mass_kg;
  const double Ic_slew_in_parent_05 = cse321;
  const double cse380 = -cse379;
  const double Ic_front_axle_slider_in_parent_15 = cse380;
  const double cse366 = Ic_rear_axle_in_parent_44*derived11;
  const double Ic_rear_axle_slider_in_parent_15 = cse366;
  const double Ic_slew_in_parent_15 = cse340;
  const double Ic_slew_in_parent_55 = cse320;
  const double derived87 = p[234];
  const double cse546 = cse367*derived87;
  const double derived88 = p[235];
  const double derived89 = p[236];
  const double cse547 = -Ic_arm_in_parent_15 + derived72;
  const double cse548 = -Ic_arm_in_parent_13*s_boom + c_boom*cse547;
  const double cse549 = -Ic_arm_in_parent_13*c_boom - cse547*s_boom;
  const double cse550 = cse549*s_slew;
  const double derived90 = p[237];
  const double cse551 = -Ic_arm_in_parent_11 + cse271*cse547 - cse313 + derived90;
  const double cse552 = c_slew*cse549;
  const double cse553 = -Ic_tool_in_parent_15 + derived68;
  const double cse554 = c_arm*cse553 - cse301;
  const double cse555 = -Ic_tool_in_parent_13*c_arm - cse553*s_arm;
  const double cse556 = c_boom*cse554 + cse555*s_boom;
  const double cse557 = c_boom*cse555 - cse554*s_boom;
  const double cse558 = cse557*s_slew;
  const double derived91 = p[238];
  const double cse559 = boom_length_m*c_arm*cse553;
  const double cse560 = cse270*cse555 + cse271*cse554 + cse303 - cse559 + derived91;
  const double cse561 = c_slew*cse557;
  const double cse562 = Ic_tool_in_parent_11 + derived67;
  const double cse563 = c_arm*cse283 - cse277*s_arm;
  const double cse564 = -c_arm*cse277 - cse283*s_arm;
  const double cse565 = c_boom*cse563 + cse564*s_boom;
  const double cse566 = c_boom*cse564 - cse563*s_boom;
  const double cse567 = cse566*s_slew;
  const double derived93 = p[240];
  const double derived92 = p[239];
  const double cse568 = derived92*s_arm*s_tool;
  const double cse569 = c_arm*c_tool*derived92;
  const double cse570 = cse270*cse564 + cse271*cse563 - cse281 + cse568 - cse569 + derived93;
  const double cse571 = c_slew*cse566;
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived83 = p[230];
  const double derived84 = p[231];
  const double derived85 = p[232];
  const double c_yaw = trig_cos[6];
  const double s_pitch = trig_sin[7];
  const double s_roll = trig_sin[8];
  const double c_roll = trig_cos[8];
  const double s_yaw = trig_sin[6];
  const double cse46 = c_roll*s_yaw;
  const double cse47 = c_yaw*s_pitch*s_roll - cse46;
  const double cse48 = s_roll*s_yaw;
  const double cse49 = c_roll*c_yaw;
  const double cse52 = cse48*s_pitch + cse49;
  const double c_pitch = trig_cos[7];
  const double cse54 = c_pitch*s_roll;
  const double cse385 = cse47*derived83 - cse52*derived85 + cse54*derived84;
  const double cse386 = cse385 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_4 = cse386;
  const double cse50 = cse48 + cse49*s_pitch;
  const double cse53 = -c_yaw*s_roll + cse46*s_pitch;
  const double cse55 = c_pitch*c_roll;
  const double cse387 = cse50*derived83 - cse53*derived85 + cse55*derived84;
  const double a_front_axle_slider_5 = cse387;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse57*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double cse390 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + cse390;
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
  const double tire_vertical_stiffness_npm = p[32];
  const double tire_vertical_damping_nspm = p[33];
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double cse66 = cse60*v_front_axle_0;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double cse67 = cse64*v_front_axle_0;
  const double cse68 = R_W_front_axle_21*(-cse67 + v_front_axle_4);
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double cse69 = cse60*v_front_axle_2;
  const double vx_B_mps = x[9];
  const double v_front_axle_slider_3 = cse56*wy_B_radps + vx_B_mps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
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
  const double derived15 = p[162];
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
  const double derived14 = p[161];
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
  const double derived16 = p[163];
  const double derived17 = p[164];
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
  const double derived18 = p[165];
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
  const double cse511 = Fx_fl_N*cse86 + Fy_fl_N*cse88;
  const double cse512 = Fx_fl_N*cse88 - Fy_fl_N*cse86;
  const double cse513 = Fz_fl_N*R_W_front_axle_22 + R_W_front_axle_02*cse512 + R_W_front_axle_12*cse511;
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
  const double cse514 = Fx_fr_N*cse117 + Fy_fr_N*cse119;
  const double cse515 = Fx_fr_N*cse119 - Fy_fr_N*cse117;
  const double cse516 = Fz_fr_N*R_W_front_axle_22 + R_W_front_axle_02*cse515 + R_W_front_axle_12*cse514;
  const double cse517 = Fz_fl_N*R_W_front_axle_21 + R_W_front_axle_01*cse512 + R_W_front_axle_11*cse511;
  const double cse518 = Fz_fr_N*R_W_front_axle_21 + R_W_front_axle_01*cse515 + R_W_front_axle_11*cse514;
  const double cse519 = v_front_axle_1*v_front_axle_2;
  const double cse520 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse521 = cse520*v_front_axle_2;
  const double cse522 = -axle_izz_kgm2*cse519 + cse369*v_front_axle_0*v_front_axle_5 + cse374*cse519 + cse521*cse64;
  const double cse523 = -a_front_axle_4*cse367*front_axle_mass_kg + cse110*cse516 - cse112*cse518 + cse513*cse79 - cse517*cse81 + cse522;
  const double f_front_axle_0 = -cse523;
  const double cse527 = front_axle_mass_kg*v_front_axle_5;
  const double cse533 = cse527*v_front_axle_0;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg - cse517 - cse518 - cse533 + cse64*front_axle_mass_kg*v_front_axle_1*v_front_axle_2 + front_axle_mass_kg*v_front_axle_2*v_front_axle_slider_3;
  const double cse391 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - cse391;
  const double cse534 = cse520*v_front_axle_1;
  const double cse535 = cse375*(v_front_axle_1*v_front_axle_1);
  const double cse536 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg + cse367*cse536*front_axle_mass_kg - cse513 - cse516 - cse534 - cse535 + front_axle_mass_kg*v_front_axle_0*v_front_axle_4;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double rear_axle_heave_rate_mps = x[18];
  const double cse393 = cse385 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_4 = cse393;
  const double a_rear_axle_slider_5 = cse387;
  const double rear_axle_roll_rate_radps = x[19];
  const double v_rear_axle_slider_4 = cse59*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double cse396 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + cse396;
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
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double cse140 = cse134*v_rear_axle_0;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double cse141 = cse138*v_rear_axle_0;
  const double cse142 = R_W_rear_axle_21*(-cse141 + v_rear_axle_4);
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double cse143 = cse134*v_rear_axle_2;
  const double v_rear_axle_slider_3 = cse58*wy_B_radps + vx_B_mps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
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
  const double cse484 = Fx_rl_N*cse160 + Fy_rl_N*cse158;
  const double cse485 = Fx_rl_N*cse158 - Fy_rl_N*cse160;
  const double cse486 = Fz_rl_N*R_W_rear_axle_22 + R_W_rear_axle_02*cse485 + R_W_rear_axle_12*cse484;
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
  const double cse487 = Fx_rr_N*cse187 + Fy_rr_N*cse185;
  const double cse488 = Fx_rr_N*cse185 - Fy_rr_N*cse187;
  const double cse489 = Fz_rr_N*R_W_rear_axle_22 + R_W_rear_axle_02*cse488 + R_W_rear_axle_12*cse487;
  const double cse490 = Fz_rl_N*R_W_rear_axle_21 + R_W_rear_axle_01*cse485 + R_W_rear_axle_11*cse484;
  const double cse491 = Fz_rr_N*R_W_rear_axle_21 + R_W_rear_axle_01*cse488 + R_W_rear_axle_11*cse487;
  const double cse492 = v_rear_axle_1*v_rear_axle_2;
  const double cse493 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse494 = cse493*v_rear_axle_2;
  const double cse495 = -axle_izz_kgm2*cse492 + cse138*cse494 + cse357*v_rear_axle_0*v_rear_axle_5 + cse362*cse492;
  const double cse496 = -a_rear_axle_4*cse355*rear_axle_mass_kg + cse151*cse486 - cse153*cse490 + cse178*cse489 - cse180*cse491 + cse495;
  const double f_rear_axle_0 = -cse496;
  const double cse500 = rear_axle_mass_kg*v_rear_axle_5;
  const double cse506 = cse500*v_rear_axle_0;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse138*rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_2 - cse490 - cse491 - cse506 + rear_axle_mass_kg*v_rear_axle_2*v_rear_axle_slider_3;
  const double cse397 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - cse397;
  const double cse507 = cse493*v_rear_axle_1;
  const double cse508 = cse363*(v_rear_axle_1*v_rear_axle_1);
  const double cse509 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg + cse355*cse509*rear_axle_mass_kg - cse486 - cse489 - cse507 - cse508 + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double joint_slew_rate_radps = x[41];
  const double cse266 = c_slew*wy_B_radps;
  const double cse267 = s_slew*wx_B_radps;
  const double v_slew_1 = cse266 - cse267;
  const double cse398 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_0 = cse398;
  const double v_slew_3 = c_slew*vx_B_mps + cse266*slew_bearing_z_m - cse267*slew_bearing_z_m + cse268*wz_B_radps + s_slew*vy_B_mps;
  const double cse381 = derived84*s_pitch;
  const double cse382 = cse51*derived85;
  const double cse400 = c_pitch*c_yaw*derived83 - cse381 - cse382;
  const double cse402 = c_slew*cse385 - cse400*s_slew - joint_slew_rate_radps*v_slew_3;
  const double a_slew_4 = cse402;
  const double joint_boom_rate_radps = x[42];
  const double cse264 = c_slew*wx_B_radps;
  const double cse265 = s_slew*wy_B_radps;
  const double v_slew_0 = cse264 + cse265;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse403 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_0 = a_slew_0*c_boom + cse403;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse404 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_2 = -a_slew_0*s_boom - cse404;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse407 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_0 = a_boom_0*c_arm + a_boom_2*s_arm + cse407;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse408 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_2 = -a_boom_0*s_arm + a_boom_2*c_arm - cse408;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse411 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_0 = a_arm_0*c_tool + a_arm_2*s_tool + cse411;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double v_slew_4 = c_slew*vy_B_mps - cse264*slew_bearing_z_m - cse265*slew_bearing_z_m + cse269*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double v_boom_3 = c_boom*v_slew_3 + cse270*v_slew_1 + s_boom*v_slew_5;
  const double v_boom_5 = c_boom*v_slew_5 + cse271*v_slew_1 - s_boom*v_slew_3;
  const double cse272 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse272*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse272 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse273 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse273 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse416 = derived61*v_tool_2;
  const double cse417 = derived63*v_tool_4;
  const double cse418 = derived61*v_tool_1;
  const double cse419 = derived63*v_tool_5;
  const double cse420 = derived63*v_tool_1;
  const double cse421 = tool_mass_kg*v_tool_5;
  const double cse422 = derived63*v_tool_2;
  const double cse423 = tool_mass_kg*v_tool_4;
  const double cse424 = v_tool_1*(-cse416 - cse417) + v_tool_2*(cse418 - cse419) + v_tool_4*(cse420 - cse421) + v_tool_5*(cse422 + cse423);
  const double f_tool_0 = a_tool_0*tool_inertia_kgm2 + cse424;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse412 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_2 = -a_arm_0*s_tool + a_arm_2*c_tool - cse412;
  const double a_boom_4 = -a_slew_0*boom_pivot_height_m + a_slew_4;
  const double a_arm_4 = a_boom_2*boom_length_m + a_boom_4;
  const double a_tool_4 = a_arm_2*arm_length_m + a_arm_4;
  const double tool_length_m = p[70];
  const double R_W_slew_01 = c_slew*cse47 - cse45*s_slew;
  const double R_W_slew_11 = c_slew*cse52 - cse51*s_slew;
  const double R_W_slew_21 = c_slew*cse54 + s_pitch*s_slew;
  const double tool_force_x_W_N = u[14];
  const double tool_force_y_W_N = u[15];
  const double tool_force_z_W_N = u[16];
  const double cse429 = R_W_slew_01*tool_force_x_W_N + R_W_slew_11*tool_force_y_W_N + R_W_slew_21*tool_force_z_W_N;
  const double v_tool_3 = c_tool*v_arm_3 - cse273*s_tool + s_tool*v_arm_5;
  const double cse426 = tool_inertia_kgm2*v_tool_0;
  const double cse430 = cse418*v_tool_0 - cse419*v_tool_0 + cse422*v_tool_3 - cse426*v_tool_1;
  const double f_tool_2 = a_tool_2*derived61 + a_tool_4*derived63 - cse429*tool_length_m + cse430;
  const double cse435 = derived67*v_arm_2;
  const double cse436 = derived68*v_arm_4;
  const double cse437 = derived67*v_arm_1;
  const double cse438 = derived68*v_arm_5;
  const double cse439 = arm_mass_kg*v_arm_5;
  const double cse440 = arm_mass_kg*v_arm_4;
  const double cse441 = derived68*v_arm_2;
  const double cse442 = v_arm_1*(-cse435 - cse436) + v_arm_2*(cse437 - cse438) + v_arm_4*(-cse439 + derived68*v_arm_1) + v_arm_5*(cse440 + cse441);
  const double f_arm_0 = a_arm_0*segment_axial_inertia_kgm2 + c_tool*f_tool_0 + cse442 - f_tool_2*s_tool;
  const double cse432 = cse421*v_tool_0;
  const double f_tool_4 = a_tool_2*derived63 + a_tool_4*tool_mass_kg - cse429 - cse432 + derived63*v_tool_0*v_tool_1 + tool_mass_kg*v_tool_2*v_tool_3;
  const double cse447 = cse437*v_arm_0 - cse438*v_arm_0 + cse441*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_1;
  const double f_arm_2 = a_arm_2*derived67 + a_arm_4*derived68 + arm_length_m*f_tool_4 + c_tool*f_tool_2 + cse447 + f_tool_0*s_tool;
  const double cse452 = derived72*v_boom_4;
  const double cse453 = derived73*v_boom_2;
  const double cse454 = derived72*v_boom_5;
  const double cse455 = boom_mass_kg*v_boom_5;
  const double cse456 = boom_mass_kg*v_boom_4;
  const double cse457 = derived72*v_boom_2;
  const double cse458 = v_boom_1*(-cse452 - cse453) + v_boom_2*(-cse454 + derived73*v_boom_1) + v_boom_4*(-cse455 + derived72*v_boom_1) + v_boom_5*(cse456 + cse457);
  const double f_boom_0 = a_boom_0*segment_axial_inertia_kgm2 + c_arm*f_arm_0 + cse458 - f_arm_2*s_arm;
  const double cse449 = arm_mass_kg*v_arm_3;
  const double cse450 = -cse439*v_arm_0 + cse449*v_arm_2 + derived68*v_arm_0*v_arm_1;
  const double f_arm_4 = a_arm_2*derived68 + a_arm_4*arm_mass_kg + cse450 + f_tool_4;
  const double cse463 = -cse454*v_boom_0 + cse457*v_boom_3 + derived73*v_boom_0*v_boom_1 - segment_axial_inertia_kgm2*v_boom_0*v_boom_1;
  const double f_boom_2 = a_boom_2*derived73 + a_boom_4*derived72 + boom_length_m*f_arm_4 + c_arm*f_arm_2 + cse463 + f_arm_0*s_arm;
  const double cse465 = boom_mass_kg*v_boom_3;
  const double cse466 = -cse455*v_boom_0 + cse465*v_boom_2 + derived72*v_boom_0*v_boom_1;
  const double f_boom_4 = a_boom_2*derived72 + a_boom_4*boom_mass_kg + cse466 + f_arm_4;
  const double cse468 = derived75*v_slew_1;
  const double cse469 = derived77*v_slew_3;
  const double cse470 = cse468*v_slew_2 + cse469*v_slew_2 - derived77*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_0 = a_slew_0*derived75 - a_slew_4*derived77 - boom_pivot_height_m*f_boom_4 + c_boom*f_boom_0 - cse470 - f_boom_2*s_boom;
  const double cse399 = -joint_slew_rate_radps*v_slew_0;
  const double a_slew_1 = cse399;
  const double cse401 = c_slew*cse400 + cse385*s_slew + joint_slew_rate_radps*v_slew_4;
  const double a_slew_3 = cse401;
  const double a_slew_5 = cse387;
  const double cse406 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_5 = a_slew_1*cse271 - a_slew_3*s_boom + a_slew_5*c_boom + cse406;
  const double cse405 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_3 = a_slew_1*cse270 + a_slew_3*c_boom + a_slew_5*s_boom + cse405;
  const double cse410 = joint_arm_rate_radps*v_arm_3;
  const double a_arm_5 = -a_boom_3*s_arm + a_boom_5*c_arm - a_slew_1*cse294 - cse410;
  const double cse409 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_3 = a_boom_3*c_arm + a_boom_5*s_arm - a_slew_1*cse298 + cse409;
  const double cse414 = a_slew_1*arm_length_m;
  const double cse415 = joint_tool_rate_radps*v_tool_3;
  const double a_tool_5 = -a_arm_3*s_tool + a_arm_5*c_tool - c_tool*cse414 - cse415;
  const double R_W_slew_00 = c_slew*cse45 + cse47*s_slew;
  const double R_W_slew_02 = cse50;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double R_W_slew_10 = c_slew*cse51 + cse52*s_slew;
  const double R_W_slew_12 = cse53;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_20 = -c_slew*s_pitch + cse54*s_slew;
  const double R_W_slew_22 = cse55;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double cse425 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse427 = -cse416*v_tool_0 - cse417*v_tool_0 + cse420*v_tool_3 + cse426*v_tool_2;
  const double cse428 = a_slew_1*derived61 - a_tool_5*derived63 + cse425*tool_length_m + cse427;
  const double f_tool_1 = cse428;
  const double cse433 = tool_mass_kg*v_tool_3;
  const double cse434 = cse433*v_tool_1;
  const double f_tool_5 = -a_slew_1*derived63 + a_tool_5*tool_mass_kg - cse425 - cse434 + derived63*v_tool_0*v_tool_2 + tool_mass_kg*v_tool_0*v_tool_4;
  const double cse443 = c_tool*f_tool_5;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double cse413 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_3 = a_arm_3*c_tool + a_arm_5*s_tool + cse413 - cse414*s_tool;
  const double cse431 = cse423*v_tool_2 + derived63*(v_tool_1*v_tool_1) + derived63*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double f_tool_3 = -R_W_tool_00*tool_force_x_W_N - R_W_tool_10*tool_force_y_W_N - R_W_tool_20*tool_force_z_W_N + a_tool_3*tool_mass_kg - cse431;
  const double cse444 = f_tool_3*s_tool;
  const double cse445 = cse435*v_arm_0 + cse436*v_arm_0 - derived68*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse446 = a_arm_5*derived68 - a_slew_1*derived67 + arm_length_m*cse443 + arm_length_m*cse444 + cse445 - f_tool_1;
  const double f_arm_1 = -cse446;
  const double cse451 = cse440*v_arm_0 + cse441*v_arm_0 - cse449*v_arm_1;
  const double f_arm_5 = a_arm_5*arm_mass_kg - a_slew_1*derived68 + cse443 + cse444 + cse451;
  const double cse459 = c_arm*f_arm_5;
  const double cse448 = -arm_mass_kg*v_arm_1*v_arm_5 + cse440*v_arm_2 + derived68*(v_arm_1*v_arm_1) + derived68*(v_arm_2*v_arm_2);
  const double f_arm_3 = a_arm_3*arm_mass_kg + c_tool*f_tool_3 - cse448 - f_tool_5*s_tool;
  const double cse460 = f_arm_3*s_arm;
  const double cse461 = cse452*v_boom_0 + cse453*v_boom_0 - derived72*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse462 = a_boom_5*derived72 - a_slew_1*derived73 + boom_length_m*cse459 + boom_length_m*cse460 + cse461 - f_arm_1;
  const double f_boom_1 = -cse462;
  const double cse464 = -boom_mass_kg*v_boom_1*v_boom_5 + cse456*v_boom_2 + derived72*(v_boom_1*v_boom_1) + derived72*(v_boom_2*v_boom_2);
  const double f_boom_3 = a_boom_3*boom_mass_kg + c_arm*f_arm_3 - cse464 - f_arm_5*s_arm;
  const double cse467 = cse456*v_boom_0 + cse457*v_boom_0 - cse465*v_boom_1;
  const double f_boom_5 = a_boom_5*boom_mass_kg - a_slew_1*derived72 + cse459 + cse460 + cse467;
  const double cse471 = derived75*v_slew_0;
  const double cse472 = derived77*v_slew_1;
  const double cse473 = derived77*v_slew_4;
  const double cse474 = cse471*v_slew_2 + cse472*v_slew_5 - cse473*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_1 = a_slew_1*derived75 + a_slew_3*derived77 + cse270*f_boom_3 + cse271*f_boom_5 + cse474 + f_boom_1;
  const double cse475 = derived77*v_slew_0;
  const double cse476 = slew_mass_kg*v_slew_4;
  const double cse480 = slew_mass_kg*v_slew_5;
  const double cse481 = cse475*v_slew_2 - cse476*v_slew_2 + cse480*v_slew_1;
  const double f_slew_3 = a_slew_1*derived77 + a_slew_3*slew_mass_kg + c_boom*f_boom_3 + cse481 - f_boom_5*s_boom;
  const double cse477 = slew_mass_kg*v_slew_3;
  const double cse482 = cse472*v_slew_2 + cse477*v_slew_2 - cse480*v_slew_0;
  const double f_slew_4 = -a_slew_0*derived77 + a_slew_4*slew_mass_kg + cse482 + f_boom_4;
  const double cse483 = cse476*v_slew_0 - cse477*v_slew_1 - derived77*(v_slew_0*v_slew_0) - derived77*(v_slew_1*v_slew_1);
  const double f_slew_5 = a_slew_5*slew_mass_kg + c_boom*f_boom_5 + cse483 + f_boom_3*s_boom;
  const double cse388 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_1 = cse388;
  const double cse383 = -cse381 - cse382 + cse45*derived83;
  const double cse384 = cse383 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_3 = cse384;
  const double cse524 = -Fz_fl_N*s_pitch + R_W_front_axle_slider_00*cse512 + R_W_front_axle_slider_10*cse511;
  const double cse525 = -Fz_fr_N*s_pitch + R_W_front_axle_slider_00*cse515 + R_W_front_axle_slider_10*cse514;
  const double cse528 = front_axle_mass_kg*v_front_axle_4;
  const double cse529 = cse528*v_front_axle_2;
  const double cse526 = v_front_axle_0*v_front_axle_2;
  const double cse532 = cse369*cse526;
  const double f_front_axle_3 = a_front_axle_1*cse64*front_axle_mass_kg + a_front_axle_slider_3*front_axle_mass_kg - cse524 - cse525 - cse529 - cse532 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5;
  const double cse530 = -axle_izz_kgm2*cse526 + cse367*cse529 + cse368*cse526 + cse527*cse70;
  const double f_front_axle_1 = a_front_axle_1*cse374 + a_front_axle_slider_3*cse64*front_axle_mass_kg + cse109*cse516 - cse112*cse525 + cse513*cse78 - cse524*cse81 + cse530;
  const double cse389 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_2 = cse389;
  const double cse531 = v_front_axle_0*(cse367*cse520 - cse368*v_front_axle_1) + v_front_axle_1*(cse374*v_front_axle_0 - cse528*cse64) + v_front_axle_4*(-cse369*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse528 + cse67*front_axle_mass_kg);
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 - cse109*cse518 + cse110*cse525 - cse517*cse78 + cse524*cse79 + cse531;
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse537 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse537;
  const double cse394 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_1 = cse394;
  const double cse392 = cse383 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_3 = cse392;
  const double cse497 = -Fz_rl_N*s_pitch + R_W_rear_axle_slider_00*cse485 + R_W_rear_axle_slider_10*cse484;
  const double cse498 = -Fz_rr_N*s_pitch + R_W_rear_axle_slider_00*cse488 + R_W_rear_axle_slider_10*cse487;
  const double cse501 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse502 = cse501*v_rear_axle_2;
  const double cse499 = v_rear_axle_0*v_rear_axle_2;
  const double cse505 = cse357*cse499;
  const double f_rear_axle_3 = a_rear_axle_1*cse138*rear_axle_mass_kg + a_rear_axle_slider_3*rear_axle_mass_kg - cse497 - cse498 - cse502 - cse505 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5;
  const double cse503 = -axle_izz_kgm2*cse499 + cse144*cse500 + cse355*cse502 + cse356*cse499;
  const double f_rear_axle_1 = a_rear_axle_1*cse362 + a_rear_axle_slider_3*cse138*rear_axle_mass_kg + cse150*cse486 - cse153*cse497 + cse177*cse489 - cse180*cse498 + cse503;
  const double cse395 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_2 = cse395;
  const double cse504 = v_rear_axle_0*(cse355*cse493 - cse356*v_rear_axle_1) + v_rear_axle_1*(-cse138*cse501 + cse362*v_rear_axle_0) + v_rear_axle_4*(-cse357*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(cse141*rear_axle_mass_kg - cse501);
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 - cse150*cse490 + cse151*cse497 - cse177*cse491 + cse178*cse498 + cse504;
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse510 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse510;
  const double cse572 = c_slew*f_slew_3;
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double cse478 = v_slew_0*(-cse468 - cse469) + v_slew_1*(cse471 - cse473) + v_slew_3*(cse475 - cse476) + v_slew_4*(cse472 + cse477);
  const double cse479 = boom_pivot_radius_m*f_boom_4 + c_boom*f_boom_2 + cse478 + f_boom_0*s_boom;
  const double f_slew_2 = cse479;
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
  const double derived4 = p[151];
  const double derived0 = p[147];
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
  const double derived5 = p[152];
  const double derived2 = p[149];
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
  const double derived60 = p[207];
  const double slew_bristle_damping_Nmsprad = p[116];
  const double cse254 = (joint_slew_rate_radps*joint_slew_rate_radps);
  const double cse255 = std::sqrt(cse254 + (1.0/100000000.0));
  const double slew_coulomb_Nm = p[111];
  const double derived57 = p[204];
  const double derived58 = p[205];
  const double cse256 = derived58*std::exp(-cse254*derived57);
  const double cse257 = cse256 + slew_coulomb_Nm;
  const double slew_bristle_rad = x[62];
  const double slew_bristle_stiffness_Nmprad = p[115];
  const double cse258 = slew_bristle_rad*slew_bristle_stiffness_Nmprad;
  const double slew_bristle_rate = -cse255*cse258/cse257 + joint_slew_rate_radps;
  const double slew_viscous_Nmsprad = p[114];
  const double slew_friction = 4.0*cse257*slew_bristle_damping_Nmsprad*slew_bristle_rate/(cse255*slew_bristle_damping_Nmsprad + 4.0*cse256 + 4.0*slew_coulomb_Nm) + cse258 + joint_slew_rate_radps*slew_viscous_Nmsprad;
  const double derived59 = p[206];
  const double p_A_slew_Pa = x[48];
  const double p_B_slew_Pa = x[49];
  const double cse259 = p_A_slew_Pa - p_B_slew_Pa;
  const double slew_motor_torque_Nm = cse259*derived59;  // [N m] slew torque of the hydraulic motor through the gear
  const double slew_stop_damping_Nmsprad = p[104];
  const double slew_stop_stiffness_Nmprad = p[103];
  const double slew_min_rad = p[75];
  const double cse260 = -joint_slew_rad + slew_min_rad;
  const double cse261 = std::sqrt((cse260*cse260) + (1.0/1000000.0));
  const double slew_max_rad = p[76];
  const double cse262 = joint_slew_rad - slew_max_rad;
  const double cse263 = std::sqrt((cse262*cse262) + (1.0/1000000.0));
  const double slew_joint_torque_Nm = -joint_slew_rate_radps*slew_stop_damping_Nmsprad*((0.5)*cse260/cse261 + (0.5)*cse262/cse263 + 1.0) - slew_friction + slew_motor_torque_Nm + slew_stop_stiffness_Nmprad*((0.5)*cse261 - 0.5*cse263 + derived60 - joint_slew_rad);  // [N m] hydraulic, friction and end-stop torque
  const double derived23 = p[170];
  const double derived24 = p[171];
  const double derived25 = p[172];
  const double derived26 = p[173];
  const double boom_cyl_length_m = std::sqrt(-2.0*derived25*(c_boom*derived23 - derived24*s_boom) + derived26);  // [m] pin-to-pin length
  const double derived21 = p[168];
  const double boom_cyl_length_min_m = derived21;  // [m] pin-to-pin length, retracted
  const double boom_cyl_position_m = boom_cyl_length_m - boom_cyl_length_min_m;  // [m] piston position from fully retracted
  const double derived22 = p[169];
  const double boom_cyl_stroke_m = -boom_cyl_length_min_m + derived22;  // [m] stroke
  const double boom_lever_m = derived25*(c_boom*derived24 + derived23*s_boom)/boom_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double boom_cyl_velocity_mps = boom_lever_m*joint_boom_rate_radps;  // [m/s] piston velocity
  const double cse228 = (boom_cyl_velocity_mps*boom_cyl_velocity_mps);
  const double cse229 = std::sqrt(cse228 + (1.0/100000000.0));
  const double cyl_coulomb_N = p[105];
  const double derived55 = p[202];
  const double derived56 = p[203];
  const double cse230 = derived56*std::exp(-cse228*derived55);
  const double cse231 = cse230 + cyl_coulomb_N;
  const double boom_bristle_m = x[59];
  const double cyl_bristle_stiffness_npm = p[109];
  const double cse232 = boom_bristle_m*cyl_bristle_stiffness_npm;
  const double boom_bristle_rate = boom_cyl_velocity_mps - cse229*cse232/cse231;
  const double cyl_bristle_damping_nspm = p[110];
  const double cyl_viscous_nspm = p[108];
  const double cse233 = 4.0*cyl_coulomb_N;
  const double cse234 = 4.0*cyl_bristle_damping_nspm;
  const double boom_friction = boom_bristle_rate*cse231*cse234/(cse229*cyl_bristle_damping_nspm + 4.0*cse230 + cse233) + boom_cyl_velocity_mps*cyl_viscous_nspm + cse232;
  const double derived27 = p[174];
  const double boom_area_A_m2 = derived27;  // [m^2] piston-side area
  const double derived28 = p[175];
  const double boom_area_B_m2 = derived28;  // [m^2] rod-side area
  const double p_A_boom_Pa = x[51];
  const double p_B_boom_Pa = x[52];
  const double boom_piston_force_N = boom_area_A_m2*p_A_boom_Pa - boom_area_B_m2*p_B_boom_Pa;  // [N] p_A A_A - p_B A_B
  const double cylinder_stop_damping_nspm = p[102];
  const double cylinder_stop_stiffness_npm = p[101];
  const double cse235 = std::sqrt((boom_cyl_position_m*boom_cyl_position_m) + (1.0/1000000.0));
  const double cse236 = boom_cyl_position_m - boom_cyl_stroke_m;
  const double cse237 = std::sqrt((cse236*cse236) + (1.0/1000000.0));
  const double boom_joint_torque_Nm = boom_lever_m*(-boom_cyl_velocity_mps*cylinder_stop_damping_nspm*(-0.5*boom_cyl_position_m/cse235 + (0.5)*cse236/cse237 + 1.0) - boom_friction + boom_piston_force_N + cylinder_stop_stiffness_npm*(-boom_cyl_position_m + (0.5)*boom_cyl_stroke_m + (0.5)*cse235 - 0.5*cse237));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double derived31 = p[178];
  const double derived32 = p[179];
  const double derived33 = p[180];
  const double derived34 = p[181];
  const double arm_cyl_length_m = std::sqrt(-2.0*derived33*(c_arm*derived31 - derived32*s_arm) + derived34);  // [m] pin-to-pin length
  const double derived29 = p[176];
  const double arm_cyl_length_min_m = derived29;  // [m] pin-to-pin length, retracted
  const double arm_cyl_position_m = arm_cyl_length_m - arm_cyl_length_min_m;  // [m] piston position from fully retracted
  const double derived30 = p[177];
  const double arm_cyl_stroke_m = -arm_cyl_length_min_m + derived30;  // [m] stroke
  const double arm_lever_m = derived33*(c_arm*derived32 + derived31*s_arm)/arm_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double arm_cyl_velocity_mps = arm_lever_m*joint_arm_rate_radps;  // [m/s] piston velocity
  const double cse238 = (arm_cyl_velocity_mps*arm_cyl_velocity_mps);
  const double cse239 = std::sqrt(cse238 + (1.0/100000000.0));
  const double cse240 = derived56*std::exp(-cse238*derived55);
  const double cse241 = cse240 + cyl_coulomb_N;
  const double arm_bristle_m = x[60];
  const double cse242 = arm_bristle_m*cyl_bristle_stiffness_npm;
  const double arm_bristle_rate = arm_cyl_velocity_mps - cse239*cse242/cse241;
  const double arm_friction = arm_bristle_rate*cse234*cse241/(cse233 + cse239*cyl_bristle_damping_nspm + 4.0*cse240) + arm_cyl_velocity_mps*cyl_viscous_nspm + cse242;
  const double derived35 = p[182];
  const double arm_area_A_m2 = derived35;  // [m^2] piston-side area
  const double derived36 = p[183];
  const double arm_area_B_m2 = derived36;  // [m^2] rod-side area
  const double p_A_arm_Pa = x[54];
  const double p_B_arm_Pa = x[55];
  const double arm_piston_force_N = arm_area_A_m2*p_A_arm_Pa - arm_area_B_m2*p_B_arm_Pa;  // [N] p_A A_A - p_B A_B
  const double cse243 = std::sqrt((arm_cyl_position_m*arm_cyl_position_m) + (1.0/1000000.0));
  const double cse244 = arm_cyl_position_m - arm_cyl_stroke_m;
  const double cse245 = std::sqrt((cse244*cse244) + (1.0/1000000.0));
  const double arm_joint_torque_Nm = arm_lever_m*(-arm_cyl_velocity_mps*cylinder_stop_damping_nspm*(-0.5*arm_cyl_position_m/cse243 + (0.5)*cse244/cse245 + 1.0) - arm_friction + arm_piston_force_N + cylinder_stop_stiffness_npm*(-arm_cyl_position_m + (0.5)*arm_cyl_stroke_m + (0.5)*cse243 - 0.5*cse245));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double derived39 = p[186];
  const double derived40 = p[187];
  const double derived41 = p[188];
  const double derived42 = p[189];
  const double tool_cyl_length_m = std::sqrt(-2.0*derived41*(c_tool*derived39 - derived40*s_tool) + derived42);  // [m] pin-to-pin length
  const double derived37 = p[184];
  const double tool_cyl_length_min_m = derived37;  // [m] pin-to-pin length, retracted
  const double cse202 = -tool_cyl_length_min_m;
  const double tool_cyl_position_m = cse202 + tool_cyl_length_m;  // [m] piston position from fully retracted
  const double derived38 = p[185];
  const double tool_cyl_stroke_m = cse202 + derived38;  // [m] stroke
  const double tool_lever_m = derived41*(c_tool*derived40 + derived39*s_tool)/tool_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double tool_cyl_velocity_mps = joint_tool_rate_radps*tool_lever_m;  // [m/s] piston velocity
  const double cse246 = (tool_cyl_velocity_mps*tool_cyl_velocity_mps);
  const double cse247 = std::sqrt(cse246 + (1.0/100000000.0));
  const double cse248 = derived56*std::exp(-cse246*derived55);
  const double cse249 = cse248 + cyl_coulomb_N;
  const double tool_bristle_m = x[61];
  const double cse250 = cyl_bristle_stiffness_npm*tool_bristle_m;
  const double tool_bristle_rate = -cse247*cse250/cse249 + tool_cyl_velocity_mps;
  const double tool_friction = cse234*cse249*tool_bristle_rate/(cse233 + cse247*cyl_bristle_damping_nspm + 4.0*cse248) + cse250 + cyl_viscous_nspm*tool_cyl_velocity_mps;
  const double p_A_tool_Pa = x[57];
  const double p_B_tool_Pa = x[58];
  const double derived43 = p[190];
  const double tool_area_A_m2 = derived43;  // [m^2] piston-side area
  const double derived44 = p[191];
  const double tool_area_B_m2 = derived44;  // [m^2] rod-side area
  const double tool_piston_force_N = p_A_tool_Pa*tool_area_A_m2 - p_B_tool_Pa*tool_area_B_m2;  // [N] p_A A_A - p_B A_B
  const double cse251 = std::sqrt((tool_cyl_position_m*tool_cyl_position_m) + (1.0/1000000.0));
  const double cse252 = tool_cyl_position_m - tool_cyl_stroke_m;
  const double cse253 = std::sqrt((cse252*cse252) + (1.0/1000000.0));
  const double tool_joint_torque_Nm = tool_lever_m*(-cylinder_stop_damping_nspm*tool_cyl_velocity_mps*((0.5)*cse252/cse253 + 1.0 - 0.5*tool_cyl_position_m/cse251) + cylinder_stop_stiffness_npm*((0.5)*cse251 - 0.5*cse253 - tool_cyl_position_m + (0.5)*tool_cyl_stroke_m) - tool_friction + tool_piston_force_N);  // [N m] hydraulic, friction and end-stop torque on the joint
  const double cse573 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
  const double brake_bristle_fl_rad = x[32];
  const double derived19 = p[166];
  const double brake_bristle_rate_fl_radps = -brake_bristle_fl_rad*derived19*std::sqrt(cse90 + (1.0/10000000000.0)) + wheel_speed_fl_radps;  // [rad/s]
  const double brake_damping_time_s = p[47];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double brake_acting_torque_fl_Nm = derived19*(brake_bristle_fl_rad + brake_bristle_rate_fl_radps*brake_damping_time_s)*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));  // [N m] front left brake torque (against positive spin)
  const double derived94 = p[241];
  const double derived95 = p[242];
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
  const double derived96 = p[243];
  const double derived97 = p[244];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  const double derived98 = p[245];
  const double pump_motor_speed_cmd_radps = u[9];
  const double pump_motor_speed_radps = x[45];
  const double derived99 = p[246];
  const double oil_air_pressure_Pa = p[123];
  const double p_supply_Pa = x[46];
  const double derived52 = p[199];
  const double derived53 = p[200];
  const double derived54 = p[201];
  const double derived51 = p[198];
  const double cse203 = -p_supply_Pa;
  const double cse226 = cse203 + derived51;
  const double pump_flow_m3ps = derived54*pump_motor_speed_radps*((0.5)*std::sqrt((cse226*cse226)*derived52 + (1.0/10000.0)) - 0.5*std::sqrt(((cse226*derived53 - 1.0)*(cse226*derived53 - 1.0)) + (1.0/10000.0)) + 0.5);  // [m^3/s] pump delivery
  const double relief_conductance_m3psPa = p[132];
  const double relief_pressure_Pa = p[131];
  const double cse227 = (0.5)*p_supply_Pa;
  const double relief_flow_m3ps = relief_conductance_m3psPa*(cse227 - 0.5*relief_pressure_Pa + (0.5)*std::sqrt(((p_supply_Pa - relief_pressure_Pa)*(p_supply_Pa - relief_pressure_Pa)) + 1000000.0));  // [m^3/s] relief valve flow
  const double derived46 = p[193];
  const double derived47 = p[194];
  const double valve_overlap = p[143];
  const double valve_slew = x[47];
  const double cse204 = (0.5)*valve_slew;
  const double cse205 = derived47*(cse204 + derived46 + (0.5)*std::sqrt(((-valve_overlap + valve_slew)*(-valve_overlap + valve_slew)) + (1.0/100000000.0)));
  const double cse206 = cse205*root4_inv[0]*(-cse203 - p_A_slew_Pa);
  const double cse208 = derived47*(-cse204 + derived46 + (0.5)*std::sqrt(((-valve_overlap - valve_slew)*(-valve_overlap - valve_slew)) + (1.0/100000000.0)));
  const double cse209 = cse208*root4_inv[2]*(-cse203 - p_B_slew_Pa);
  const double derived48 = p[195];
  const double valve_boom = x[50];
  const double cse210 = (0.5)*valve_boom;
  const double cse211 = -valve_overlap;
  const double cse212 = derived48*(cse210 + derived46 + (0.5)*std::sqrt(((cse211 + valve_boom)*(cse211 + valve_boom)) + (1.0/100000000.0)));
  const double cse213 = cse212*root4_inv[4]*(-cse203 - p_A_boom_Pa);
  const double cse214 = derived48*(-cse210 + derived46 + (0.5)*std::sqrt(((-valve_boom - valve_overlap)*(-valve_boom - valve_overlap)) + (1.0/100000000.0)));
  const double cse215 = cse214*root4_inv[6]*(-cse203 - p_B_boom_Pa);
  const double derived49 = p[196];
  const double valve_arm = x[53];
  const double cse216 = (0.5)*valve_arm;
  const double cse217 = derived49*(cse216 + derived46 + (0.5)*std::sqrt(((cse211 + valve_arm)*(cse211 + valve_arm)) + (1.0/100000000.0)));
  const double cse218 = cse217*root4_inv[8]*(-cse203 - p_A_arm_Pa);
  const double cse219 = derived49*(-cse216 + derived46 + (0.5)*std::sqrt(((-valve_arm - valve_overlap)*(-valve_arm - valve_overlap)) + (1.0/100000000.0)));
  const double cse220 = cse219*root4_inv[10]*(-cse203 - p_B_arm_Pa);
  const double derived50 = p[197];
  const double valve_tool = x[56];
  const double cse221 = (0.5)*valve_tool;
  const double cse222 = derived50*(cse221 + derived46 + (0.5)*std::sqrt(((-valve_overlap + valve_tool)*(-valve_overlap + valve_tool)) + (1.0/100000000.0)));
  const double cse223 = cse222*root4_inv[12]*(-cse203 - p_A_tool_Pa);
  const double cse224 = derived50*(-cse221 + derived46 + (0.5)*std::sqrt(((-valve_overlap - valve_tool)*(-valve_overlap - valve_tool)) + (1.0/100000000.0)));
  const double cse225 = cse224*root4_inv[14]*(-cse203 - p_B_tool_Pa);
  const double supply_draw_m3ps = cse206 + cse209 + cse213 + cse215 + cse218 + cse220 + cse223 + cse225;  // [m^3/s] flow into the valves from the supply
  const double supply_leakage_m3psPa = p[130];
  const double cse574 = cse227 + (0.5)*std::sqrt((p_supply_Pa*p_supply_Pa) + 1000000.0);
  const double derived100 = p[247];
  const double valve_cmd_slew = u[10];
  const double tank_pressure_Pa = p[124];
  const double cse207 = -tank_pressure_Pa;
  const double Q_A_slew_m3ps = cse206 - cse208*root4_inv[1]*(cse207 + p_A_slew_Pa);  // [m^3/s] slew: flow into chamber A
  const double cylinder_external_leakage_m3psPa = p[146];
  const double derived102 = p[249];
  const double cse575 = (0.5)*p_A_slew_Pa + (0.5)*std::sqrt((p_A_slew_Pa*p_A_slew_Pa) + 1000000.0);
  const double cylinder_internal_leakage_m3psPa = p[145];
  const double derived101 = p[248];
  const double cse576 = cse259*cylinder_internal_leakage_m3psPa + derived101*joint_slew_rate_radps;
  const double Q_B_slew_m3ps = -cse205*root4_inv[3]*(cse207 + p_B_slew_Pa) + cse209;  // [m^3/s] slew: flow into chamber B
  const double cse577 = (0.5)*p_B_slew_Pa + (0.5)*std::sqrt((p_B_slew_Pa*p_B_slew_Pa) + 1000000.0);
  const double valve_cmd_boom = u[11];
  const double Q_A_boom_m3ps = cse213 - cse214*root4_inv[5]*(cse207 + p_A_boom_Pa);  // [m^3/s] boom: flow into chamber A
  const double chamber_dead_volume_m3 = p[144];
  const double oil_bulk_modulus_Pa = p[122];
  const double cse578 = (0.5)*p_A_boom_Pa + (0.5)*std::sqrt((p_A_boom_Pa*p_A_boom_Pa) + 1000000.0);
  const double cse579 = cylinder_internal_leakage_m3psPa*(p_A_boom_Pa - p_B_boom_Pa);
  const double Q_B_boom_m3ps = -cse212*root4_inv[7]*(cse207 + p_B_boom_Pa) + cse215;  // [m^3/s] boom: flow into chamber B
  const double cse580 = (0.5)*p_B_boom_Pa + (0.5)*std::sqrt((p_B_boom_Pa*p_B_boom_Pa) + 1000000.0);
  const double valve_cmd_arm = u[12];
  const double Q_A_arm_m3ps = cse218 - cse219*root4_inv[9]*(cse207 + p_A_arm_Pa);  // [m^3/s] arm: flow into chamber A
  const double cse581 = (0.5)*p_A_arm_Pa + (0.5)*std::sqrt((p_A_arm_Pa*p_A_arm_Pa) + 1000000.0);
  const double cse582 = cylinder_internal_leakage_m3psPa*(p_A_arm_Pa - p_B_arm_Pa);
  const double Q_B_arm_m3ps = -cse217*root4_inv[11]*(cse207 + p_B_arm_Pa) + cse220;  // [m^3/s] arm: flow into chamber B
  const double cse583 = (0.5)*p_B_arm_Pa + (0.5)*std::sqrt((p_B_arm_Pa*p_B_arm_Pa) + 1000000.0);
  const double valve_cmd_tool = u[13];
  const double Q_A_tool_m3ps = cse223 - cse224*root4_inv[13]*(cse207 + p_A_tool_Pa);  // [m^3/s] tool: flow into chamber A
  const double cse584 = (0.5)*p_A_tool_Pa + (0.5)*std::sqrt((p_A_tool_Pa*p_A_tool_Pa) + 1000000.0);
  const double cse585 = cylinder_internal_leakage_m3psPa*(p_A_tool_Pa - p_B_tool_Pa);
  const double Q_B_tool_m3ps = -cse222*root4_inv[15]*(cse207 + p_B_tool_Pa) + cse225;  // [m^3/s] tool: flow into chamber B
  const double cse586 = (0.5)*p_B_tool_Pa + (0.5)*std::sqrt((p_B_tool_Pa*p_B_tool_Pa) + 1000000.0);
  // LDL^T solve of the 14 x 14 mass matrix, leaves first (no fill-in outside the tree's ancestors)
  double mm0_0 = Ic_front_axle_slider_in_parent_00 + Ic_rear_axle_slider_in_parent_00 + Ic_slew_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ic_front_axle_slider_in_parent_01 + Ic_rear_axle_slider_in_parent_01 + Ic_slew_in_parent_01;
  double mm1_1 = Ic_front_axle_slider_in_parent_11 + Ic_rear_axle_slider_in_parent_11 + Ic_slew_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ic_front_axle_slider_in_parent_02 + Ic_rear_axle_slider_in_parent_02 + Ic_slew_in_parent_02;
  double mm2_1 = Ic_front_axle_slider_in_parent_12 + Ic_rear_axle_slider_in_parent_12 + Ic_slew_in_parent_12;
  double mm2_2 = Ic_front_axle_slider_in_parent_22 + Ic_rear_axle_slider_in_parent_22 + Ic_slew_in_parent_22 + chassis_izz_kgm2;
  double mm3_0 = Ic_slew_in_parent_03;
  double mm3_1 = Ic_front_axle_slider_in_parent_13 + Ic_rear_axle_slider_in_parent_13 + Ic_slew_in_parent_13;
  double mm3_2 = Ic_front_axle_in_parent_23 + Ic_rear_axle_in_parent_23 + Ic_slew_in_parent_23;
  double mm3_3 = Ic_slew_in_parent_33 + derived86;
  double mm4_0 = Ic_front_axle_slider_in_parent_04 + Ic_rear_axle_slider_in_parent_04 + Ic_slew_in_parent_04;
  double mm4_1 = Ic_slew_in_parent_14;
  double mm4_2 = Ic_front_axle_slider_in_parent_24 + Ic_rear_axle_slider_in_parent_24 + Ic_slew_in_parent_24;
  double mm4_3 = Ic_slew_in_parent_34;
  double mm4_4 = Ic_slew_in_parent_44 + cse545;
  double mm5_0 = Ic_front_axle_in_parent_05 + Ic_rear_axle_in_parent_05 + Ic_slew_in_parent_05;
  double mm5_1 = Ic_front_axle_slider_in_parent_15 + Ic_rear_axle_slider_in_parent_15 + Ic_slew_in_parent_15;
  double mm5_5 = Ic_slew_in_parent_55 + cse545;
  double mm6_0 = Ic_front_axle_in_parent_05;
  double mm6_1 = cse380;
  double mm6_5 = Ic_front_axle_in_parent_44;
  double mm6_6 = Ic_front_axle_in_parent_44;
  double mm7_0 = cse368 + cse370*cse57;
  double mm7_1 = -cse546*s_front_axle_roll;
  double mm7_2 = c_front_axle_roll*cse546;
  double mm7_4 = cse370;
  double mm7_5 = cse371;
  double mm7_6 = cse371;
  double mm7_7 = cse368;
  double mm8_0 = Ic_rear_axle_in_parent_05;
  double mm8_1 = cse366;
  double mm8_5 = Ic_rear_axle_in_parent_44;
  double mm8_8 = Ic_rear_axle_in_parent_44;
  double mm9_0 = cse356 + cse358*cse59;
  double mm9_1 = cse355*derived88*s_rear_axle_roll;
  double mm9_2 = c_rear_axle_roll*cse355*derived89;
  double mm9_4 = cse358;
  double mm9_5 = cse359;
  double mm9_8 = cse359;
  double mm9_9 = cse356;
  double mm10_0 = cse339;
  double mm10_1 = cse347;
  double mm10_2 = cse350;
  double mm10_3 = -cse346;
  double mm10_4 = cse338;
  double mm10_10 = cse349;
  double mm11_0 = cse548*slew_bearing_y_m - cse550*slew_bearing_z_m - cse551*s_slew;
  double mm11_1 = c_slew*cse551 - cse548*slew_bearing_x_m + cse552*slew_bearing_z_m;
  double mm11_2 = cse268*cse549;
  double mm11_3 = cse552;
  double mm11_4 = cse550;
  double mm11_5 = cse548;
  double mm11_11 = cse318;
  double mm12_0 = cse556*slew_bearing_y_m - cse558*slew_bearing_z_m - cse560*s_slew;
  double mm12_1 = c_slew*cse560 - cse556*slew_bearing_x_m + cse561*slew_bearing_z_m;
  double mm12_2 = cse268*cse557;
  double mm12_3 = cse561;
  double mm12_4 = cse558;
  double mm12_5 = cse556;
  double mm12_11 = -cse302 + cse559 + cse562;
  double mm12_12 = cse562;
  double mm13_0 = cse565*slew_bearing_y_m - cse567*slew_bearing_z_m - cse570*s_slew;
  double mm13_1 = c_slew*cse570 - cse565*slew_bearing_x_m + cse571*slew_bearing_z_m;
  double mm13_2 = cse268*cse566;
  double mm13_3 = cse571;
  double mm13_4 = cse567;
  double mm13_5 = cse565;
  double mm13_11 = cse282 - cse568 + cse569;
  double mm13_12 = cse282;
  double mm13_13 = derived61;
  double acc0 = -c_slew*f_slew_0 + c_slew*f_slew_4*slew_bearing_z_m + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse57*f_front_axle_slider_4 - cse59*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0 + f_slew_1*s_slew + f_slew_3*s_slew*slew_bearing_z_m - f_slew_5*slew_bearing_y_m;
  double acc1 = -c_slew*f_slew_1 - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse56*f_front_axle_3 - cse572*slew_bearing_z_m - cse58*f_rear_axle_3 - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1 - f_slew_0*s_slew + f_slew_4*s_slew*slew_bearing_z_m + f_slew_5*slew_bearing_x_m;
  double acc2 = chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - cse268*f_slew_3 - cse269*f_slew_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2 - f_slew_2;
  double acc3 = -chassis_mass_kg*cse400 + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*vz_B_mps*wy_B_radps - cse572 - f_front_axle_3 - f_rear_axle_3 + f_slew_4*s_slew;
  double acc4 = -c_slew*f_slew_4 - chassis_mass_kg*cse385 - chassis_mass_kg*vx_B_mps*wz_B_radps + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4 - f_slew_3*s_slew;
  double acc5 = -chassis_mass_kg*cse387 + chassis_mass_kg*vx_B_mps*wy_B_radps - chassis_mass_kg*vy_B_mps*wx_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5 - f_slew_5;
  double acc6 = -cse537 - front_spring_left_N - front_spring_right_N;
  double acc7 = -cse12*front_spring_left_N + cse12*front_spring_right_N + cse523;
  double acc8 = -cse510 - rear_spring_left_N - rear_spring_right_N;
  double acc9 = -cse31*rear_spring_left_N + cse31*rear_spring_right_N + cse496;
  double acc10 = -cse479 + slew_joint_torque_Nm;
  double acc11 = boom_joint_torque_Nm - cse462;
  double acc12 = arm_joint_torque_Nm - cse446;
  double acc13 = cse428 + tool_joint_torque_Nm;
  const double inv_d13 = 1.0 / mm13_13;
  const double l12_13 = mm13_12 * inv_d13;
  const double l11_13 = mm13_11 * inv_d13;
  const double l5_13 = mm13_5 * inv_d13;
  const double l4_13 = mm13_4 * inv_d13;
  const double l3_13 = mm13_3 * inv_d13;
  const double l2_13 = mm13_2 * inv_d13;
  const double l1_13 = mm13_1 * inv_d13;
  const double l0_13 = mm13_0 * inv_d13;
  mm12_12 -= l12_13 * mm13_12;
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
  mm4_3 -= l3_13 * mm13_4;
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
  mm4_1 -= l1_13 * mm13_4;
  mm3_1 -= l1_13 * mm13_3;
  mm2_1 -= l1_13 * mm13_2;
  mm1_1 -= l1_13 * mm13_1;
  mm12_0 -= l0_13 * mm13_12;
  mm11_0 -= l0_13 * mm13_11;
  mm5_0 -= l0_13 * mm13_5;
  mm4_0 -= l0_13 * mm13_4;
  mm3_0 -= l0_13 * mm13_3;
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
  mm11_11 -= l11_12 * mm12_11;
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
  mm5_5 -= l5_11 * mm11_5;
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
  mm4_4 -= l4_10 * mm10_4;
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
  mm8_8 -= l8_9 * mm9_8;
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
  const double l3_5 = mm5_3 * inv_d5;
  const double l2_5 = mm5_2 * inv_d5;
  const double l1_5 = mm5_1 * inv_d5;
  const double l0_5 = mm5_0 * inv_d5;
  mm4_4 -= l4_5 * mm5_4;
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
  mm3_3 -= l3_4 * mm4_3;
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
  mm2_2 -= l2_3 * mm3_2;
  mm2_1 -= l1_3 * mm3_2;
  mm1_1 -= l1_3 * mm3_1;
  mm2_0 -= l0_3 * mm3_2;
  mm1_0 -= l0_3 * mm3_1;
  mm0_0 -= l0_3 * mm3_0;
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
  acc2 -= l1_2 * acc1;
  acc2 -= l0_2 * acc0;
  acc3 -= l2_3 * acc2;
  acc3 -= l1_3 * acc1;
  acc3 -= l0_3 * acc0;
  acc4 -= l3_4 * acc3;
  acc4 -= l2_4 * acc2;
  acc4 -= l1_4 * acc1;
  acc4 -= l0_4 * acc0;
  acc5 -= l4_5 * acc4;
  acc5 -= l3_5 * acc3;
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
  acc10 -= l4_10 * acc4;
  acc10 -= l3_10 * acc3;
  acc10 -= l2_10 * acc2;
  acc10 -= l1_10 * acc1;
  acc10 -= l0_10 * acc0;
  acc11 -= l5_11 * acc5;
  acc11 -= l4_11 * acc4;
  acc11 -= l3_11 * acc3;
  acc11 -= l2_11 * acc2;
  acc11 -= l1_11 * acc1;
  acc11 -= l0_11 * acc0;
  acc12 -= l11_12 * acc11;
  acc12 -= l5_12 * acc5;
  acc12 -= l4_12 * acc4;
  acc12 -= l3_12 * acc3;
  acc12 -= l2_12 * acc2;
  acc12 -= l1_12 * acc1;
  acc12 -= l0_12 * acc0;
  acc13 -= l12_13 * acc12;
  acc13 -= l11_13 * acc11;
  acc13 -= l5_13 * acc5;
  acc13 -= l4_13 * acc4;
  acc13 -= l3_13 * acc3;
  acc13 -= l2_13 * acc2;
  acc13 -= l1_13 * acc1;
  acc13 -= l0_13 * acc0;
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
  dx[0] = cse45*vx_B_mps + cse47*vy_B_mps + cse50*vz_B_mps;  // d/dt x_W_m
  dx[1] = cse51*vx_B_mps + cse52*vy_B_mps + cse53*vz_B_mps;  // d/dt y_W_m
  dx[2] = cse54*vy_B_mps + cse55*vz_B_mps - s_pitch*vx_B_mps;  // d/dt z_W_m
  dx[3] = cse573;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse573*s_pitch + wx_B_radps;  // d/dt roll_rad
  dx[12] = front_axle_heave_rate_mps;  // d/dt front_axle_heave_m
  dx[13] = front_axle_roll_rate_radps;  // d/dt front_axle_roll_rad
  dx[16] = rear_axle_heave_rate_mps;  // d/dt rear_axle_heave_m
  dx[17] = rear_axle_roll_rate_radps;  // d/dt rear_axle_roll_rad
  dx[20] = derived95*(-Fx_fl_N*tire_rolling_radius_m - Fz_fl_N*derived94*wheel_speed_fl_radps/std::sqrt(cse90 + (1.0/100.0)) - brake_acting_torque_fl_Nm + drive_torque_fl_Nm);  // d/dt wheel_speed_fl_radps
  dx[21] = derived95*(-Fx_fr_N*tire_rolling_radius_m - Fz_fr_N*derived94*wheel_speed_fr_radps/std::sqrt(cse121 + (1.0/100.0)) - brake_acting_torque_fr_Nm + drive_torque_fr_Nm);  // d/dt wheel_speed_fr_radps
  dx[22] = derived95*(-Fx_rl_N*tire_rolling_radius_m - Fz_rl_N*derived94*wheel_speed_rl_radps/std::sqrt(cse162 + (1.0/100.0)) - brake_acting_torque_rl_Nm + drive_torque_rl_Nm);  // d/dt wheel_speed_rl_radps
  dx[23] = derived95*(-Fx_rr_N*tire_rolling_radius_m - Fz_rr_N*derived94*wheel_speed_rr_radps/std::sqrt(cse189 + (1.0/100.0)) - brake_acting_torque_rr_Nm + drive_torque_rr_Nm);  // d/dt wheel_speed_rr_radps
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
  dx[36] = derived97*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived96*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
  dx[37] = joint_slew_rate_radps;  // d/dt joint_slew_rad
  dx[38] = joint_boom_rate_radps;  // d/dt joint_boom_rad
  dx[39] = joint_arm_rate_radps;  // d/dt joint_arm_rad
  dx[40] = joint_tool_rate_radps;  // d/dt joint_tool_rad
  dx[45] = derived98*(pump_motor_speed_cmd_radps - pump_motor_speed_radps);  // d/dt pump_motor_speed_radps
  dx[46] = cse574*derived99*(-p_supply_Pa*supply_leakage_m3psPa + pump_flow_m3ps - relief_flow_m3ps - supply_draw_m3ps)/(cse574 + oil_air_pressure_Pa);  // d/dt p_supply_Pa
  dx[47] = derived100*(-valve_slew + std::max(-1.0, std::min(1.0, valve_cmd_slew)));  // d/dt valve_slew
  dx[48] = cse575*derived102*(Q_A_slew_m3ps - cse576 - cylinder_external_leakage_m3psPa*p_A_slew_Pa)/(cse575 + oil_air_pressure_Pa);  // d/dt p_A_slew_Pa
  dx[49] = cse577*derived102*(Q_B_slew_m3ps + cse576 - cylinder_external_leakage_m3psPa*p_B_slew_Pa)/(cse577 + oil_air_pressure_Pa);  // d/dt p_B_slew_Pa
  dx[50] = derived100*(-valve_boom + std::max(-1.0, std::min(1.0, valve_cmd_boom)));  // d/dt valve_boom
  dx[51] = cse578*oil_bulk_modulus_Pa*(Q_A_boom_m3ps - boom_area_A_m2*boom_cyl_velocity_mps - cse579 - cylinder_external_leakage_m3psPa*p_A_boom_Pa)/((cse578 + oil_air_pressure_Pa)*(boom_area_A_m2*boom_cyl_position_m + chamber_dead_volume_m3));  // d/dt p_A_boom_Pa
  dx[52] = cse580*oil_bulk_modulus_Pa*(Q_B_boom_m3ps + boom_area_B_m2*boom_cyl_velocity_mps + cse579 - cylinder_external_leakage_m3psPa*p_B_boom_Pa)/((cse580 + oil_air_pressure_Pa)*(-boom_area_B_m2*cse236 + chamber_dead_volume_m3));  // d/dt p_B_boom_Pa
  dx[53] = derived100*(-valve_arm + std::max(-1.0, std::min(1.0, valve_cmd_arm)));  // d/dt valve_arm
  dx[54] = cse581*oil_bulk_modulus_Pa*(Q_A_arm_m3ps - arm_area_A_m2*arm_cyl_velocity_mps - cse582 - cylinder_external_leakage_m3psPa*p_A_arm_Pa)/((cse581 + oil_air_pressure_Pa)*(arm_area_A_m2*arm_cyl_position_m + chamber_dead_volume_m3));  // d/dt p_A_arm_Pa
  dx[55] = cse583*oil_bulk_modulus_Pa*(Q_B_arm_m3ps + arm_area_B_m2*arm_cyl_velocity_mps + cse582 - cylinder_external_leakage_m3psPa*p_B_arm_Pa)/((cse583 + oil_air_pressure_Pa)*(-arm_area_B_m2*cse244 + chamber_dead_volume_m3));  // d/dt p_B_arm_Pa
  dx[56] = derived100*(-valve_tool + std::max(-1.0, std::min(1.0, valve_cmd_tool)));  // d/dt valve_tool
  dx[57] = cse584*oil_bulk_modulus_Pa*(Q_A_tool_m3ps - cse585 - cylinder_external_leakage_m3psPa*p_A_tool_Pa - tool_area_A_m2*tool_cyl_velocity_mps)/((chamber_dead_volume_m3 + tool_area_A_m2*tool_cyl_position_m)*(cse584 + oil_air_pressure_Pa));  // d/dt p_A_tool_Pa
  dx[58] = cse586*oil_bulk_modulus_Pa*(Q_B_tool_m3ps + cse585 - cylinder_external_leakage_m3psPa*p_B_tool_Pa + tool_area_B_m2*tool_cyl_velocity_mps)/((chamber_dead_volume_m3 - cse252*tool_area_B_m2)*(cse586 + oil_air_pressure_Pa));  // d/dt p_B_tool_Pa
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
  // (b)^(-1/4) of the 16 valve edges' orifice laws, four at a time (vmsim_model.h)
  alignas(32) const double root4_arg[16] = {p[192] + ((x[46] - x[48])*(x[46] - x[48])), p[192] + ((-p[124] + x[48])*(-p[124] + x[48])), p[192] + ((x[46] - x[49])*(x[46] - x[49])), p[192] + ((-p[124] + x[49])*(-p[124] + x[49])), p[192] + ((x[46] - x[51])*(x[46] - x[51])), p[192] + ((-p[124] + x[51])*(-p[124] + x[51])), p[192] + ((x[46] - x[52])*(x[46] - x[52])), p[192] + ((-p[124] + x[52])*(-p[124] + x[52])), p[192] + ((x[46] - x[54])*(x[46] - x[54])), p[192] + ((-p[124] + x[54])*(-p[124] + x[54])), p[192] + ((x[46] - x[55])*(x[46] - x[55])), p[192] + ((-p[124] + x[55])*(-p[124] + x[55])), p[192] + ((x[46] - x[57])*(x[46] - x[57])), p[192] + ((-p[124] + x[57])*(-p[124] + x[57])), p[192] + ((x[46] - x[58])*(x[46] - x[58])), p[192] + ((-p[124] + x[58])*(-p[124] + x[58]))};
  alignas(32) double root4_inv[16];
  detail::inv_root4<16>(root4_arg, root4_inv);
  // sines and cosines of the 9 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[4], x[3], x[5], x[13], x[17], x[38], x[39], x[40], x[37], 0.0, 0.0, 0.0};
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
  const double cse67 = c_pitch*c_yaw;
  const double s_pitch = trig_sin[0];
  const double s_roll = trig_sin[2];
  const double c_roll = trig_cos[2];
  const double s_yaw = trig_sin[1];
  const double cse68 = c_roll*s_yaw;
  const double cse69 = -c_yaw*s_pitch*s_roll + cse68;
  const double cse70 = -cse69;
  const double cse71 = s_roll*s_yaw;
  const double cse72 = c_roll*c_yaw;
  const double cse73 = cse71 + cse72*s_pitch;
  const double cse74 = c_pitch*s_yaw;
  const double cse75 = cse71*s_pitch + cse72;
  const double cse76 = -c_yaw*s_roll + cse68*s_pitch;
  const double cse77 = c_pitch*s_roll;
  const double cse78 = c_pitch*c_roll;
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
  const double derived4 = p[151];
  const double derived0 = p[147];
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
  const double derived5 = p[152];
  const double derived2 = p[149];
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
  const double R_W_front_axle_slider_21 = cse77;
  const double R_W_front_axle_slider_22 = cse78;
  const double R_W_front_axle_22 = -R_W_front_axle_slider_21*s_front_axle_roll + R_W_front_axle_slider_22*c_front_axle_roll;
  const double cog_to_front_axle_m = p[8];
  const double derived7 = p[154];
  const double cse80 = cse26 + derived7;
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse80*wx_B_radps + vy_B_mps;
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double track_front_m = p[17];
  const double cse83 = (0.5)*track_front_m;
  const double cse90 = cse83*v_front_axle_0;
  const double R_W_front_axle_21 = R_W_front_axle_slider_21*c_front_axle_roll + R_W_front_axle_slider_22*s_front_axle_roll;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double derived13 = p[160];
  const double derived12 = p[159];
  const double derived1 = p[148];
  const double front_tire_static_N = derived1;  // [N] static load of one tire
  const double cse85 = derived12*front_tire_static_N;
  const double cse86 = cse85 - derived13;
  const double cse87 = -cse86;
  const double cse91 = cse87*v_front_axle_0;
  const double cse92 = R_W_front_axle_21*(-cse91 + v_front_axle_4);
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double cse93 = cse83*v_front_axle_2;
  const double derived6 = p[153];
  const double cse79 = derived6 + front_axle_heave_m;
  const double v_front_axle_slider_3 = cse79*wy_B_radps + vx_B_mps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse94 = cse87*v_front_axle_1;
  const double cse95 = cse94 + v_front_axle_slider_3;
  const double wheel_height_rate_fl_mps = R_W_front_axle_22*(cse90 + v_front_axle_5) + cse92 - s_pitch*(-cse93 + cse95);  // [m/s]
  const double cse96 = tire_vertical_damping_nspm*wheel_height_rate_fl_mps;
  const double tire_radius_m = p[30];
  const double cse84 = R_W_front_axle_21*cse83;
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse78*cse79 + z_W_m;
  const double cse88 = R_W_front_axle_22*cse87 + p_W_front_axle_slider_2;
  const double cse89 = cse84 + cse88;
  const double wheel_height_fl_m = cse89;  // [m] front left wheel centre above the road
  const double cse97 = tire_radius_m - wheel_height_fl_m;
  const double cse98 = cse97*tire_vertical_stiffness_npm;
  const double Fz_fl_N = -0.5*cse96 + (0.5)*cse98 + (0.5)*std::sqrt(((-cse96 + cse97*tire_vertical_stiffness_npm)*(-cse96 + cse97*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front left wheel load (lift-off at 0)
  const double derived15 = p[162];
  const double R_W_front_axle_slider_11 = cse75;
  const double R_W_front_axle_slider_12 = cse76;
  const double R_W_front_axle_11 = R_W_front_axle_slider_11*c_front_axle_roll + R_W_front_axle_slider_12*s_front_axle_roll;
  const double R_W_front_axle_12 = -R_W_front_axle_slider_11*s_front_axle_roll + R_W_front_axle_slider_12*c_front_axle_roll;
  const double R_W_front_axle_slider_10 = cse74;
  const double cse103 = s_pitch*wheel_height_fl_m;
  const double cse104 = -R_W_front_axle_21*wheel_height_fl_m + cse83;
  const double cse105 = -cse103*v_front_axle_1 + cse104*v_front_axle_0 + v_front_axle_5;
  const double cse106 = -R_W_front_axle_22*wheel_height_fl_m - cse86;
  const double cse107 = cse103*v_front_axle_2 - cse106*v_front_axle_0 + v_front_axle_4;
  const double cse108 = -cse104*v_front_axle_2 + cse106*v_front_axle_1 + v_front_axle_slider_3;
  const double cse109 = R_W_front_axle_11*cse107 + R_W_front_axle_12*cse105 + R_W_front_axle_slider_10*cse108;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
  const double cse65 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse66 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse66/(-cse65 + wheelbase_m);
  const double cse99 = (1.0/std::sqrt((tan_steer_fl*tan_steer_fl) + 1.0));
  const double cse100 = cse99*tan_steer_fl;
  const double cse101 = cse100*cse75 + cse74*cse99;
  const double cse102 = cse100*cse70 + cse67*cse99;
  const double heading_norm_fl = std::sqrt((cse101*cse101) + (cse102*cse102));
  const double cse110 = (1.0/heading_norm_fl);
  const double cse111 = cse101*cse110;
  const double R_W_front_axle_slider_01 = cse70;
  const double R_W_front_axle_slider_02 = cse73;
  const double R_W_front_axle_01 = R_W_front_axle_slider_01*c_front_axle_roll + R_W_front_axle_slider_02*s_front_axle_roll;
  const double R_W_front_axle_02 = -R_W_front_axle_slider_01*s_front_axle_roll + R_W_front_axle_slider_02*c_front_axle_roll;
  const double R_W_front_axle_slider_00 = cse67;
  const double cse112 = R_W_front_axle_01*cse107 + R_W_front_axle_02*cse105 + R_W_front_axle_slider_00*cse108;
  const double cse113 = cse102*cse110;
  const double contact_vx_fl_mps = cse109*cse111 + cse112*cse113;  // [m/s] contact point speed along the wheel
  const double cse114 = (contact_vx_fl_mps*contact_vx_fl_mps);
  const double derived14 = p[161];
  const double wheel_speed_fl_radps = x[20];
  const double cse115 = (wheel_speed_fl_radps*wheel_speed_fl_radps);
  const double cse116 = cse115*derived14;
  const double slip_speed_fl_mps = std::sqrt((0.5)*cse114 + (0.5)*cse116 + derived15 + (0.5)*std::sqrt(((cse114 - cse116)*(cse114 - cse116)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double tire_rolling_radius_m = p[31];
  const double cse118 = contact_vx_fl_mps - tire_rolling_radius_m*wheel_speed_fl_radps;
  const double tire_defl_x_fl_m = x[24];
  const double tire_long_stiffness_npm = p[34];
  const double cse120 = tire_defl_x_fl_m*tire_long_stiffness_npm;
  const double tire_slip_stiffness_per_load = p[40];
  const double derived16 = p[163];
  const double derived17 = p[164];
  const double cse117 = (1.0/slip_speed_fl_mps);
  const double slip_x_fl = -cse117*cse118;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fl_mps = cse109*cse113 - cse111*cse112;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fl = -contact_vy_fl_mps*cse117;  // [1] lateral slip (~ -tan alpha)
  const double tire_friction_coefficient = p[42];
  const double cse119 = (Fz_fl_N*Fz_fl_N);
  const double friction_factor_fl = (1.0/std::sqrt(1.0 + (cse119*derived16*(slip_x_fl*slip_x_fl) + cse119*derived17*(slip_y_fl*slip_y_fl) + 1.0)/((Fz_fl_N*tire_friction_coefficient + 1.0)*(Fz_fl_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse121 = Fz_fl_N*friction_factor_fl;
  const double cse122 = cse121*tire_slip_stiffness_per_load;
  const double tire_long_damping_nspm = p[36];
  const double derived18 = p[165];
  const double tire_standstill_damping_nspm = p[38];
  const double cse123 = tire_standstill_damping_nspm/(derived18*((contact_vy_fl_mps*contact_vy_fl_mps) + cse114) + 1.0);
  const double cse124 = cse123 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fl_mps = (-cse118*cse122 - cse120*slip_speed_fl_mps)/(cse122 + cse124*slip_speed_fl_mps);  // [m/s]
  const double Fx_fl_N = cse120 + cse124*tire_defl_rate_x_fl_mps;  // [N] front left tire force along the wheel heading
  const double tire_defl_y_fl_m = x[28];
  const double tire_lat_stiffness_npm = p[35];
  const double cse125 = tire_defl_y_fl_m*tire_lat_stiffness_npm;
  const double tire_cornering_stiffness_per_load = p[41];
  const double cse126 = cse121*tire_cornering_stiffness_per_load;
  const double tire_lat_damping_nspm = p[37];
  const double cse127 = cse123 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fl_mps = (-contact_vy_fl_mps*cse126 - cse125*slip_speed_fl_mps)/(cse126 + cse127*slip_speed_fl_mps);  // [m/s]
  const double Fy_fl_N = cse125 + cse127*tire_defl_rate_y_fl_mps;  // [N] front left tire force to the wheel's left
  const double cse606 = R_W_front_axle_01*cse83;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse67 + cse73*cse79 + x_W_m;
  const double cse607 = R_W_front_axle_02*cse87 + p_W_front_axle_slider_0;
  const double cse608 = R_W_front_axle_11*cse83;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse74 + cse76*cse79 + y_W_m;
  const double cse609 = R_W_front_axle_12*cse87 + p_W_front_axle_slider_1;
  const double cse401 = cse87*s_front_axle_roll;
  const double cse610 = c_front_axle_roll*cse83;
  const double cse611 = cse83*s_front_axle_roll;
  const double cse400 = c_front_axle_roll*cse87;
  const double cse612 = cse400 + cse79;
  const double wheel_height_rate_fr_mps = R_W_front_axle_22*(-cse90 + v_front_axle_5) + cse92 - s_pitch*(cse93 + cse95);  // [m/s]
  const double cse130 = tire_vertical_damping_nspm*wheel_height_rate_fr_mps;
  const double cse129 = -cse84 + cse88;
  const double wheel_height_fr_m = cse129;  // [m] front right wheel centre above the road
  const double cse131 = tire_radius_m - wheel_height_fr_m;
  const double cse132 = cse131*tire_vertical_stiffness_npm;
  const double Fz_fr_N = -0.5*cse130 + (0.5)*cse132 + (0.5)*std::sqrt(((-cse130 + cse131*tire_vertical_stiffness_npm)*(-cse130 + cse131*tire_vertical_stiffness_npm)) + 10000.0);  // [N] front right wheel load (lift-off at 0)
  const double cse137 = s_pitch*wheel_height_fr_m;
  const double cse138 = -R_W_front_axle_21*wheel_height_fr_m - cse83;
  const double cse139 = -cse137*v_front_axle_1 + cse138*v_front_axle_0 + v_front_axle_5;
  const double cse140 = -R_W_front_axle_22*wheel_height_fr_m - cse86;
  const double cse141 = cse137*v_front_axle_2 - cse140*v_front_axle_0 + v_front_axle_4;
  const double cse142 = -cse138*v_front_axle_2 + cse140*v_front_axle_1 + v_front_axle_slider_3;
  const double cse143 = R_W_front_axle_11*cse141 + R_W_front_axle_12*cse139 + R_W_front_axle_slider_10*cse142;
  const double tan_steer_fr = cse66/(cse65 + wheelbase_m);
  const double cse133 = (1.0/std::sqrt((tan_steer_fr*tan_steer_fr) + 1.0));
  const double cse134 = cse133*tan_steer_fr;
  const double cse135 = cse133*cse74 + cse134*cse75;
  const double cse136 = cse133*cse67 + cse134*cse70;
  const double heading_norm_fr = std::sqrt((cse135*cse135) + (cse136*cse136));
  const double cse144 = (1.0/heading_norm_fr);
  const double cse145 = cse135*cse144;
  const double cse146 = R_W_front_axle_01*cse141 + R_W_front_axle_02*cse139 + R_W_front_axle_slider_00*cse142;
  const double cse147 = cse136*cse144;
  const double contact_vx_fr_mps = cse143*cse145 + cse146*cse147;  // [m/s] contact point speed along the wheel
  const double cse148 = (contact_vx_fr_mps*contact_vx_fr_mps);
  const double wheel_speed_fr_radps = x[21];
  const double cse149 = (wheel_speed_fr_radps*wheel_speed_fr_radps);
  const double cse150 = cse149*derived14;
  const double slip_speed_fr_mps = std::sqrt((0.5)*cse148 + (0.5)*cse150 + derived15 + (0.5)*std::sqrt(((cse148 - cse150)*(cse148 - cse150)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse152 = contact_vx_fr_mps - tire_rolling_radius_m*wheel_speed_fr_radps;
  const double tire_defl_x_fr_m = x[25];
  const double cse154 = tire_defl_x_fr_m*tire_long_stiffness_npm;
  const double cse151 = (1.0/slip_speed_fr_mps);
  const double slip_x_fr = -cse151*cse152;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_fr_mps = cse143*cse147 - cse145*cse146;  // [m/s] contact point speed to the wheel's left
  const double slip_y_fr = -contact_vy_fr_mps*cse151;  // [1] lateral slip (~ -tan alpha)
  const double cse153 = (Fz_fr_N*Fz_fr_N);
  const double friction_factor_fr = (1.0/std::sqrt(1.0 + (cse153*derived16*(slip_x_fr*slip_x_fr) + cse153*derived17*(slip_y_fr*slip_y_fr) + 1.0)/((Fz_fr_N*tire_friction_coefficient + 1.0)*(Fz_fr_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse155 = Fz_fr_N*friction_factor_fr;
  const double cse156 = cse155*tire_slip_stiffness_per_load;
  const double cse157 = tire_standstill_damping_nspm/(derived18*((contact_vy_fr_mps*contact_vy_fr_mps) + cse148) + 1.0);
  const double cse158 = cse157 + tire_long_damping_nspm;
  const double tire_defl_rate_x_fr_mps = (-cse152*cse156 - cse154*slip_speed_fr_mps)/(cse156 + cse158*slip_speed_fr_mps);  // [m/s]
  const double Fx_fr_N = cse154 + cse158*tire_defl_rate_x_fr_mps;  // [N] front right tire force along the wheel heading
  const double tire_defl_y_fr_m = x[29];
  const double cse159 = tire_defl_y_fr_m*tire_lat_stiffness_npm;
  const double cse160 = cse155*tire_cornering_stiffness_per_load;
  const double cse161 = cse157 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_fr_mps = (-contact_vy_fr_mps*cse160 - cse159*slip_speed_fr_mps)/(cse160 + cse161*slip_speed_fr_mps);  // [m/s]
  const double Fy_fr_N = cse159 + cse161*tire_defl_rate_y_fr_mps;  // [N] front right tire force to the wheel's left
  const double R_W_rear_axle_slider_21 = cse77;
  const double R_W_rear_axle_slider_22 = cse78;
  const double R_W_rear_axle_22 = -R_W_rear_axle_slider_21*s_rear_axle_roll + R_W_rear_axle_slider_22*c_rear_axle_roll;
  const double derived9 = p[156];
  const double derived10 = p[157];
  const double cse82 = cse56 + derived10;
  const double v_rear_axle_slider_4 = cse82*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[158];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double track_rear_m = p[18];
  const double cse163 = (0.5)*track_rear_m;
  const double cse170 = cse163*v_rear_axle_0;
  const double R_W_rear_axle_21 = R_W_rear_axle_slider_21*c_rear_axle_roll + R_W_rear_axle_slider_22*s_rear_axle_roll;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double derived20 = p[167];
  const double derived3 = p[150];
  const double rear_tire_static_N = derived3;  // [N] static load of one tire
  const double cse165 = derived12*rear_tire_static_N;
  const double cse166 = cse165 - derived20;
  const double cse167 = -cse166;
  const double cse171 = cse167*v_rear_axle_0;
  const double cse172 = R_W_rear_axle_21*(-cse171 + v_rear_axle_4);
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double cse173 = cse163*v_rear_axle_2;
  const double derived8 = p[155];
  const double cse81 = derived8 + rear_axle_heave_m;
  const double v_rear_axle_slider_3 = cse81*wy_B_radps + vx_B_mps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse174 = cse167*v_rear_axle_1;
  const double cse175 = cse174 + v_rear_axle_slider_3;
  const double wheel_height_rate_rl_mps = R_W_rear_axle_22*(cse170 + v_rear_axle_5) + cse172 - s_pitch*(-cse173 + cse175);  // [m/s]
  const double cse176 = tire_vertical_damping_nspm*wheel_height_rate_rl_mps;
  const double cse164 = R_W_rear_axle_21*cse163;
  const double p_W_rear_axle_slider_2 = cse78*cse81 - derived9*s_pitch + z_W_m;
  const double cse168 = R_W_rear_axle_22*cse167 + p_W_rear_axle_slider_2;
  const double cse169 = cse164 + cse168;
  const double wheel_height_rl_m = cse169;  // [m] rear left wheel centre above the road
  const double cse177 = tire_radius_m - wheel_height_rl_m;
  const double cse178 = cse177*tire_vertical_stiffness_npm;
  const double Fz_rl_N = -0.5*cse176 + (0.5)*cse178 + (0.5)*std::sqrt(((-cse176 + cse177*tire_vertical_stiffness_npm)*(-cse176 + cse177*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear left wheel load (lift-off at 0)
  const double R_W_rear_axle_slider_01 = cse70;
  const double R_W_rear_axle_slider_02 = cse73;
  const double R_W_rear_axle_01 = R_W_rear_axle_slider_01*c_rear_axle_roll + R_W_rear_axle_slider_02*s_rear_axle_roll;
  const double R_W_rear_axle_02 = -R_W_rear_axle_slider_01*s_rear_axle_roll + R_W_rear_axle_slider_02*c_rear_axle_roll;
  const double R_W_rear_axle_slider_00 = cse67;
  const double cse181 = s_pitch*wheel_height_rl_m;
  const double cse182 = -R_W_rear_axle_21*wheel_height_rl_m + cse163;
  const double cse183 = -cse181*v_rear_axle_1 + cse182*v_rear_axle_0 + v_rear_axle_5;
  const double cse184 = -R_W_rear_axle_22*wheel_height_rl_m - cse166;
  const double cse185 = cse181*v_rear_axle_2 - cse184*v_rear_axle_0 + v_rear_axle_4;
  const double cse186 = -cse182*v_rear_axle_2 + cse184*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse187 = R_W_rear_axle_01*cse185 + R_W_rear_axle_02*cse183 + R_W_rear_axle_slider_00*cse186;
  const double cse179 = (c_pitch*c_pitch);
  const double cse180 = std::sqrt((c_yaw*c_yaw)*cse179 + cse179*(s_yaw*s_yaw));
  const double heading_norm_rl = cse180;
  const double cse188 = (1.0/heading_norm_rl);
  const double cse189 = cse188*cse67;
  const double R_W_rear_axle_slider_11 = cse75;
  const double R_W_rear_axle_slider_12 = cse76;
  const double R_W_rear_axle_11 = R_W_rear_axle_slider_11*c_rear_axle_roll + R_W_rear_axle_slider_12*s_rear_axle_roll;
  const double R_W_rear_axle_12 = -R_W_rear_axle_slider_11*s_rear_axle_roll + R_W_rear_axle_slider_12*c_rear_axle_roll;
  const double R_W_rear_axle_slider_10 = cse74;
  const double cse190 = R_W_rear_axle_11*cse185 + R_W_rear_axle_12*cse183 + R_W_rear_axle_slider_10*cse186;
  const double cse191 = cse188*cse74;
  const double contact_vx_rl_mps = cse187*cse189 + cse190*cse191;  // [m/s] contact point speed along the wheel
  const double cse192 = (contact_vx_rl_mps*contact_vx_rl_mps);
  const double wheel_speed_rl_radps = x[22];
  const double cse193 = (wheel_speed_rl_radps*wheel_speed_rl_radps);
  const double cse194 = cse193*derived14;
  const double slip_speed_rl_mps = std::sqrt((0.5)*cse192 + (0.5)*cse194 + derived15 + (0.5)*std::sqrt(((cse192 - cse194)*(cse192 - cse194)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse196 = contact_vx_rl_mps - tire_rolling_radius_m*wheel_speed_rl_radps;
  const double tire_defl_x_rl_m = x[26];
  const double cse198 = tire_defl_x_rl_m*tire_long_stiffness_npm;
  const double cse195 = (1.0/slip_speed_rl_mps);
  const double slip_x_rl = -cse195*cse196;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rl_mps = -cse187*cse191 + cse189*cse190;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rl = -contact_vy_rl_mps*cse195;  // [1] lateral slip (~ -tan alpha)
  const double cse197 = (Fz_rl_N*Fz_rl_N);
  const double friction_factor_rl = (1.0/std::sqrt(1.0 + (cse197*derived16*(slip_x_rl*slip_x_rl) + cse197*derived17*(slip_y_rl*slip_y_rl) + 1.0)/((Fz_rl_N*tire_friction_coefficient + 1.0)*(Fz_rl_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse199 = Fz_rl_N*friction_factor_rl;
  const double cse200 = cse199*tire_slip_stiffness_per_load;
  const double cse201 = tire_standstill_damping_nspm/(derived18*((contact_vy_rl_mps*contact_vy_rl_mps) + cse192) + 1.0);
  const double cse202 = cse201 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rl_mps = (-cse196*cse200 - cse198*slip_speed_rl_mps)/(cse200 + cse202*slip_speed_rl_mps);  // [m/s]
  const double Fx_rl_N = cse198 + cse202*tire_defl_rate_x_rl_mps;  // [N] rear left tire force along the wheel heading
  const double tire_defl_y_rl_m = x[30];
  const double cse203 = tire_defl_y_rl_m*tire_lat_stiffness_npm;
  const double cse204 = cse199*tire_cornering_stiffness_per_load;
  const double cse205 = cse201 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rl_mps = (-contact_vy_rl_mps*cse204 - cse203*slip_speed_rl_mps)/(cse204 + cse205*slip_speed_rl_mps);  // [m/s]
  const double Fy_rl_N = cse203 + cse205*tire_defl_rate_y_rl_mps;  // [N] rear left tire force to the wheel's left
  const double cse613 = R_W_rear_axle_01*cse163;
  const double p_W_rear_axle_slider_0 = cse67*derived9 + cse73*cse81 + x_W_m;
  const double cse614 = R_W_rear_axle_02*cse167 + p_W_rear_axle_slider_0;
  const double cse615 = R_W_rear_axle_11*cse163;
  const double p_W_rear_axle_slider_1 = cse74*derived9 + cse76*cse81 + y_W_m;
  const double cse616 = R_W_rear_axle_12*cse167 + p_W_rear_axle_slider_1;
  const double cse391 = cse167*s_rear_axle_roll;
  const double cse617 = c_rear_axle_roll*cse163;
  const double cse618 = cse163*s_rear_axle_roll;
  const double cse390 = c_rear_axle_roll*cse167;
  const double cse619 = cse390 + cse81;
  const double wheel_height_rate_rr_mps = R_W_rear_axle_22*(-cse170 + v_rear_axle_5) + cse172 - s_pitch*(cse173 + cse175);  // [m/s]
  const double cse208 = tire_vertical_damping_nspm*wheel_height_rate_rr_mps;
  const double cse207 = -cse164 + cse168;
  const double wheel_height_rr_m = cse207;  // [m] rear right wheel centre above the road
  const double cse209 = tire_radius_m - wheel_height_rr_m;
  const double cse210 = cse209*tire_vertical_stiffness_npm;
  const double Fz_rr_N = -0.5*cse208 + (0.5)*cse210 + (0.5)*std::sqrt(((-cse208 + cse209*tire_vertical_stiffness_npm)*(-cse208 + cse209*tire_vertical_stiffness_npm)) + 10000.0);  // [N] rear right wheel load (lift-off at 0)
  const double cse211 = s_pitch*wheel_height_rr_m;
  const double cse212 = -R_W_rear_axle_21*wheel_height_rr_m - cse163;
  const double cse213 = -cse211*v_rear_axle_1 + cse212*v_rear_axle_0 + v_rear_axle_5;
  const double cse214 = -R_W_rear_axle_22*wheel_height_rr_m - cse166;
  const double cse215 = cse211*v_rear_axle_2 - cse214*v_rear_axle_0 + v_rear_axle_4;
  const double cse216 = -cse212*v_rear_axle_2 + cse214*v_rear_axle_1 + v_rear_axle_slider_3;
  const double cse217 = R_W_rear_axle_01*cse215 + R_W_rear_axle_02*cse213 + R_W_rear_axle_slider_00*cse216;
  const double heading_norm_rr = cse180;
  const double cse218 = (1.0/heading_norm_rr);
  const double cse219 = cse218*cse67;
  const double cse220 = R_W_rear_axle_11*cse215 + R_W_rear_axle_12*cse213 + R_W_rear_axle_slider_10*cse216;
  const double cse221 = cse218*cse74;
  const double contact_vx_rr_mps = cse217*cse219 + cse220*cse221;  // [m/s] contact point speed along the wheel
  const double cse222 = (contact_vx_rr_mps*contact_vx_rr_mps);
  const double wheel_speed_rr_radps = x[23];
  const double cse223 = (wheel_speed_rr_radps*wheel_speed_rr_radps);
  const double cse224 = cse223*derived14;
  const double slip_speed_rr_mps = std::sqrt((0.5)*cse222 + (0.5)*cse224 + derived15 + (0.5)*std::sqrt(((cse222 - cse224)*(cse222 - cse224)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const double cse226 = contact_vx_rr_mps - tire_rolling_radius_m*wheel_speed_rr_radps;
  const double tire_defl_x_rr_m = x[27];
  const double cse228 = tire_defl_x_rr_m*tire_long_stiffness_npm;
  const double cse225 = (1.0/slip_speed_rr_mps);
  const double slip_x_rr = -cse225*cse226;  // [1] longitudinal slip (> 0 driving)
  const double contact_vy_rr_mps = -cse217*cse221 + cse219*cse220;  // [m/s] contact point speed to the wheel's left
  const double slip_y_rr = -contact_vy_rr_mps*cse225;  // [1] lateral slip (~ -tan alpha)
  const double cse227 = (Fz_rr_N*Fz_rr_N);
  const double friction_factor_rr = (1.0/std::sqrt(1.0 + (cse227*derived16*(slip_x_rr*slip_x_rr) + cse227*derived17*(slip_y_rr*slip_y_rr) + 1.0)/((Fz_rr_N*tire_friction_coefficient + 1.0)*(Fz_rr_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const double cse229 = Fz_rr_N*friction_factor_rr;
  const double cse230 = cse229*tire_slip_stiffness_per_load;
  const double cse231 = tire_standstill_damping_nspm/(derived18*((contact_vy_rr_mps*contact_vy_rr_mps) + cse222) + 1.0);
  const double cse232 = cse231 + tire_long_damping_nspm;
  const double tire_defl_rate_x_rr_mps = (-cse226*cse230 - cse228*slip_speed_rr_mps)/(cse230 + cse232*slip_speed_rr_mps);  // [m/s]
  const double Fx_rr_N = cse228 + cse232*tire_defl_rate_x_rr_mps;  // [N] rear right tire force along the wheel heading
  const double tire_defl_y_rr_m = x[31];
  const double cse233 = tire_defl_y_rr_m*tire_lat_stiffness_npm;
  const double cse234 = cse229*tire_cornering_stiffness_per_load;
  const double cse235 = cse231 + tire_lat_damping_nspm;
  const double tire_defl_rate_y_rr_mps = (-contact_vy_rr_mps*cse234 - cse233*slip_speed_rr_mps)/(cse234 + cse235*slip_speed_rr_mps);  // [m/s]
  const double Fy_rr_N = cse233 + cse235*tire_defl_rate_y_rr_mps;  // [N] rear right tire force to the wheel's left
  const double cse620 = Fz_fl_N + Fz_rl_N;
  const double cse621 = Fz_fr_N + Fz_rr_N + cse620;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double cse305 = cse67*slew_bearing_x_m + cse70*slew_bearing_y_m + cse73*slew_bearing_z_m + x_W_m;
  const double cse306 = cse74*slew_bearing_x_m + cse75*slew_bearing_y_m + cse76*slew_bearing_z_m + y_W_m;
  const double cse307 = cse77*slew_bearing_y_m + cse78*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;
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
  const double c_boom = trig_cos[5];
  const double derived23 = p[170];
  const double derived24 = p[171];
  const double derived25 = p[172];
  const double derived26 = p[173];
  const double s_boom = trig_sin[5];
  const double boom_cyl_length_m = std::sqrt(-2.0*derived25*(c_boom*derived23 - derived24*s_boom) + derived26);  // [m] pin-to-pin length
  const double derived21 = p[168];
  const double boom_cyl_length_min_m = derived21;  // [m] pin-to-pin length, retracted
  const double boom_cyl_position_m = boom_cyl_length_m - boom_cyl_length_min_m;  // [m] piston position from fully retracted
  const double boom_lever_m = derived25*(c_boom*derived24 + derived23*s_boom)/boom_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double boom_cyl_velocity_mps = boom_lever_m*joint_boom_rate_radps;  // [m/s] piston velocity
  const double c_arm = trig_cos[6];
  const double derived31 = p[178];
  const double derived32 = p[179];
  const double derived33 = p[180];
  const double derived34 = p[181];
  const double s_arm = trig_sin[6];
  const double arm_cyl_length_m = std::sqrt(-2.0*derived33*(c_arm*derived31 - derived32*s_arm) + derived34);  // [m] pin-to-pin length
  const double derived29 = p[176];
  const double arm_cyl_length_min_m = derived29;  // [m] pin-to-pin length, retracted
  const double arm_cyl_position_m = arm_cyl_length_m - arm_cyl_length_min_m;  // [m] piston position from fully retracted
  const double arm_lever_m = derived33*(c_arm*derived32 + derived31*s_arm)/arm_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double arm_cyl_velocity_mps = arm_lever_m*joint_arm_rate_radps;  // [m/s] piston velocity
  const double c_tool = trig_cos[7];
  const double derived39 = p[186];
  const double derived40 = p[187];
  const double derived41 = p[188];
  const double derived42 = p[189];
  const double s_tool = trig_sin[7];
  const double tool_cyl_length_m = std::sqrt(-2.0*derived41*(c_tool*derived39 - derived40*s_tool) + derived42);  // [m] pin-to-pin length
  const double derived37 = p[184];
  const double tool_cyl_length_min_m = derived37;  // [m] pin-to-pin length, retracted
  const double cse237 = -tool_cyl_length_min_m;
  const double tool_cyl_position_m = cse237 + tool_cyl_length_m;  // [m] piston position from fully retracted
  const double tool_lever_m = derived41*(c_tool*derived40 + derived39*s_tool)/tool_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double tool_cyl_velocity_mps = joint_tool_rate_radps*tool_lever_m;  // [m/s] piston velocity
  const double p_A_slew_Pa = x[48];
  const double p_B_slew_Pa = x[49];
  const double p_supply_Pa = x[46];
  const double cse238 = -p_supply_Pa;
  const double derived46 = p[193];
  const double derived47 = p[194];
  const double valve_overlap = p[143];
  const double valve_slew = x[47];
  const double cse239 = (0.5)*valve_slew;
  const double cse240 = derived47*(cse239 + derived46 + (0.5)*std::sqrt(((-valve_overlap + valve_slew)*(-valve_overlap + valve_slew)) + (1.0/100000000.0)));
  const double cse241 = cse240*root4_inv[0]*(-cse238 - p_A_slew_Pa);
  const double tank_pressure_Pa = p[124];
  const double cse242 = -tank_pressure_Pa;
  const double cse243 = derived47*(-cse239 + derived46 + (0.5)*std::sqrt(((-valve_overlap - valve_slew)*(-valve_overlap - valve_slew)) + (1.0/100000000.0)));
  const double Q_A_slew_m3ps = cse241 - cse243*root4_inv[1]*(cse242 + p_A_slew_Pa);  // [m^3/s] slew: flow into chamber A
  const double cse244 = cse243*root4_inv[2]*(-cse238 - p_B_slew_Pa);
  const double Q_B_slew_m3ps = -cse240*root4_inv[3]*(cse242 + p_B_slew_Pa) + cse244;  // [m^3/s] slew: flow into chamber B
  const double derived59 = p[206];
  const double slew_motor_torque_Nm = derived59*(p_A_slew_Pa - p_B_slew_Pa);  // [N m] slew torque of the hydraulic motor through the gear
  const double derived60 = p[207];
  const double slew_bristle_damping_Nmsprad = p[116];
  const double cse294 = (joint_slew_rate_radps*joint_slew_rate_radps);
  const double cse295 = std::sqrt(cse294 + (1.0/100000000.0));
  const double slew_coulomb_Nm = p[111];
  const double derived57 = p[204];
  const double derived58 = p[205];
  const double cse296 = derived58*std::exp(-cse294*derived57);
  const double cse297 = cse296 + slew_coulomb_Nm;
  const double slew_bristle_rad = x[62];
  const double slew_bristle_stiffness_Nmprad = p[115];
  const double cse298 = slew_bristle_rad*slew_bristle_stiffness_Nmprad;
  const double slew_bristle_rate = -cse295*cse298/cse297 + joint_slew_rate_radps;
  const double slew_viscous_Nmsprad = p[114];
  const double slew_friction = 4.0*cse297*slew_bristle_damping_Nmsprad*slew_bristle_rate/(cse295*slew_bristle_damping_Nmsprad + 4.0*cse296 + 4.0*slew_coulomb_Nm) + cse298 + joint_slew_rate_radps*slew_viscous_Nmsprad;
  const double slew_stop_damping_Nmsprad = p[104];
  const double slew_stop_stiffness_Nmprad = p[103];
  const double slew_min_rad = p[75];
  const double cse299 = -joint_slew_rad + slew_min_rad;
  const double cse300 = (cse299*cse299);
  const double cse301 = std::sqrt(cse300 + (1.0/1000000.0));
  const double slew_max_rad = p[76];
  const double cse302 = joint_slew_rad - slew_max_rad;
  const double cse303 = (cse302*cse302);
  const double cse304 = std::sqrt(cse303 + (1.0/1000000.0));
  const double slew_joint_torque_Nm = -joint_slew_rate_radps*slew_stop_damping_Nmsprad*((0.5)*cse299/cse301 + (0.5)*cse302/cse304 + 1.0) - slew_friction + slew_motor_torque_Nm + slew_stop_stiffness_Nmprad*((0.5)*cse301 - 0.5*cse304 + derived60 - joint_slew_rad);  // [N m] hydraulic, friction and end-stop torque
  const double p_A_boom_Pa = x[51];
  const double p_B_boom_Pa = x[52];
  const double derived48 = p[195];
  const double valve_boom = x[50];
  const double cse245 = (0.5)*valve_boom;
  const double cse246 = -valve_overlap;
  const double cse247 = derived48*(cse245 + derived46 + (0.5)*std::sqrt(((cse246 + valve_boom)*(cse246 + valve_boom)) + (1.0/100000000.0)));
  const double cse248 = cse247*root4_inv[4]*(-cse238 - p_A_boom_Pa);
  const double cse249 = derived48*(-cse245 + derived46 + (0.5)*std::sqrt(((-valve_boom - valve_overlap)*(-valve_boom - valve_overlap)) + (1.0/100000000.0)));
  const double Q_A_boom_m3ps = cse248 - cse249*root4_inv[5]*(cse242 + p_A_boom_Pa);  // [m^3/s] boom: flow into chamber A
  const double cse250 = cse249*root4_inv[6]*(-cse238 - p_B_boom_Pa);
  const double Q_B_boom_m3ps = -cse247*root4_inv[7]*(cse242 + p_B_boom_Pa) + cse250;  // [m^3/s] boom: flow into chamber B
  const double derived27 = p[174];
  const double boom_area_A_m2 = derived27;  // [m^2] piston-side area
  const double derived28 = p[175];
  const double boom_area_B_m2 = derived28;  // [m^2] rod-side area
  const double boom_piston_force_N = boom_area_A_m2*p_A_boom_Pa - boom_area_B_m2*p_B_boom_Pa;  // [N] p_A A_A - p_B A_B
  const double derived22 = p[169];
  const double boom_cyl_stroke_m = -boom_cyl_length_min_m + derived22;  // [m] stroke
  const double cse262 = (boom_cyl_velocity_mps*boom_cyl_velocity_mps);
  const double cse263 = std::sqrt(cse262 + (1.0/100000000.0));
  const double cyl_coulomb_N = p[105];
  const double derived55 = p[202];
  const double derived56 = p[203];
  const double cse264 = derived56*std::exp(-cse262*derived55);
  const double cse265 = cse264 + cyl_coulomb_N;
  const double boom_bristle_m = x[59];
  const double cyl_bristle_stiffness_npm = p[109];
  const double cse266 = boom_bristle_m*cyl_bristle_stiffness_npm;
  const double boom_bristle_rate = boom_cyl_velocity_mps - cse263*cse266/cse265;
  const double cyl_bristle_damping_nspm = p[110];
  const double cyl_viscous_nspm = p[108];
  const double cse267 = 4.0*cyl_coulomb_N;
  const double cse268 = 4.0*cyl_bristle_damping_nspm;
  const double boom_friction = boom_bristle_rate*cse265*cse268/(cse263*cyl_bristle_damping_nspm + 4.0*cse264 + cse267) + boom_cyl_velocity_mps*cyl_viscous_nspm + cse266;
  const double cylinder_stop_damping_nspm = p[102];
  const double cylinder_stop_stiffness_npm = p[101];
  const double cse269 = (boom_cyl_position_m*boom_cyl_position_m);
  const double cse270 = std::sqrt(cse269 + (1.0/1000000.0));
  const double cse271 = boom_cyl_position_m - boom_cyl_stroke_m;
  const double cse272 = (cse271*cse271);
  const double cse273 = std::sqrt(cse272 + (1.0/1000000.0));
  const double boom_joint_torque_Nm = boom_lever_m*(-boom_cyl_velocity_mps*cylinder_stop_damping_nspm*(-0.5*boom_cyl_position_m/cse270 + (0.5)*cse271/cse273 + 1.0) - boom_friction + boom_piston_force_N + cylinder_stop_stiffness_npm*(-boom_cyl_position_m + (0.5)*boom_cyl_stroke_m + (0.5)*cse270 - 0.5*cse273));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double p_A_arm_Pa = x[54];
  const double p_B_arm_Pa = x[55];
  const double derived49 = p[196];
  const double valve_arm = x[53];
  const double cse251 = (0.5)*valve_arm;
  const double cse252 = derived49*(cse251 + derived46 + (0.5)*std::sqrt(((cse246 + valve_arm)*(cse246 + valve_arm)) + (1.0/100000000.0)));
  const double cse253 = cse252*root4_inv[8]*(-cse238 - p_A_arm_Pa);
  const double cse254 = derived49*(-cse251 + derived46 + (0.5)*std::sqrt(((-valve_arm - valve_overlap)*(-valve_arm - valve_overlap)) + (1.0/100000000.0)));
  const double Q_A_arm_m3ps = cse253 - cse254*root4_inv[9]*(cse242 + p_A_arm_Pa);  // [m^3/s] arm: flow into chamber A
  const double cse255 = cse254*root4_inv[10]*(-cse238 - p_B_arm_Pa);
  const double Q_B_arm_m3ps = -cse252*root4_inv[11]*(cse242 + p_B_arm_Pa) + cse255;  // [m^3/s] arm: flow into chamber B
  const double derived35 = p[182];
  const double arm_area_A_m2 = derived35;  // [m^2] piston-side area
  const double derived36 = p[183];
  const double arm_area_B_m2 = derived36;  // [m^2] rod-side area
  const double arm_piston_force_N = arm_area_A_m2*p_A_arm_Pa - arm_area_B_m2*p_B_arm_Pa;  // [N] p_A A_A - p_B A_B
  const double derived30 = p[177];
  const double arm_cyl_stroke_m = -arm_cyl_length_min_m + derived30;  // [m] stroke
  const double cse274 = (arm_cyl_velocity_mps*arm_cyl_velocity_mps);
  const double cse275 = std::sqrt(cse274 + (1.0/100000000.0));
  const double cse276 = derived56*std::exp(-cse274*derived55);
  const double cse277 = cse276 + cyl_coulomb_N;
  const double arm_bristle_m = x[60];
  const double cse278 = arm_bristle_m*cyl_bristle_stiffness_npm;
  const double arm_bristle_rate = arm_cyl_velocity_mps - cse275*cse278/cse277;
  const double arm_friction = arm_bristle_rate*cse268*cse277/(cse267 + cse275*cyl_bristle_damping_nspm + 4.0*cse276) + arm_cyl_velocity_mps*cyl_viscous_nspm + cse278;
  const double cse279 = (arm_cyl_position_m*arm_cyl_position_m);
  const double cse280 = std::sqrt(cse279 + (1.0/1000000.0));
  const double cse281 = arm_cyl_position_m - arm_cyl_stroke_m;
  const double cse282 = (cse281*cse281);
  const double cse283 = std::sqrt(cse282 + (1.0/1000000.0));
  const double arm_joint_torque_Nm = arm_lever_m*(-arm_cyl_velocity_mps*cylinder_stop_damping_nspm*(-0.5*arm_cyl_position_m/cse280 + (0.5)*cse281/cse283 + 1.0) - arm_friction + arm_piston_force_N + cylinder_stop_stiffness_npm*(-arm_cyl_position_m + (0.5)*arm_cyl_stroke_m + (0.5)*cse280 - 0.5*cse283));  // [N m] hydraulic, friction and end-stop torque on the joint
  const double p_A_tool_Pa = x[57];
  const double p_B_tool_Pa = x[58];
  const double derived50 = p[197];
  const double valve_tool = x[56];
  const double cse256 = (0.5)*valve_tool;
  const double cse257 = derived50*(cse256 + derived46 + (0.5)*std::sqrt(((-valve_overlap + valve_tool)*(-valve_overlap + valve_tool)) + (1.0/100000000.0)));
  const double cse258 = cse257*root4_inv[12]*(-cse238 - p_A_tool_Pa);
  const double cse259 = derived50*(-cse256 + derived46 + (0.5)*std::sqrt(((-valve_overlap - valve_tool)*(-valve_overlap - valve_tool)) + (1.0/100000000.0)));
  const double Q_A_tool_m3ps = cse258 - cse259*root4_inv[13]*(cse242 + p_A_tool_Pa);  // [m^3/s] tool: flow into chamber A
  const double cse260 = cse259*root4_inv[14]*(-cse238 - p_B_tool_Pa);
  const double Q_B_tool_m3ps = -cse257*root4_inv[15]*(cse242 + p_B_tool_Pa) + cse260;  // [m^3/s] tool: flow into chamber B
  const double derived43 = p[190];
  const double tool_area_A_m2 = derived43;  // [m^2] piston-side area
  const double derived44 = p[191];
  const double tool_area_B_m2 = derived44;  // [m^2] rod-side area
  const double tool_piston_force_N = p_A_tool_Pa*tool_area_A_m2 - p_B_tool_Pa*tool_area_B_m2;  // [N] p_A A_A - p_B A_B
  const double derived38 = p[185];
  const double tool_cyl_stroke_m = cse237 + derived38;  // [m] stroke
  const double cse284 = (tool_cyl_velocity_mps*tool_cyl_velocity_mps);
  const double cse285 = std::sqrt(cse284 + (1.0/100000000.0));
  const double cse286 = derived56*std::exp(-cse284*derived55);
  const double cse287 = cse286 + cyl_coulomb_N;
  const double tool_bristle_m = x[61];
  const double cse288 = cyl_bristle_stiffness_npm*tool_bristle_m;
  const double tool_bristle_rate = -cse285*cse288/cse287 + tool_cyl_velocity_mps;
  const double tool_friction = cse268*cse287*tool_bristle_rate/(cse267 + cse285*cyl_bristle_damping_nspm + 4.0*cse286) + cse288 + cyl_viscous_nspm*tool_cyl_velocity_mps;
  const double cse289 = (tool_cyl_position_m*tool_cyl_position_m);
  const double cse290 = std::sqrt(cse289 + (1.0/1000000.0));
  const double cse291 = tool_cyl_position_m - tool_cyl_stroke_m;
  const double cse292 = (cse291*cse291);
  const double cse293 = std::sqrt(cse292 + (1.0/1000000.0));
  const double tool_joint_torque_Nm = tool_lever_m*(-cylinder_stop_damping_nspm*tool_cyl_velocity_mps*((0.5)*cse291/cse293 + 1.0 - 0.5*tool_cyl_position_m/cse290) + cylinder_stop_stiffness_npm*((0.5)*cse290 - 0.5*cse293 - tool_cyl_position_m + (0.5)*tool_cyl_stroke_m) - tool_friction + tool_piston_force_N);  // [N m] hydraulic, friction and end-stop torque on the joint
  const double derived52 = p[199];
  const double derived53 = p[200];
  const double derived54 = p[201];
  const double pump_motor_speed_radps = x[45];
  const double derived51 = p[198];
  const double cse261 = cse238 + derived51;
  const double pump_flow_m3ps = derived54*pump_motor_speed_radps*((0.5)*std::sqrt((cse261*cse261)*derived52 + (1.0/10000.0)) - 0.5*std::sqrt(((cse261*derived53 - 1.0)*(cse261*derived53 - 1.0)) + (1.0/10000.0)) + 0.5);  // [m^3/s] pump delivery
  const double relief_conductance_m3psPa = p[132];
  const double relief_pressure_Pa = p[131];
  const double relief_flow_m3ps = relief_conductance_m3psPa*((0.5)*p_supply_Pa - 0.5*relief_pressure_Pa + (0.5)*std::sqrt(((p_supply_Pa - relief_pressure_Pa)*(p_supply_Pa - relief_pressure_Pa)) + 1000000.0));  // [m^3/s] relief valve flow
  const double c_slew = trig_cos[8];
  const double boom_pivot_radius_m = p[60];
  const double tool_length_m = p[70];
  const double cse622 = s_tool*tool_length_m;
  const double arm_length_m = p[66];
  const double cse623 = arm_length_m + c_tool*tool_length_m;
  const double cse624 = c_arm*cse622 + cse623*s_arm;
  const double boom_length_m = p[62];
  const double cse625 = boom_length_m + c_arm*cse623 - cse622*s_arm;
  const double cse626 = boom_pivot_radius_m + c_boom*cse625 - cse624*s_boom;
  const double s_slew = trig_sin[8];
  const double derived103 = p[250];
  const double cse627 = c_boom*cse624 + cse625*s_boom;
  const double R_W_slew_00 = c_slew*cse67 + cse70*s_slew;
  const double R_W_slew_02 = cse73;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double boom_pivot_height_m = p[61];
  const double p_W_slew_0 = cse305;
  const double p_W_boom_0 = R_W_slew_00*boom_pivot_radius_m + R_W_slew_02*boom_pivot_height_m + p_W_slew_0;
  const double p_W_arm_0 = R_W_boom_00*boom_length_m + p_W_boom_0;
  const double p_W_tool_0 = R_W_arm_00*arm_length_m + p_W_arm_0;
  const double R_W_slew_10 = c_slew*cse74 + cse75*s_slew;
  const double R_W_slew_12 = cse76;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double p_W_slew_1 = cse306;
  const double p_W_boom_1 = R_W_slew_10*boom_pivot_radius_m + R_W_slew_12*boom_pivot_height_m + p_W_slew_1;
  const double p_W_arm_1 = R_W_boom_10*boom_length_m + p_W_boom_1;
  const double p_W_tool_1 = R_W_arm_10*arm_length_m + p_W_arm_1;
  const double R_W_slew_20 = -c_slew*s_pitch + cse77*s_slew;
  const double R_W_slew_22 = cse78;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double p_W_slew_2 = cse307;
  const double p_W_boom_2 = R_W_slew_20*boom_pivot_radius_m + R_W_slew_22*boom_pivot_height_m + p_W_slew_2;
  const double p_W_arm_2 = R_W_boom_20*boom_length_m + p_W_boom_2;
  const double p_W_tool_2 = R_W_arm_20*arm_length_m + p_W_arm_2;
  const double R_W_slew_01 = c_slew*cse70 - cse67*s_slew;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double cse310 = c_slew*wy_B_radps;
  const double cse311 = s_slew*wx_B_radps;
  const double v_slew_1 = cse310 - cse311;
  const double cse312 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse310*slew_bearing_z_m - cse311*slew_bearing_z_m + cse312*wz_B_radps + s_slew*vy_B_mps;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse314 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse314*v_slew_1 + s_boom*v_slew_5;
  const double cse315 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse315*v_slew_1 - s_boom*v_slew_3;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double cse316 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse316*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse316 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double cse317 = arm_length_m*v_arm_1;
  const double v_tool_3 = c_tool*v_arm_3 - cse317*s_tool + s_tool*v_arm_5;
  const double cse308 = c_slew*wx_B_radps;
  const double cse309 = s_slew*wy_B_radps;
  const double v_slew_0 = cse308 + cse309;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse313 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double v_slew_4 = c_slew*vy_B_mps - cse308*slew_bearing_z_m - cse309*slew_bearing_z_m + cse313*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double cse628 = tool_length_m*v_tool_2 + v_tool_4;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double v_tool_5 = -c_tool*cse317 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse629 = -tool_length_m*v_tool_1 + v_tool_5;
  const double R_W_slew_11 = c_slew*cse75 - cse74*s_slew;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_21 = c_slew*cse77 + s_pitch*s_slew;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double derived77 = p[224];
  const double slew_mass_kg = p[56];
  const double cse527 = derived77*v_slew_1;
  const double cse535 = slew_mass_kg*v_slew_3;
  const double cse538 = slew_mass_kg*v_slew_5;
  const double cse540 = cse527*v_slew_2 + cse535*v_slew_2 - cse538*v_slew_0;
  const double d_wz_B_radps = dx[8];
  const double cse431 = joint_slew_rate_radps*v_slew_3;
  const double d_wx_B_radps = dx[6];
  const double cse630 = c_slew*d_wx_B_radps;
  const double cse631 = cse630*slew_bearing_z_m;
  const double d_wy_B_radps = dx[7];
  const double cse632 = d_wy_B_radps*s_slew;
  const double cse633 = cse632*slew_bearing_z_m;
  const double derived83 = p[230];
  const double derived84 = p[231];
  const double cse406 = derived84*s_pitch;
  const double derived85 = p[232];
  const double cse407 = cse74*derived85;
  const double cse408 = -cse406 - cse407 + cse67*derived83;
  const double cse634 = cse408 + d_vx_B_mps;
  const double cse635 = cse634*s_slew;
  const double cse410 = cse77*derived84;
  const double cse636 = cse410 - cse69*derived83 - cse75*derived85 + d_vy_B_mps;
  const double cse637 = -c_slew*cse636 - cse313*d_wz_B_radps + cse431 + cse631 + cse633 + cse635;
  const double cse638 = -cse637;
  const double cse425 = joint_slew_rate_radps*v_slew_1;
  const double cse639 = cse425 + cse630 + cse632;
  const double boom_mass_kg = p[63];
  const double derived72 = p[219];
  const double cse505 = boom_mass_kg*v_boom_5;
  const double cse519 = boom_mass_kg*v_boom_3;
  const double cse520 = derived72*v_boom_1;
  const double cse521 = -cse505*v_boom_0 + cse519*v_boom_2 + cse520*v_boom_0;
  const double cse640 = boom_pivot_height_m*cse639;
  const double cse641 = d_joint_slew_rate_radps + d_wz_B_radps;
  const double cse642 = -boom_pivot_radius_m*cse641 + cse637 + cse640;
  const double cse643 = -cse642;
  const double cse434 = joint_boom_rate_radps*v_boom_0;
  const double cse644 = c_boom*cse641 - cse434 - cse639*s_boom;
  const double arm_mass_kg = p[67];
  const double derived63 = p[210];
  const double derived68 = p[215];
  const double tool_mass_kg = p[71];
  const double tool_force_x_W_N = u[14];
  const double cse463 = R_W_slew_01*tool_force_x_W_N;
  const double tool_force_y_W_N = u[15];
  const double cse464 = R_W_slew_11*tool_force_y_W_N;
  const double tool_force_z_W_N = u[16];
  const double cse465 = R_W_slew_21*tool_force_z_W_N;
  const double cse482 = arm_mass_kg*v_arm_5;
  const double cse496 = arm_mass_kg*v_arm_3;
  const double cse497 = derived68*v_arm_1;
  const double cse498 = -cse482*v_arm_0 + cse496*v_arm_2 + cse497*v_arm_0;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse452 = derived63*v_tool_1;
  const double cse453 = tool_mass_kg*v_tool_5;
  const double cse471 = cse453*v_tool_0;
  const double cse473 = tool_mass_kg*v_tool_3;
  const double cse597 = cse452*v_tool_0 - cse471 + cse473*v_tool_2;
  const double cse645 = boom_length_m*cse644 - cse642;
  const double cse438 = joint_arm_rate_radps*v_arm_0;
  const double cse433 = joint_boom_rate_radps*v_boom_2;
  const double cse646 = c_boom*cse639 + cse433 + cse641*s_boom;
  const double cse648 = c_arm*cse644 - cse438 - cse646*s_arm;
  const double cse442 = joint_tool_rate_radps*v_tool_0;
  const double cse437 = joint_arm_rate_radps*v_arm_2;
  const double cse647 = c_arm*cse646 + cse437 + cse644*s_arm;
  const double cse649 = c_tool*cse648 - cse442 - cse647*s_tool;
  const double cse650 = arm_length_m*cse648 + boom_length_m*cse644 + boom_pivot_radius_m*cse641 + c_slew*cse636 + cse313*d_wz_B_radps - cse431 - cse631 - cse633 - cse635 - cse640;
  const double cse651 = arm_mass_kg*cse645 - cse463 - cse464 - cse465 + cse498 + cse597 + cse648*derived68 + cse649*derived63 + cse650*tool_mass_kg;
  const double cse652 = boom_mass_kg*cse643 + cse521 + cse644*derived72 + cse651;
  const double cse653 = cse540 + cse638*slew_mass_kg - cse639*derived77 + cse652;
  const double cse532 = derived77*v_slew_0;
  const double cse533 = slew_mass_kg*v_slew_4;
  const double cse539 = cse532*v_slew_2 - cse533*v_slew_2 + cse538*v_slew_1;
  const double cse426 = joint_slew_rate_radps*v_slew_0;
  const double cse654 = d_wx_B_radps*s_slew;
  const double cse655 = -c_slew*d_wy_B_radps + cse426 + cse654;
  const double cse658 = -cse655;
  const double cse428 = joint_slew_rate_radps*v_slew_4;
  const double cse660 = c_slew*cse634 + c_slew*d_wy_B_radps*slew_bearing_z_m + cse312*d_wz_B_radps + cse428 + cse636*s_slew - cse654*slew_bearing_z_m;
  const double cse507 = boom_mass_kg*v_boom_4;
  const double cse518 = -boom_mass_kg*v_boom_1*v_boom_5 + cse507*v_boom_2 + derived72*(v_boom_1*v_boom_1) + derived72*(v_boom_2*v_boom_2);
  const double cse435 = joint_boom_rate_radps*v_boom_5;
  const double cse413 = cse78*derived84;
  const double cse659 = cse413 + cse73*derived83 - cse76*derived85 + d_vz_B_mps + d_wx_B_radps*slew_bearing_y_m - d_wy_B_radps*slew_bearing_x_m;
  const double cse661 = c_boom*cse660 + cse314*cse658 + cse435 + cse659*s_boom;
  const double cse484 = arm_mass_kg*v_arm_4;
  const double cse485 = derived68*v_arm_2;
  const double cse499 = cse484*v_arm_0 + cse485*v_arm_0 - cse496*v_arm_1;
  const double cse335 = boom_length_m*c_arm;
  const double cse440 = joint_arm_rate_radps*v_arm_3;
  const double cse656 = cse655 + d_joint_boom_rate_radps;
  const double cse657 = -cse656;
  const double cse436 = -joint_boom_rate_radps*v_boom_3;
  const double cse662 = c_boom*cse659 + cse315*cse658 + cse436 - cse660*s_boom;
  const double cse663 = c_arm*cse662 - cse335*cse657 - cse440 - cse661*s_arm;
  const double cse664 = cse656 + d_joint_arm_rate_radps;
  const double cse666 = -cse664;
  const double cse459 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse474 = cse473*v_tool_1;
  const double cse475 = cse459 + cse474 - derived63*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double cse665 = -cse664 - d_joint_tool_rate_radps;
  const double cse445 = joint_tool_rate_radps*v_tool_3;
  const double cse667 = arm_length_m*cse666;
  const double cse333 = boom_length_m*s_arm;
  const double cse439 = joint_arm_rate_radps*v_arm_5;
  const double cse668 = c_arm*cse661 - cse333*cse657 + cse439 + cse662*s_arm;
  const double cse669 = c_tool*cse663 - c_tool*cse667 - cse445 - cse668*s_tool;
  const double cse670 = -cse475 - cse665*derived63 + cse669*tool_mass_kg;
  const double cse671 = c_tool*cse670;
  const double cse443 = joint_tool_rate_radps*v_tool_5;
  const double cse456 = tool_mass_kg*v_tool_4;
  const double cse469 = cse456*v_tool_2 + derived63*(v_tool_1*v_tool_1) + derived63*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse470 = R_W_tool_00*tool_force_x_W_N + R_W_tool_10*tool_force_y_W_N + R_W_tool_20*tool_force_z_W_N + cse469;
  const double cse672 = -cse470 + tool_mass_kg*(c_tool*cse668 + cse443 + cse663*s_tool - cse667*s_tool);
  const double cse673 = cse672*s_tool;
  const double cse674 = arm_mass_kg*cse663 + cse499 - cse666*derived68 + cse671 + cse673;
  const double cse495 = -arm_mass_kg*v_arm_1*v_arm_5 + cse484*v_arm_2 + derived68*(v_arm_1*v_arm_1) + derived68*(v_arm_2*v_arm_2);
  const double cse675 = arm_mass_kg*cse668 + c_tool*cse672 - cse495 - cse670*s_tool;
  const double cse676 = boom_mass_kg*cse661 + c_arm*cse675 - cse518 - cse674*s_arm;
  const double cse508 = derived72*v_boom_2;
  const double cse522 = cse507*v_boom_0 + cse508*v_boom_0 - cse519*v_boom_1;
  const double cse677 = c_arm*cse674;
  const double cse678 = cse675*s_arm;
  const double cse679 = boom_mass_kg*cse662 + cse522 - cse657*derived72 + cse677 + cse678;
  const double cse680 = c_boom*cse676 + cse539 + cse658*derived77 + cse660*slew_mass_kg - cse679*s_boom;
  const double cse541 = cse533*v_slew_0 - cse535*v_slew_1 - derived77*(v_slew_0*v_slew_0) - derived77*(v_slew_1*v_slew_1);
  const double derived75 = p[222];
  const double slew_izz_kgm2 = p[58];
  const double cse523 = derived75*v_slew_1;
  const double cse524 = derived77*v_slew_3;
  const double cse525 = cse523*v_slew_2 + cse524*v_slew_2 - derived77*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double derived73 = p[220];
  const double cse503 = derived72*v_boom_5;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse516 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse517 = -cse503*v_boom_0 + cse508*v_boom_3 - cse516*v_boom_1 + derived73*v_boom_0*v_boom_1;
  const double derived67 = p[214];
  const double cse466 = cse463 + cse464 + cse465;
  const double cse472 = cse466 + cse471 - derived63*v_tool_0*v_tool_1 - tool_mass_kg*v_tool_2*v_tool_3;
  const double cse479 = derived67*v_arm_1;
  const double cse480 = derived68*v_arm_5;
  const double cse493 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse494 = cse479*v_arm_0 - cse480*v_arm_0 + cse485*v_arm_3 - cse493*v_arm_1;
  const double derived61 = p[208];
  const double cse449 = derived61*v_tool_1;
  const double cse450 = derived63*v_tool_5;
  const double cse455 = derived63*v_tool_2;
  const double tool_inertia_kgm2 = p[73];
  const double cse460 = tool_inertia_kgm2*v_tool_0;
  const double cse467 = cse449*v_tool_0 - cse450*v_tool_0 + cse455*v_tool_3 - cse460*v_tool_1;
  const double cse468 = -cse466*tool_length_m + cse467;
  const double cse681 = cse468 + cse649*derived61 + cse650*derived63;
  const double cse441 = joint_tool_rate_radps*v_tool_2;
  const double cse446 = derived61*v_tool_2;
  const double cse447 = derived63*v_tool_4;
  const double cse448 = cse446 + cse447;
  const double cse451 = cse449 - cse450;
  const double cse454 = cse452 - cse453;
  const double cse457 = cse455 + cse456;
  const double cse458 = -cse448*v_tool_1 + cse451*v_tool_2 + cse454*v_tool_4 + cse457*v_tool_5;
  const double cse682 = cse458 + tool_inertia_kgm2*(c_tool*cse647 + cse441 + cse648*s_tool);
  const double cse683 = arm_length_m*(-cse472 + cse649*derived63 + cse650*tool_mass_kg) + c_tool*cse681 + cse494 + cse645*derived68 + cse648*derived67 + cse682*s_tool;
  const double cse476 = derived67*v_arm_2;
  const double cse477 = derived68*v_arm_4;
  const double cse478 = cse476 + cse477;
  const double cse481 = cse479 - cse480;
  const double cse483 = cse482 - derived68*v_arm_1;
  const double cse486 = cse484 + cse485;
  const double cse487 = -cse478*v_arm_1 + cse481*v_arm_2 - cse483*v_arm_4 + cse486*v_arm_5;
  const double cse684 = c_tool*cse682 + cse487 + cse647*segment_axial_inertia_kgm2 - cse681*s_tool;
  const double cse685 = boom_length_m*cse651 + c_arm*cse683 + cse517 + cse643*derived72 + cse644*derived73 + cse684*s_arm;
  const double cse500 = derived72*v_boom_4;
  const double cse501 = derived73*v_boom_2;
  const double cse502 = cse500 + cse501;
  const double cse504 = -cse503 + derived73*v_boom_1;
  const double cse506 = cse505 - derived72*v_boom_1;
  const double cse509 = cse507 + cse508;
  const double cse510 = -cse502*v_boom_1 + cse504*v_boom_2 - cse506*v_boom_4 + cse509*v_boom_5;
  const double cse686 = c_arm*cse684 + cse510 + cse646*segment_axial_inertia_kgm2 - cse683*s_arm;
  const double cse687 = -boom_pivot_height_m*cse652 + c_boom*cse686 - cse525 - cse638*derived77 + cse639*derived75 - cse685*s_boom;
  const double cse461 = -cse446*v_tool_0 - cse447*v_tool_0 + cse452*v_tool_3 + cse460*v_tool_2;
  const double cse462 = cse459*tool_length_m + cse461;
  const double cse490 = cse476*v_arm_0;
  const double cse491 = cse477*v_arm_0;
  const double cse513 = cse500*v_boom_0;
  const double cse514 = cse501*v_boom_0;
  const double cse526 = derived75*v_slew_0;
  const double cse528 = derived77*v_slew_4;
  const double cse529 = cse526*v_slew_2 + cse527*v_slew_5 - cse528*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double cse688 = -arm_length_m*cse671 - arm_length_m*cse673 - boom_length_m*cse677 - boom_length_m*cse678 + cse314*cse676 + cse315*cse679 + cse462 - cse490 - cse491 + cse493*v_arm_2 + cse497*v_arm_3 - cse513 - cse514 + cse516*v_boom_2 + cse520*v_boom_3 + cse529 + cse657*derived73 + cse658*derived75 + cse660*derived77 - cse662*derived72 - cse663*derived68 + cse665*derived61 + cse666*derived67 - cse669*derived63;
  const double cse530 = cse523 + cse524;
  const double cse531 = cse526 - cse528;
  const double cse534 = cse532 - cse533;
  const double cse536 = cse527 + cse535;
  const double cse537 = -cse530*v_slew_0 + cse531*v_slew_1 + cse534*v_slew_3 + cse536*v_slew_4;
  const double chassis_mass_kg = p[3];
  const double derived104 = p[251];
  const double front_axle_mass_kg = p[12];
  const double rear_axle_mass_kg = p[13];
  const double arm_com_m = p[68];
  const double cse689 = R_W_arm_00*arm_com_m + p_W_arm_0;
  const double boom_com_m = p[64];
  const double cse690 = R_W_boom_00*boom_com_m + p_W_boom_0;
  const double slew_com_height_m = p[57];
  const double cse691 = R_W_slew_02*slew_com_height_m + p_W_slew_0;
  const double tool_com_m = p[72];
  const double cse692 = R_W_tool_00*tool_com_m + p_W_tool_0;
  const double cse693 = R_W_arm_10*arm_com_m + p_W_arm_1;
  const double cse694 = R_W_boom_10*boom_com_m + p_W_boom_1;
  const double cse695 = R_W_slew_12*slew_com_height_m + p_W_slew_1;
  const double cse696 = R_W_tool_10*tool_com_m + p_W_tool_1;
  const double cse697 = R_W_arm_20*arm_com_m + p_W_arm_2;
  const double cse698 = R_W_boom_20*boom_com_m + p_W_boom_2;
  const double cse699 = R_W_slew_22*slew_com_height_m + p_W_slew_2;
  const double cse700 = R_W_tool_20*tool_com_m + p_W_tool_2;
  const double chassis_ixx_kgm2 = p[4];
  const double chassis_iyy_kgm2 = p[5];
  const double chassis_izz_kgm2 = p[6];
  const double derived78 = p[225];
  const double cse384 = cse165 + derived78;
  const double derived81 = p[228];
  const double cse394 = cse85 + derived81;
  const double axle_iyy_kgm2 = p[15];
  const double cse389 = axle_iyy_kgm2 + (cse167*cse167)*rear_axle_mass_kg;
  const double cse550 = cse389*v_rear_axle_1;
  const double cse386 = cse384*rear_axle_mass_kg;
  const double cse551 = cse386*v_rear_axle_0;
  const double cse552 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double axle_ixx_kgm2 = p[14];
  const double cse385 = axle_ixx_kgm2 + (cse384*cse384)*rear_axle_mass_kg;
  const double cse557 = cse385*v_rear_axle_0;
  const double cse559 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse399 = axle_iyy_kgm2 + (cse87*cse87)*front_axle_mass_kg;
  const double cse577 = cse399*v_front_axle_1;
  const double cse396 = cse394*front_axle_mass_kg;
  const double cse578 = cse396*v_front_axle_0;
  const double cse579 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse395 = axle_ixx_kgm2 + (cse394*cse394)*front_axle_mass_kg;
  const double cse584 = cse395*v_front_axle_0;
  const double cse586 = front_axle_mass_kg*v_front_axle_4;
  const double cse603 = cse174*rear_axle_mass_kg;
  const double cse605 = cse94*front_axle_mass_kg;
  const double axle_izz_kgm2 = p[16];
  const double cse701 = (0.5)*axle_izz_kgm2;
  const double cse702 = (0.5)*chassis_mass_kg;
  const double cse703 = (0.5)*segment_axial_inertia_kgm2;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse704 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse705 = (0.5)*arm_mass_kg*(v_arm_3*v_arm_3) + (0.5)*boom_mass_kg*(v_boom_3*v_boom_3) + (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + cse115*cse704 + cse149*cse704 + cse193*cse704 + cse223*cse704 + (0.5)*cse448*v_tool_2 + (0.5)*cse451*v_tool_1 - 0.5*cse454*v_tool_5 + (0.5)*cse457*v_tool_4 + (0.5)*cse478*v_arm_2 + (0.5)*cse481*v_arm_1 + (0.5)*cse483*v_arm_5 + (0.5)*cse486*v_arm_4 + (0.5)*cse502*v_boom_2 + (0.5)*cse504*v_boom_1 + (0.5)*cse506*v_boom_5 + (0.5)*cse509*v_boom_4 + (0.5)*cse530*v_slew_1 + (0.5)*cse531*v_slew_0 - 0.5*cse534*v_slew_4 + (0.5)*cse536*v_slew_3 + cse701*(v_front_axle_2*v_front_axle_2) + cse701*(v_rear_axle_2*v_rear_axle_2) + cse702*(vx_B_mps*vx_B_mps) + cse702*(vy_B_mps*vy_B_mps) + cse702*(vz_B_mps*vz_B_mps) + cse703*(v_arm_0*v_arm_0) + cse703*(v_boom_0*v_boom_0) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*slew_izz_kgm2*(v_slew_2*v_slew_2) + (0.5)*slew_mass_kg*(v_slew_5*v_slew_5) + (0.5)*tool_inertia_kgm2*(v_tool_0*v_tool_0) + (0.5)*tool_mass_kg*(v_tool_3*v_tool_3) + (0.5)*v_front_axle_0*(cse394*cse586 + cse584) + (0.5)*v_front_axle_1*(cse577 + cse579*cse87) + (0.5)*v_front_axle_4*(cse578 + cse586) + (0.5)*v_front_axle_slider_3*(cse579 + cse605) + (0.5)*v_rear_axle_0*(cse384*cse559 + cse557) + (0.5)*v_rear_axle_1*(cse167*cse552 + cse550) + (0.5)*v_rear_axle_4*(cse551 + cse559) + (0.5)*v_rear_axle_slider_3*(cse552 + cse603);
  const double brake_bristle_fl_rad = x[32];
  const double brake_bristle_fr_rad = x[33];
  const double brake_bristle_rl_rad = x[34];
  const double brake_bristle_rr_rad = x[35];
  const double brake_torque_fl_Nm = u[5];
  const double brake_torque_max_Nm = p[48];
  const double derived19 = p[166];
  const double cse128 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fl_Nm));
  const double brake_torque_fr_Nm = u[6];
  const double cse162 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_fr_Nm));
  const double brake_torque_rl_Nm = u[7];
  const double cse206 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rl_Nm));
  const double brake_torque_rr_Nm = u[8];
  const double cse236 = derived19*std::min(brake_torque_max_Nm, std::max(0.0, brake_torque_rr_Nm));
  const double cse706 = (0.5)*cyl_bristle_stiffness_npm;
  const double cse707 = (0.5)*tire_long_stiffness_npm;
  const double cse708 = (0.5)*tire_lat_stiffness_npm;
  const double cse709 = (0.5)*spring_rate_front_npm;
  const double cse710 = (0.5)*spring_rate_rear_npm;
  const double cse711 = ((1.0/4000000.0))*front_axle_heave_m;
  const double cse712 = -(1.0/4000000.0)*travel_compression_m;
  const double cse713 = ((1.0/8000000.0))*cse1;
  const double cse714 = cse711 + cse713;
  const double cse715 = ((1.0/4000000.0))*rear_axle_heave_m;
  const double cse716 = ((1.0/8000000.0))*cse35;
  const double cse717 = cse715 + cse716;
  const double derived105 = p[252];
  const double cse718 = (cse97*cse97)*derived105;
  const double cse719 = (cse131*cse131)*derived105;
  const double cse720 = (cse177*cse177)*derived105;
  const double cse721 = (cse209*cse209)*derived105;
  const double cse722 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse723 = -cse722;
  const double cse724 = 1000.0*arm_cyl_position_m;
  const double cse725 = 1000.0*boom_cyl_position_m;
  const double cse726 = 1000.0*tool_cyl_position_m;
  const double cse727 = 1000.0*joint_slew_rad;
  const double cse728 = (arm_bristle_m*arm_bristle_m)*cse706 - arm_mass_kg*(-cse689*derived83 + cse693*derived85 - cse697*derived84) + (boom_bristle_m*boom_bristle_m)*cse706 - boom_mass_kg*(-cse690*derived83 + cse694*derived85 - cse698*derived84) + (0.5)*(brake_bristle_fl_rad*brake_bristle_fl_rad)*cse128 + (0.5)*(brake_bristle_fr_rad*brake_bristle_fr_rad)*cse162 + (0.5)*(brake_bristle_rl_rad*brake_bristle_rl_rad)*cse206 + (0.5)*(brake_bristle_rr_rad*brake_bristle_rr_rad)*cse236 + bump_stop_rate_npm2*(((1.0/6.0))*(cse15*cse15*cse15) + ((1.0/6.0))*(cse16*std::sqrt(cse16)) - cse714 - cse722) + bump_stop_rate_npm2*(((1.0/6.0))*(cse41*cse41*cse41) + ((1.0/6.0))*(cse42*std::sqrt(cse42)) + cse712 + cse717) + bump_stop_rate_npm2*(((1.0/6.0))*(cse46*cse46*cse46) + ((1.0/6.0))*(cse47*std::sqrt(cse47)) - cse717 - cse722) + bump_stop_rate_npm2*(cse712 + cse714 + ((1.0/6.0))*(cse8*cse8*cse8) + ((1.0/6.0))*(cse9*std::sqrt(cse9))) + bump_stop_rate_npm2*(((1.0/6.0))*(cse27*cse27*cse27) + ((1.0/6.0))*(cse28*std::sqrt(cse28)) + cse711 + cse712 - cse713) + bump_stop_rate_npm2*(((1.0/6.0))*(cse30*cse30*cse30) + ((1.0/6.0))*(cse31*std::sqrt(cse31)) - cse711 + cse713 + cse723) + bump_stop_rate_npm2*(((1.0/6.0))*(cse57*cse57*cse57) + ((1.0/6.0))*(cse58*std::sqrt(cse58)) + cse712 + cse715 - cse716) + bump_stop_rate_npm2*(((1.0/6.0))*(cse60*cse60*cse60) + ((1.0/6.0))*(cse61*std::sqrt(cse61)) - cse715 + cse716 + cse723) - chassis_mass_kg*(-derived83*x_W_m - derived84*z_W_m + derived85*y_W_m) + cse24*cse709 + cse39*cse710 + cse5*cse709 + cse54*cse710 + cse706*(tool_bristle_m*tool_bristle_m) + cse707*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse707*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse707*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse707*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse708*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse708*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse708*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse708*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cylinder_stop_stiffness_npm*((0.25)*cse289 - 0.25*cse290*tool_cyl_position_m + (0.25)*cse291*cse293 + (0.25)*cse292 - (1.0/4000000.0)*std::asinh(cse726) + ((1.0/4000000.0))*std::asinh(cse726 - 1000.0*tool_cyl_stroke_m)) + cylinder_stop_stiffness_npm*(-0.25*arm_cyl_position_m*cse280 + (0.25)*cse279 + (0.25)*cse281*cse283 + (0.25)*cse282 - (1.0/4000000.0)*std::asinh(cse724) - (1.0/4000000.0)*std::asinh(1000.0*arm_cyl_stroke_m - cse724)) + cylinder_stop_stiffness_npm*(-0.25*boom_cyl_position_m*cse270 + (0.25)*cse269 + (0.25)*cse271*cse273 + (0.25)*cse272 - (1.0/4000000.0)*std::asinh(cse725) - (1.0/4000000.0)*std::asinh(1000.0*boom_cyl_stroke_m - cse725)) + derived12*((0.25)*cse718 + (0.25)*cse98*std::sqrt(cse718 + 10000.0) + 2500.0*std::asinh(((1.0/100.0))*cse98)) + derived12*((0.25)*cse132*std::sqrt(cse719 + 10000.0) + (0.25)*cse719 + 2500.0*std::asinh(((1.0/100.0))*cse132)) + derived12*((0.25)*cse178*std::sqrt(cse720 + 10000.0) + (0.25)*cse720 + 2500.0*std::asinh(((1.0/100.0))*cse178)) + derived12*((0.25)*cse210*std::sqrt(cse721 + 10000.0) + (0.25)*cse721 + 2500.0*std::asinh(((1.0/100.0))*cse210)) - front_axle_mass_kg*(-cse607*derived83 + cse609*derived85 - cse88*derived84) - rear_axle_mass_kg*(-cse168*derived84 - cse614*derived83 + cse616*derived85) + (0.5)*(slew_bristle_rad*slew_bristle_rad)*slew_bristle_stiffness_Nmprad - slew_mass_kg*(-cse691*derived83 + cse695*derived85 - cse699*derived84) + slew_stop_stiffness_Nmprad*((0.25)*cse299*cse301 + (0.25)*cse300 + (0.25)*cse302*cse304 + (0.25)*cse303 + ((1.0/4000000.0))*std::asinh(cse727 - 1000.0*slew_max_rad) - (1.0/4000000.0)*std::asinh(cse727 - 1000.0*slew_min_rad)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse25*std::sqrt(cse25)) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse40*std::sqrt(cse40)) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse55*std::sqrt(cse55)) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*(cse6*std::sqrt(cse6)) + (-1.0/3000000000000.0)) - tool_mass_kg*(-cse692*derived83 + cse696*derived85 - cse700*derived84);
  y[0] = x_W_m;  // chassis_x_W_m
  y[1] = y_W_m;  // chassis_y_W_m
  y[2] = z_W_m;  // chassis_z_W_m
  y[3] = roll_rad;  // chassis_roll_rad
  y[4] = pitch_rad;  // chassis_pitch_rad
  y[5] = yaw_rad;  // chassis_yaw_rad
  y[6] = cse67*vx_B_mps + cse70*vy_B_mps + cse73*vz_B_mps;  // chassis_vx_W_mps
  y[7] = cse74*vx_B_mps + cse75*vy_B_mps + cse76*vz_B_mps;  // chassis_vy_W_mps
  y[8] = cse77*vy_B_mps + cse78*vz_B_mps - s_pitch*vx_B_mps;  // chassis_vz_W_mps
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
  y[34] = cse606 + cse607;  // wheel_centre_fl_x_W_m
  y[35] = cse608 + cse609;  // wheel_centre_fl_y_W_m
  y[36] = cse89;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = -cse401 + cse610;  // wheel_centre_fl_y_C_m
  y[39] = cse611 + cse612;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse606 + cse607;  // wheel_centre_fr_x_W_m
  y[48] = -cse608 + cse609;  // wheel_centre_fr_y_W_m
  y[49] = cse129;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse401 - cse610;  // wheel_centre_fr_y_C_m
  y[52] = -cse611 + cse612;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse613 + cse614;  // wheel_centre_rl_x_W_m
  y[61] = cse615 + cse616;  // wheel_centre_rl_y_W_m
  y[62] = cse169;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = -cse391 + cse617;  // wheel_centre_rl_y_C_m
  y[65] = cse618 + cse619;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse613 + cse614;  // wheel_centre_rr_x_W_m
  y[74] = -cse615 + cse616;  // wheel_centre_rr_y_W_m
  y[75] = cse207;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse391 - cse617;  // wheel_centre_rr_y_C_m
  y[78] = -cse618 + cse619;  // wheel_centre_rr_z_C_m
  y[79] = cse621;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse620)/cse621;  // load_transfer_ratio
  y[81] = cse305;  // slew_bearing_x_W_m
  y[82] = cse306;  // slew_bearing_y_W_m
  y[83] = cse307;  // slew_bearing_z_W_m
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
  y[111] = slew_motor_torque_Nm;  // slew_actuator_force
  y[112] = slew_joint_torque_Nm;  // slew_joint_torque_Nm
  y[113] = p_A_boom_Pa;  // p_A_boom_Pa
  y[114] = p_B_boom_Pa;  // p_B_boom_Pa
  y[115] = Q_A_boom_m3ps;  // Q_A_boom_m3ps
  y[116] = Q_B_boom_m3ps;  // Q_B_boom_m3ps
  y[117] = valve_boom;  // valve_boom
  y[118] = Q_A_boom_m3ps*p_A_boom_Pa + Q_B_boom_m3ps*p_B_boom_Pa;  // hydraulic_power_boom_W
  y[119] = boom_piston_force_N;  // boom_actuator_force
  y[120] = boom_joint_torque_Nm;  // boom_joint_torque_Nm
  y[121] = p_A_arm_Pa;  // p_A_arm_Pa
  y[122] = p_B_arm_Pa;  // p_B_arm_Pa
  y[123] = Q_A_arm_m3ps;  // Q_A_arm_m3ps
  y[124] = Q_B_arm_m3ps;  // Q_B_arm_m3ps
  y[125] = valve_arm;  // valve_arm
  y[126] = Q_A_arm_m3ps*p_A_arm_Pa + Q_B_arm_m3ps*p_B_arm_Pa;  // hydraulic_power_arm_W
  y[127] = arm_piston_force_N;  // arm_actuator_force
  y[128] = arm_joint_torque_Nm;  // arm_joint_torque_Nm
  y[129] = p_A_tool_Pa;  // p_A_tool_Pa
  y[130] = p_B_tool_Pa;  // p_B_tool_Pa
  y[131] = Q_A_tool_m3ps;  // Q_A_tool_m3ps
  y[132] = Q_B_tool_m3ps;  // Q_B_tool_m3ps
  y[133] = valve_tool;  // valve_tool
  y[134] = Q_A_tool_m3ps*p_A_tool_Pa + Q_B_tool_m3ps*p_B_tool_Pa;  // hydraulic_power_tool_W
  y[135] = tool_piston_force_N;  // tool_actuator_force
  y[136] = tool_joint_torque_Nm;  // tool_joint_torque_Nm
  y[137] = p_supply_Pa;  // p_supply_Pa
  y[138] = pump_flow_m3ps;  // pump_flow_m3ps
  y[139] = relief_flow_m3ps;  // relief_flow_m3ps
  y[140] = pump_motor_speed_radps;  // pump_motor_speed_radps
  y[141] = p_supply_Pa*pump_flow_m3ps;  // hydraulic_power_pump_W
  y[142] = c_slew*cse626 + slew_bearing_x_m;  // tool_tip_x_C_m
  y[143] = cse626*s_slew + slew_bearing_y_m;  // tool_tip_y_C_m
  y[144] = cse627 + derived103;  // tool_tip_z_C_m
  y[145] = R_W_tool_00*tool_length_m + p_W_tool_0;  // tool_tip_x_W_m
  y[146] = R_W_tool_10*tool_length_m + p_W_tool_1;  // tool_tip_y_W_m
  y[147] = R_W_tool_20*tool_length_m + p_W_tool_2;  // tool_tip_z_W_m
  y[148] = R_W_slew_01*cse628 + R_W_tool_00*v_tool_3 + R_W_tool_02*cse629;  // tool_tip_vx_W_mps
  y[149] = R_W_slew_11*cse628 + R_W_tool_10*v_tool_3 + R_W_tool_12*cse629;  // tool_tip_vy_W_mps
  y[150] = R_W_slew_21*cse628 + R_W_tool_20*v_tool_3 + R_W_tool_22*cse629;  // tool_tip_vz_W_mps
  y[151] = cse626;  // tool_reach_m
  y[152] = boom_pivot_height_m + cse627;  // tool_height_m
  y[153] = joint_arm_rad + joint_boom_rad + joint_tool_rad;  // tool_pitch_rad
  y[154] = -c_slew*cse680 + cse653*s_slew;  // base_force_x_C_N
  y[155] = -c_slew*cse653 - cse680*s_slew;  // base_force_y_C_N
  y[156] = -c_boom*cse679 - cse541 - cse659*slew_mass_kg - cse676*s_boom;  // base_force_z_C_N
  y[157] = -c_slew*cse687 + cse688*s_slew;  // base_moment_x_C_Nm
  y[158] = -c_slew*cse688 - cse687*s_slew;  // base_moment_y_C_Nm
  y[159] = -boom_pivot_radius_m*cse652 - c_boom*cse685 - cse537 - cse641*slew_izz_kgm2 - cse686*s_boom;  // base_moment_z_C_Nm
  y[160] = derived104*(arm_mass_kg*cse689 + boom_mass_kg*cse690 + chassis_mass_kg*x_W_m + cse607*front_axle_mass_kg + cse614*rear_axle_mass_kg + cse691*slew_mass_kg + cse692*tool_mass_kg);  // machine_com_x_W_m
  y[161] = derived104*(arm_mass_kg*cse693 + boom_mass_kg*cse694 + chassis_mass_kg*y_W_m + cse609*front_axle_mass_kg + cse616*rear_axle_mass_kg + cse695*slew_mass_kg + cse696*tool_mass_kg);  // machine_com_y_W_m
  y[162] = derived104*(arm_mass_kg*cse697 + boom_mass_kg*cse698 + chassis_mass_kg*z_W_m + cse168*rear_axle_mass_kg + cse699*slew_mass_kg + cse700*tool_mass_kg + cse88*front_axle_mass_kg);  // machine_com_z_W_m
  y[163] = cse705;  // energy_kinetic_J
  y[164] = cse728;  // energy_potential_J
  y[165] = cse705 + cse728;  // energy_mechanical_J
}

void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept {
  double dx[kNumStates];
  derivatives_raw(t, x, u, p, dx);
  outputs_dx_raw(t, x, u, p, dx, y);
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
  const double derived75 = p[222];
  const double derived77 = p[224];
  const double s_boom = trig_sin[0];
  const double slew_izz_kgm2 = p[58];
  const double c_slew = trig_cos[1];
  const double wx_B_radps = x[6];
  const double cse285 = c_slew*wx_B_radps;
  const double s_slew = trig_sin[1];
  const double wy_B_radps = x[7];
  const double cse286 = s_slew*wy_B_radps;
  const double v_slew_0 = cse285 + cse286;
  const double cse287 = c_slew*wy_B_radps;
  const double cse288 = s_slew*wx_B_radps;
  const double v_slew_1 = cse287 - cse288;
  const double joint_slew_rate_radps = x[41];
  const double wz_B_radps = x[8];
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double vz_B_mps = x[11];
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse486 = derived75*v_slew_1;
  const double slew_bearing_z_m = p[55];
  const double vx_B_mps = x[9];
  const double vy_B_mps = x[10];
  const double cse289 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse287*slew_bearing_z_m - cse288*slew_bearing_z_m + cse289*wz_B_radps + s_slew*vy_B_mps;
  const double cse487 = derived77*v_slew_3;
  const double cse488 = cse486*v_slew_2 + cse487*v_slew_2 - derived77*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double cse400 = joint_slew_rate_radps*v_slew_1;
  const double ud0 = ud[0];
  const double cse557 = c_slew*ud0;
  const double ud1 = ud[1];
  const double cse558 = s_slew*ud1;
  const double cse559 = cse400 + cse557 + cse558;
  const double boom_mass_kg = p[63];
  const double derived72 = p[219];
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double boom_pivot_radius_m = p[60];
  const double cse292 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse292*v_slew_1 - s_boom*v_slew_3;
  const double cse470 = boom_mass_kg*v_boom_5;
  const double cse291 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse291*v_slew_1 + s_boom*v_slew_5;
  const double cse482 = boom_mass_kg*v_boom_3;
  const double joint_boom_rate_radps = x[42];
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double cse483 = derived72*v_boom_1;
  const double cse484 = -cse470*v_boom_0 + cse482*v_boom_2 + cse483*v_boom_0;
  const double cse560 = boom_pivot_height_m*cse559;
  const double ud10 = ud[10];
  const double ud2 = ud[2];
  const double cse561 = ud10 + ud2;
  const double cse290 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double cse406 = joint_slew_rate_radps*v_slew_3;
  const double cse562 = cse557*slew_bearing_z_m;
  const double cse563 = cse558*slew_bearing_z_m;
  const double ud3 = ud[3];
  const double derived83 = p[230];
  const double c_pitch = trig_cos[2];
  const double c_yaw = trig_cos[3];
  const double cse43 = c_pitch*c_yaw;
  const double derived84 = p[231];
  const double s_pitch = trig_sin[2];
  const double cse381 = derived84*s_pitch;
  const double derived85 = p[232];
  const double s_yaw = trig_sin[3];
  const double cse50 = c_pitch*s_yaw;
  const double cse382 = cse50*derived85;
  const double cse383 = -cse381 - cse382 + cse43*derived83;
  const double cse564 = cse383 + ud3;
  const double cse565 = cse564*s_slew;
  const double ud4 = ud[4];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double cse44 = c_roll*s_yaw;
  const double cse45 = -c_yaw*s_pitch*s_roll + cse44;
  const double cse47 = s_roll*s_yaw;
  const double cse48 = c_roll*c_yaw;
  const double cse51 = cse47*s_pitch + cse48;
  const double cse53 = c_pitch*s_roll;
  const double cse385 = cse53*derived84;
  const double cse566 = cse385 - cse45*derived83 - cse51*derived85 + ud4;
  const double cse567 = -c_slew*cse566 - cse290*ud2 + cse406 + cse562 + cse563 + cse565;
  const double cse568 = -boom_pivot_radius_m*cse561 + cse560 + cse567;
  const double cse569 = -cse568;
  const double cse409 = joint_boom_rate_radps*v_boom_0;
  const double cse570 = c_boom*cse561 - cse409 - cse559*s_boom;
  const double arm_mass_kg = p[67];
  const double derived63 = p[210];
  const double derived68 = p[215];
  const double tool_mass_kg = p[71];
  const double cse46 = -cse45;
  const double R_W_slew_01 = c_slew*cse46 - cse43*s_slew;
  const double tool_force_x_W_N = u[14];
  const double cse434 = R_W_slew_01*tool_force_x_W_N;
  const double R_W_slew_11 = c_slew*cse51 - cse50*s_slew;
  const double tool_force_y_W_N = u[15];
  const double cse435 = R_W_slew_11*tool_force_y_W_N;
  const double R_W_slew_21 = c_slew*cse53 + s_pitch*s_slew;
  const double tool_force_z_W_N = u[16];
  const double cse436 = R_W_slew_21*tool_force_z_W_N;
  const double c_arm = trig_cos[5];
  const double s_arm = trig_sin[5];
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double boom_length_m = p[62];
  const double cse293 = boom_length_m*v_boom_1;
  const double v_arm_5 = -c_arm*cse293 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse451 = arm_mass_kg*v_arm_5;
  const double v_arm_3 = c_arm*v_boom_3 - cse293*s_arm + s_arm*v_boom_5;
  const double cse463 = arm_mass_kg*v_arm_3;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double cse464 = derived68*v_arm_1;
  const double cse465 = -cse451*v_arm_0 + cse463*v_arm_2 + cse464*v_arm_0;
  const double c_tool = trig_cos[6];
  const double s_tool = trig_sin[6];
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double cse425 = derived63*v_tool_1;
  const double arm_length_m = p[66];
  const double cse294 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse294 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse426 = tool_mass_kg*v_tool_5;
  const double cse442 = cse426*v_tool_0;
  const double v_tool_3 = c_tool*v_arm_3 - cse294*s_tool + s_tool*v_arm_5;
  const double cse444 = tool_mass_kg*v_tool_3;
  const double cse550 = cse425*v_tool_0 - cse442 + cse444*v_tool_2;
  const double cse571 = boom_length_m*cse570 - cse568;
  const double cse413 = joint_arm_rate_radps*v_arm_0;
  const double cse408 = joint_boom_rate_radps*v_boom_2;
  const double cse572 = c_boom*cse559 + cse408 + cse561*s_boom;
  const double cse574 = c_arm*cse570 - cse413 - cse572*s_arm;
  const double cse417 = joint_tool_rate_radps*v_tool_0;
  const double cse412 = joint_arm_rate_radps*v_arm_2;
  const double cse573 = c_arm*cse572 + cse412 + cse570*s_arm;
  const double cse575 = c_tool*cse574 - cse417 - cse573*s_tool;
  const double cse576 = arm_length_m*cse574 + boom_length_m*cse570 + boom_pivot_radius_m*cse561 + c_slew*cse566 + cse290*ud2 - cse406 - cse560 - cse562 - cse563 - cse565;
  const double cse577 = arm_mass_kg*cse571 - cse434 - cse435 - cse436 + cse465 + cse550 + cse574*derived68 + cse575*derived63 + cse576*tool_mass_kg;
  const double cse578 = boom_mass_kg*cse569 + cse484 + cse570*derived72 + cse577;
  const double cse579 = -cse567;
  const double derived73 = p[220];
  const double cse469 = derived72*v_boom_5;
  const double cse472 = derived72*v_boom_2;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse479 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse480 = -cse469*v_boom_0 + cse472*v_boom_3 - cse479*v_boom_1 + derived73*v_boom_0*v_boom_1;
  const double derived67 = p[214];
  const double cse437 = cse434 + cse435 + cse436;
  const double cse443 = cse437 + cse442 - derived63*v_tool_0*v_tool_1 - tool_mass_kg*v_tool_2*v_tool_3;
  const double cse449 = derived67*v_arm_1;
  const double cse450 = derived68*v_arm_5;
  const double cse453 = derived68*v_arm_2;
  const double cse460 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse461 = cse449*v_arm_0 - cse450*v_arm_0 + cse453*v_arm_3 - cse460*v_arm_1;
  const double derived61 = p[208];
  const double tool_length_m = p[70];
  const double cse423 = derived61*v_tool_1;
  const double cse424 = derived63*v_tool_5;
  const double cse427 = derived63*v_tool_2;
  const double tool_inertia_kgm2 = p[73];
  const double cse431 = tool_inertia_kgm2*v_tool_0;
  const double cse438 = cse423*v_tool_0 - cse424*v_tool_0 + cse427*v_tool_3 - cse431*v_tool_1;
  const double cse439 = -cse437*tool_length_m + cse438;
  const double cse580 = cse439 + cse575*derived61 + cse576*derived63;
  const double cse416 = joint_tool_rate_radps*v_tool_2;
  const double v_slew_4 = c_slew*vy_B_mps - cse285*slew_bearing_z_m - cse286*slew_bearing_z_m + cse290*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double cse421 = derived61*v_tool_2;
  const double cse422 = derived63*v_tool_4;
  const double cse428 = tool_mass_kg*v_tool_4;
  const double cse429 = v_tool_1*(-cse421 - cse422) + v_tool_2*(cse423 - cse424) + v_tool_4*(cse425 - cse426) + v_tool_5*(cse427 + cse428);
  const double cse581 = cse429 + tool_inertia_kgm2*(c_tool*cse573 + cse416 + cse574*s_tool);
  const double cse582 = arm_length_m*(-cse443 + cse575*derived63 + cse576*tool_mass_kg) + c_tool*cse580 + cse461 + cse571*derived68 + cse574*derived67 + cse581*s_tool;
  const double cse447 = derived67*v_arm_2;
  const double cse448 = derived68*v_arm_4;
  const double cse452 = arm_mass_kg*v_arm_4;
  const double cse454 = v_arm_1*(-cse447 - cse448) + v_arm_2*(cse449 - cse450) + v_arm_4*(-cse451 + derived68*v_arm_1) + v_arm_5*(cse452 + cse453);
  const double cse583 = c_tool*cse581 + cse454 + cse573*segment_axial_inertia_kgm2 - cse580*s_tool;
  const double cse584 = boom_length_m*cse577 + c_arm*cse582 + cse480 + cse569*derived72 + cse570*derived73 + cse583*s_arm;
  const double cse467 = derived72*v_boom_4;
  const double cse468 = derived73*v_boom_2;
  const double cse471 = boom_mass_kg*v_boom_4;
  const double cse473 = v_boom_1*(-cse467 - cse468) + v_boom_2*(-cse469 + derived73*v_boom_1) + v_boom_4*(-cse470 + derived72*v_boom_1) + v_boom_5*(cse471 + cse472);
  const double cse585 = c_arm*cse583 + cse473 + cse572*segment_axial_inertia_kgm2 - cse582*s_arm;
  const double R_W_slew_00 = c_slew*cse43 + cse46*s_slew;
  const double cse49 = cse47 + cse48*s_pitch;
  const double R_W_slew_02 = cse49;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double R_W_slew_10 = c_slew*cse50 + cse51*s_slew;
  const double cse52 = -c_yaw*s_roll + cse44*s_pitch;
  const double R_W_slew_12 = cse52;
  const double R_W_boom_10 = R_W_slew_10*c_boom + R_W_slew_12*s_boom;
  const double R_W_boom_12 = -R_W_slew_10*s_boom + R_W_slew_12*c_boom;
  const double R_W_arm_10 = R_W_boom_10*c_arm + R_W_boom_12*s_arm;
  const double R_W_arm_12 = -R_W_boom_10*s_arm + R_W_boom_12*c_arm;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_20 = -c_slew*s_pitch + cse53*s_slew;
  const double cse54 = c_pitch*c_roll;
  const double R_W_slew_22 = cse54;
  const double R_W_boom_20 = R_W_slew_20*c_boom + R_W_slew_22*s_boom;
  const double R_W_boom_22 = -R_W_slew_20*s_boom + R_W_slew_22*c_boom;
  const double R_W_arm_20 = R_W_boom_20*c_arm + R_W_boom_22*s_arm;
  const double R_W_arm_22 = -R_W_boom_20*s_arm + R_W_boom_22*c_arm;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double cse430 = R_W_tool_02*tool_force_x_W_N + R_W_tool_12*tool_force_y_W_N + R_W_tool_22*tool_force_z_W_N;
  const double cse432 = -cse421*v_tool_0 - cse422*v_tool_0 + cse425*v_tool_3 + cse431*v_tool_2;
  const double cse433 = cse430*tool_length_m + cse432;
  const double cse457 = cse447*v_arm_0;
  const double cse458 = cse448*v_arm_0;
  const double cse476 = cse467*v_boom_0;
  const double cse477 = cse468*v_boom_0;
  const double cse489 = derived75*v_slew_0;
  const double cse490 = derived77*v_slew_1;
  const double cse491 = derived77*v_slew_4;
  const double cse492 = cse489*v_slew_2 + cse490*v_slew_5 - cse491*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double ud13 = ud[13];
  const double ud12 = ud[12];
  const double ud11 = ud[11];
  const double cse401 = joint_slew_rate_radps*v_slew_0;
  const double cse586 = s_slew*ud0;
  const double cse587 = -c_slew*ud1 + cse401 + cse586;
  const double cse588 = cse587 + ud11;
  const double cse589 = cse588 + ud12;
  const double cse590 = -cse589 - ud13;
  const double cse591 = -cse589;
  const double cse592 = -cse588;
  const double cse593 = -cse587;
  const double cse403 = joint_slew_rate_radps*v_slew_4;
  const double cse594 = c_slew*cse564 + c_slew*slew_bearing_z_m*ud1 + cse289*ud2 + cse403 + cse566*s_slew - cse586*slew_bearing_z_m;
  const double cse411 = -joint_boom_rate_radps*v_boom_3;
  const double ud5 = ud[5];
  const double cse388 = cse54*derived84;
  const double cse595 = cse388 + cse49*derived83 - cse52*derived85 - slew_bearing_x_m*ud1 + slew_bearing_y_m*ud0 + ud5;
  const double cse597 = c_boom*cse595 + cse292*cse593 + cse411 - cse594*s_boom;
  const double cse312 = boom_length_m*c_arm;
  const double cse415 = joint_arm_rate_radps*v_arm_3;
  const double cse410 = joint_boom_rate_radps*v_boom_5;
  const double cse596 = c_boom*cse594 + cse291*cse593 + cse410 + cse595*s_boom;
  const double cse598 = c_arm*cse597 - cse312*cse592 - cse415 - cse596*s_arm;
  const double cse420 = joint_tool_rate_radps*v_tool_3;
  const double cse599 = arm_length_m*cse591;
  const double cse310 = boom_length_m*s_arm;
  const double cse414 = joint_arm_rate_radps*v_arm_5;
  const double cse600 = c_arm*cse596 - cse310*cse592 + cse414 + cse597*s_arm;
  const double cse601 = c_tool*cse598 - c_tool*cse599 - cse420 - cse600*s_tool;
  const double cse445 = cse444*v_tool_1;
  const double cse446 = cse430 + cse445 - derived63*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double cse602 = -cse446 - cse590*derived63 + cse601*tool_mass_kg;
  const double cse603 = c_tool*cse602;
  const double cse418 = joint_tool_rate_radps*v_tool_5;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double R_W_tool_10 = R_W_arm_10*c_tool + R_W_arm_12*s_tool;
  const double R_W_tool_20 = R_W_arm_20*c_tool + R_W_arm_22*s_tool;
  const double cse440 = cse428*v_tool_2 + derived63*(v_tool_1*v_tool_1) + derived63*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse441 = R_W_tool_00*tool_force_x_W_N + R_W_tool_10*tool_force_y_W_N + R_W_tool_20*tool_force_z_W_N + cse440;
  const double cse604 = -cse441 + tool_mass_kg*(c_tool*cse600 + cse418 + cse598*s_tool - cse599*s_tool);
  const double cse605 = cse604*s_tool;
  const double cse481 = -boom_mass_kg*v_boom_1*v_boom_5 + cse471*v_boom_2 + derived72*(v_boom_1*v_boom_1) + derived72*(v_boom_2*v_boom_2);
  const double cse466 = cse452*v_arm_0 + cse453*v_arm_0 - cse463*v_arm_1;
  const double cse606 = arm_mass_kg*cse598 + cse466 - cse591*derived68 + cse603 + cse605;
  const double cse462 = -arm_mass_kg*v_arm_1*v_arm_5 + cse452*v_arm_2 + derived68*(v_arm_1*v_arm_1) + derived68*(v_arm_2*v_arm_2);
  const double cse607 = arm_mass_kg*cse600 + c_tool*cse604 - cse462 - cse602*s_tool;
  const double cse608 = boom_mass_kg*cse596 + c_arm*cse607 - cse481 - cse606*s_arm;
  const double cse609 = c_arm*cse606;
  const double cse610 = cse607*s_arm;
  const double cse485 = cse471*v_boom_0 + cse472*v_boom_0 - cse482*v_boom_1;
  const double cse611 = boom_mass_kg*cse597 + cse485 - cse592*derived72 + cse609 + cse610;
  const double cse493 = derived77*v_slew_0;
  const double slew_mass_kg = p[56];
  const double cse494 = slew_mass_kg*v_slew_4;
  const double cse495 = slew_mass_kg*v_slew_3;
  const double cse496 = v_slew_0*(-cse486 - cse487) + v_slew_1*(cse489 - cse491) + v_slew_3*(cse493 - cse494) + v_slew_4*(cse490 + cse495);
  const double cse497 = slew_mass_kg*v_slew_5;
  const double cse498 = cse493*v_slew_2 - cse494*v_slew_2 + cse497*v_slew_1;
  const double cse499 = cse490*v_slew_2 + cse495*v_slew_2 - cse497*v_slew_0;
  const double cse500 = cse494*v_slew_0 - cse495*v_slew_1 - derived77*(v_slew_0*v_slew_0) - derived77*(v_slew_1*v_slew_1);
  w[0] = -boom_pivot_height_m*cse578 + c_boom*cse585 - cse488 + cse559*derived75 - cse579*derived77 - cse584*s_boom;
  w[1] = -arm_length_m*cse603 - arm_length_m*cse605 - boom_length_m*cse609 - boom_length_m*cse610 + cse291*cse608 + cse292*cse611 + cse433 - cse457 - cse458 + cse460*v_arm_2 + cse464*v_arm_3 - cse476 - cse477 + cse479*v_boom_2 + cse483*v_boom_3 + cse492 + cse590*derived61 + cse591*derived67 + cse592*derived73 + cse593*derived75 + cse594*derived77 - cse597*derived72 - cse598*derived68 - cse601*derived63;
  w[2] = boom_pivot_radius_m*cse578 + c_boom*cse584 + cse496 + cse561*slew_izz_kgm2 + cse585*s_boom;
  w[3] = c_boom*cse608 + cse498 + cse593*derived77 + cse594*slew_mass_kg - cse611*s_boom;
  w[4] = cse499 - cse559*derived77 + cse578 + cse579*slew_mass_kg;
  w[5] = c_boom*cse611 + cse500 + cse595*slew_mass_kg + cse608*s_boom;
}

void mass_matrix_raw(double t, const double* x, const double* u, const double* p, double* M) noexcept {
  (void)t;
  (void)u;
  // sines and cosines of the 6 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[13], x[17], x[37], x[38], x[39], x[40], 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double axle_ixx_kgm2 = p[14];
  const double front_axle_mass_kg = p[12];
  const double derived81 = p[228];
  const double derived12 = p[159];
  const double derived1 = p[148];
  const double front_tire_static_N = derived1;  // [N] static load of one tire
  const double cse60 = derived12*front_tire_static_N;
  const double cse387 = cse60 + derived81;
  const double cse388 = axle_ixx_kgm2 + (cse387*cse387)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_00 = cse388;
  const double c_front_axle_roll = trig_cos[0];
  const double cse389 = cse387*front_axle_mass_kg;
  const double cse390 = c_front_axle_roll*cse389;
  const double Ic_front_axle_in_parent_04 = cse390;
  const double derived7 = p[154];
  const double front_axle_heave_m = x[12];
  const double cse18 = -front_axle_heave_m;
  const double cse55 = cse18 + derived7;
  const double s_front_axle_roll = trig_sin[0];
  const double cse392 = (s_front_axle_roll*s_front_axle_roll);
  const double cse393 = (c_front_axle_roll*c_front_axle_roll);
  const double Ic_front_axle_in_parent_44 = cse392*front_axle_mass_kg + cse393*front_axle_mass_kg;
  const double cse396 = Ic_front_axle_in_parent_04 + Ic_front_axle_in_parent_44*cse55;
  const double Ic_front_axle_slider_in_parent_00 = Ic_front_axle_in_parent_00 + Ic_front_axle_in_parent_04*cse55 + cse396*cse55;
  const double rear_axle_mass_kg = p[13];
  const double derived78 = p[225];
  const double derived3 = p[150];
  const double rear_tire_static_N = derived3;  // [N] static load of one tire
  const double cse134 = derived12*rear_tire_static_N;
  const double cse375 = cse134 + derived78;
  const double cse376 = axle_ixx_kgm2 + (cse375*cse375)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_00 = cse376;
  const double c_rear_axle_roll = trig_cos[1];
  const double cse377 = cse375*rear_axle_mass_kg;
  const double cse378 = c_rear_axle_roll*cse377;
  const double Ic_rear_axle_in_parent_04 = cse378;
  const double derived10 = p[157];
  const double rear_axle_heave_m = x[16];
  const double cse36 = -rear_axle_heave_m;
  const double cse57 = cse36 + derived10;
  const double s_rear_axle_roll = trig_sin[1];
  const double cse380 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse381 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ic_rear_axle_in_parent_44 = cse380*rear_axle_mass_kg + cse381*rear_axle_mass_kg;
  const double cse384 = Ic_rear_axle_in_parent_04 + Ic_rear_axle_in_parent_44*cse57;
  const double Ic_rear_axle_slider_in_parent_00 = Ic_rear_axle_in_parent_00 + Ic_rear_axle_in_parent_04*cse57 + cse384*cse57;
  const double c_slew = trig_cos[2];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double c_boom = trig_cos[3];
  const double s_boom = trig_sin[3];
  const double c_arm = trig_cos[4];
  const double s_arm = trig_sin[4];
  const double derived65 = p[212];
  const double s_tool = trig_sin[5];
  const double cse295 = (s_tool*s_tool);
  const double c_tool = trig_cos[5];
  const double derived66 = p[213];
  const double cse298 = c_tool*derived65;
  const double cse299 = -cse298 + derived66;
  const double cse300 = c_tool*cse299;
  const double Ic_tool_in_parent_15 = -cse295*derived65 + cse300;
  const double derived69 = p[216];
  const double cse313 = Ic_tool_in_parent_15 + derived69;
  const double boom_length_m = p[62];
  const double cse314 = boom_length_m*c_arm;
  const double tool_mass_kg = p[71];
  const double cse294 = (c_tool*c_tool);
  const double Ic_tool_in_parent_33 = cse294*tool_mass_kg + cse295*tool_mass_kg;
  const double arm_mass_kg = p[67];
  const double cse315 = Ic_tool_in_parent_33 + arm_mass_kg;
  const double cse316 = cse313 - cse314*cse315;
  const double Ic_tool_in_parent_13 = -cse298*s_tool - cse299*s_tool;
  const double cse318 = boom_length_m*s_arm;
  const double cse319 = Ic_tool_in_parent_13 - cse315*cse318;
  const double Ic_arm_in_parent_13 = c_arm*cse319 - cse316*s_arm;
  const double boom_pivot_height_m = p[61];
  const double boom_pivot_radius_m = p[60];
  const double cse290 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double Ic_arm_in_parent_33 = (c_arm*c_arm)*cse315 + cse315*(s_arm*s_arm);
  const double boom_mass_kg = p[63];
  const double cse334 = Ic_arm_in_parent_33 + boom_mass_kg;
  const double cse335 = Ic_arm_in_parent_13 + cse290*cse334;
  const double cse291 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse317 = c_arm*cse316;
  const double cse320 = cse319*s_arm;
  const double Ic_arm_in_parent_15 = cse317 + cse320;
  const double derived74 = p[221];
  const double cse336 = Ic_arm_in_parent_15 + derived74;
  const double cse337 = cse291*cse334 + cse336;
  const double Ic_boom_in_parent_15 = c_boom*cse337 + cse335*s_boom;
  const double Ic_boom_in_parent_33 = (c_boom*c_boom)*cse334 + cse334*(s_boom*s_boom);
  const double slew_mass_kg = p[56];
  const double cse340 = Ic_boom_in_parent_33 + slew_mass_kg;
  const double cse341 = -Ic_boom_in_parent_15*s_slew + cse340*slew_bearing_y_m;
  const double derived63 = p[210];
  const double cse297 = derived63*s_tool;
  const double Ic_tool_in_parent_04 = -cse297;
  const double cse303 = c_tool*derived63;
  const double cse304 = cse303 + derived65;
  const double Ic_tool_in_parent_24 = cse304;
  const double derived68 = p[215];
  const double cse311 = Ic_tool_in_parent_24 + derived68;
  const double cse312 = Ic_tool_in_parent_04*c_arm - cse311*s_arm;
  const double Ic_arm_in_parent_04 = cse312;
  const double derived62 = p[209];
  const double tool_inertia_kgm2 = p[73];
  const double derived61 = p[208];
  const double cse296 = c_tool*derived61;
  const double Ic_tool_in_parent_02 = c_tool*s_tool*tool_inertia_kgm2 - cse296*s_tool - derived62*s_tool;
  const double cse305 = Ic_tool_in_parent_02*s_arm;
  const double Ic_tool_in_parent_00 = cse294*tool_inertia_kgm2 + cse295*derived61;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse306 = Ic_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse307 = c_arm*cse306 - cse305;
  const double cse308 = Ic_tool_in_parent_02*c_arm;
  const double arm_length_m = p[66];
  const double Ic_tool_in_parent_22 = arm_length_m*cse304 + c_tool*(cse296 + derived62) + cse295*tool_inertia_kgm2;
  const double derived67 = p[214];
  const double cse309 = Ic_tool_in_parent_22 + derived67;
  const double cse310 = cse308 - cse309*s_arm;
  const double Ic_arm_in_parent_02 = boom_length_m*cse312 + c_arm*cse310 + cse307*s_arm;
  const double cse325 = Ic_arm_in_parent_02*s_boom;
  const double Ic_arm_in_parent_00 = c_arm*cse307 - cse310*s_arm;
  const double cse326 = Ic_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse327 = -Ic_arm_in_parent_04*boom_pivot_height_m + c_boom*cse326 - cse325;
  const double derived71 = p[218];
  const double Ic_arm_in_parent_44 = derived71;
  const double cse328 = Ic_arm_in_parent_44 + boom_mass_kg;
  const double derived70 = p[217];
  const double cse324 = Ic_tool_in_parent_04*s_arm + c_arm*cse311 + derived70;
  const double Ic_arm_in_parent_24 = cse324;
  const double derived72 = p[219];
  const double cse329 = Ic_arm_in_parent_24 + derived72;
  const double cse330 = Ic_arm_in_parent_04*c_boom - boom_pivot_height_m*cse328 - cse329*s_boom;
  const double Ic_arm_in_parent_22 = boom_length_m*cse324 + c_arm*(boom_length_m*cse311 + c_arm*cse309 + cse305) + s_arm*(Ic_tool_in_parent_04*boom_length_m + cse306*s_arm + cse308);
  const double derived73 = p[220];
  const double cse331 = Ic_arm_in_parent_22 + derived73;
  const double cse332 = Ic_arm_in_parent_02*c_boom - boom_pivot_height_m*cse329 - cse331*s_boom;
  const double Ic_boom_in_parent_00 = -boom_pivot_height_m*cse330 + c_boom*cse327 - cse332*s_boom;
  const double derived75 = p[222];
  const double cse342 = Ic_boom_in_parent_00 + derived75;
  const double Ic_boom_in_parent_04 = cse330;
  const double derived76 = p[223];
  const double cse343 = Ic_boom_in_parent_04 + derived76;
  const double cse344 = c_slew*cse342 - c_slew*cse343*slew_bearing_z_m;
  const double Ic_boom_in_parent_44 = cse328;
  const double cse345 = Ic_boom_in_parent_44 + slew_mass_kg;
  const double cse346 = c_slew*slew_bearing_z_m;
  const double cse347 = c_slew*cse343 - cse345*cse346;
  const double cse348 = c_slew*cse347;
  const double Ic_boom_in_parent_13 = c_boom*cse335 - cse337*s_boom;
  const double derived77 = p[224];
  const double cse349 = Ic_boom_in_parent_13 + derived77;
  const double cse350 = cse349*s_slew;
  const double cse351 = s_slew*slew_bearing_z_m;
  const double cse352 = -cse340*cse351 - cse350;
  const double cse353 = cse352*s_slew;
  const double cse333 = Ic_arm_in_parent_13*cse290;
  const double derived64 = p[211];
  const double cse301 = c_tool*derived62;
  const double cse302 = cse301 + derived61;
  const double Ic_tool_in_parent_11 = -arm_length_m*cse300 + cse295*derived64 + cse302;
  const double cse321 = Ic_tool_in_parent_13*s_arm;
  const double cse322 = boom_length_m*cse321;
  const double cse323 = -Ic_tool_in_parent_11 + cse322;
  const double Ic_arm_in_parent_11 = -boom_length_m*cse317 - boom_length_m*cse320 - cse313*cse314 - cse323 + derived67;
  const double cse338 = Ic_arm_in_parent_11 + derived73;
  const double Ic_boom_in_parent_11 = cse290*cse335 + cse291*cse336 + cse291*cse337 + cse333 + cse338;
  const double cse354 = Ic_boom_in_parent_11 + derived75;
  const double cse355 = Ic_boom_in_parent_15*slew_bearing_y_m - cse350*slew_bearing_z_m - cse354*s_slew;
  const double Ic_slew_in_parent_00 = c_slew*cse344 + cse341*slew_bearing_y_m - cse348*slew_bearing_z_m - cse353*slew_bearing_z_m - cse355*s_slew;
  const double chassis_ixx_kgm2 = p[4];
  const double cse391 = cse389*s_front_axle_roll;
  const double Ic_front_axle_in_parent_05 = cse391;
  const double cog_to_front_axle_m = p[8];
  const double Ic_front_axle_slider_in_parent_01 = -Ic_front_axle_in_parent_05*cog_to_front_axle_m;
  const double cse379 = cse377*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_05 = cse379;
  const double derived11 = p[158];
  const double Ic_rear_axle_slider_in_parent_01 = Ic_rear_axle_in_parent_05*derived11;
  const double slew_bearing_x_m = p[53];
  const double cse356 = c_slew*cse352;
  const double cse357 = cse347*s_slew;
  const double Ic_slew_in_parent_01 = c_slew*cse355 - cse341*slew_bearing_x_m + cse344*s_slew + cse356*slew_bearing_z_m - cse357*slew_bearing_z_m;
  const double cse555 = Ic_front_axle_slider_in_parent_01 + Ic_rear_axle_slider_in_parent_01 + Ic_slew_in_parent_01;
  const double Ic_front_axle_slider_in_parent_02 = cog_to_front_axle_m*cse396;
  const double derived9 = p[156];
  const double Ic_rear_axle_slider_in_parent_02 = cse384*derived9;
  const double cse288 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double cse289 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double Ic_boom_in_parent_02 = boom_pivot_radius_m*cse330 + c_boom*cse332 + cse327*s_boom;
  const double cse339 = Ic_arm_in_parent_04*s_boom + boom_pivot_radius_m*cse328 + c_boom*cse329;
  const double Ic_boom_in_parent_24 = cse339;
  const double cse358 = Ic_boom_in_parent_24*c_slew;
  const double cse359 = Ic_boom_in_parent_02*c_slew - cse358*slew_bearing_z_m;
  const double Ic_slew_in_parent_02 = cse288*cse352 + cse289*cse347 + cse359;
  const double cse556 = Ic_front_axle_slider_in_parent_02 + Ic_rear_axle_slider_in_parent_02 + Ic_slew_in_parent_02;
  const double Ic_slew_in_parent_03 = cse356 - cse357;
  const double Ic_front_axle_slider_in_parent_04 = cse396;
  const double Ic_rear_axle_slider_in_parent_04 = cse384;
  const double Ic_slew_in_parent_04 = cse348 + cse353;
  const double cse557 = Ic_front_axle_slider_in_parent_04 + Ic_rear_axle_slider_in_parent_04 + Ic_slew_in_parent_04;
  const double Ic_slew_in_parent_05 = cse341;
  const double cse558 = Ic_front_axle_in_parent_05 + Ic_rear_axle_in_parent_05 + Ic_slew_in_parent_05;
  const double cse559 = cse388 + cse390*cse55;
  const double cse560 = cse376 + cse378*cse57;
  const double cse561 = -Ic_arm_in_parent_15 + derived72;
  const double cse562 = -Ic_arm_in_parent_13*s_boom + c_boom*cse561;
  const double cse563 = -Ic_arm_in_parent_13*c_boom - cse561*s_boom;
  const double cse564 = cse563*s_slew;
  const double derived90 = p[237];
  const double cse565 = -Ic_arm_in_parent_11 + cse291*cse561 - cse333 + derived90;
  const double cse566 = cse562*slew_bearing_y_m - cse564*slew_bearing_z_m - cse565*s_slew;
  const double cse567 = -Ic_tool_in_parent_15 + derived68;
  const double cse568 = c_arm*cse567 - cse321;
  const double cse569 = -Ic_tool_in_parent_13*c_arm - cse567*s_arm;
  const double cse570 = c_boom*cse568 + cse569*s_boom;
  const double cse571 = c_boom*cse569 - cse568*s_boom;
  const double cse572 = cse571*s_slew;
  const double derived91 = p[238];
  const double cse573 = boom_length_m*c_arm*cse567;
  const double cse574 = cse290*cse569 + cse291*cse568 + cse323 - cse573 + derived91;
  const double cse575 = cse570*slew_bearing_y_m - cse572*slew_bearing_z_m - cse574*s_slew;
  const double cse576 = c_arm*cse303 - cse297*s_arm;
  const double cse577 = -c_arm*cse297 - cse303*s_arm;
  const double cse578 = c_boom*cse576 + cse577*s_boom;
  const double cse579 = c_boom*cse577 - cse576*s_boom;
  const double cse580 = cse579*s_slew;
  const double derived93 = p[240];
  const double derived92 = p[239];
  const double cse581 = derived92*s_arm*s_tool;
  const double cse582 = c_arm*c_tool*derived92;
  const double cse583 = cse290*cse577 + cse291*cse576 - cse301 + cse581 - cse582 + derived93;
  const double cse584 = cse578*slew_bearing_y_m - cse580*slew_bearing_z_m - cse583*s_slew;
  const double axle_izz_kgm2 = p[16];
  const double axle_iyy_kgm2 = p[15];
  const double derived13 = p[160];
  const double cse61 = cse60 - derived13;
  const double cse62 = -cse61;
  const double cse394 = axle_iyy_kgm2 + (cse62*cse62)*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_11 = axle_izz_kgm2*cse392 + cse393*cse394;
  const double cse395 = cse62*front_axle_mass_kg;
  const double Ic_front_axle_in_parent_13 = c_front_axle_roll*cse395;
  const double derived6 = p[153];
  const double cse54 = derived6 + front_axle_heave_m;
  const double derived82 = p[229];
  const double cse397 = Ic_front_axle_in_parent_44*derived82;
  const double cse398 = Ic_front_axle_in_parent_13 + cse54*front_axle_mass_kg;
  const double Ic_front_axle_slider_in_parent_11 = Ic_front_axle_in_parent_11 + Ic_front_axle_in_parent_13*cse54 + cse397 + cse398*cse54;
  const double derived20 = p[167];
  const double cse135 = cse134 - derived20;
  const double cse136 = -cse135;
  const double cse382 = axle_iyy_kgm2 + (cse136*cse136)*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_11 = axle_izz_kgm2*cse380 + cse381*cse382;
  const double cse383 = cse136*rear_axle_mass_kg;
  const double Ic_rear_axle_in_parent_13 = c_rear_axle_roll*cse383;
  const double derived79 = p[226];
  const double derived8 = p[155];
  const double cse56 = derived8 + rear_axle_heave_m;
  const double cse385 = Ic_rear_axle_in_parent_13 + cse56*rear_axle_mass_kg;
  const double Ic_rear_axle_slider_in_parent_11 = Ic_rear_axle_in_parent_11 + Ic_rear_axle_in_parent_13*cse56 + Ic_rear_axle_in_parent_44*derived79 + cse385*cse56;
  const double cse360 = Ic_boom_in_parent_15*c_slew - cse340*slew_bearing_x_m;
  const double cse361 = c_slew*cse349;
  const double cse362 = cse340*cse346 + cse361;
  const double cse363 = c_slew*cse362;
  const double cse364 = cse343*s_slew - cse345*cse351;
  const double cse365 = cse364*s_slew;
  const double Ic_slew_in_parent_11 = c_slew*(-Ic_boom_in_parent_15*slew_bearing_x_m + c_slew*cse354 + cse361*slew_bearing_z_m) - cse360*slew_bearing_x_m + cse363*slew_bearing_z_m - cse365*slew_bearing_z_m + s_slew*(cse342*s_slew - cse343*s_slew*slew_bearing_z_m);
  const double chassis_iyy_kgm2 = p[5];
  const double Ic_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*cse394*s_front_axle_roll;
  const double Ic_front_axle_in_parent_23 = cse395*s_front_axle_roll;
  const double Ic_front_axle_slider_in_parent_12 = Ic_front_axle_in_parent_12 + Ic_front_axle_in_parent_23*cse54;
  const double Ic_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*cse382*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_23 = cse383*s_rear_axle_roll;
  const double Ic_rear_axle_slider_in_parent_12 = Ic_rear_axle_in_parent_12 + Ic_rear_axle_in_parent_23*cse56;
  const double cse366 = Ic_boom_in_parent_24*s_slew;
  const double cse367 = Ic_boom_in_parent_02*s_slew - cse366*slew_bearing_z_m;
  const double Ic_slew_in_parent_12 = cse288*cse362 + cse289*cse364 + cse367;
  const double cse585 = Ic_front_axle_slider_in_parent_12 + Ic_rear_axle_slider_in_parent_12 + Ic_slew_in_parent_12;
  const double Ic_front_axle_slider_in_parent_13 = cse398;
  const double Ic_rear_axle_slider_in_parent_13 = cse385;
  const double Ic_slew_in_parent_13 = cse363 - cse365;
  const double cse586 = Ic_front_axle_slider_in_parent_13 + Ic_rear_axle_slider_in_parent_13 + Ic_slew_in_parent_13;
  const double Ic_slew_in_parent_14 = c_slew*cse364 + cse362*s_slew;
  const double cse399 = Ic_front_axle_in_parent_44*cog_to_front_axle_m;
  const double cse400 = -cse399;
  const double Ic_front_axle_slider_in_parent_15 = cse400;
  const double cse386 = Ic_rear_axle_in_parent_44*derived11;
  const double Ic_rear_axle_slider_in_parent_15 = cse386;
  const double Ic_slew_in_parent_15 = cse360;
  const double cse587 = Ic_front_axle_slider_in_parent_15 + Ic_rear_axle_slider_in_parent_15 + Ic_slew_in_parent_15;
  const double derived87 = p[234];
  const double cse588 = cse387*derived87;
  const double cse589 = -cse588*s_front_axle_roll;
  const double derived88 = p[235];
  const double cse590 = cse375*derived88*s_rear_axle_roll;
  const double cse591 = c_slew*cse563;
  const double cse592 = c_slew*cse565 - cse562*slew_bearing_x_m + cse591*slew_bearing_z_m;
  const double cse593 = c_slew*cse571;
  const double cse594 = c_slew*cse574 - cse570*slew_bearing_x_m + cse593*slew_bearing_z_m;
  const double cse595 = c_slew*cse579;
  const double cse596 = c_slew*cse583 - cse578*slew_bearing_x_m + cse595*slew_bearing_z_m;
  const double Ic_front_axle_in_parent_22 = axle_izz_kgm2*cse393 + cse392*cse394;
  const double Ic_front_axle_slider_in_parent_22 = Ic_front_axle_in_parent_22 + cse397;
  const double Ic_rear_axle_in_parent_22 = axle_izz_kgm2*cse381 + cse380*cse382;
  const double derived80 = p[227];
  const double Ic_rear_axle_slider_in_parent_22 = Ic_rear_axle_in_parent_22 + Ic_rear_axle_in_parent_44*derived80;
  const double cse368 = Ic_boom_in_parent_24 + cse289*cse345;
  const double Ic_boom_in_parent_22 = boom_pivot_radius_m*cse339 + c_boom*(boom_pivot_radius_m*cse329 + c_boom*cse331 + cse325) + s_boom*(Ic_arm_in_parent_02*c_boom + Ic_arm_in_parent_04*boom_pivot_radius_m + cse326*s_boom);
  const double slew_izz_kgm2 = p[58];
  const double cse369 = Ic_boom_in_parent_22 + slew_izz_kgm2;
  const double cse370 = Ic_boom_in_parent_24*cse289 + cse369;
  const double Ic_slew_in_parent_22 = (cse288*cse288)*cse340 + cse289*cse368 + cse370;
  const double chassis_izz_kgm2 = p[6];
  const double cse371 = cse288*cse340;
  const double Ic_slew_in_parent_23 = c_slew*cse371 - cse368*s_slew;
  const double cse597 = Ic_front_axle_in_parent_23 + Ic_rear_axle_in_parent_23 + Ic_slew_in_parent_23;
  const double Ic_front_axle_slider_in_parent_24 = cse399;
  const double Ic_rear_axle_slider_in_parent_24 = Ic_rear_axle_in_parent_44*derived9;
  const double Ic_slew_in_parent_24 = c_slew*cse368 + cse371*s_slew;
  const double cse598 = Ic_front_axle_slider_in_parent_24 + Ic_rear_axle_slider_in_parent_24 + Ic_slew_in_parent_24;
  const double cse599 = c_front_axle_roll*cse588;
  const double derived89 = p[236];
  const double cse600 = c_rear_axle_roll*cse375*derived89;
  const double cse601 = cse288*cse563;
  const double cse602 = cse288*cse571;
  const double cse603 = cse288*cse579;
  const double cse372 = (c_slew*c_slew);
  const double cse373 = (s_slew*s_slew);
  const double Ic_slew_in_parent_33 = cse340*cse372 + cse345*cse373;
  const double derived86 = p[233];
  const double cse374 = c_slew*s_slew;
  const double Ic_slew_in_parent_34 = cse340*cse374 - cse345*cse374;
  const double cse604 = -cse366;
  const double Ic_slew_in_parent_44 = cse340*cse373 + cse345*cse372;
  const double chassis_mass_kg = p[3];
  const double cse605 = Ic_front_axle_in_parent_44 + Ic_rear_axle_in_parent_44 + chassis_mass_kg;
  const double Ic_slew_in_parent_55 = cse340;
  const double cse606 = Ic_tool_in_parent_11 + derived67;
  const double cse607 = -cse322 + cse573 + cse606;
  const double cse608 = cse302 - cse581 + cse582;
  M[0] = Ic_front_axle_slider_in_parent_00 + Ic_rear_axle_slider_in_parent_00 + Ic_slew_in_parent_00 + chassis_ixx_kgm2;
  M[1] = cse555;
  M[2] = cse556;
  M[3] = Ic_slew_in_parent_03;
  M[4] = cse557;
  M[5] = cse558;
  M[6] = Ic_front_axle_in_parent_05;
  M[7] = cse559;
  M[8] = Ic_rear_axle_in_parent_05;
  M[9] = cse560;
  M[10] = cse359;
  M[11] = cse566;
  M[12] = cse575;
  M[13] = cse584;
  M[14] = cse555;
  M[15] = Ic_front_axle_slider_in_parent_11 + Ic_rear_axle_slider_in_parent_11 + Ic_slew_in_parent_11 + chassis_iyy_kgm2;
  M[16] = cse585;
  M[17] = cse586;
  M[18] = Ic_slew_in_parent_14;
  M[19] = cse587;
  M[20] = cse400;
  M[21] = cse589;
  M[22] = cse386;
  M[23] = cse590;
  M[24] = cse367;
  M[25] = cse592;
  M[26] = cse594;
  M[27] = cse596;
  M[28] = cse556;
  M[29] = cse585;
  M[30] = Ic_front_axle_slider_in_parent_22 + Ic_rear_axle_slider_in_parent_22 + Ic_slew_in_parent_22 + chassis_izz_kgm2;
  M[31] = cse597;
  M[32] = cse598;
  M[33] = 0.0;
  M[34] = 0.0;
  M[35] = cse599;
  M[36] = 0.0;
  M[37] = cse600;
  M[38] = cse370;
  M[39] = cse601;
  M[40] = cse602;
  M[41] = cse603;
  M[42] = Ic_slew_in_parent_03;
  M[43] = cse586;
  M[44] = cse597;
  M[45] = Ic_slew_in_parent_33 + derived86;
  M[46] = Ic_slew_in_parent_34;
  M[47] = 0.0;
  M[48] = 0.0;
  M[49] = 0.0;
  M[50] = 0.0;
  M[51] = 0.0;
  M[52] = cse604;
  M[53] = cse591;
  M[54] = cse593;
  M[55] = cse595;
  M[56] = cse557;
  M[57] = Ic_slew_in_parent_14;
  M[58] = cse598;
  M[59] = Ic_slew_in_parent_34;
  M[60] = Ic_slew_in_parent_44 + cse605;
  M[61] = 0.0;
  M[62] = 0.0;
  M[63] = cse390;
  M[64] = 0.0;
  M[65] = cse378;
  M[66] = cse358;
  M[67] = cse564;
  M[68] = cse572;
  M[69] = cse580;
  M[70] = cse558;
  M[71] = cse587;
  M[72] = 0.0;
  M[73] = 0.0;
  M[74] = 0.0;
  M[75] = Ic_slew_in_parent_55 + cse605;
  M[76] = Ic_front_axle_in_parent_44;
  M[77] = cse391;
  M[78] = Ic_rear_axle_in_parent_44;
  M[79] = cse379;
  M[80] = 0.0;
  M[81] = cse562;
  M[82] = cse570;
  M[83] = cse578;
  M[84] = Ic_front_axle_in_parent_05;
  M[85] = cse400;
  M[86] = 0.0;
  M[87] = 0.0;
  M[88] = 0.0;
  M[89] = Ic_front_axle_in_parent_44;
  M[90] = Ic_front_axle_in_parent_44;
  M[91] = cse391;
  M[92] = 0.0;
  M[93] = 0.0;
  M[94] = 0.0;
  M[95] = 0.0;
  M[96] = 0.0;
  M[97] = 0.0;
  M[98] = cse559;
  M[99] = cse589;
  M[100] = cse599;
  M[101] = 0.0;
  M[102] = cse390;
  M[103] = cse391;
  M[104] = cse391;
  M[105] = cse388;
  M[106] = 0.0;
  M[107] = 0.0;
  M[108] = 0.0;
  M[109] = 0.0;
  M[110] = 0.0;
  M[111] = 0.0;
  M[112] = Ic_rear_axle_in_parent_05;
  M[113] = cse386;
  M[114] = 0.0;
  M[115] = 0.0;
  M[116] = 0.0;
  M[117] = Ic_rear_axle_in_parent_44;
  M[118] = 0.0;
  M[119] = 0.0;
  M[120] = Ic_rear_axle_in_parent_44;
  M[121] = cse379;
  M[122] = 0.0;
  M[123] = 0.0;
  M[124] = 0.0;
  M[125] = 0.0;
  M[126] = cse560;
  M[127] = cse590;
  M[128] = cse600;
  M[129] = 0.0;
  M[130] = cse378;
  M[131] = cse379;
  M[132] = 0.0;
  M[133] = 0.0;
  M[134] = cse379;
  M[135] = cse376;
  M[136] = 0.0;
  M[137] = 0.0;
  M[138] = 0.0;
  M[139] = 0.0;
  M[140] = cse359;
  M[141] = cse367;
  M[142] = cse370;
  M[143] = cse604;
  M[144] = cse358;
  M[145] = 0.0;
  M[146] = 0.0;
  M[147] = 0.0;
  M[148] = 0.0;
  M[149] = 0.0;
  M[150] = cse369;
  M[151] = 0.0;
  M[152] = 0.0;
  M[153] = 0.0;
  M[154] = cse566;
  M[155] = cse592;
  M[156] = cse601;
  M[157] = cse591;
  M[158] = cse564;
  M[159] = cse562;
  M[160] = 0.0;
  M[161] = 0.0;
  M[162] = 0.0;
  M[163] = 0.0;
  M[164] = 0.0;
  M[165] = cse338;
  M[166] = cse607;
  M[167] = cse608;
  M[168] = cse575;
  M[169] = cse594;
  M[170] = cse602;
  M[171] = cse593;
  M[172] = cse572;
  M[173] = cse570;
  M[174] = 0.0;
  M[175] = 0.0;
  M[176] = 0.0;
  M[177] = 0.0;
  M[178] = 0.0;
  M[179] = cse607;
  M[180] = cse606;
  M[181] = cse302;
  M[182] = cse584;
  M[183] = cse596;
  M[184] = cse603;
  M[185] = cse595;
  M[186] = cse580;
  M[187] = cse578;
  M[188] = 0.0;
  M[189] = 0.0;
  M[190] = 0.0;
  M[191] = 0.0;
  M[192] = 0.0;
  M[193] = cse608;
  M[194] = cse302;
  M[195] = derived61;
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
  const double derived83 = p[230];
  const double derived84 = p[231];
  const double derived85 = p[232];
  const double c_yaw = trig_cos[2];
  const double s_pitch = trig_sin[3];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double s_yaw = trig_sin[2];
  const double cse44 = c_roll*s_yaw;
  const double cse45 = c_yaw*s_pitch*s_roll - cse44;
  const double cse46 = s_roll*s_yaw;
  const double cse47 = c_roll*c_yaw;
  const double cse50 = cse46*s_pitch + cse47;
  const double c_pitch = trig_cos[3];
  const double cse52 = c_pitch*s_roll;
  const double cse384 = cse45*derived83 - cse50*derived85 + cse52*derived84;
  const double cse385 = cse384 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_v2_4 = cse385;
  const double cse48 = cse46 + cse47*s_pitch;
  const double cse51 = -c_yaw*s_roll + cse44*s_pitch;
  const double cse53 = c_pitch*c_roll;
  const double cse386 = cse48*derived83 - cse51*derived85 + cse53*derived84;
  const double a_front_axle_slider_v2_5 = cse386;
  const double s_front_axle_roll = trig_sin[1];
  const double front_axle_roll_rate_radps = x[15];
  const double cog_to_front_axle_m = p[8];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double derived7 = p[154];
  const double front_axle_heave_m = x[12];
  const double cse18 = -front_axle_heave_m;
  const double cse55 = cse18 + derived7;
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse55*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double cse389 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_v2_4 = a_front_axle_slider_v2_4*c_front_axle_roll + a_front_axle_slider_v2_5*s_front_axle_roll + cse389;
  const double front_axle_mass_kg = p[12];
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double derived13 = p[160];
  const double derived12 = p[159];
  const double derived1 = p[148];
  const double front_tire_static_N = derived1;  // [N] static load of one tire
  const double cse60 = derived12*front_tire_static_N;
  const double cse61 = cse60 - derived13;
  const double cse62 = -cse61;
  const double cse68 = cse62*v_front_axle_1;
  const double vx_B_mps = x[9];
  const double derived6 = p[153];
  const double cse54 = derived6 + front_axle_heave_m;
  const double v_front_axle_slider_3 = cse54*wy_B_radps + vx_B_mps;
  const double cse511 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse512 = cse511*v_front_axle_2;
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double cse517 = front_axle_mass_kg*v_front_axle_5;
  const double cse523 = cse517*v_front_axle_0;
  const double f_front_axle_v2_4 = a_front_axle_v2_4*front_axle_mass_kg + cse512 - cse523 + cse68*front_axle_mass_kg*v_front_axle_2;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double cse390 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_v2_5 = -a_front_axle_slider_v2_4*s_front_axle_roll + a_front_axle_slider_v2_5*c_front_axle_roll - cse390;
  const double derived81 = p[228];
  const double cse369 = cse60 + derived81;
  const double cse371 = cse369*front_axle_mass_kg;
  const double cse518 = front_axle_mass_kg*v_front_axle_4;
  const double cse524 = cse511*v_front_axle_1;
  const double cse375 = cse62*front_axle_mass_kg;
  const double cse525 = cse375*(v_front_axle_1*v_front_axle_1);
  const double cse526 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_v2_5 = a_front_axle_v2_5*front_axle_mass_kg + cse371*cse526 + cse518*v_front_axle_0 - cse524 - cse525;
  const double f_front_axle_slider_v2_4 = c_front_axle_roll*f_front_axle_v2_4 - f_front_axle_v2_5*s_front_axle_roll;
  const double axle_izz_kgm2 = p[16];
  const double axle_iyy_kgm2 = p[15];
  const double cse374 = axle_iyy_kgm2 + (cse62*cse62)*front_axle_mass_kg;
  const double cse513 = -axle_izz_kgm2*v_front_axle_1*v_front_axle_2 + cse371*v_front_axle_0*v_front_axle_5 + cse374*v_front_axle_1*v_front_axle_2 + cse512*cse62;
  const double cse539 = a_front_axle_v2_4*cse369*front_axle_mass_kg - cse513;
  const double f_front_axle_v2_0 = cse539;
  const double c_rear_axle_roll = trig_cos[5];
  const double rear_axle_heave_rate_mps = x[18];
  const double cse392 = cse384 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_v2_4 = cse392;
  const double a_rear_axle_slider_v2_5 = cse386;
  const double s_rear_axle_roll = trig_sin[5];
  const double rear_axle_roll_rate_radps = x[19];
  const double derived9 = p[156];
  const double derived10 = p[157];
  const double rear_axle_heave_m = x[16];
  const double cse36 = -rear_axle_heave_m;
  const double cse57 = cse36 + derived10;
  const double v_rear_axle_slider_4 = cse57*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[158];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double cse395 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_v2_4 = a_rear_axle_slider_v2_4*c_rear_axle_roll + a_rear_axle_slider_v2_5*s_rear_axle_roll + cse395;
  const double rear_axle_mass_kg = p[13];
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double derived20 = p[167];
  const double derived3 = p[150];
  const double rear_tire_static_N = derived3;  // [N] static load of one tire
  const double cse134 = derived12*rear_tire_static_N;
  const double cse135 = cse134 - derived20;
  const double cse136 = -cse135;
  const double cse142 = cse136*v_rear_axle_1;
  const double derived8 = p[155];
  const double cse56 = derived8 + rear_axle_heave_m;
  const double v_rear_axle_slider_3 = cse56*wy_B_radps + vx_B_mps;
  const double cse487 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse488 = cse487*v_rear_axle_2;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double cse493 = rear_axle_mass_kg*v_rear_axle_5;
  const double cse499 = cse493*v_rear_axle_0;
  const double f_rear_axle_v2_4 = a_rear_axle_v2_4*rear_axle_mass_kg + cse142*rear_axle_mass_kg*v_rear_axle_2 + cse488 - cse499;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double cse396 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_v2_5 = -a_rear_axle_slider_v2_4*s_rear_axle_roll + a_rear_axle_slider_v2_5*c_rear_axle_roll - cse396;
  const double derived78 = p[225];
  const double cse360 = cse134 + derived78;
  const double cse362 = cse360*rear_axle_mass_kg;
  const double cse494 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse500 = cse487*v_rear_axle_1;
  const double cse366 = cse136*rear_axle_mass_kg;
  const double cse501 = cse366*(v_rear_axle_1*v_rear_axle_1);
  const double cse502 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_v2_5 = a_rear_axle_v2_5*rear_axle_mass_kg + cse362*cse502 + cse494*v_rear_axle_0 - cse500 - cse501;
  const double f_rear_axle_slider_v2_4 = c_rear_axle_roll*f_rear_axle_v2_4 - f_rear_axle_v2_5*s_rear_axle_roll;
  const double cse365 = axle_iyy_kgm2 + (cse136*cse136)*rear_axle_mass_kg;
  const double cse489 = -axle_izz_kgm2*v_rear_axle_1*v_rear_axle_2 + cse136*cse488 + cse362*v_rear_axle_0*v_rear_axle_5 + cse365*v_rear_axle_1*v_rear_axle_2;
  const double cse536 = a_rear_axle_v2_4*cse360*rear_axle_mass_kg - cse489;
  const double f_rear_axle_v2_0 = cse536;
  const double joint_slew_rate_radps = x[41];
  const double cse286 = c_slew*wy_B_radps;
  const double s_slew = trig_sin[0];
  const double cse287 = s_slew*wx_B_radps;
  const double v_slew_1 = cse286 - cse287;
  const double cse397 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_v2_0 = cse397;
  const double slew_bearing_z_m = p[55];
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double cse288 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse286*slew_bearing_z_m - cse287*slew_bearing_z_m + cse288*wz_B_radps + s_slew*vy_B_mps;
  const double cse380 = derived84*s_pitch;
  const double cse49 = c_pitch*s_yaw;
  const double cse381 = cse49*derived85;
  const double cse399 = c_pitch*c_yaw*derived83 - cse380 - cse381;
  const double cse401 = c_slew*cse384 - cse399*s_slew - joint_slew_rate_radps*v_slew_3;
  const double a_slew_v2_4 = cse401;
  const double boom_pivot_height_m = p[61];
  const double c_boom = trig_cos[6];
  const double derived75 = p[222];
  const double derived77 = p[224];
  const double joint_boom_rate_radps = x[42];
  const double s_boom = trig_sin[6];
  const double cse284 = c_slew*wx_B_radps;
  const double cse285 = s_slew*wy_B_radps;
  const double v_slew_0 = cse284 + cse285;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse402 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_v2_0 = a_slew_v2_0*c_boom + cse402;
  const double c_arm = trig_cos[7];
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse403 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_v2_2 = -a_slew_v2_0*s_boom - cse403;
  const double s_arm = trig_sin[7];
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse406 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_v2_0 = a_boom_v2_0*c_arm + a_boom_v2_2*s_arm + cse406;
  const double c_tool = trig_cos[8];
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse407 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_v2_2 = -a_boom_v2_0*s_arm + a_boom_v2_2*c_arm - cse407;
  const double s_tool = trig_sin[8];
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse410 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_v2_0 = a_arm_v2_0*c_tool + a_arm_v2_2*s_tool + cse410;
  const double tool_inertia_kgm2 = p[73];
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double arm_length_m = p[66];
  const double boom_length_m = p[62];
  const double boom_pivot_radius_m = p[60];
  const double cse289 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double v_slew_4 = c_slew*vy_B_mps - cse284*slew_bearing_z_m - cse285*slew_bearing_z_m + cse289*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse290 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse290*v_slew_1 + s_boom*v_slew_5;
  const double cse291 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse291*v_slew_1 - s_boom*v_slew_3;
  const double cse292 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse292*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse292 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse293 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse293 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double derived61 = p[208];
  const double cse415 = derived61*v_tool_2;
  const double derived63 = p[210];
  const double cse416 = derived63*v_tool_4;
  const double cse417 = derived61*v_tool_1;
  const double cse418 = derived63*v_tool_5;
  const double cse419 = derived63*v_tool_1;
  const double tool_mass_kg = p[71];
  const double cse420 = tool_mass_kg*v_tool_5;
  const double cse421 = derived63*v_tool_2;
  const double cse422 = tool_mass_kg*v_tool_4;
  const double cse423 = v_tool_1*(-cse415 - cse416) + v_tool_2*(cse417 - cse418) + v_tool_4*(cse419 - cse420) + v_tool_5*(cse421 + cse422);
  const double f_tool_v2_0 = a_tool_v2_0*tool_inertia_kgm2 + cse423;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse411 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_v2_2 = -a_arm_v2_0*s_tool + a_arm_v2_2*c_tool - cse411;
  const double a_boom_v2_4 = -a_slew_v2_0*boom_pivot_height_m + a_slew_v2_4;
  const double a_arm_v2_4 = a_boom_v2_2*boom_length_m + a_boom_v2_4;
  const double a_tool_v2_4 = a_arm_v2_2*arm_length_m + a_arm_v2_4;
  const double v_tool_3 = c_tool*v_arm_3 - cse293*s_tool + s_tool*v_arm_5;
  const double cse425 = tool_inertia_kgm2*v_tool_0;
  const double cse428 = cse417*v_tool_0 - cse418*v_tool_0 + cse421*v_tool_3 - cse425*v_tool_1;
  const double f_tool_v2_2 = a_tool_v2_2*derived61 + a_tool_v2_4*derived63 + cse428;
  const double segment_axial_inertia_kgm2 = p[74];
  const double derived68 = p[215];
  const double derived67 = p[214];
  const double cse433 = derived67*v_arm_2;
  const double cse434 = derived68*v_arm_4;
  const double cse435 = derived67*v_arm_1;
  const double cse436 = derived68*v_arm_5;
  const double arm_mass_kg = p[67];
  const double cse437 = arm_mass_kg*v_arm_5;
  const double cse438 = arm_mass_kg*v_arm_4;
  const double cse439 = derived68*v_arm_2;
  const double cse440 = v_arm_1*(-cse433 - cse434) + v_arm_2*(cse435 - cse436) + v_arm_4*(-cse437 + derived68*v_arm_1) + v_arm_5*(cse438 + cse439);
  const double f_arm_v2_0 = a_arm_v2_0*segment_axial_inertia_kgm2 + c_tool*f_tool_v2_0 + cse440 - f_tool_v2_2*s_tool;
  const double cse430 = cse420*v_tool_0;
  const double cse431 = tool_mass_kg*v_tool_3;
  const double f_tool_v2_4 = a_tool_v2_2*derived63 + a_tool_v2_4*tool_mass_kg + cse419*v_tool_0 - cse430 + cse431*v_tool_2;
  const double cse444 = cse435*v_arm_0 - cse436*v_arm_0 + cse439*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_1;
  const double f_arm_v2_2 = a_arm_v2_2*derived67 + a_arm_v2_4*derived68 + arm_length_m*f_tool_v2_4 + c_tool*f_tool_v2_2 + cse444 + f_tool_v2_0*s_tool;
  const double derived72 = p[219];
  const double derived73 = p[220];
  const double cse449 = derived72*v_boom_4;
  const double cse450 = derived73*v_boom_2;
  const double cse451 = derived72*v_boom_5;
  const double boom_mass_kg = p[63];
  const double cse452 = boom_mass_kg*v_boom_5;
  const double cse453 = boom_mass_kg*v_boom_4;
  const double cse454 = derived72*v_boom_2;
  const double cse455 = v_boom_1*(-cse449 - cse450) + v_boom_2*(-cse451 + derived73*v_boom_1) + v_boom_4*(-cse452 + derived72*v_boom_1) + v_boom_5*(cse453 + cse454);
  const double f_boom_v2_0 = a_boom_v2_0*segment_axial_inertia_kgm2 + c_arm*f_arm_v2_0 + cse455 - f_arm_v2_2*s_arm;
  const double cse446 = arm_mass_kg*v_arm_3;
  const double cse447 = -cse437*v_arm_0 + cse446*v_arm_2 + derived68*v_arm_0*v_arm_1;
  const double f_arm_v2_4 = a_arm_v2_2*derived68 + a_arm_v2_4*arm_mass_kg + cse447 + f_tool_v2_4;
  const double cse459 = -cse451*v_boom_0 + cse454*v_boom_3 + derived73*v_boom_0*v_boom_1 - segment_axial_inertia_kgm2*v_boom_0*v_boom_1;
  const double f_boom_v2_2 = a_boom_v2_2*derived73 + a_boom_v2_4*derived72 + boom_length_m*f_arm_v2_4 + c_arm*f_arm_v2_2 + cse459 + f_arm_v2_0*s_arm;
  const double cse461 = boom_mass_kg*v_boom_3;
  const double cse462 = -cse452*v_boom_0 + cse461*v_boom_2 + derived72*v_boom_0*v_boom_1;
  const double f_boom_v2_4 = a_boom_v2_2*derived72 + a_boom_v2_4*boom_mass_kg + cse462 + f_arm_v2_4;
  const double slew_izz_kgm2 = p[58];
  const double cse464 = derived75*v_slew_1;
  const double cse465 = derived77*v_slew_3;
  const double cse466 = cse464*v_slew_2 + cse465*v_slew_2 - derived77*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_v2_0 = a_slew_v2_0*derived75 - a_slew_v2_4*derived77 - boom_pivot_height_m*f_boom_v2_4 + c_boom*f_boom_v2_0 - cse466 - f_boom_v2_2*s_boom;
  const double cse398 = -joint_slew_rate_radps*v_slew_0;
  const double a_slew_v2_1 = cse398;
  const double cse400 = c_slew*cse399 + cse384*s_slew + joint_slew_rate_radps*v_slew_4;
  const double a_slew_v2_3 = cse400;
  const double a_slew_v2_5 = cse386;
  const double cse405 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_v2_5 = a_slew_v2_1*cse291 - a_slew_v2_3*s_boom + a_slew_v2_5*c_boom + cse405;
  const double cse404 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_v2_3 = a_slew_v2_1*cse290 + a_slew_v2_3*c_boom + a_slew_v2_5*s_boom + cse404;
  const double cse311 = boom_length_m*c_arm;
  const double cse409 = joint_arm_rate_radps*v_arm_3;
  const double a_arm_v2_5 = -a_boom_v2_3*s_arm + a_boom_v2_5*c_arm - a_slew_v2_1*cse311 - cse409;
  const double cse309 = boom_length_m*s_arm;
  const double cse408 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_v2_3 = a_boom_v2_3*c_arm + a_boom_v2_5*s_arm - a_slew_v2_1*cse309 + cse408;
  const double cse414 = joint_tool_rate_radps*v_tool_3;
  const double cse527 = a_slew_v2_1*arm_length_m;
  const double a_tool_v2_5 = -a_arm_v2_3*s_tool + a_arm_v2_5*c_tool - c_tool*cse527 - cse414;
  const double cse426 = -cse415*v_tool_0 - cse416*v_tool_0 + cse419*v_tool_3 + cse425*v_tool_2;
  const double cse528 = a_slew_v2_1*derived61 - a_tool_v2_5*derived63 + cse426;
  const double f_tool_v2_1 = cse528;
  const double cse443 = cse433*v_arm_0 + cse434*v_arm_0 - derived68*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse432 = cse431*v_tool_1;
  const double f_tool_v2_5 = -a_slew_v2_1*derived63 + a_tool_v2_5*tool_mass_kg + cse421*v_tool_0 + cse422*v_tool_0 - cse432;
  const double cse529 = c_tool*f_tool_v2_5;
  const double cse412 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_v2_3 = a_arm_v2_3*c_tool + a_arm_v2_5*s_tool + cse412 - cse527*s_tool;
  const double cse429 = cse422*v_tool_2 + derived63*(v_tool_1*v_tool_1) + derived63*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double f_tool_v2_3 = a_tool_v2_3*tool_mass_kg - cse429;
  const double cse530 = f_tool_v2_3*s_tool;
  const double cse531 = a_arm_v2_5*derived68 - a_slew_v2_1*derived67 + arm_length_m*cse529 + arm_length_m*cse530 + cse443 - f_tool_v2_1;
  const double f_arm_v2_1 = -cse531;
  const double cse458 = cse449*v_boom_0 + cse450*v_boom_0 - derived72*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse448 = cse438*v_arm_0 + cse439*v_arm_0 - cse446*v_arm_1;
  const double f_arm_v2_5 = a_arm_v2_5*arm_mass_kg - a_slew_v2_1*derived68 + cse448 + cse529 + cse530;
  const double cse532 = c_arm*f_arm_v2_5;
  const double cse445 = -arm_mass_kg*v_arm_1*v_arm_5 + cse438*v_arm_2 + derived68*(v_arm_1*v_arm_1) + derived68*(v_arm_2*v_arm_2);
  const double f_arm_v2_3 = a_arm_v2_3*arm_mass_kg + c_tool*f_tool_v2_3 - cse445 - f_tool_v2_5*s_tool;
  const double cse533 = f_arm_v2_3*s_arm;
  const double cse534 = a_boom_v2_5*derived72 - a_slew_v2_1*derived73 + boom_length_m*cse532 + boom_length_m*cse533 + cse458 - f_arm_v2_1;
  const double f_boom_v2_1 = -cse534;
  const double cse460 = -boom_mass_kg*v_boom_1*v_boom_5 + cse453*v_boom_2 + derived72*(v_boom_1*v_boom_1) + derived72*(v_boom_2*v_boom_2);
  const double f_boom_v2_3 = a_boom_v2_3*boom_mass_kg + c_arm*f_arm_v2_3 - cse460 - f_arm_v2_5*s_arm;
  const double cse463 = cse453*v_boom_0 + cse454*v_boom_0 - cse461*v_boom_1;
  const double f_boom_v2_5 = a_boom_v2_5*boom_mass_kg - a_slew_v2_1*derived72 + cse463 + cse532 + cse533;
  const double cse467 = derived75*v_slew_0;
  const double cse468 = derived77*v_slew_1;
  const double cse469 = derived77*v_slew_4;
  const double cse470 = cse467*v_slew_2 + cse468*v_slew_5 - cse469*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_v2_1 = a_slew_v2_1*derived75 + a_slew_v2_3*derived77 + cse290*f_boom_v2_3 + cse291*f_boom_v2_5 + cse470 + f_boom_v2_1;
  const double slew_mass_kg = p[56];
  const double cse472 = slew_mass_kg*v_slew_4;
  const double cse473 = slew_mass_kg*v_slew_3;
  const double cse478 = cse472*v_slew_0 - cse473*v_slew_1 - derived77*(v_slew_0*v_slew_0) - derived77*(v_slew_1*v_slew_1);
  const double f_slew_v2_5 = a_slew_v2_5*slew_mass_kg + c_boom*f_boom_v2_5 + cse478 + f_boom_v2_3*s_boom;
  const double cse542 = wy_B_radps*wz_B_radps;
  const double cse475 = slew_mass_kg*v_slew_5;
  const double cse477 = cse468*v_slew_2 + cse473*v_slew_2 - cse475*v_slew_0;
  const double f_slew_v2_4 = -a_slew_v2_0*derived77 + a_slew_v2_4*slew_mass_kg + cse477 + f_boom_v2_4;
  const double cse543 = c_slew*f_slew_v2_4;
  const double cse471 = derived77*v_slew_0;
  const double cse476 = cse471*v_slew_2 - cse472*v_slew_2 + cse475*v_slew_1;
  const double f_slew_v2_3 = a_slew_v2_1*derived77 + a_slew_v2_3*slew_mass_kg + c_boom*f_boom_v2_3 + cse476 - f_boom_v2_5*s_boom;
  const double cse544 = f_slew_v2_3*s_slew;
  const double chassis_ixx_kgm2 = p[4];
  const double cse387 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_v2_1 = cse387;
  const double axle_ixx_kgm2 = p[14];
  const double cse370 = axle_ixx_kgm2 + (cse369*cse369)*front_axle_mass_kg;
  const double cse516 = v_front_axle_0*v_front_axle_2;
  const double cse519 = cse518*v_front_axle_2;
  const double cse520 = -axle_izz_kgm2*cse516 + cse369*cse519 + cse370*cse516 + cse517*cse68;
  const double cse43 = c_pitch*c_yaw;
  const double cse382 = -cse380 - cse381 + cse43*derived83;
  const double cse383 = cse382 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_v2_3 = cse383;
  const double cse540 = a_front_axle_slider_v2_3*front_axle_mass_kg;
  const double f_front_axle_v2_1 = a_front_axle_v2_1*cse374 + cse520 + cse540*cse62;
  const double cse388 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_v2_2 = cse388;
  const double cse65 = cse62*v_front_axle_0;
  const double cse521 = v_front_axle_0*(cse369*cse511 - cse370*v_front_axle_1) + v_front_axle_1*(cse374*v_front_axle_0 - cse518*cse62) + v_front_axle_4*(-cse371*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse518 + cse65*front_axle_mass_kg);
  const double f_front_axle_v2_2 = a_front_axle_v2_2*axle_izz_kgm2 + cse521;
  const double f_front_axle_slider_v2_1 = c_front_axle_roll*f_front_axle_v2_1 - f_front_axle_v2_2*s_front_axle_roll;
  const double cse541 = c_front_axle_roll*f_front_axle_v2_5 + f_front_axle_v2_4*s_front_axle_roll;
  const double f_front_axle_slider_v2_5 = cse541;
  const double cse522 = cse371*cse516;
  const double f_front_axle_v2_3 = a_front_axle_v2_1*cse375 + cse517*v_front_axle_1 - cse519 - cse522 + cse540;
  const double cse393 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_v2_1 = cse393;
  const double cse361 = axle_ixx_kgm2 + (cse360*cse360)*rear_axle_mass_kg;
  const double cse492 = v_rear_axle_0*v_rear_axle_2;
  const double cse495 = cse494*v_rear_axle_2;
  const double cse496 = -axle_izz_kgm2*cse492 + cse142*cse493 + cse360*cse495 + cse361*cse492;
  const double cse391 = cse382 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_v2_3 = cse391;
  const double cse537 = a_rear_axle_slider_v2_3*rear_axle_mass_kg;
  const double f_rear_axle_v2_1 = a_rear_axle_v2_1*cse365 + cse136*cse537 + cse496;
  const double cse394 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_v2_2 = cse394;
  const double cse139 = cse136*v_rear_axle_0;
  const double cse497 = v_rear_axle_0*(cse360*cse487 - cse361*v_rear_axle_1) + v_rear_axle_1*(-cse136*cse494 + cse365*v_rear_axle_0) + v_rear_axle_4*(-cse362*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(cse139*rear_axle_mass_kg - cse494);
  const double f_rear_axle_v2_2 = a_rear_axle_v2_2*axle_izz_kgm2 + cse497;
  const double f_rear_axle_slider_v2_1 = c_rear_axle_roll*f_rear_axle_v2_1 - f_rear_axle_v2_2*s_rear_axle_roll;
  const double cse538 = c_rear_axle_roll*f_rear_axle_v2_5 + f_rear_axle_v2_4*s_rear_axle_roll;
  const double f_rear_axle_slider_v2_5 = cse538;
  const double cse498 = cse362*cse492;
  const double f_rear_axle_v2_3 = a_rear_axle_v2_1*cse366 + cse493*v_rear_axle_1 - cse495 - cse498 + cse537;
  const double cse545 = c_slew*f_slew_v2_3;
  const double cse546 = wx_B_radps*wz_B_radps;
  const double cse547 = f_slew_v2_4*s_slew;
  const double f_front_axle_slider_v2_2 = c_front_axle_roll*f_front_axle_v2_2 + f_front_axle_v2_1*s_front_axle_roll;
  const double f_rear_axle_slider_v2_2 = c_rear_axle_roll*f_rear_axle_v2_2 + f_rear_axle_v2_1*s_rear_axle_roll;
  const double cse474 = v_slew_0*(-cse464 - cse465) + v_slew_1*(cse467 - cse469) + v_slew_3*(cse471 - cse472) + v_slew_4*(cse468 + cse473);
  const double cse535 = boom_pivot_radius_m*f_boom_v2_4 + c_boom*f_boom_v2_2 + cse474 + f_boom_v2_0*s_boom;
  const double f_slew_v2_2 = cse535;
  const double cse548 = wx_B_radps*wy_B_radps;
  const double chassis_mass_kg = p[3];
  const double cse549 = chassis_mass_kg*vz_B_mps;
  const double cse550 = chassis_mass_kg*wz_B_radps;
  c[0] = c_slew*f_slew_v2_0 - chassis_iyy_kgm2*cse542 + chassis_izz_kgm2*cse542 - cse543*slew_bearing_z_m - cse544*slew_bearing_z_m + cse55*f_front_axle_slider_v2_4 + cse57*f_rear_axle_slider_v2_4 + f_front_axle_v2_0 + f_rear_axle_v2_0 - f_slew_v2_1*s_slew + f_slew_v2_5*slew_bearing_y_m;
  c[1] = c_slew*f_slew_v2_1 + chassis_ixx_kgm2*cse546 - chassis_izz_kgm2*cse546 - cog_to_front_axle_m*f_front_axle_slider_v2_5 + cse54*f_front_axle_v2_3 + cse545*slew_bearing_z_m - cse547*slew_bearing_z_m + cse56*f_rear_axle_v2_3 + derived11*f_rear_axle_slider_v2_5 + f_front_axle_slider_v2_1 + f_rear_axle_slider_v2_1 + f_slew_v2_0*s_slew - f_slew_v2_5*slew_bearing_x_m;
  c[2] = -chassis_ixx_kgm2*cse548 + chassis_iyy_kgm2*cse548 + cog_to_front_axle_m*f_front_axle_slider_v2_4 + cse288*f_slew_v2_3 + cse289*f_slew_v2_4 + derived9*f_rear_axle_slider_v2_4 + f_front_axle_slider_v2_2 + f_rear_axle_slider_v2_2 + f_slew_v2_2;
  c[3] = chassis_mass_kg*cse399 + cse545 - cse547 + cse549*wy_B_radps - cse550*vy_B_mps + f_front_axle_v2_3 + f_rear_axle_v2_3;
  c[4] = chassis_mass_kg*cse384 + cse543 + cse544 - cse549*wx_B_radps + cse550*vx_B_mps + f_front_axle_slider_v2_4 + f_rear_axle_slider_v2_4;
  c[5] = chassis_mass_kg*cse386 - chassis_mass_kg*vx_B_mps*wy_B_radps + chassis_mass_kg*vy_B_mps*wx_B_radps + f_front_axle_slider_v2_5 + f_rear_axle_slider_v2_5 + f_slew_v2_5;
  c[6] = cse541;
  c[7] = cse539;
  c[8] = cse538;
  c[9] = cse536;
  c[10] = cse535;
  c[11] = cse534;
  c[12] = cse531;
  c[13] = -cse528;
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
  };
  return kInfo;
}

}  // namespace vmsim::gen::plant
