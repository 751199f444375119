#pragma once

#include <Eigen/Dense>
#include <string>

#include "runtime/control/lq_game.h"

/// The linear game of shared control between the operator (moving the end effector) and the
/// automation (steering the vehicle): shared-control.md §1.3-1.4, a reconstruction [R] with
/// assumed weights [R]. Everything here runs once at start.
namespace vmsim::control {

/// Linear model of the task in error coordinates x = [e1, e_psi, delta~, z]:
/// e1 = e_v - r_v (vehicle lateral error), e_psi heading error, delta~ = delta - l kappa,
/// z = y_m - (r_E - r_v); the end-effector road-frame error is e_E = c_E x, c_E = [1, x_m0, 0, 1].
/// Inputs: automation u_a = steering rate [rad/s], human u_h = end-effector lateral velocity [m/s].
struct ArmGameModel {
  double speed_mps = 1.0;    ///< [m/s] v, constant forward speed [R]
  double wheelbase_m = 4.5;  ///< [m] l
  double ee_ahead_m = 3.0;   ///< [m] x_m0, end effector ahead of the vehicle reference point
  Eigen::Matrix4d A() const;
  Eigen::Vector4d B_automation() const;
  Eigen::Vector4d B_human() const;
  Eigen::RowVector4d c_ee() const;
};

/// J_h = 1/2 int q_ee e_E^2 + r_hh u_h^2 + r_ha u_a^2 dt [R].
struct HumanWeights {
  double q_ee = 10.0;
  double r_hh = 4.0;
  double r_ha = 0.0;
};

/// J_a = 1/2 int q_v e1^2 + q_psi e_psi^2 + q_delta delta~^2 + q_ee e_E^2 + r_aa u_a^2 + r_ah u_h^2 dt [R].
/// Non-cooperative: q_ee = 0. Cooperative: q_ee > 0 and a relaxed q_v.
struct AutomationWeights {
  double q_v = 25.0;
  double q_psi = 5.0;
  double q_delta = 1.0;
  double q_ee = 0.0;
  double r_aa = 10.0;
  double r_ah = 0.0;
};

/// Player descriptions of the game (for solve_feedback_nash).
LqPlayer human_player(const ArmGameModel& m, const HumanWeights& w);
LqPlayer automation_player(const ArmGameModel& m, const AutomationWeights& w);

/// Gains of the feedback-Nash equilibrium: u_a = -K_a x, u_h = -K_h x.
struct ArmGameGains {
  Eigen::RowVector4d K_automation = Eigen::RowVector4d::Zero();
  Eigen::RowVector4d K_human = Eigen::RowVector4d::Zero();
  double spectral_abscissa = 0.0;  ///< of A - B_a K_a - B_h K_h (< 0)
  double residual = 0.0;           ///< larger of the two coupled-Riccati residuals
  int iterations = 0;
};

/// Solves the game (throws std::runtime_error naming the reason when there is no stabilising
/// equilibrium or the residuals are not small).
ArmGameGains solve_arm_game(const ArmGameModel& m, const HumanWeights& h, const AutomationWeights& a);

/// The human's best response to a known automation gain: LQR of (A - B_a K_a, B_h) with the
/// human's cost (the real human may weigh differently from the automation's nominal model).
Eigen::RowVector4d human_best_response(const ArmGameModel& m, const HumanWeights& h,
                                       const Eigen::RowVector4d& K_automation);

/// Without an automation (someone drives by hand) the human only controls the end effector's
/// error, treating the vehicle's motion as a disturbance: u_h = -sqrt(q_ee / r_hh) e_E.
double human_arm_only_gain(const HumanWeights& h);

}  // namespace vmsim::control
