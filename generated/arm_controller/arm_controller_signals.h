// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/arm_controller/model.py, codegen_in/arm_controller/controller.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include <string_view>

/// The names of model `arm_controller`'s signals as compile-time constants, so that hand-written code
/// naming one fails to compile when the model renames it: state::, in:: (inputs), out:: (outputs)
/// and param:: hold one constant per name, equal to its text (out::chassis_roll_rad is
/// "chassis_roll_rad"). Arrays list families of names that differ only in a member of an index set,
/// in the set's order (index:: lists the sets). Standalone: it needs only <string_view>.
namespace vmsim::gen::arm_controller::signals {

/// The model's index sets: the members that families of names differ in, in order.
namespace index {
inline constexpr std::string_view joint[] = {"slew", "boom", "arm", "tool"};
}  // namespace index

/// The states, in declaration order.
namespace state {
inline constexpr std::string_view started{"started"};  ///< [1] 0 until the first sample has taken over the measured pose
inline constexpr std::string_view joint_slew_ref_rad{"joint_slew_ref_rad"};  ///< [rad] slew position reference (integrated desired rate)
inline constexpr std::string_view joint_boom_ref_rad{"joint_boom_ref_rad"};  ///< [rad] boom position reference (integrated desired rate)
inline constexpr std::string_view joint_arm_ref_rad{"joint_arm_ref_rad"};  ///< [rad] arm position reference (integrated desired rate)
inline constexpr std::string_view joint_tool_ref_rad{"joint_tool_ref_rad"};  ///< [rad] tool position reference (integrated desired rate)
inline constexpr std::string_view tool_pitch_ref_rad{"tool_pitch_ref_rad"};  ///< [rad] reference of the tool pitch (boom + arm + tool angles)
inline constexpr std::string_view rate_ramp_slew_radps{"rate_ramp_slew_radps"};  ///< [rad/s] slew desired rate after the acceleration ramp
inline constexpr std::string_view rate_ramp_boom_radps{"rate_ramp_boom_radps"};  ///< [rad/s] boom desired rate after the acceleration ramp
inline constexpr std::string_view rate_ramp_arm_radps{"rate_ramp_arm_radps"};  ///< [rad/s] arm desired rate after the acceleration ramp
inline constexpr std::string_view rate_ramp_tool_radps{"rate_ramp_tool_radps"};  ///< [rad/s] tool desired rate after the acceleration ramp
/// joint_{joint}_ref_rad for each joint
inline constexpr std::string_view joint_ref_rad[] = {joint_slew_ref_rad, joint_boom_ref_rad, joint_arm_ref_rad, joint_tool_ref_rad};
/// rate_ramp_{joint}_radps for each joint
inline constexpr std::string_view rate_ramp_radps[] = {rate_ramp_slew_radps, rate_ramp_boom_radps, rate_ramp_arm_radps, rate_ramp_tool_radps};
}  // namespace state

/// The inputs, in declaration order.
namespace in {
inline constexpr std::string_view cmd_reach_mps{"cmd_reach_mps"};  ///< [m/s] commanded tool-tip speed away from the slew axis (arm plane)
inline constexpr std::string_view cmd_height_mps{"cmd_height_mps"};  ///< [m/s] commanded tool-tip speed upwards
inline constexpr std::string_view cmd_slew_radps{"cmd_slew_radps"};  ///< [rad/s] commanded slew rate, + to the left
inline constexpr std::string_view cmd_tool_pitch_radps{"cmd_tool_pitch_radps"};  ///< [rad/s] commanded rate of the tool pitch, + up
inline constexpr std::string_view joint_slew_rad{"joint_slew_rad"};  ///< [rad] measured slew joint angle
inline constexpr std::string_view joint_boom_rad{"joint_boom_rad"};  ///< [rad] measured boom joint angle
inline constexpr std::string_view joint_arm_rad{"joint_arm_rad"};  ///< [rad] measured arm joint angle
inline constexpr std::string_view joint_tool_rad{"joint_tool_rad"};  ///< [rad] measured tool joint angle
inline constexpr std::string_view joint_slew_rate_radps{"joint_slew_rate_radps"};  ///< [rad/s] measured slew joint rate
inline constexpr std::string_view joint_boom_rate_radps{"joint_boom_rate_radps"};  ///< [rad/s] measured boom joint rate
inline constexpr std::string_view joint_arm_rate_radps{"joint_arm_rate_radps"};  ///< [rad/s] measured arm joint rate
inline constexpr std::string_view joint_tool_rate_radps{"joint_tool_rate_radps"};  ///< [rad/s] measured tool joint rate
inline constexpr std::string_view p_A_slew_Pa{"p_A_slew_Pa"};  ///< [Pa] measured slew chamber A pressure
inline constexpr std::string_view p_A_boom_Pa{"p_A_boom_Pa"};  ///< [Pa] measured boom chamber A pressure
inline constexpr std::string_view p_A_arm_Pa{"p_A_arm_Pa"};  ///< [Pa] measured arm chamber A pressure
inline constexpr std::string_view p_A_tool_Pa{"p_A_tool_Pa"};  ///< [Pa] measured tool chamber A pressure
inline constexpr std::string_view p_B_slew_Pa{"p_B_slew_Pa"};  ///< [Pa] measured slew chamber B pressure
inline constexpr std::string_view p_B_boom_Pa{"p_B_boom_Pa"};  ///< [Pa] measured boom chamber B pressure
inline constexpr std::string_view p_B_arm_Pa{"p_B_arm_Pa"};  ///< [Pa] measured arm chamber B pressure
inline constexpr std::string_view p_B_tool_Pa{"p_B_tool_Pa"};  ///< [Pa] measured tool chamber B pressure
inline constexpr std::string_view p_supply_Pa{"p_supply_Pa"};  ///< [Pa] measured supply pressure
/// joint_{joint}_rad for each joint
inline constexpr std::string_view joint_rad[] = {joint_slew_rad, joint_boom_rad, joint_arm_rad, joint_tool_rad};
/// joint_{joint}_rate_radps for each joint
inline constexpr std::string_view joint_rate_radps[] = {joint_slew_rate_radps, joint_boom_rate_radps, joint_arm_rate_radps, joint_tool_rate_radps};
/// p_A_{joint}_Pa for each joint
inline constexpr std::string_view p_A_Pa[] = {p_A_slew_Pa, p_A_boom_Pa, p_A_arm_Pa, p_A_tool_Pa};
/// p_B_{joint}_Pa for each joint
inline constexpr std::string_view p_B_Pa[] = {p_B_slew_Pa, p_B_boom_Pa, p_B_arm_Pa, p_B_tool_Pa};
}  // namespace in

/// The outputs, in declaration order.
namespace out {
inline constexpr std::string_view valve_cmd_slew{"valve_cmd_slew"};  ///< [1] slew valve command
inline constexpr std::string_view valve_cmd_boom{"valve_cmd_boom"};  ///< [1] boom valve command
inline constexpr std::string_view valve_cmd_arm{"valve_cmd_arm"};  ///< [1] arm valve command
inline constexpr std::string_view valve_cmd_tool{"valve_cmd_tool"};  ///< [1] tool valve command
inline constexpr std::string_view rate_ref_slew_radps{"rate_ref_slew_radps"};  ///< [rad/s] slew desired joint rate (after scaling and the ramp)
inline constexpr std::string_view rate_ref_boom_radps{"rate_ref_boom_radps"};  ///< [rad/s] boom desired joint rate (after scaling and the ramp)
inline constexpr std::string_view rate_ref_arm_radps{"rate_ref_arm_radps"};  ///< [rad/s] arm desired joint rate (after scaling and the ramp)
inline constexpr std::string_view rate_ref_tool_radps{"rate_ref_tool_radps"};  ///< [rad/s] tool desired joint rate (after scaling and the ramp)
inline constexpr std::string_view ik_rate_slew_radps{"ik_rate_slew_radps"};  ///< [rad/s] slew joint rate from the IK after scaling, before the ramp
inline constexpr std::string_view ik_rate_boom_radps{"ik_rate_boom_radps"};  ///< [rad/s] boom joint rate from the IK after scaling, before the ramp
inline constexpr std::string_view ik_rate_arm_radps{"ik_rate_arm_radps"};  ///< [rad/s] arm joint rate from the IK after scaling, before the ramp
inline constexpr std::string_view ik_rate_tool_radps{"ik_rate_tool_radps"};  ///< [rad/s] tool joint rate from the IK after scaling, before the ramp
inline constexpr std::string_view joint_slew_ref_rad{"joint_slew_ref_rad"};  ///< [rad] slew position reference
inline constexpr std::string_view joint_boom_ref_rad{"joint_boom_ref_rad"};  ///< [rad] boom position reference
inline constexpr std::string_view joint_arm_ref_rad{"joint_arm_ref_rad"};  ///< [rad] arm position reference
inline constexpr std::string_view joint_tool_ref_rad{"joint_tool_ref_rad"};  ///< [rad] tool position reference
inline constexpr std::string_view ik_scale{"ik_scale"};  ///< [1] common scale factor of the joint rates
inline constexpr std::string_view ik_sigma_min{"ik_sigma_min"};  ///< [m] smallest singular value of the reach/height Jacobian
inline constexpr std::string_view tool_pitch_ref_rad{"tool_pitch_ref_rad"};  ///< [rad] tool pitch reference
/// valve_cmd_{joint} for each joint
inline constexpr std::string_view valve_cmd[] = {valve_cmd_slew, valve_cmd_boom, valve_cmd_arm, valve_cmd_tool};
/// rate_ref_{joint}_radps for each joint
inline constexpr std::string_view rate_ref_radps[] = {rate_ref_slew_radps, rate_ref_boom_radps, rate_ref_arm_radps, rate_ref_tool_radps};
/// ik_rate_{joint}_radps for each joint
inline constexpr std::string_view ik_rate_radps[] = {ik_rate_slew_radps, ik_rate_boom_radps, ik_rate_arm_radps, ik_rate_tool_radps};
/// joint_{joint}_ref_rad for each joint
inline constexpr std::string_view joint_ref_rad[] = {joint_slew_ref_rad, joint_boom_ref_rad, joint_arm_ref_rad, joint_tool_ref_rad};
}  // namespace out

/// The parameters, in declaration order.
namespace param {
inline constexpr std::string_view ik_damping_max{"ik_damping_max"};  ///< [m] damping lambda of the damped least squares at the singularity (grows as sigma_min falls)
inline constexpr std::string_view ik_singular_threshold{"ik_singular_threshold"};  ///< [m] smallest singular value of the 2x3 reach/height Jacobian below which damping sets in
inline constexpr std::string_view ik_tool_pitch_gain_ps{"ik_tool_pitch_gain_ps"};  ///< [1/s] null-space gain holding the tool pitch at its reference
inline constexpr std::string_view ik_limit_margin_rad{"ik_limit_margin_rad"};  ///< [rad] distance from a joint limit where the null-space avoidance starts
inline constexpr std::string_view ik_limit_gain_ps{"ik_limit_gain_ps"};  ///< [1/s] null-space gain pushing joints away from their limits
inline constexpr std::string_view rate_limit_slew_radps{"rate_limit_slew_radps"};  ///< [rad/s] joint rate limit, slew
inline constexpr std::string_view rate_limit_boom_radps{"rate_limit_boom_radps"};  ///< [rad/s] joint rate limit, boom
inline constexpr std::string_view rate_limit_arm_radps{"rate_limit_arm_radps"};  ///< [rad/s] joint rate limit, arm
inline constexpr std::string_view rate_limit_tool_radps{"rate_limit_tool_radps"};  ///< [rad/s] joint rate limit, tool
inline constexpr std::string_view flow_margin{"flow_margin"};  ///< [1] share of the pump's flow the controller plans to use
inline constexpr std::string_view position_gain_slew{"position_gain_slew"};  ///< [1/rad] valve command per radian of slew position error
inline constexpr std::string_view position_gain_boom{"position_gain_boom"};  ///< [1/rad] valve command per radian of boom position error
inline constexpr std::string_view position_gain_arm{"position_gain_arm"};  ///< [1/rad] valve command per radian of arm position error
inline constexpr std::string_view position_gain_tool{"position_gain_tool"};  ///< [1/rad] valve command per radian of tool position error
inline constexpr std::string_view tracking_error_max_rad{"tracking_error_max_rad"};  ///< [rad] the integrated position reference stays within this of the measured angle (anti-windup)
inline constexpr std::string_view valve_min_pressure_drop_Pa{"valve_min_pressure_drop_Pa"};  ///< [Pa] floor of the valve pressure drop in the flow feed-forward
inline constexpr std::string_view accel_limit_slew_radps2{"accel_limit_slew_radps2"};  ///< [rad/s^2] ramp of the desired slew rate (acceleration limit); the slew's oil-spring mode (about 1 Hz) must not be excited
inline constexpr std::string_view accel_limit_boom_radps2{"accel_limit_boom_radps2"};  ///< [rad/s^2] ramp of the desired boom rate
inline constexpr std::string_view accel_limit_arm_radps2{"accel_limit_arm_radps2"};  ///< [rad/s^2] ramp of the desired arm rate
inline constexpr std::string_view accel_limit_tool_radps2{"accel_limit_tool_radps2"};  ///< [rad/s^2] ramp of the desired tool rate
inline constexpr std::string_view rate_gain_slew{"rate_gain_slew"};  ///< [s/rad] valve command per rad/s of slew rate error (damps the slew on its oil springs, about 1 Hz)
inline constexpr std::string_view rate_gain_boom{"rate_gain_boom"};  ///< [s/rad] valve command per rad/s of boom rate error
inline constexpr std::string_view rate_gain_arm{"rate_gain_arm"};  ///< [s/rad] valve command per rad/s of arm rate error
inline constexpr std::string_view rate_gain_tool{"rate_gain_tool"};  ///< [s/rad] valve command per rad/s of tool rate error
inline constexpr std::string_view boom_length_m{"boom_length_m"};  ///< [m] boom, pivot to elbow
inline constexpr std::string_view arm_length_m{"arm_length_m"};  ///< [m] arm (stick), elbow to tool joint
inline constexpr std::string_view tool_length_m{"tool_length_m"};  ///< [m] tool link, tool joint to tool tip (the end effector)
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
inline constexpr std::string_view pump_displacement_m3prad{"pump_displacement_m3prad"};  ///< [m^3/rad] pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm
inline constexpr std::string_view pump_volumetric_efficiency{"pump_volumetric_efficiency"};  ///< [1] volumetric efficiency of the pump
inline constexpr std::string_view motor_nominal_speed_radps{"motor_nominal_speed_radps"};  ///< [rad/s] nominal speed of the electric motor driving the pump (1500 rpm)
inline constexpr std::string_view valve_flow_boom_m3ps{"valve_flow_boom_m3ps"};  ///< [m^3/s] nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min)
inline constexpr std::string_view valve_flow_arm_m3ps{"valve_flow_arm_m3ps"};  ///< [m^3/s] nominal flow of the arm valve (100 L/min at 35 bar)
inline constexpr std::string_view valve_flow_tool_m3ps{"valve_flow_tool_m3ps"};  ///< [m^3/s] nominal flow of the tool valve (40 L/min at 35 bar)
inline constexpr std::string_view valve_flow_slew_m3ps{"valve_flow_slew_m3ps"};  ///< [m^3/s] nominal flow of the slew valve (40 L/min at 35 bar)
inline constexpr std::string_view valve_nominal_pressure_Pa{"valve_nominal_pressure_Pa"};  ///< [Pa] pressure drop per edge at which the nominal flows are given (35 bar)
inline constexpr std::string_view valve_overlap{"valve_overlap"};  ///< [1] spool overlap (dead band) as a fraction of the stroke; the edges open beyond it
/// rate_limit_{joint}_radps for each joint
inline constexpr std::string_view rate_limit_radps[] = {rate_limit_slew_radps, rate_limit_boom_radps, rate_limit_arm_radps, rate_limit_tool_radps};
/// position_gain_{joint} for each joint
inline constexpr std::string_view position_gain[] = {position_gain_slew, position_gain_boom, position_gain_arm, position_gain_tool};
/// accel_limit_{joint}_radps2 for each joint
inline constexpr std::string_view accel_limit_radps2[] = {accel_limit_slew_radps2, accel_limit_boom_radps2, accel_limit_arm_radps2, accel_limit_tool_radps2};
/// rate_gain_{joint} for each joint
inline constexpr std::string_view rate_gain[] = {rate_gain_slew, rate_gain_boom, rate_gain_arm, rate_gain_tool};
/// valve_flow_{joint}_m3ps for each joint
inline constexpr std::string_view valve_flow_m3ps[] = {valve_flow_slew_m3ps, valve_flow_boom_m3ps, valve_flow_arm_m3ps, valve_flow_tool_m3ps};
}  // namespace param

}  // namespace vmsim::gen::arm_controller::signals
