#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

/// Linear-quadratic optimal control and two-player LQ differential games (continuous time,
/// infinite horizon), for the simulated human and the cooperative automation
/// (../shared/design/shared-control.md §2). Everything here runs once at start, not in the loop.
namespace vmsim::control {

/// Solves A' X + X A + Q = 0 (Q symmetric). Throws std::runtime_error when A has eigenvalues
/// that make the equation singular (lambda_i + lambda_j = 0).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// The stabilising solution of the continuous algebraic Riccati equation
/// A' P + P A - P B R^-1 B' P + Q = 0 (matrix sign function of the Hamiltonian). Throws
/// std::runtime_error naming the reason (not stabilisable/detectable, no convergence, residual).
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// LQR gain K = R^-1 B' P for u = -K x.
Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

/// One player of dx/dt = A x + B_0 u_0 + B_1 u_1 with the cost
/// J_i = 1/2 int x' Q_i x + u_i' R_ii u_i + u_j' R_ij u_j dt.
struct LqPlayer {
  std::string name;
  Eigen::MatrixXd B;        ///< n x m_i input matrix
  Eigen::MatrixXd Q;        ///< n x n state weight, symmetric >= 0
  Eigen::MatrixXd R_own;    ///< m_i x m_i weight on the own input, > 0
  Eigen::MatrixXd R_other;  ///< m_j x m_j weight on the other player's input, >= 0 (may be empty: zero)
};

struct NashOptions {
  int max_iterations = 500;
  double tolerance = 1e-10;  ///< on the relative change of P between iterations
};

/// The feedback (memoryless) Nash equilibrium u_i = -K_i x of a two-player LQ game.
struct NashSolution {
  std::array<Eigen::MatrixXd, 2> P;  ///< value matrices, V_i = 1/2 x' P_i x
  std::array<Eigen::MatrixXd, 2> K;  ///< feedback gains
  Eigen::MatrixXd A_closed;          ///< A - B_0 K_0 - B_1 K_1
  std::array<double, 2> residual{};  ///< relative residual of each coupled Riccati equation
  int iterations = 0;
};

/// Solves the coupled algebraic Riccati equations
///   A_cl' P_i + P_i A_cl + Q_i + P_i S_i P_i + P_j S_ij P_j = 0,  A_cl = A - S_0 P_0 - S_1 P_1,
/// by Lyapunov iterations (Gajic and Li) started, as shared-control.md §2.5 advises, from the
/// stabilising joint LQR of both players (a player alone may not stabilise the plant).
/// Throws std::runtime_error when the iteration does not converge, the residuals are not small
/// or the closed loop is not stable, with the numbers.
NashSolution solve_feedback_nash(const Eigen::MatrixXd& A, const LqPlayer& p0, const LqPlayer& p1,
                                 const NashOptions& options = {});

/// Largest real part of the eigenvalues (< 0: Hurwitz).
double spectral_abscissa(const Eigen::MatrixXd& A);

}  // namespace vmsim::control
