#pragma once

#include <span>
#include <string>
#include <vector>

#include "runtime/model/model_instance.h"

namespace vmsim {

/// What a state does in the static-equilibrium solve (solve_equilibrium()).
enum class EquilibriumRole {
  kHeld,      ///< kept at its given value (horizontal position, yaw, joint angles, steering, pump speed)
  kZero,      ///< set to zero: velocities, spools (valves closed), bristles, contact-patch deflections
  kSolved,    ///< solved so that the derivative of its partner state vanishes (z, roll, pitch, axles)
  kPressure,  ///< one chamber of an actuator pair, solved so that the joint's acceleration vanishes
  kBalanced,  ///< solved so that its own derivative vanishes (the supply pressure)
};

/// One row of a model's equilibrium problem: a state, its role and, for kSolved and kPressure, the
/// state whose derivative must vanish (a velocity: its derivative is an acceleration).
struct EquilibriumRow {
  int state = -1;
  EquilibriumRole role = EquilibriumRole::kHeld;
  int residual = -1;  ///< kSolved, kPressure: the velocity state whose derivative is the equation
  int partner = -1;   ///< kPressure: the other chamber of the actuator
};

/// The classification of every state of a model with a floating chassis (the vehicle, the plant):
/// what the solve holds, zeroes and solves for. Empty when the model has none (discrete models, a
/// model without chassis states), so equilibrium_supported() is false.
std::vector<EquilibriumRow> equilibrium_rows(const gen::ModelInfo& info);
/// True when the model has a chassis (z, roll, pitch and their rates) to put at rest.
bool equilibrium_supported(const gen::ModelInfo& info);

/// The outcome of a solve. `residual` is the largest of the solved equations, scaled: accelerations
/// in m/s^2 and rad/s^2, pressure rates in MPa/s. `rest_residual` is the largest derivative of
/// any velocity state (an acceleration; the solved ones and those that vanish by symmetry, such as
/// the horizontal ones on a flat road) and `pressure_rate_Paps` the largest chamber pressure rate
/// left (the closed valves' and seals' leakage, which lets a held load creep).
struct EquilibriumResult {
  bool converged = false;
  int iterations = 0;   ///< Newton iterations
  int evaluations = 0;  ///< derivative evaluations
  double residual = 0.0;
  std::string worst;  ///< the velocity or pressure state of the largest solved residual
  double initial_residual = 0.0;
  double rest_residual = 0.0;
  std::string rest_worst;
  double pressure_rate_Paps = 0.0;
  /// [1/s^2] largest eigenvalue of the chassis' and axles' accelerations by their positions (joints
  /// held): negative at a stable rest; a positive one refuses the solution (the machine would tip)
  double max_eigenvalue_1ps2 = 0.0;
  double seconds = 0.0;  ///< [s] wall time of the solve
  /// "plant: roll 0.041 rad, pitch -0.0060 rad, z 1.134 m, 6 iterations, residual 2e-12" ...
  std::string text;
};

/// Puts a model with a chassis at rest: velocities, spools, bristles and contact-patch deflections
/// zero, joint angles and the horizontal pose held, and by a damped Newton solve (finite-difference
/// Jacobian of the model's derivatives, Eigen's column-pivoting QR, backtracking line search) the
/// chassis height, roll and pitch, the axles' heave and roll, the actuators' chamber pressures and
/// the supply pressure such that every acceleration and the supply pressure's rate vanish, with the
/// current inputs (valves commanded closed) and parameters.
///
/// Closure of each actuator (two chambers, one force balance): the chamber that does not carry the
/// load is at the back pressure, chamber B's given pressure (the rod side's initial_rod_pressure_Pa;
/// on the slew motor, whichever port is opposite the load), the other holds the load.
///
/// States named in `held` keep their values (a solved state named there takes its equation out of
/// the solve; a chamber named there makes its partner the solved one). On failure (no convergence,
/// a singular Jacobian, a non-finite derivative, an unstable equilibrium such as the machine
/// balanced on two wheels) the states are left as given and `converged` is false; `text` then says
/// why with the residual. Allocates: call it at load, not in the loop.
EquilibriumResult solve_equilibrium(ModelInstance& model, std::span<const int> held = {});

}  // namespace vmsim
