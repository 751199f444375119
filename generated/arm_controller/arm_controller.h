// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Sources:   codegen_in/arm_controller/model.py, codegen_in/arm_controller/controller.yaml, codegen_in/plant/arm_road_maintenance.yaml, codegen_in/plant/hydraulics.yaml
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include <cstdint>

#include "vmsim_model.h"

/// The machine's arm controller: velocity IK (damped least squares, null-space tool pitch and joint limits, common scaling) and per-actuator valve control (flow feed-forward + position feedback)
namespace vmsim::gen::arm_controller {

inline constexpr int kNumStates = 10;
inline constexpr int kNumInputs = 21;
inline constexpr int kNumOutputs = 19;
inline constexpr int kNumParams = 59;
/// Doubles in Params: the parameters, then the derived values update_derived() computes from them.
inline constexpr int kNumParamSlots = 92;
/// Base step: a discrete model sampled every 0.001 s, as Embedded Coder bakes one in.
inline constexpr double kBakedStep_s = 0.001;
inline constexpr const char* kBakedSolver = "discrete";

/// Discrete states (Embedded Coder: DW_model_T).
struct States {
  double started = 0.0;  ///< [1] 0 until the first sample has taken over the measured pose
  double joint_slew_ref_rad = 0.0;  ///< [rad] slew position reference (integrated desired rate)
  double joint_boom_ref_rad = 0.0;  ///< [rad] boom position reference (integrated desired rate)
  double joint_arm_ref_rad = 0.0;  ///< [rad] arm position reference (integrated desired rate)
  double joint_tool_ref_rad = 0.0;  ///< [rad] tool position reference (integrated desired rate)
  double tool_pitch_ref_rad = 0.0;  ///< [rad] reference of the tool pitch (boom + arm + tool angles)
  double rate_ramp_slew_radps = 0.0;  ///< [rad/s] slew desired rate after the acceleration ramp
  double rate_ramp_boom_radps = 0.0;  ///< [rad/s] boom desired rate after the acceleration ramp
  double rate_ramp_arm_radps = 0.0;  ///< [rad/s] arm desired rate after the acceleration ramp
  double rate_ramp_tool_radps = 0.0;  ///< [rad/s] tool desired rate after the acceleration ramp
};
static_assert(sizeof(States) == 10 * sizeof(double) || 10 == 0);

/// Root inputs with their defaults (Embedded Coder: ExtU_model_T).
struct Inputs {
  double cmd_reach_mps = 0.0;  ///< [m/s] commanded tool-tip speed away from the slew axis (arm plane)
  double cmd_height_mps = 0.0;  ///< [m/s] commanded tool-tip speed upwards
  double cmd_slew_radps = 0.0;  ///< [rad/s] commanded slew rate, + to the left
  double cmd_tool_pitch_radps = 0.0;  ///< [rad/s] commanded rate of the tool pitch, + up
  double joint_slew_rad = 0.0;  ///< [rad] measured slew joint angle
  double joint_boom_rad = 0.0;  ///< [rad] measured boom joint angle
  double joint_arm_rad = 0.0;  ///< [rad] measured arm joint angle
  double joint_tool_rad = 0.0;  ///< [rad] measured tool joint angle
  double joint_slew_rate_radps = 0.0;  ///< [rad/s] measured slew joint rate
  double joint_boom_rate_radps = 0.0;  ///< [rad/s] measured boom joint rate
  double joint_arm_rate_radps = 0.0;  ///< [rad/s] measured arm joint rate
  double joint_tool_rate_radps = 0.0;  ///< [rad/s] measured tool joint rate
  double p_A_slew_Pa = 2000000.0;  ///< [Pa] measured slew chamber A pressure
  double p_A_boom_Pa = 2000000.0;  ///< [Pa] measured boom chamber A pressure
  double p_A_arm_Pa = 2000000.0;  ///< [Pa] measured arm chamber A pressure
  double p_A_tool_Pa = 2000000.0;  ///< [Pa] measured tool chamber A pressure
  double p_B_slew_Pa = 2000000.0;  ///< [Pa] measured slew chamber B pressure
  double p_B_boom_Pa = 2000000.0;  ///< [Pa] measured boom chamber B pressure
  double p_B_arm_Pa = 2000000.0;  ///< [Pa] measured arm chamber B pressure
  double p_B_tool_Pa = 2000000.0;  ///< [Pa] measured tool chamber B pressure
  double p_supply_Pa = 20000000.0;  ///< [Pa] measured supply pressure
};
static_assert(sizeof(Inputs) == 21 * sizeof(double) || 21 == 0);

/// Root outputs (Embedded Coder: ExtY_model_T).
struct Outputs {
  double valve_cmd_slew = 0.0;  ///< [1] slew valve command
  double valve_cmd_boom = 0.0;  ///< [1] boom valve command
  double valve_cmd_arm = 0.0;  ///< [1] arm valve command
  double valve_cmd_tool = 0.0;  ///< [1] tool valve command
  double rate_ref_slew_radps = 0.0;  ///< [rad/s] slew desired joint rate (after scaling and the ramp)
  double rate_ref_boom_radps = 0.0;  ///< [rad/s] boom desired joint rate (after scaling and the ramp)
  double rate_ref_arm_radps = 0.0;  ///< [rad/s] arm desired joint rate (after scaling and the ramp)
  double rate_ref_tool_radps = 0.0;  ///< [rad/s] tool desired joint rate (after scaling and the ramp)
  double ik_rate_slew_radps = 0.0;  ///< [rad/s] slew joint rate from the IK after scaling, before the ramp
  double ik_rate_boom_radps = 0.0;  ///< [rad/s] boom joint rate from the IK after scaling, before the ramp
  double ik_rate_arm_radps = 0.0;  ///< [rad/s] arm joint rate from the IK after scaling, before the ramp
  double ik_rate_tool_radps = 0.0;  ///< [rad/s] tool joint rate from the IK after scaling, before the ramp
  double joint_slew_ref_rad = 0.0;  ///< [rad] slew position reference
  double joint_boom_ref_rad = 0.0;  ///< [rad] boom position reference
  double joint_arm_ref_rad = 0.0;  ///< [rad] arm position reference
  double joint_tool_ref_rad = 0.0;  ///< [rad] tool position reference
  double ik_scale = 0.0;  ///< [1] common scale factor of the joint rates
  double ik_sigma_min = 0.0;  ///< [m] smallest singular value of the reach/height Jacobian
  double tool_pitch_ref_rad = 0.0;  ///< [rad] tool pitch reference
};
static_assert(sizeof(Outputs) == 19 * sizeof(double) || 19 == 0);

/// Tunable parameters with the defaults of the parameter file (Embedded Coder: P_model_T).
struct Params {
  double ik_damping_max = 0.15;  ///< [m] damping lambda of the damped least squares at the singularity (grows as sigma_min falls) ([A] Buss' adaptive damping (physics.md 3.5))
  double ik_singular_threshold = 0.3;  ///< [m] smallest singular value of the 2x3 reach/height Jacobian below which damping sets in ([A])
  double ik_tool_pitch_gain_ps = 1.0;  ///< [1/s] null-space gain holding the tool pitch at its reference ([A])
  double ik_limit_margin_rad = 0.15;  ///< [rad] distance from a joint limit where the null-space avoidance starts ([A])
  double ik_limit_gain_ps = 2.0;  ///< [1/s] null-space gain pushing joints away from their limits ([A])
  double rate_limit_slew_radps = 0.3;  ///< [rad/s] joint rate limit, slew ([A] physics.md 3.4)
  double rate_limit_boom_radps = 0.3;  ///< [rad/s] joint rate limit, boom ([A] physics.md 3.4)
  double rate_limit_arm_radps = 0.4;  ///< [rad/s] joint rate limit, arm ([A] physics.md 3.4)
  double rate_limit_tool_radps = 0.5;  ///< [rad/s] joint rate limit, tool ([A] physics.md 3.4)
  double flow_margin = 0.9;  ///< [1] share of the pump's flow the controller plans to use ([A])
  double position_gain_slew = 1.0;  ///< [1/rad] valve command per radian of slew position error ([A])
  double position_gain_boom = 2.0;  ///< [1/rad] valve command per radian of boom position error ([A])
  double position_gain_arm = 2.0;  ///< [1/rad] valve command per radian of arm position error ([A])
  double position_gain_tool = 2.0;  ///< [1/rad] valve command per radian of tool position error ([A])
  double tracking_error_max_rad = 0.01;  ///< [rad] the integrated position reference stays within this of the measured angle (anti-windup) ([A] small: a lagging heavy joint must not build up an error that makes it overshoot)
  double valve_min_pressure_drop_Pa = 1000000.0;  ///< [Pa] floor of the valve pressure drop in the flow feed-forward ([A] physics.md 3.5 (p_min))
  double accel_limit_slew_radps2 = 0.08;  ///< [rad/s^2] ramp of the desired slew rate (acceleration limit); the slew's oil-spring mode (about 1 Hz) must not be excited ([A] industrial crane controllers ramp joystick commands)
  double accel_limit_boom_radps2 = 0.5;  ///< [rad/s^2] ramp of the desired boom rate ([A])
  double accel_limit_arm_radps2 = 0.5;  ///< [rad/s^2] ramp of the desired arm rate ([A])
  double accel_limit_tool_radps2 = 1.0;  ///< [rad/s^2] ramp of the desired tool rate ([A])
  double rate_gain_slew = 5.0;  ///< [s/rad] valve command per rad/s of slew rate error (damps the slew on its oil springs, about 1 Hz) ([A] tuned: 2 % overshoot for a 0.1 rad/s slew command)
  double rate_gain_boom = 0.0;  ///< [s/rad] valve command per rad/s of boom rate error ([A] off: the valve's 30 ms lag turns rate feedback at the boom's 10 Hz oil-spring mode into a phase problem)
  double rate_gain_arm = 0.0;  ///< [s/rad] valve command per rad/s of arm rate error ([A] off, as for the boom)
  double rate_gain_tool = 0.0;  ///< [s/rad] valve command per rad/s of tool rate error ([A] off, as for the boom (the tool's oil-spring mode is near 20 Hz))
  double boom_length_m = 3.5;  ///< [m] boom, pivot to elbow ([A] physics.md 3.3)
  double arm_length_m = 3.0;  ///< [m] arm (stick), elbow to tool joint ([A] physics.md 3.3)
  double tool_length_m = 1.0;  ///< [m] tool link, tool joint to tool tip (the end effector) ([A] physics.md 3.3)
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
  double pump_displacement_m3prad = 1.59e-05;  ///< [m^3/rad] pump displacement (100 cm^3/rev); 150 L/min at 1500 rpm ([A] physics.md 2.6 (60-120 L/min per function))
  double pump_volumetric_efficiency = 0.95;  ///< [1] volumetric efficiency of the pump ([A])
  double motor_nominal_speed_radps = 157.0;  ///< [rad/s] nominal speed of the electric motor driving the pump (1500 rpm) ([A])
  double valve_flow_boom_m3ps = 0.001667;  ///< [m^3/s] nominal flow of the boom valve per edge at full opening and 35 bar (100 L/min) ([A] physics.md 2.3: 60-200 L/min per function)
  double valve_flow_arm_m3ps = 0.001667;  ///< [m^3/s] nominal flow of the arm valve (100 L/min at 35 bar) ([A])
  double valve_flow_tool_m3ps = 0.000667;  ///< [m^3/s] nominal flow of the tool valve (40 L/min at 35 bar) ([A])
  double valve_flow_slew_m3ps = 0.000667;  ///< [m^3/s] nominal flow of the slew valve (40 L/min at 35 bar) ([A])
  double valve_nominal_pressure_Pa = 3500000.0;  ///< [Pa] pressure drop per edge at which the nominal flows are given (35 bar) ([S] Chrono and PATU data sheets (physics.md 2.3))
  double valve_overlap = 0.05;  ///< [1] spool overlap (dead band) as a fraction of the stroke; the edges open beyond it ([A] closed-centre proportional valves have a few per cent overlap)
  /// Derived from the values above by update_derived() (initialize() calls it): not parameters.
  double derived[33] = {};
};
static_assert(sizeof(Params) == 92 * sizeof(double) || 92 == 0);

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
/// States to their next values from X, U and P (the discrete update).
void update(Model& m) noexcept;
/// One sample: outputs from the current states, then the update; time advances by kBakedStep_s.
void step(Model& m) noexcept;
/// Nothing to release; present for the Embedded Coder life cycle.
void terminate(Model& m) noexcept;

/// Array forms (states, inputs, parameters as double arrays in declaration order), for the runtime.
/// p holds kNumParamSlots values: the parameters, then the derived values update_derived_raw() writes.
void update_derived_raw(double* p) noexcept;
void initial_states_raw(const double* p, double* x) noexcept;
void update_raw(double t, const double* x, const double* u, const double* p, double* xn) noexcept;
void outputs_raw(double t, const double* x, const double* u, const double* p, double* y) noexcept;

/// Names, units and descriptions of every signal and parameter, and the entry points.
const ModelInfo& info() noexcept;

}  // namespace vmsim::gen::arm_controller
