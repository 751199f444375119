// The LQ solvers against known solutions: Lyapunov and Riccati residuals, the scalar LQR and the
// scalar two-player game in closed form, the one-player game = LQR, and the reconstructed
// vehicle-manipulator game of shared-control.md §1.3-1.5 (its published prototype gains).
#include "runtime/control/lq_game.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vmsim::control {
namespace {

using Eigen::MatrixXd;

MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }

TEST(Lyapunov, SolvesAndChecksItsResidual) {
  MatrixXd A(3, 3);
  A << -1, 2, 0, -3, -1, 1, 0, 0, -2;
  MatrixXd Q = MatrixXd::Identity(3, 3);
  Q(0, 1) = Q(1, 0) = 0.2;
  const MatrixXd X = solve_lyapunov(A, Q);
  EXPECT_LT((A.transpose() * X + X * A + Q).norm(), 1e-12);
  EXPECT_LT((X - X.transpose()).norm(), 1e-14);
}

TEST(Care, ScalarLqrHasItsClosedForm) {
  // x' = a x + b u, J = 1/2 int q x^2 + r u^2: p = r (a + sqrt(a^2 + b^2 q / r)) / b^2
  for (double a : {-2.0, 0.0, 1.5}) {
    const double b = 0.7, q = 3.0, r = 0.4;
    const MatrixXd P = solve_care(m1(a), m1(b), m1(q), m1(r));
    EXPECT_NEAR(P(0, 0), r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b), 1e-10) << "a = " << a;
  }
}

TEST(Care, DoubleIntegratorAndFailures) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const MatrixXd P = solve_care(A, B, MatrixXd::Identity(2, 2), m1(1.0));
  // known: P = [[sqrt(3), 1], [1, sqrt(3)]]
  EXPECT_NEAR(P(0, 0), std::sqrt(3.0), 1e-10);
  EXPECT_NEAR(P(0, 1), 1.0, 1e-10);
  EXPECT_NEAR(P(1, 1), std::sqrt(3.0), 1e-10);
  // an unstable mode no input reaches: not stabilisable
  MatrixXd A2(2, 2), B2(2, 1);
  A2 << 1, 0, 0, -1;
  B2 << 0, 1;
  EXPECT_THROW(solve_care(A2, B2, MatrixXd::Identity(2, 2), m1(1.0)), std::runtime_error);
  EXPECT_THROW(solve_care(A, B, MatrixXd::Identity(2, 2), m1(-1.0)), std::runtime_error);
}

TEST(Nash, OnePlayerGameIsLqr) {
  // the second player has no input authority and no cost: the first one's Nash gain is its LQR
  MatrixXd A(2, 2), B0(2, 1), B1 = MatrixXd::Zero(2, 1);
  A << 0, 1, -2, -0.3;
  B0 << 0, 1;
  const LqPlayer a{"a", B0, MatrixXd::Identity(2, 2), m1(0.5), MatrixXd()};
  const LqPlayer b{"b", B1, MatrixXd::Zero(2, 2), m1(1.0), MatrixXd()};
  const NashSolution s = solve_feedback_nash(A, a, b);
  const MatrixXd K = lqr_gain(A, B0, MatrixXd::Identity(2, 2), m1(0.5));
  EXPECT_LT((s.K[0] - K).norm(), 1e-9 * K.norm());
  EXPECT_LT(s.K[1].norm(), 1e-12);
}

TEST(Nash, ScalarSymmetricGameHasItsClosedForm) {
  // x' = a x + b (u0 + u1), J_i = 1/2 int q x^2 + r u_i^2: 2 (a - 2 s p) p + q + s p^2 = 0, s = b^2/r,
  // p = (a + sqrt(a^2 + 3 s q)) / (3 s)
  const double a = 0.5, b = 1.2, q = 2.0, r = 0.8, s = b * b / r;
  const LqPlayer p0{"p0", m1(b), m1(q), m1(r), MatrixXd()};
  const LqPlayer p1{"p1", m1(b), m1(q), m1(r), MatrixXd()};
  const NashSolution n = solve_feedback_nash(m1(a), p0, p1);
  const double p = (a + std::sqrt(a * a + 3 * s * q)) / (3 * s);
  EXPECT_NEAR(n.P[0](0, 0), p, 1e-10);
  EXPECT_NEAR(n.P[1](0, 0), p, 1e-10);
  EXPECT_NEAR(n.K[0](0, 0), b * p / r, 1e-10);
  EXPECT_LT(n.A_closed(0, 0), 0.0);
}

// shared-control.md §1.3: x = [e1, e_psi, delta~, z], automation steers (rate), human moves the EE.
struct VmGame {
  MatrixXd A = MatrixXd::Zero(4, 4), Ba = MatrixXd::Zero(4, 1), Bh = MatrixXd::Zero(4, 1);
  MatrixXd cE = MatrixXd::Zero(1, 4);
  VmGame() {
    const double v = 1.0, l = 3.5, x_m0 = 2.0;
    A(0, 1) = v;
    A(1, 2) = v / l;
    Ba(2, 0) = 1;
    Bh(3, 0) = 1;
    cE << 1, x_m0, 0, 1;
  }
  LqPlayer human() const { return {"human", Bh, 10.0 * cE.transpose() * cE, m1(4.0), MatrixXd()}; }
  LqPlayer automation(bool cooperative, double q_aE) const {
    MatrixXd Q = MatrixXd::Zero(4, 4);
    Q(0, 0) = cooperative ? 5.0 : 25.0;
    Q(1, 1) = 5.0;
    Q(2, 2) = 1.0;
    if (cooperative) Q += q_aE * cE.transpose() * cE;
    return {"automation", Ba, Q, m1(10.0), MatrixXd()};
  }
};

TEST(Nash, NonCooperativeAutomationEqualsVehicleOnlyLqr) {
  const VmGame g;
  const NashSolution s = solve_feedback_nash(g.A, g.automation(false, 0), g.human());
  // shared-control.md §1.4 (prototype evaluation): K_a = [1.5811 4.2557 1.5912 0]
  EXPECT_NEAR(s.K[0](0, 0), 1.5811, 1e-4);
  EXPECT_NEAR(s.K[0](0, 1), 4.2557, 1e-4);
  EXPECT_NEAR(s.K[0](0, 2), 1.5912, 1e-4);
  EXPECT_NEAR(s.K[0](0, 3), 0.0, 1e-9);
  const MatrixXd Av = g.A.topLeftCorner(3, 3);
  MatrixXd Qv = MatrixXd::Zero(3, 3);
  Qv.diagonal() << 25, 5, 1;
  const MatrixXd Kv = lqr_gain(Av, g.Ba.topRows(3), Qv, m1(10.0));
  EXPECT_LT((s.K[0].leftCols(3) - Kv).norm(), 1e-8);
  EXPECT_LT(s.residual[0], 1e-10);
  EXPECT_LT(s.residual[1], 1e-10);
}

TEST(Nash, CooperativeAutomationCouplesToTheEndEffector) {
  const VmGame g;
  // shared-control.md §1.4: gain on z of 0.03 (q_aE = 10), 0.18 (50), 0.87 (200)
  const double expect[] = {0.03, 0.18, 0.87};
  int i = 0;
  for (double q_aE : {10.0, 50.0, 200.0}) {
    const NashSolution s = solve_feedback_nash(g.A, g.automation(true, q_aE), g.human());
    EXPECT_NEAR(std::abs(s.K[0](0, 3)), expect[i], 0.01) << "q_aE = " << q_aE;
    EXPECT_LT(spectral_abscissa(s.A_closed), 0.0);
    ++i;
  }
}

TEST(Nash, FailsClearlyWithoutAStabilisingEquilibrium) {
  // an unstable mode neither player can reach
  MatrixXd A(2, 2);
  A << 1, 0, 0, -1;
  MatrixXd B(2, 1);
  B << 0, 1;
  const LqPlayer p{"p", B, MatrixXd::Identity(2, 2), m1(1.0), MatrixXd()};
  try {
    solve_feedback_nash(A, p, p);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("joint LQR"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vmsim::control
