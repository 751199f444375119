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
  const double tool_inertia_kgm2 = p[73];
  const double cse60 = (tool_com_m*tool_com_m)*tool_mass_kg + tool_inertia_kgm2;
  const double arm_length_m = p[66];
  const double cse61 = tool_com_m*tool_mass_kg;
  const double arm_com_m = p[68];
  const double arm_inertia_kgm2 = p[69];
  const double cse62 = (arm_com_m*arm_com_m)*arm_mass_kg + arm_inertia_kgm2;
  const double cse63 = arm_com_m*arm_mass_kg;
  const double boom_length_m = p[62];
  const double boom_com_m = p[64];
  const double cse64 = boom_com_m*boom_mass_kg;
  const double boom_pivot_height_m = p[61];
  const double boom_inertia_kgm2 = p[65];
  const double cse65 = (boom_com_m*boom_com_m)*boom_mass_kg + boom_inertia_kgm2;
  const double boom_pivot_radius_m = p[60];
  const double slew_com_height_m = p[57];
  const double slew_ixx_kgm2 = p[59];
  const double cse66 = slew_com_height_m*slew_mass_kg;
  const double slew_bearing_z_m = p[55];
  const double axle_ixx_kgm2 = p[14];
  const double cse67 = cse22*rear_axle_mass_kg;
  const double axle_iyy_kgm2 = p[15];
  const double cse68 = cse20*front_axle_mass_kg;
  const double road_grade_rad = p[1];
  const double road_bank_rad = p[2];
  const double cse69 = gravity_mps2*std::cos(road_grade_rad);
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
  const double cse70 = chassis_mass_kg + front_axle_mass_kg + rear_axle_mass_kg;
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
  p[205] = arm_length_m*cse61;  // derived58
  p[206] = cse61;  // derived59
  p[207] = (arm_length_m*arm_length_m)*tool_mass_kg;  // derived60
  p[208] = arm_length_m*tool_mass_kg;  // derived61
  p[209] = -cse61;  // derived62
  p[210] = cse62;  // derived63
  p[211] = cse63;  // derived64
  p[212] = -cse63;  // derived65
  p[213] = boom_length_m*cse4;  // derived66
  p[214] = cse4;  // derived67
  p[215] = cse64;  // derived68
  p[216] = -boom_pivot_height_m*cse5;  // derived69
  p[217] = cse65;  // derived70
  p[218] = -cse64;  // derived71
  p[219] = boom_pivot_radius_m*cse5;  // derived72
  p[220] = cse5;  // derived73
  p[221] = (slew_com_height_m*slew_com_height_m)*slew_mass_kg + slew_ixx_kgm2;  // derived74
  p[222] = -cse66;  // derived75
  p[223] = cse66;  // derived76
  p[224] = cse6*slew_bearing_z_m;  // derived77
  p[225] = cse6;  // derived78
  p[226] = axle_ixx_kgm2 + (cse22*cse22)*rear_axle_mass_kg;  // derived79
  p[227] = cse67;  // derived80
  p[228] = axle_iyy_kgm2 + (cse23*cse23)*rear_axle_mass_kg;  // derived81
  p[229] = cse23*rear_axle_mass_kg;  // derived82
  p[230] = (cse1*cse1);  // derived83
  p[231] = (cse0*cse0);  // derived84
  p[232] = axle_ixx_kgm2 + (cse20*cse20)*front_axle_mass_kg;  // derived85
  p[233] = cse68;  // derived86
  p[234] = axle_iyy_kgm2 + (cse21*cse21)*front_axle_mass_kg;  // derived87
  p[235] = cse21*front_axle_mass_kg;  // derived88
  p[236] = (cog_to_front_axle_m*cog_to_front_axle_m);  // derived89
  p[237] = gravity_mps2*std::sin(road_grade_rad);  // derived90
  p[238] = cse69*std::cos(road_bank_rad);  // derived91
  p[239] = cse69*std::sin(road_bank_rad);  // derived92
  p[240] = (tire_rolling_radius_m*tire_rolling_radius_m);  // derived93
  p[241] = (slip_speed_threshold_mps*slip_speed_threshold_mps);  // derived94
  p[242] = (tire_cornering_stiffness_per_load*tire_cornering_stiffness_per_load);  // derived95
  p[243] = (tire_slip_stiffness_per_load*tire_slip_stiffness_per_load);  // derived96
  p[244] = (1.0/(tire_standstill_speed_mps*tire_standstill_speed_mps));  // derived97
  p[245] = (1.0/brake_presliding_angle_rad);  // derived98
  p[246] = tire_rolling_radius_m*tire_rolling_resistance;  // derived99
  p[247] = (1.0/wheel_spin_inertia_kgm2);  // derived100
  p[248] = (valve_laminar_pressure_Pa*valve_laminar_pressure_Pa);  // derived101
  p[249] = valve_leak_opening - 0.5*valve_overlap;  // derived102
  p[250] = cse70;  // derived103
  p[251] = cog_to_front_axle_m*cse68;  // derived104
  p[252] = cse1*cse67;  // derived105
  p[253] = cse0*cse67;  // derived106
  p[254] = -cse65;  // derived107
  p[255] = -cse62;  // derived108
  p[256] = boom_length_m*cse61;  // derived109
  p[257] = -cse60;  // derived110
  p[258] = (1.0/steering_ratio);  // derived111
  p[259] = (1.0/steering_time_constant_s);  // derived112
  p[260] = (1.0/motor_time_constant_s);  // derived113
  p[261] = oil_bulk_modulus_Pa/supply_volume_m3;  // derived114
  p[262] = (1.0/valve_time_constant_s);  // derived115
  p[263] = boom_pivot_height_m + slew_bearing_z_m;  // derived116
  p[264] = (1.0/(cse6 + cse70));  // derived117
  p[265] = -cse44;  // derived118
  p[266] = 1000.0*cse41 - 1000.0*cse42;  // derived119
  p[267] = -cse32;  // derived120
  p[268] = 1000.0*cse29 - 1000.0*cse30;  // derived121
  p[269] = -cse55;  // derived122
  p[270] = 1000.0*cse52 - 1000.0*cse53;  // derived123
  p[271] = (tire_vertical_stiffness_npm*tire_vertical_stiffness_npm);  // derived124
  p[272] = cse19;  // derived125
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
  // sines and cosines of the 9 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[12] = {x[13], x[17], x[37], x[38], x[39], x[40], x[3], x[4], x[5], 0.0, 0.0, 0.0};
  alignas(32) double trig_sin[12];
  alignas(32) double trig_cos[12];
  detail::sin_cos<12>(trig_arg, trig_sin, trig_cos);
  const double c_front_axle_roll = trig_cos[0];
  const double derived86 = p[233];
  const double cse133 = c_front_axle_roll*derived86;
  const double Ic_front_axle_in_parent_04 = cse133;
  const double derived85 = p[232];
  const double derived7 = p[154];
  const double front_axle_heave_m = x[12];
  const double cse21 = derived7 - front_axle_heave_m;
  const double front_axle_mass_kg = p[12];
  const double s_front_axle_roll = trig_sin[0];
  const double cse135 = (s_front_axle_roll*s_front_axle_roll);
  const double cse136 = (c_front_axle_roll*c_front_axle_roll);
  const double Ic_front_axle_in_parent_44 = cse135*front_axle_mass_kg + cse136*front_axle_mass_kg;
  const double cse137 = Ic_front_axle_in_parent_04 + Ic_front_axle_in_parent_44*cse21;
  const double Ic_front_axle_slider_in_parent_00 = Ic_front_axle_in_parent_04*cse21 + cse137*cse21 + derived85;
  const double c_rear_axle_roll = trig_cos[1];
  const double derived80 = p[227];
  const double cse126 = c_rear_axle_roll*derived80;
  const double Ic_rear_axle_in_parent_04 = cse126;
  const double derived79 = p[226];
  const double derived10 = p[157];
  const double rear_axle_heave_m = x[16];
  const double cse23 = derived10 - rear_axle_heave_m;
  const double rear_axle_mass_kg = p[13];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse128 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse129 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ic_rear_axle_in_parent_44 = cse128*rear_axle_mass_kg + cse129*rear_axle_mass_kg;
  const double cse130 = Ic_rear_axle_in_parent_04 + Ic_rear_axle_in_parent_44*cse23;
  const double Ic_rear_axle_slider_in_parent_00 = Ic_rear_axle_in_parent_04*cse23 + cse130*cse23 + derived79;
  const double joint_slew_rad = x[37];
  const double c_slew = trig_cos[2];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double c_boom = trig_cos[3];
  const double s_boom = trig_sin[3];
  const double c_arm = trig_cos[4];
  const double s_arm = trig_sin[4];
  const double derived61 = p[208];
  const double s_tool = trig_sin[5];
  const double cse50 = (s_tool*s_tool);
  const double c_tool = trig_cos[5];
  const double derived62 = p[209];
  const double cse53 = c_tool*derived61;
  const double cse54 = -cse53 + derived62;
  const double cse55 = c_tool*cse54;
  const double Ic_tool_in_parent_15 = -cse50*derived61 + cse55;
  const double derived65 = p[212];
  const double cse68 = Ic_tool_in_parent_15 + derived65;
  const double boom_length_m = p[62];
  const double cse69 = boom_length_m*c_arm;
  const double tool_mass_kg = p[71];
  const double cse49 = (c_tool*c_tool);
  const double Ic_tool_in_parent_33 = cse49*tool_mass_kg + cse50*tool_mass_kg;
  const double arm_mass_kg = p[67];
  const double cse70 = Ic_tool_in_parent_33 + arm_mass_kg;
  const double cse71 = cse68 - cse69*cse70;
  const double Ic_tool_in_parent_13 = -cse53*s_tool - cse54*s_tool;
  const double cse73 = boom_length_m*s_arm;
  const double cse74 = Ic_tool_in_parent_13 - cse70*cse73;
  const double Ic_arm_in_parent_13 = c_arm*cse74 - cse71*s_arm;
  const double boom_pivot_height_m = p[61];
  const double boom_pivot_radius_m = p[60];
  const double cse43 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double Ic_arm_in_parent_33 = (c_arm*c_arm)*cse70 + cse70*(s_arm*s_arm);
  const double boom_mass_kg = p[63];
  const double cse88 = Ic_arm_in_parent_33 + boom_mass_kg;
  const double cse89 = Ic_arm_in_parent_13 + cse43*cse88;
  const double cse44 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse72 = c_arm*cse71;
  const double cse75 = cse74*s_arm;
  const double Ic_arm_in_parent_15 = cse72 + cse75;
  const double derived71 = p[218];
  const double cse90 = Ic_arm_in_parent_15 + derived71;
  const double cse91 = cse44*cse88 + cse90;
  const double Ic_boom_in_parent_15 = c_boom*cse91 + cse89*s_boom;
  const double Ic_boom_in_parent_33 = (c_boom*c_boom)*cse88 + cse88*(s_boom*s_boom);
  const double slew_mass_kg = p[56];
  const double cse94 = Ic_boom_in_parent_33 + slew_mass_kg;
  const double cse95 = -Ic_boom_in_parent_15*s_slew + cse94*slew_bearing_y_m;
  const double derived77 = p[224];
  const double derived59 = p[206];
  const double cse52 = derived59*s_tool;
  const double Ic_tool_in_parent_04 = -cse52;
  const double cse58 = c_tool*derived59;
  const double cse59 = cse58 + derived61;
  const double Ic_tool_in_parent_24 = cse59;
  const double derived64 = p[211];
  const double cse66 = Ic_tool_in_parent_24 + derived64;
  const double cse67 = Ic_tool_in_parent_04*c_arm - cse66*s_arm;
  const double Ic_arm_in_parent_04 = cse67;
  const double derived69 = p[216];
  const double derived66 = p[213];
  const double cse79 = Ic_tool_in_parent_04*s_arm + c_arm*cse66 + derived66;
  const double Ic_arm_in_parent_24 = cse79;
  const double derived68 = p[215];
  const double cse80 = Ic_arm_in_parent_24 + derived68;
  const double cse81 = Ic_arm_in_parent_04*c_boom - cse80*s_boom + derived69;
  const double Ic_boom_in_parent_04 = cse81;
  const double derived75 = p[222];
  const double cse96 = Ic_boom_in_parent_04 + derived75;
  const double cse97 = c_slew*cse96 - c_slew*derived77;
  const double cse98 = c_slew*cse97;
  const double derived58 = p[205];
  const double tool_inertia_kgm2 = p[73];
  const double derived57 = p[204];
  const double cse51 = c_tool*derived57;
  const double Ic_tool_in_parent_02 = c_tool*s_tool*tool_inertia_kgm2 - cse51*s_tool - derived58*s_tool;
  const double cse60 = Ic_tool_in_parent_02*s_arm;
  const double Ic_tool_in_parent_00 = cse49*tool_inertia_kgm2 + cse50*derived57;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse61 = Ic_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse62 = c_arm*cse61 - cse60;
  const double cse63 = Ic_tool_in_parent_02*c_arm;
  const double arm_length_m = p[66];
  const double Ic_tool_in_parent_22 = arm_length_m*cse59 + c_tool*(cse51 + derived58) + cse50*tool_inertia_kgm2;
  const double derived63 = p[210];
  const double cse64 = Ic_tool_in_parent_22 + derived63;
  const double cse65 = cse63 - cse64*s_arm;
  const double Ic_arm_in_parent_02 = boom_length_m*cse67 + c_arm*cse65 + cse62*s_arm;
  const double cse82 = Ic_arm_in_parent_02*s_boom;
  const double Ic_arm_in_parent_00 = c_arm*cse62 - cse65*s_arm;
  const double cse83 = Ic_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse84 = -Ic_arm_in_parent_04*boom_pivot_height_m + c_boom*cse83 - cse82;
  const double Ic_arm_in_parent_22 = boom_length_m*cse79 + c_arm*(boom_length_m*cse66 + c_arm*cse64 + cse60) + s_arm*(Ic_tool_in_parent_04*boom_length_m + cse61*s_arm + cse63);
  const double derived70 = p[217];
  const double cse85 = Ic_arm_in_parent_22 + derived70;
  const double cse86 = Ic_arm_in_parent_02*c_boom - boom_pivot_height_m*cse80 - cse85*s_boom;
  const double Ic_boom_in_parent_00 = -boom_pivot_height_m*cse81 + c_boom*cse84 - cse86*s_boom;
  const double derived74 = p[221];
  const double cse99 = Ic_boom_in_parent_00 + derived74;
  const double cse100 = -c_slew*cse96*slew_bearing_z_m + c_slew*cse99;
  const double Ic_boom_in_parent_13 = c_boom*cse89 - cse91*s_boom;
  const double derived76 = p[223];
  const double cse101 = Ic_boom_in_parent_13 + derived76;
  const double cse102 = cse101*s_slew;
  const double cse103 = cse94*slew_bearing_z_m;
  const double cse104 = -cse102 - cse103*s_slew;
  const double cse105 = cse104*s_slew;
  const double cse87 = Ic_arm_in_parent_13*cse43;
  const double derived60 = p[207];
  const double cse56 = c_tool*derived58;
  const double cse57 = cse56 + derived57;
  const double Ic_tool_in_parent_11 = -arm_length_m*cse55 + cse50*derived60 + cse57;
  const double cse76 = Ic_tool_in_parent_13*s_arm;
  const double cse77 = boom_length_m*cse76;
  const double cse78 = -Ic_tool_in_parent_11 + cse77;
  const double Ic_arm_in_parent_11 = -boom_length_m*cse72 - boom_length_m*cse75 - cse68*cse69 - cse78 + derived63;
  const double cse92 = Ic_arm_in_parent_11 + derived70;
  const double Ic_boom_in_parent_11 = cse43*cse89 + cse44*cse90 + cse44*cse91 + cse87 + cse92;
  const double cse106 = Ic_boom_in_parent_11 + derived74;
  const double cse107 = Ic_boom_in_parent_15*slew_bearing_y_m - cse102*slew_bearing_z_m - cse106*s_slew;
  const double Ic_slew_in_parent_00 = c_slew*cse100 - cse105*slew_bearing_z_m - cse107*s_slew + cse95*slew_bearing_y_m - cse98*slew_bearing_z_m;
  const double chassis_ixx_kgm2 = p[4];
  const double cse134 = derived86*s_front_axle_roll;
  const double Ic_front_axle_in_parent_05 = cse134;
  const double cog_to_front_axle_m = p[8];
  const double Ic_front_axle_slider_in_parent_01 = -Ic_front_axle_in_parent_05*cog_to_front_axle_m;
  const double cse127 = derived80*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_05 = cse127;
  const double derived11 = p[158];
  const double Ic_rear_axle_slider_in_parent_01 = Ic_rear_axle_in_parent_05*derived11;
  const double slew_bearing_x_m = p[53];
  const double cse108 = cse97*s_slew;
  const double cse109 = c_slew*cse104;
  const double Ic_slew_in_parent_01 = c_slew*cse107 + cse100*s_slew - cse108*slew_bearing_z_m + cse109*slew_bearing_z_m - cse95*slew_bearing_x_m;
  const double axle_izz_kgm2 = p[16];
  const double derived87 = p[234];
  const double Ic_front_axle_in_parent_11 = axle_izz_kgm2*cse135 + cse136*derived87;
  const double derived88 = p[235];
  const double Ic_front_axle_in_parent_13 = c_front_axle_roll*derived88;
  const double derived6 = p[153];
  const double cse20 = derived6 + front_axle_heave_m;
  const double derived89 = p[236];
  const double cse138 = Ic_front_axle_in_parent_44*derived89;
  const double cse139 = Ic_front_axle_in_parent_13 + cse20*front_axle_mass_kg;
  const double Ic_front_axle_slider_in_parent_11 = Ic_front_axle_in_parent_11 + Ic_front_axle_in_parent_13*cse20 + cse138 + cse139*cse20;
  const double derived81 = p[228];
  const double Ic_rear_axle_in_parent_11 = axle_izz_kgm2*cse128 + cse129*derived81;
  const double derived82 = p[229];
  const double Ic_rear_axle_in_parent_13 = c_rear_axle_roll*derived82;
  const double derived83 = p[230];
  const double derived8 = p[155];
  const double cse22 = derived8 + rear_axle_heave_m;
  const double cse131 = Ic_rear_axle_in_parent_13 + cse22*rear_axle_mass_kg;
  const double Ic_rear_axle_slider_in_parent_11 = Ic_rear_axle_in_parent_11 + Ic_rear_axle_in_parent_13*cse22 + Ic_rear_axle_in_parent_44*derived83 + cse131*cse22;
  const double cse112 = Ic_boom_in_parent_15*c_slew - cse94*slew_bearing_x_m;
  const double cse113 = cse96*s_slew - derived77*s_slew;
  const double cse114 = cse113*s_slew;
  const double cse115 = c_slew*cse101;
  const double cse116 = c_slew*cse103 + cse115;
  const double cse117 = c_slew*cse116;
  const double Ic_slew_in_parent_11 = c_slew*(-Ic_boom_in_parent_15*slew_bearing_x_m + c_slew*cse106 + cse115*slew_bearing_z_m) - cse112*slew_bearing_x_m - cse114*slew_bearing_z_m + cse117*slew_bearing_z_m + s_slew*(-cse96*s_slew*slew_bearing_z_m + cse99*s_slew);
  const double chassis_iyy_kgm2 = p[5];
  const double Ic_front_axle_slider_in_parent_02 = cog_to_front_axle_m*cse137;
  const double derived9 = p[156];
  const double Ic_rear_axle_slider_in_parent_02 = cse130*derived9;
  const double cse41 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double cse42 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double Ic_boom_in_parent_02 = boom_pivot_radius_m*cse81 + c_boom*cse86 + cse84*s_boom;
  const double derived72 = p[219];
  const double cse93 = Ic_arm_in_parent_04*s_boom + c_boom*cse80 + derived72;
  const double Ic_boom_in_parent_24 = cse93;
  const double cse110 = Ic_boom_in_parent_24*c_slew;
  const double cse111 = Ic_boom_in_parent_02*c_slew - cse110*slew_bearing_z_m;
  const double Ic_slew_in_parent_02 = cse104*cse41 + cse111 + cse42*cse97;
  const double Ic_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived87*s_front_axle_roll;
  const double Ic_front_axle_in_parent_23 = derived88*s_front_axle_roll;
  const double Ic_front_axle_slider_in_parent_12 = Ic_front_axle_in_parent_12 + Ic_front_axle_in_parent_23*cse20;
  const double Ic_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived81*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_23 = derived82*s_rear_axle_roll;
  const double Ic_rear_axle_slider_in_parent_12 = Ic_rear_axle_in_parent_12 + Ic_rear_axle_in_parent_23*cse22;
  const double cse118 = Ic_boom_in_parent_24*s_slew;
  const double cse119 = Ic_boom_in_parent_02*s_slew - cse118*slew_bearing_z_m;
  const double Ic_slew_in_parent_12 = cse113*cse42 + cse116*cse41 + cse119;
  const double Ic_front_axle_in_parent_22 = axle_izz_kgm2*cse136 + cse135*derived87;
  const double Ic_front_axle_slider_in_parent_22 = Ic_front_axle_in_parent_22 + cse138;
  const double Ic_rear_axle_in_parent_22 = axle_izz_kgm2*cse129 + cse128*derived81;
  const double derived84 = p[231];
  const double Ic_rear_axle_slider_in_parent_22 = Ic_rear_axle_in_parent_22 + Ic_rear_axle_in_parent_44*derived84;
  const double derived78 = p[225];
  const double cse120 = Ic_boom_in_parent_24 + cse42*derived78;
  const double Ic_boom_in_parent_22 = boom_pivot_radius_m*cse93 + c_boom*(boom_pivot_radius_m*cse80 + c_boom*cse85 + cse82) + s_boom*(Ic_arm_in_parent_02*c_boom + Ic_arm_in_parent_04*boom_pivot_radius_m + cse83*s_boom);
  const double slew_izz_kgm2 = p[58];
  const double cse121 = Ic_boom_in_parent_22 + slew_izz_kgm2;
  const double cse122 = Ic_boom_in_parent_24*cse42 + cse121;
  const double Ic_slew_in_parent_22 = cse120*cse42 + cse122 + (cse41*cse41)*cse94;
  const double chassis_izz_kgm2 = p[6];
  const double Ic_slew_in_parent_03 = -cse108 + cse109;
  const double Ic_front_axle_slider_in_parent_13 = cse139;
  const double Ic_rear_axle_slider_in_parent_13 = cse131;
  const double Ic_slew_in_parent_13 = -cse114 + cse117;
  const double cse123 = cse41*cse94;
  const double Ic_slew_in_parent_23 = c_slew*cse123 - cse120*s_slew;
  const double cse124 = (s_slew*s_slew);
  const double cse125 = (c_slew*c_slew);
  const double Ic_slew_in_parent_33 = cse124*derived78 + cse125*cse94;
  const double derived103 = p[250];
  const double Ic_front_axle_slider_in_parent_04 = cse137;
  const double Ic_rear_axle_slider_in_parent_04 = cse130;
  const double Ic_slew_in_parent_04 = cse105 + cse98;
  const double Ic_slew_in_parent_14 = c_slew*cse113 + cse116*s_slew;
  const double cse140 = Ic_front_axle_in_parent_44*cog_to_front_axle_m;
  const double Ic_front_axle_slider_in_parent_24 = cse140;
  const double Ic_rear_axle_slider_in_parent_24 = Ic_rear_axle_in_parent_44*derived9;
  const double Ic_slew_in_parent_24 = c_slew*cse120 + cse123*s_slew;
  const double Ic_slew_in_parent_34 = c_slew*cse94*s_slew - c_slew*derived78*s_slew;
  const double Ic_slew_in_parent_44 = cse124*cse94 + cse125*derived78;
  const double chassis_mass_kg = p[3];
  const double cse282 = Ic_front_axle_in_parent_44 + Ic_rear_axle_in_parent_44 + chassis_mass_kg;
  const double Ic_slew_in_parent_05 = cse95;
  const double cse141 = -cse140;
  const double Ic_front_axle_slider_in_parent_15 = cse141;
  const double cse132 = Ic_rear_axle_in_parent_44*derived11;
  const double Ic_rear_axle_slider_in_parent_15 = cse132;
  const double Ic_slew_in_parent_15 = cse112;
  const double Ic_slew_in_parent_55 = cse94;
  const double derived104 = p[251];
  const double derived105 = p[252];
  const double derived106 = p[253];
  const double cse283 = -Ic_arm_in_parent_15 + derived68;
  const double cse284 = -Ic_arm_in_parent_13*s_boom + c_boom*cse283;
  const double cse285 = -Ic_arm_in_parent_13*c_boom - cse283*s_boom;
  const double cse286 = cse285*s_slew;
  const double derived107 = p[254];
  const double cse287 = -Ic_arm_in_parent_11 + cse283*cse44 - cse87 + derived107;
  const double cse288 = c_slew*cse285;
  const double cse289 = -Ic_tool_in_parent_15 + derived64;
  const double cse290 = c_arm*cse289 - cse76;
  const double cse291 = -Ic_tool_in_parent_13*c_arm - cse289*s_arm;
  const double cse292 = c_boom*cse290 + cse291*s_boom;
  const double cse293 = c_boom*cse291 - cse290*s_boom;
  const double cse294 = cse293*s_slew;
  const double derived108 = p[255];
  const double cse295 = boom_length_m*c_arm*cse289;
  const double cse296 = cse290*cse44 + cse291*cse43 - cse295 + cse78 + derived108;
  const double cse297 = c_slew*cse293;
  const double cse298 = Ic_tool_in_parent_11 + derived63;
  const double cse299 = c_arm*cse58 - cse52*s_arm;
  const double cse300 = -c_arm*cse52 - cse58*s_arm;
  const double cse301 = c_boom*cse299 + cse300*s_boom;
  const double cse302 = c_boom*cse300 - cse299*s_boom;
  const double cse303 = cse302*s_slew;
  const double derived110 = p[257];
  const double derived109 = p[256];
  const double cse304 = derived109*s_arm*s_tool;
  const double cse305 = c_arm*c_tool*derived109;
  const double cse306 = cse299*cse44 + cse300*cse43 + cse304 - cse305 - cse56 + derived110;
  const double cse307 = c_slew*cse302;
  const double front_axle_heave_rate_mps = x[14];
  const double wx_B_radps = x[6];
  const double derived90 = p[237];
  const double derived91 = p[238];
  const double derived92 = p[239];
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
  const double cse146 = cse11*derived90 - cse16*derived92 + cse18*derived91;
  const double cse147 = cse146 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_4 = cse147;
  const double cse14 = cse12 + cse13*s_pitch;
  const double cse17 = -c_yaw*s_roll + cse10*s_pitch;
  const double cse19 = c_pitch*c_roll;
  const double cse148 = cse14*derived90 - cse17*derived92 + cse19*derived91;
  const double a_front_axle_slider_5 = cse148;
  const double front_axle_roll_rate_radps = x[15];
  const double vy_B_mps = x[10];
  const double wz_B_radps = x[8];
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse21*wx_B_radps + vy_B_mps;
  const double vz_B_mps = x[11];
  const double wy_B_radps = x[7];
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double cse151 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_4 = a_front_axle_slider_4*c_front_axle_roll + a_front_axle_slider_5*s_front_axle_roll + cse151;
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
  const double derived100 = p[247];
  const double derived12 = p[159];
  const double derived13 = p[160];
  const double derived93 = p[240];
  const double derived94 = p[241];
  const double derived95 = p[242];
  const double derived96 = p[243];
  const double derived97 = p[244];
  const double derived98 = p[245];
  const double derived99 = p[246];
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
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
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
  const detail::v4d tire_t20 = derived93*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived94 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived95*(tire_slip_y*tire_slip_y)*tire_t23 + derived96*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived97*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
  const detail::v4d tire_t28 = tire_long_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_x_mps = (-tire_slip_speed_mps*tire_t24 - tire_t22*tire_t26)/(tire_slip_speed_mps*tire_t28 + tire_t26);  // [m/s]
  const detail::v4d tire_t29 = tire_defl_y_m*tire_lat_stiffness_npm;
  const detail::v4d tire_t30 = tire_cornering_stiffness_per_load*tire_t25;
  const detail::v4d tire_t31 = tire_lat_damping_nspm + tire_t27;
  const detail::v4d tire_defl_rate_y_mps = (-tire_contact_vy_mps*tire_t30 - tire_slip_speed_mps*tire_t29)/(tire_slip_speed_mps*tire_t31 + tire_t30);  // [m/s]
  const detail::v4d tire_Fx_N = tire_defl_rate_x_mps*tire_t28 + tire_t24;  // [N] each lane tire force along the wheel heading
  const detail::v4d tire_Fy_N = tire_defl_rate_y_mps*tire_t31 + tire_t29;  // [N] each lane tire force to the wheel's left
  const detail::v4d tire_brake_bristle_rate_radps = -derived98*tire_bristle_rad*detail::v4_sqrt(tire_t19 + (1.0/10000000000.0)) + tire_omega_radps;  // [rad/s]
  const detail::v4d tire_brake_acting_torque_Nm = derived98*tire_brake_Nm*(brake_damping_time_s*tire_brake_bristle_rate_radps + tire_bristle_rad);  // [N m] each lane brake torque (against positive spin)
  const detail::v4d tire_wheel_accel_radps2 = derived100*(-derived99*tire_Fz_N*tire_omega_radps/detail::v4_sqrt(tire_t19 + (1.0/100.0)) - tire_Fx_N*tire_rolling_radius_m - tire_brake_acting_torque_Nm + tire_drive_Nm);  // [rad/s^2]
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
  const double cse260 = derived86*v_front_axle_0;
  const double cse261 = v_front_axle_1*v_front_axle_2;
  const double cse262 = -axle_izz_kgm2*cse261 + cse260*v_front_axle_5 + cse261*derived87 + derived88*v_front_axle_2*v_front_axle_slider_3;
  const double cse263 = -a_front_axle_4*derived86 + cse262 + tire_moment_x_A_fl_Nm + tire_moment_x_A_fr_Nm;
  const double f_front_axle_0 = -cse263;
  const double tire_force_y_A_fl_N = tire_force_y_A_N[0];  // [N]
  const double tire_force_y_A_fr_N = tire_force_y_A_N[1];  // [N]
  const double cse271 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse272 = cse261*derived88 + cse271*v_front_axle_2 - front_axle_mass_kg*v_front_axle_0*v_front_axle_5;
  const double f_front_axle_4 = a_front_axle_4*front_axle_mass_kg + cse272 - tire_force_y_A_fl_N - tire_force_y_A_fr_N;
  const double cse152 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_5 = -a_front_axle_slider_4*s_front_axle_roll + a_front_axle_slider_5*c_front_axle_roll - cse152;
  const double tire_force_z_A_fl_N = tire_force_z_A_N[0];  // [N]
  const double tire_force_z_A_fr_N = tire_force_z_A_N[1];  // [N]
  const double cse273 = cse271*v_front_axle_1;
  const double cse274 = derived88*(v_front_axle_1*v_front_axle_1);
  const double cse275 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_5 = a_front_axle_5*front_axle_mass_kg - cse273 - cse274 + cse275*derived86 + front_axle_mass_kg*v_front_axle_0*v_front_axle_4 - tire_force_z_A_fl_N - tire_force_z_A_fr_N;
  const double f_front_axle_slider_4 = c_front_axle_roll*f_front_axle_4 - f_front_axle_5*s_front_axle_roll;
  const double cse154 = cse146 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_4 = cse154;
  const double a_rear_axle_slider_5 = cse148;
  const double cse157 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_4 = a_rear_axle_slider_4*c_rear_axle_roll + a_rear_axle_slider_5*s_rear_axle_roll + cse157;
  const double tire_moment_x_A_rl_Nm = tire_moment_x_A_Nm[2];  // [N m]
  const double tire_moment_x_A_rr_Nm = tire_moment_x_A_Nm[3];  // [N m]
  const double cse243 = derived80*v_rear_axle_0;
  const double cse244 = v_rear_axle_1*v_rear_axle_2;
  const double cse245 = -axle_izz_kgm2*cse244 + cse243*v_rear_axle_5 + cse244*derived81 + derived82*v_rear_axle_2*v_rear_axle_slider_3;
  const double cse246 = -a_rear_axle_4*derived80 + cse245 + tire_moment_x_A_rl_Nm + tire_moment_x_A_rr_Nm;
  const double f_rear_axle_0 = -cse246;
  const double tire_force_y_A_rl_N = tire_force_y_A_N[2];  // [N]
  const double tire_force_y_A_rr_N = tire_force_y_A_N[3];  // [N]
  const double cse254 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse255 = cse244*derived82 + cse254*v_rear_axle_2 - rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_5;
  const double f_rear_axle_4 = a_rear_axle_4*rear_axle_mass_kg + cse255 - tire_force_y_A_rl_N - tire_force_y_A_rr_N;
  const double cse158 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_5 = -a_rear_axle_slider_4*s_rear_axle_roll + a_rear_axle_slider_5*c_rear_axle_roll - cse158;
  const double tire_force_z_A_rl_N = tire_force_z_A_N[2];  // [N]
  const double tire_force_z_A_rr_N = tire_force_z_A_N[3];  // [N]
  const double cse256 = cse254*v_rear_axle_1;
  const double cse257 = derived82*(v_rear_axle_1*v_rear_axle_1);
  const double cse258 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_5 = a_rear_axle_5*rear_axle_mass_kg - cse256 - cse257 + cse258*derived80 + rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_4 - tire_force_z_A_rl_N - tire_force_z_A_rr_N;
  const double f_rear_axle_slider_4 = c_rear_axle_roll*f_rear_axle_4 - f_rear_axle_5*s_rear_axle_roll;
  const double joint_slew_rate_radps = x[41];
  const double cse39 = c_slew*wy_B_radps;
  const double cse40 = s_slew*wx_B_radps;
  const double v_slew_1 = cse39 - cse40;
  const double cse159 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_0 = cse159;
  const double v_slew_3 = c_slew*vx_B_mps + cse39*slew_bearing_z_m - cse40*slew_bearing_z_m + cse41*wz_B_radps + s_slew*vy_B_mps;
  const double cse142 = derived91*s_pitch;
  const double cse143 = cse15*derived92;
  const double cse161 = c_pitch*c_yaw*derived90 - cse142 - cse143;
  const double cse163 = c_slew*cse146 - cse161*s_slew - joint_slew_rate_radps*v_slew_3;
  const double a_slew_4 = cse163;
  const double joint_boom_rate_radps = x[42];
  const double cse37 = c_slew*wx_B_radps;
  const double cse38 = s_slew*wy_B_radps;
  const double v_slew_0 = cse37 + cse38;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse164 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_0 = a_slew_0*c_boom + cse164;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse165 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_2 = -a_slew_0*s_boom - cse165;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse168 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_0 = a_boom_0*c_arm + a_boom_2*s_arm + cse168;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse169 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_2 = -a_boom_0*s_arm + a_boom_2*c_arm - cse169;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse172 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_0 = a_arm_0*c_tool + a_arm_2*s_tool + cse172;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double v_slew_4 = c_slew*vy_B_mps - cse37*slew_bearing_z_m - cse38*slew_bearing_z_m + cse42*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double v_boom_3 = c_boom*v_slew_3 + cse43*v_slew_1 + s_boom*v_slew_5;
  const double v_boom_5 = c_boom*v_slew_5 + cse44*v_slew_1 - s_boom*v_slew_3;
  const double cse45 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse45*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse45 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse46 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse46 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse177 = derived57*v_tool_2;
  const double cse178 = derived59*v_tool_4;
  const double cse179 = derived57*v_tool_1;
  const double cse180 = derived59*v_tool_5;
  const double cse181 = derived59*v_tool_1;
  const double cse182 = tool_mass_kg*v_tool_5;
  const double cse183 = derived59*v_tool_2;
  const double cse184 = tool_mass_kg*v_tool_4;
  const double cse185 = v_tool_1*(-cse177 - cse178) + v_tool_2*(cse179 - cse180) + v_tool_4*(cse181 - cse182) + v_tool_5*(cse183 + cse184);
  const double f_tool_0 = a_tool_0*tool_inertia_kgm2 + cse185;
  const double tool_force_x_W_N = u[14];
  const double tool_force_y_W_N = u[15];
  const double tool_force_z_W_N = u[16];
  const double cse47 = cse15*tool_force_y_W_N + cse9*tool_force_x_W_N - s_pitch*tool_force_z_W_N;
  const double cse48 = cse11*tool_force_x_W_N + cse16*tool_force_y_W_N + cse18*tool_force_z_W_N;
  const double F_W_in_slew_1 = c_slew*cse48 - cse47*s_slew;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse173 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_2 = -a_arm_0*s_tool + a_arm_2*c_tool - cse173;
  const double a_boom_4 = -a_slew_0*boom_pivot_height_m + a_slew_4;
  const double a_arm_4 = a_boom_2*boom_length_m + a_boom_4;
  const double a_tool_4 = a_arm_2*arm_length_m + a_arm_4;
  const double tool_length_m = p[70];
  const double v_tool_3 = c_tool*v_arm_3 - cse46*s_tool + s_tool*v_arm_5;
  const double cse186 = tool_inertia_kgm2*v_tool_0;
  const double cse189 = cse179*v_tool_0 - cse180*v_tool_0 + cse183*v_tool_3 - cse186*v_tool_1;
  const double f_tool_2 = -F_W_in_slew_1*tool_length_m + a_tool_2*derived57 + a_tool_4*derived59 + cse189;
  const double cse194 = derived63*v_arm_2;
  const double cse195 = derived64*v_arm_4;
  const double cse196 = derived63*v_arm_1;
  const double cse197 = derived64*v_arm_5;
  const double cse198 = arm_mass_kg*v_arm_5;
  const double cse199 = arm_mass_kg*v_arm_4;
  const double cse200 = derived64*v_arm_2;
  const double cse201 = v_arm_1*(-cse194 - cse195) + v_arm_2*(cse196 - cse197) + v_arm_4*(-cse198 + derived64*v_arm_1) + v_arm_5*(cse199 + cse200);
  const double f_arm_0 = a_arm_0*segment_axial_inertia_kgm2 + c_tool*f_tool_0 + cse201 - f_tool_2*s_tool;
  const double cse191 = tool_mass_kg*v_tool_3;
  const double cse192 = cse181*v_tool_0 - cse182*v_tool_0 + cse191*v_tool_2;
  const double f_tool_4 = -F_W_in_slew_1 + a_tool_2*derived59 + a_tool_4*tool_mass_kg + cse192;
  const double cse206 = cse196*v_arm_0 - cse197*v_arm_0 + cse200*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_1;
  const double f_arm_2 = a_arm_2*derived63 + a_arm_4*derived64 + arm_length_m*f_tool_4 + c_tool*f_tool_2 + cse206 + f_tool_0*s_tool;
  const double cse211 = derived68*v_boom_4;
  const double cse212 = derived70*v_boom_2;
  const double cse213 = derived68*v_boom_5;
  const double cse214 = boom_mass_kg*v_boom_5;
  const double cse215 = boom_mass_kg*v_boom_4;
  const double cse216 = derived68*v_boom_2;
  const double cse217 = v_boom_1*(-cse211 - cse212) + v_boom_2*(-cse213 + derived70*v_boom_1) + v_boom_4*(-cse214 + derived68*v_boom_1) + v_boom_5*(cse215 + cse216);
  const double f_boom_0 = a_boom_0*segment_axial_inertia_kgm2 + c_arm*f_arm_0 + cse217 - f_arm_2*s_arm;
  const double cse208 = arm_mass_kg*v_arm_3;
  const double cse209 = -cse198*v_arm_0 + cse208*v_arm_2 + derived64*v_arm_0*v_arm_1;
  const double f_arm_4 = a_arm_2*derived64 + a_arm_4*arm_mass_kg + cse209 + f_tool_4;
  const double cse222 = -cse213*v_boom_0 + cse216*v_boom_3 + derived70*v_boom_0*v_boom_1 - segment_axial_inertia_kgm2*v_boom_0*v_boom_1;
  const double f_boom_2 = a_boom_2*derived70 + a_boom_4*derived68 + boom_length_m*f_arm_4 + c_arm*f_arm_2 + cse222 + f_arm_0*s_arm;
  const double cse224 = boom_mass_kg*v_boom_3;
  const double cse225 = -cse214*v_boom_0 + cse224*v_boom_2 + derived68*v_boom_0*v_boom_1;
  const double f_boom_4 = a_boom_2*derived68 + a_boom_4*boom_mass_kg + cse225 + f_arm_4;
  const double cse227 = derived74*v_slew_1;
  const double cse228 = derived76*v_slew_3;
  const double cse229 = cse227*v_slew_2 + cse228*v_slew_2 - derived76*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_0 = a_slew_0*derived74 - a_slew_4*derived76 - boom_pivot_height_m*f_boom_4 + c_boom*f_boom_0 - cse229 - f_boom_2*s_boom;
  const double cse160 = -joint_slew_rate_radps*v_slew_0;
  const double a_slew_1 = cse160;
  const double cse162 = c_slew*cse161 + cse146*s_slew + joint_slew_rate_radps*v_slew_4;
  const double a_slew_3 = cse162;
  const double a_slew_5 = cse148;
  const double cse167 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_5 = a_slew_1*cse44 - a_slew_3*s_boom + a_slew_5*c_boom + cse167;
  const double cse166 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_3 = a_slew_1*cse43 + a_slew_3*c_boom + a_slew_5*s_boom + cse166;
  const double cse171 = joint_arm_rate_radps*v_arm_3;
  const double a_arm_5 = -a_boom_3*s_arm + a_boom_5*c_arm - a_slew_1*cse69 - cse171;
  const double F_W_in_slew_0 = c_slew*cse47 + cse48*s_slew;
  const double F_W_in_slew_2 = cse14*tool_force_x_W_N + cse17*tool_force_y_W_N + cse19*tool_force_z_W_N;
  const double F_W_in_boom_0 = F_W_in_slew_0*c_boom + F_W_in_slew_2*s_boom;
  const double F_W_in_boom_2 = -F_W_in_slew_0*s_boom + F_W_in_slew_2*c_boom;
  const double F_W_in_arm_0 = F_W_in_boom_0*c_arm + F_W_in_boom_2*s_arm;
  const double F_W_in_arm_2 = -F_W_in_boom_0*s_arm + F_W_in_boom_2*c_arm;
  const double F_W_in_tool_2 = -F_W_in_arm_0*s_tool + F_W_in_arm_2*c_tool;
  const double cse170 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_3 = a_boom_3*c_arm + a_boom_5*s_arm - a_slew_1*cse73 + cse170;
  const double cse175 = a_slew_1*arm_length_m;
  const double cse176 = joint_tool_rate_radps*v_tool_3;
  const double a_tool_5 = -a_arm_3*s_tool + a_arm_5*c_tool - c_tool*cse175 - cse176;
  const double cse187 = -cse177*v_tool_0 - cse178*v_tool_0 + cse181*v_tool_3 + cse186*v_tool_2;
  const double cse188 = F_W_in_tool_2*tool_length_m + a_slew_1*derived57 - a_tool_5*derived59 + cse187;
  const double f_tool_1 = cse188;
  const double cse193 = cse191*v_tool_1;
  const double f_tool_5 = -F_W_in_tool_2 - a_slew_1*derived59 + a_tool_5*tool_mass_kg - cse193 + derived59*v_tool_0*v_tool_2 + tool_mass_kg*v_tool_0*v_tool_4;
  const double cse202 = c_tool*f_tool_5;
  const double F_W_in_tool_0 = F_W_in_arm_0*c_tool + F_W_in_arm_2*s_tool;
  const double cse174 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_3 = a_arm_3*c_tool + a_arm_5*s_tool + cse174 - cse175*s_tool;
  const double cse190 = cse184*v_tool_2 + derived59*(v_tool_1*v_tool_1) + derived59*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double f_tool_3 = -F_W_in_tool_0 + a_tool_3*tool_mass_kg - cse190;
  const double cse203 = f_tool_3*s_tool;
  const double cse204 = cse194*v_arm_0 + cse195*v_arm_0 - derived64*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse205 = a_arm_5*derived64 - a_slew_1*derived63 + arm_length_m*cse202 + arm_length_m*cse203 + cse204 - f_tool_1;
  const double f_arm_1 = -cse205;
  const double cse210 = cse199*v_arm_0 + cse200*v_arm_0 - cse208*v_arm_1;
  const double f_arm_5 = a_arm_5*arm_mass_kg - a_slew_1*derived64 + cse202 + cse203 + cse210;
  const double cse218 = c_arm*f_arm_5;
  const double cse207 = -arm_mass_kg*v_arm_1*v_arm_5 + cse199*v_arm_2 + derived64*(v_arm_1*v_arm_1) + derived64*(v_arm_2*v_arm_2);
  const double f_arm_3 = a_arm_3*arm_mass_kg + c_tool*f_tool_3 - cse207 - f_tool_5*s_tool;
  const double cse219 = f_arm_3*s_arm;
  const double cse220 = cse211*v_boom_0 + cse212*v_boom_0 - derived68*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse221 = a_boom_5*derived68 - a_slew_1*derived70 + boom_length_m*cse218 + boom_length_m*cse219 + cse220 - f_arm_1;
  const double f_boom_1 = -cse221;
  const double cse223 = -boom_mass_kg*v_boom_1*v_boom_5 + cse215*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double f_boom_3 = a_boom_3*boom_mass_kg + c_arm*f_arm_3 - cse223 - f_arm_5*s_arm;
  const double cse226 = cse215*v_boom_0 + cse216*v_boom_0 - cse224*v_boom_1;
  const double f_boom_5 = a_boom_5*boom_mass_kg - a_slew_1*derived68 + cse218 + cse219 + cse226;
  const double cse230 = derived74*v_slew_0;
  const double cse231 = derived76*v_slew_1;
  const double cse232 = derived76*v_slew_4;
  const double cse233 = cse230*v_slew_2 + cse231*v_slew_5 - cse232*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_1 = a_slew_1*derived74 + a_slew_3*derived76 + cse233 + cse43*f_boom_3 + cse44*f_boom_5 + f_boom_1;
  const double cse234 = derived76*v_slew_0;
  const double cse235 = slew_mass_kg*v_slew_4;
  const double cse239 = slew_mass_kg*v_slew_5;
  const double cse240 = cse234*v_slew_2 - cse235*v_slew_2 + cse239*v_slew_1;
  const double f_slew_3 = a_slew_1*derived76 + a_slew_3*slew_mass_kg + c_boom*f_boom_3 + cse240 - f_boom_5*s_boom;
  const double cse236 = slew_mass_kg*v_slew_3;
  const double cse241 = cse231*v_slew_2 + cse236*v_slew_2 - cse239*v_slew_0;
  const double f_slew_4 = -a_slew_0*derived76 + a_slew_4*slew_mass_kg + cse241 + f_boom_4;
  const double cse242 = cse235*v_slew_0 - cse236*v_slew_1 - derived76*(v_slew_0*v_slew_0) - derived76*(v_slew_1*v_slew_1);
  const double f_slew_5 = a_slew_5*slew_mass_kg + c_boom*f_boom_5 + cse242 + f_boom_3*s_boom;
  const double cse149 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_1 = cse149;
  const double cse144 = -cse142 - cse143 + cse9*derived90;
  const double cse145 = cse144 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_3 = cse145;
  const double tire_force_x_A_fl_N = tire_force_x_A_N[0];  // [N]
  const double tire_force_x_A_fr_N = tire_force_x_A_N[1];  // [N]
  const double cse269 = cse260*v_front_axle_2;
  const double cse267 = front_axle_mass_kg*v_front_axle_4;
  const double cse270 = cse267*v_front_axle_2;
  const double f_front_axle_3 = a_front_axle_1*derived88 + a_front_axle_slider_3*front_axle_mass_kg - cse269 - cse270 + front_axle_mass_kg*v_front_axle_1*v_front_axle_5 - tire_force_x_A_fl_N - tire_force_x_A_fr_N;
  const double tire_moment_y_A_fl_Nm = tire_moment_y_A_Nm[0];  // [N m]
  const double tire_moment_y_A_fr_Nm = tire_moment_y_A_Nm[1];  // [N m]
  const double cse264 = v_front_axle_0*v_front_axle_2;
  const double cse265 = v_front_axle_1*v_front_axle_5;
  const double cse266 = -axle_izz_kgm2*cse264 + cse264*derived85 + cse265*derived88 + derived86*v_front_axle_2*v_front_axle_4;
  const double f_front_axle_1 = a_front_axle_1*derived87 + a_front_axle_slider_3*derived88 + cse266 - tire_moment_y_A_fl_Nm - tire_moment_y_A_fr_Nm;
  const double cse150 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_2 = cse150;
  const double tire_moment_z_A_fl_Nm = tire_moment_z_A_Nm[0];  // [N m]
  const double tire_moment_z_A_fr_Nm = tire_moment_z_A_Nm[1];  // [N m]
  const double cse268 = v_front_axle_0*(-derived85*v_front_axle_1 + derived86*v_front_axle_slider_3) + v_front_axle_1*(derived87*v_front_axle_0 - derived88*v_front_axle_4) + v_front_axle_4*(-derived86*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse267 + derived88*v_front_axle_0);
  const double f_front_axle_2 = a_front_axle_2*axle_izz_kgm2 + cse268 - tire_moment_z_A_fl_Nm - tire_moment_z_A_fr_Nm;
  const double f_front_axle_slider_1 = c_front_axle_roll*f_front_axle_1 - f_front_axle_2*s_front_axle_roll;
  const double cse276 = c_front_axle_roll*f_front_axle_5 + f_front_axle_4*s_front_axle_roll;
  const double f_front_axle_slider_5 = cse276;
  const double cse155 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_1 = cse155;
  const double cse153 = cse144 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_3 = cse153;
  const double tire_force_x_A_rl_N = tire_force_x_A_N[2];  // [N]
  const double tire_force_x_A_rr_N = tire_force_x_A_N[3];  // [N]
  const double cse252 = cse243*v_rear_axle_2;
  const double cse250 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse253 = cse250*v_rear_axle_2;
  const double f_rear_axle_3 = a_rear_axle_1*derived82 + a_rear_axle_slider_3*rear_axle_mass_kg - cse252 - cse253 + rear_axle_mass_kg*v_rear_axle_1*v_rear_axle_5 - tire_force_x_A_rl_N - tire_force_x_A_rr_N;
  const double tire_moment_y_A_rl_Nm = tire_moment_y_A_Nm[2];  // [N m]
  const double tire_moment_y_A_rr_Nm = tire_moment_y_A_Nm[3];  // [N m]
  const double cse247 = v_rear_axle_0*v_rear_axle_2;
  const double cse248 = v_rear_axle_1*v_rear_axle_5;
  const double cse249 = -axle_izz_kgm2*cse247 + cse247*derived79 + cse248*derived82 + derived80*v_rear_axle_2*v_rear_axle_4;
  const double f_rear_axle_1 = a_rear_axle_1*derived81 + a_rear_axle_slider_3*derived82 + cse249 - tire_moment_y_A_rl_Nm - tire_moment_y_A_rr_Nm;
  const double cse156 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_2 = cse156;
  const double tire_moment_z_A_rl_Nm = tire_moment_z_A_Nm[2];  // [N m]
  const double tire_moment_z_A_rr_Nm = tire_moment_z_A_Nm[3];  // [N m]
  const double cse251 = v_rear_axle_0*(-derived79*v_rear_axle_1 + derived80*v_rear_axle_slider_3) + v_rear_axle_1*(derived81*v_rear_axle_0 - derived82*v_rear_axle_4) + v_rear_axle_4*(-derived80*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse250 + derived82*v_rear_axle_0);
  const double f_rear_axle_2 = a_rear_axle_2*axle_izz_kgm2 + cse251 - tire_moment_z_A_rl_Nm - tire_moment_z_A_rr_Nm;
  const double f_rear_axle_slider_1 = c_rear_axle_roll*f_rear_axle_1 - f_rear_axle_2*s_rear_axle_roll;
  const double cse259 = c_rear_axle_roll*f_rear_axle_5 + f_rear_axle_4*s_rear_axle_roll;
  const double f_rear_axle_slider_5 = cse259;
  const double cse308 = c_slew*f_slew_3;
  const double f_front_axle_slider_2 = c_front_axle_roll*f_front_axle_2 + f_front_axle_1*s_front_axle_roll;
  const double f_rear_axle_slider_2 = c_rear_axle_roll*f_rear_axle_2 + f_rear_axle_1*s_rear_axle_roll;
  const double cse237 = v_slew_0*(-cse227 - cse228) + v_slew_1*(cse230 - cse232) + v_slew_3*(cse234 - cse235) + v_slew_4*(cse231 + cse236);
  const double cse238 = boom_pivot_radius_m*f_boom_4 + c_boom*f_boom_2 + cse237 + f_boom_0*s_boom;
  const double f_slew_2 = cse238;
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
  const double cse309 = (c_roll*wz_B_radps + s_roll*wy_B_radps)/c_pitch;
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
  const double derived111 = p[258];
  const double derived112 = p[259];
  const double max_road_wheel_angle_rad = p[51];
  const double steering_wheel_angle_rad = u[0];
  const double derived113 = p[260];
  const double pump_motor_speed_cmd_radps = u[9];
  const double pump_motor_speed_radps = x[45];
  const double derived114 = p[261];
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
  const double derived101 = p[248];
  const double derived102 = p[249];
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
  const detail::v4d valve_t2 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t1*valve_t1))));
  const detail::v4d valve_t3 = (0.5)*valve_spool;
  const detail::v4d valve_t4 = derived102 + valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap + valve_spool)*(-valve_overlap + valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t5 = -tank_pressure_Pa - valve_t0;
  const detail::v4d valve_t6 = derived102 - valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap - valve_spool)*(-valve_overlap - valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t7 = valve_K*valve_t6;
  const detail::v4d valve_Q_A_m3ps = valve_K*valve_t1*valve_t2*valve_t4 - valve_t5*valve_t7/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t5*valve_t5)));  // [m^3/s] *: flow into chamber A
  const detail::v4d valve_t8 = -valve_p_B_Pa;
  const detail::v4d valve_t9 = -tank_pressure_Pa - valve_t8;
  const detail::v4d valve_t10 = valve_K*valve_t4;
  const detail::v4d valve_t11 = p_supply_Pa + valve_t8;
  const detail::v4d valve_t12 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t11*valve_t11))));
  const detail::v4d valve_Q_B_m3ps = valve_K*valve_t11*valve_t12*valve_t6 - valve_t10*valve_t9/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t9*valve_t9)));  // [m^3/s] *: flow into chamber B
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
  const double cse310 = cse36 + (0.5)*std::sqrt((p_supply_Pa*p_supply_Pa) + 1000000.0);
  const double derived115 = p[262];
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
  double mm0_0 = Ic_front_axle_slider_in_parent_00 + Ic_rear_axle_slider_in_parent_00 + Ic_slew_in_parent_00 + chassis_ixx_kgm2;
  double mm1_0 = Ic_front_axle_slider_in_parent_01 + Ic_rear_axle_slider_in_parent_01 + Ic_slew_in_parent_01;
  double mm1_1 = Ic_front_axle_slider_in_parent_11 + Ic_rear_axle_slider_in_parent_11 + Ic_slew_in_parent_11 + chassis_iyy_kgm2;
  double mm2_0 = Ic_front_axle_slider_in_parent_02 + Ic_rear_axle_slider_in_parent_02 + Ic_slew_in_parent_02;
  double mm2_1 = Ic_front_axle_slider_in_parent_12 + Ic_rear_axle_slider_in_parent_12 + Ic_slew_in_parent_12;
  double mm2_2 = Ic_front_axle_slider_in_parent_22 + Ic_rear_axle_slider_in_parent_22 + Ic_slew_in_parent_22 + chassis_izz_kgm2;
  double mm3_0 = Ic_slew_in_parent_03;
  double mm3_1 = Ic_front_axle_slider_in_parent_13 + Ic_rear_axle_slider_in_parent_13 + Ic_slew_in_parent_13;
  double mm3_2 = Ic_front_axle_in_parent_23 + Ic_rear_axle_in_parent_23 + Ic_slew_in_parent_23;
  double mm3_3 = Ic_slew_in_parent_33 + derived103;
  double mm4_0 = Ic_front_axle_slider_in_parent_04 + Ic_rear_axle_slider_in_parent_04 + Ic_slew_in_parent_04;
  double mm4_1 = Ic_slew_in_parent_14;
  double mm4_2 = Ic_front_axle_slider_in_parent_24 + Ic_rear_axle_slider_in_parent_24 + Ic_slew_in_parent_24;
  double mm4_3 = Ic_slew_in_parent_34;
  double mm4_4 = Ic_slew_in_parent_44 + cse282;
  double mm5_0 = Ic_front_axle_in_parent_05 + Ic_rear_axle_in_parent_05 + Ic_slew_in_parent_05;
  double mm5_1 = Ic_front_axle_slider_in_parent_15 + Ic_rear_axle_slider_in_parent_15 + Ic_slew_in_parent_15;
  double mm5_5 = Ic_slew_in_parent_55 + cse282;
  double mm6_0 = Ic_front_axle_in_parent_05;
  double mm6_1 = cse141;
  double mm6_5 = Ic_front_axle_in_parent_44;
  double mm6_6 = Ic_front_axle_in_parent_44;
  double mm7_0 = cse133*cse21 + derived85;
  double mm7_1 = -derived104*s_front_axle_roll;
  double mm7_2 = c_front_axle_roll*derived104;
  double mm7_4 = cse133;
  double mm7_5 = cse134;
  double mm7_6 = cse134;
  double mm7_7 = derived85;
  double mm8_0 = Ic_rear_axle_in_parent_05;
  double mm8_1 = cse132;
  double mm8_5 = Ic_rear_axle_in_parent_44;
  double mm8_8 = Ic_rear_axle_in_parent_44;
  double mm9_0 = cse126*cse23 + derived79;
  double mm9_1 = derived105*s_rear_axle_roll;
  double mm9_2 = c_rear_axle_roll*derived106;
  double mm9_4 = cse126;
  double mm9_5 = cse127;
  double mm9_8 = cse127;
  double mm9_9 = derived79;
  double mm10_0 = cse111;
  double mm10_1 = cse119;
  double mm10_2 = cse122;
  double mm10_3 = -cse118;
  double mm10_4 = cse110;
  double mm10_10 = cse121;
  double mm11_0 = cse284*slew_bearing_y_m - cse286*slew_bearing_z_m - cse287*s_slew;
  double mm11_1 = c_slew*cse287 - cse284*slew_bearing_x_m + cse288*slew_bearing_z_m;
  double mm11_2 = cse285*cse41;
  double mm11_3 = cse288;
  double mm11_4 = cse286;
  double mm11_5 = cse284;
  double mm11_11 = cse92;
  double mm12_0 = cse292*slew_bearing_y_m - cse294*slew_bearing_z_m - cse296*s_slew;
  double mm12_1 = c_slew*cse296 - cse292*slew_bearing_x_m + cse297*slew_bearing_z_m;
  double mm12_2 = cse293*cse41;
  double mm12_3 = cse297;
  double mm12_4 = cse294;
  double mm12_5 = cse292;
  double mm12_11 = cse295 + cse298 - cse77;
  double mm12_12 = cse298;
  double mm13_0 = cse301*slew_bearing_y_m - cse303*slew_bearing_z_m - cse306*s_slew;
  double mm13_1 = c_slew*cse306 - cse301*slew_bearing_x_m + cse307*slew_bearing_z_m;
  double mm13_2 = cse302*cse41;
  double mm13_3 = cse307;
  double mm13_4 = cse303;
  double mm13_5 = cse301;
  double mm13_11 = -cse304 + cse305 + cse57;
  double mm13_12 = cse57;
  double mm13_13 = derived57;
  double acc0 = -c_slew*f_slew_0 + c_slew*f_slew_4*slew_bearing_z_m + chassis_iyy_kgm2*wy_B_radps*wz_B_radps - chassis_izz_kgm2*wy_B_radps*wz_B_radps - cse21*f_front_axle_slider_4 - cse23*f_rear_axle_slider_4 - f_front_axle_0 - f_rear_axle_0 + f_slew_1*s_slew + f_slew_3*s_slew*slew_bearing_z_m - f_slew_5*slew_bearing_y_m;
  double acc1 = -c_slew*f_slew_1 - chassis_ixx_kgm2*wx_B_radps*wz_B_radps + chassis_izz_kgm2*wx_B_radps*wz_B_radps + cog_to_front_axle_m*f_front_axle_slider_5 - cse20*f_front_axle_3 - cse22*f_rear_axle_3 - cse308*slew_bearing_z_m - derived11*f_rear_axle_slider_5 - f_front_axle_slider_1 - f_rear_axle_slider_1 - f_slew_0*s_slew + f_slew_4*s_slew*slew_bearing_z_m + f_slew_5*slew_bearing_x_m;
  double acc2 = chassis_ixx_kgm2*wx_B_radps*wy_B_radps - chassis_iyy_kgm2*wx_B_radps*wy_B_radps - cog_to_front_axle_m*f_front_axle_slider_4 - cse41*f_slew_3 - cse42*f_slew_4 - derived9*f_rear_axle_slider_4 - f_front_axle_slider_2 - f_rear_axle_slider_2 - f_slew_2;
  double acc3 = -chassis_mass_kg*cse161 + chassis_mass_kg*vy_B_mps*wz_B_radps - chassis_mass_kg*vz_B_mps*wy_B_radps - cse308 - f_front_axle_3 - f_rear_axle_3 + f_slew_4*s_slew;
  double acc4 = -c_slew*f_slew_4 - chassis_mass_kg*cse146 - chassis_mass_kg*vx_B_mps*wz_B_radps + chassis_mass_kg*vz_B_mps*wx_B_radps - f_front_axle_slider_4 - f_rear_axle_slider_4 - f_slew_3*s_slew;
  double acc5 = -chassis_mass_kg*cse148 + chassis_mass_kg*vx_B_mps*wy_B_radps - chassis_mass_kg*vy_B_mps*wx_B_radps - f_front_axle_slider_5 - f_rear_axle_slider_5 - f_slew_5;
  double acc6 = -cse276 - spring_front_left_N - spring_front_right_N;
  double acc7 = cse263 - cse3*spring_front_left_N + cse3*spring_front_right_N;
  double acc8 = -cse259 - spring_rear_left_N - spring_rear_right_N;
  double acc9 = cse246 - cse5*spring_rear_left_N + cse5*spring_rear_right_N;
  double acc10 = -cse238 + slew_joint_torque_Nm;
  double acc11 = boom_joint_torque_Nm - cse221;
  double acc12 = arm_joint_torque_Nm - cse205;
  double acc13 = cse188 + tool_joint_torque_Nm;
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
  dx[0] = cse11*vy_B_mps + cse14*vz_B_mps + cse9*vx_B_mps;  // d/dt x_W_m
  dx[1] = cse15*vx_B_mps + cse16*vy_B_mps + cse17*vz_B_mps;  // d/dt y_W_m
  dx[2] = cse18*vy_B_mps + cse19*vz_B_mps - s_pitch*vx_B_mps;  // d/dt z_W_m
  dx[3] = cse309;  // d/dt yaw_rad
  dx[4] = c_roll*wy_B_radps - s_roll*wz_B_radps;  // d/dt pitch_rad
  dx[5] = cse309*s_pitch + wx_B_radps;  // d/dt roll_rad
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
  dx[36] = derived112*(-road_wheel_angle_rad + std::max(-max_road_wheel_angle_rad, std::min(max_road_wheel_angle_rad, derived111*steering_wheel_angle_rad)));  // d/dt road_wheel_angle_rad
  dx[37] = joint_slew_rate_radps;  // d/dt joint_slew_rad
  dx[38] = joint_boom_rate_radps;  // d/dt joint_boom_rad
  dx[39] = joint_arm_rate_radps;  // d/dt joint_arm_rad
  dx[40] = joint_tool_rate_radps;  // d/dt joint_tool_rad
  dx[45] = derived113*(pump_motor_speed_cmd_radps - pump_motor_speed_radps);  // d/dt pump_motor_speed_radps
  dx[46] = cse310*derived114*(-p_supply_Pa*supply_leakage_m3psPa + pump_flow_m3ps - relief_flow_m3ps - supply_draw_m3ps)/(cse310 + oil_air_pressure_Pa);  // d/dt p_supply_Pa
  dx[47] = derived115*(-valve_slew + std::max(-1.0, std::min(1.0, valve_cmd_slew)));  // d/dt valve_slew
  dx[48] = p_A_rate_slew_Paps;  // d/dt p_A_slew_Pa
  dx[49] = p_B_rate_slew_Paps;  // d/dt p_B_slew_Pa
  dx[50] = derived115*(-valve_boom + std::max(-1.0, std::min(1.0, valve_cmd_boom)));  // d/dt valve_boom
  dx[51] = p_A_rate_boom_Paps;  // d/dt p_A_boom_Pa
  dx[52] = p_B_rate_boom_Paps;  // d/dt p_B_boom_Pa
  dx[53] = derived115*(-valve_arm + std::max(-1.0, std::min(1.0, valve_cmd_arm)));  // d/dt valve_arm
  dx[54] = p_A_rate_arm_Paps;  // d/dt p_A_arm_Pa
  dx[55] = p_B_rate_arm_Paps;  // d/dt p_B_arm_Pa
  dx[56] = derived115*(-valve_tool + std::max(-1.0, std::min(1.0, valve_cmd_tool)));  // d/dt valve_tool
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
  const double derived12 = p[159];
  const double derived13 = p[160];
  const double derived93 = p[240];
  const double derived94 = p[241];
  const double derived95 = p[242];
  const double derived96 = p[243];
  const double derived97 = p[244];
  const double cog_to_front_axle_m = p[8];
  const double derived6 = p[153];
  const double cse19 = derived6 + front_axle_heave_m;
  const double p_W_front_axle_slider_2 = -cog_to_front_axle_m*s_pitch + cse18*cse19 + z_W_m;
  const double derived9 = p[156];
  const double derived8 = p[155];
  const double cse21 = derived8 + rear_axle_heave_m;
  const double p_W_rear_axle_slider_2 = cse18*cse21 - derived9*s_pitch + z_W_m;
  const double wheelbase_m = p[7];
  const double kingpin_track_m = p[52];
  const double road_wheel_angle_rad = x[36];
  const double tan_road_wheel = std::tan(road_wheel_angle_rad);
  const double cse5 = (0.5)*kingpin_track_m*tan_road_wheel;
  const double cse6 = tan_road_wheel*wheelbase_m;
  const double tan_steer_fl = cse6/(-cse5 + wheelbase_m);
  const double tan_steer_fr = cse6/(cse5 + wheelbase_m);
  const double cse23 = -s_pitch;
  const double tire_R_W_axle_20_fl = cse23;
  const double tire_R_W_axle_20_fr = cse23;
  const double tire_R_W_axle_20_rl = cse23;
  const double tire_R_W_axle_20_rr = cse23;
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
  const double cse20 = derived7 - front_axle_heave_m;
  const double v_front_axle_slider_4 = cog_to_front_axle_m*wz_B_radps + cse20*wx_B_radps + vy_B_mps;
  const double v_front_axle_slider_5 = -cog_to_front_axle_m*wy_B_radps + front_axle_heave_rate_mps + vz_B_mps;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double v_front_axle_5 = c_front_axle_roll*v_front_axle_slider_5 - s_front_axle_roll*v_front_axle_slider_4;
  const double v_front_axle_slider_3 = cse19*wy_B_radps + vx_B_mps;
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double derived10 = p[157];
  const double cse22 = derived10 - rear_axle_heave_m;
  const double v_rear_axle_slider_4 = cse22*wx_B_radps + derived9*wz_B_radps + vy_B_mps;
  const double derived11 = p[158];
  const double v_rear_axle_slider_5 = derived11*wy_B_radps + rear_axle_heave_rate_mps + vz_B_mps;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double v_rear_axle_5 = c_rear_axle_roll*v_rear_axle_slider_5 - s_rear_axle_roll*v_rear_axle_slider_4;
  const double v_rear_axle_slider_3 = cse21*wy_B_radps + vx_B_mps;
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
  const detail::v4d tire_t20 = derived93*tire_t19;
  const detail::v4d tire_slip_speed_mps = detail::v4_sqrt(derived94 + (0.5)*tire_t18 + (0.5)*tire_t20 + (0.5)*detail::v4_sqrt(((tire_t18 - tire_t20)*(tire_t18 - tire_t20)) + (1.0/1000000000000.0)));  // [m/s] slip denominator ~ max(|v|, r_D |w|, v_N)
  const detail::v4d tire_t21 = (1.0/tire_slip_speed_mps);
  const detail::v4d tire_t22 = tire_contact_vx_mps - tire_omega_radps*tire_rolling_radius_m;
  const detail::v4d tire_slip_x = -tire_t21*tire_t22;  // [1] longitudinal slip (> 0 driving)
  const detail::v4d tire_slip_y = -tire_contact_vy_mps*tire_t21;  // [1] lateral slip (~ -tan alpha)
  const detail::v4d tire_t23 = (tire_Fz_N*tire_Fz_N);
  const detail::v4d tire_friction_factor = (1.0/detail::v4_sqrt(1.0 + (derived95*(tire_slip_y*tire_slip_y)*tire_t23 + derived96*(tire_slip_x*tire_slip_x)*tire_t23 + 1.0)/((tire_Fz_N*tire_friction_coefficient + 1.0)*(tire_Fz_N*tire_friction_coefficient + 1.0))));  // [1] saturation of the linear force at mu F_z
  const detail::v4d tire_t24 = tire_defl_x_m*tire_long_stiffness_npm;
  const detail::v4d tire_t25 = tire_Fz_N*tire_friction_factor;
  const detail::v4d tire_t26 = tire_slip_stiffness_per_load*tire_t25;
  const detail::v4d tire_t27 = tire_standstill_damping_nspm/(derived97*((tire_contact_vy_mps*tire_contact_vy_mps) + tire_t18) + 1.0);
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
  const double cse24 = (0.5)*track_front_m;
  const double cse298 = R_W_front_axle_01*cse24;
  const double p_W_front_axle_slider_0 = cog_to_front_axle_m*cse7 + cse13*cse19 + x_W_m;
  const double cse299 = R_W_front_axle_02*derived12 + p_W_front_axle_slider_0;
  const double cse300 = R_W_front_axle_11*cse24;
  const double p_W_front_axle_slider_1 = cog_to_front_axle_m*cse14 + cse16*cse19 + y_W_m;
  const double cse301 = R_W_front_axle_12*derived12 + p_W_front_axle_slider_1;
  const double cse302 = R_W_front_axle_21*cse24;
  const double cse303 = R_W_front_axle_22*derived12 + p_W_front_axle_slider_2;
  const double cse304 = c_front_axle_roll*cse24;
  const double cse305 = derived12*s_front_axle_roll;
  const double cse306 = cse24*s_front_axle_roll;
  const double cse307 = c_front_axle_roll*derived12 + cse19;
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
  const double cse25 = (0.5)*track_rear_m;
  const double cse308 = R_W_rear_axle_01*cse25;
  const double p_W_rear_axle_slider_0 = cse13*cse21 + cse7*derived9 + x_W_m;
  const double cse309 = R_W_rear_axle_02*derived13 + p_W_rear_axle_slider_0;
  const double cse310 = R_W_rear_axle_11*cse25;
  const double p_W_rear_axle_slider_1 = cse14*derived9 + cse16*cse21 + y_W_m;
  const double cse311 = R_W_rear_axle_12*derived13 + p_W_rear_axle_slider_1;
  const double cse312 = R_W_rear_axle_21*cse25;
  const double cse313 = R_W_rear_axle_22*derived13 + p_W_rear_axle_slider_2;
  const double cse314 = c_rear_axle_roll*cse25;
  const double cse315 = derived13*s_rear_axle_roll;
  const double cse316 = cse25*s_rear_axle_roll;
  const double cse317 = c_rear_axle_roll*derived13 + cse21;
  const double Fz_rr_N = tire_Fz_N[3];  // [N] rear right wheel load (lift-off at 0)
  const double Fx_rr_N = tire_Fx_N[3];  // [N] rear right tire force along the wheel heading
  const double Fy_rr_N = tire_Fy_N[3];  // [N] rear right tire force to the wheel's left
  const double slip_x_rr = tire_slip_x[3];  // [1] longitudinal slip (> 0 driving)
  const double slip_y_rr = tire_slip_y[3];  // [1] lateral slip (~ -tan alpha)
  const double cse318 = Fz_fl_N + Fz_rl_N;
  const double cse319 = Fz_fr_N + Fz_rr_N + cse318;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double cse38 = cse10*slew_bearing_y_m + cse13*slew_bearing_z_m + cse7*slew_bearing_x_m + x_W_m;
  const double cse39 = cse14*slew_bearing_x_m + cse15*slew_bearing_y_m + cse16*slew_bearing_z_m + y_W_m;
  const double cse40 = cse17*slew_bearing_y_m + cse18*slew_bearing_z_m - s_pitch*slew_bearing_x_m + z_W_m;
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
  const double derived16 = p[163];
  const double derived17 = p[164];
  const double derived18 = p[165];
  const double derived19 = p[166];
  const double s_boom = trig_sin[5];
  const double boom_cyl_length_m = std::sqrt(-2.0*derived18*(c_boom*derived16 - derived17*s_boom) + derived19);  // [m] pin-to-pin length
  const double derived20 = p[167];
  const double boom_cyl_position_m = boom_cyl_length_m + derived20;  // [m] piston position from fully retracted
  const double boom_lever_m = derived18*(c_boom*derived17 + derived16*s_boom)/boom_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double boom_cyl_velocity_mps = boom_lever_m*joint_boom_rate_radps;  // [m/s] piston velocity
  const double c_arm = trig_cos[6];
  const double derived25 = p[172];
  const double derived26 = p[173];
  const double derived27 = p[174];
  const double derived28 = p[175];
  const double s_arm = trig_sin[6];
  const double arm_cyl_length_m = std::sqrt(-2.0*derived27*(c_arm*derived25 - derived26*s_arm) + derived28);  // [m] pin-to-pin length
  const double derived29 = p[176];
  const double arm_cyl_position_m = arm_cyl_length_m + derived29;  // [m] piston position from fully retracted
  const double arm_lever_m = derived27*(c_arm*derived26 + derived25*s_arm)/arm_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double arm_cyl_velocity_mps = arm_lever_m*joint_arm_rate_radps;  // [m/s] piston velocity
  const double derived38 = p[185];
  const double c_tool = trig_cos[7];
  const double derived34 = p[181];
  const double derived35 = p[182];
  const double derived36 = p[183];
  const double derived37 = p[184];
  const double s_tool = trig_sin[7];
  const double tool_cyl_length_m = std::sqrt(-2.0*derived36*(c_tool*derived34 - derived35*s_tool) + derived37);  // [m] pin-to-pin length
  const double tool_cyl_position_m = derived38 + tool_cyl_length_m;  // [m] piston position from fully retracted
  const double tool_lever_m = derived36*(c_tool*derived35 + derived34*s_tool)/tool_cyl_length_m;  // [m] effective lever arm dL/dphi
  const double tool_cyl_velocity_mps = joint_tool_rate_radps*tool_lever_m;  // [m/s] piston velocity
  const double p_A_slew_Pa = x[48];
  const double p_B_slew_Pa = x[49];
  const double derived101 = p[248];
  const double derived102 = p[249];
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
  const detail::v4d valve_t2 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t1*valve_t1))));
  const detail::v4d valve_t3 = (0.5)*valve_spool;
  const detail::v4d valve_t4 = derived102 + valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap + valve_spool)*(-valve_overlap + valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t5 = -tank_pressure_Pa - valve_t0;
  const detail::v4d valve_t6 = derived102 - valve_t3 + (0.5)*detail::v4_sqrt(((-valve_overlap - valve_spool)*(-valve_overlap - valve_spool)) + (1.0/100000000.0));
  const detail::v4d valve_t7 = valve_K*valve_t6;
  const detail::v4d valve_Q_A_m3ps = valve_K*valve_t1*valve_t2*valve_t4 - valve_t5*valve_t7/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t5*valve_t5)));  // [m^3/s] *: flow into chamber A
  const detail::v4d valve_t8 = -valve_p_B_Pa;
  const detail::v4d valve_t9 = -tank_pressure_Pa - valve_t8;
  const detail::v4d valve_t10 = valve_K*valve_t4;
  const detail::v4d valve_t11 = p_supply_Pa + valve_t8;
  const detail::v4d valve_t12 = (1.0/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t11*valve_t11))));
  const detail::v4d valve_Q_B_m3ps = valve_K*valve_t11*valve_t12*valve_t6 - valve_t10*valve_t9/detail::v4_sqrt(detail::v4_sqrt(derived101 + (valve_t9*valve_t9)));  // [m^3/s] *: flow into chamber B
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
  const double cse37 = derived52 - p_supply_Pa;
  const double pump_flow_m3ps = derived55*pump_motor_speed_radps*((0.5)*std::sqrt((cse37*cse37)*derived53 + (1.0/10000.0)) - 0.5*std::sqrt(((cse37*derived54 - 1.0)*(cse37*derived54 - 1.0)) + (1.0/10000.0)) + 0.5);  // [m^3/s] pump delivery
  const double relief_conductance_m3psPa = p[132];
  const double relief_pressure_Pa = p[131];
  const double relief_flow_m3ps = relief_conductance_m3psPa*((0.5)*p_supply_Pa - 0.5*relief_pressure_Pa + (0.5)*std::sqrt(((p_supply_Pa - relief_pressure_Pa)*(p_supply_Pa - relief_pressure_Pa)) + 1000000.0));  // [m^3/s] relief valve flow
  const double c_slew = trig_cos[8];
  const double boom_pivot_radius_m = p[60];
  const double tool_length_m = p[70];
  const double cse320 = s_tool*tool_length_m;
  const double arm_length_m = p[66];
  const double cse321 = arm_length_m + c_tool*tool_length_m;
  const double cse322 = c_arm*cse320 + cse321*s_arm;
  const double boom_length_m = p[62];
  const double cse323 = boom_length_m + c_arm*cse321 - cse320*s_arm;
  const double cse324 = boom_pivot_radius_m + c_boom*cse323 - cse322*s_boom;
  const double s_slew = trig_sin[8];
  const double derived116 = p[263];
  const double cse325 = c_boom*cse322 + cse323*s_boom;
  const double R_W_slew_00 = c_slew*cse7 + cse10*s_slew;
  const double R_W_slew_02 = cse13;
  const double R_W_boom_00 = R_W_slew_00*c_boom + R_W_slew_02*s_boom;
  const double R_W_boom_02 = -R_W_slew_00*s_boom + R_W_slew_02*c_boom;
  const double R_W_arm_00 = R_W_boom_00*c_arm + R_W_boom_02*s_arm;
  const double R_W_arm_02 = -R_W_boom_00*s_arm + R_W_boom_02*c_arm;
  const double R_W_tool_00 = R_W_arm_00*c_tool + R_W_arm_02*s_tool;
  const double boom_pivot_height_m = p[61];
  const double p_W_slew_0 = cse38;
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
  const double p_W_slew_1 = cse39;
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
  const double p_W_slew_2 = cse40;
  const double p_W_boom_2 = R_W_slew_20*boom_pivot_radius_m + R_W_slew_22*boom_pivot_height_m + p_W_slew_2;
  const double p_W_arm_2 = R_W_boom_20*boom_length_m + p_W_boom_2;
  const double p_W_tool_2 = R_W_arm_20*arm_length_m + p_W_arm_2;
  const double R_W_slew_01 = c_slew*cse10 - cse7*s_slew;
  const double R_W_tool_02 = -R_W_arm_00*s_tool + R_W_arm_02*c_tool;
  const double cse43 = c_slew*wy_B_radps;
  const double cse44 = s_slew*wx_B_radps;
  const double v_slew_1 = cse43 - cse44;
  const double cse45 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse43*slew_bearing_z_m - cse44*slew_bearing_z_m + cse45*wz_B_radps + s_slew*vy_B_mps;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse47 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse47*v_slew_1 + s_boom*v_slew_5;
  const double cse48 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse48*v_slew_1 - s_boom*v_slew_3;
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double cse49 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse49*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse49 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double cse50 = arm_length_m*v_arm_1;
  const double v_tool_3 = c_tool*v_arm_3 - cse50*s_tool + s_tool*v_arm_5;
  const double cse41 = c_slew*wx_B_radps;
  const double cse42 = s_slew*wy_B_radps;
  const double v_slew_0 = cse41 + cse42;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse46 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double v_slew_4 = c_slew*vy_B_mps - cse41*slew_bearing_z_m - cse42*slew_bearing_z_m + cse46*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double cse326 = tool_length_m*v_tool_2 + v_tool_4;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double v_tool_5 = -c_tool*cse50 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse327 = -tool_length_m*v_tool_1 + v_tool_5;
  const double R_W_slew_11 = c_slew*cse15 - cse14*s_slew;
  const double R_W_tool_12 = -R_W_arm_10*s_tool + R_W_arm_12*c_tool;
  const double R_W_slew_21 = c_slew*cse17 + s_pitch*s_slew;
  const double R_W_tool_22 = -R_W_arm_20*s_tool + R_W_arm_22*c_tool;
  const double derived76 = p[223];
  const double slew_mass_kg = p[56];
  const double cse242 = derived76*v_slew_1;
  const double cse250 = slew_mass_kg*v_slew_3;
  const double cse253 = slew_mass_kg*v_slew_5;
  const double cse255 = cse242*v_slew_2 + cse250*v_slew_2 - cse253*v_slew_0;
  const double d_wz_B_radps = dx[8];
  const double cse151 = joint_slew_rate_radps*v_slew_3;
  const double d_wx_B_radps = dx[6];
  const double cse328 = c_slew*d_wx_B_radps;
  const double cse329 = cse328*slew_bearing_z_m;
  const double d_wy_B_radps = dx[7];
  const double cse330 = d_wy_B_radps*s_slew;
  const double cse331 = cse330*slew_bearing_z_m;
  const double derived90 = p[237];
  const double derived91 = p[238];
  const double cse126 = derived91*s_pitch;
  const double derived92 = p[239];
  const double cse127 = cse14*derived92;
  const double cse128 = -cse126 - cse127 + cse7*derived90;
  const double cse332 = cse128 + d_vx_B_mps;
  const double cse333 = cse332*s_slew;
  const double cse130 = cse17*derived91;
  const double cse334 = cse130 - cse15*derived92 - cse9*derived90 + d_vy_B_mps;
  const double cse335 = -c_slew*cse334 + cse151 + cse329 + cse331 + cse333 - cse46*d_wz_B_radps;
  const double cse336 = -cse335;
  const double cse145 = joint_slew_rate_radps*v_slew_1;
  const double cse337 = cse145 + cse328 + cse330;
  const double boom_mass_kg = p[63];
  const double derived68 = p[215];
  const double cse220 = boom_mass_kg*v_boom_5;
  const double cse234 = boom_mass_kg*v_boom_3;
  const double cse235 = derived68*v_boom_1;
  const double cse236 = -cse220*v_boom_0 + cse234*v_boom_2 + cse235*v_boom_0;
  const double cse338 = boom_pivot_height_m*cse337;
  const double cse339 = d_joint_slew_rate_radps + d_wz_B_radps;
  const double cse340 = -boom_pivot_radius_m*cse339 + cse335 + cse338;
  const double cse341 = -cse340;
  const double cse154 = joint_boom_rate_radps*v_boom_0;
  const double cse342 = c_boom*cse339 - cse154 - cse337*s_boom;
  const double arm_mass_kg = p[67];
  const double derived64 = p[211];
  const double cse197 = arm_mass_kg*v_arm_5;
  const double cse211 = arm_mass_kg*v_arm_3;
  const double cse212 = derived64*v_arm_1;
  const double cse213 = -cse197*v_arm_0 + cse211*v_arm_2 + cse212*v_arm_0;
  const double cse343 = boom_length_m*cse342 - cse340;
  const double cse158 = joint_arm_rate_radps*v_arm_0;
  const double cse153 = joint_boom_rate_radps*v_boom_2;
  const double cse344 = c_boom*cse337 + cse153 + cse339*s_boom;
  const double cse345 = c_arm*cse342 - cse158 - cse344*s_arm;
  const double derived59 = p[206];
  const double tool_mass_kg = p[71];
  const double tool_force_x_W_N = u[14];
  const double tool_force_y_W_N = u[15];
  const double tool_force_z_W_N = u[16];
  const double cse51 = cse14*tool_force_y_W_N + cse7*tool_force_x_W_N - s_pitch*tool_force_z_W_N;
  const double cse52 = cse10*tool_force_x_W_N + cse15*tool_force_y_W_N + cse17*tool_force_z_W_N;
  const double F_W_in_slew_1 = c_slew*cse52 - cse51*s_slew;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse172 = derived59*v_tool_1;
  const double cse173 = tool_mass_kg*v_tool_5;
  const double cse186 = tool_mass_kg*v_tool_3;
  const double cse187 = cse172*v_tool_0 - cse173*v_tool_0 + cse186*v_tool_2;
  const double cse188 = -F_W_in_slew_1 + cse187;
  const double cse162 = joint_tool_rate_radps*v_tool_0;
  const double cse157 = joint_arm_rate_radps*v_arm_2;
  const double cse346 = c_arm*cse344 + cse157 + cse342*s_arm;
  const double cse347 = c_tool*cse345 - cse162 - cse346*s_tool;
  const double cse348 = arm_length_m*cse345 + boom_length_m*cse342 + boom_pivot_radius_m*cse339 + c_slew*cse334 - cse151 - cse329 - cse331 - cse333 - cse338 + cse46*d_wz_B_radps;
  const double cse349 = cse188 + cse347*derived59 + cse348*tool_mass_kg;
  const double cse350 = arm_mass_kg*cse343 + cse213 + cse345*derived64 + cse349;
  const double cse351 = boom_mass_kg*cse341 + cse236 + cse342*derived68 + cse350;
  const double cse352 = cse255 + cse336*slew_mass_kg - cse337*derived76 + cse351;
  const double cse247 = derived76*v_slew_0;
  const double cse248 = slew_mass_kg*v_slew_4;
  const double cse254 = cse247*v_slew_2 - cse248*v_slew_2 + cse253*v_slew_1;
  const double cse146 = joint_slew_rate_radps*v_slew_0;
  const double cse353 = d_wx_B_radps*s_slew;
  const double cse354 = -c_slew*d_wy_B_radps + cse146 + cse353;
  const double cse357 = -cse354;
  const double cse148 = joint_slew_rate_radps*v_slew_4;
  const double cse359 = c_slew*cse332 + c_slew*d_wy_B_radps*slew_bearing_z_m + cse148 + cse334*s_slew - cse353*slew_bearing_z_m + cse45*d_wz_B_radps;
  const double cse222 = boom_mass_kg*v_boom_4;
  const double cse233 = -boom_mass_kg*v_boom_1*v_boom_5 + cse222*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double cse155 = joint_boom_rate_radps*v_boom_5;
  const double cse133 = cse18*derived91;
  const double cse358 = cse13*derived90 + cse133 - cse16*derived92 + d_vz_B_mps + d_wx_B_radps*slew_bearing_y_m - d_wy_B_radps*slew_bearing_x_m;
  const double cse360 = c_boom*cse359 + cse155 + cse357*cse47 + cse358*s_boom;
  const double cse199 = arm_mass_kg*v_arm_4;
  const double cse200 = derived64*v_arm_2;
  const double cse214 = cse199*v_arm_0 + cse200*v_arm_0 - cse211*v_arm_1;
  const double cse70 = boom_length_m*c_arm;
  const double cse160 = joint_arm_rate_radps*v_arm_3;
  const double cse355 = cse354 + d_joint_boom_rate_radps;
  const double cse356 = -cse355;
  const double cse156 = -joint_boom_rate_radps*v_boom_3;
  const double cse361 = c_boom*cse358 + cse156 + cse357*cse48 - cse359*s_boom;
  const double cse362 = c_arm*cse361 - cse160 - cse356*cse70 - cse360*s_arm;
  const double cse363 = cse355 + d_joint_arm_rate_radps;
  const double cse365 = -cse363;
  const double F_W_in_slew_0 = c_slew*cse51 + cse52*s_slew;
  const double F_W_in_slew_2 = cse13*tool_force_x_W_N + cse16*tool_force_y_W_N + cse18*tool_force_z_W_N;
  const double F_W_in_boom_0 = F_W_in_slew_0*c_boom + F_W_in_slew_2*s_boom;
  const double F_W_in_boom_2 = -F_W_in_slew_0*s_boom + F_W_in_slew_2*c_boom;
  const double F_W_in_arm_0 = F_W_in_boom_0*c_arm + F_W_in_boom_2*s_arm;
  const double F_W_in_arm_2 = -F_W_in_boom_0*s_arm + F_W_in_boom_2*c_arm;
  const double F_W_in_tool_2 = -F_W_in_arm_0*s_tool + F_W_in_arm_2*c_tool;
  const double cse189 = cse186*v_tool_1;
  const double cse190 = F_W_in_tool_2 + cse189 - derived59*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double cse364 = -cse363 - d_joint_tool_rate_radps;
  const double cse165 = joint_tool_rate_radps*v_tool_3;
  const double cse366 = arm_length_m*cse365;
  const double cse68 = boom_length_m*s_arm;
  const double cse159 = joint_arm_rate_radps*v_arm_5;
  const double cse367 = c_arm*cse360 + cse159 - cse356*cse68 + cse361*s_arm;
  const double cse368 = c_tool*cse362 - c_tool*cse366 - cse165 - cse367*s_tool;
  const double cse369 = -cse190 - cse364*derived59 + cse368*tool_mass_kg;
  const double cse370 = c_tool*cse369;
  const double cse163 = joint_tool_rate_radps*v_tool_5;
  const double F_W_in_tool_0 = F_W_in_arm_0*c_tool + F_W_in_arm_2*s_tool;
  const double cse176 = tool_mass_kg*v_tool_4;
  const double cse184 = cse176*v_tool_2 + derived59*(v_tool_1*v_tool_1) + derived59*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse185 = F_W_in_tool_0 + cse184;
  const double cse371 = -cse185 + tool_mass_kg*(c_tool*cse367 + cse163 + cse362*s_tool - cse366*s_tool);
  const double cse372 = cse371*s_tool;
  const double cse373 = arm_mass_kg*cse362 + cse214 - cse365*derived64 + cse370 + cse372;
  const double cse210 = -arm_mass_kg*v_arm_1*v_arm_5 + cse199*v_arm_2 + derived64*(v_arm_1*v_arm_1) + derived64*(v_arm_2*v_arm_2);
  const double cse374 = arm_mass_kg*cse367 + c_tool*cse371 - cse210 - cse369*s_tool;
  const double cse375 = boom_mass_kg*cse360 + c_arm*cse374 - cse233 - cse373*s_arm;
  const double cse223 = derived68*v_boom_2;
  const double cse237 = cse222*v_boom_0 + cse223*v_boom_0 - cse234*v_boom_1;
  const double cse376 = c_arm*cse373;
  const double cse377 = cse374*s_arm;
  const double cse378 = boom_mass_kg*cse361 + cse237 - cse356*derived68 + cse376 + cse377;
  const double cse379 = c_boom*cse375 + cse254 + cse357*derived76 + cse359*slew_mass_kg - cse378*s_boom;
  const double cse256 = cse248*v_slew_0 - cse250*v_slew_1 - derived76*(v_slew_0*v_slew_0) - derived76*(v_slew_1*v_slew_1);
  const double derived74 = p[221];
  const double slew_izz_kgm2 = p[58];
  const double cse238 = derived74*v_slew_1;
  const double cse239 = derived76*v_slew_3;
  const double cse240 = cse238*v_slew_2 + cse239*v_slew_2 - derived76*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double derived70 = p[217];
  const double cse218 = derived68*v_boom_5;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse231 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse232 = -cse218*v_boom_0 + cse223*v_boom_3 - cse231*v_boom_1 + derived70*v_boom_0*v_boom_1;
  const double derived63 = p[210];
  const double cse194 = derived63*v_arm_1;
  const double cse195 = derived64*v_arm_5;
  const double cse208 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse209 = cse194*v_arm_0 - cse195*v_arm_0 + cse200*v_arm_3 - cse208*v_arm_1;
  const double derived57 = p[204];
  const double cse169 = derived57*v_tool_1;
  const double cse170 = derived59*v_tool_5;
  const double cse175 = derived59*v_tool_2;
  const double tool_inertia_kgm2 = p[73];
  const double cse179 = tool_inertia_kgm2*v_tool_0;
  const double cse182 = cse169*v_tool_0 - cse170*v_tool_0 + cse175*v_tool_3 - cse179*v_tool_1;
  const double cse183 = -F_W_in_slew_1*tool_length_m + cse182;
  const double cse380 = cse183 + cse347*derived57 + cse348*derived59;
  const double cse161 = joint_tool_rate_radps*v_tool_2;
  const double cse166 = derived57*v_tool_2;
  const double cse167 = derived59*v_tool_4;
  const double cse168 = cse166 + cse167;
  const double cse171 = cse169 - cse170;
  const double cse174 = cse172 - cse173;
  const double cse177 = cse175 + cse176;
  const double cse178 = -cse168*v_tool_1 + cse171*v_tool_2 + cse174*v_tool_4 + cse177*v_tool_5;
  const double cse381 = cse178 + tool_inertia_kgm2*(c_tool*cse346 + cse161 + cse345*s_tool);
  const double cse382 = arm_length_m*cse349 + c_tool*cse380 + cse209 + cse343*derived64 + cse345*derived63 + cse381*s_tool;
  const double cse191 = derived63*v_arm_2;
  const double cse192 = derived64*v_arm_4;
  const double cse193 = cse191 + cse192;
  const double cse196 = cse194 - cse195;
  const double cse198 = cse197 - derived64*v_arm_1;
  const double cse201 = cse199 + cse200;
  const double cse202 = -cse193*v_arm_1 + cse196*v_arm_2 - cse198*v_arm_4 + cse201*v_arm_5;
  const double cse383 = c_tool*cse381 + cse202 + cse346*segment_axial_inertia_kgm2 - cse380*s_tool;
  const double cse384 = boom_length_m*cse350 + c_arm*cse382 + cse232 + cse341*derived68 + cse342*derived70 + cse383*s_arm;
  const double cse215 = derived68*v_boom_4;
  const double cse216 = derived70*v_boom_2;
  const double cse217 = cse215 + cse216;
  const double cse219 = -cse218 + derived70*v_boom_1;
  const double cse221 = cse220 - derived68*v_boom_1;
  const double cse224 = cse222 + cse223;
  const double cse225 = -cse217*v_boom_1 + cse219*v_boom_2 - cse221*v_boom_4 + cse224*v_boom_5;
  const double cse385 = c_arm*cse383 + cse225 + cse344*segment_axial_inertia_kgm2 - cse382*s_arm;
  const double cse386 = -boom_pivot_height_m*cse351 + c_boom*cse385 - cse240 - cse336*derived76 + cse337*derived74 - cse384*s_boom;
  const double cse180 = -cse166*v_tool_0 - cse167*v_tool_0 + cse172*v_tool_3 + cse179*v_tool_2;
  const double cse181 = F_W_in_tool_2*tool_length_m + cse180;
  const double cse205 = cse191*v_arm_0;
  const double cse206 = cse192*v_arm_0;
  const double cse228 = cse215*v_boom_0;
  const double cse229 = cse216*v_boom_0;
  const double cse241 = derived74*v_slew_0;
  const double cse243 = derived76*v_slew_4;
  const double cse244 = cse241*v_slew_2 + cse242*v_slew_5 - cse243*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double cse387 = -arm_length_m*cse370 - arm_length_m*cse372 - boom_length_m*cse376 - boom_length_m*cse377 + cse181 - cse205 - cse206 + cse208*v_arm_2 + cse212*v_arm_3 - cse228 - cse229 + cse231*v_boom_2 + cse235*v_boom_3 + cse244 + cse356*derived70 + cse357*derived74 + cse359*derived76 - cse361*derived68 - cse362*derived64 + cse364*derived57 + cse365*derived63 - cse368*derived59 + cse375*cse47 + cse378*cse48;
  const double cse245 = cse238 + cse239;
  const double cse246 = cse241 - cse243;
  const double cse249 = cse247 - cse248;
  const double cse251 = cse242 + cse250;
  const double cse252 = -cse245*v_slew_0 + cse246*v_slew_1 + cse249*v_slew_3 + cse251*v_slew_4;
  const double chassis_mass_kg = p[3];
  const double derived117 = p[264];
  const double front_axle_mass_kg = p[12];
  const double rear_axle_mass_kg = p[13];
  const double arm_com_m = p[68];
  const double cse388 = R_W_arm_00*arm_com_m + p_W_arm_0;
  const double boom_com_m = p[64];
  const double cse389 = R_W_boom_00*boom_com_m + p_W_boom_0;
  const double slew_com_height_m = p[57];
  const double cse390 = R_W_slew_02*slew_com_height_m + p_W_slew_0;
  const double tool_com_m = p[72];
  const double cse391 = R_W_tool_00*tool_com_m + p_W_tool_0;
  const double cse392 = R_W_arm_10*arm_com_m + p_W_arm_1;
  const double cse393 = R_W_boom_10*boom_com_m + p_W_boom_1;
  const double cse394 = R_W_slew_12*slew_com_height_m + p_W_slew_1;
  const double cse395 = R_W_tool_10*tool_com_m + p_W_tool_1;
  const double cse396 = R_W_arm_20*arm_com_m + p_W_arm_2;
  const double cse397 = R_W_boom_20*boom_com_m + p_W_boom_2;
  const double cse398 = R_W_slew_22*slew_com_height_m + p_W_slew_2;
  const double cse399 = R_W_tool_20*tool_com_m + p_W_tool_2;
  const double chassis_ixx_kgm2 = p[4];
  const double chassis_iyy_kgm2 = p[5];
  const double chassis_izz_kgm2 = p[6];
  const double derived80 = p[227];
  const double cse257 = derived80*v_rear_axle_0;
  const double derived81 = p[228];
  const double cse258 = derived81*v_rear_axle_1;
  const double derived82 = p[229];
  const double cse259 = derived82*v_rear_axle_slider_3;
  const double derived79 = p[226];
  const double cse261 = derived79*v_rear_axle_0;
  const double cse262 = derived80*v_rear_axle_4;
  const double cse263 = derived82*v_rear_axle_1;
  const double cse265 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse269 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double derived86 = p[233];
  const double cse275 = derived86*v_front_axle_0;
  const double derived87 = p[234];
  const double cse276 = derived87*v_front_axle_1;
  const double derived88 = p[235];
  const double cse277 = derived88*v_front_axle_slider_3;
  const double derived85 = p[232];
  const double cse279 = derived85*v_front_axle_0;
  const double cse280 = derived86*v_front_axle_4;
  const double cse281 = derived88*v_front_axle_1;
  const double cse283 = front_axle_mass_kg*v_front_axle_4;
  const double cse287 = front_axle_mass_kg*v_front_axle_slider_3;
  const double axle_izz_kgm2 = p[16];
  const double cse400 = (0.5)*axle_izz_kgm2;
  const double cse401 = (0.5)*chassis_mass_kg;
  const double cse402 = (0.5)*segment_axial_inertia_kgm2;
  const double wheel_spin_inertia_kgm2 = p[45];
  const double cse403 = (0.5)*wheel_spin_inertia_kgm2;
  const double cse404 = (0.5)*arm_mass_kg*(v_arm_3*v_arm_3) + (0.5)*boom_mass_kg*(v_boom_3*v_boom_3) + (0.5)*chassis_ixx_kgm2*(wx_B_radps*wx_B_radps) + (0.5)*chassis_iyy_kgm2*(wy_B_radps*wy_B_radps) + (0.5)*chassis_izz_kgm2*(wz_B_radps*wz_B_radps) + (0.5)*cse168*v_tool_2 + (0.5)*cse171*v_tool_1 - 0.5*cse174*v_tool_5 + (0.5)*cse177*v_tool_4 + (0.5)*cse193*v_arm_2 + (0.5)*cse196*v_arm_1 + (0.5)*cse198*v_arm_5 + (0.5)*cse201*v_arm_4 + (0.5)*cse217*v_boom_2 + (0.5)*cse219*v_boom_1 + (0.5)*cse221*v_boom_5 + (0.5)*cse224*v_boom_4 + (0.5)*cse245*v_slew_1 + (0.5)*cse246*v_slew_0 - 0.5*cse249*v_slew_4 + (0.5)*cse251*v_slew_3 + cse400*(v_front_axle_2*v_front_axle_2) + cse400*(v_rear_axle_2*v_rear_axle_2) + cse401*(vx_B_mps*vx_B_mps) + cse401*(vy_B_mps*vy_B_mps) + cse401*(vz_B_mps*vz_B_mps) + cse402*(v_arm_0*v_arm_0) + cse402*(v_boom_0*v_boom_0) + cse403*(wheel_speed_fl_radps*wheel_speed_fl_radps) + cse403*(wheel_speed_fr_radps*wheel_speed_fr_radps) + cse403*(wheel_speed_rl_radps*wheel_speed_rl_radps) + cse403*(wheel_speed_rr_radps*wheel_speed_rr_radps) + (0.5)*front_axle_mass_kg*(v_front_axle_5*v_front_axle_5) + (0.5)*rear_axle_mass_kg*(v_rear_axle_5*v_rear_axle_5) + (0.5)*slew_izz_kgm2*(v_slew_2*v_slew_2) + (0.5)*slew_mass_kg*(v_slew_5*v_slew_5) + (0.5)*tool_inertia_kgm2*(v_tool_0*v_tool_0) + (0.5)*tool_mass_kg*(v_tool_3*v_tool_3) + (0.5)*v_front_axle_0*(cse279 + cse280) + (0.5)*v_front_axle_1*(cse276 + cse277) + (0.5)*v_front_axle_4*(cse275 + cse283) + (0.5)*v_front_axle_slider_3*(cse281 + cse287) + (0.5)*v_rear_axle_0*(cse261 + cse262) + (0.5)*v_rear_axle_1*(cse258 + cse259) + (0.5)*v_rear_axle_4*(cse257 + cse265) + (0.5)*v_rear_axle_slider_3*(cse263 + cse269);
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
  const double derived119 = p[266];
  const double derived121 = p[268];
  const double derived123 = p[270];
  const double derived125 = p[272];
  const double cse26 = (0.25)*boom_cyl_position_m;
  const double cse28 = (0.25)*arm_cyl_position_m;
  const double cse30 = (0.25)*tool_cyl_position_m;
  const double cse405 = (0.5)*cyl_bristle_stiffness_npm;
  const double cse406 = (0.5)*tire_long_stiffness_npm;
  const double cse407 = (0.5)*tire_lat_stiffness_npm;
  const double derived98 = p[245];
  const double cse408 = (0.5)*derived98;
  const double cse409 = ((derived4 + strut_travel_m_front_left)*(derived4 + strut_travel_m_front_left));
  const double cse410 = (0.5)*spring_rate_front_npm;
  const double cse411 = ((derived4 + strut_travel_m_front_right)*(derived4 + strut_travel_m_front_right));
  const double cse412 = ((derived5 + strut_travel_m_rear_left)*(derived5 + strut_travel_m_rear_left));
  const double cse413 = (0.5)*spring_rate_rear_npm;
  const double cse414 = ((derived5 + strut_travel_m_rear_right)*(derived5 + strut_travel_m_rear_right));
  const double cse415 = ((1.0/4000000.0))*strut_travel_m_front_left;
  const double cse416 = -(1.0/4000000.0)*travel_compression_m;
  const double cse417 = -travel_compression_m;
  const double cse418 = cse417 + strut_travel_m_front_left;
  const double cse419 = ((1.0/4000000.0))*strut_travel_m_front_right;
  const double cse420 = cse417 + strut_travel_m_front_right;
  const double cse421 = ((1.0/4000000.0))*strut_travel_m_rear_left;
  const double cse422 = cse417 + strut_travel_m_rear_left;
  const double cse423 = ((1.0/4000000.0))*strut_travel_m_rear_right;
  const double cse424 = cse417 + strut_travel_m_rear_right;
  const double cse425 = ((1.0/4000000.0))*travel_rebound_m;
  const double cse426 = -strut_travel_m_front_left - travel_rebound_m;
  const double cse427 = -strut_travel_m_front_right - travel_rebound_m;
  const double cse428 = -strut_travel_m_rear_left - travel_rebound_m;
  const double cse429 = -strut_travel_m_rear_right - travel_rebound_m;
  const double wheel_height_fl_m = tire_wheel_height_m[0];  // [m] front left wheel centre above the road
  const double cse430 = tire_radius_m - wheel_height_fl_m;
  const double derived124 = p[271];
  const double cse431 = (cse430*cse430)*derived124;
  const double cse432 = ((1.0/100.0))*tire_vertical_stiffness_npm;
  const double cse433 = (0.25)*tire_vertical_stiffness_npm;
  const double wheel_height_fr_m = tire_wheel_height_m[1];  // [m] front right wheel centre above the road
  const double cse434 = tire_radius_m - wheel_height_fr_m;
  const double cse435 = (cse434*cse434)*derived124;
  const double wheel_height_rl_m = tire_wheel_height_m[2];  // [m] rear left wheel centre above the road
  const double cse436 = tire_radius_m - wheel_height_rl_m;
  const double cse437 = (cse436*cse436)*derived124;
  const double wheel_height_rr_m = tire_wheel_height_m[3];  // [m] rear right wheel centre above the road
  const double cse438 = tire_radius_m - wheel_height_rr_m;
  const double cse439 = (cse438*cse438)*derived124;
  const double cse440 = (arm_cyl_position_m*arm_cyl_position_m);
  const double cse441 = 1000.0*arm_cyl_position_m;
  const double derived118 = p[265];
  const double cse442 = arm_cyl_position_m + derived118;
  const double cse443 = (cse442*cse442);
  const double cse444 = (boom_cyl_position_m*boom_cyl_position_m);
  const double cse445 = 1000.0*boom_cyl_position_m;
  const double derived120 = p[267];
  const double cse446 = boom_cyl_position_m + derived120;
  const double cse447 = (cse446*cse446);
  const double cse448 = (tool_cyl_position_m*tool_cyl_position_m);
  const double cse449 = 1000.0*tool_cyl_position_m;
  const double derived122 = p[269];
  const double cse450 = derived122 + tool_cyl_position_m;
  const double cse451 = (cse450*cse450);
  const double cse452 = -joint_slew_rad + slew_min_rad;
  const double cse453 = (cse452*cse452);
  const double cse454 = joint_slew_rad - slew_max_rad;
  const double cse455 = (cse454*cse454);
  const double cse456 = 1000.0*joint_slew_rad;
  const double cse457 = (arm_bristle_m*arm_bristle_m)*cse405 - arm_mass_kg*(-cse388*derived90 + cse392*derived92 - cse396*derived91) + (boom_bristle_m*boom_bristle_m)*cse405 - boom_mass_kg*(-cse389*derived90 + cse393*derived92 - cse397*derived91) + (brake_bristle_fl_rad*brake_bristle_fl_rad)*brake_capacity_fl_Nm*cse408 + (brake_bristle_fr_rad*brake_bristle_fr_rad)*brake_capacity_fr_Nm*cse408 + (brake_bristle_rl_rad*brake_bristle_rl_rad)*brake_capacity_rl_Nm*cse408 + (brake_bristle_rr_rad*brake_bristle_rr_rad)*brake_capacity_rr_Nm*cse408 + bump_stop_rate_npm2*(-cse415 - cse425 + ((1.0/6.0))*(cse426*cse426*cse426) + ((1.0/6.0))*(((cse426*cse426) + (1.0/1000000.0))*std::sqrt((cse426*cse426) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse415 + cse416 + ((1.0/6.0))*(cse418*cse418*cse418) + ((1.0/6.0))*(((cse418*cse418) + (1.0/1000000.0))*std::sqrt((cse418*cse418) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse416 + cse419 + ((1.0/6.0))*(cse420*cse420*cse420) + ((1.0/6.0))*(((cse420*cse420) + (1.0/1000000.0))*std::sqrt((cse420*cse420) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse416 + cse421 + ((1.0/6.0))*(cse422*cse422*cse422) + ((1.0/6.0))*(((cse422*cse422) + (1.0/1000000.0))*std::sqrt((cse422*cse422) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(cse416 + cse423 + ((1.0/6.0))*(cse424*cse424*cse424) + ((1.0/6.0))*(((cse424*cse424) + (1.0/1000000.0))*std::sqrt((cse424*cse424) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse419 - cse425 + ((1.0/6.0))*(cse427*cse427*cse427) + ((1.0/6.0))*(((cse427*cse427) + (1.0/1000000.0))*std::sqrt((cse427*cse427) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse421 - cse425 + ((1.0/6.0))*(cse428*cse428*cse428) + ((1.0/6.0))*(((cse428*cse428) + (1.0/1000000.0))*std::sqrt((cse428*cse428) + (1.0/1000000.0)))) + bump_stop_rate_npm2*(-cse423 - cse425 + ((1.0/6.0))*(cse429*cse429*cse429) + ((1.0/6.0))*(((cse429*cse429) + (1.0/1000000.0))*std::sqrt((cse429*cse429) + (1.0/1000000.0)))) - chassis_mass_kg*(-derived90*x_W_m - derived91*z_W_m + derived92*y_W_m) + cse405*(tool_bristle_m*tool_bristle_m) + cse406*(tire_defl_x_fl_m*tire_defl_x_fl_m) + cse406*(tire_defl_x_fr_m*tire_defl_x_fr_m) + cse406*(tire_defl_x_rl_m*tire_defl_x_rl_m) + cse406*(tire_defl_x_rr_m*tire_defl_x_rr_m) + cse407*(tire_defl_y_fl_m*tire_defl_y_fl_m) + cse407*(tire_defl_y_fr_m*tire_defl_y_fr_m) + cse407*(tire_defl_y_rl_m*tire_defl_y_rl_m) + cse407*(tire_defl_y_rr_m*tire_defl_y_rr_m) + cse409*cse410 + cse410*cse411 + cse412*cse413 + cse413*cse414 + cylinder_stop_stiffness_npm*(-cse26*std::sqrt(cse444 + (1.0/1000000.0)) + (0.25)*cse444 + (0.25)*cse446*std::sqrt(cse447 + (1.0/1000000.0)) + (0.25)*cse447 - (1.0/4000000.0)*std::asinh(cse445) + ((1.0/4000000.0))*std::asinh(cse445 + derived121)) + cylinder_stop_stiffness_npm*(-cse28*std::sqrt(cse440 + (1.0/1000000.0)) + (0.25)*cse440 + (0.25)*cse442*std::sqrt(cse443 + (1.0/1000000.0)) + (0.25)*cse443 - (1.0/4000000.0)*std::asinh(cse441) + ((1.0/4000000.0))*std::asinh(cse441 + derived119)) + cylinder_stop_stiffness_npm*(-cse30*std::sqrt(cse448 + (1.0/1000000.0)) + (0.25)*cse448 + (0.25)*cse450*std::sqrt(cse451 + (1.0/1000000.0)) + (0.25)*cse451 - (1.0/4000000.0)*std::asinh(cse449) + ((1.0/4000000.0))*std::asinh(cse449 + derived123)) + derived125*(cse430*cse433*std::sqrt(cse431 + 10000.0) + (0.25)*cse431 + 2500.0*std::asinh(cse430*cse432)) + derived125*(cse433*cse434*std::sqrt(cse435 + 10000.0) + (0.25)*cse435 + 2500.0*std::asinh(cse432*cse434)) + derived125*(cse433*cse436*std::sqrt(cse437 + 10000.0) + (0.25)*cse437 + 2500.0*std::asinh(cse432*cse436)) + derived125*(cse433*cse438*std::sqrt(cse439 + 10000.0) + (0.25)*cse439 + 2500.0*std::asinh(cse432*cse438)) - front_axle_mass_kg*(-cse299*derived90 + cse301*derived92 - cse303*derived91) - rear_axle_mass_kg*(-cse309*derived90 + cse311*derived92 - cse313*derived91) + (0.5)*(slew_bristle_rad*slew_bristle_rad)*slew_bristle_stiffness_Nmprad - slew_mass_kg*(-cse390*derived90 + cse394*derived92 - cse398*derived91) + slew_stop_stiffness_Nmprad*((0.25)*cse452*std::sqrt(cse453 + (1.0/1000000.0)) + (0.25)*cse453 + (0.25)*cse454*std::sqrt(cse455 + (1.0/1000000.0)) + (0.25)*cse455 + ((1.0/4000000.0))*std::asinh(cse456 - 1000.0*slew_max_rad) - (1.0/4000000.0)*std::asinh(cse456 - 1000.0*slew_min_rad)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse409 + (1.0/100000000.0))*std::sqrt(cse409 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse411 + (1.0/100000000.0))*std::sqrt(cse411 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse412 + (1.0/100000000.0))*std::sqrt(cse412 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) + spring_rate_quadratic_npm2*(((1.0/3.0))*((cse414 + (1.0/100000000.0))*std::sqrt(cse414 + (1.0/100000000.0))) + (-1.0/3000000000000.0)) - tool_mass_kg*(-cse391*derived90 + cse395*derived92 - cse399*derived91);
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
  y[34] = cse298 + cse299;  // wheel_centre_fl_x_W_m
  y[35] = cse300 + cse301;  // wheel_centre_fl_y_W_m
  y[36] = cse302 + cse303;  // wheel_centre_fl_z_W_m
  y[37] = cog_to_front_axle_m;  // wheel_centre_fl_x_C_m
  y[38] = cse304 - cse305;  // wheel_centre_fl_y_C_m
  y[39] = cse306 + cse307;  // wheel_centre_fl_z_C_m
  y[40] = Fz_fr_N;  // wheel_load_fr_N
  y[41] = Fx_fr_N;  // tire_force_x_fr_N
  y[42] = Fy_fr_N;  // tire_force_y_fr_N
  y[43] = slip_x_fr;  // slip_x_fr
  y[44] = slip_y_fr;  // slip_y_fr
  y[45] = wheel_speed_fr_radps;  // wheel_speed_fr_radps
  y[46] = std::atan(tan_steer_fr);  // road_wheel_angle_fr_rad
  y[47] = -cse298 + cse299;  // wheel_centre_fr_x_W_m
  y[48] = -cse300 + cse301;  // wheel_centre_fr_y_W_m
  y[49] = -cse302 + cse303;  // wheel_centre_fr_z_W_m
  y[50] = cog_to_front_axle_m;  // wheel_centre_fr_x_C_m
  y[51] = -cse304 - cse305;  // wheel_centre_fr_y_C_m
  y[52] = -cse306 + cse307;  // wheel_centre_fr_z_C_m
  y[53] = Fz_rl_N;  // wheel_load_rl_N
  y[54] = Fx_rl_N;  // tire_force_x_rl_N
  y[55] = Fy_rl_N;  // tire_force_y_rl_N
  y[56] = slip_x_rl;  // slip_x_rl
  y[57] = slip_y_rl;  // slip_y_rl
  y[58] = wheel_speed_rl_radps;  // wheel_speed_rl_radps
  y[59] = 0.0;  // road_wheel_angle_rl_rad
  y[60] = cse308 + cse309;  // wheel_centre_rl_x_W_m
  y[61] = cse310 + cse311;  // wheel_centre_rl_y_W_m
  y[62] = cse312 + cse313;  // wheel_centre_rl_z_W_m
  y[63] = derived9;  // wheel_centre_rl_x_C_m
  y[64] = cse314 - cse315;  // wheel_centre_rl_y_C_m
  y[65] = cse316 + cse317;  // wheel_centre_rl_z_C_m
  y[66] = Fz_rr_N;  // wheel_load_rr_N
  y[67] = Fx_rr_N;  // tire_force_x_rr_N
  y[68] = Fy_rr_N;  // tire_force_y_rr_N
  y[69] = slip_x_rr;  // slip_x_rr
  y[70] = slip_y_rr;  // slip_y_rr
  y[71] = wheel_speed_rr_radps;  // wheel_speed_rr_radps
  y[72] = 0.0;  // road_wheel_angle_rr_rad
  y[73] = -cse308 + cse309;  // wheel_centre_rr_x_W_m
  y[74] = -cse310 + cse311;  // wheel_centre_rr_y_W_m
  y[75] = -cse312 + cse313;  // wheel_centre_rr_z_W_m
  y[76] = derived9;  // wheel_centre_rr_x_C_m
  y[77] = -cse314 - cse315;  // wheel_centre_rr_y_C_m
  y[78] = -cse316 + cse317;  // wheel_centre_rr_z_C_m
  y[79] = cse319;  // wheel_load_total_N
  y[80] = (-Fz_fr_N - Fz_rr_N + cse318)/cse319;  // load_transfer_ratio
  y[81] = cse38;  // slew_bearing_x_W_m
  y[82] = cse39;  // slew_bearing_y_W_m
  y[83] = cse40;  // slew_bearing_z_W_m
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
  y[142] = c_slew*cse324 + slew_bearing_x_m;  // tool_tip_x_C_m
  y[143] = cse324*s_slew + slew_bearing_y_m;  // tool_tip_y_C_m
  y[144] = cse325 + derived116;  // tool_tip_z_C_m
  y[145] = R_W_tool_00*tool_length_m + p_W_tool_0;  // tool_tip_x_W_m
  y[146] = R_W_tool_10*tool_length_m + p_W_tool_1;  // tool_tip_y_W_m
  y[147] = R_W_tool_20*tool_length_m + p_W_tool_2;  // tool_tip_z_W_m
  y[148] = R_W_slew_01*cse326 + R_W_tool_00*v_tool_3 + R_W_tool_02*cse327;  // tool_tip_vx_W_mps
  y[149] = R_W_slew_11*cse326 + R_W_tool_10*v_tool_3 + R_W_tool_12*cse327;  // tool_tip_vy_W_mps
  y[150] = R_W_slew_21*cse326 + R_W_tool_20*v_tool_3 + R_W_tool_22*cse327;  // tool_tip_vz_W_mps
  y[151] = cse324;  // tool_reach_m
  y[152] = boom_pivot_height_m + cse325;  // tool_height_m
  y[153] = joint_arm_rad + joint_boom_rad + joint_tool_rad;  // tool_pitch_rad
  y[154] = -c_slew*cse379 + cse352*s_slew;  // base_force_x_C_N
  y[155] = -c_slew*cse352 - cse379*s_slew;  // base_force_y_C_N
  y[156] = -c_boom*cse378 - cse256 - cse358*slew_mass_kg - cse375*s_boom;  // base_force_z_C_N
  y[157] = -c_slew*cse386 + cse387*s_slew;  // base_moment_x_C_Nm
  y[158] = -c_slew*cse387 - cse386*s_slew;  // base_moment_y_C_Nm
  y[159] = -boom_pivot_radius_m*cse351 - c_boom*cse384 - cse252 - cse339*slew_izz_kgm2 - cse385*s_boom;  // base_moment_z_C_Nm
  y[160] = derived117*(arm_mass_kg*cse388 + boom_mass_kg*cse389 + chassis_mass_kg*x_W_m + cse299*front_axle_mass_kg + cse309*rear_axle_mass_kg + cse390*slew_mass_kg + cse391*tool_mass_kg);  // machine_com_x_W_m
  y[161] = derived117*(arm_mass_kg*cse392 + boom_mass_kg*cse393 + chassis_mass_kg*y_W_m + cse301*front_axle_mass_kg + cse311*rear_axle_mass_kg + cse394*slew_mass_kg + cse395*tool_mass_kg);  // machine_com_y_W_m
  y[162] = derived117*(arm_mass_kg*cse396 + boom_mass_kg*cse397 + chassis_mass_kg*z_W_m + cse303*front_axle_mass_kg + cse313*rear_axle_mass_kg + cse398*slew_mass_kg + cse399*tool_mass_kg);  // machine_com_z_W_m
  y[163] = cse404;  // energy_kinetic_J
  y[164] = cse457;  // energy_potential_J
  y[165] = cse404 + cse457;  // energy_mechanical_J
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
  const double derived74 = p[221];
  const double derived76 = p[223];
  const double s_boom = trig_sin[0];
  const double slew_izz_kgm2 = p[58];
  const double c_slew = trig_cos[1];
  const double wx_B_radps = x[6];
  const double cse35 = c_slew*wx_B_radps;
  const double s_slew = trig_sin[1];
  const double wy_B_radps = x[7];
  const double cse36 = s_slew*wy_B_radps;
  const double v_slew_0 = cse35 + cse36;
  const double cse37 = c_slew*wy_B_radps;
  const double cse38 = s_slew*wx_B_radps;
  const double v_slew_1 = cse37 - cse38;
  const double joint_slew_rate_radps = x[41];
  const double wz_B_radps = x[8];
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double vz_B_mps = x[11];
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse220 = derived74*v_slew_1;
  const double slew_bearing_z_m = p[55];
  const double vx_B_mps = x[9];
  const double vy_B_mps = x[10];
  const double cse39 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse37*slew_bearing_z_m - cse38*slew_bearing_z_m + cse39*wz_B_radps + s_slew*vy_B_mps;
  const double cse221 = derived76*v_slew_3;
  const double cse222 = cse220*v_slew_2 + cse221*v_slew_2 - derived76*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double cse139 = joint_slew_rate_radps*v_slew_1;
  const double ud0 = ud[0];
  const double cse270 = c_slew*ud0;
  const double ud1 = ud[1];
  const double cse271 = s_slew*ud1;
  const double cse272 = cse139 + cse270 + cse271;
  const double boom_mass_kg = p[63];
  const double derived68 = p[215];
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double boom_pivot_radius_m = p[60];
  const double cse42 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse42*v_slew_1 - s_boom*v_slew_3;
  const double cse204 = boom_mass_kg*v_boom_5;
  const double cse41 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse41*v_slew_1 + s_boom*v_slew_5;
  const double cse216 = boom_mass_kg*v_boom_3;
  const double joint_boom_rate_radps = x[42];
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double cse217 = derived68*v_boom_1;
  const double cse218 = -cse204*v_boom_0 + cse216*v_boom_2 + cse217*v_boom_0;
  const double cse273 = boom_pivot_height_m*cse272;
  const double ud10 = ud[10];
  const double ud2 = ud[2];
  const double cse274 = ud10 + ud2;
  const double cse40 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double cse145 = joint_slew_rate_radps*v_slew_3;
  const double cse275 = cse270*slew_bearing_z_m;
  const double cse276 = cse271*slew_bearing_z_m;
  const double ud3 = ud[3];
  const double derived90 = p[237];
  const double c_pitch = trig_cos[2];
  const double c_yaw = trig_cos[3];
  const double cse7 = c_pitch*c_yaw;
  const double derived91 = p[238];
  const double s_pitch = trig_sin[2];
  const double cse120 = derived91*s_pitch;
  const double derived92 = p[239];
  const double s_yaw = trig_sin[3];
  const double cse14 = c_pitch*s_yaw;
  const double cse121 = cse14*derived92;
  const double cse122 = -cse120 - cse121 + cse7*derived90;
  const double cse277 = cse122 + ud3;
  const double cse278 = cse277*s_slew;
  const double ud4 = ud[4];
  const double s_roll = trig_sin[4];
  const double c_roll = trig_cos[4];
  const double cse8 = c_roll*s_yaw;
  const double cse9 = -c_yaw*s_pitch*s_roll + cse8;
  const double cse11 = s_roll*s_yaw;
  const double cse12 = c_roll*c_yaw;
  const double cse15 = cse11*s_pitch + cse12;
  const double cse17 = c_pitch*s_roll;
  const double cse124 = cse17*derived91;
  const double cse279 = cse124 - cse15*derived92 - cse9*derived90 + ud4;
  const double cse280 = -c_slew*cse279 + cse145 + cse275 + cse276 + cse278 - cse40*ud2;
  const double cse281 = -boom_pivot_radius_m*cse274 + cse273 + cse280;
  const double cse282 = -cse281;
  const double cse148 = joint_boom_rate_radps*v_boom_0;
  const double cse283 = c_boom*cse274 - cse148 - cse272*s_boom;
  const double arm_mass_kg = p[67];
  const double derived64 = p[211];
  const double c_arm = trig_cos[5];
  const double s_arm = trig_sin[5];
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double boom_length_m = p[62];
  const double cse43 = boom_length_m*v_boom_1;
  const double v_arm_5 = -c_arm*cse43 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse185 = arm_mass_kg*v_arm_5;
  const double v_arm_3 = c_arm*v_boom_3 - cse43*s_arm + s_arm*v_boom_5;
  const double cse197 = arm_mass_kg*v_arm_3;
  const double joint_arm_rate_radps = x[43];
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double cse198 = derived64*v_arm_1;
  const double cse199 = -cse185*v_arm_0 + cse197*v_arm_2 + cse198*v_arm_0;
  const double cse284 = boom_length_m*cse283 - cse281;
  const double cse152 = joint_arm_rate_radps*v_arm_0;
  const double cse147 = joint_boom_rate_radps*v_boom_2;
  const double cse285 = c_boom*cse272 + cse147 + cse274*s_boom;
  const double cse286 = c_arm*cse283 - cse152 - cse285*s_arm;
  const double derived59 = p[206];
  const double tool_mass_kg = p[71];
  const double tool_force_x_W_N = u[14];
  const double tool_force_y_W_N = u[15];
  const double tool_force_z_W_N = u[16];
  const double cse45 = cse14*tool_force_y_W_N + cse7*tool_force_x_W_N - s_pitch*tool_force_z_W_N;
  const double cse10 = -cse9;
  const double cse46 = cse10*tool_force_x_W_N + cse15*tool_force_y_W_N + cse17*tool_force_z_W_N;
  const double F_W_in_slew_1 = c_slew*cse46 - cse45*s_slew;
  const double c_tool = trig_cos[6];
  const double s_tool = trig_sin[6];
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double joint_tool_rate_radps = x[44];
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double cse164 = derived59*v_tool_1;
  const double arm_length_m = p[66];
  const double cse44 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse44 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double cse165 = tool_mass_kg*v_tool_5;
  const double v_tool_3 = c_tool*v_arm_3 - cse44*s_tool + s_tool*v_arm_5;
  const double cse176 = tool_mass_kg*v_tool_3;
  const double cse177 = cse164*v_tool_0 - cse165*v_tool_0 + cse176*v_tool_2;
  const double cse178 = -F_W_in_slew_1 + cse177;
  const double cse156 = joint_tool_rate_radps*v_tool_0;
  const double cse151 = joint_arm_rate_radps*v_arm_2;
  const double cse287 = c_arm*cse285 + cse151 + cse283*s_arm;
  const double cse288 = c_tool*cse286 - cse156 - cse287*s_tool;
  const double cse289 = arm_length_m*cse286 + boom_length_m*cse283 + boom_pivot_radius_m*cse274 + c_slew*cse279 - cse145 - cse273 - cse275 - cse276 - cse278 + cse40*ud2;
  const double cse290 = cse178 + cse288*derived59 + cse289*tool_mass_kg;
  const double cse291 = arm_mass_kg*cse284 + cse199 + cse286*derived64 + cse290;
  const double cse292 = boom_mass_kg*cse282 + cse218 + cse283*derived68 + cse291;
  const double cse293 = -cse280;
  const double derived70 = p[217];
  const double cse203 = derived68*v_boom_5;
  const double cse206 = derived68*v_boom_2;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse213 = segment_axial_inertia_kgm2*v_boom_0;
  const double cse214 = -cse203*v_boom_0 + cse206*v_boom_3 - cse213*v_boom_1 + derived70*v_boom_0*v_boom_1;
  const double derived63 = p[210];
  const double cse183 = derived63*v_arm_1;
  const double cse184 = derived64*v_arm_5;
  const double cse187 = derived64*v_arm_2;
  const double cse194 = segment_axial_inertia_kgm2*v_arm_0;
  const double cse195 = cse183*v_arm_0 - cse184*v_arm_0 + cse187*v_arm_3 - cse194*v_arm_1;
  const double derived57 = p[204];
  const double tool_length_m = p[70];
  const double cse162 = derived57*v_tool_1;
  const double cse163 = derived59*v_tool_5;
  const double cse166 = derived59*v_tool_2;
  const double tool_inertia_kgm2 = p[73];
  const double cse169 = tool_inertia_kgm2*v_tool_0;
  const double cse172 = cse162*v_tool_0 - cse163*v_tool_0 + cse166*v_tool_3 - cse169*v_tool_1;
  const double cse173 = -F_W_in_slew_1*tool_length_m + cse172;
  const double cse294 = cse173 + cse288*derived57 + cse289*derived59;
  const double cse155 = joint_tool_rate_radps*v_tool_2;
  const double v_slew_4 = c_slew*vy_B_mps - cse35*slew_bearing_z_m - cse36*slew_bearing_z_m + cse40*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double cse160 = derived57*v_tool_2;
  const double cse161 = derived59*v_tool_4;
  const double cse167 = tool_mass_kg*v_tool_4;
  const double cse168 = v_tool_1*(-cse160 - cse161) + v_tool_2*(cse162 - cse163) + v_tool_4*(cse164 - cse165) + v_tool_5*(cse166 + cse167);
  const double cse295 = cse168 + tool_inertia_kgm2*(c_tool*cse287 + cse155 + cse286*s_tool);
  const double cse296 = arm_length_m*cse290 + c_tool*cse294 + cse195 + cse284*derived64 + cse286*derived63 + cse295*s_tool;
  const double cse181 = derived63*v_arm_2;
  const double cse182 = derived64*v_arm_4;
  const double cse186 = arm_mass_kg*v_arm_4;
  const double cse188 = v_arm_1*(-cse181 - cse182) + v_arm_2*(cse183 - cse184) + v_arm_4*(-cse185 + derived64*v_arm_1) + v_arm_5*(cse186 + cse187);
  const double cse297 = c_tool*cse295 + cse188 + cse287*segment_axial_inertia_kgm2 - cse294*s_tool;
  const double cse298 = boom_length_m*cse291 + c_arm*cse296 + cse214 + cse282*derived68 + cse283*derived70 + cse297*s_arm;
  const double cse201 = derived68*v_boom_4;
  const double cse202 = derived70*v_boom_2;
  const double cse205 = boom_mass_kg*v_boom_4;
  const double cse207 = v_boom_1*(-cse201 - cse202) + v_boom_2*(-cse203 + derived70*v_boom_1) + v_boom_4*(-cse204 + derived68*v_boom_1) + v_boom_5*(cse205 + cse206);
  const double cse299 = c_arm*cse297 + cse207 + cse285*segment_axial_inertia_kgm2 - cse296*s_arm;
  const double F_W_in_slew_0 = c_slew*cse45 + cse46*s_slew;
  const double cse13 = cse11 + cse12*s_pitch;
  const double cse16 = -c_yaw*s_roll + cse8*s_pitch;
  const double cse18 = c_pitch*c_roll;
  const double F_W_in_slew_2 = cse13*tool_force_x_W_N + cse16*tool_force_y_W_N + cse18*tool_force_z_W_N;
  const double F_W_in_boom_0 = F_W_in_slew_0*c_boom + F_W_in_slew_2*s_boom;
  const double F_W_in_boom_2 = -F_W_in_slew_0*s_boom + F_W_in_slew_2*c_boom;
  const double F_W_in_arm_0 = F_W_in_boom_0*c_arm + F_W_in_boom_2*s_arm;
  const double F_W_in_arm_2 = -F_W_in_boom_0*s_arm + F_W_in_boom_2*c_arm;
  const double F_W_in_tool_2 = -F_W_in_arm_0*s_tool + F_W_in_arm_2*c_tool;
  const double cse170 = -cse160*v_tool_0 - cse161*v_tool_0 + cse164*v_tool_3 + cse169*v_tool_2;
  const double cse171 = F_W_in_tool_2*tool_length_m + cse170;
  const double cse191 = cse181*v_arm_0;
  const double cse192 = cse182*v_arm_0;
  const double cse210 = cse201*v_boom_0;
  const double cse211 = cse202*v_boom_0;
  const double cse223 = derived74*v_slew_0;
  const double cse224 = derived76*v_slew_1;
  const double cse225 = derived76*v_slew_4;
  const double cse226 = cse223*v_slew_2 + cse224*v_slew_5 - cse225*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double ud13 = ud[13];
  const double ud12 = ud[12];
  const double ud11 = ud[11];
  const double cse140 = joint_slew_rate_radps*v_slew_0;
  const double cse300 = s_slew*ud0;
  const double cse301 = -c_slew*ud1 + cse140 + cse300;
  const double cse302 = cse301 + ud11;
  const double cse303 = cse302 + ud12;
  const double cse304 = -cse303 - ud13;
  const double cse305 = -cse303;
  const double cse306 = -cse302;
  const double cse307 = -cse301;
  const double cse142 = joint_slew_rate_radps*v_slew_4;
  const double cse308 = c_slew*cse277 + c_slew*slew_bearing_z_m*ud1 + cse142 + cse279*s_slew - cse300*slew_bearing_z_m + cse39*ud2;
  const double cse150 = -joint_boom_rate_radps*v_boom_3;
  const double ud5 = ud[5];
  const double cse127 = cse18*derived91;
  const double cse309 = cse127 + cse13*derived90 - cse16*derived92 - slew_bearing_x_m*ud1 + slew_bearing_y_m*ud0 + ud5;
  const double cse311 = c_boom*cse309 + cse150 + cse307*cse42 - cse308*s_boom;
  const double cse64 = boom_length_m*c_arm;
  const double cse154 = joint_arm_rate_radps*v_arm_3;
  const double cse149 = joint_boom_rate_radps*v_boom_5;
  const double cse310 = c_boom*cse308 + cse149 + cse307*cse41 + cse309*s_boom;
  const double cse312 = c_arm*cse311 - cse154 - cse306*cse64 - cse310*s_arm;
  const double cse159 = joint_tool_rate_radps*v_tool_3;
  const double cse313 = arm_length_m*cse305;
  const double cse62 = boom_length_m*s_arm;
  const double cse153 = joint_arm_rate_radps*v_arm_5;
  const double cse314 = c_arm*cse310 + cse153 - cse306*cse62 + cse311*s_arm;
  const double cse315 = c_tool*cse312 - c_tool*cse313 - cse159 - cse314*s_tool;
  const double cse179 = cse176*v_tool_1;
  const double cse180 = F_W_in_tool_2 + cse179 - derived59*v_tool_0*v_tool_2 - tool_mass_kg*v_tool_0*v_tool_4;
  const double cse316 = -cse180 - cse304*derived59 + cse315*tool_mass_kg;
  const double cse317 = c_tool*cse316;
  const double cse157 = joint_tool_rate_radps*v_tool_5;
  const double F_W_in_tool_0 = F_W_in_arm_0*c_tool + F_W_in_arm_2*s_tool;
  const double cse174 = cse167*v_tool_2 + derived59*(v_tool_1*v_tool_1) + derived59*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double cse175 = F_W_in_tool_0 + cse174;
  const double cse318 = -cse175 + tool_mass_kg*(c_tool*cse314 + cse157 + cse312*s_tool - cse313*s_tool);
  const double cse319 = cse318*s_tool;
  const double cse215 = -boom_mass_kg*v_boom_1*v_boom_5 + cse205*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double cse200 = cse186*v_arm_0 + cse187*v_arm_0 - cse197*v_arm_1;
  const double cse320 = arm_mass_kg*cse312 + cse200 - cse305*derived64 + cse317 + cse319;
  const double cse196 = -arm_mass_kg*v_arm_1*v_arm_5 + cse186*v_arm_2 + derived64*(v_arm_1*v_arm_1) + derived64*(v_arm_2*v_arm_2);
  const double cse321 = arm_mass_kg*cse314 + c_tool*cse318 - cse196 - cse316*s_tool;
  const double cse322 = boom_mass_kg*cse310 + c_arm*cse321 - cse215 - cse320*s_arm;
  const double cse323 = c_arm*cse320;
  const double cse324 = cse321*s_arm;
  const double cse219 = cse205*v_boom_0 + cse206*v_boom_0 - cse216*v_boom_1;
  const double cse325 = boom_mass_kg*cse311 + cse219 - cse306*derived68 + cse323 + cse324;
  const double cse227 = derived76*v_slew_0;
  const double slew_mass_kg = p[56];
  const double cse228 = slew_mass_kg*v_slew_4;
  const double cse229 = slew_mass_kg*v_slew_3;
  const double cse230 = v_slew_0*(-cse220 - cse221) + v_slew_1*(cse223 - cse225) + v_slew_3*(cse227 - cse228) + v_slew_4*(cse224 + cse229);
  const double cse231 = slew_mass_kg*v_slew_5;
  const double cse232 = cse227*v_slew_2 - cse228*v_slew_2 + cse231*v_slew_1;
  const double cse233 = cse224*v_slew_2 + cse229*v_slew_2 - cse231*v_slew_0;
  const double cse234 = cse228*v_slew_0 - cse229*v_slew_1 - derived76*(v_slew_0*v_slew_0) - derived76*(v_slew_1*v_slew_1);
  w[0] = -boom_pivot_height_m*cse292 + c_boom*cse299 - cse222 + cse272*derived74 - cse293*derived76 - cse298*s_boom;
  w[1] = -arm_length_m*cse317 - arm_length_m*cse319 - boom_length_m*cse323 - boom_length_m*cse324 + cse171 - cse191 - cse192 + cse194*v_arm_2 + cse198*v_arm_3 - cse210 - cse211 + cse213*v_boom_2 + cse217*v_boom_3 + cse226 + cse304*derived57 + cse305*derived63 + cse306*derived70 + cse307*derived74 + cse308*derived76 - cse311*derived68 - cse312*derived64 - cse315*derived59 + cse322*cse41 + cse325*cse42;
  w[2] = boom_pivot_radius_m*cse292 + c_boom*cse298 + cse230 + cse274*slew_izz_kgm2 + cse299*s_boom;
  w[3] = c_boom*cse322 + cse232 + cse307*derived76 + cse308*slew_mass_kg - cse325*s_boom;
  w[4] = cse233 - cse272*derived76 + cse292 + cse293*slew_mass_kg;
  w[5] = c_boom*cse325 + cse234 + cse309*slew_mass_kg + cse322*s_boom;
}

void mass_matrix_raw(double t, const double* x, const double* u, const double* p, double* M) noexcept {
  (void)t;
  (void)u;
  // sines and cosines of the 6 angles, four at a time (vmsim_model.h: detail::sin_cos)
  alignas(32) const double trig_arg[8] = {x[13], x[17], x[37], x[38], x[39], x[40], 0.0, 0.0};
  alignas(32) double trig_sin[8];
  alignas(32) double trig_cos[8];
  detail::sin_cos<8>(trig_arg, trig_sin, trig_cos);
  const double c_front_axle_roll = trig_cos[0];
  const double derived86 = p[233];
  const double cse130 = c_front_axle_roll*derived86;
  const double Ic_front_axle_in_parent_04 = cse130;
  const double derived85 = p[232];
  const double derived7 = p[154];
  const double front_axle_heave_m = x[12];
  const double cse19 = derived7 - front_axle_heave_m;
  const double front_axle_mass_kg = p[12];
  const double s_front_axle_roll = trig_sin[0];
  const double cse132 = (s_front_axle_roll*s_front_axle_roll);
  const double cse133 = (c_front_axle_roll*c_front_axle_roll);
  const double Ic_front_axle_in_parent_44 = cse132*front_axle_mass_kg + cse133*front_axle_mass_kg;
  const double cse134 = Ic_front_axle_in_parent_04 + Ic_front_axle_in_parent_44*cse19;
  const double Ic_front_axle_slider_in_parent_00 = Ic_front_axle_in_parent_04*cse19 + cse134*cse19 + derived85;
  const double c_rear_axle_roll = trig_cos[1];
  const double derived80 = p[227];
  const double cse123 = c_rear_axle_roll*derived80;
  const double Ic_rear_axle_in_parent_04 = cse123;
  const double derived79 = p[226];
  const double derived10 = p[157];
  const double rear_axle_heave_m = x[16];
  const double cse21 = derived10 - rear_axle_heave_m;
  const double rear_axle_mass_kg = p[13];
  const double s_rear_axle_roll = trig_sin[1];
  const double cse125 = (s_rear_axle_roll*s_rear_axle_roll);
  const double cse126 = (c_rear_axle_roll*c_rear_axle_roll);
  const double Ic_rear_axle_in_parent_44 = cse125*rear_axle_mass_kg + cse126*rear_axle_mass_kg;
  const double cse127 = Ic_rear_axle_in_parent_04 + Ic_rear_axle_in_parent_44*cse21;
  const double Ic_rear_axle_slider_in_parent_00 = Ic_rear_axle_in_parent_04*cse21 + cse127*cse21 + derived79;
  const double c_slew = trig_cos[2];
  const double s_slew = trig_sin[2];
  const double slew_bearing_y_m = p[54];
  const double slew_bearing_z_m = p[55];
  const double c_boom = trig_cos[3];
  const double s_boom = trig_sin[3];
  const double c_arm = trig_cos[4];
  const double s_arm = trig_sin[4];
  const double derived61 = p[208];
  const double s_tool = trig_sin[5];
  const double cse47 = (s_tool*s_tool);
  const double c_tool = trig_cos[5];
  const double derived62 = p[209];
  const double cse50 = c_tool*derived61;
  const double cse51 = -cse50 + derived62;
  const double cse52 = c_tool*cse51;
  const double Ic_tool_in_parent_15 = -cse47*derived61 + cse52;
  const double derived65 = p[212];
  const double cse65 = Ic_tool_in_parent_15 + derived65;
  const double boom_length_m = p[62];
  const double cse66 = boom_length_m*c_arm;
  const double tool_mass_kg = p[71];
  const double cse46 = (c_tool*c_tool);
  const double Ic_tool_in_parent_33 = cse46*tool_mass_kg + cse47*tool_mass_kg;
  const double arm_mass_kg = p[67];
  const double cse67 = Ic_tool_in_parent_33 + arm_mass_kg;
  const double cse68 = cse65 - cse66*cse67;
  const double Ic_tool_in_parent_13 = -cse50*s_tool - cse51*s_tool;
  const double cse70 = boom_length_m*s_arm;
  const double cse71 = Ic_tool_in_parent_13 - cse67*cse70;
  const double Ic_arm_in_parent_13 = c_arm*cse71 - cse68*s_arm;
  const double boom_pivot_height_m = p[61];
  const double boom_pivot_radius_m = p[60];
  const double cse40 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double Ic_arm_in_parent_33 = (c_arm*c_arm)*cse67 + cse67*(s_arm*s_arm);
  const double boom_mass_kg = p[63];
  const double cse85 = Ic_arm_in_parent_33 + boom_mass_kg;
  const double cse86 = Ic_arm_in_parent_13 + cse40*cse85;
  const double cse41 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double cse69 = c_arm*cse68;
  const double cse72 = cse71*s_arm;
  const double Ic_arm_in_parent_15 = cse69 + cse72;
  const double derived71 = p[218];
  const double cse87 = Ic_arm_in_parent_15 + derived71;
  const double cse88 = cse41*cse85 + cse87;
  const double Ic_boom_in_parent_15 = c_boom*cse88 + cse86*s_boom;
  const double Ic_boom_in_parent_33 = (c_boom*c_boom)*cse85 + cse85*(s_boom*s_boom);
  const double slew_mass_kg = p[56];
  const double cse91 = Ic_boom_in_parent_33 + slew_mass_kg;
  const double cse92 = -Ic_boom_in_parent_15*s_slew + cse91*slew_bearing_y_m;
  const double derived77 = p[224];
  const double derived59 = p[206];
  const double cse49 = derived59*s_tool;
  const double Ic_tool_in_parent_04 = -cse49;
  const double cse55 = c_tool*derived59;
  const double cse56 = cse55 + derived61;
  const double Ic_tool_in_parent_24 = cse56;
  const double derived64 = p[211];
  const double cse63 = Ic_tool_in_parent_24 + derived64;
  const double cse64 = Ic_tool_in_parent_04*c_arm - cse63*s_arm;
  const double Ic_arm_in_parent_04 = cse64;
  const double derived69 = p[216];
  const double derived66 = p[213];
  const double cse76 = Ic_tool_in_parent_04*s_arm + c_arm*cse63 + derived66;
  const double Ic_arm_in_parent_24 = cse76;
  const double derived68 = p[215];
  const double cse77 = Ic_arm_in_parent_24 + derived68;
  const double cse78 = Ic_arm_in_parent_04*c_boom - cse77*s_boom + derived69;
  const double Ic_boom_in_parent_04 = cse78;
  const double derived75 = p[222];
  const double cse93 = Ic_boom_in_parent_04 + derived75;
  const double cse94 = c_slew*cse93 - c_slew*derived77;
  const double cse95 = c_slew*cse94;
  const double derived58 = p[205];
  const double tool_inertia_kgm2 = p[73];
  const double derived57 = p[204];
  const double cse48 = c_tool*derived57;
  const double Ic_tool_in_parent_02 = c_tool*s_tool*tool_inertia_kgm2 - cse48*s_tool - derived58*s_tool;
  const double cse57 = Ic_tool_in_parent_02*s_arm;
  const double Ic_tool_in_parent_00 = cse46*tool_inertia_kgm2 + cse47*derived57;
  const double segment_axial_inertia_kgm2 = p[74];
  const double cse58 = Ic_tool_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse59 = c_arm*cse58 - cse57;
  const double cse60 = Ic_tool_in_parent_02*c_arm;
  const double arm_length_m = p[66];
  const double Ic_tool_in_parent_22 = arm_length_m*cse56 + c_tool*(cse48 + derived58) + cse47*tool_inertia_kgm2;
  const double derived63 = p[210];
  const double cse61 = Ic_tool_in_parent_22 + derived63;
  const double cse62 = cse60 - cse61*s_arm;
  const double Ic_arm_in_parent_02 = boom_length_m*cse64 + c_arm*cse62 + cse59*s_arm;
  const double cse79 = Ic_arm_in_parent_02*s_boom;
  const double Ic_arm_in_parent_00 = c_arm*cse59 - cse62*s_arm;
  const double cse80 = Ic_arm_in_parent_00 + segment_axial_inertia_kgm2;
  const double cse81 = -Ic_arm_in_parent_04*boom_pivot_height_m + c_boom*cse80 - cse79;
  const double Ic_arm_in_parent_22 = boom_length_m*cse76 + c_arm*(boom_length_m*cse63 + c_arm*cse61 + cse57) + s_arm*(Ic_tool_in_parent_04*boom_length_m + cse58*s_arm + cse60);
  const double derived70 = p[217];
  const double cse82 = Ic_arm_in_parent_22 + derived70;
  const double cse83 = Ic_arm_in_parent_02*c_boom - boom_pivot_height_m*cse77 - cse82*s_boom;
  const double Ic_boom_in_parent_00 = -boom_pivot_height_m*cse78 + c_boom*cse81 - cse83*s_boom;
  const double derived74 = p[221];
  const double cse96 = Ic_boom_in_parent_00 + derived74;
  const double cse97 = -c_slew*cse93*slew_bearing_z_m + c_slew*cse96;
  const double Ic_boom_in_parent_13 = c_boom*cse86 - cse88*s_boom;
  const double derived76 = p[223];
  const double cse98 = Ic_boom_in_parent_13 + derived76;
  const double cse99 = cse98*s_slew;
  const double cse100 = cse91*slew_bearing_z_m;
  const double cse101 = -cse100*s_slew - cse99;
  const double cse102 = cse101*s_slew;
  const double cse84 = Ic_arm_in_parent_13*cse40;
  const double derived60 = p[207];
  const double cse53 = c_tool*derived58;
  const double cse54 = cse53 + derived57;
  const double Ic_tool_in_parent_11 = -arm_length_m*cse52 + cse47*derived60 + cse54;
  const double cse73 = Ic_tool_in_parent_13*s_arm;
  const double cse74 = boom_length_m*cse73;
  const double cse75 = -Ic_tool_in_parent_11 + cse74;
  const double Ic_arm_in_parent_11 = -boom_length_m*cse69 - boom_length_m*cse72 - cse65*cse66 - cse75 + derived63;
  const double cse89 = Ic_arm_in_parent_11 + derived70;
  const double Ic_boom_in_parent_11 = cse40*cse86 + cse41*cse87 + cse41*cse88 + cse84 + cse89;
  const double cse103 = Ic_boom_in_parent_11 + derived74;
  const double cse104 = Ic_boom_in_parent_15*slew_bearing_y_m - cse103*s_slew - cse99*slew_bearing_z_m;
  const double Ic_slew_in_parent_00 = c_slew*cse97 - cse102*slew_bearing_z_m - cse104*s_slew + cse92*slew_bearing_y_m - cse95*slew_bearing_z_m;
  const double chassis_ixx_kgm2 = p[4];
  const double cse131 = derived86*s_front_axle_roll;
  const double Ic_front_axle_in_parent_05 = cse131;
  const double cog_to_front_axle_m = p[8];
  const double Ic_front_axle_slider_in_parent_01 = -Ic_front_axle_in_parent_05*cog_to_front_axle_m;
  const double cse124 = derived80*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_05 = cse124;
  const double derived11 = p[158];
  const double Ic_rear_axle_slider_in_parent_01 = Ic_rear_axle_in_parent_05*derived11;
  const double slew_bearing_x_m = p[53];
  const double cse105 = cse94*s_slew;
  const double cse106 = c_slew*cse101;
  const double Ic_slew_in_parent_01 = c_slew*cse104 - cse105*slew_bearing_z_m + cse106*slew_bearing_z_m - cse92*slew_bearing_x_m + cse97*s_slew;
  const double cse271 = Ic_front_axle_slider_in_parent_01 + Ic_rear_axle_slider_in_parent_01 + Ic_slew_in_parent_01;
  const double Ic_front_axle_slider_in_parent_02 = cog_to_front_axle_m*cse134;
  const double derived9 = p[156];
  const double Ic_rear_axle_slider_in_parent_02 = cse127*derived9;
  const double cse38 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double cse39 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double Ic_boom_in_parent_02 = boom_pivot_radius_m*cse78 + c_boom*cse83 + cse81*s_boom;
  const double derived72 = p[219];
  const double cse90 = Ic_arm_in_parent_04*s_boom + c_boom*cse77 + derived72;
  const double Ic_boom_in_parent_24 = cse90;
  const double cse107 = Ic_boom_in_parent_24*c_slew;
  const double cse108 = Ic_boom_in_parent_02*c_slew - cse107*slew_bearing_z_m;
  const double Ic_slew_in_parent_02 = cse101*cse38 + cse108 + cse39*cse94;
  const double cse272 = Ic_front_axle_slider_in_parent_02 + Ic_rear_axle_slider_in_parent_02 + Ic_slew_in_parent_02;
  const double Ic_slew_in_parent_03 = -cse105 + cse106;
  const double Ic_front_axle_slider_in_parent_04 = cse134;
  const double Ic_rear_axle_slider_in_parent_04 = cse127;
  const double Ic_slew_in_parent_04 = cse102 + cse95;
  const double cse273 = Ic_front_axle_slider_in_parent_04 + Ic_rear_axle_slider_in_parent_04 + Ic_slew_in_parent_04;
  const double Ic_slew_in_parent_05 = cse92;
  const double cse274 = Ic_front_axle_in_parent_05 + Ic_rear_axle_in_parent_05 + Ic_slew_in_parent_05;
  const double cse275 = cse130*cse19 + derived85;
  const double cse276 = cse123*cse21 + derived79;
  const double cse277 = -Ic_arm_in_parent_15 + derived68;
  const double cse278 = -Ic_arm_in_parent_13*s_boom + c_boom*cse277;
  const double cse279 = -Ic_arm_in_parent_13*c_boom - cse277*s_boom;
  const double cse280 = cse279*s_slew;
  const double derived107 = p[254];
  const double cse281 = -Ic_arm_in_parent_11 + cse277*cse41 - cse84 + derived107;
  const double cse282 = cse278*slew_bearing_y_m - cse280*slew_bearing_z_m - cse281*s_slew;
  const double cse283 = -Ic_tool_in_parent_15 + derived64;
  const double cse284 = c_arm*cse283 - cse73;
  const double cse285 = -Ic_tool_in_parent_13*c_arm - cse283*s_arm;
  const double cse286 = c_boom*cse284 + cse285*s_boom;
  const double cse287 = c_boom*cse285 - cse284*s_boom;
  const double cse288 = cse287*s_slew;
  const double derived108 = p[255];
  const double cse289 = boom_length_m*c_arm*cse283;
  const double cse290 = cse284*cse41 + cse285*cse40 - cse289 + cse75 + derived108;
  const double cse291 = cse286*slew_bearing_y_m - cse288*slew_bearing_z_m - cse290*s_slew;
  const double cse292 = c_arm*cse55 - cse49*s_arm;
  const double cse293 = -c_arm*cse49 - cse55*s_arm;
  const double cse294 = c_boom*cse292 + cse293*s_boom;
  const double cse295 = c_boom*cse293 - cse292*s_boom;
  const double cse296 = cse295*s_slew;
  const double derived110 = p[257];
  const double derived109 = p[256];
  const double cse297 = derived109*s_arm*s_tool;
  const double cse298 = c_arm*c_tool*derived109;
  const double cse299 = cse292*cse41 + cse293*cse40 + cse297 - cse298 - cse53 + derived110;
  const double cse300 = cse294*slew_bearing_y_m - cse296*slew_bearing_z_m - cse299*s_slew;
  const double axle_izz_kgm2 = p[16];
  const double derived87 = p[234];
  const double Ic_front_axle_in_parent_11 = axle_izz_kgm2*cse132 + cse133*derived87;
  const double derived88 = p[235];
  const double Ic_front_axle_in_parent_13 = c_front_axle_roll*derived88;
  const double derived6 = p[153];
  const double cse18 = derived6 + front_axle_heave_m;
  const double derived89 = p[236];
  const double cse135 = Ic_front_axle_in_parent_44*derived89;
  const double cse136 = Ic_front_axle_in_parent_13 + cse18*front_axle_mass_kg;
  const double Ic_front_axle_slider_in_parent_11 = Ic_front_axle_in_parent_11 + Ic_front_axle_in_parent_13*cse18 + cse135 + cse136*cse18;
  const double derived81 = p[228];
  const double Ic_rear_axle_in_parent_11 = axle_izz_kgm2*cse125 + cse126*derived81;
  const double derived82 = p[229];
  const double Ic_rear_axle_in_parent_13 = c_rear_axle_roll*derived82;
  const double derived83 = p[230];
  const double derived8 = p[155];
  const double cse20 = derived8 + rear_axle_heave_m;
  const double cse128 = Ic_rear_axle_in_parent_13 + cse20*rear_axle_mass_kg;
  const double Ic_rear_axle_slider_in_parent_11 = Ic_rear_axle_in_parent_11 + Ic_rear_axle_in_parent_13*cse20 + Ic_rear_axle_in_parent_44*derived83 + cse128*cse20;
  const double cse109 = Ic_boom_in_parent_15*c_slew - cse91*slew_bearing_x_m;
  const double cse110 = cse93*s_slew - derived77*s_slew;
  const double cse111 = cse110*s_slew;
  const double cse112 = c_slew*cse98;
  const double cse113 = c_slew*cse100 + cse112;
  const double cse114 = c_slew*cse113;
  const double Ic_slew_in_parent_11 = c_slew*(-Ic_boom_in_parent_15*slew_bearing_x_m + c_slew*cse103 + cse112*slew_bearing_z_m) - cse109*slew_bearing_x_m - cse111*slew_bearing_z_m + cse114*slew_bearing_z_m + s_slew*(-cse93*s_slew*slew_bearing_z_m + cse96*s_slew);
  const double chassis_iyy_kgm2 = p[5];
  const double Ic_front_axle_in_parent_12 = -axle_izz_kgm2*c_front_axle_roll*s_front_axle_roll + c_front_axle_roll*derived87*s_front_axle_roll;
  const double Ic_front_axle_in_parent_23 = derived88*s_front_axle_roll;
  const double Ic_front_axle_slider_in_parent_12 = Ic_front_axle_in_parent_12 + Ic_front_axle_in_parent_23*cse18;
  const double Ic_rear_axle_in_parent_12 = -axle_izz_kgm2*c_rear_axle_roll*s_rear_axle_roll + c_rear_axle_roll*derived81*s_rear_axle_roll;
  const double Ic_rear_axle_in_parent_23 = derived82*s_rear_axle_roll;
  const double Ic_rear_axle_slider_in_parent_12 = Ic_rear_axle_in_parent_12 + Ic_rear_axle_in_parent_23*cse20;
  const double cse115 = Ic_boom_in_parent_24*s_slew;
  const double cse116 = Ic_boom_in_parent_02*s_slew - cse115*slew_bearing_z_m;
  const double Ic_slew_in_parent_12 = cse110*cse39 + cse113*cse38 + cse116;
  const double cse301 = Ic_front_axle_slider_in_parent_12 + Ic_rear_axle_slider_in_parent_12 + Ic_slew_in_parent_12;
  const double Ic_front_axle_slider_in_parent_13 = cse136;
  const double Ic_rear_axle_slider_in_parent_13 = cse128;
  const double Ic_slew_in_parent_13 = -cse111 + cse114;
  const double cse302 = Ic_front_axle_slider_in_parent_13 + Ic_rear_axle_slider_in_parent_13 + Ic_slew_in_parent_13;
  const double Ic_slew_in_parent_14 = c_slew*cse110 + cse113*s_slew;
  const double cse137 = Ic_front_axle_in_parent_44*cog_to_front_axle_m;
  const double cse138 = -cse137;
  const double Ic_front_axle_slider_in_parent_15 = cse138;
  const double cse129 = Ic_rear_axle_in_parent_44*derived11;
  const double Ic_rear_axle_slider_in_parent_15 = cse129;
  const double Ic_slew_in_parent_15 = cse109;
  const double cse303 = Ic_front_axle_slider_in_parent_15 + Ic_rear_axle_slider_in_parent_15 + Ic_slew_in_parent_15;
  const double derived104 = p[251];
  const double cse304 = -derived104*s_front_axle_roll;
  const double derived105 = p[252];
  const double cse305 = derived105*s_rear_axle_roll;
  const double cse306 = c_slew*cse279;
  const double cse307 = c_slew*cse281 - cse278*slew_bearing_x_m + cse306*slew_bearing_z_m;
  const double cse308 = c_slew*cse287;
  const double cse309 = c_slew*cse290 - cse286*slew_bearing_x_m + cse308*slew_bearing_z_m;
  const double cse310 = c_slew*cse295;
  const double cse311 = c_slew*cse299 - cse294*slew_bearing_x_m + cse310*slew_bearing_z_m;
  const double Ic_front_axle_in_parent_22 = axle_izz_kgm2*cse133 + cse132*derived87;
  const double Ic_front_axle_slider_in_parent_22 = Ic_front_axle_in_parent_22 + cse135;
  const double Ic_rear_axle_in_parent_22 = axle_izz_kgm2*cse126 + cse125*derived81;
  const double derived84 = p[231];
  const double Ic_rear_axle_slider_in_parent_22 = Ic_rear_axle_in_parent_22 + Ic_rear_axle_in_parent_44*derived84;
  const double derived78 = p[225];
  const double cse117 = Ic_boom_in_parent_24 + cse39*derived78;
  const double Ic_boom_in_parent_22 = boom_pivot_radius_m*cse90 + c_boom*(boom_pivot_radius_m*cse77 + c_boom*cse82 + cse79) + s_boom*(Ic_arm_in_parent_02*c_boom + Ic_arm_in_parent_04*boom_pivot_radius_m + cse80*s_boom);
  const double slew_izz_kgm2 = p[58];
  const double cse118 = Ic_boom_in_parent_22 + slew_izz_kgm2;
  const double cse119 = Ic_boom_in_parent_24*cse39 + cse118;
  const double Ic_slew_in_parent_22 = cse117*cse39 + cse119 + (cse38*cse38)*cse91;
  const double chassis_izz_kgm2 = p[6];
  const double cse120 = cse38*cse91;
  const double Ic_slew_in_parent_23 = c_slew*cse120 - cse117*s_slew;
  const double cse312 = Ic_front_axle_in_parent_23 + Ic_rear_axle_in_parent_23 + Ic_slew_in_parent_23;
  const double Ic_front_axle_slider_in_parent_24 = cse137;
  const double Ic_rear_axle_slider_in_parent_24 = Ic_rear_axle_in_parent_44*derived9;
  const double Ic_slew_in_parent_24 = c_slew*cse117 + cse120*s_slew;
  const double cse313 = Ic_front_axle_slider_in_parent_24 + Ic_rear_axle_slider_in_parent_24 + Ic_slew_in_parent_24;
  const double cse314 = c_front_axle_roll*derived104;
  const double derived106 = p[253];
  const double cse315 = c_rear_axle_roll*derived106;
  const double cse316 = cse279*cse38;
  const double cse317 = cse287*cse38;
  const double cse318 = cse295*cse38;
  const double cse121 = (s_slew*s_slew);
  const double cse122 = (c_slew*c_slew);
  const double Ic_slew_in_parent_33 = cse121*derived78 + cse122*cse91;
  const double derived103 = p[250];
  const double Ic_slew_in_parent_34 = c_slew*cse91*s_slew - c_slew*derived78*s_slew;
  const double cse319 = -cse115;
  const double Ic_slew_in_parent_44 = cse121*cse91 + cse122*derived78;
  const double chassis_mass_kg = p[3];
  const double cse320 = Ic_front_axle_in_parent_44 + Ic_rear_axle_in_parent_44 + chassis_mass_kg;
  const double Ic_slew_in_parent_55 = cse91;
  const double cse321 = Ic_tool_in_parent_11 + derived63;
  const double cse322 = cse289 + cse321 - cse74;
  const double cse323 = -cse297 + cse298 + cse54;
  M[0] = Ic_front_axle_slider_in_parent_00 + Ic_rear_axle_slider_in_parent_00 + Ic_slew_in_parent_00 + chassis_ixx_kgm2;
  M[1] = cse271;
  M[2] = cse272;
  M[3] = Ic_slew_in_parent_03;
  M[4] = cse273;
  M[5] = cse274;
  M[6] = Ic_front_axle_in_parent_05;
  M[7] = cse275;
  M[8] = Ic_rear_axle_in_parent_05;
  M[9] = cse276;
  M[10] = cse108;
  M[11] = cse282;
  M[12] = cse291;
  M[13] = cse300;
  M[14] = cse271;
  M[15] = Ic_front_axle_slider_in_parent_11 + Ic_rear_axle_slider_in_parent_11 + Ic_slew_in_parent_11 + chassis_iyy_kgm2;
  M[16] = cse301;
  M[17] = cse302;
  M[18] = Ic_slew_in_parent_14;
  M[19] = cse303;
  M[20] = cse138;
  M[21] = cse304;
  M[22] = cse129;
  M[23] = cse305;
  M[24] = cse116;
  M[25] = cse307;
  M[26] = cse309;
  M[27] = cse311;
  M[28] = cse272;
  M[29] = cse301;
  M[30] = Ic_front_axle_slider_in_parent_22 + Ic_rear_axle_slider_in_parent_22 + Ic_slew_in_parent_22 + chassis_izz_kgm2;
  M[31] = cse312;
  M[32] = cse313;
  M[33] = 0.0;
  M[34] = 0.0;
  M[35] = cse314;
  M[36] = 0.0;
  M[37] = cse315;
  M[38] = cse119;
  M[39] = cse316;
  M[40] = cse317;
  M[41] = cse318;
  M[42] = Ic_slew_in_parent_03;
  M[43] = cse302;
  M[44] = cse312;
  M[45] = Ic_slew_in_parent_33 + derived103;
  M[46] = Ic_slew_in_parent_34;
  M[47] = 0.0;
  M[48] = 0.0;
  M[49] = 0.0;
  M[50] = 0.0;
  M[51] = 0.0;
  M[52] = cse319;
  M[53] = cse306;
  M[54] = cse308;
  M[55] = cse310;
  M[56] = cse273;
  M[57] = Ic_slew_in_parent_14;
  M[58] = cse313;
  M[59] = Ic_slew_in_parent_34;
  M[60] = Ic_slew_in_parent_44 + cse320;
  M[61] = 0.0;
  M[62] = 0.0;
  M[63] = cse130;
  M[64] = 0.0;
  M[65] = cse123;
  M[66] = cse107;
  M[67] = cse280;
  M[68] = cse288;
  M[69] = cse296;
  M[70] = cse274;
  M[71] = cse303;
  M[72] = 0.0;
  M[73] = 0.0;
  M[74] = 0.0;
  M[75] = Ic_slew_in_parent_55 + cse320;
  M[76] = Ic_front_axle_in_parent_44;
  M[77] = cse131;
  M[78] = Ic_rear_axle_in_parent_44;
  M[79] = cse124;
  M[80] = 0.0;
  M[81] = cse278;
  M[82] = cse286;
  M[83] = cse294;
  M[84] = Ic_front_axle_in_parent_05;
  M[85] = cse138;
  M[86] = 0.0;
  M[87] = 0.0;
  M[88] = 0.0;
  M[89] = Ic_front_axle_in_parent_44;
  M[90] = Ic_front_axle_in_parent_44;
  M[91] = cse131;
  M[92] = 0.0;
  M[93] = 0.0;
  M[94] = 0.0;
  M[95] = 0.0;
  M[96] = 0.0;
  M[97] = 0.0;
  M[98] = cse275;
  M[99] = cse304;
  M[100] = cse314;
  M[101] = 0.0;
  M[102] = cse130;
  M[103] = cse131;
  M[104] = cse131;
  M[105] = derived85;
  M[106] = 0.0;
  M[107] = 0.0;
  M[108] = 0.0;
  M[109] = 0.0;
  M[110] = 0.0;
  M[111] = 0.0;
  M[112] = Ic_rear_axle_in_parent_05;
  M[113] = cse129;
  M[114] = 0.0;
  M[115] = 0.0;
  M[116] = 0.0;
  M[117] = Ic_rear_axle_in_parent_44;
  M[118] = 0.0;
  M[119] = 0.0;
  M[120] = Ic_rear_axle_in_parent_44;
  M[121] = cse124;
  M[122] = 0.0;
  M[123] = 0.0;
  M[124] = 0.0;
  M[125] = 0.0;
  M[126] = cse276;
  M[127] = cse305;
  M[128] = cse315;
  M[129] = 0.0;
  M[130] = cse123;
  M[131] = cse124;
  M[132] = 0.0;
  M[133] = 0.0;
  M[134] = cse124;
  M[135] = derived79;
  M[136] = 0.0;
  M[137] = 0.0;
  M[138] = 0.0;
  M[139] = 0.0;
  M[140] = cse108;
  M[141] = cse116;
  M[142] = cse119;
  M[143] = cse319;
  M[144] = cse107;
  M[145] = 0.0;
  M[146] = 0.0;
  M[147] = 0.0;
  M[148] = 0.0;
  M[149] = 0.0;
  M[150] = cse118;
  M[151] = 0.0;
  M[152] = 0.0;
  M[153] = 0.0;
  M[154] = cse282;
  M[155] = cse307;
  M[156] = cse316;
  M[157] = cse306;
  M[158] = cse280;
  M[159] = cse278;
  M[160] = 0.0;
  M[161] = 0.0;
  M[162] = 0.0;
  M[163] = 0.0;
  M[164] = 0.0;
  M[165] = cse89;
  M[166] = cse322;
  M[167] = cse323;
  M[168] = cse291;
  M[169] = cse309;
  M[170] = cse317;
  M[171] = cse308;
  M[172] = cse288;
  M[173] = cse286;
  M[174] = 0.0;
  M[175] = 0.0;
  M[176] = 0.0;
  M[177] = 0.0;
  M[178] = 0.0;
  M[179] = cse322;
  M[180] = cse321;
  M[181] = cse54;
  M[182] = cse300;
  M[183] = cse311;
  M[184] = cse318;
  M[185] = cse310;
  M[186] = cse296;
  M[187] = cse294;
  M[188] = 0.0;
  M[189] = 0.0;
  M[190] = 0.0;
  M[191] = 0.0;
  M[192] = 0.0;
  M[193] = cse323;
  M[194] = cse54;
  M[195] = derived57;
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
  const double derived90 = p[237];
  const double derived91 = p[238];
  const double derived92 = p[239];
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
  const double cse123 = -cse14*derived92 + cse16*derived91 + cse9*derived90;
  const double cse124 = cse123 - front_axle_heave_rate_mps*wx_B_radps;
  const double a_front_axle_slider_v2_4 = cse124;
  const double cse12 = cse10 + cse11*s_pitch;
  const double cse15 = -c_yaw*s_roll + cse8*s_pitch;
  const double cse17 = c_pitch*c_roll;
  const double cse125 = cse12*derived90 - cse15*derived92 + cse17*derived91;
  const double a_front_axle_slider_v2_5 = cse125;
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
  const double cse128 = front_axle_roll_rate_radps*v_front_axle_5;
  const double a_front_axle_v2_4 = a_front_axle_slider_v2_4*c_front_axle_roll + a_front_axle_slider_v2_5*s_front_axle_roll + cse128;
  const double front_axle_mass_kg = p[12];
  const double derived88 = p[235];
  const double v_front_axle_0 = front_axle_roll_rate_radps + wx_B_radps;
  const double v_front_axle_2 = c_front_axle_roll*wz_B_radps - s_front_axle_roll*wy_B_radps;
  const double v_front_axle_1 = c_front_axle_roll*wy_B_radps + s_front_axle_roll*wz_B_radps;
  const double cse232 = v_front_axle_1*v_front_axle_2;
  const double vx_B_mps = x[9];
  const double derived6 = p[153];
  const double cse18 = derived6 + front_axle_heave_m;
  const double v_front_axle_slider_3 = cse18*wy_B_radps + vx_B_mps;
  const double cse241 = front_axle_mass_kg*v_front_axle_slider_3;
  const double cse242 = cse232*derived88 + cse241*v_front_axle_2 - front_axle_mass_kg*v_front_axle_0*v_front_axle_5;
  const double f_front_axle_v2_4 = a_front_axle_v2_4*front_axle_mass_kg + cse242;
  const double v_front_axle_4 = c_front_axle_roll*v_front_axle_slider_4 + s_front_axle_roll*v_front_axle_slider_5;
  const double cse129 = front_axle_roll_rate_radps*v_front_axle_4;
  const double a_front_axle_v2_5 = -a_front_axle_slider_v2_4*s_front_axle_roll + a_front_axle_slider_v2_5*c_front_axle_roll - cse129;
  const double derived86 = p[233];
  const double cse237 = front_axle_mass_kg*v_front_axle_4;
  const double cse243 = cse241*v_front_axle_1;
  const double cse244 = derived88*(v_front_axle_1*v_front_axle_1);
  const double cse245 = (v_front_axle_0*v_front_axle_0);
  const double f_front_axle_v2_5 = a_front_axle_v2_5*front_axle_mass_kg + cse237*v_front_axle_0 - cse243 - cse244 + cse245*derived86;
  const double f_front_axle_slider_v2_4 = c_front_axle_roll*f_front_axle_v2_4 - f_front_axle_v2_5*s_front_axle_roll;
  const double axle_izz_kgm2 = p[16];
  const double derived87 = p[234];
  const double cse231 = derived86*v_front_axle_0;
  const double cse233 = -axle_izz_kgm2*v_front_axle_1*v_front_axle_2 + cse231*v_front_axle_5 + cse232*derived87 + derived88*v_front_axle_2*v_front_axle_slider_3;
  const double cse257 = a_front_axle_v2_4*derived86 - cse233;
  const double f_front_axle_v2_0 = cse257;
  const double c_rear_axle_roll = trig_cos[5];
  const double rear_axle_heave_rate_mps = x[18];
  const double cse131 = cse123 - rear_axle_heave_rate_mps*wx_B_radps;
  const double a_rear_axle_slider_v2_4 = cse131;
  const double a_rear_axle_slider_v2_5 = cse125;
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
  const double cse134 = rear_axle_roll_rate_radps*v_rear_axle_5;
  const double a_rear_axle_v2_4 = a_rear_axle_slider_v2_4*c_rear_axle_roll + a_rear_axle_slider_v2_5*s_rear_axle_roll + cse134;
  const double rear_axle_mass_kg = p[13];
  const double derived82 = p[229];
  const double v_rear_axle_0 = rear_axle_roll_rate_radps + wx_B_radps;
  const double v_rear_axle_2 = c_rear_axle_roll*wz_B_radps - s_rear_axle_roll*wy_B_radps;
  const double v_rear_axle_1 = c_rear_axle_roll*wy_B_radps + s_rear_axle_roll*wz_B_radps;
  const double cse217 = v_rear_axle_1*v_rear_axle_2;
  const double derived8 = p[155];
  const double cse20 = derived8 + rear_axle_heave_m;
  const double v_rear_axle_slider_3 = cse20*wy_B_radps + vx_B_mps;
  const double cse226 = rear_axle_mass_kg*v_rear_axle_slider_3;
  const double cse227 = cse217*derived82 + cse226*v_rear_axle_2 - rear_axle_mass_kg*v_rear_axle_0*v_rear_axle_5;
  const double f_rear_axle_v2_4 = a_rear_axle_v2_4*rear_axle_mass_kg + cse227;
  const double v_rear_axle_4 = c_rear_axle_roll*v_rear_axle_slider_4 + s_rear_axle_roll*v_rear_axle_slider_5;
  const double cse135 = rear_axle_roll_rate_radps*v_rear_axle_4;
  const double a_rear_axle_v2_5 = -a_rear_axle_slider_v2_4*s_rear_axle_roll + a_rear_axle_slider_v2_5*c_rear_axle_roll - cse135;
  const double derived80 = p[227];
  const double cse222 = rear_axle_mass_kg*v_rear_axle_4;
  const double cse228 = cse226*v_rear_axle_1;
  const double cse229 = derived82*(v_rear_axle_1*v_rear_axle_1);
  const double cse230 = (v_rear_axle_0*v_rear_axle_0);
  const double f_rear_axle_v2_5 = a_rear_axle_v2_5*rear_axle_mass_kg + cse222*v_rear_axle_0 - cse228 - cse229 + cse230*derived80;
  const double f_rear_axle_slider_v2_4 = c_rear_axle_roll*f_rear_axle_v2_4 - f_rear_axle_v2_5*s_rear_axle_roll;
  const double derived81 = p[228];
  const double cse216 = derived80*v_rear_axle_0;
  const double cse218 = -axle_izz_kgm2*v_rear_axle_1*v_rear_axle_2 + cse216*v_rear_axle_5 + cse217*derived81 + derived82*v_rear_axle_2*v_rear_axle_slider_3;
  const double cse255 = a_rear_axle_v2_4*derived80 - cse218;
  const double f_rear_axle_v2_0 = cse255;
  const double joint_slew_rate_radps = x[41];
  const double cse36 = c_slew*wy_B_radps;
  const double s_slew = trig_sin[0];
  const double cse37 = s_slew*wx_B_radps;
  const double v_slew_1 = cse36 - cse37;
  const double cse136 = joint_slew_rate_radps*v_slew_1;
  const double a_slew_v2_0 = cse136;
  const double slew_bearing_z_m = p[55];
  const double slew_bearing_x_m = p[53];
  const double slew_bearing_y_m = p[54];
  const double cse38 = -c_slew*slew_bearing_y_m + s_slew*slew_bearing_x_m;
  const double v_slew_3 = c_slew*vx_B_mps + cse36*slew_bearing_z_m - cse37*slew_bearing_z_m + cse38*wz_B_radps + s_slew*vy_B_mps;
  const double cse119 = derived91*s_pitch;
  const double cse13 = c_pitch*s_yaw;
  const double cse120 = cse13*derived92;
  const double cse138 = c_pitch*c_yaw*derived90 - cse119 - cse120;
  const double cse140 = c_slew*cse123 - cse138*s_slew - joint_slew_rate_radps*v_slew_3;
  const double a_slew_v2_4 = cse140;
  const double boom_pivot_height_m = p[61];
  const double c_boom = trig_cos[6];
  const double derived74 = p[221];
  const double derived76 = p[223];
  const double joint_boom_rate_radps = x[42];
  const double s_boom = trig_sin[6];
  const double cse34 = c_slew*wx_B_radps;
  const double cse35 = s_slew*wy_B_radps;
  const double v_slew_0 = cse34 + cse35;
  const double v_slew_2 = joint_slew_rate_radps + wz_B_radps;
  const double v_boom_2 = c_boom*v_slew_2 - s_boom*v_slew_0;
  const double cse141 = joint_boom_rate_radps*v_boom_2;
  const double a_boom_v2_0 = a_slew_v2_0*c_boom + cse141;
  const double c_arm = trig_cos[7];
  const double v_boom_0 = c_boom*v_slew_0 + s_boom*v_slew_2;
  const double cse142 = joint_boom_rate_radps*v_boom_0;
  const double a_boom_v2_2 = -a_slew_v2_0*s_boom - cse142;
  const double s_arm = trig_sin[7];
  const double joint_arm_rate_radps = x[43];
  const double v_arm_2 = c_arm*v_boom_2 - s_arm*v_boom_0;
  const double cse145 = joint_arm_rate_radps*v_arm_2;
  const double a_arm_v2_0 = a_boom_v2_0*c_arm + a_boom_v2_2*s_arm + cse145;
  const double c_tool = trig_cos[8];
  const double v_arm_0 = c_arm*v_boom_0 + s_arm*v_boom_2;
  const double cse146 = joint_arm_rate_radps*v_arm_0;
  const double a_arm_v2_2 = -a_boom_v2_0*s_arm + a_boom_v2_2*c_arm - cse146;
  const double s_tool = trig_sin[8];
  const double joint_tool_rate_radps = x[44];
  const double v_tool_2 = c_tool*v_arm_2 - s_tool*v_arm_0;
  const double cse149 = joint_tool_rate_radps*v_tool_2;
  const double a_tool_v2_0 = a_arm_v2_0*c_tool + a_arm_v2_2*s_tool + cse149;
  const double tool_inertia_kgm2 = p[73];
  const double v_boom_1 = -joint_boom_rate_radps + v_slew_1;
  const double v_arm_1 = -joint_arm_rate_radps + v_boom_1;
  const double v_tool_1 = -joint_tool_rate_radps + v_arm_1;
  const double arm_length_m = p[66];
  const double boom_length_m = p[62];
  const double boom_pivot_radius_m = p[60];
  const double cse39 = c_slew*slew_bearing_x_m + s_slew*slew_bearing_y_m;
  const double v_slew_4 = c_slew*vy_B_mps - cse34*slew_bearing_z_m - cse35*slew_bearing_z_m + cse39*wz_B_radps - s_slew*vx_B_mps;
  const double v_boom_4 = -boom_pivot_height_m*v_slew_0 + boom_pivot_radius_m*v_slew_2 + v_slew_4;
  const double v_arm_4 = boom_length_m*v_boom_2 + v_boom_4;
  const double v_tool_4 = arm_length_m*v_arm_2 + v_arm_4;
  const double v_slew_5 = -slew_bearing_x_m*wy_B_radps + slew_bearing_y_m*wx_B_radps + vz_B_mps;
  const double cse40 = boom_pivot_height_m*c_boom - boom_pivot_radius_m*s_boom;
  const double v_boom_3 = c_boom*v_slew_3 + cse40*v_slew_1 + s_boom*v_slew_5;
  const double cse41 = -boom_pivot_height_m*s_boom - boom_pivot_radius_m*c_boom;
  const double v_boom_5 = c_boom*v_slew_5 + cse41*v_slew_1 - s_boom*v_slew_3;
  const double cse42 = boom_length_m*v_boom_1;
  const double v_arm_3 = c_arm*v_boom_3 - cse42*s_arm + s_arm*v_boom_5;
  const double v_arm_5 = -c_arm*cse42 + c_arm*v_boom_5 - s_arm*v_boom_3;
  const double cse43 = arm_length_m*v_arm_1;
  const double v_tool_5 = -c_tool*cse43 + c_tool*v_arm_5 - s_tool*v_arm_3;
  const double derived57 = p[204];
  const double cse154 = derived57*v_tool_2;
  const double derived59 = p[206];
  const double cse155 = derived59*v_tool_4;
  const double cse156 = derived57*v_tool_1;
  const double cse157 = derived59*v_tool_5;
  const double cse158 = derived59*v_tool_1;
  const double tool_mass_kg = p[71];
  const double cse159 = tool_mass_kg*v_tool_5;
  const double cse160 = derived59*v_tool_2;
  const double cse161 = tool_mass_kg*v_tool_4;
  const double cse162 = v_tool_1*(-cse154 - cse155) + v_tool_2*(cse156 - cse157) + v_tool_4*(cse158 - cse159) + v_tool_5*(cse160 + cse161);
  const double f_tool_v2_0 = a_tool_v2_0*tool_inertia_kgm2 + cse162;
  const double v_tool_0 = c_tool*v_arm_0 + s_tool*v_arm_2;
  const double cse150 = joint_tool_rate_radps*v_tool_0;
  const double a_tool_v2_2 = -a_arm_v2_0*s_tool + a_arm_v2_2*c_tool - cse150;
  const double a_boom_v2_4 = -a_slew_v2_0*boom_pivot_height_m + a_slew_v2_4;
  const double a_arm_v2_4 = a_boom_v2_2*boom_length_m + a_boom_v2_4;
  const double a_tool_v2_4 = a_arm_v2_2*arm_length_m + a_arm_v2_4;
  const double v_tool_3 = c_tool*v_arm_3 - cse43*s_tool + s_tool*v_arm_5;
  const double cse163 = tool_inertia_kgm2*v_tool_0;
  const double cse165 = cse156*v_tool_0 - cse157*v_tool_0 + cse160*v_tool_3 - cse163*v_tool_1;
  const double f_tool_v2_2 = a_tool_v2_2*derived57 + a_tool_v2_4*derived59 + cse165;
  const double segment_axial_inertia_kgm2 = p[74];
  const double derived64 = p[211];
  const double derived63 = p[210];
  const double cse170 = derived63*v_arm_2;
  const double cse171 = derived64*v_arm_4;
  const double cse172 = derived63*v_arm_1;
  const double cse173 = derived64*v_arm_5;
  const double arm_mass_kg = p[67];
  const double cse174 = arm_mass_kg*v_arm_5;
  const double cse175 = arm_mass_kg*v_arm_4;
  const double cse176 = derived64*v_arm_2;
  const double cse177 = v_arm_1*(-cse170 - cse171) + v_arm_2*(cse172 - cse173) + v_arm_4*(-cse174 + derived64*v_arm_1) + v_arm_5*(cse175 + cse176);
  const double f_arm_v2_0 = a_arm_v2_0*segment_axial_inertia_kgm2 + c_tool*f_tool_v2_0 + cse177 - f_tool_v2_2*s_tool;
  const double cse167 = tool_mass_kg*v_tool_3;
  const double cse168 = cse158*v_tool_0 - cse159*v_tool_0 + cse167*v_tool_2;
  const double f_tool_v2_4 = a_tool_v2_2*derived59 + a_tool_v2_4*tool_mass_kg + cse168;
  const double cse181 = cse172*v_arm_0 - cse173*v_arm_0 + cse176*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_1;
  const double f_arm_v2_2 = a_arm_v2_2*derived63 + a_arm_v2_4*derived64 + arm_length_m*f_tool_v2_4 + c_tool*f_tool_v2_2 + cse181 + f_tool_v2_0*s_tool;
  const double derived68 = p[215];
  const double derived70 = p[217];
  const double cse186 = derived68*v_boom_4;
  const double cse187 = derived70*v_boom_2;
  const double cse188 = derived68*v_boom_5;
  const double boom_mass_kg = p[63];
  const double cse189 = boom_mass_kg*v_boom_5;
  const double cse190 = boom_mass_kg*v_boom_4;
  const double cse191 = derived68*v_boom_2;
  const double cse192 = v_boom_1*(-cse186 - cse187) + v_boom_2*(-cse188 + derived70*v_boom_1) + v_boom_4*(-cse189 + derived68*v_boom_1) + v_boom_5*(cse190 + cse191);
  const double f_boom_v2_0 = a_boom_v2_0*segment_axial_inertia_kgm2 + c_arm*f_arm_v2_0 + cse192 - f_arm_v2_2*s_arm;
  const double cse183 = arm_mass_kg*v_arm_3;
  const double cse184 = -cse174*v_arm_0 + cse183*v_arm_2 + derived64*v_arm_0*v_arm_1;
  const double f_arm_v2_4 = a_arm_v2_2*derived64 + a_arm_v2_4*arm_mass_kg + cse184 + f_tool_v2_4;
  const double cse196 = -cse188*v_boom_0 + cse191*v_boom_3 + derived70*v_boom_0*v_boom_1 - segment_axial_inertia_kgm2*v_boom_0*v_boom_1;
  const double f_boom_v2_2 = a_boom_v2_2*derived70 + a_boom_v2_4*derived68 + boom_length_m*f_arm_v2_4 + c_arm*f_arm_v2_2 + cse196 + f_arm_v2_0*s_arm;
  const double cse198 = boom_mass_kg*v_boom_3;
  const double cse199 = -cse189*v_boom_0 + cse198*v_boom_2 + derived68*v_boom_0*v_boom_1;
  const double f_boom_v2_4 = a_boom_v2_2*derived68 + a_boom_v2_4*boom_mass_kg + cse199 + f_arm_v2_4;
  const double slew_izz_kgm2 = p[58];
  const double cse201 = derived74*v_slew_1;
  const double cse202 = derived76*v_slew_3;
  const double cse203 = cse201*v_slew_2 + cse202*v_slew_2 - derived76*v_slew_0*v_slew_5 - slew_izz_kgm2*v_slew_1*v_slew_2;
  const double f_slew_v2_0 = a_slew_v2_0*derived74 - a_slew_v2_4*derived76 - boom_pivot_height_m*f_boom_v2_4 + c_boom*f_boom_v2_0 - cse203 - f_boom_v2_2*s_boom;
  const double cse137 = -joint_slew_rate_radps*v_slew_0;
  const double a_slew_v2_1 = cse137;
  const double cse139 = c_slew*cse138 + cse123*s_slew + joint_slew_rate_radps*v_slew_4;
  const double a_slew_v2_3 = cse139;
  const double a_slew_v2_5 = cse125;
  const double cse144 = -joint_boom_rate_radps*v_boom_3;
  const double a_boom_v2_5 = a_slew_v2_1*cse41 - a_slew_v2_3*s_boom + a_slew_v2_5*c_boom + cse144;
  const double cse143 = joint_boom_rate_radps*v_boom_5;
  const double a_boom_v2_3 = a_slew_v2_1*cse40 + a_slew_v2_3*c_boom + a_slew_v2_5*s_boom + cse143;
  const double cse63 = boom_length_m*c_arm;
  const double cse148 = joint_arm_rate_radps*v_arm_3;
  const double a_arm_v2_5 = -a_boom_v2_3*s_arm + a_boom_v2_5*c_arm - a_slew_v2_1*cse63 - cse148;
  const double cse61 = boom_length_m*s_arm;
  const double cse147 = joint_arm_rate_radps*v_arm_5;
  const double a_arm_v2_3 = a_boom_v2_3*c_arm + a_boom_v2_5*s_arm - a_slew_v2_1*cse61 + cse147;
  const double cse153 = joint_tool_rate_radps*v_tool_3;
  const double cse246 = a_slew_v2_1*arm_length_m;
  const double a_tool_v2_5 = -a_arm_v2_3*s_tool + a_arm_v2_5*c_tool - c_tool*cse246 - cse153;
  const double cse164 = -cse154*v_tool_0 - cse155*v_tool_0 + cse158*v_tool_3 + cse163*v_tool_2;
  const double cse247 = a_slew_v2_1*derived57 - a_tool_v2_5*derived59 + cse164;
  const double f_tool_v2_1 = cse247;
  const double cse180 = cse170*v_arm_0 + cse171*v_arm_0 - derived64*v_arm_1*v_arm_3 - segment_axial_inertia_kgm2*v_arm_0*v_arm_2;
  const double cse169 = cse167*v_tool_1;
  const double f_tool_v2_5 = -a_slew_v2_1*derived59 + a_tool_v2_5*tool_mass_kg + cse160*v_tool_0 + cse161*v_tool_0 - cse169;
  const double cse248 = c_tool*f_tool_v2_5;
  const double cse151 = joint_tool_rate_radps*v_tool_5;
  const double a_tool_v2_3 = a_arm_v2_3*c_tool + a_arm_v2_5*s_tool + cse151 - cse246*s_tool;
  const double cse166 = cse161*v_tool_2 + derived59*(v_tool_1*v_tool_1) + derived59*(v_tool_2*v_tool_2) - tool_mass_kg*v_tool_1*v_tool_5;
  const double f_tool_v2_3 = a_tool_v2_3*tool_mass_kg - cse166;
  const double cse249 = f_tool_v2_3*s_tool;
  const double cse250 = a_arm_v2_5*derived64 - a_slew_v2_1*derived63 + arm_length_m*cse248 + arm_length_m*cse249 + cse180 - f_tool_v2_1;
  const double f_arm_v2_1 = -cse250;
  const double cse195 = cse186*v_boom_0 + cse187*v_boom_0 - derived68*v_boom_1*v_boom_3 - segment_axial_inertia_kgm2*v_boom_0*v_boom_2;
  const double cse185 = cse175*v_arm_0 + cse176*v_arm_0 - cse183*v_arm_1;
  const double f_arm_v2_5 = a_arm_v2_5*arm_mass_kg - a_slew_v2_1*derived64 + cse185 + cse248 + cse249;
  const double cse251 = c_arm*f_arm_v2_5;
  const double cse182 = -arm_mass_kg*v_arm_1*v_arm_5 + cse175*v_arm_2 + derived64*(v_arm_1*v_arm_1) + derived64*(v_arm_2*v_arm_2);
  const double f_arm_v2_3 = a_arm_v2_3*arm_mass_kg + c_tool*f_tool_v2_3 - cse182 - f_tool_v2_5*s_tool;
  const double cse252 = f_arm_v2_3*s_arm;
  const double cse253 = a_boom_v2_5*derived68 - a_slew_v2_1*derived70 + boom_length_m*cse251 + boom_length_m*cse252 + cse195 - f_arm_v2_1;
  const double f_boom_v2_1 = -cse253;
  const double cse197 = -boom_mass_kg*v_boom_1*v_boom_5 + cse190*v_boom_2 + derived68*(v_boom_1*v_boom_1) + derived68*(v_boom_2*v_boom_2);
  const double f_boom_v2_3 = a_boom_v2_3*boom_mass_kg + c_arm*f_arm_v2_3 - cse197 - f_arm_v2_5*s_arm;
  const double cse200 = cse190*v_boom_0 + cse191*v_boom_0 - cse198*v_boom_1;
  const double f_boom_v2_5 = a_boom_v2_5*boom_mass_kg - a_slew_v2_1*derived68 + cse200 + cse251 + cse252;
  const double cse204 = derived74*v_slew_0;
  const double cse205 = derived76*v_slew_1;
  const double cse206 = derived76*v_slew_4;
  const double cse207 = cse204*v_slew_2 + cse205*v_slew_5 - cse206*v_slew_2 - slew_izz_kgm2*v_slew_0*v_slew_2;
  const double f_slew_v2_1 = a_slew_v2_1*derived74 + a_slew_v2_3*derived76 + cse207 + cse40*f_boom_v2_3 + cse41*f_boom_v2_5 + f_boom_v2_1;
  const double slew_mass_kg = p[56];
  const double cse209 = slew_mass_kg*v_slew_4;
  const double cse210 = slew_mass_kg*v_slew_3;
  const double cse215 = cse209*v_slew_0 - cse210*v_slew_1 - derived76*(v_slew_0*v_slew_0) - derived76*(v_slew_1*v_slew_1);
  const double f_slew_v2_5 = a_slew_v2_5*slew_mass_kg + c_boom*f_boom_v2_5 + cse215 + f_boom_v2_3*s_boom;
  const double cse259 = wy_B_radps*wz_B_radps;
  const double cse212 = slew_mass_kg*v_slew_5;
  const double cse214 = cse205*v_slew_2 + cse210*v_slew_2 - cse212*v_slew_0;
  const double f_slew_v2_4 = -a_slew_v2_0*derived76 + a_slew_v2_4*slew_mass_kg + cse214 + f_boom_v2_4;
  const double cse260 = c_slew*f_slew_v2_4;
  const double cse208 = derived76*v_slew_0;
  const double cse213 = cse208*v_slew_2 - cse209*v_slew_2 + cse212*v_slew_1;
  const double f_slew_v2_3 = a_slew_v2_1*derived76 + a_slew_v2_3*slew_mass_kg + c_boom*f_boom_v2_3 + cse213 - f_boom_v2_5*s_boom;
  const double cse261 = f_slew_v2_3*s_slew;
  const double chassis_ixx_kgm2 = p[4];
  const double cse7 = c_pitch*c_yaw;
  const double cse121 = -cse119 - cse120 + cse7*derived90;
  const double cse122 = cse121 + front_axle_heave_rate_mps*wy_B_radps;
  const double a_front_axle_slider_v2_3 = cse122;
  const double cse126 = front_axle_roll_rate_radps*v_front_axle_2;
  const double a_front_axle_v2_1 = cse126;
  const double derived85 = p[232];
  const double cse234 = v_front_axle_0*v_front_axle_2;
  const double cse235 = v_front_axle_1*v_front_axle_5;
  const double cse236 = -axle_izz_kgm2*cse234 + cse234*derived85 + cse235*derived88 + derived86*v_front_axle_2*v_front_axle_4;
  const double f_front_axle_v2_1 = a_front_axle_slider_v2_3*derived88 + a_front_axle_v2_1*derived87 + cse236;
  const double cse127 = -front_axle_roll_rate_radps*v_front_axle_1;
  const double a_front_axle_v2_2 = cse127;
  const double cse238 = v_front_axle_0*(-derived85*v_front_axle_1 + derived86*v_front_axle_slider_3) + v_front_axle_1*(derived87*v_front_axle_0 - derived88*v_front_axle_4) + v_front_axle_4*(-derived86*v_front_axle_1 + front_axle_mass_kg*v_front_axle_slider_3) + v_front_axle_slider_3*(-cse237 + derived88*v_front_axle_0);
  const double f_front_axle_v2_2 = a_front_axle_v2_2*axle_izz_kgm2 + cse238;
  const double f_front_axle_slider_v2_1 = c_front_axle_roll*f_front_axle_v2_1 - f_front_axle_v2_2*s_front_axle_roll;
  const double cse258 = c_front_axle_roll*f_front_axle_v2_5 + f_front_axle_v2_4*s_front_axle_roll;
  const double f_front_axle_slider_v2_5 = cse258;
  const double cse239 = cse231*v_front_axle_2;
  const double cse240 = cse237*v_front_axle_2;
  const double f_front_axle_v2_3 = a_front_axle_slider_v2_3*front_axle_mass_kg + a_front_axle_v2_1*derived88 + cse235*front_axle_mass_kg - cse239 - cse240;
  const double cse130 = cse121 + rear_axle_heave_rate_mps*wy_B_radps;
  const double a_rear_axle_slider_v2_3 = cse130;
  const double cse132 = rear_axle_roll_rate_radps*v_rear_axle_2;
  const double a_rear_axle_v2_1 = cse132;
  const double derived79 = p[226];
  const double cse219 = v_rear_axle_0*v_rear_axle_2;
  const double cse220 = v_rear_axle_1*v_rear_axle_5;
  const double cse221 = -axle_izz_kgm2*cse219 + cse219*derived79 + cse220*derived82 + derived80*v_rear_axle_2*v_rear_axle_4;
  const double f_rear_axle_v2_1 = a_rear_axle_slider_v2_3*derived82 + a_rear_axle_v2_1*derived81 + cse221;
  const double cse133 = -rear_axle_roll_rate_radps*v_rear_axle_1;
  const double a_rear_axle_v2_2 = cse133;
  const double cse223 = v_rear_axle_0*(-derived79*v_rear_axle_1 + derived80*v_rear_axle_slider_3) + v_rear_axle_1*(derived81*v_rear_axle_0 - derived82*v_rear_axle_4) + v_rear_axle_4*(-derived80*v_rear_axle_1 + rear_axle_mass_kg*v_rear_axle_slider_3) + v_rear_axle_slider_3*(-cse222 + derived82*v_rear_axle_0);
  const double f_rear_axle_v2_2 = a_rear_axle_v2_2*axle_izz_kgm2 + cse223;
  const double f_rear_axle_slider_v2_1 = c_rear_axle_roll*f_rear_axle_v2_1 - f_rear_axle_v2_2*s_rear_axle_roll;
  const double cse256 = c_rear_axle_roll*f_rear_axle_v2_5 + f_rear_axle_v2_4*s_rear_axle_roll;
  const double f_rear_axle_slider_v2_5 = cse256;
  const double cse224 = cse216*v_rear_axle_2;
  const double cse225 = cse222*v_rear_axle_2;
  const double f_rear_axle_v2_3 = a_rear_axle_slider_v2_3*rear_axle_mass_kg + a_rear_axle_v2_1*derived82 + cse220*rear_axle_mass_kg - cse224 - cse225;
  const double cse262 = c_slew*f_slew_v2_3;
  const double cse263 = wx_B_radps*wz_B_radps;
  const double cse264 = f_slew_v2_4*s_slew;
  const double f_front_axle_slider_v2_2 = c_front_axle_roll*f_front_axle_v2_2 + f_front_axle_v2_1*s_front_axle_roll;
  const double f_rear_axle_slider_v2_2 = c_rear_axle_roll*f_rear_axle_v2_2 + f_rear_axle_v2_1*s_rear_axle_roll;
  const double cse211 = v_slew_0*(-cse201 - cse202) + v_slew_1*(cse204 - cse206) + v_slew_3*(cse208 - cse209) + v_slew_4*(cse205 + cse210);
  const double cse254 = boom_pivot_radius_m*f_boom_v2_4 + c_boom*f_boom_v2_2 + cse211 + f_boom_v2_0*s_boom;
  const double f_slew_v2_2 = cse254;
  const double cse265 = wx_B_radps*wy_B_radps;
  const double chassis_mass_kg = p[3];
  const double cse266 = chassis_mass_kg*vz_B_mps;
  const double cse267 = chassis_mass_kg*wz_B_radps;
  c[0] = c_slew*f_slew_v2_0 - chassis_iyy_kgm2*cse259 + chassis_izz_kgm2*cse259 + cse19*f_front_axle_slider_v2_4 + cse21*f_rear_axle_slider_v2_4 - cse260*slew_bearing_z_m - cse261*slew_bearing_z_m + f_front_axle_v2_0 + f_rear_axle_v2_0 - f_slew_v2_1*s_slew + f_slew_v2_5*slew_bearing_y_m;
  c[1] = c_slew*f_slew_v2_1 + chassis_ixx_kgm2*cse263 - chassis_izz_kgm2*cse263 - cog_to_front_axle_m*f_front_axle_slider_v2_5 + cse18*f_front_axle_v2_3 + cse20*f_rear_axle_v2_3 + cse262*slew_bearing_z_m - cse264*slew_bearing_z_m + derived11*f_rear_axle_slider_v2_5 + f_front_axle_slider_v2_1 + f_rear_axle_slider_v2_1 + f_slew_v2_0*s_slew - f_slew_v2_5*slew_bearing_x_m;
  c[2] = -chassis_ixx_kgm2*cse265 + chassis_iyy_kgm2*cse265 + cog_to_front_axle_m*f_front_axle_slider_v2_4 + cse38*f_slew_v2_3 + cse39*f_slew_v2_4 + derived9*f_rear_axle_slider_v2_4 + f_front_axle_slider_v2_2 + f_rear_axle_slider_v2_2 + f_slew_v2_2;
  c[3] = chassis_mass_kg*cse138 + cse262 - cse264 + cse266*wy_B_radps - cse267*vy_B_mps + f_front_axle_v2_3 + f_rear_axle_v2_3;
  c[4] = chassis_mass_kg*cse123 + cse260 + cse261 - cse266*wx_B_radps + cse267*vx_B_mps + f_front_axle_slider_v2_4 + f_rear_axle_slider_v2_4;
  c[5] = chassis_mass_kg*cse125 - chassis_mass_kg*vx_B_mps*wy_B_radps + chassis_mass_kg*vy_B_mps*wx_B_radps + f_front_axle_slider_v2_5 + f_rear_axle_slider_v2_5 + f_slew_v2_5;
  c[6] = cse258;
  c[7] = cse257;
  c[8] = cse256;
  c[9] = cse255;
  c[10] = cse254;
  c[11] = cse253;
  c[12] = cse250;
  c[13] = -cse247;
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
